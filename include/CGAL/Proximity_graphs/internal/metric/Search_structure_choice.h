// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_SEARCH_STRUCTURE_CHOICE_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_SEARCH_STRUCTURE_CHOICE_H

#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/parameters.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Approximate_frame.h>
#include <CGAL/Proximity_graphs/internal/platform/Memory_hints.h>
#include <CGAL/Proximity_graphs/internal/metric/Influence_builder.h>
#include <CGAL/Proximity_graphs/internal/input/Duplicate_groups.h>
#include <CGAL/Proximity_graphs/internal/input/Input_sites.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <numeric>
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

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_SEARCH_STRUCTURE_CHOICE_H
