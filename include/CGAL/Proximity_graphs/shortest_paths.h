// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_SHORTEST_PATHS_H
#define CGAL_PROXIMITY_GRAPHS_SHORTEST_PATHS_H

#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/boost_graph.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Hop_weighted_dijkstra.h>

#include <boost/graph/adjacency_list.hpp>

#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

returns the real edges of an r-sphere-of-influence graph, and its virtual ones too when
`include_virtual` is `true`, as a Boost.Graph graph weighted by Euclidean edge lengths (see
`to_weighted_boost_graph()`).
*/
template <class PointRange, class PointMap>
Weighted_boost_graph to_weighted_boost_graph(const PointRange& points, const Influence_graph& graph,
                                             bool include_virtual, PointMap point_map)
{
  Edge_list list;
  list.number_of_points = graph.number_of_points;
  list.edges = include_virtual ? graph.edges : graph.real_edges();
  return to_weighted_boost_graph(points, list, point_map);
}

/// \ingroup PkgProximityGraphsRef
/// `to_weighted_boost_graph()` of an `Influence_graph`, for a range of points.
template <class PointRange>
Weighted_boost_graph to_weighted_boost_graph(const PointRange& points, const Influence_graph& graph, bool include_virtual)
{
  typedef typename std::iterator_traits<decltype(std::begin(points))>::value_type Point;
  return to_weighted_boost_graph(points, graph, include_virtual, CGAL::Identity_property_map<Point>());
}

/*!
\ingroup PkgProximityGraphsRef

Shortest paths from one vertex of a weighted graph, with their hop counts: what
`hop_weighted_shortest_paths()` returns. Unreachable vertices have infinite `length`, `hops`
equal to `unreachable` and themselves as predecessor.
*/
struct Hop_weighted_paths
{
  /// the value of `hops[v]` for a vertex that cannot be reached
  static constexpr std::size_t unreachable = std::numeric_limits<std::size_t>::max();
  /// the length of a shortest path from the source (the sum of its edge weights)
  std::vector<double> length;
  /// the number of edges of that path; among paths of equal length the one with the fewest edges
  std::vector<std::size_t> hops;
  /// the vertex before `v` on that path (`v` itself for the source and unreachable vertices)
  std::vector<std::size_t> predecessor;

  /// the hop-weighted distance: path length times number of edges (0 at the source, infinite when unreachable)
  double distance(std::size_t v) const
  {
    return hops[v] == unreachable ? std::numeric_limits<double>::infinity() : length[v] * double(hops[v]);
  }
};

/*!
\ingroup PkgProximityGraphsRef

computes the shortest paths from `source` in `graph` (Dijkstra's algorithm on the edge weights,
ties in length broken by fewer edges, then by the smaller predecessor index) together with their
number of edges. The product of the two, `Hop_weighted_paths::distance()`, is the geodesic distance
the point-cloud surface uses: a point reached by a path of many hops is penalised even when it
is close, as many points lie in between.

When `max_length` is finite, the search stops at paths longer than it: farther vertices are
reported unreachable, so the cost depends only on the neighbourhood explored.

\pre `source < num_vertices(graph)`, the weights are non-negative, and the graph has fewer than
     \f$ 2^{32} \f$ vertices
*/
inline Hop_weighted_paths hop_weighted_shortest_paths(const Weighted_boost_graph& graph, std::size_t source,
                                                      double max_length = std::numeric_limits<double>::infinity())
{
  const std::size_t n = boost::num_vertices(graph);
  Hop_weighted_paths paths;
  paths.length.assign(n, std::numeric_limits<double>::infinity());
  paths.hops.assign(n, Hop_weighted_paths::unreachable);
  paths.predecessor.resize(n);
  for(std::size_t v = 0; v < n; ++v) paths.predecessor[v] = v;
  if(source >= n) return paths;

  // Every vertex in a dense array; an unseen one has `unreachable` hops.
  struct Store
  {
    std::vector<internal::Hop_record> record;
    internal::Hop_record* find(std::size_t v)
    {
      return record[v].reach.hops == Hop_weighted_paths::unreachable ? nullptr : &record[v];
    }
    internal::Hop_record* insert(std::size_t v) { return &record[v]; }
  } store{std::vector<internal::Hop_record>(
    n, internal::Hop_record{internal::Hop_reach{std::numeric_limits<double>::infinity(), Hop_weighted_paths::unreachable},
                            0, false})};
  const auto weight = boost::get(boost::edge_weight, graph);
  internal::hop_weighted_dijkstra(
    source, store,
    [&](std::size_t v, const auto& f) {
      for(auto [e, end] = boost::out_edges(v, graph); e != end; ++e) f(std::size_t(boost::target(*e, graph)), boost::get(weight, *e));
    },
    [&](double length) { return !(length > max_length); }, [](std::size_t, const internal::Hop_reach&) {});
  for(std::size_t v = 0; v < n; ++v) {
    const internal::Hop_record& r = store.record[v];
    if(r.reach.hops == Hop_weighted_paths::unreachable) continue;
    paths.length[v] = r.reach.length;
    paths.hops[v] = r.reach.hops;
    paths.predecessor[v] = r.predecessor;
  }
  return paths;
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_SHORTEST_PATHS_H
