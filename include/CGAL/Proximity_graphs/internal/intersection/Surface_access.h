// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_SURFACE_ACCESS_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_SURFACE_ACCESS_H

#include <CGAL/Proximity_graphs/Point_set_surface_3.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// What the intersection reads of a surface beyond its public interface: the cloud's graph, its
// kd-tree with the prefix sums that draw points from a box, and the scaling of its coordinates.
// The graph's vertices are the surface's internal positions (see `Point_set_surface_3`).
template <class Kernel>
class Surface_intersection_access
{
public:
  typedef Point_set_surface_3<Kernel> Surface;
  typedef typename Kernel::Point_3 Point_3;

  explicit Surface_intersection_access(const Surface& s) : s_(s) {}

  const Surface& surface() const { return s_; }
  const Cloud_graph& graph() const { return s_.graph_; }
  // lengths between the input's units and the graph's
  double inner(double v) const { return s_.inner(v); }
  double outer(double v) const { return s_.outer(v); }
  Point_3 point(std::size_t v) const { return s_.point_at(v); }
  std::size_t input_index(std::size_t v) const { return s_.input_index(v); }
  // how far beyond its cloud a surface's function is followed: its largest support
  double margin() const { return s_.margin_; }
  // the cloud's box: minima, then maxima
  const std::array<double, 6>& box() const { return s_.box_; }

  // Calls piece(begin, end) on ranges of kd-tree positions that together hold the cloud points in
  // the box [lo, hi] (input units).
  template <class Piece>
  void for_each_piece_in_box(const double* lo, const double* hi, const Piece& piece) const
  {
    const double l[3] = {s_.inner(lo[0]), s_.inner(lo[1]), s_.inner(lo[2])};
    const double h[3] = {s_.inner(hi[0]), s_.inner(hi[1]), s_.inner(hi[2])};
    s_.tree_->for_each_piece_in_box(l, h, piece);
  }
  // Calls f(v, d) for the cloud points v at a distance d in [inner, outer] (the graph's units) of
  // point c, the members of groups of coincident points included.
  template <class F>
  void for_each_in_shell(std::size_t c, double inner, double outer, const F& f) const
  {
    const double in2 = inner > 0 ? inner * inner : 0.0;
    s_.tree_->for_each_in_shell(s_.graph_.at(c), in2, outer * outer, [&](std::size_t position, double d2) {
      f(std::size_t(s_.tree_->order()[position]), std::sqrt(d2));
    });
  }
  // the point at a kd-tree position
  std::size_t vertex_at(std::size_t position) const { return s_.tree_->order()[position]; }
  // prefix sums by kd-tree position of the sites that may be drawn (each distinct point that is not
  // isolated counts 1) and of their areas
  const std::vector<std::uint32_t>& site_prefix() const { return s_.site_prefix_; }
  const std::vector<double>& area_prefix() const { return s_.area_prefix_; }

private:
  const Surface& s_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_SURFACE_ACCESS_H
