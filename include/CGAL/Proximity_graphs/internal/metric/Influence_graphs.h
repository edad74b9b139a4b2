// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_INFLUENCE_GRAPHS_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_INFLUENCE_GRAPHS_H

#include <CGAL/Proximity_graphs/Duplicates_policy.h>
#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/edge_pruning.h>
#include <CGAL/Proximity_graphs/parameters.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Approximate_frame.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Edge_sorting.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Exact_coordinates.h>
#include <CGAL/Proximity_graphs/internal/platform/Memory_hints.h>
#include <CGAL/Proximity_graphs/internal/metric/Influence_builder.h>
#include <CGAL/Proximity_graphs/internal/metric/Search_structure_choice.h>
#include <CGAL/Proximity_graphs/internal/input/Duplicate_groups.h>
#include <CGAL/Proximity_graphs/internal/input/Input_sites.h>
#include <CGAL/Proximity_graphs/internal/input/Point_range.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/iterator.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <memory>
#include <numeric>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// r_p of every point: the distance from its site to the site's witness (its r-th nearest other
// site), with that witness. Computed per site in the search structure's order, then copied to the
// points in input order. Both passes read large arrays at random places; the reads of a later
// iteration are fetched ahead so that their cache misses overlap.
template <class ConcurrencyTag, class FT>
void assign_radii(const Input_sites<FT>& input, const Influence_sites<ConcurrencyTag, FT>& sites,
                  const Huge_page_vector<std::uint32_t>& witness, const Huge_page_vector<std::uint32_t>& position,
                  Influence_graph& g)
{
  struct Site_radius
  {
    double radius;
    std::size_t witness;
  };
  const std::vector<std::size_t>& index = sites.input_index();
  Huge_page_vector<Site_radius> site_radius(sites.size());
  constexpr std::size_t ahead = 16;
  for(std::size_t p = 0; p < sites.size(); ++p) {
    if(p + ahead < sites.size()) {
      prefetch_for_read(&input.exact.coordinate(index[p + ahead], 0));
      prefetch_for_read(&input.exact.coordinate(index[witness[p + ahead]], 0));
    }
    const std::size_t w = index[witness[p]];
    site_radius[p] = {input.exact.approximate_distance(index[p], w), w};
  }
  resize_on_huge_pages(g.radius, input.number_of_points);
  resize_on_huge_pages(g.radius_witness, input.number_of_points);
  for(std::size_t i = 0; i < input.number_of_points; ++i) {
    if(i + ahead < input.number_of_points) prefetch_for_read(&site_radius[position[i + ahead]]);
    const Site_radius& s = site_radius[position[i]];
    g.radius[i] = s.radius;
    g.radius_witness[i] = s.witness;
  }
}

// Pruning (manual, section "Pruning and Virtual Edges"): the threshold T = Q3 + F IQR of the
// approximate edge lengths, then every edge is virtual iff d(p,q) >= T, decided exactly for the
// double T: approximate bounds first, the exact comparison where they cannot tell.
template <class ConcurrencyTag, class FT>
void mark_virtual_edges(const Input_sites<FT>& input, const Influence_sites<ConcurrencyTag, FT>& sites,
                        const Huge_page_vector<std::uint32_t>& position, double factor, Influence_graph& g)
{
  std::vector<double> lengths;
  resize_on_huge_pages(lengths, g.edges.size());
  for(std::size_t e = 0; e < g.edges.size(); ++e)
    lengths[e] = input.exact.approximate_distance(g.edges[e].first, g.edges[e].second);
  g.prune_threshold = interquartile_prune_threshold(std::move(lengths), factor);
  const Approximate_frame& f = sites.frame();
  const double t = g.prune_threshold * f.scale;
  for(std::size_t e = 0; e < g.edges.size(); ++e) {
    const std::size_t p = position[g.edges[e].first], q = position[g.edges[e].second];
    const double a = sites.approximate_distance(p, q); // frame units, with proven bounds
    bool pruned;
    if(f.lower(a) > t * (1 + 4 * Approximate_frame::unit)) pruned = true;
    else if(f.upper(a) < t * (1 - 4 * Approximate_frame::unit)) pruned = false;
    else pruned = sites.exact().compare_squared_distance(p, q, FT(g.prune_threshold)) != SMALLER;
    g.is_virtual[e] = pruned ? 1 : 0;
  }
}

