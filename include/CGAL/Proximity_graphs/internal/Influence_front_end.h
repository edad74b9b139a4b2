// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_INFLUENCE_FRONT_END_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_INFLUENCE_FRONT_END_H

#include <CGAL/Proximity_graphs/Duplicates_policy.h>
#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/edge_pruning.h>
#include <CGAL/Proximity_graphs/parameters.h>
#include <CGAL/Proximity_graphs/internal/Approximate_frame.h>
#include <CGAL/Proximity_graphs/internal/Edge_sorting.h>
#include <CGAL/Proximity_graphs/internal/Exact_coordinates.h>
#include <CGAL/Proximity_graphs/internal/Memory_hints.h>
#include <CGAL/Proximity_graphs/internal/Influence_builder.h>
#include <CGAL/Proximity_graphs/internal/Point_dimension.h>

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

// Types deduced from a point range of any dimension and its named parameters.
template <class PointRange, class NP>
struct Metric_range_helper
{
  typedef typename std::iterator_traits<typename PointRange::const_iterator>::value_type Value_type;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::point_t, NP, CGAL::Identity_property_map<Value_type>>::type Point_map;
  typedef std::decay_t<typename boost::property_traits<Point_map>::value_type> Point;
  typedef typename CGAL::internal_np::Lookup_named_param_def<
    CGAL::internal_np::geom_traits_t, NP, typename CGAL::Kernel_traits<Point>::Kernel>::type Kernel;
  typedef typename Kernel::FT FT;
  static_assert(std::is_same<FT, double>::value || !std::is_floating_point<FT>::value,
                "coordinates must be double or of an exact number type");

  static Point_map point_map(const NP& np)
  {
    return parameters::choose_parameter<Point_map>(parameters::get_parameter(np, CGAL::internal_np::point_map));
  }
  static int dimension(const Point& p) { return point_dimension<Kernel>(p); }
};

// The distinct points of the input: coordinates in input order of their representatives.
template <class FT>
struct Input_sites
{
  std::size_t number_of_points = 0;
  int d = 0;
  Exact_coordinates<FT> exact;             // every input point, in input order
  std::vector<std::size_t> input_index;    // site -> lowest input index of its group
  std::vector<std::vector<std::size_t>> duplicate_groups;
  std::size_t size() const { return input_index.size(); }
};

