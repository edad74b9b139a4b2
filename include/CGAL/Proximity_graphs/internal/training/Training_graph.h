// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_TRAINING_TRAINING_GRAPH_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_TRAINING_TRAINING_GRAPH_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/Training_set_selection.h>
#include <CGAL/Proximity_graphs/delaunay_graph.h>
#include <CGAL/Proximity_graphs/gabriel_graph.h>
#include <CGAL/Proximity_graphs/internal/training/Class_votes.h>
#include <CGAL/Proximity_graphs/internal/front_end/Graph_front_end.h>
#include <CGAL/Proximity_graphs/k_nearest_neighbor_graph.h>
#include <CGAL/Proximity_graphs/nearest_centroid_neighbors.h>
#include <CGAL/Proximity_graphs/relative_neighborhood_graph.h>
#include <CGAL/Proximity_graphs/sphere_of_influence_graph.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <string>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The labels of a training set as class indices, checked against the points.
struct Training_classes
{
  std::size_t number_of_classes = 0;
  std::vector<std::size_t> class_of;
};

template <class LabelRange>
Training_classes training_classes(const LabelRange& labels, std::size_t number_of_points)
{
  typedef std::decay_t<decltype(*labels.begin())> Label;
  const std::vector<Label> l(labels.begin(), labels.end());
  if(l.size() != number_of_points)
    throw Invalid_input("the training set has " + std::to_string(number_of_points) + " points but " +
                        std::to_string(l.size()) + " labels");
  const std::vector<Label> classes = sorted_classes(l);
  if(classes.size() < 2) throw Invalid_input("the training set must have at least two classes");
  return {classes.size(), class_indices(l, classes)};
}

// The neighbours of each point of `range` (positions, ascending) in the graph of `options`: the
// other points at the same place, and every point at a site adjacent to its site.
template <class ConcurrencyTag, class PointRange, class NP>
std::vector<std::vector<std::size_t>> training_neighbors(const PointRange& range, const Training_graph_options& options,
                                                         const NP& np)
{
  const std::size_t n = std::size_t(std::distance(range.begin(), range.end()));
  std::vector<std::vector<std::size_t>> groups;
  std::vector<Edge> edges; // directed pairs of sites (representatives), both ways for undirected graphs
  const auto undirected = [&](const std::vector<Edge>& e) {
    for(const Edge& x : e) {
      edges.push_back(x);
      edges.emplace_back(x.second, x.first);
    }
  };
  switch(options.graph) {
  case Training_graph::delaunay: {
    const Edge_list g = make_delaunay_graph<ConcurrencyTag>(range, np);
    undirected(g.edges);
    groups = g.duplicate_groups;
    break;
  }
  case Training_graph::gabriel: {
    const Edge_list g = make_gabriel_graph<ConcurrencyTag>(range, extend(np).neighborhood(options.neighborhood));
    undirected(g.edges);
    groups = g.duplicate_groups;
    break;
  }
  case Training_graph::relative_neighborhood: {
    const Edge_list g =
      make_relative_neighborhood_graph<ConcurrencyTag>(range, extend(np).neighborhood(options.neighborhood));
    undirected(g.edges);
    groups = g.duplicate_groups;
    break;
  }
  case Training_graph::sphere_of_influence: {
    const Influence_graph g = make_r_sphere_of_influence_graph<ConcurrencyTag>(range, options.r, np);
    undirected(g.edges);
    groups = g.duplicate_groups;
    break;
  }
  case Training_graph::k_nearest_neighbors:
  case Training_graph::nearest_centroid_neighbors: {
    const Nearest_neighbor_lists lists = options.graph == Training_graph::k_nearest_neighbors
                                           ? k_nearest_neighbors<ConcurrencyTag>(range, options.k, np)
                                           : nearest_centroid_neighbors<ConcurrencyTag>(range, options.k, np);
    groups = lists.duplicate_groups;
    std::vector<char> is_member(n, 0);
    for(const auto& g : groups)
      for(std::size_t k = 1; k < g.size(); ++k) is_member[g[k]] = 1;
    for(std::size_t i = 0; i < n; ++i)
      if(!is_member[i])
        for(const std::size_t* q = lists.neighbors_begin(i); q != lists.neighbors_end(i); ++q) edges.emplace_back(i, *q);
    break;
  }
  }
  // members[s]: the points at site s (indexed by its representative).
  std::vector<std::size_t> group_of(n);
  for(std::size_t i = 0; i < n; ++i) group_of[i] = i;
  std::vector<std::vector<std::size_t>> members(n);
  for(const auto& g : groups)
    for(std::size_t i : g) group_of[i] = g.front();
  for(std::size_t i = 0; i < n; ++i) members[group_of[i]].push_back(i);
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
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_TRAINING_TRAINING_GRAPH_H
