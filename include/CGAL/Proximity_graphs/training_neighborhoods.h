// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_TRAINING_NEIGHBORHOODS_H
#define CGAL_PROXIMITY_GRAPHS_TRAINING_NEIGHBORHOODS_H

#include <CGAL/Proximity_graphs/Training_set_selection.h>
#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/graph_kinds.h>
#include <CGAL/Proximity_graphs/internal/input/Duplicate_groups.h>
#include <CGAL/Proximity_graphs/k_nearest_neighbor_graph.h>
#include <CGAL/Proximity_graphs/make_graph.h>
#include <CGAL/Proximity_graphs/parameters.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <string>
#include <variant>
#include <vector>

#include <CGAL/tags.h>

namespace CGAL {
namespace Proximity_graphs {

namespace internal {

// The neighbours of each point of `range` (positions, ascending) in the graph of `options`: the
// other points at the same place, and every point at a site adjacent to its site. A setting given
// both in `options` and as an explicit named parameter is taken from the named parameter.
template <class ConcurrencyTag, class PointRange, class NP>
std::vector<std::vector<std::size_t>> training_neighbors(const PointRange& range, const Training_graph_options& options,
                                                         const NP& np)
{
  const Graph_kind_info& info = graph_kind_info(options.graph);
  if(!info.cleaning) throw Invalid_input(std::string("not a training graph: ") + info.name);
  Graph_arguments<double> arguments;
  arguments.neighborhood = options.neighborhood;
  arguments.r = options.r;
  arguments.k = options.k;
  const Any_graph graph = make_graph<ConcurrencyTag>(options.graph, range, arguments, np);
  // directed pairs of sites (representatives), both ways for undirected graphs
  std::vector<Edge> edges;
  const auto undirected = [&](const std::vector<Edge>& e) {
    for(const Edge& x : e) {
      edges.push_back(x);
      edges.emplace_back(x.second, x.first);
    }
  };
  std::vector<std::vector<std::size_t>> groups;
  if(const auto* g = std::get_if<Edge_list>(&graph)) {
    undirected(g->edges);
    groups = g->duplicate_groups;
  } else if(const auto* s = std::get_if<Influence_graph>(&graph)) {
    undirected(s->edges);
    groups = s->duplicate_groups;
  } else if(const auto* e = std::get_if<Ellipsoidal_influence_graph>(&graph)) {
    undirected(e->edges);
    groups = e->duplicate_groups;
  } else {
    const Nearest_neighbor_lists& lists = std::get<Nearest_neighbor_lists>(graph);
    edges = directed_neighbor_edges(lists);
    groups = lists.duplicate_groups;
  }
  const std::size_t n = std::size_t(std::distance(range.begin(), range.end()));
  const std::vector<std::vector<std::size_t>> members = site_members(n, groups);
  std::vector<std::vector<std::size_t>> neighbors(n);
  for(const Edge& e : edges)
    for(std::size_t i : members[e.first])
      neighbors[i].insert(neighbors[i].end(), members[e.second].begin(), members[e.second].end());
  for(const auto& g : groups)
    for(std::size_t i : g)
      for(std::size_t j : g)
        if(i != j) neighbors[i].push_back(j);
  for(auto& list : neighbors) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return neighbors;
}

} // namespace internal

/*!
\ingroup PkgProximityGraphsRef

the neighbours of every sample of `points` in the graph of `graph`: the other samples at the same
place, and every sample at a site adjacent to the sample's site (for `Training_graph::k_nearest_neighbors`
and `Training_graph::nearest_centroid_neighbors`, the samples at the k sites of its list). Pass the result to `edit_training_set()` or
`clean_training_set()` to apply several rules to one graph.

\tparam ConcurrencyTag passed to the graph construction
\tparam PointRange a range of points (through `point_map`) of any dimension; `Training_graph::delaunay`
        needs `Point_2`, `Point_3` or a `Point_d` of at most 6 dimensions
\param points the training samples
\param graph the graph and its parameters
\param np the named parameters of the graph functions (`point_map`, `geom_traits`)
\throws Invalid_input as the graph functions, for example with fewer than `r + 1` sites for the r-SIG,
        and for a graph kind that is not a training graph (see `Training_graph`)
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Training_neighborhoods make_training_neighborhoods(const PointRange& points,
                                                   const Training_graph_options& graph = Training_graph_options(),
                                                   const NamedParameters& np = CGAL::parameters::default_values())
{
  return {internal::training_neighbors<ConcurrencyTag>(points, graph, np)};
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_TRAINING_NEIGHBORHOODS_H
