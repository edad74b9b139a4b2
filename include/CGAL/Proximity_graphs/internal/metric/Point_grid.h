// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_POINT_GRID_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_POINT_GRID_H

#include <CGAL/Proximity_graphs/internal/platform/Memory_hints.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// A uniform grid of cubic cells over approximate coordinates in a box of extents at most about 1
// (the lower corner `corner`), d = 2 or 3, with the points stored cell by cell (cell-major order:
// a point's position in the grid is its position in `points()`). Cells on the border of the grid
// extend to infinity, so a point outside the box (rounded slightly outside, or far from a box
// that holds the bulk of the points) still belongs to a cell. Cells are found from coordinates
// relative to the corner, t = x - corner, rounded relative to themselves; `margin(t)` covers that,
// for t in the box and beyond, and the rounding of the cell boundaries, so the gaps below are
// lower bounds of the distances to the points of the cells whatever error bound the caller's
// frame has.
class Point_grid
{
public:
  typedef std::uint32_t Id;

  // Buckets the points 0..n-1, whose coordinates are `coordinate(i, k)`, into cells of width
  // `side` from `corner`; the number of cells along axis k is ceil(extent[k] / side), at least 1.
  // If the mean population of a point's cell (see `mean_cell_population()`) exceeds
  // `population_limit`, the points are counted only: `complete()` is false and the grid holds no
  // points.
  template <class Coordinate>
  Point_grid(int d, std::size_t n, const Coordinate& coordinate, const std::vector<double>& corner,
             const std::vector<double>& extent, double side, double population_limit = std::numeric_limits<double>::infinity())
    : d_(d), side_(side), inverse_side_(1 / side)
  {
    dims_ = {1, 1, 1};
    corner_ = {0, 0, 0};
    double reach = 0; // the largest |x - corner| and cell boundary
    for(int k = 0; k < d_; ++k) {
      const std::size_t kk = std::size_t(k);
      dims_[kk] = int((std::max)(1.0, (std::min)(std::ceil(extent[kk] * inverse_side_), 1e6)));
      corner_[kk] = corner[kk];
      reach = (std::max)(reach, (std::max)(extent[kk], dims_[kk] * side_));
    }
    // inside the box, x - corner, c * side, x * (1 / side) and a gap are each rounded by at most
    // 2^-53 of reach; `margin()` adds the rounding of a relative coordinate beyond it
    slack_ = 8 * std::numeric_limits<double>::epsilon() * reach + std::numeric_limits<double>::denorm_min();
    const std::size_t cells = number_of_cells();
    Huge_page_vector<std::uint32_t> cell(n);
    start_.assign(cells + 1, 0);
    double x[3];
    for(std::size_t i = 0; i < n; ++i) {
      for(int k = 0; k < d_; ++k) x[k] = coordinate(i, k);
      cell[i] = std::uint32_t(cell_index(x));
    }
    for(std::size_t i = 0; i < n; ++i) { // random increments: the count of a later point is fetched ahead
      if(i + 32 < n) prefetch_for_write(start_.data() + cell[i + 32] + 1);
      ++start_[cell[i] + 1];
    }
    double squares = 0;
    for(std::size_t c = 0; c < cells; ++c) squares += double(start_[c + 1]) * double(start_[c + 1]);
    population_ = n == 0 ? 0 : squares / double(n);
    if(population_ > population_limit) {
      complete_ = false;
      Huge_page_vector<std::uint32_t>().swap(start_);
      return;
    }
    for(std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
    order_.resize(n);
    points_.resize(n * std::size_t(d_));
    Huge_page_vector<std::uint32_t> cursor(start_.begin(), start_.end() - 1);
    for(std::size_t i = 0; i < n; ++i) {
      // The writes go to random places of large arrays: fetch the cursor of the point 32 places
      // ahead, and the places where the point 16 places ahead will be written (its cursor is in
      // cache by now).
      if(i + 32 < n) prefetch_for_write(cursor.data() + cell[i + 32]);
      if(i + 16 < n) {
        const std::size_t later = cursor[cell[i + 16]];
        prefetch_for_write(points_.data() + later * std::size_t(d_));
        prefetch_for_write(order_.data() + later);
      }
      const std::uint32_t at = cursor[cell[i]]++;
      order_[at] = Id(i);
      for(int k = 0; k < d_; ++k) points_[std::size_t(at) * std::size_t(d_) + std::size_t(k)] = coordinate(i, k);
    }
  }

  // The number of cells a grid of width `side` would have (without building it).
  static double number_of_cells(int d, const std::vector<double>& extent, double side)
  {
    double c = 1;
    for(int k = 0; k < d; ++k) c *= (std::max)(1.0, std::ceil(extent[std::size_t(k)] / side));
    return c;
  }

  int dimension() const { return d_; }
  double side() const { return side_; }
  std::size_t size() const { return order_.size(); }
  std::size_t number_of_cells() const { return std::size_t(dims_[0]) * std::size_t(dims_[1]) * std::size_t(dims_[2]); }
  const Huge_page_vector<double>& points() const { return points_; }
  const Huge_page_vector<Id>& order() const { return order_; } // grid position -> index of the point given
  const double* point(std::size_t position) const { return points_.data() + position * std::size_t(d_); }
  std::size_t cell_size(std::size_t c) const { return start_[c + 1] - start_[c]; }

  // The sum over cells of (points in the cell)^2 / points: the mean number of points in the cell of a
  // point; large when the points are clustered.
  double mean_cell_population() const { return population_; }
  bool complete() const { return complete_; }

  // The cell along axis k of relative coordinate t = x - corner[k].
  int coordinate_cell(double t, int k) const
  {
    const double c = std::floor(t * inverse_side_);
    if(!(c > 0)) return 0;
    return c >= double(dims_[std::size_t(k)] - 1) ? dims_[std::size_t(k)] - 1 : int(c);
  }
  std::array<int, 3> cell_of(const double* x) const
  {
    std::array<int, 3> c = {0, 0, 0};
    for(int k = 0; k < d_; ++k) c[std::size_t(k)] = coordinate_cell(relative(x, k), k);
    return c;
  }
  std::size_t cell_index(const std::array<int, 3>& c) const
  {
    return std::size_t(c[0]) + std::size_t(dims_[0]) * (std::size_t(c[1]) + std::size_t(dims_[1]) * std::size_t(c[2]));
  }
  std::size_t cell_index(const double* x) const { return cell_index(cell_of(x)); }
  std::array<int, 3> cell_coordinates(std::size_t c) const
  {
    const std::size_t d0 = std::size_t(dims_[0]), d1 = std::size_t(dims_[1]);
    return {int(c % d0), int((c / d0) % d1), int(c / (d0 * d1))};
  }
  const std::array<int, 3>& dims() const { return dims_; }

  // The positions [first, second) of the points of cells (x0..x1, y, z), a row along the first axis.
  std::pair<Id, Id> row_range(int x0, int x1, int y, int z) const
  {
    const std::size_t row = std::size_t(dims_[0]) * (std::size_t(y) + std::size_t(dims_[1]) * std::size_t(z));
    return {start_[row + std::size_t(x0)], start_[row + std::size_t(x1) + 1]};
  }

  // Calls f(position, squared distance) for every point whose approximate squared distance to x is
  // at most `bound`.
  template <class F>
  void for_each_in_ball(const double* x, double bound, const F& f) const
  {
    if(d_ == 2) for_each_in_ball_d<2>(x, bound, f);
    else for_each_in_ball_d<3>(x, bound, f);
  }

  // Spiral search (Bentley, Weide and Yao): the blocks of cells c0 ± t around the cell c0 of point
  // `position`, t = 0, 1, ..., each new layer offered to `collector` (collector.offer(position,
  // squared distance)) except the rows of cells farther than `collector.cut()`, until the collector
  // is full and every point outside the block is farther than its cut. A row of cells along the
  // first axis is contiguous in `points()`, so each row is one loop.
  template <class Collector>
  void nearest(std::size_t position, Collector& collector) const
  {
    if(d_ == 2) nearest_d<2>(position, collector);
    else nearest_d<3>(position, collector);
  }

private:
  template <int D>
  static double squared_distance(const double* a, const double* b)
  {
    double s = 0;
    for(int k = 0; k < D; ++k) {
      const double t = a[k] - b[k];
      s += t * t;
    }
    return s;
  }

  double relative(const double* x, int k) const { return x[k] - corner_[std::size_t(k)]; }
  // A bound on the rounding of a gap or of a cell boundary from a relative coordinate of magnitude
  // at most |t| (a query far outside the box rounds relative to its own distance).
  double margin(double t) const { return slack_ + 8 * std::numeric_limits<double>::epsilon() * std::abs(t); }

  // A lower bound of the distance from x to the slab of cells [lo, hi] along axis k (unbounded at
  // the borders).
  double axis_gap(const double* x, int k, int lo, int hi) const
  {
    const std::size_t kk = std::size_t(k);
    const double t = relative(x, k);
    if(lo > 0 && t < lo * side_) return (std::max)(0.0, lo * side_ - t - margin(t));
    if(hi < dims_[kk] - 1 && t > (hi + 1) * side_) return (std::max)(0.0, t - (hi + 1) * side_ - margin(t));
    return 0;
  }

  // Offers the points of cells (x0..x1, y, z) to f(position, squared distance).
  template <int D, class F>
  void scan_row(const double* x, int x0, int x1, int y, int z, const F& f) const
  {
    const std::pair<Id, Id> range = row_range(x0, x1, y, z);
    for(std::uint32_t i = range.first; i < range.second; ++i) f(std::size_t(i), squared_distance<D>(x, point(i)));
  }

  template <int D, class F>
  void for_each_in_ball_d(const double* x, double bound, const F& f) const
  {
    const double r = std::sqrt(bound) * (1 + 4 * std::numeric_limits<double>::epsilon());
    std::array<int, 3> lo = {0, 0, 0}, hi = {0, 0, 0};
    for(int k = 0; k < D; ++k) {
      const double t = relative(x, k), m = margin(std::abs(t) + r);
      lo[std::size_t(k)] = coordinate_cell(t - r - m, k);
      hi[std::size_t(k)] = coordinate_cell(t + r + m, k);
    }
    const double slack = 1 - 16 * std::numeric_limits<double>::epsilon();
    for(int z = lo[2]; z <= hi[2]; ++z) {
      const double gz = D > 2 ? axis_gap(x, 2, z, z) : 0.0;
      for(int y = lo[1]; y <= hi[1]; ++y) {
        const double gy = axis_gap(x, 1, y, y);
        if((gy * gy + gz * gz) * slack > bound) continue;
        scan_row<D>(x, lo[0], hi[0], y, z, [&](std::size_t i, double s) { if(s <= bound) f(i, s); });
      }
    }
  }

  template <int D, class Collector>
  void nearest_d(std::size_t position, Collector& collector) const
  {
    const double* x = point(position);
    const std::array<int, 3> c0 = cell_of(x);
    const double slack = 1 - 16 * std::numeric_limits<double>::epsilon();
    const auto offer = [&](std::size_t i, double s) { if(i != position) collector.offer(i, s); };
    std::array<int, 3> plo = c0, phi = c0; // the block visited so far (empty before ring 0)
    for(int ring = 0;; ++ring) {
      bool covers_grid = true;
      std::array<int, 3> lo = {0, 0, 0}, hi = {0, 0, 0};
      for(int k = 0; k < D; ++k) {
        const std::size_t kk = std::size_t(k);
        lo[kk] = (std::max)(0, c0[kk] - ring);
        hi[kk] = (std::min)(dims_[kk] - 1, c0[kk] + ring);
        if(lo[kk] > 0 || hi[kk] < dims_[kk] - 1) covers_grid = false;
      }
      const double cut = collector.cut();
      for(int z = lo[2]; z <= hi[2]; ++z) {
        const double gz = D > 2 ? axis_gap(x, 2, z, z) : 0.0;
        const bool z_inside = ring > 0 && (D < 3 || (z >= plo[2] && z <= phi[2]));
        for(int y = lo[1]; y <= hi[1]; ++y) {
          const double gy = axis_gap(x, 1, y, y);
          const double g2 = gy * gy + gz * gz;
          if(ring > 0 && g2 * slack > cut) continue;
          if(z_inside && y >= plo[1] && y <= phi[1]) {
            // the middle of this row was visited: only its two new ends
            if(lo[0] < plo[0]) {
              const double gx = axis_gap(x, 0, lo[0], plo[0] - 1);
              if((g2 + gx * gx) * slack <= cut) scan_row<D>(x, lo[0], plo[0] - 1, y, z, offer);
            }
            if(hi[0] > phi[0]) {
              const double gx = axis_gap(x, 0, phi[0] + 1, hi[0]);
              if((g2 + gx * gx) * slack <= cut) scan_row<D>(x, phi[0] + 1, hi[0], y, z, offer);
            }
          } else {
            scan_row<D>(x, lo[0], hi[0], y, z, offer);
          }
        }
      }
      plo = lo;
      phi = hi;
      collector.tighten();
      if(covers_grid) return;
      // Every unvisited point lies outside the block of cells lo..hi.
      double gap = std::numeric_limits<double>::infinity();
      for(int k = 0; k < D; ++k) {
        const std::size_t kk = std::size_t(k);
        const double t = relative(x, k);
        if(lo[kk] > 0) gap = (std::min)(gap, t - lo[kk] * side_ - margin(t));
        if(hi[kk] < dims_[kk] - 1) gap = (std::min)(gap, (hi[kk] + 1) * side_ - t - margin(t));
      }
      gap = (std::max)(0.0, gap);
      if(collector.full() && gap * gap * slack > collector.cut()) return;
    }
  }

  int d_;
  double side_, inverse_side_;
  double slack_ = 0;
  double population_ = 0;
  bool complete_ = true;
  std::array<int, 3> dims_;
  std::array<double, 3> corner_;
  Huge_page_vector<std::uint32_t> start_;
  Huge_page_vector<Id> order_;
  Huge_page_vector<double> points_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_POINT_GRID_H
