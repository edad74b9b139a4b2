// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_GEODESIC_SEARCH_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_GEODESIC_SEARCH_H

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
};

// What a geodesic search knows of a cloud point it has seen: its squared straight distance to the
// anchor, whether that is within the search's ball, the shortest path length found so far, and
// whether it waits in the queue.
struct Geodesic_record
{
  double straight2;
  double path;
  bool inside;
  bool queued;
};

// A geodesic search's memory, one per thread and reused by every search of that thread, so that a
// search allocates nothing once its buffers have grown: the record of each point seen is found
// through a stamp per point of the cloud (no hashing, no scan of the seen ones), and the queue is
// kept. A search starts a new generation of stamps instead of clearing them.
class Geodesic_scratch
{
public:
  // prepares a search over points 0 .. n - 1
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
    vertex_of_.clear();
    queue_.clear();
  }
  // the record of point v, nullptr if it was not seen
  Geodesic_record* find(std::size_t v) { return stamp_[v] == generation_ ? &record_[slot_[v]] : nullptr; }
  Geodesic_record* insert(std::size_t v)
  {
    stamp_[v] = generation_;
    slot_[v] = std::uint32_t(record_.size());
    record_.emplace_back();
    vertex_of_.push_back(std::uint32_t(v));
    return &record_.back();
  }
  // the points seen, in the order seen, and their records
  std::size_t seen() const { return record_.size(); }
  std::size_t vertex(std::size_t k) const { return vertex_of_[k]; }
  const Geodesic_record& record(std::size_t k) const { return record_[k]; }
  std::vector<std::uint32_t>& queue() { return queue_; }

  // the calling thread's scratch
  static Geodesic_scratch& of_this_thread()
  {
    static thread_local Geodesic_scratch scratch;
    return scratch;
  }

private:
  std::vector<std::uint32_t> stamp_, slot_;
  std::uint32_t generation_ = 0;
  std::vector<Geodesic_record> record_;
  std::vector<std::uint32_t> vertex_of_;
  std::vector<std::uint32_t> queue_;
};

// How much longer than the straight distance the graph path to a cloud point may be before it, and
// not the straight distance, sets the point's weight (manual, section "What the Graph Does"): on one
// sheet the paths of the r-SIG stay well below twice the straight distance, so there the weights
// are the Euclidean ones of the anchor; across a gap the path runs around it and the weight fades.
constexpr double geodesic_path_factor = 2;

// Calls add(i, d) for every cloud point i with d = max(|anchor - p_i|, P_i / 2) - |anchor - p^| within
// `support` (d at least 0), P_i the length of the
// shortest graph path from the anchor to p_i that enters the graph at p1* or p2* (|anchor - p1*| +
// path from p1*, or the same from p2*) and whose points all lie within the support, widened by
// |anchor - p^|, of the anchor; paths longer than twice the widened support are not followed (d is then beyond
// the support).
template <class Add>
void geodesic_neighbors(const Cloud_graph& graph, const Geodesic_source& loc, double support, const Add& add)
{
  Geodesic_scratch& scratch = Geodesic_scratch::of_this_thread();
  scratch.begin(graph.size());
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
  const double limit = geodesic_path_factor * support;
  // The shortest paths by label correction: a first-in first-out queue, a point queued again when
  // a shorter path reaches it. The lengths are the exact shortest ones (those of Dijkstra's
  // algorithm); on these small near-planar neighbourhoods the queue's order finds nearly all of
  // them at the first visit, and no priority queue is needed.
  std::vector<std::uint32_t>& queue = scratch.queue();
  const auto reach = [&](std::size_t w, double path) {
    if(path > limit) return;
    Geodesic_record* r = scratch.find(w);
    if(r == nullptr) {
      r = scratch.insert(w);
      r->straight2 = Cloud_graph::squared_distance(x, graph.at(w));
      r->inside = r->straight2 <= support2;
      r->path = path;
      r->queued = r->inside;
      if(r->inside) queue.push_back(std::uint32_t(w));
      return;
    }
    if(!r->inside || !(path < r->path)) return;
    r->path = path;
    if(!r->queued) {
      r->queued = true;
      queue.push_back(std::uint32_t(w));
    }
  };
  reach(loc.first, std::sqrt(Cloud_graph::squared_distance(x, graph.at(loc.first))));
  if(loc.second != loc.first) reach(loc.second, std::sqrt(Cloud_graph::squared_distance(x, graph.at(loc.second))));
  // p1* and p2* start the paths even when they lie outside the ball
  for(const std::size_t seed : {loc.first, loc.second})
    if(Geodesic_record* r = scratch.find(seed); r != nullptr && !r->inside) {
      r->inside = r->queued = true;
      queue.push_back(std::uint32_t(seed));
    }
  for(std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t v = queue[head];
    Geodesic_record* r = scratch.find(v);
    r->queued = false;
    const double path = r->path;
    for(std::size_t k = graph.edges_begin(v); k < graph.edges_end(v); ++k) reach(graph.neighbor(k), path + graph.length(k));
  }
  for(std::size_t k = 0; k < scratch.seen(); ++k) {
    const Geodesic_record& r = scratch.record(k);
    if(!r.inside) continue;
    const double d = (std::max)(std::sqrt(r.straight2), r.path / geodesic_path_factor);
    if(d <= support)
      for(std::size_t member : graph.members(scratch.vertex(k))) add(member, (std::max)(0.0, d - gap));
  }
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_GEODESIC_SEARCH_H
