// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_POINT_KD_TREE_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_POINT_KD_TREE_H

#include <CGAL/Proximity_graphs/internal/arithmetic/Approximate_frame.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// A kd-tree over approximate coordinates in any dimension: median splits of the widest side of each
// node's bounding box, buckets of at most 8 points, the points stored in leaf order (a point's
// position in the tree is its position in `points()`). Depth O(log n) whatever the distribution,
// which is what makes it the structure for clustered input and higher dimensions.
class Point_kd_tree
{
public:
  typedef std::uint32_t Id;
  static constexpr std::size_t bucket_size = 8;

  // The tree of the points 0..m-1 with coordinates `coordinate(i, k)`, their ids their indices.
  template <class Coordinate>
  static std::unique_ptr<Point_kd_tree> of_points(int d, std::size_t m, const Coordinate& coordinate)
  {
    std::vector<double> coordinates(m * std::size_t(d));
    for(std::size_t i = 0; i < m; ++i)
      for(int k = 0; k < d; ++k) coordinates[i * std::size_t(d) + std::size_t(k)] = coordinate(i, k);
    std::vector<Id> ids(m);
    for(std::size_t i = 0; i < m; ++i) ids[i] = Id(i);
    return std::make_unique<Point_kd_tree>(d, coordinates, ids);
  }

