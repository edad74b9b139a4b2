// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_GEODESIC_SEARCH_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_GEODESIC_SEARCH_H

#include <CGAL/Proximity_graphs/internal/algorithms/Hop_weighted_dijkstra.h>
#include <CGAL/Proximity_graphs/internal/surface/Cloud_graph.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// Where a location sits on the cloud's graph (manual, section "What the Graph Does"): the point
// the weights are measured from (the foot of the location on the tangent plane of its nearest cloud
// point p1*), p1*, the other end p2* of the edge at p1* nearest to that foot, and the closest point
// p^ of that edge, `along` the edge from p1*.
struct Geodesic_source
{
  double anchor[3] = {0, 0, 0};
  std::size_t first = 0, second = 0;  // p1* and p2*
  double along = 0;                   // |p^ - p1*| / |p2* - p1*|
  double to_first = 0, to_second = 0; // |p^ - p1*|, |p^ - p2*|
};

// A geodesic search's memory, one per thread and reused by every search of that thread, so that a
// search allocates nothing once its buffers have grown: the record of each vertex seen is found
// through a stamp per vertex of the cloud (no hashing, no scan of the seen ones), and the queue's
// heap is kept. A search starts a new generation of stamps instead of clearing them.
class Geodesic_scratch
{
public:
  // prepares a search over vertices 0 .. n - 1
  void begin(std::size_t n)
  {
    if(stamp_.size() < n) {
      stamp_.assign(n, 0);
      slot_.resize(n);
      generation_ = 0;
    }
    if(++generation_ == 0) { // after 2^32 searches: the stamps start again
      std::fill(stamp_.begin(), stamp_.end(), 0);
      generation_ = 1;
    }
    record_.clear();
  }
  Hop_record* find(std::size_t v) { return stamp_[v] == generation_ ? &record_[slot_[v]] : nullptr; }
  Hop_record* insert(std::size_t v)
  {
    stamp_[v] = generation_;
    slot_[v] = std::uint32_t(record_.size());
    record_.emplace_back();
    return &record_.back();
  }
  std::vector<Hop_queue_entry>& heap() { return heap_; }

  // the calling thread's scratch
  static Geodesic_scratch& of_this_thread()
  {
    static thread_local Geodesic_scratch scratch;
    return scratch;
  }

private:
  std::vector<std::uint32_t> stamp_, slot_;
  std::uint32_t generation_ = 0;
  std::vector<Hop_record> record_;
  std::vector<Hop_queue_entry> heap_;
};

// How much longer than the straight distance the graph path to a cloud point may be before it, and
// not the straight distance, sets the point's weight (manual, section "What the Graph Does"): on one
// sheet the paths of the r-SIG stay well below twice the straight distance, so there the weights
// are the Euclidean ones of the anchor; across a gap the path runs around it and the weight fades.
constexpr double geodesic_path_factor = 2;

// Calls add(i, d) for every cloud point i with d = max(|anchor - p_i|, P_i / 2) - |anchor - p^| within
// `support` (d at least 0), P_i the length of the shortest graph path from the anchor to p_i that
// enters the graph at p1* or p2* (|anchor - p1*| + path from p1*, or the same from p2*) and whose
// vertices all lie within the support (widened by |anchor - p^|) of the anchor: one Dijkstra search
// from a virtual source joined to p1* and p2*, over the vertices of that ball, cut where the path
// exceeds twice the widened support (d is then beyond the support). The points are reached by
// increasing path length.
template <class Add>
void geodesic_neighbors(const Cloud_graph& graph, const Geodesic_source& loc, double support, const Add& add)
{
  Geodesic_scratch& scratch = Geodesic_scratch::of_this_thread();
  const std::size_t n = graph.size(), virtual_source = n;
  scratch.begin(n + 1);
  const double* x = loc.anchor;
  // The kernel's argument is that distance less the anchor's distance to p^ (a point of the graph):
  // where the anchor lies in a gap of the sampling, the weights reach as far past the gap as they
  // would from p^, instead of leaving a handful of points in the support.
  const double* h1 = graph.at(loc.first);
  const double* h2 = graph.at(loc.second);
  double gap2 = 0;
  for(int k = 0; k < 3; ++k) {
    const double h = h1[k] + loc.along * (h2[k] - h1[k]);
    gap2 += (x[k] - h) * (x[k] - h);
  }
  const double gap = std::sqrt(gap2);
  support += gap;
  const double support2 = support * support;
  const auto straight2 = [&](std::size_t v) { return Cloud_graph::squared_distance(x, graph.at(v)); };
  const double first_offset = std::sqrt(straight2(loc.first)), second_offset = std::sqrt(straight2(loc.second));
  hop_weighted_dijkstra(
    virtual_source, scratch,
    [&](std::size_t v, const auto& f) {
      if(v == virtual_source) {
        f(loc.first, first_offset);
        if(loc.second != loc.first) f(loc.second, second_offset);
        return;
      }
      for(std::size_t k = graph.edges_begin(v); k < graph.edges_end(v); ++k) {
        const std::size_t w = graph.neighbor(k);
        if(straight2(w) <= support2) f(w, graph.length(k));
      }
    },
    [&](double length) { return !(length > geodesic_path_factor * support); },
    [&](std::size_t v, const Hop_reach& reach) {
      if(v == virtual_source) return;
      const double d = (std::max)(std::sqrt(straight2(v)), reach.length / geodesic_path_factor);
      if(d <= support)
        for(std::size_t member : graph.members(v)) add(member, (std::max)(0.0, d - gap));
    },
    scratch.heap());
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_GEODESIC_SEARCH_H
