// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_INFLUENCE_FRONT_END_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_INFLUENCE_FRONT_END_H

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

template <class FT>
Approximate_frame frame_of(const Input_sites<FT>& s)
{
  return make_approximate_frame(
    s.d, s.size(), [&](std::size_t i, int k) { return s.exact.approximate_coordinate(s.input_index[i], k); },
    [&](std::size_t i, int k) { return s.exact.approximation_error(s.input_index[i], k); });
}

// The mapped approximate coordinate k of site i, as the search structures take it.
template <class FT>
auto mapped_coordinates(const Input_sites<FT>& s, const Approximate_frame& frame)
{
  return [&s, &frame](std::size_t i, int k) { return frame.map(s.exact.approximate_coordinate(s.input_index[i], k), k); };
}

// The cell width that puts about `per_cell` points in a cell when they are spread over the
// bounding box (flat axes ignored), widened until the grid has at most about 2 n / per_cell cells.
inline double uniform_grid_side(const Approximate_frame& f, std::size_t n, double per_cell)
{
  double volume = 1;
  int axes = 0;
  for(int k = 0; k < f.d; ++k)
    if(f.extent[std::size_t(k)] > 0) {
      volume *= f.extent[std::size_t(k)];
      ++axes;
    }
  if(axes == 0 || n == 0) return 1;
  double side = std::pow(volume * per_cell / double(n), 1.0 / axes);
  side = (std::max)(side, 1e-300);
  while(Point_grid::number_of_cells(f.d, f.extent, side) > 2 * double(n) / per_cell + 16) side *= 1.25;
  return side;
}

// Builds the search structure on the sites: the uniform grid in 2D and 3D unless the points are so
// clustered that the mean population of a point's cell exceeds 8 times the target, after one
// attempt with finer cells (points on a surface have crowded but few cells); the kd-tree otherwise.
// The population is found by the grid's counting pass, which stops there when it is too high.
// With `sparse_side > 0` (the unit disk graph) a sparse grid of that cell width replaces the kd-tree
// where it can: its cells hold the clustered points as evenly as a dense grid holds uniform ones.
template <class ConcurrencyTag, class FT>
std::unique_ptr<Influence_sites<ConcurrencyTag, FT>>
make_influence_sites(const Input_sites<FT>& s, const Approximate_frame& frame, Spatial_index index,
                     double per_cell, double minimum_side = 0, double sparse_side = 0)
{
  const std::size_t n = s.size();
  typedef Influence_sites<ConcurrencyTag, FT> Sites;
  const auto mapped = mapped_coordinates(s, frame);
  const auto make = [&](std::unique_ptr<Point_grid> grid) {
    return std::make_unique<Sites>(s.exact, s.input_index, frame, mapped, std::move(grid));
  };
  if(index == Spatial_index::kd_tree || s.d > 3 || s.d < 2) return make(nullptr);
  double side = (std::max)(uniform_grid_side(frame, n, per_cell), minimum_side);
  const double limit = index == Spatial_index::grid ? std::numeric_limits<double>::infinity() : 8 * per_cell + 8;
  for(int attempt = 0; attempt < 2; ++attempt) {
    auto grid = std::make_unique<Point_grid>(s.d, n, mapped, frame.extent, side, limit);
    if(grid->complete()) return make(std::move(grid));
    const double finer = side / std::sqrt(grid->mean_cell_population() / per_cell);
    if(attempt > 0 || finer < minimum_side || Point_grid::number_of_cells(s.d, frame.extent, finer) > 8 * double(n) + 64) break;
    side = finer;
  }
  if(sparse_side > 0 && Sparse_grid::fits(s.d, frame.extent, sparse_side))
    return std::make_unique<Sites>(s.exact, s.input_index, frame, std::make_unique<Sparse_grid>(s.d, n, mapped, sparse_side));
  return make(nullptr);
}

template <class NP>
Spatial_index spatial_index_of(const NP& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::spatial_index), Spatial_index::automatic);
}

template <class NP>
bool strict_of(const NP& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::strict), false);
}

