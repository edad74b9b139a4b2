// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_GRAPH_VERIFIER_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_GRAPH_VERIFIER_H

#include <CGAL/Proximity_graphs/Graph_verification.h>
#include <CGAL/Proximity_graphs/graph_kinds.h>
#include <CGAL/Proximity_graphs/make_graph.h>
#include <CGAL/Proximity_graphs/internal/input/Input_sites.h>
#include <CGAL/Proximity_graphs/internal/verification/Candidate_edges.h>
#include <CGAL/Proximity_graphs/internal/verification/Empty_sphere_program.h>
#include <CGAL/Proximity_graphs/internal/verification/Neighborhood_witnesses.h>
#include <CGAL/Proximity_graphs/internal/verification/Spanning_tree_check.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The pieces of the true graph that the certificates need, whatever its result type.
struct True_graph
{
  True_graph() = default;
  True_graph(const True_graph&) = delete; // `edges` may point into the object itself
  True_graph& operator=(const True_graph&) = delete;

  std::size_t number_of_points = 0;
  std::vector<std::vector<std::size_t>> duplicate_groups;
  const std::vector<Edge>* edges = nullptr; // what the candidate must equal: sorted, real edges only
  std::vector<Edge> real_edges;             // pruned radius graphs: the real edges (else `edges` is the graph's)
  std::vector<Edge> virtual_edges;          // pruned radius graphs: the virtual edges, sorted
  const Influence_graph* influence = nullptr;
  const Ellipsoidal_influence_graph* ellipsoids = nullptr;
  const Nearest_neighbor_lists* lists = nullptr;
};

inline void read_true_graph(const Any_graph& g, True_graph& t)
{
  std::visit([&t](const auto& x) {
    t.number_of_points = x.number_of_points;
    t.duplicate_groups = x.duplicate_groups;
  }, g);
  if(const auto* e = std::get_if<Edge_list>(&g)) t.edges = &e->edges;
  else if(const auto* l = std::get_if<Nearest_neighbor_lists>(&g)) t.lists = l;
  else {
    const Influence_graph* ig = std::get_if<Influence_graph>(&g);
    if(ig == nullptr) {
      t.ellipsoids = &std::get<Ellipsoidal_influence_graph>(g);
      ig = t.ellipsoids;
    }
    t.influence = ig;
    t.edges = &ig->edges;
    if(std::find(ig->is_virtual.begin(), ig->is_virtual.end(), 1) != ig->is_virtual.end()) {
      t.real_edges = ig->real_edges();
      t.virtual_edges = ig->virtual_edges();
      t.edges = &t.real_edges;
    }
  }
}

// The radius of the ellipsoid of point p in the direction of q (doubles, for the report).
template <class FT>
double ellipsoid_radius_toward(const Exact_coordinates<FT>& exact, const Ellipsoidal_influence_graph& g, std::size_t p,
                               std::size_t q)
{
  const int d = exact.dimension();
  std::vector<double> w(static_cast<std::size_t>(d));
  double w2 = 0;
  for(int k = 0; k < d; ++k) {
    w[std::size_t(k)] = exact.approximate_coordinate(q, k) - exact.approximate_coordinate(p, k);
    w2 += w[std::size_t(k)] * w[std::size_t(k)];
  }
  const double* s = g.shape_of(p);
  double n = 0;
  for(int j = 0; j < d; ++j)
    for(int k = 0; k < d; ++k) n += w[std::size_t(j)] * s[j * d + k] * w[std::size_t(k)];
  return std::sqrt(w2) * g.scale[p] * g.radius[p] / std::sqrt(n);
}

// The Delaunay neighbours of every site, from the edges of the Delaunay graph.
inline std::vector<std::vector<std::size_t>> adjacency_of(std::size_t n, const std::vector<Edge>& edges)
{
  std::vector<std::vector<std::size_t>> adjacent(n);
  for(const Edge& e : edges) {
    adjacent[e.first].push_back(e.second);
    adjacent[e.second].push_back(e.first);
  }
  return adjacent;
}

template <class FT>
Empty_sphere_answer empty_sphere_answer(const Exact_coordinates<FT>& exact,
                                        const std::vector<std::vector<std::size_t>>& adjacent, const Edge& e)
{
  std::vector<std::size_t> around = adjacent[e.first];
  around.insert(around.end(), adjacent[e.second].begin(), adjacent[e.second].end());
  std::sort(around.begin(), around.end());
  around.erase(std::unique(around.begin(), around.end()), around.end());
  return empty_sphere_program(exact, e.first, e.second, around);
}

