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
#include <cmath>
#include <cstddef>
#include <cstdint>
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

// Shortest paths on the cloud's graph (the real edges, and the virtual ones if asked; manual,
// section "Brackets and Paths"): Dijkstra's search from one point, bounded by a path length and a
// number of entries, for the path tables, and a directed search between two points, for the paths
// found on the fly.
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
    // a binary heap of (length, point) kept in this object's buffer, with lazy deletion
    heap_.clear();
    reach(source, 0.0, std::uint32_t(0), true);
    push(0.0, source);
    while(!heap_.empty()) {
      const auto [length, v] = pop();
      Tentative& t = tentative_[v];
      if(t.settled || length > t.length) continue; // an older, longer entry
      if(out.size() - first == max_entries) return false;
      t.settled = true;
      t.slot = std::uint32_t(out.size() - first);
      out.push_back(Path_entry{v, t.from_source ? t.slot : tentative_[t.predecessor].slot, length});
      const auto relax = [&](std::size_t w, double l) {
        const double through = length + l;
        if(through > radius) return;
        if(reach(w, through, v, false)) push(through, w);
      };
      for(std::size_t k = graph.edges_begin(v); k < graph.edges_end(v); ++k) relax(graph.neighbor(k), graph.length(k));
      if(virtual_edges)
        for(std::size_t k = graph.virtual_begin(v); k < graph.virtual_end(v); ++k)
          relax(graph.virtual_neighbor(k), graph.virtual_length(k));
    }
    return true;
  }

  // A path from `source` to `target` on the fly (Klein and Zachmann's search, with the straight
  // distance to the target for the geodesic one the tables would give): best first by the straight
  // distance of a point to the target, a neighbour taken only if it is nearer the target than the
  // source is, each point reached once, by the first point that reaches it. The path rebuilt from
  // those predecessors (source first, each point a graph neighbour of the next) is not always a
  // shortest one, and the search visits about as many points as the path has, not the ball a
  // shortest-path search would settle. Returns the path's length, or a negative number if the
  // target cannot be reached that way or the path is longer than `bound`; counts the points settled.
  double directed_path(const Cloud_graph& graph, std::size_t source, std::size_t target, double bound, bool virtual_edges,
                       std::vector<std::size_t>& path, std::size_t& settled)
  {
    begin(graph.size());
    heap_.clear();
    const double* goal = graph.at(target);
    const auto remaining = [&](std::size_t v) { return std::sqrt(Cloud_graph::squared_distance(graph.at(v), goal)); };
    const double start = remaining(source);
    reach(source, 0.0, std::uint32_t(source), true);
    push(start, source);
    while(!heap_.empty()) {
      const std::uint32_t v = pop().second;
      ++settled;
      const double length = tentative_[v].length;
      if(v == target) {
        if(length > bound) return -1;
        path.clear();
        for(std::size_t u = target;; u = tentative_[u].predecessor) {
          path.push_back(u);
          if(tentative_[u].from_source) break;
        }
        std::reverse(path.begin(), path.end());
        return length;
      }
      const auto visit = [&](std::size_t w, double l) {
        if(tentative_[w].stamp == generation_) return; // reached before
        const double h = remaining(w);
        if(!(h < start) && w != target) return;
        reach(w, length + l, v, false);
        push(h, w);
      };
      for(std::size_t k = graph.edges_begin(v); k < graph.edges_end(v); ++k) visit(graph.neighbor(k), graph.length(k));
      if(virtual_edges)
        for(std::size_t k = graph.virtual_begin(v); k < graph.virtual_end(v); ++k)
          visit(graph.virtual_neighbor(k), graph.virtual_length(k));
    }
    return -1;
  }

  // the calling thread's search
  static Path_search& of_this_thread()
  {
    static thread_local Path_search search;
    return search;
  }

private:
  typedef std::pair<double, std::uint32_t> Item;

  // the heap of both searches: smallest key first, ties by the lower point, so that the order of
  // the pops, hence the paths, does not depend on the order of the pushes
  static bool later(const Item& a, const Item& b) { return a.first > b.first || (a.first == b.first && a.second > b.second); }
  void push(double key, std::size_t v)
  {
    heap_.emplace_back(key, std::uint32_t(v));
    std::push_heap(heap_.begin(), heap_.end(), later);
  }
  Item pop()
  {
    std::pop_heap(heap_.begin(), heap_.end(), later);
    const Item top = heap_.back();
    heap_.pop_back();
    return top;
  }

  // what the search knows of a point; valid only in the generation it was stamped with (one
  // record per point, so that a relaxation reads one place)
  struct Tentative
  {
    double length;
    std::uint32_t predecessor; // a point
    std::uint32_t slot;        // once settled: the position in the list
    std::uint32_t stamp;
    bool settled;
    bool from_source;
  };

  void begin(std::size_t n)
  {
    if(tentative_.size() < n) {
      tentative_.assign(n, Tentative{0, 0, 0, 0, false, false});
      generation_ = 0;
    }
    if(++generation_ == 0) {
      for(Tentative& t : tentative_) t.stamp = 0;
      generation_ = 1;
    }
  }

  // whether `length` improves the tentative length of w (recorded if so)
  bool reach(std::size_t w, double length, std::uint32_t from, bool source)
  {
    Tentative& t = tentative_[w];
    if(t.stamp == generation_ && (t.settled || !(length < t.length))) return false;
    t = Tentative{length, from, 0, generation_, false, source};
    return true;
  }

  std::uint32_t generation_ = 0;
  std::vector<Tentative> tentative_;
  std::vector<Item> heap_;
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
