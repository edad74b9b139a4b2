// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_BOX_HIERARCHY_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_BOX_HIERARCHY_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// A static bounding-box hierarchy over points already sorted along a Hilbert curve: leaves are
// runs of consecutive points, inner nodes form a complete binary tree in heap layout. Building it
// is a linear pass; the Hilbert order keeps the boxes tight enough for the small, local ball
// queries of the lune confirmation. Boxes enclose the exact coordinates (`to_interval`), so a
// query for an enclosing box of a region never misses a point of the region.
template <int D>
class Box_hierarchy
{
public:
  typedef std::array<double, D> Coords;
  struct Box { Coords lo, hi; };
  // A ball, given with an enclosing box; `use_ball` is false when the radius is outside the
  // range where squared distances are safe, and the box alone is then the query.
  struct Query { Box box; Coords centre; double squared_radius; bool use_ball; };

  // `ids[k]` is the k-th point in Hilbert order, `coords(id)` returns an enclosing box of its
  // coordinates as a pair of Coords.
  template <class Ids, class Coordinate_intervals>
  Box_hierarchy(const Ids& ids, const Coordinate_intervals& coords)
    : ids_(ids.begin(), ids.end())
  {
    const std::size_t n = ids_.size();
    leaf_lo_.resize(n); leaf_hi_.resize(n);
    for(std::size_t k = 0; k < n; ++k) {
      const auto c = coords(ids_[k]);
      leaf_lo_[k] = c.first; leaf_hi_[k] = c.second;
    }
    const std::size_t leaves = (n + leaf_size - 1) / leaf_size;
    first_leaf_ = 1;
    while(first_leaf_ < leaves) first_leaf_ *= 2;
    boxes_.assign(2 * first_leaf_, empty_box());
    for(std::size_t l = 0; l < leaves; ++l) {
      Box& b = boxes_[first_leaf_ + l];
      for(std::size_t k = l * leaf_size; k < (std::min)(n, (l + 1) * leaf_size); ++k)
        grow(b, leaf_lo_[k], leaf_hi_[k]);
    }
    for(std::size_t node = first_leaf_ - 1; node >= 1; --node) {
      boxes_[node] = boxes_[2 * node];
      grow(boxes_[node], boxes_[2 * node + 1].lo, boxes_[2 * node + 1].hi);
    }
  }

  // Calls `visit(id)` for every point whose box meets `query`, until `visit` returns true.
  // Returns whether some call returned true.
  template <class Visitor>
  bool find_any(const Query& query, Visitor&& visit) const
  {
    if(ids_.empty()) return false;
    std::size_t stack[64 * 2];
    int top = 0;
    stack[top++] = 1;
    while(top > 0) {
      const std::size_t node = stack[--top];
      if(!meets(boxes_[node].lo, boxes_[node].hi, query)) continue;
      if(node >= first_leaf_) {
        const std::size_t l = node - first_leaf_;
        const std::size_t end = (std::min)(ids_.size(), (l + 1) * leaf_size);
        for(std::size_t k = l * leaf_size; k < end; ++k)
          if(meets(leaf_lo_[k], leaf_hi_[k], query) && visit(ids_[k]))
            return true;
      } else {
        stack[top++] = 2 * node + 1;
        stack[top++] = 2 * node;
      }
    }
    return false;
  }

private:
  static constexpr std::size_t leaf_size = 8;

  static Box empty_box()
  {
    Box b;
    b.lo.fill(std::numeric_limits<double>::infinity());
    b.hi.fill(-std::numeric_limits<double>::infinity());
    return b;
  }
  static void grow(Box& b, const Coords& lo, const Coords& hi)
  {
    for(int i = 0; i < D; ++i) {
      b.lo[i] = (std::min)(b.lo[i], lo[i]);
      b.hi[i] = (std::max)(b.hi[i], hi[i]);
    }
  }
  static bool overlaps(const Coords& lo, const Coords& hi, const Box& q)
  {
    for(int i = 0; i < D; ++i)
      if(hi[i] < q.lo[i] || lo[i] > q.hi[i]) return false;
    return true;
  }
  // Whether the box [lo, hi] may meet the query ball: the box test is exact on the enclosing
  // box; the distance test errs by a few ulps, far less than the 1e-9 relative slack.
  static bool meets(const Coords& lo, const Coords& hi, const Query& q)
  {
    if(!overlaps(lo, hi, q.box)) return false;
    if(!q.use_ball) return true;
    double squared_distance = 0;
    for(int i = 0; i < D; ++i) {
      const double d = (std::max)({0.0, lo[i] - q.centre[i], q.centre[i] - hi[i]});
      squared_distance += d * d;
    }
    return squared_distance <= q.squared_radius * (1 + 1e-9);
  }

  std::vector<std::uint32_t> ids_;
  std::vector<Coords> leaf_lo_, leaf_hi_;
  std::vector<Box> boxes_;
  std::size_t first_leaf_ = 1;
};

// A query ball (and its box) that surely contains the ball centred at the midpoint of `pq` with
// radius `radius_factor * |pq|`, computed in floating point with enough slack for every rounding
// step (relative 1e-12 plus the rounding of the centre), from enclosing intervals of the coordinates.
// The β-lune lies in the ball of radius sqrt(2β-1)/2 · |pq| around the midpoint.
template <int D>
typename Box_hierarchy<D>::Query
query_of_midpoint_ball(const std::array<double, D>& p_lo, const std::array<double, D>& p_hi,
                               const std::array<double, D>& q_lo, const std::array<double, D>& q_hi,
                               double radius_factor)
{
  typename Box_hierarchy<D>::Query query;
  typename Box_hierarchy<D>::Box& box = query.box;
  double sum = 0, max_diff = 0, max_slack = 0;
  for(int i = 0; i < D; ++i) {
    const double lo = (std::min)(p_lo[i], q_lo[i]), hi = (std::max)(p_hi[i], q_hi[i]);
    const double diff = hi - lo; // >= |p_i - q_i|, up to one rounding
    sum += diff * diff;
    max_diff = (std::max)(max_diff, diff);
  }
  double length;
  if(max_diff > 1e-140 && max_diff < 1e140)
    length = std::sqrt(sum);
  else // squares would under- or overflow: |pq| <= sqrt(D) max |p_i - q_i|
    length = std::sqrt(double(D)) * max_diff;
  const double radius = radius_factor * length * (1 + 1e-12);
  for(int i = 0; i < D; ++i) {
    const double lo = (std::min)(p_lo[i], q_lo[i]), hi = (std::max)(p_hi[i], q_hi[i]);
    const double centre = 0.5 * lo + 0.5 * hi;
    const double slack = radius + 1e-15 * (std::fabs(lo) + std::fabs(hi) + radius)
                         + 4 * std::numeric_limits<double>::denorm_min();
    box.lo[i] = centre - slack;
    box.hi[i] = centre + slack;
    query.centre[i] = centre;
    max_slack = (std::max)(max_slack, slack);
  }
  query.use_ball = max_slack > 1e-140 && max_slack < 1e140;
  query.squared_radius = max_slack * max_slack;
  return query;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_BOX_HIERARCHY_H
