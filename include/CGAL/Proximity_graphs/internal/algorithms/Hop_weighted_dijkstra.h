// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_HOP_WEIGHTED_DIJKSTRA_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_HOP_WEIGHTED_DIJKSTRA_H

#include <cstddef>
#include <cstdint>
#include <functional>
#include <queue>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The best path found to a vertex: its length and its number of edges.
struct Hop_reach
{
  double length;
  std::size_t hops;
};

// What the search knows of a vertex it has seen.
struct Hop_record
{
  Hop_reach reach;
  std::size_t predecessor;
  bool settled;
};

// Dijkstra's algorithm on path lengths from `source`, ties in length broken by fewer edges, then
// by the smaller predecessor; the hop count rides along, so that the hop-weighted distance
// (length times hops, manual, section "Hop-Weighted Shortest Paths") of every vertex is known when
// it is settled. The one search of the package, for whole graphs and for the small neighbourhoods
// of the point-cloud surface alike:
// - `store` keeps the vertices seen: `find(v)` gives its `Hop_record*` (nullptr if unseen) and
//   `insert(v)` a new record for an unseen v; one lookup per edge relaxed;
// - `for_each_edge(v, f)` calls `f(w, weight)` for the edges out of v (non-negative weights);
// - a path is followed only while `admit(length)`;
// - `on_settled(v, reach)` is called once per reached vertex, by increasing (length, hops).
template <class Store, class ForEachEdge, class Admit, class OnSettled>
void hop_weighted_dijkstra(std::size_t source, Store& store, const ForEachEdge& for_each_edge, const Admit& admit,
                           const OnSettled& on_settled)
{
  // Queue entries of 16 bytes: the vertices and hop counts of the package's graphs fit in 32 bits
  // (manual, section "Architecture": at most 2^30 - 2 points).
  struct Entry
  {
    double length;
    std::uint32_t hops, vertex;
    bool operator>(const Entry& e) const
    {
      return length != e.length ? length > e.length : (hops != e.hops ? hops > e.hops : vertex > e.vertex);
    }
  };
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  *store.insert(source) = Hop_record{Hop_reach{0, 0}, source, false};
  queue.push(Entry{0.0, 0, std::uint32_t(source)});
  while(!queue.empty()) {
    const Entry top = queue.top();
    queue.pop();
    const double length = top.length;
    const std::size_t hops = top.hops, v = top.vertex;
    Hop_record* here = store.find(v);
    if(here->settled) continue;
    here->settled = true;
    on_settled(v, Hop_reach{length, hops});
    for_each_edge(v, [&](std::size_t w, double weight) {
      const double l = length + weight;
      if(!admit(l)) return; // before the lookup: most edges at the rim of a small search end here
      Hop_record* there = store.find(w);
      if(there != nullptr && there->settled) return;
      const bool better = there == nullptr || l < there->reach.length ||
                          (l == there->reach.length && (hops + 1 < there->reach.hops ||
                                                        (hops + 1 == there->reach.hops && v < there->predecessor)));
      if(better) {
        if(there == nullptr) there = store.insert(w);
        *there = Hop_record{Hop_reach{l, hops + 1}, v, false};
        queue.push(Entry{l, std::uint32_t(hops + 1), std::uint32_t(w)});
      }
    });
  }
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_HOP_WEIGHTED_DIJKSTRA_H
