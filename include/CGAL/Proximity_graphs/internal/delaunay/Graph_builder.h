// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_GRAPH_BUILDER_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_GRAPH_BUILDER_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Neighborhood.h>
#include <CGAL/Proximity_graphs/internal/delaunay/Box_hierarchy.h>
#include <CGAL/Proximity_graphs/internal/delaunay/Delaunay_candidates.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Edge_sorting.h>
#include <CGAL/Proximity_graphs/internal/delaunay/Exact_tests.h>
#include <CGAL/Proximity_graphs/internal/platform/Memory_hints.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Exact_kruskal.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Filtered_predicate_selector.h>
#include <CGAL/Proximity_graphs/internal/platform/parallel.h>

#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The graphs of the package over one Delaunay triangulation: candidates from the triangulation,
// then exact filters. Ids are the vertices' infos; `points[id]` and `input_index[id]` describe
// vertex `id`, `ids` lists the ids present, in Hilbert order. Results are input-index edges,
// sorted ascending.
template <class ConcurrencyTag, class GT, int D,
          class Triangulation = typename Dimension_tools<GT, D>::Triangulation>
class Graph_builder
{
  typedef Dimension_tools<GT, D> Tools;
  typedef typename Tools::Point Point;
  typedef typename GT::FT FT;
  typedef std::pair<Local_id, Local_id> Local_edge;
  typedef Exact_tests<GT, D> Tests;

public:
  Graph_builder(const GT& gt, const Triangulation& dt, const std::vector<Point>& points,
                const std::vector<std::size_t>& input_index, const std::vector<Local_id>& ids)
    : gt_(gt), dt_(dt), points_(points), input_index_(input_index), ids_(ids) {}

  // The edges of the triangulation itself.
  std::vector<Edge> triangulation_edges() const
  {
    const auto cand = candidates(nullptr, nullptr, false);
    std::vector<Local_edge> edges;
    reserve_on_huge_pages(edges, cand.neighbors.size());
    cand.for_each_edge([&](Local_id i, Local_id j, std::uint8_t) { edges.emplace_back(i, j); });
    return to_input_edges(edges);
  }

  // Empty-sphere Delaunay graph: the triangulation edges plus every pair of vertices of a
  // Delaunay cell spanned by several triangulation cells (co-spherical points).
  std::vector<Edge> delaunay_graph() const
  {
    const auto cand = candidates(nullptr, nullptr, true);
    std::vector<Local_edge> edges;
    reserve_on_huge_pages(edges, cand.neighbors.size());
    cand.for_each_edge([&](Local_id i, Local_id j, std::uint8_t) { edges.emplace_back(i, j); });
    for(const Local_edge& e : group_pairs(cand)) edges.push_back(e);
    return to_input_edges(edges);
  }

  // Gabriel graph. Closed policy: GG(closed) is a subgraph of every Delaunay triangulation, and
  // the ring test decides each triangulation edge. Open policy: GG(open) is a subgraph of the
  // Delaunay graph only (both diagonals of a co-circular square are open Gabriel edges), so the
  // pairs of the co-spherical groups are candidates too; they are decided by a search over all
  // points. Without a full-dimensional triangulation every candidate is decided by that search.
  std::vector<Edge> gabriel(Neighborhood policy) const
  {
    const Tests tests(gt_, policy);
    const bool open = (policy == Neighborhood::open);
    const auto cand = candidates(&tests, nullptr, open);
    std::vector<Local_edge> decided, to_search;
    reserve_on_huge_pages(cand.full_dimensional ? decided : to_search, cand.neighbors.size());
    cand.for_each_edge([&](Local_id i, Local_id j, std::uint8_t f) {
      if(!cand.full_dimensional) to_search.emplace_back(i, j);
      else if(!(f & killed_by_ball)) decided.emplace_back(i, j);
    });
    if(open)
      for(const Local_edge& e : group_pairs(cand)) to_search.push_back(e);
    search_and_keep(to_search, 1.0, [&](const Point& p, const Point& q, const Point& v) {
      return tests.kills_gabriel(p, q, v);
    });
    decided.insert(decided.end(), to_search.begin(), to_search.end());
    return to_input_edges(decided);
  }

  // β-skeleton for β > 1 (β = 2: relative neighbourhood graph). Either policy gives a subgraph of
  // GG(closed), hence of the triangulation: candidates are the triangulation edges that survive
  // the lune test of their ring; each survivor is confirmed by a search of its lune over all
  // points (ring vertices are not enough: a lune reaches beyond them, even in general position).
  // No separate ball test is needed: for β > 1 every point of the closed diametral ball other
  // than p and q lies strictly inside the lune, so the lune test removes whatever it would.
  std::vector<Edge> lune_graph(const FT& beta, Neighborhood policy) const
  {
    const Tests lune(gt_, policy, beta);
    const auto cand = candidates(nullptr, &lune, false);
    std::vector<Local_edge> to_search;
    cand.for_each_edge([&](Local_id i, Local_id j, std::uint8_t f) {
      if(f == 0) to_search.emplace_back(i, j);
    });
    const double beta_up = CGAL::to_interval(beta).second;
    search_and_keep(to_search, std::sqrt(2 * beta_up - 1) / 2,
                    [&](const Point& p, const Point& q, const Point& v) { return lune.kills_lune(p, q, v); });
    return to_input_edges(to_search);
  }

