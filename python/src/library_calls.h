// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The calls of core.h as templates of the kernel: the points made into Point_2, Point_3 or Point_d
// (the kernel's own coordinates: doubles for Epick, exact rationals for Epeck), then make_graph()
// or verify_graph() with the request's arguments, as the command-line program calls them.

#ifndef PROXIMITY_GRAPHS_PYTHON_LIBRARY_CALLS_H
#define PROXIMITY_GRAPHS_PYTHON_LIBRARY_CALLS_H

#include "core.h"

#include <CGAL/Epeck_d.h>
#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/k_nearest_neighbor_graph.h>
#include <CGAL/Proximity_graphs/make_graph.h>
#include <CGAL/Proximity_graphs/parameters.h>
#include <CGAL/Proximity_graphs/verify_graph.h>
#include <CGAL/tags.h>

#include <gmp.h>

#include <chrono>
#include <iterator>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace pg_python {

typedef CGAL::Epick Inexact_kernel;
typedef CGAL::Epeck Exact_kernel;

template <class K> struct Kernel_d;
template <> struct Kernel_d<Inexact_kernel> { typedef CGAL::Epick_d<CGAL::Dynamic_dimension_tag> type; };
template <> struct Kernel_d<Exact_kernel> { typedef CGAL::Epeck_d<CGAL::Dynamic_dimension_tag> type; };

// Dim 2 and 3: the kernel's points; 0: Point_d of its d-dimensional kernel.
template <class K, int Dim> struct Point_type { typedef typename Kernel_d<K>::type::Point_d type; };
template <class K> struct Point_type<K, 2> { typedef typename K::Point_2 type; };
template <class K> struct Point_type<K, 3> { typedef typename K::Point_3 type; };

// A rational text "p", "-p" or "p/q" (the module writes them from Python's fractions) as a number
// of type Number (an exact rational, or Epeck's FT); values that are doubles are made from the
// double (the same value, cheaper for the lazy FT).
template <class Number>
Number exact_number(const std::string& text, std::size_t index)
{
  mpq_t q;
  mpq_init(q);
  if(mpq_set_str(q, text.c_str(), 10) != 0 || mpz_sgn(mpq_denref(q)) == 0) {
    mpq_clear(q);
    throw PG::Invalid_input("not a rational number: '" + text + "'", index);
  }
  mpq_canonicalize(q);
  const double d = mpq_get_d(q);
  mpq_t back;
  mpq_init(back);
  mpq_set_d(back, d);
  const bool is_double = mpq_equal(back, q) != 0;
  mpq_clear(back);
  Number value = is_double ? Number(d) : Number(CGAL::Exact_rational(q));
  mpq_clear(q);
  return value;
}

template <class K>
typename K::FT coordinate(const Points& p, std::size_t at)
{
  if constexpr(std::is_same<K, Exact_kernel>::value) return exact_number<typename K::FT>(p.exact[at], at / p.d);
  else return p.values[at];
}

template <class K, int Dim>
std::vector<typename Point_type<K, Dim>::type> make_points(const Points& p)
{
  typedef typename K::FT FT;
  std::vector<typename Point_type<K, Dim>::type> points;
  points.reserve(p.n);
  std::vector<FT> row(p.d);
  for(std::size_t i = 0; i < p.n; ++i) {
    for(std::size_t k = 0; k < p.d; ++k) row[k] = coordinate<K>(p, i * p.d + k);
    if constexpr(Dim == 2) points.emplace_back(row[0], row[1]);
    else if constexpr(Dim == 3) points.emplace_back(row[0], row[1], row[2]);
    else points.emplace_back(int(p.d), row.begin(), row.end());
  }
  return points;
}

template <class K>
typename K::FT real_argument(double value, const std::string& exact)
{
  if constexpr(std::is_same<K, Exact_kernel>::value) return exact_number<typename K::FT>(exact, PG::Invalid_input::npos);
  else return value;
}

