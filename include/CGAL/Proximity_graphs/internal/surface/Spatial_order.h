// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_SPATIAL_ORDER_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_SPATIAL_ORDER_H

#include <CGAL/Proximity_graphs/Influence_graph.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The order in which the surface keeps its cloud (manual, section "Accuracy and Speed"): along a Hilbert curve
// (median policy, deterministic), so that points close in space are close in memory and the graph
// searches, the kd-tree and the covariance sums of one evaluation read few cache lines.
// `coordinates`: 3 per point. order[k] is the input index of the k-th point in that order.
inline std::vector<std::size_t> hilbert_order(const std::vector<double>& coordinates)
{
  typedef CGAL::Epick::Point_3 Point;
  const std::size_t n = coordinates.size() / 3;
  std::vector<Point> points;
  points.reserve(n);
  for(std::size_t i = 0; i < n; ++i) points.emplace_back(coordinates[3 * i], coordinates[3 * i + 1], coordinates[3 * i + 2]);
  std::vector<std::size_t> order(n);
  for(std::size_t i = 0; i < n; ++i) order[i] = i;
  typedef CGAL::Pointer_property_map<Point>::const_type Map;
  CGAL::hilbert_sort(order.begin(), order.end(),
                     CGAL::Spatial_sort_traits_adapter_3<CGAL::Epick, Map>(CGAL::make_property_map(std::as_const(points))));
  return order;
}

// `g` with point i renamed rank[i]: the edges between the new representatives (the lowest new
// index of each group of coincident points), sorted, the groups and the radii renamed alike. The
// radius witnesses are dropped (the surface does not read them).
inline Influence_graph relabeled(const Influence_graph& g, const std::vector<std::size_t>& rank)
{
  const std::size_t n = g.number_of_points;
  Influence_graph out;
  out.number_of_points = n;
  out.r = g.r;
  out.prune_threshold = g.prune_threshold;
  std::vector<std::size_t> representative(n);
  for(std::size_t i = 0; i < n; ++i) representative[i] = rank[i];
  for(const std::vector<std::size_t>& group : g.duplicate_groups) {
    std::vector<std::size_t> renamed;
    for(std::size_t m : group) renamed.push_back(rank[m]);
    std::sort(renamed.begin(), renamed.end());
    for(std::size_t m : group) representative[m] = renamed.front();
    out.duplicate_groups.push_back(std::move(renamed));
  }
  std::sort(out.duplicate_groups.begin(), out.duplicate_groups.end());
  std::vector<std::pair<Edge, unsigned char>> edges;
  for(std::size_t e = 0; e < g.edges.size(); ++e) {
    std::size_t a = representative[g.edges[e].first], b = representative[g.edges[e].second];
    if(a > b) std::swap(a, b);
    edges.push_back({Edge(a, b), g.is_virtual.empty() ? 0 : g.is_virtual[e]});
  }
  std::sort(edges.begin(), edges.end());
  for(const auto& [e, v] : edges) {
    out.edges.push_back(e);
    out.is_virtual.push_back(v);
  }
  if(g.radius.size() == n) {
    out.radius.assign(n, 0.0);
    for(std::size_t i = 0; i < n; ++i) out.radius[rank[i]] = g.radius[i];
  }
  return out;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_SPATIAL_ORDER_H