// Directed neighbour lists: each site's row of the candidate against its true row. The rows are
// the candidate's pairs grouped by their first index in the order given (a stable counting sort),
// `search()` gives the exact distance ranks of the extra entries.
template <class Search>
void check_lists(const Site_indices& sites, const std::vector<Edge>& candidate, const Nearest_neighbor_lists& lists,
                 const Search& search, std::vector<Edge_report>& reports)
{
  const std::size_t n = sites.size();
  std::vector<std::size_t> start(n + 1, 0), row_entries;
  std::vector<Edge> kept;
  kept.reserve(candidate.size());
  for(const Edge& e : candidate)
    if(keep_site_edge(e, sites, true, reports)) {
      kept.push_back(e);
      ++start[e.first + 1];
    }
  for(std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
  row_entries.resize(kept.size());
  {
    std::vector<std::size_t> next(start.begin(), start.end() - 1);
    for(const Edge& e : kept) row_entries[next[e.first]++] = e.second;
  }
  std::vector<std::uint32_t> true_position(n, 0), seen(n, 0);
  for(std::size_t i = 0; i < n; ++i) {
    if(!sites.is_site(i)) continue;
    const std::size_t* truth = lists.neighbors_begin(i);
    const std::size_t k = lists.k;
    for(std::size_t t = 0; t < k; ++t) true_position[truth[t]] = std::uint32_t(t + 1);
    for(std::size_t c = start[i]; c < start[i + 1]; ++c) {
      const std::size_t j = row_entries[c], rank = c - start[i] + 1;
      if(seen[j] == 0 && true_position[j] == rank) { // the common case: in place
        seen[j] = 1;
        continue;
      }
      Edge_report r;
      r.i = i;
      r.j = j;
      r.rank = rank;
      if(seen[j] != 0) {
        r.verdict = Edge_verdict::repeated;
        reports.push_back(std::move(r));
        continue;
      }
      seen[j] = 1;
      if(true_position[j] == 0) {
        r.verdict = Edge_verdict::extra;
        r.reason = Edge_reason::not_nearest;
        r.witnesses.assign(truth, truth + k);
        r.true_rank = search(i, j);
      } else {
        r.verdict = Edge_verdict::misranked;
        r.reason = Edge_reason::in_graph;
        r.true_rank = true_position[j];
      }
      reports.push_back(std::move(r));
    }
    for(std::size_t t = 0; t < k; ++t)
      if(seen[truth[t]] == 0) {
        Edge_report r;
        r.verdict = Edge_verdict::missing;
        r.i = i;
        r.j = truth[t];
        r.true_rank = t + 1;
        reports.push_back(std::move(r));
      }
    for(std::size_t t = 0; t < k; ++t) true_position[truth[t]] = 0;
    for(std::size_t c = start[i]; c < start[i + 1]; ++c) seen[row_entries[c]] = 0;
  }
}

template <class ConcurrencyTag, class PointRange, class AFT, class EdgeRange, class NP>
std::vector<Edge_report> verify_graph(Graph_kind kind, const PointRange& points, const Graph_arguments<AFT>& arguments,
                                      const EdgeRange& candidate_range, const NP& np, Verification_summary& summary)
{
  typedef typename Metric_range_helper<PointRange, NP>::FT FT;
  // The Delaunay triangulation is checked against the Delaunay graph (empty spheres).
  const Graph_kind built = kind == Graph_kind::delaunay_triangulation ? Graph_kind::delaunay : kind;
  const Any_graph graph = make_graph<ConcurrencyTag>(built, points, arguments, np);
  True_graph truth;
  read_true_graph(graph, truth);
  const std::size_t n = truth.number_of_points;
  const Site_indices sites(n, truth.duplicate_groups);
  const std::vector<Edge> candidate = checked_candidate(candidate_range, n);
  summary = Verification_summary();
  summary.candidate_edges = candidate.size();
  std::vector<Edge_report> reports;

  // The exact coordinates and the search structure are made only when a certificate needs them.
  std::optional<Input_sites<FT>> input_storage;
  const auto input = [&]() -> const Input_sites<FT>& {
    if(!input_storage) input_storage.emplace(read_input_sites(points, np));
    return *input_storage;
  };
  std::unique_ptr<Neighborhood_witnesses<FT>> search;
  const auto searcher = [&]() -> const Neighborhood_witnesses<FT>& {
    if(!search) search = std::make_unique<Neighborhood_witnesses<FT>>(input());
    return *search;
  };

  if(truth.lists != nullptr) {
    const bool ranks = kind == Graph_kind::k_nearest_neighbors;
    check_lists(sites, candidate, *truth.lists, [&](std::size_t i, std::size_t j) -> std::size_t {
      return ranks ? searcher().rank(sites.position[i], sites.position[j]) : 0;
    }, reports);
    summary.true_edges = directed_neighbor_edges(*truth.lists).size();
  } else if(kind == Graph_kind::minimum_spanning_tree) {
    std::vector<Edge> given;
    for(const Edge& e : candidate) given.emplace_back((std::min)(e.first, e.second), (std::max)(e.first, e.second));
    sort_input_edges_in_place<CGAL::Sequential_tag>(given, n);
    summary.true_edges = truth.edges->size();
    if(given == *truth.edges) {
      summary.components = truth.edges->empty() ? (n > 0 ? 1 : 0) : 1;
    } else {
      check_spanning_tree(input().exact, sites, candidate, *truth.edges, reports, summary);
    }
  } else {
    summary.true_edges = truth.edges->size();
    const std::vector<Edge> given = undirected_site_edges(candidate, sites, reports);
    const std::vector<Edge> extra = edge_difference(given, *truth.edges);
    const std::vector<Edge> missing = edge_difference(*truth.edges, given);
    const bool delaunay = built == Graph_kind::delaunay;
    std::vector<std::vector<std::size_t>> adjacent;
    if(delaunay && (!extra.empty() || (kind == Graph_kind::delaunay_triangulation && !missing.empty())))
      adjacent = adjacency_of(n, *truth.edges);
    const Neighborhood closed_or_open =
      parameters::choose_parameter(parameters::get_parameter(np, internal_np::neighborhood), arguments.neighborhood);
    const bool closed = closed_or_open == Neighborhood::closed;

    for(const Edge& e : missing) {
      Edge_report r;
      r.verdict = Edge_verdict::missing;
      r.i = e.first;
      r.j = e.second;
      if(kind == Graph_kind::delaunay_triangulation &&
         empty_sphere_answer(input().exact, adjacent, e).status != Empty_sphere_status::in_every_triangulation)
        continue; // some Delaunay triangulation leaves it out
      reports.push_back(std::move(r));
    }
    for(const Edge& e : extra) {
      Edge_report r;
      r.verdict = Edge_verdict::extra;
      r.i = e.first;
      r.j = e.second;
      const auto& exact = input().exact;
      r.length = exact.approximate_distance(e.first, e.second);
      switch(built) {
      case Graph_kind::gabriel:
      case Graph_kind::relative_neighborhood:
      case Graph_kind::beta_skeleton: {
        const FT beta = built == Graph_kind::gabriel                 ? FT(1)
                        : built == Graph_kind::relative_neighborhood ? FT(2)
                                                                     : FT(arguments.beta);
        const auto w = searcher().lowest(sites.position[e.first], sites.position[e.second], beta, closed);
        if(!w) throw std::logic_error("verify_graph: no site in the neighbourhood of an edge outside the graph");
        r.reason = w->side == ON_BOUNDED_SIDE ? Edge_reason::site_inside : Edge_reason::site_on_boundary;
        r.witnesses = {w->site};
        r.values = searcher().values(e.first, e.second, w->site, beta);
        break;
      }
      case Graph_kind::delaunay: {
        const Empty_sphere_answer a = empty_sphere_answer(exact, adjacent, e);
        if(a.status != Empty_sphere_status::not_delaunay)
          throw std::logic_error("verify_graph: an empty sphere through an edge outside the Delaunay graph");
        r.reason = Edge_reason::not_delaunay;
        r.witnesses = a.sites;
        r.weights = a.weights;
        r.segment_parameter = a.parameter;
        break;
      }
      case Graph_kind::sphere_of_influence:
      case Graph_kind::ellipsoidal_sphere_of_influence: {
        const Influence_graph& g = *truth.influence;
        if(std::binary_search(truth.virtual_edges.begin(), truth.virtual_edges.end(), e)) {
          r.reason = Edge_reason::virtual_edge;
          r.radius_i = g.prune_threshold;
        } else {
          r.reason = Edge_reason::beyond_radii;
          if(truth.ellipsoids != nullptr) {
            r.radius_i = ellipsoid_radius_toward(exact, *truth.ellipsoids, e.first, e.second);
            r.radius_j = ellipsoid_radius_toward(exact, *truth.ellipsoids, e.second, e.first);
          } else {
            r.radius_i = g.radius[e.first];
            r.radius_j = g.radius[e.second];
          }
        }
        break;
      }
      case Graph_kind::unit_disk:
        r.reason = Edge_reason::beyond_radius;
        r.radius_i = CGAL::to_double(arguments.radius);
        break;
      default: { // the undirected neighbour graphs
        r.reason = Edge_reason::not_nearest;
        if(built == Graph_kind::k_nearest_neighbors) {
          r.true_rank = searcher().rank(sites.position[e.first], sites.position[e.second]);
          r.reverse_rank = searcher().rank(sites.position[e.second], sites.position[e.first]);
        }
        break;
      }
      }
      reports.push_back(std::move(r));
    }
  }

  std::stable_sort(reports.begin(), reports.end(), [](const Edge_report& a, const Edge_report& b) {
    return std::tie(a.i, a.j) < std::tie(b.i, b.j);
  });
  for(const Edge_report& r : reports) {
    switch(r.verdict) {
    case Edge_verdict::missing: ++summary.missing; break;
    case Edge_verdict::extra: ++summary.extra; break;
    case Edge_verdict::repeated: ++summary.repeated; break;
    case Edge_verdict::misranked: ++summary.misranked; break;
    }
  }
  if(kind == Graph_kind::minimum_spanning_tree) {
    summary.equal = reports.empty() && summary.components <= 1;
  } else {
    summary.equal = reports.empty();
  }
  return reports;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_GRAPH_VERIFIER_H
