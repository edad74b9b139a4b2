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

// The frame of the sites. The sphere-of-influence, unit-disk and nearest-neighbour graphs take the
// origin 0 (`influence_frame_of()`): their searches only compare distances of sites, whose error
// bounds are then relative to the distances for double input (the mapped coordinates are exact),
// so that one far point does not drown the distances among the others in rounding error (see
// `Approximate_frame`).
template <class FT>
Approximate_frame frame_of(const Input_sites<FT>& s, Frame_origin origin = Frame_origin::lower_corner)
{
  return make_approximate_frame(
    s.d, s.size(), [&](std::size_t i, int k) { return s.exact.approximate_coordinate(s.input_index[i], k); },
    [&](std::size_t i, int k) { return s.exact.approximation_error(s.input_index[i], k); }, origin);
}
template <class FT>
Approximate_frame influence_frame_of(const Input_sites<FT>& s)
{
  return frame_of(s, Frame_origin::zero);
}

// The mapped approximate coordinate k of site i, as the search structures take it.
template <class FT>
auto mapped_coordinates(const Input_sites<FT>& s, const Approximate_frame& frame)
{
  return [&s, &frame](std::size_t i, int k) { return frame.map(s.exact.approximate_coordinate(s.input_index[i], k), k); };
}

// The cell width that puts about `per_cell` points in a cell when they are spread over a box of
// the given extents (flat axes ignored), widened until the grid has at most about 2 n / per_cell
// cells.
inline double uniform_grid_side(int d, const std::vector<double>& extent, std::size_t n, double per_cell)
{
  double volume = 1;
  int axes = 0;
  for(int k = 0; k < d; ++k)
    if(extent[std::size_t(k)] > 0) {
      volume *= extent[std::size_t(k)];
      ++axes;
    }
  if(axes == 0 || n == 0) return 1;
  double side = std::pow(volume * per_cell / double(n), 1.0 / axes);
  side = (std::max)(side, 1e-300);
  while(Point_grid::number_of_cells(d, extent, side) > 2 * double(n) / per_cell + 16) side *= 1.25;
  return side;
}

// The box of the bulk of the `n` points given by `mapped(i, k)`: along each axis, from the
// (m/1024)-th smallest to the (m/1024)-th largest coordinate of a sample of m points
// (every point up to 65536 of them, else evenly spaced in the input order), widened by 1/256 of
// that range on both sides (for points spread evenly, several times the gap between those
// coordinates and the extreme ones, so that only points far from the others are left out). Any
// box serves the grid; this one only decides its speed. Whether it is less than half the frame's
// box along some axis (else a grid over it is no better than one over the frame's box) and leaves
// out at most `bulk_outside_limit` points: the search from a point outside can visit the whole
// grid, and a few such points cost less than a kd-tree for all.
constexpr std::size_t bulk_outside_limit = 16;
template <class Mapped>
bool bulk_box(const Approximate_frame& f, std::size_t n, const Mapped& mapped, std::vector<double>& corner,
              std::vector<double>& extent)
{
  if(n < 3) return false;
  const std::size_t m = (std::min)(n, std::size_t(65536)), rank = (std::max)(std::size_t(1), m / 1024);
  std::vector<double> x(m);
  corner.resize(std::size_t(f.d));
  extent.resize(std::size_t(f.d));
  bool smaller = false;
  for(int k = 0; k < f.d; ++k) {
    const std::size_t kk = std::size_t(k);
    for(std::size_t j = 0; j < m; ++j) x[j] = mapped(std::size_t(double(j) * double(n) / double(m)), k);
    std::nth_element(x.begin(), x.begin() + std::ptrdiff_t(rank), x.end());
    const double low = x[rank];
    std::nth_element(x.begin(), x.begin() + std::ptrdiff_t(m - 1 - rank), x.end());
    const double high = x[m - 1 - rank];
    const double margin = (high - low) / 256;
    corner[kk] = low - margin;
    extent[kk] = (high + margin) - corner[kk];
    smaller = smaller || extent[kk] < f.extent[kk] / 2;
  }
  if(!smaller) return false;
  std::size_t outside = 0;
  for(std::size_t i = 0; i < n && outside <= bulk_outside_limit; ++i)
    for(int k = 0; k < f.d; ++k) {
      const double t = mapped(i, k) - corner[std::size_t(k)];
      if(!(t >= 0 && t <= extent[std::size_t(k)])) {
        ++outside;
        break;
      }
    }
  return outside <= bulk_outside_limit;
}

// Builds the search structure on the sites: the uniform grid in 2D and 3D unless the points are so
// clustered that the mean population of a point's cell exceeds 8 times the target, after one
// attempt with finer cells (points on a surface have crowded but few cells) and one over the box
// of the bulk of the points (`bulk_box()`: a few far points stretch the bounding box until the
// others share a few cells; the border cells of that grid, which extend to infinity, take them);
// the kd-tree otherwise. The population is found by the grid's counting pass, which stops there
// when it is too high. With `sparse_side > 0` (the unit disk graph) a sparse grid of that cell
// width replaces the kd-tree where it can: its cells hold the clustered points as evenly as a
// dense grid holds uniform ones.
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
  double side = (std::max)(uniform_grid_side(s.d, frame.extent, n, per_cell), minimum_side);
  const double limit = index == Spatial_index::grid ? std::numeric_limits<double>::infinity() : 8 * per_cell + 8;
  for(int attempt = 0; attempt < 2; ++attempt) {
    auto grid = std::make_unique<Point_grid>(s.d, n, mapped, frame.corner, frame.extent, side, limit);
    if(grid->complete()) return make(std::move(grid));
    const double finer = side / std::sqrt(grid->mean_cell_population() / per_cell);
    if(attempt > 0 || finer < minimum_side || Point_grid::number_of_cells(s.d, frame.extent, finer) > 8 * double(n) + 64) break;
    side = finer;
  }
  std::vector<double> bulk_corner, bulk_extent;
  if(bulk_box(frame, n, mapped, bulk_corner, bulk_extent)) {
    side = (std::max)(uniform_grid_side(s.d, bulk_extent, n, per_cell), minimum_side);
    auto grid = std::make_unique<Point_grid>(s.d, n, mapped, bulk_corner, bulk_extent, side, limit);
    if(grid->complete()) return make(std::move(grid));
  }
  if(sparse_side > 0 && Sparse_grid::fits(s.d, frame.extent, sparse_side))
    return std::make_unique<Sites>(s.exact, s.input_index, frame, std::make_unique<Sparse_grid>(s.d, n, mapped, frame.corner, sparse_side));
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