// Position in `sites` of the site of every input point.
template <class ConcurrencyTag, class FT>
Huge_page_vector<std::uint32_t> positions_of_points(const Input_sites<FT>& input, const Influence_sites<ConcurrencyTag, FT>& sites)
{
  Huge_page_vector<std::uint32_t> position(input.number_of_points);
  for(std::size_t p = 0; p < sites.size(); ++p) position[sites.input_index()[p]] = std::uint32_t(p);
  for_each_duplicate(input.duplicate_groups, [&](std::size_t m, std::size_t r) { position[m] = position[r]; });
  return position;
}

// Target points per grid cell for a search of the k nearest: enough that the k nearest are
// usually found in the 3^d cells around a point.
inline double points_per_cell(std::size_t k) { return (std::max)(2.0, double(k) / 3); }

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
  const Approximate_frame frame = frame_of(input);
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

  const double scale = sites.frame().scale;
  const Huge_page_vector<std::uint32_t> position = positions_of_points(input, sites);
  // The radius of each site, in site order, then copied to its points in input order. Both passes
  // read at random places of large arrays (coordinates in input order, sites in grid order); what
  // a later iteration reads is fetched ahead, so that the misses overlap (at 10^6 points one pass
  // over the points in input order took 0.4 s, a quarter of the graph).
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
  if(prune && !g.edges.empty()) {
    std::vector<double> lengths;
    resize_on_huge_pages(lengths, g.edges.size());
    for(std::size_t e = 0; e < g.edges.size(); ++e)
      lengths[e] = input.exact.approximate_distance(g.edges[e].first, g.edges[e].second);
    g.prune_threshold = interquartile_prune_threshold(std::move(lengths), factor);
    // Virtual iff d(p,q) >= T, decided exactly for the double T: approximate bounds first.
    const double t = g.prune_threshold * scale;
    typedef typename Metric_range_helper<PointRange, NP>::FT FT;
    for(std::size_t e = 0; e < g.edges.size(); ++e) {
      const std::size_t p = position[g.edges[e].first], q = position[g.edges[e].second];
      const double a = sites.approximate_distance(p, q); // frame units, with proven bounds
      const Approximate_frame& f = sites.frame();
      bool pruned;
      if(f.lower(a) > t * (1 + 4 * Approximate_frame::unit)) pruned = true;
      else if(f.upper(a) < t * (1 - 4 * Approximate_frame::unit)) pruned = false;
      else pruned = sites.exact().compare_squared_distance(p, q, FT(g.prune_threshold)) != SMALLER;
      g.is_virtual[e] = pruned ? 1 : 0;
    }
  }
  return g;
}

// The search structure of the unit disk graph whose radius is at most `upper` (frame units, see
// `radius_in_frame()`). Cells at least as wide as the radius, so that a disk meets
// few cells; for clustered points a sparse grid whose cells are a little wider than the largest
// approximate distance of an edge: then floor(x / side), off by at most 2^-22 of a cell below 2^30
// cells, puts the ends of every edge in the same or in neighbouring cells.
template <class ConcurrencyTag, class FT>
std::unique_ptr<Influence_sites<ConcurrencyTag, FT>>
make_unit_disk_sites(const Input_sites<FT>& input, const Approximate_frame& frame, double upper, Spatial_index index)
{
  const double sparse_side = std::sqrt(frame.approximate_squared_bound(upper)) * (1 + 1.0 / 65536);
  return make_influence_sites<ConcurrencyTag>(input, frame, index, 2, (std::min)(upper, 2.0),
                                              index == Spatial_index::automatic ? sparse_side : 0.0);
}

// Frame-unit bounds (lower, upper) of a radius whose input-unit interval is `bounds`.
inline std::pair<double, double> radius_in_frame(const Approximate_frame& frame, const std::pair<double, double>& bounds)
{
  return {bounds.first * frame.scale * (1 - 4 * Approximate_frame::unit),
          bounds.second * frame.scale * (1 + 4 * Approximate_frame::unit) + std::numeric_limits<double>::denorm_min()};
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
  const Approximate_frame frame = frame_of(input);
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
  const Approximate_frame frame = frame_of(input);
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

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_INFLUENCE_FRONT_END_H
