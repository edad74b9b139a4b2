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

// A spanning forest of sites rooted at the lowest site of each tree, for the longest edge on the
// path between two sites (by climbing from the deeper end).
class Rooted_forest
{
public:
  static constexpr std::size_t none = Site_indices::none;

  Rooted_forest(const Site_indices& sites, const std::vector<Edge>& edges)
    : parent_(sites.size(), none), depth_(sites.size(), 0)
  {
    std::vector<std::vector<std::size_t>> adjacent(sites.size());
    for(const Edge& e : edges) {
      adjacent[e.first].push_back(e.second);
      adjacent[e.second].push_back(e.first);
    }
    std::vector<std::size_t> stack;
    for(std::size_t root = 0; root < sites.size(); ++root) {
      if(!sites.is_site(root) || parent_[root] != none) continue;
      parent_[root] = root;
      stack.push_back(root);
      while(!stack.empty()) {
        const std::size_t v = stack.back();
        stack.pop_back();
        for(std::size_t w : adjacent[v])
          if(parent_[w] == none) {
            parent_[w] = v;
            depth_[w] = depth_[v] + 1;
            stack.push_back(w);
          }
      }
    }
  }

  // The longest edge on the path from a to b (same tree, a != b), by `shorter`.
  template <class Shorter>
  Edge longest_on_path(std::size_t a, std::size_t b, const Shorter& shorter) const
  {
    Edge longest(none, none);
    const auto climb = [&](std::size_t& v) {
      const Edge up((std::min)(v, parent_[v]), (std::max)(v, parent_[v]));
      if(longest.first == none || shorter(longest, up)) longest = up;
      v = parent_[v];
    };
    while(a != b) {
      if(depth_[a] >= depth_[b]) climb(a);
      else climb(b);
    }
    return longest;
  }

private:
  std::vector<std::size_t> parent_, depth_;
};

// Whether the candidate is a minimum spanning tree of the sites (manual, section "Verifying Other
// Implementations"). Ties make several trees minimal, so the edge sets are not compared. Instead:
//  1. an edge ij longer than every edge of the true tree's path from i to j is in no minimum tree
//     (cycle property): extra, with the longest edge of that path as witness;
//  2. the other edges, in the order given, must not close a cycle (each that does is extra);
//  3. they must connect the sites: the edges of the true tree `mst` between the candidate's
//     components are missing (exactly components - 1 of them);
//  4. a spanning tree is minimal iff its sorted multiset of lengths is the true tree's (exact); edges
//     each in some minimum tree need not make one, so otherwise, by the cycle property, some edge e
//     of the true tree is shorter than the longest edge f on the candidate's path between its ends:
//     f is extra, with e as witness. (If every edge of one minimum tree satisfied the path condition,
//     every edge would, so checking the true tree's edges finds a violation whenever there is one.)
template <class FT>
void check_spanning_tree(const Exact_coordinates<FT>& exact, const Site_indices& sites, const std::vector<Edge>& candidate,
                         const std::vector<Edge>& mst, std::vector<Edge_report>& reports, Verification_summary& summary)
{
  const std::size_t n = sites.size();
  const auto shorter = [&](const Edge& a, const Edge& b) {
    return exact.compare_lengths(a.first, a.second, b.first, b.second) == SMALLER;
  };
  const auto report = [&](const Edge& e, Edge_verdict verdict, Edge_reason reason, const Edge* witness) {
    Edge_report r;
    r.verdict = verdict;
    r.reason = reason;
    r.i = e.first;
    r.j = e.second;
    if(verdict == Edge_verdict::extra) r.length = exact.approximate_distance(e.first, e.second);
    if(witness != nullptr) {
      r.witnesses = {witness->first, witness->second};
      r.radius_i = exact.approximate_distance(witness->first, witness->second);
    }
    reports.push_back(std::move(r));
  };
  std::vector<Edge> sorted_mst = mst;
  std::sort(sorted_mst.begin(), sorted_mst.end());
  const Rooted_forest minimum(sites, mst);

  Union_find components(n);
  std::vector<Edge> tree;
  std::set<Edge> given_before, repeated;
  for(const Edge& given : candidate) {
    if(!keep_site_edge(given, sites, false, reports)) continue;
    const Edge e((std::min)(given.first, given.second), (std::max)(given.first, given.second));
    if(!given_before.insert(e).second) {
      if(repeated.insert(e).second) report(e, Edge_verdict::repeated, Edge_reason::in_graph, nullptr);
      continue;
    }
    if(!std::binary_search(sorted_mst.begin(), sorted_mst.end(), e)) {
      const Edge f = minimum.longest_on_path(e.first, e.second, shorter);
      if(shorter(f, e)) {
        report(e, Edge_verdict::extra, Edge_reason::in_no_minimum_tree, &f);
        continue;
      }
    }
    if(components.unite(e.first, e.second)) tree.push_back(e);
    else report(e, Edge_verdict::extra, Edge_reason::closes_cycle, nullptr);
  }
  std::size_t count = 0;
  for(std::size_t i = 0; i < n; ++i) count += sites.is_site(i) && components.find(i) == i;
  summary.components = count;
  for(const Edge& e : mst)
    if(components.unite(e.first, e.second)) report(e, Edge_verdict::missing, Edge_reason::in_graph, nullptr);
  if(count > 1 || tree.size() != mst.size()) return;

  std::vector<Edge> a = tree, b = mst;
  std::sort(a.begin(), a.end(), shorter);
  std::sort(b.begin(), b.end(), shorter);
  bool same = true;
  for(std::size_t e = 0; e < a.size() && same; ++e)
    same = exact.compare_lengths(a[e].first, a[e].second, b[e].first, b[e].second) == EQUAL;
  if(same) return;

  const Rooted_forest given_tree(sites, tree);
  std::sort(tree.begin(), tree.end());
  std::set<Edge> heavier;
  for(const Edge& e : mst) {
    if(std::binary_search(tree.begin(), tree.end(), e)) continue;
    const Edge longest = given_tree.longest_on_path(e.first, e.second, shorter);
    if(!shorter(e, longest) || !heavier.insert(longest).second) continue;
    report(longest, Edge_verdict::extra, Edge_reason::heavier_edge, &e);
  }
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_SPANNING_TREE_CHECK_H