// Groups exactly coincident points: `group[i]` receives the lowest index of the points equal to i.
// Double coordinates are hashed on their bits (with -0 = +0); exact ones are sorted exactly.
template <class FT>
Huge_page_vector<std::uint32_t> coincident_groups(const Exact_coordinates<FT>& c)
{
  const std::size_t n = c.size(); // less than 2^32, checked by the caller
  const int d = c.dimension();
  Huge_page_vector<std::uint32_t> group(n);
  std::iota(group.begin(), group.end(), std::uint32_t(0));
  if constexpr(std::is_same<FT, double>::value) {
    std::size_t buckets = 16;
    while(buckets < 2 * n) buckets *= 2;
    const std::uint32_t empty = std::numeric_limits<std::uint32_t>::max();
    Huge_page_vector<std::uint32_t> table(buckets, empty);
    const auto slot_of = [&](std::size_t i) {
      std::uint64_t h = 0x9E3779B97F4A7C15ull;
      for(int k = 0; k < d; ++k) {
        const double x = c.coordinate(i, k) + 0.0; // -0 becomes +0
        std::uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        h = (h ^ bits) * 0xFF51AFD7ED558CCDull;
        h ^= h >> 32;
      }
      return std::size_t(h) & (buckets - 1);
    };
    // The slots of a batch of points are computed and fetched from memory ahead of their probes,
    // so that the cache misses of a large table overlap.
    constexpr std::size_t batch = 16;
    std::size_t slots[batch];
    for(std::size_t first = 0; first < n; first += batch) {
      const std::size_t last = (std::min)(n, first + batch);
      for(std::size_t i = first; i < last; ++i) {
        slots[i - first] = slot_of(i);
        prefetch_for_write(table.data() + slots[i - first]);
      }
      for(std::size_t i = first; i < last; ++i)
        for(std::size_t b = slots[i - first];; b = (b + 1) & (buckets - 1)) {
          if(table[b] == empty) { table[b] = std::uint32_t(i); break; }
          if(c.equal(table[b], i)) { group[i] = table[b]; break; }
        }
    }
  } else {
    std::vector<std::size_t> order(group.begin(), group.end());
    const auto less = [&](std::size_t a, std::size_t b) {
      for(int k = 0; k < d; ++k) {
        const Comparison_result r = CGAL::compare(c.coordinate(a, k), c.coordinate(b, k));
        if(r != EQUAL) return r == SMALLER;
      }
      return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    for(std::size_t i = 1; i < n; ++i)
      if(c.equal(order[i - 1], order[i])) group[order[i]] = group[order[i - 1]];
  }
  return group;
}

// Reads the points of a range: checks dimensions and finiteness, merges or rejects duplicates.
template <class PointRange, class NP>
Input_sites<typename Metric_range_helper<PointRange, NP>::FT> read_input_sites(const PointRange& range, const NP& np)
{
  typedef Metric_range_helper<PointRange, NP> Helper;
  typedef typename Helper::FT FT;
  const auto point_map = Helper::point_map(np);
  Input_sites<FT> s;
  Huge_page_vector<FT> coordinates;
  std::size_t i = 0;
  const std::size_t count = std::size_t(std::distance(range.begin(), range.end()));
  if(count >= std::size_t((std::numeric_limits<std::uint32_t>::max)()))
    throw Invalid_input("too many points: at most 2^32 - 1 are supported");
  for(const auto& value : range) {
    if(i == 0) coordinates.reserve(count * std::size_t(Helper::dimension(get(point_map, value))));
    const auto& p = get(point_map, value);
    const int d = Helper::dimension(p);
    if(i == 0) s.d = d;
    else if(d != s.d)
      throw Invalid_input("point " + std::to_string(i) + " has " + std::to_string(d) + " coordinates, point 0 has " +
                            std::to_string(s.d), i);
    for(int k = 0; k < d; ++k) {
      coordinates.push_back(FT(p[k]));
      if(!std::isfinite(CGAL::to_double(coordinates.back())))
        throw Invalid_input("point " + std::to_string(i) + " has a coordinate that is not a finite number", i);
    }
    ++i;
  }
  s.number_of_points = i;
  s.exact = Exact_coordinates<FT>(s.d, std::move(coordinates));
  const Huge_page_vector<std::uint32_t> group = coincident_groups(s.exact);

  const Duplicates_policy policy =
    parameters::choose_parameter(parameters::get_parameter(np, internal_np::duplicates_policy), Duplicates_policy::merge);
  std::vector<std::size_t> representatives;
  reserve_on_huge_pages(representatives, s.number_of_points);
  Huge_page_vector<std::uint32_t> slot; // representative -> its duplicate group + 1 (0: none yet)
  for(std::size_t j = 0; j < s.number_of_points; ++j) {
    if(group[j] == j) {
      representatives.push_back(j);
      continue;
    }
    if(policy == Duplicates_policy::reject)
      throw Invalid_input("point " + std::to_string(j) + " coincides with point " + std::to_string(group[j]), j);
    if(slot.empty()) slot.assign(s.number_of_points, 0);
    std::uint32_t& g = slot[group[j]];
    if(g == 0) {
      s.duplicate_groups.push_back({group[j]});
      g = std::uint32_t(s.duplicate_groups.size());
    }
    s.duplicate_groups[g - 1].push_back(j);
  }
  std::sort(s.duplicate_groups.begin(), s.duplicate_groups.end()); // by lowest member
  s.input_index = std::move(representatives);
  return s;
}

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

template <class Groups, class NP>
void report_duplicate_groups(const Groups& groups, const NP& np)
{
  auto out = parameters::choose_parameter<CGAL::Emptyset_iterator>(
    parameters::get_parameter(np, internal_np::duplicate_groups_output));
  for(const auto& g : groups) *out++ = g;
}

// Position in `sites` of the site of every input point.
template <class ConcurrencyTag, class FT>
Huge_page_vector<std::uint32_t> positions_of_points(const Input_sites<FT>& input, const Influence_sites<ConcurrencyTag, FT>& sites)
{
  Huge_page_vector<std::uint32_t> position(input.number_of_points);
  for(std::size_t p = 0; p < sites.size(); ++p) position[sites.input_index()[p]] = std::uint32_t(p);
  for(const auto& group : input.duplicate_groups)
    for(std::size_t m = 1; m < group.size(); ++m) position[group[m]] = position[group[0]];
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
  for(const auto& group : input.duplicate_groups) // coincident points share their site's row
    for(std::size_t m = 1; m < group.size(); ++m)
      std::copy_n(lists.neighbors.data() + group[0] * k, k, lists.neighbors.data() + group[m] * k);
  return lists;
}

// The undirected graph of the k-nearest-neighbour relation between sites.
inline Edge_list undirected_knn_graph(const Nearest_neighbor_lists& lists, Knn_graph_kind kind)
{
  std::vector<char> representative(lists.number_of_points, 1);
  for(const auto& g : lists.duplicate_groups)
    for(std::size_t m = 1; m < g.size(); ++m) representative[g[m]] = 0;
  std::vector<std::pair<std::size_t, std::size_t>> directed;
  directed.reserve(lists.neighbors.size());
  for(std::size_t i = 0; i < lists.number_of_points; ++i)
    if(representative[i])
      for(const std::size_t* j = lists.neighbors_begin(i); j != lists.neighbors_end(i); ++j) directed.emplace_back(i, *j);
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

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_INFLUENCE_FRONT_END_H