  Point_kd_tree(int d, const std::vector<double>& coordinates, const std::vector<Id>& ids)
    : d_(d), order_(ids)
  {
    if(order_.empty()) return;
    nodes_.reserve(2 * (order_.size() / bucket_size + 1));
    std::vector<std::size_t> stack;
    nodes_.push_back(Node{0, std::uint32_t(order_.size()), -1, -1});
    stack.push_back(0);
    std::vector<double> lo(static_cast<std::size_t>(d_)), hi(static_cast<std::size_t>(d_));
    while(!stack.empty()) {
      const std::size_t n = stack.back();
      stack.pop_back();
      const std::uint32_t begin = nodes_[n].begin, end = nodes_[n].end;
      std::fill(lo.begin(), lo.end(), std::numeric_limits<double>::infinity());
      std::fill(hi.begin(), hi.end(), -std::numeric_limits<double>::infinity());
      for(std::uint32_t i = begin; i < end; ++i)
        for(int k = 0; k < d_; ++k) {
          const double x = coordinates[std::size_t(order_[i]) * std::size_t(d_) + std::size_t(k)];
          lo[std::size_t(k)] = (std::min)(lo[std::size_t(k)], x);
          hi[std::size_t(k)] = (std::max)(hi[std::size_t(k)], x);
        }
      if(box_.size() < (n + 1) * 2 * std::size_t(d_)) box_.resize((n + 1) * 2 * std::size_t(d_));
      std::copy(lo.begin(), lo.end(), box_.begin() + std::ptrdiff_t(n * 2 * std::size_t(d_)));
      std::copy(hi.begin(), hi.end(), box_.begin() + std::ptrdiff_t(n * 2 * std::size_t(d_) + std::size_t(d_)));
      int split = 0;
      for(int k = 1; k < d_; ++k)
        if(hi[std::size_t(k)] - lo[std::size_t(k)] > hi[std::size_t(split)] - lo[std::size_t(split)]) split = k;
      if(end - begin <= bucket_size || !(hi[std::size_t(split)] > lo[std::size_t(split)])) continue; // leaf
      const std::uint32_t middle = begin + (end - begin) / 2;
      std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end, [&](Id a, Id b) {
        return coordinates[std::size_t(a) * std::size_t(d_) + std::size_t(split)] <
               coordinates[std::size_t(b) * std::size_t(d_) + std::size_t(split)];
      });
      const int left = int(nodes_.size());
      nodes_[n].left = left;
      nodes_[n].right = left + 1;
      nodes_.push_back(Node{begin, middle, -1, -1});
      nodes_.push_back(Node{middle, end, -1, -1});
      stack.push_back(std::size_t(left));
      stack.push_back(std::size_t(left + 1));
    }
    box_.resize(nodes_.size() * 2 * std::size_t(d_));
    points_.resize(order_.size() * std::size_t(d_));
    for(std::size_t i = 0; i < order_.size(); ++i)
      std::copy_n(coordinates.data() + std::size_t(order_[i]) * std::size_t(d_), d_, points_.data() + i * std::size_t(d_));
  }

  int dimension() const { return d_; }
  std::size_t size() const { return order_.size(); }
  const std::vector<double>& points() const { return points_; }
  const std::vector<Id>& order() const { return order_; } // tree position -> caller's id
  const double* point(std::size_t position) const { return points_.data() + position * std::size_t(d_); }

  // Calls f(position, squared distance) for every point whose approximate squared distance to x is
  // at most `bound`.
  template <class F>
  void for_each_in_ball(const double* x, double bound, const F& f) const
  {
    for_each_in_shell(x, 0.0, bound, f);
  }

  // Calls f(position, squared distance) for every point whose approximate squared distance to x
  // lies in [inner, outer]: nodes wholly nearer than the inner bound are skipped like those beyond
  // the outer one, so a thin shell costs its own points, not the ball's.
  template <class F>
  void for_each_in_shell(const double* x, double inner, double outer, const F& f) const
  {
    if(nodes_.empty()) return;
    std::size_t stack[128];
    std::size_t top = 0;
    stack[top++] = 0;
    while(top > 0) {
      const std::size_t n = stack[--top];
      const Node& node = nodes_[n];
      if(squared_distance_to_box(x, n) > outer || (inner > 0 && farthest_squared_distance_in_box(x, n) < inner)) continue;
      if(node.left < 0) {
        for(std::uint32_t i = node.begin; i < node.end; ++i) {
          const double s = squared_distance(x, point(i));
          if(s <= outer && (inner <= 0 || s >= inner)) f(std::size_t(i), s);
        }
      } else {
        stack[top++] = std::size_t(node.left);
        stack[top++] = std::size_t(node.right);
      }
    }
  }

  // Whether f(position, squared distance) holds for some point within approximate squared distance
  // `bound` of x; stops at the first.
  template <class F>
  bool any_in_ball(const double* x, double bound, const F& f) const
  {
    if(nodes_.empty()) return false;
    std::size_t stack[128];
    std::size_t top = 0;
    stack[top++] = 0;
    while(top > 0) {
      const std::size_t n = stack[--top];
      const Node& node = nodes_[n];
      if(squared_distance_to_box(x, n) > bound) continue;
      if(node.left < 0) {
        for(std::uint32_t i = node.begin; i < node.end; ++i) {
          const double s = squared_distance(x, point(i));
          if(s <= bound && f(std::size_t(i), s)) return true;
        }
      } else {
        stack[top++] = std::size_t(node.left);
        stack[top++] = std::size_t(node.right);
      }
    }
    return false;
  }

  // Visits the nodes nearest to x first (by the distance of their boxes), except those for which
  // skip(lo, hi) holds (lo, hi: the node's box), calling leaf(begin, end) on the positions of each
  // leaf reached. skip() is asked again when a node is taken from the queue, so that it can use
  // what earlier leaves taught it.
  template <class Skip, class Leaf>
  void nearest_first(const double* x, const Skip& skip, const Leaf& leaf) const
  {
    if(nodes_.empty()) return;
    typedef std::pair<double, std::size_t> Entry;
    std::vector<Entry> heap;
    heap.emplace_back(0.0, 0);
    const auto farther = [](const Entry& a, const Entry& b) { return a.first > b.first; };
    while(!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), farther);
      const std::size_t n = heap.back().second;
      heap.pop_back();
      const double* lo = box_.data() + n * 2 * std::size_t(d_);
      if(skip(lo, lo + d_)) continue;
      const Node& node = nodes_[n];
      if(node.left < 0) {
        leaf(std::size_t(node.begin), std::size_t(node.end));
        continue;
      }
      for(int child : {node.left, node.right}) {
        heap.emplace_back(squared_distance_to_box(x, std::size_t(child)), std::size_t(child));
        std::push_heap(heap.begin(), heap.end(), farther);
      }
    }
  }

  // Calls piece(begin, end) on position ranges that together hold exactly the points inside the
  // closed box [lo, hi]: a node whose box lies inside is one range (its subtree, without visiting
  // its points), a point of a leaf that straddles the box's side a range of its own. So the points
  // in a box are counted and drawn at random without enumerating them.
  template <class Piece>
  void for_each_piece_in_box(const double* lo, const double* hi, const Piece& piece) const
  {
    if(nodes_.empty()) return;
    std::size_t stack[128];
    std::size_t top = 0;
    stack[top++] = 0;
    const auto inside = [&](const double* a, const double* b) {
      for(int k = 0; k < d_; ++k)
        if(a[k] < lo[k] || b[k] > hi[k]) return false;
      return true;
    };
    while(top > 0) {
      const std::size_t n = stack[--top];
      const Node& node = nodes_[n];
      const double* blo = box_.data() + n * 2 * std::size_t(d_);
      const double* bhi = blo + d_;
      bool meets = true;
      for(int k = 0; k < d_; ++k) meets = meets && blo[k] <= hi[k] && bhi[k] >= lo[k];
      if(!meets) continue;
      if(inside(blo, bhi)) {
        piece(std::size_t(node.begin), std::size_t(node.end));
      } else if(node.left < 0) {
        for(std::uint32_t i = node.begin; i < node.end; ++i)
          if(inside(point(i), point(i))) piece(std::size_t(i), std::size_t(i) + 1);
      } else {
        stack[top++] = std::size_t(node.left);
        stack[top++] = std::size_t(node.right);
      }
    }
  }

  // Offers to `collector` every point other than `position` that may be among its nearest:
  // depth first, nearer child first, skipping nodes farther than `collector.cut()`.
  template <class Collector>
  void nearest(std::size_t position, Collector& collector) const
  {
    if(nodes_.empty()) return;
    nearest(0, point(position), position, collector);
    collector.tighten();
  }

