// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_CANDIDATE_EDGES_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_CANDIDATE_EDGES_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Graph_verification.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Edge_sorting.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The points of the input as the graphs see them: each input index stands for the lowest index of
// its group of coincident points (its representative), and only representatives are vertices.
struct Site_indices
{
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> representative; // input index -> lowest index of its group
  std::vector<std::size_t> position;       // input index of a representative -> its site position; none for others

  // The sites of n points with the groups of coincident points `groups` (as the graphs report
  // them): the representatives in ascending order are the sites 0, 1, ...
  Site_indices(std::size_t n, const std::vector<std::vector<std::size_t>>& groups) : representative(n), position(n, none)
  {
    for(std::size_t i = 0; i < n; ++i) representative[i] = i;
    for(const auto& g : groups)
      for(std::size_t i : g) representative[i] = g.front();
    std::size_t s = 0;
    for(std::size_t i = 0; i < n; ++i)
      if(representative[i] == i) position[i] = s++;
  }
  std::size_t size() const { return representative.size(); }
  bool is_site(std::size_t i) const { return representative[i] == i; }
};

// Checks the candidate's indices (in range, no self-loop) and throws `Invalid_input` naming the
// first bad edge by its position.
template <class EdgeRange>
std::vector<Edge> checked_candidate(const EdgeRange& candidate, std::size_t n)
{
  std::vector<Edge> edges;
  if constexpr(std::is_same<typename std::iterator_traits<decltype(std::begin(candidate))>::iterator_category,
                            std::random_access_iterator_tag>::value)
    edges.reserve(std::size_t(std::end(candidate) - std::begin(candidate)));
  std::size_t position = 0;
  for(const auto& e : candidate) {
    const std::size_t a = std::size_t(e.first), b = std::size_t(e.second);
    if(a >= n || b >= n || a == b) {
      const std::string what = "candidate edge " + std::to_string(position) + " (" + std::to_string(a) + " " +
                               std::to_string(b) + ")";
      if(a == b) throw Invalid_input(what + ": a self-loop");
      throw Invalid_input(what + ": index out of range (there are " + std::to_string(n) + " points)");
    }
    edges.emplace_back(a, b);
    ++position;
  }
  return edges;
}

// An edge with a point that is not its group's representative (or between two coincident points)
// is reported as extra, with the representatives as witnesses; the others are kept.
inline bool keep_site_edge(const Edge& e, const Site_indices& sites, bool directed, std::vector<Edge_report>& reports)
{
  if(sites.is_site(e.first) && sites.is_site(e.second) && e.first != e.second) return true;
  Edge_report r;
  r.verdict = Edge_verdict::extra;
  r.reason = Edge_reason::duplicate_point;
  r.i = directed ? e.first : (std::min)(e.first, e.second);
  r.j = directed ? e.second : (std::max)(e.first, e.second);
  for(std::size_t x : {r.i, r.j})
    if(!sites.is_site(x)) r.witnesses.push_back(sites.representative[x]);
  if(r.witnesses.empty()) r.witnesses.push_back(sites.representative[r.i]);
  reports.push_back(std::move(r));
  return false;
}

// The candidate as an undirected edge set of sites: oriented (i < j), sorted, each pair once; a pair
// given more than once is reported once as repeated.
inline std::vector<Edge> undirected_site_edges(const std::vector<Edge>& candidate, const Site_indices& sites,
                                               std::vector<Edge_report>& reports)
{
  std::vector<Edge> edges;
  edges.reserve(candidate.size());
  for(const Edge& e : candidate)
    if(keep_site_edge(e, sites, false, reports))
      edges.emplace_back((std::min)(e.first, e.second), (std::max)(e.first, e.second));
  if(!std::is_sorted(edges.begin(), edges.end())) sort_input_edges_in_place<CGAL::Sequential_tag>(edges, sites.size());
  // In place: each pair once, a repeated pair reported once.
  std::size_t kept = 0;
  for(std::size_t e = 0; e < edges.size(); ++e) {
    if(kept > 0 && edges[kept - 1] == edges[e]) {
      if(e < 2 || edges[e - 2] != edges[e]) {
        Edge_report r;
        r.verdict = Edge_verdict::repeated;
        r.i = edges[e].first;
        r.j = edges[e].second;
        reports.push_back(std::move(r));
      }
      continue;
    }
    edges[kept++] = edges[e];
  }
  edges.resize(kept);
  return edges;
}

// a \ b of two sorted edge sets.
inline std::vector<Edge> edge_difference(const std::vector<Edge>& a, const std::vector<Edge>& b)
{
  std::vector<Edge> out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_CANDIDATE_EDGES_H