template <class NP>
bool strict_of(const NP& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::strict), false);
}

template <class ConcurrencyTag, class PointRange, class NP>
Influence_graph r_sphere_of_influence_graph(const PointRange& points, std::size_t r, const NP& np)
{
  if(r == 0) throw Invalid_input("r must be at least 1");
  const bool prune = !parameters::is_default_parameter<NP, internal_np::prune_factor_t>::value;
  const double factor = parameters::choose_parameter(parameters::get_parameter(np, internal_np::prune_factor), 0.0);
  if(prune && !(std::isfinite(factor) && factor >= 0))
    throw Invalid_input("the prune factor must be a finite number at least 0");

  const auto input = read_input_sites(points, np);
  if(input.size() < r + 1)
    throw Invalid_input("the " + std::to_string(r) + "-sphere-of-influence graph needs at least " + std::to_string(r + 1) +
                        " distinct points, there are " + std::to_string(input.size()));
  const Approximate_frame frame = influence_frame_of(input);
  const auto sites_pointer = make_influence_sites<ConcurrencyTag>(input, frame, spatial_index_of(np), points_per_cell(r));
  const auto& sites = *sites_pointer;
  Huge_page_vector<std::uint32_t> witness(sites.size());
  sites.for_each_nearest_neighbors(r, [&](std::size_t p, const std::vector<std::uint32_t>& row) { witness[p] = row[r - 1]; });

  Influence_graph g;
  g.number_of_points = input.number_of_points;
  g.r = r;
  g.duplicate_groups = input.duplicate_groups;
  const auto local = sites.influence_edges(witness, strict_of(np));
  g.edges = sorted_input_edges<ConcurrencyTag>(local, sites.input_index());
  resize_on_huge_pages(g.is_virtual, g.edges.size());

  const Huge_page_vector<std::uint32_t> position = positions_of_points(input, sites);
  assign_radii(input, sites, witness, position, g);
  if(prune && !g.edges.empty()) mark_virtual_edges(input, sites, position, factor, g);
  return g;
}

template <class ConcurrencyTag, class PointRange, class Radius, class NP>
Edge_list unit_disk_graph(const PointRange& points, const Radius& radius_value, const NP& np)
{
  typedef typename Metric_range_helper<PointRange, NP>::FT FT;
  const FT radius(radius_value);
  const std::pair<double, double> bounds = CGAL::to_interval(radius);
  if(!(std::isfinite(bounds.first) && std::isfinite(bounds.second)) || CGAL::sign(radius) != POSITIVE)
    throw Invalid_input("the radius must be a finite number greater than 0");
  const auto input = read_input_sites(points, np);
  Edge_list g;
  g.number_of_points = input.number_of_points;
  g.duplicate_groups = input.duplicate_groups;
  if(input.size() < 2) return g;
  const Approximate_frame frame = influence_frame_of(input);
  const std::pair<double, double> r = radius_in_frame(frame, bounds);
  const auto sites = make_unit_disk_sites<ConcurrencyTag>(input, frame, r.second, spatial_index_of(np));
  g.edges = sorted_input_edges<ConcurrencyTag>(sites->disk_edges(radius, r.first, r.second, strict_of(np)), sites->input_index());
  return g;
}

