// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_PATH_SEARCH_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_PATH_SEARCH_H

#include <CGAL/Proximity_graphs/internal/surface/Cloud_graph.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <queue>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// A point reached by a shortest-path search from a source, in the order settled (ascending path
// length): the point, the position in the same list of its predecessor on the path (the source is
// its own), and the length of the path.
struct Path_entry
{
  std::uint32_t vertex;
  std::uint32_t predecessor;
  double length;
};

// Dijkstra's search on the cloud's graph (the real edges, and the virtual ones if asked) from one
// point, bounded by a path length and a number of entries (manual, section "Brackets and Paths").
// One per thread: the tentative lengths are found through a stamp per point, so a search allocates
// nothing once its buffers have grown, and costs what it settles, not the cloud's size.
class Path_search
{
public:
  // Appends to `out` every point whose shortest path from `source` is at most `radius` long, in the
  // order settled, at most `max_entries` of them; returns whether the list is complete (every point
  // within `radius` listed).
  bool run(const Cloud_graph& graph, std::size_t source, double radius, bool virtual_edges, std::size_t max_entries,
           std::vector<Path_entry>& out)
  {
    begin(graph.size());
    const std::size_t first = out.size();
    typedef std::pair<double, std::uint32_t> Item;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
    reach(source, 0.0, std::uint32_t(0), true);
    heap.push({0.0, std::uint32_t(source)});
    while(!heap.empty()) {
      const auto [length, v] = heap.top();
      heap.pop();
      Tentative& t = tentative_[v];
      if(t.settled || length > t.length) continue; // an older, longer entry
      if(out.size() - first == max_entries) return false;
      t.settled = true;
      t.slot = std::uint32_t(out.size() - first);
      out.push_back(Path_entry{v, t.from_source ? t.slot : tentative_[t.predecessor].slot, length});
      const auto relax = [&](std::size_t w, double l) {
        const double through = length + l;
        if(through > radius) return;
        if(reach(w, through, v, false)) heap.push({through, std::uint32_t(w)});
      };
      for(std::size_t k = graph.edges_begin(v); k < graph.edges_end(v); ++k) relax(graph.neighbor(k), graph.length(k));
      if(virtual_edges)
        for(std::size_t k = graph.virtual_begin(v); k < graph.virtual_end(v); ++k)
          relax(graph.virtual_neighbor(k), graph.virtual_length(k));
    }
    return true;
  }

  // the calling thread's search
  static Path_search& of_this_thread()
  {
    static thread_local Path_search search;
    return search;
  }

private:
  struct Tentative
  {
    double length;
    std::uint32_t predecessor; // a point
    std::uint32_t slot;        // once settled: the position in the list
    bool settled;
    bool from_source;
  };

  void begin(std::size_t n)
  {
    if(stamp_.size() < n) {
      stamp_.assign(n, 0);
      tentative_.resize(n);
      generation_ = 0;
    }
    if(++generation_ == 0) {
      std::fill(stamp_.begin(), stamp_.end(), 0);
      generation_ = 1;
    }
  }

  // whether `length` improves the tentative length of w (recorded if so)
  bool reach(std::size_t w, double length, std::uint32_t from, bool source)
  {
    Tentative& t = tentative_[w];
    if(stamp_[w] == generation_ && (t.settled || !(length < t.length))) return false;
    stamp_[w] = generation_;
    t = Tentative{length, from, 0, false, source};
    return true;
  }

  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
  std::vector<Tentative> tentative_;
};

// The path from the source of a list of entries (`entries`, the list of one search) to its entry k:
// the vertices from the source to entry k's, each a graph neighbour of the next.
inline void rebuild_path(const Path_entry* entries, std::size_t k, std::vector<std::size_t>& path)
{
  path.clear();
  while(true) {
    path.push_back(entries[k].vertex);
    if(entries[k].predecessor == k) break;
    k = entries[k].predecessor;
  }
  std::reverse(path.begin(), path.end());
}

// Per-point lists of a search each (the storage of `Surface_path_tables`): the list of point v is
// entries[start[v] .. start[v + 1]), complete up to `covered[v]` (its radius, or, when the number
// of entries was capped, the length of its last entry).
struct Path_table_storage
{
  std::vector<std::size_t> start;
  std::vector<Path_entry> entries;
  std::vector<double> covered;
  bool virtual_edges = true;
  double radius = 0; // in the cloud's scaled units
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_PATH_SEARCH_H