template <class K>
PG::Graph_arguments<typename K::FT> graph_arguments(const Graph_request& q)
{
  PG::Graph_arguments<typename K::FT> a;
  a.neighborhood = q.neighborhood;
  a.beta = real_argument<K>(q.beta, q.beta_exact);
  a.r = q.r;
  a.prune_factor = q.prune_factor;
  a.strict = q.strict;
  a.radius = real_argument<K>(q.radius, q.radius_exact);
  a.k = q.k;
  a.symmetry = q.symmetry;
  a.pca_neighbors = q.pca_neighbors;
  a.minimum_axis_ratio = q.minimum_axis_ratio;
  return a;
}

inline auto duplicates_parameter(const Graph_request& q)
{
  return PG::parameters::duplicates(q.reject_duplicates ? PG::Duplicates_policy::reject : PG::Duplicates_policy::merge);
}

// Calls f(points) with the points of the input's dimension.
template <class K, class F>
auto with_points(const Points& p, const F& f)
{
  if(p.d == 2) return f(make_points<K, 2>(p));
  if(p.d == 3) return f(make_points<K, 3>(p));
  return f(make_points<K, 0>(p));
}

inline Graph_data graph_data(PG::Edge_list&& g)
{
  Graph_data d;
  d.result = PG::Graph_result::edge_list;
  d.number_of_points = g.number_of_points;
  d.edges = std::move(g.edges);
  d.duplicate_groups = std::move(g.duplicate_groups);
  return d;
}

inline Graph_data graph_data(PG::Influence_graph&& g)
{
  Graph_data d;
  d.result = PG::Graph_result::influence_graph;
  d.number_of_points = g.number_of_points;
  d.edges = std::move(g.edges);
  d.duplicate_groups = std::move(g.duplicate_groups);
  d.is_virtual = std::move(g.is_virtual);
  d.radius = std::move(g.radius);
  d.radius_witness = std::move(g.radius_witness);
  d.prune_threshold = g.prune_threshold;
  return d;
}

inline Graph_data graph_data(PG::Ellipsoidal_influence_graph&& g)
{
  const int dimension = g.dimension;
  std::vector<double> semi_axes = std::move(g.semi_axes), axes = std::move(g.axes), scale = std::move(g.scale);
  Graph_data d = graph_data(static_cast<PG::Influence_graph&&>(g));
  d.result = PG::Graph_result::ellipsoidal_influence_graph;
  d.dimension = dimension;
  d.semi_axes = std::move(semi_axes);
  d.axes = std::move(axes);
  d.scale = std::move(scale);
  return d;
}

inline Graph_data graph_data(PG::Nearest_neighbor_lists&& g)
{
  Graph_data d;
  d.result = PG::Graph_result::nearest_neighbor_lists;
  d.number_of_points = g.number_of_points;
  d.k = g.k;
  d.lists = std::move(g.neighbors);
  d.duplicate_groups = std::move(g.duplicate_groups);
  return d;
}

template <class K, class Tag>
Graph_data build_graph(const Points& p, const Graph_request& q)
{
  const auto arguments = graph_arguments<K>(q);
  return with_points<K>(p, [&](const auto& points) {
    const auto start = std::chrono::steady_clock::now();
    PG::Any_graph g = PG::make_graph<Tag>(q.kind, points, arguments, duplicates_parameter(q));
    const std::chrono::duration<double> seconds = std::chrono::steady_clock::now() - start;
    Graph_data d = std::visit([](auto&& graph) { return graph_data(std::move(graph)); }, std::move(g));
    d.library_seconds = seconds.count();
    return d;
  });
}

template <class K, class Tag>
Verification verify(const Points& p, const Graph_request& q, const std::vector<PG::Edge>& candidate)
{
  const auto arguments = graph_arguments<K>(q);
  return with_points<K>(p, [&](const auto& points) {
    Verification v;
    v.summary = PG::verify_graph<Tag>(q.kind, points, arguments, candidate, std::back_inserter(v.reports),
                                      duplicates_parameter(q));
    return v;
  });
}

} // namespace pg_python

#endif // PROXIMITY_GRAPHS_PYTHON_LIBRARY_CALLS_H
