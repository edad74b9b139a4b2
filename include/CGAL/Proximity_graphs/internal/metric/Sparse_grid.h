// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_SPARSE_GRID_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_SPARSE_GRID_H

#include <CGAL/Proximity_graphs/internal/platform/Memory_hints.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The occupied cells of an unbounded grid of cubic cells of width `side`, d = 2 or 3, for point
// sets too clustered for a dense grid (half of the points in a tiny cube, say): only the cells that
// hold points exist. The points are stored sorted by cell, on (z, y, x), so that each row of cells
// along the first axis is contiguous; a hash table finds a row from (y, z).
class Sparse_grid
{
public:
  typedef std::uint32_t Id;
  typedef std::int32_t Index;
  struct Cell
  {
    std::array<Index, 3> c; // x, y, z (z = 0 in 2D)
    Id begin, end;          // the positions of its points
  };

  // Whether cells of width `side` over a box of the given extents keep their integer coordinates
  // below 2^30 along every axis (so that they fit `Index` and `floor((x - corner) / side)` is off
  // by at most 2^-22 of a cell: x - corner is rounded by at most 2^-53 of the extent).
  static bool fits(int d, const std::vector<double>& extent, double side)
  {
    for(int k = 0; k < d; ++k)
      if(!(extent[std::size_t(k)] / side < 1073741824.0)) return false;
    return side > 0;
  }

  // The grid of the points 0..n-1, whose coordinates are `coordinate(i, k)`, in a box whose lower
  // corner is `corner`.
  template <class Coordinate>
  Sparse_grid(int d, std::size_t n, const Coordinate& coordinate, const std::vector<double>& corner, double side)
    : d_(d), side_(side), inverse_side_(1 / side)
  {
    struct Entry
    {
      std::array<Index, 3> c;
      Id id;
    };
    Huge_page_vector<Entry> entries(n);
    for(std::size_t i = 0; i < n; ++i) {
      entries[i].c = {0, 0, 0};
      for(int k = 0; k < d_; ++k)
        entries[i].c[std::size_t(k)] = Index(std::floor((coordinate(i, k) - corner[std::size_t(k)]) * inverse_side_));
      entries[i].id = Id(i);
    }
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
      if(a.c[2] != b.c[2]) return a.c[2] < b.c[2];
      if(a.c[1] != b.c[1]) return a.c[1] < b.c[1];
      if(a.c[0] != b.c[0]) return a.c[0] < b.c[0];
      return a.id < b.id;
    });
    std::size_t cells = 0;
    for(std::size_t j = 0; j < n; ++j) cells += j == 0 || entries[j].c != entries[j - 1].c;
    cells_.reserve(cells);
    order_.resize(n);
    points_.resize(n * std::size_t(d_));
    for(std::size_t j = 0; j < n; ++j) {
      order_[j] = entries[j].id;
      for(int k = 0; k < d_; ++k) points_[j * std::size_t(d_) + std::size_t(k)] = coordinate(entries[j].id, k);
      if(j == 0 || entries[j].c != entries[j - 1].c) cells_.push_back({entries[j].c, Id(j), Id(j)});
      cells_.back().end = Id(j + 1);
    }
    // rows: runs of cells with the same (y, z), in a table of twice their number of slots
    std::size_t rows = 0;
    for(std::size_t c = 0; c < cells_.size(); ++c) rows += c == 0 || !same_row(cells_[c], cells_[c - 1]);
    std::size_t slots = 16;
    while(slots < 2 * rows) slots *= 2;
    mask_ = slots - 1;
    table_.assign(slots, Row{0, 0, empty, empty});
    std::size_t s = 0; // the slot of the row of cell c
    for(std::size_t c = 0; c < cells_.size(); ++c) {
      if(c == 0 || !same_row(cells_[c], cells_[c - 1])) {
        s = slot_of_row(cells_[c].c[1], cells_[c].c[2]); // a new row: its empty slot
        table_[s] = Row{cells_[c].c[1], cells_[c].c[2], Id(c), Id(c)};
      }
      table_[s].last = Id(c);
    }
  }

  int dimension() const { return d_; }
  double side() const { return side_; }
  const Huge_page_vector<Id>& order() const { return order_; } // position -> index of the point given
  const Huge_page_vector<double>& points() const { return points_; }
  const double* point(std::size_t position) const { return points_.data() + position * std::size_t(d_); }
  const Huge_page_vector<Cell>& cells() const { return cells_; }

  // The positions [first, second) of the points of the cells (x0..x1, y, z); empty if there are none.
  std::pair<Id, Id> row_range(Index x0, Index x1, Index y, Index z) const
  {
    const std::size_t s = slot_of_row(y, z);
    if(table_[s].first == empty) return {0, 0};
    const Cell* first = cells_.data() + table_[s].first;
    const Cell* last = cells_.data() + table_[s].last + 1;
    const Cell* lo = std::lower_bound(first, last, x0, [](const Cell& c, Index x) { return c.c[0] < x; });
    const Cell* hi = std::upper_bound(lo, last, x1, [](Index x, const Cell& c) { return x < c.c[0]; });
    if(lo == hi) return {0, 0};
    return {lo->begin, (hi - 1)->end};
  }

private:
  static constexpr Id empty = 0xffffffffu;
  struct Row
  {
    Index y, z;
    Id first, last; // its cells, an index range of `cells_` (both included)
  };

  static bool same_row(const Cell& a, const Cell& b) { return a.c[1] == b.c[1] && a.c[2] == b.c[2]; }
  std::size_t hash(Index y, Index z) const
  {
    std::uint64_t h = (std::uint64_t(y) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(z) * 0xC2B2AE3D27D4EB4Full);
    h ^= h >> 29;
    return std::size_t(h) & mask_;
  }
  // The slot of row (y, z), or the empty slot where it would be.
  std::size_t slot_of_row(Index y, Index z) const
  {
    std::size_t s = hash(y, z);
    while(table_[s].first != empty && (table_[s].y != y || table_[s].z != z)) s = (s + 1) & mask_;
    return s;
  }

  int d_;
  double side_, inverse_side_;
  Huge_page_vector<Id> order_;
  Huge_page_vector<double> points_;
  Huge_page_vector<Cell> cells_;
  Huge_page_vector<Row> table_;
  std::size_t mask_ = 0;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_SPARSE_GRID_H