private:
  struct Node
  {
    std::uint32_t begin, end;
    int left, right; // children, -1 for a leaf
  };

  template <class Collector>
  void nearest(std::size_t n, const double* x, std::size_t self, Collector& collector) const
  {
    const Node& node = nodes_[n];
    if(node.left < 0) {
      for(std::uint32_t i = node.begin; i < node.end; ++i)
        if(i != self) collector.offer(std::size_t(i), squared_distance(x, point(i)));
      collector.tighten();
      return;
    }
    const double dl = squared_distance_to_box(x, std::size_t(node.left));
    const double dr = squared_distance_to_box(x, std::size_t(node.right));
    const std::size_t first = dl <= dr ? std::size_t(node.left) : std::size_t(node.right);
    const std::size_t second = dl <= dr ? std::size_t(node.right) : std::size_t(node.left);
    if((std::min)(dl, dr) <= collector.cut()) nearest(first, x, self, collector);
    if((std::max)(dl, dr) <= collector.cut()) nearest(second, x, self, collector);
  }

  double squared_distance_to_box(const double* x, std::size_t n) const
  {
    const double* lo = box_.data() + n * 2 * std::size_t(d_);
    const double* hi = lo + d_;
    double s = 0;
    for(int k = 0; k < d_; ++k) {
      const double g = x[k] < lo[k] ? lo[k] - x[k] : (x[k] > hi[k] ? x[k] - hi[k] : 0.0);
      s += g * g;
    }
    return s * (1 - 16 * std::numeric_limits<double>::epsilon());
  }

  // an upper bound of the squared distance from x to the points of node n (its box's farthest corner)
  double farthest_squared_distance_in_box(const double* x, std::size_t n) const
  {
    const double* lo = box_.data() + n * 2 * std::size_t(d_);
    const double* hi = lo + d_;
    double s = 0;
    for(int k = 0; k < d_; ++k) {
      const double g = (std::max)(std::abs(x[k] - lo[k]), std::abs(hi[k] - x[k]));
      s += g * g;
    }
    return s * (1 + 16 * std::numeric_limits<double>::epsilon());
  }

  double squared_distance(const double* a, const double* b) const { return squared_distance_of(a, b, d_); }

  int d_;
  std::vector<Id> order_;
  std::vector<Node> nodes_;
  std::vector<double> box_;
  std::vector<double> points_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_POINT_KD_TREE_H