  // Euclidean minimum spanning tree. MST ⊆ RNG(open): removing an edge pq that has a witness v in
  // its open lune never removes a tree edge (pv and qv are strictly shorter, so they come first
  // in the total order by length then index pair and already connect p and q), so Kruskal runs on
  // the triangulation edges that survive the ring's lune test, without any search.
  std::vector<Edge> minimum_spanning_tree() const
  {
    const Tests lune(gt_, Neighborhood::open, FT(2));
    const auto cand = candidates(nullptr, &lune, false);
    typedef Kruskal_item<Local_id> Item;
    std::vector<Item> items;
    reserve_on_huge_pages(items, cand.neighbors.size()); // at most one item per triangulation edge
    cand.for_each_edge([&](Local_id a, Local_id b, std::uint8_t f) {
      if(f != 0) return;
      std::size_t i = input_index_[a], j = input_index_[b];
      if(j < i) { std::swap(i, j); std::swap(a, b); }
      double w = 0;
      for(int k = 0; k < D; ++k) {
        const double d = CGAL::to_double(points_[a].cartesian(k)) - CGAL::to_double(points_[b].cartesian(k));
        w += d * d;
      }
      items.push_back({w, i, j, a, b});
    });
    // Squared lengths of D terms in double carry a relative error below (D+2)·2^-53: neighbours
    // further apart than 1e-14 relatively are in the right order for sure. Other number types
    // are ordered exactly throughout.
    constexpr bool rounded = std::is_same<FT, double>::value && Is_filtered_kernel<GT>::value;
    const auto may_be_reordered = [](double a, double b) {
      return !(std::isfinite(b) && b > 1e-290 && a * (1 + 1e-14) < b * (1 - 1e-14));
    };
    const auto exact_compare = [&](const Item& x, const Item& y) {
      return Tools::compare_distance(gt_, points_[x.a], points_[x.b], points_[y.a], points_[y.b]);
    };
    std::vector<Edge> tree = exact_kruskal(std::move(items), points_.size(), may_be_reordered, exact_compare, rounded);
    std::sort(tree.begin(), tree.end());
    return tree;
  }

private:
  Delaunay_candidates<GT, D> candidates(const Tests* ball, const Tests* lune, bool groups) const
  {
    return Delaunay_candidate_builder<ConcurrencyTag, GT, D, Triangulation>(gt_, dt_, points_, ball, lune, groups).build();
  }

  // Pairs inside co-spherical groups that are not triangulation edges.
  std::vector<Local_edge> group_pairs(const Delaunay_candidates<GT, D>& cand) const
  {
    std::vector<Local_edge> pairs;
    for(const auto& g : cand.cospherical_groups)
      for(std::size_t a = 0; a < g.size(); ++a)
        for(std::size_t b = a + 1; b < g.size(); ++b) {
          const Local_id i = g[a], j = g[b]; // sorted: i < j
          const auto first = cand.neighbors.begin() + cand.offsets[i];
          const auto last = cand.neighbors.begin() + cand.offsets[i + 1];
          if(!std::binary_search(first, last, j)) pairs.emplace_back(i, j);
        }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    return pairs;
  }

  // Keeps the pairs pq for which no other point v satisfies `kills(p, q, v)`. The killing region
  // must lie in the ball of radius `radius_factor · |pq|` centred at the midpoint of pq.
  template <class Kills>
  void search_and_keep(std::vector<Local_edge>& pairs, double radius_factor, const Kills& kills) const
  {
    if(pairs.empty()) return;
    typedef Box_hierarchy<D> Boxes;
    auto intervals = [&](Local_id id) {
      std::pair<typename Boxes::Coords, typename Boxes::Coords> box;
      for(int i = 0; i < D; ++i) {
        const std::pair<double, double> c = CGAL::to_interval(points_[id].cartesian(i));
        box.first[i] = c.first;
        box.second[i] = c.second;
      }
      return box;
    };
    const Boxes boxes(ids_, intervals);
    std::vector<char> keep(pairs.size(), 1);
    for_each_chunk<ConcurrencyTag>(pairs.size(), [&](std::size_t begin, std::size_t end) {
      for(std::size_t k = begin; k < end; ++k) {
        const Local_id a = pairs[k].first, b = pairs[k].second;
        const auto pa = intervals(a), pb = intervals(b);
        const auto query = query_of_midpoint_ball<D>(pa.first, pa.second, pb.first, pb.second, radius_factor);
        const Point& p = points_[a];
        const Point& q = points_[b];
        keep[k] = !boxes.find_any(query, [&](Local_id v) {
          return v != a && v != b && kills(p, q, points_[v]);
        });
      }
    });
    std::size_t out = 0;
    for(std::size_t k = 0; k < pairs.size(); ++k)
      if(keep[k]) pairs[out++] = pairs[k];
    pairs.resize(out);
  }

  // Input-index edges in ascending order, by the linear sort of `sort_input_edges_in_place()`:
  // cheaper than a global sort of millions of pairs.
  std::vector<Edge> to_input_edges(const std::vector<Local_edge>& local) const
  {
    return sorted_input_edges<ConcurrencyTag>(local, input_index_);
  }

  const GT& gt_;
  const Triangulation& dt_;
  const std::vector<Point>& points_;
  const std::vector<std::size_t>& input_index_;
  const std::vector<Local_id>& ids_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_GRAPH_BUILDER_H
