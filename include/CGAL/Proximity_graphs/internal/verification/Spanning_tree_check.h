// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_SPANNING_TREE_CHECK_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_SPANNING_TREE_CHECK_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Graph_verification.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Union_find.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Exact_coordinates.h>
#include <CGAL/Proximity_graphs/internal/verification/Candidate_edges.h>

#include <algorithm>
#include <cstddef>
#include <set>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// Whether the candidate is a minimum spanning tree of the sites (manual, section "Verifying Other
// Implementations"). Ties make several trees minimal, so the edge sets are not compared. Instead:
//  1. the candidate's edges, in the order given, must not close a cycle (each that does is extra);
//  2. they must connect the sites: the edges of the true tree `mst` between the candidate's
//     components are missing (exactly components - 1 of them);
//  3. a spanning tree is minimal iff its sorted multiset of lengths is the true tree's (exact);
//     otherwise, by the cycle property, some edge e of the true tree is shorter than the longest
//     edge f on the candidate's path between its ends: f is extra, with e as witness. (If every edge
//     of one minimum tree satisfied the path condition, every edge would, so checking the true
//     tree's edges finds a violation whenever there is one.)
template <class FT>
void check_spanning_tree(const Exact_coordinates<FT>& exact, const Site_indices& sites, const std::vector<Edge>& candidate,
                         const std::vector<Edge>& mst, std::vector<Edge_report>& reports, Verification_summary& summary)
{
  const std::size_t n = sites.size();
  Union_find components(n);
  std::vector<Edge> tree;
  std::set<Edge> given_before, repeated;
  for(const Edge& given : candidate) {
    if(!keep_site_edge(given, sites, false, reports)) continue;
    const Edge e((std::min)(given.first, given.second), (std::max)(given.first, given.second));
    Edge_report r;
    r.i = e.first;
    r.j = e.second;
    if(!given_before.insert(e).second) {
      if(repeated.insert(e).second) {
        r.verdict = Edge_verdict::repeated;
        reports.push_back(std::move(r));
      }
      continue;
    }
    if(components.unite(e.first, e.second)) {
      tree.push_back(e);
      continue;
    }
    r.verdict = Edge_verdict::extra;
    r.reason = Edge_reason::closes_cycle;
    r.length = exact.approximate_distance(r.i, r.j);
    reports.push_back(std::move(r));
  }
  std::size_t count = 0;
  for(std::size_t i = 0; i < n; ++i) count += sites.is_site(i) && components.find(i) == i;
  summary.components = count;
  for(const Edge& e : mst)
    if(components.unite(e.first, e.second)) {
      Edge_report r;
      r.verdict = Edge_verdict::missing;
      r.i = e.first;
      r.j = e.second;
      reports.push_back(std::move(r));
    }
  if(count > 1 || tree.size() != mst.size()) return;

  const auto shorter = [&](const Edge& a, const Edge& b) {
    return exact.compare_lengths(a.first, a.second, b.first, b.second) == SMALLER;
  };
  std::vector<Edge> a = tree, b = mst;
  std::sort(a.begin(), a.end(), shorter);
  std::sort(b.begin(), b.end(), shorter);
  bool same = true;
  for(std::size_t e = 0; e < a.size() && same; ++e)
    same = exact.compare_lengths(a[e].first, a[e].second, b[e].first, b[e].second) == EQUAL;
  if(same) return;

  // The candidate tree rooted at its first site: parents, the edge to the parent, depths.
  std::vector<std::vector<std::size_t>> adjacent(n);
  for(const Edge& e : tree) {
    adjacent[e.first].push_back(e.second);
    adjacent[e.second].push_back(e.first);
  }
  const std::size_t none = Site_indices::none;
  std::vector<std::size_t> parent(n, none), depth(n, 0);
  std::size_t root = 0;
  while(root < n && !sites.is_site(root)) ++root;
  std::vector<std::size_t> stack{root};
  parent[root] = root;
  while(!stack.empty()) {
    const std::size_t v = stack.back();
    stack.pop_back();
    for(std::size_t w : adjacent[v])
      if(parent[w] == none) {
        parent[w] = v;
        depth[w] = depth[v] + 1;
        stack.push_back(w);
      }
  }
  std::set<Edge> heavier;
  std::sort(tree.begin(), tree.end());
  for(const Edge& e : mst) {
    if(std::binary_search(tree.begin(), tree.end(), e)) continue;
    // The longest edge on the tree path between the ends of e.
    std::size_t x = e.first, y = e.second;
    Edge longest(none, none);
    const auto climb = [&](std::size_t& v) {
      const Edge up((std::min)(v, parent[v]), (std::max)(v, parent[v]));
      if(longest.first == none || shorter(longest, up)) longest = up;
      v = parent[v];
    };
    while(x != y) {
      if(depth[x] >= depth[y]) climb(x);
      else climb(y);
    }
    if(!shorter(e, longest)) continue;
    if(!heavier.insert(longest).second) continue;
    Edge_report r;
    r.verdict = Edge_verdict::extra;
    r.reason = Edge_reason::heavier_edge;
    r.i = longest.first;
    r.j = longest.second;
    r.witnesses = {e.first, e.second};
    r.length = exact.approximate_distance(r.i, r.j);
    r.radius_i = exact.approximate_distance(e.first, e.second);
    reports.push_back(std::move(r));
  }
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_SPANNING_TREE_CHECK_H
