// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_HOP_WEIGHTED_DIJKSTRA_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_HOP_WEIGHTED_DIJKSTRA_H

#include <cstddef>
#include <functional>
#include <queue>
#include <tuple>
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

// Dijkstra's algorithm on path lengths from `source`, ties in length broken by fewer edges, then
// by the smaller predecessor; the hop count rides along, so that the hop-weighted distance
// (length times hops, manual, section "Hop-Weighted Shortest Paths") of every vertex is known when
// it is settled. The one search of the package, for whole graphs and for the small neighbourhoods
// of the point-cloud surface alike:
// - `store` keeps the vertices seen: `find(v)` (a `Hop_reach*`, nullptr if unseen), `set(v, reach,
//   predecessor)`, `predecessor(v)`, `settled(v)` and `settle(v)`;
// - `for_each_edge(v, f)` calls `f(w, weight)` for the edges out of v (non-negative weights);
// - a path is followed only while `admit(length)`;
// - `on_settled(v, reach)` is called once per reached vertex, by increasing (length, hops).
template <class Store, class ForEachEdge, class Admit, class OnSettled>
void hop_weighted_dijkstra(std::size_t source, Store& store, const ForEachEdge& for_each_edge, const Admit& admit,
                           const OnSettled& on_settled)
{
  typedef std::tuple<double, std::size_t, std::size_t> Entry; // length, hops, vertex
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  store.set(source, Hop_reach{0, 0}, source);
  queue.emplace(0.0, 0, source);
  while(!queue.empty()) {
    const auto [length, hops, v] = queue.top();
    queue.pop();
    if(store.settled(v)) continue;
    store.settle(v);
    on_settled(v, Hop_reach{length, hops});
    for_each_edge(v, [&, length = length, hops = hops, v = v](std::size_t w, double weight) {
      if(store.settled(w)) return;
      const double l = length + weight;
      if(!admit(l)) return;
      const Hop_reach* there = store.find(w);
      const bool better = there == nullptr || l < there->length ||
                          (l == there->length && (hops + 1 < there->hops ||
                                                  (hops + 1 == there->hops && v < store.predecessor(w))));
      if(better) {
        store.set(w, Hop_reach{l, hops + 1}, v);
        queue.emplace(l, hops + 1, w);
      }
    });
  }
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_HOP_WEIGHTED_DIJKSTRA_H