template <class ConcurrencyTag, class PointRange, class NP>
Nearest_neighbor_lists k_nearest_neighbors(const PointRange& points, std::size_t k, const NP& np)
{
  if(k == 0) throw Invalid_input("k must be at least 1");
  const auto input = read_input_sites(points, np);
  if(input.size() <= k)
    throw Invalid_input("the " + std::to_string(k) + " nearest neighbours need at least " + std::to_string(k + 1) +
                        " distinct points, there are " + std::to_string(input.size()));
  const Approximate_frame frame = influence_frame_of(input);
  const auto sites = make_influence_sites<ConcurrencyTag>(input, frame, spatial_index_of(np), points_per_cell(k));
  Nearest_neighbor_lists lists;
  lists.number_of_points = input.number_of_points;
  lists.k = k;
  lists.duplicate_groups = input.duplicate_groups;
  resize_on_huge_pages(lists.neighbors, input.number_of_points * k);
  const std::vector<std::size_t>& index = sites->input_index();
  sites->for_each_nearest_neighbors(k, [&](std::size_t p, const std::vector<std::uint32_t>& row) {
    // the rows are written in grid order, to random places: the row of a later site is fetched ahead
    if(p + 8 < index.size()) prefetch_for_write(lists.neighbors.data() + index[p + 8] * k);
    std::size_t* out = lists.neighbors.data() + index[p] * k;
    for(std::size_t j = 0; j < k; ++j) out[j] = index[row[j]];
  });
  for_each_duplicate(input.duplicate_groups, [&](std::size_t m, std::size_t r) { // coincident points share a row
    std::copy_n(lists.neighbors.data() + r * k, k, lists.neighbors.data() + m * k);
  });
  return lists;
}

// What the output-iterator versions of the (ellipsoidal) r-SIG write: the duplicate groups to
// `duplicate_groups_output`, the real edges to `out`.
template <class NP, class OutputIterator>
OutputIterator write_real_edges(const Influence_graph& g, OutputIterator out, const NP& np)
{
  report_duplicate_groups(g.duplicate_groups, np);
  for(std::size_t e = 0; e < g.edges.size(); ++e)
    if(!g.is_virtual[e]) *out++ = g.edges[e];
  return out;
}

// The lists as directed pairs (i, j) of sites: i ascending, then its list in order. Only the
// representative of a group of coincident points has pairs; its members share its list.
inline std::vector<Edge> directed_site_edges(const Nearest_neighbor_lists& lists)
{
  const std::vector<char> is_site = site_flags(lists.number_of_points, lists.duplicate_groups);
  std::vector<Edge> directed;
  directed.reserve(std::size_t(std::count(is_site.begin(), is_site.end(), char(1))) * lists.k);
  for(std::size_t i = 0; i < lists.number_of_points; ++i)
    if(is_site[i])
      for(const std::size_t* j = lists.neighbors_begin(i); j != lists.neighbors_end(i); ++j) directed.emplace_back(i, *j);
  return directed;
}

// The undirected graph of the k-nearest-neighbour relation between sites.
inline Edge_list undirected_knn_graph(const Nearest_neighbor_lists& lists, Knn_graph_kind kind)
{
  std::vector<Edge> directed = directed_site_edges(lists);
  std::vector<std::size_t> identity(lists.number_of_points);
  std::iota(identity.begin(), identity.end(), std::size_t(0));
  // Sorted on (min, max): an undirected pair appears twice exactly when both directions are present.
  const std::vector<Edge> both = sorted_input_edges<CGAL::Sequential_tag>(std::move(directed), identity);
  Edge_list g;
  g.number_of_points = lists.number_of_points;
  g.duplicate_groups = lists.duplicate_groups;
  for(std::size_t e = 0; e < both.size();) {
    const bool twice = e + 1 < both.size() && both[e + 1] == both[e];
    if(kind == Knn_graph_kind::symmetric || twice) g.edges.push_back(both[e]);
    e += twice ? 2 : 1;
  }
  return g;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_INFLUENCE_GRAPHS_H
