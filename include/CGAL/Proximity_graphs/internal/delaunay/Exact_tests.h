// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_EXACT_TESTS_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_EXACT_TESTS_H

#include <CGAL/Proximity_graphs/Neighborhood.h>
#include <CGAL/Proximity_graphs/internal/delaunay/Dimension_tools.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Filtered_predicate_selector.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The "does v remove edge pq" tests of the lune and ball graphs, with the neighbourhood policy
// applied. All decisions are the traits' exact predicates; for a filtered kernel on doubles
// (Epick) a semi-static filter answers first, because these tests run tens of millions of times
// and the interval filter of `Filtered_predicate` costs a rounding-mode switch per call.
template <class GT, int D>
class Exact_tests
{
  typedef Dimension_tools<GT, D> Tools;
  typedef typename Tools::Point Point;
  typedef typename GT::FT FT;

  static constexpr bool use_static_filter =
    std::is_same<FT, double>::value && Is_filtered_kernel<GT>::value;

  // Inputs whose coordinate differences lie in this range can neither overflow nor lose the
  // bound below to underflow.
  static bool in_safe_range(double m) { return m > 1e-130 && m < 1e130; }

  // Bound on the rounding error of a degree-2 expression of at most D products, in units of the
  // product of the magnitudes: a D-term dot product of rounded differences errs by at most
  // (D+2)·D·2^-53 times max|a|·max|b|, and the lune's second term adds as much again (see the
  // derivation in doc/). 4e-15 covers D <= 3 with a margin.
  static constexpr double error_factor = 4e-15;

public:
  Exact_tests(const GT& gt, Neighborhood policy, const FT& beta = FT(1))
    : gt_(gt), closed_(policy == Neighborhood::closed), beta_(beta)
  {
    if constexpr(use_static_filter)
      beta_static_ok_ = (beta_ >= 1 && beta_ <= 1e20);
  }


  // Does `v` lie in the diametral ball of `pq` (policy applied)? `v` must differ from `p` and `q`.
  bool kills_gabriel(const Point& p, const Point& q, const Point& v) const
  {
    if constexpr(use_static_filter) {
      // v is strictly inside the ball iff (v-p).(v-q) < 0, on its sphere iff = 0.
      double s = 0, m1 = 0, m2 = 0;
      for(int i = 0; i < D; ++i) {
        const double a = v.cartesian(i) - p.cartesian(i), b = v.cartesian(i) - q.cartesian(i);
        s += a * b;
        m1 = (std::max)(m1, std::fabs(a));
        m2 = (std::max)(m2, std::fabs(b));
      }
      if(in_safe_range(m1) && in_safe_range(m2)) {
        const double bound = error_factor * m1 * m2;
        if(s > bound) return false;
        if(s < -bound) return true;
      }
    }
    const Bounded_side side = Tools::side_of_diametral_ball(gt_, p, q, v);
    return side == ON_BOUNDED_SIDE || (closed_ && side == ON_BOUNDARY);
  }

  // Does `v` lie in the β-lune of `pq` (policy applied)? `v` must differ from `p` and `q`.
  bool kills_lune(const Point& p, const Point& q, const Point& v) const
  {
    if constexpr(use_static_filter) {
      if(beta_static_ok_) {
        // Signs of  beta (v-p).(q-p) - |v-p|^2  and  beta (v-q).(p-q) - |v-q|^2 (function_objects.h).
        const int sp = lune_term_sign(p, q, v);
        if(sp < 0) return false;
        const int sq = lune_term_sign(q, p, v);
        if(sq < 0) return false;
        if(sp > 0 && sq > 0) return true; // strictly inside both balls
      }
    }
    const Bounded_side side = Tools::side_of_lune(gt_, p, q, v, beta_);
    return side == ON_BOUNDED_SIDE || (closed_ && side == ON_BOUNDARY);
  }

  // The same two tests from the rounded squared lengths of the triangle pqv (as computed by
  // `squared_length()`), which a triangulation cell provides for all its edges at once:
  // 2 (v-p).(v-q) = |pv|^2 + |qv|^2 - |pq|^2 and 2 (v-p).(q-p) = |pv|^2 + |pq|^2 - |qv|^2.
  // Returns 1 (v removes pq), 0 (it does not), or -1 when rounding leaves the answer open and
  // the exact test must decide. Each squared length errs by at most (D+2)·2^-53 relatively; a
  // linear combination then errs by less than 2e-15 times the sum of its absolute terms.
  static constexpr bool has_squared_length_filter = use_static_filter;

  template <class P = Point>
  static double squared_length(const P& p, const P& q)
  {
    double s = 0;
    for(int i = 0; i < D; ++i) {
      const double d = p.cartesian(i) - q.cartesian(i);
      s += d * d;
    }
    return s;
  }

  int gabriel_from_squared_lengths(double pq, double pv, double qv) const
  {
    if(!squared_lengths_safe(pq, pv, qv)) return -1;
    return gabriel_from_safe_squared_lengths(pq, pv, qv);
  }

  // The same without the range check, for callers that check each length once
  // (`squared_length_safe()`); computed without branches.
  static int gabriel_from_safe_squared_lengths(double pq, double pv, double qv)
  {
    const double value = pv + qv - pq; // sign of (v-p).(v-q)
    const double bound = 2e-15 * (pv + qv + pq);
    const bool kill = value < -bound, keep = value > bound;
    return int(kill) - int(!kill & !keep);
  }

  static bool squared_length_safe(double a) { return a > 1e-280 && a < 1e280; }

  int lune_from_squared_lengths(double pq, double pv, double qv) const
  {
    if(!beta_static_ok_ || !squared_lengths_safe(pq, pv, qv)) return -1;
    // 2 (beta (v-p).(q-p) - |pv|^2) = beta (pv + pq - qv) - 2 pv, and symmetrically for q
    const double b = beta_;
    const double in_p = b * (pv + pq - qv) - 2 * pv, bound_p = 2e-15 * (b * (pv + pq + qv) + 2 * pv);
    if(in_p < -bound_p) return 0;
    const double in_q = b * (qv + pq - pv) - 2 * qv, bound_q = 2e-15 * (b * (pv + pq + qv) + 2 * qv);
    if(in_q < -bound_q) return 0;
    if(in_p > bound_p && in_q > bound_q) return 1;
    return -1;
  }

private:
  static bool squared_lengths_safe(double a, double b, double c)
  {
    return squared_length_safe(a) && squared_length_safe(b) && squared_length_safe(c);
  }

  // Certified sign of beta (v-a).(b-a) - |v-a|^2: +1 or -1, or 0 when the filter cannot decide.
  int lune_term_sign(const Point& a, const Point& b, const Point& v) const
  {
    double dot = 0, sq = 0, m1 = 0, m2 = 0;
    for(int i = 0; i < D; ++i) {
      const double x = v.cartesian(i) - a.cartesian(i), y = b.cartesian(i) - a.cartesian(i);
      dot += x * y;
      sq += x * x;
      m1 = (std::max)(m1, std::fabs(x));
      m2 = (std::max)(m2, std::fabs(y));
    }
    if(!in_safe_range(m1) || !in_safe_range(m2)) return 0;
    const double value = beta_ * dot - sq;
    const double bound = error_factor * (beta_ * m1 * m2 + m1 * m1);
    if(value > bound) return 1;
    if(value < -bound) return -1;
    return 0;
  }

  GT gt_;
  bool closed_;
  FT beta_;
  bool beta_static_ok_ = false;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_EXACT_TESTS_H
