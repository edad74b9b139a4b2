// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_EMPTY_SPHERE_PROGRAM_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_EMPTY_SPHERE_PROGRAM_H

#include <CGAL/Proximity_graphs/internal/arithmetic/Exact_coordinates.h>
#include <CGAL/Proximity_graphs/internal/verification/Exact_rationals.h>

#include <CGAL/QP_functions.h>
#include <CGAL/QP_models.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// Whether the pair pq of sites has an empty sphere through it, decided by one exact linear program
// over the lifted sites (manual, section "Verifying Other Implementations"). With the sites
// translated so that p is the origin and lifted to (v, |v|^2), the program is
//
//   minimise  sum_v y_v |v|^2 - z |q|^2   over y >= 0, z free,
//   subject to  sum_v y_v v = z q,  sum_v y_v = 1,
//
// the lowest point of the convex hull of the lifted sites v in `sites` above the line pq, measured
// from the lifted chord of p and q. By Farkas' lemma (the program's dual is the search for the
// centre of a sphere through p and q with every site of `sites` outside it):
//  - value < 0: no sphere through p and q has all sites outside or on it, so pq is not an edge of
//    the Delaunay graph; a basic optimal y has at most d + 1 non-zero weights, and it is the
//    certificate: the lifted combination lies below the lifted segment at x = z q, and then z is
//    in (0, 1) (beyond the segment the lower hull lies above the chord);
//  - value = 0: some sphere through p and q is empty but none has every site strictly outside:
//    pq is an edge of the Delaunay graph that some Delaunay triangulation leaves out;
//  - value > 0 or infeasible: a sphere through p and q has every site strictly outside, so pq is
//    an edge of every Delaunay triangulation.
// `sites` must hold every Delaunay neighbour of p other than q (of the Delaunay graph, closed
// empty spheres): the Voronoi cell of p is the intersection of the half-spaces of those
// neighbours, so centres on the bisector of pq that no neighbour of p reaches are centres of
// empty spheres; and a site equidistant from such a centre would be a Delaunay neighbour of p, so
// strict emptiness for the neighbours is strict emptiness for all. More sites do not change the
// answer.
enum class Empty_sphere_status
{
  not_delaunay,
  delaunay_not_in_every_triangulation,
  in_every_triangulation
};

struct Empty_sphere_answer
{
  Empty_sphere_status status = Empty_sphere_status::in_every_triangulation;
  std::vector<std::size_t> sites;    // not_delaunay: the sites of the certificate, ascending
  std::vector<std::string> weights;  // their weights, exact fractions
  std::string parameter;             // z, an exact fraction in (0, 1)
};

template <class FT>
Empty_sphere_answer empty_sphere_program(const Exact_coordinates<FT>& exact, std::size_t p, std::size_t q,
                                         const std::vector<std::size_t>& sites)
{
  typedef Exact_rational ET;
  const int d = exact.dimension();
  std::vector<std::size_t> others;
  for(std::size_t v : sites)
    if(v != p && v != q) others.push_back(v);
  const std::size_t m = others.size();
  Empty_sphere_answer answer;
  if(m == 0) return answer;
  // (The result type is spelled out: with gmpxx, Exact_rational's operators return expression
  // templates that would refer to the temporaries.)
  const auto offset = [&](std::size_t v, int k) -> ET {
    return exact_rational_of(exact.coordinate(v, k)) - exact_rational_of(exact.coordinate(p, k));
  };
  // Variables 0..m-1: y_v; m: z. Rows 0..d-1: sum y_v v_k - z q_k = 0; row d: sum y_v = 1.
  CGAL::Quadratic_program<ET> program(CGAL::EQUAL, true, ET(0), false, ET(0));
  ET q2(0);
  for(int k = 0; k < d; ++k) {
    const ET qk = offset(q, k);
    q2 += qk * qk;
    program.set_a(int(m), k, -qk);
  }
  program.set_l(int(m), false);
  program.set_c(int(m), -q2);
  for(std::size_t j = 0; j < m; ++j) {
    ET v2(0);
    for(int k = 0; k < d; ++k) {
      const ET vk = offset(others[j], k);
      v2 += vk * vk;
      program.set_a(int(j), k, vk);
    }
    program.set_a(int(j), d, ET(1));
    program.set_c(int(j), v2);
  }
  for(int k = 0; k < d; ++k) program.set_b(k, ET(0));
  program.set_b(d, ET(1));

  const CGAL::Quadratic_program_solution<ET> solution = CGAL::solve_linear_program(program, ET());
  if(solution.is_infeasible()) return answer;
  const auto value = solution.objective_value();
  const CGAL::Sign s = CGAL::sign(value.numerator()) * CGAL::sign(value.denominator());
  if(s == CGAL::POSITIVE) return answer;
  if(s == CGAL::ZERO) {
    answer.status = Empty_sphere_status::delaunay_not_in_every_triangulation;
    return answer;
  }
  answer.status = Empty_sphere_status::not_delaunay;
  std::vector<std::pair<std::size_t, ET>> support;
  auto x = solution.variable_values_begin();
  for(std::size_t j = 0; j <= m; ++j, ++x) {
    const ET value_j = ET(x->numerator()) / ET(x->denominator());
    if(j == m) answer.parameter = fraction_text(value_j);
    else if(!CGAL::is_zero(value_j)) support.emplace_back(others[j], value_j);
  }
  std::sort(support.begin(), support.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for(const auto& w : support) {
    answer.sites.push_back(w.first);
    answer.weights.push_back(fraction_text(w.second));
  }
  return answer;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_EMPTY_SPHERE_PROGRAM_H
