// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_ARITHMETIC_EXACT_COORDINATES_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_ARITHMETIC_EXACT_COORDINATES_H

#include <CGAL/Proximity_graphs/internal/platform/Memory_hints.h>
#include <CGAL/FPU.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Mpzf.h>
#include <CGAL/Uncertain.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The coordinates of a set of points in any dimension, as given (a flat array, `d` per point), and
// the exact distance predicates of the sphere-of-influence, unit-disk and nearest-neighbour graphs
// on them. Every predicate is the sign of a polynomial in the coordinates:
//  - with `double` coordinates (Epick, Epick_d, Simple_cartesian<double>) it is evaluated with
//    interval arithmetic first and, when the interval contains 0, exactly with `CGAL::Mpzf`, which
//    represents sums and products of doubles without rounding;
//  - with an exact number type (Epeck, Epeck_d, rationals) it is evaluated in that type.
// Callers filter with approximate distances first, so these run only on near-ties.
// Makes a lazy exact number compute its exact value, so that its interval becomes tight.
template <class T>
auto refine(const T& x, int) -> decltype(exact(x), void()) { exact(x); }
template <class T>
void refine(const T&, long) {}

// The midpoint of an interval, exact when the interval is a single double (halving both ends
// first would lose the last bit of a subnormal).
inline double interval_midpoint(const std::pair<double, double>& r)
{
  if(r.first == r.second) return r.first;
  const double width = r.second - r.first;
  return std::isfinite(width) ? r.first + width / 2 : r.first / 2 + r.second / 2;
}

template <class FT>
class Exact_coordinates
{
public:
  static constexpr bool is_double = std::is_same<FT, double>::value;

  Exact_coordinates() = default;
  Exact_coordinates(int d, Huge_page_vector<FT> coordinates) : d_(d), c_(std::move(coordinates)) {}
  Exact_coordinates(int d, const std::vector<FT>& coordinates) : d_(d), c_(coordinates.begin(), coordinates.end()) {}

  int dimension() const { return d_; }
  std::size_t size() const { return d_ == 0 ? 0 : c_.size() / std::size_t(d_); }
  const FT& coordinate(std::size_t i, int k) const { return c_[i * std::size_t(d_) + std::size_t(k)]; }

  // A double near coordinate k of point i: the coordinate itself when it is a double, else the
  // midpoint of the interval that encloses it; `approximation_error()` bounds the difference
  // (the interval's width plus a rounding unit).
  double approximate_coordinate(std::size_t i, int k) const { return approximate(coordinate(i, k)); }
  double approximation_error(std::size_t i, int k) const
  {
    if constexpr(is_double) return 0.0 * double(i + std::size_t(k));
    else {
      const std::pair<double, double> r = CGAL::to_interval(coordinate(i, k));
      return (r.second - r.first) + (std::max)(std::abs(r.first), std::abs(r.second)) * std::numeric_limits<double>::epsilon();
    }
  }
  const Huge_page_vector<FT>& coordinates() const { return c_; }

  // d(p,q) faithfully rounded (within one unit in the last place): the differences are formed
  // exactly as pairs of doubles, scaled by a power of two so that their squares neither overflow
  // nor underflow, and summed in double-double arithmetic; the square root of the rounded sum is
  // within 3/4 of an ulp. Exact number types go through their interval approximation, which is the
  // exact value for coordinates that are doubles; the result is for display and statistics only
  // (no decision uses it).
  double approximate_distance(std::size_t p, std::size_t q) const
  {
    if constexpr(!is_double) {
      // Coordinates that are not doubles: the exact squared distance, rounded, then its root.
      bool doubles = true;
      for(int k = 0; k < d_ && doubles; ++k) {
        const std::pair<double, double> a = CGAL::to_interval(coordinate(p, k)), b = CGAL::to_interval(coordinate(q, k));
        doubles = a.first == a.second && b.first == b.second;
      }
      if(!doubles) {
        const FT s = squared_distance([](const FT& x) -> const FT& { return x; }, p, q);
        refine(s, 0);
        // r <= sqrt(s) < next(r): within one ulp; corrected exactly from the approximate root.
        double r = std::sqrt(interval_midpoint(CGAL::to_interval(s)));
        const double inf = std::numeric_limits<double>::infinity();
        while(r > 0 && FT(r) * FT(r) > s) r = std::nextafter(r, 0.0);
        while(std::isfinite(r) && FT(std::nextafter(r, inf)) * FT(std::nextafter(r, inf)) <= s) r = std::nextafter(r, inf);
        return r;
      }
    }
    constexpr int max_d = 64;
    double small_hi[max_d], small_lo[max_d];
    std::vector<double> big_hi, big_lo;
    double* hi = small_hi;
    double* lo = small_lo;
    if(d_ > max_d) {
      big_hi.resize(std::size_t(d_));
      big_lo.resize(std::size_t(d_));
      hi = big_hi.data();
      lo = big_lo.data();
    }
    double magnitude = 0;
    for(int k = 0; k < d_; ++k)
      magnitude = (std::max)(magnitude, (std::max)(std::abs(approximate(coordinate(p, k))), std::abs(approximate(coordinate(q, k)))));
    // Near DBL_MAX a difference could overflow: bring the coordinates down first (exactly).
    const double pre = magnitude > std::ldexp(1.0, 1000) ? std::ldexp(1.0, -64) : 1.0;
    double largest = 0;
    for(int k = 0; k < d_; ++k) {
      two_sum(approximate(coordinate(p, k)) * pre, -approximate(coordinate(q, k)) * pre, hi[k], lo[k]);
      largest = (std::max)(largest, std::abs(hi[k]));
    }
    if(largest == 0) return 0;
    int e = 0;
    std::frexp(largest, &e);
    // The largest difference is brought to [1/2, 1); 2^-e is not a double beyond 2^1023.
    const bool in_range = e > -1000 && e < 1000;
    const double scale = in_range ? std::ldexp(1.0, -e) : 1.0;
    double sum = 0, error = 0;
    for(int k = 0; k < d_; ++k) {
      const double h = in_range ? hi[k] * scale : std::ldexp(hi[k], -e);
      const double l = in_range ? lo[k] * scale : std::ldexp(lo[k], -e);
      double square, square_error;
      two_product(h, h, square, square_error);
      double s, s_error;
      two_sum(sum, square, s, s_error);
      sum = s;
      error += s_error + square_error + 2 * h * l + l * l;
    }
    return std::ldexp(std::sqrt(sum + error), e) / pre;
  }

  bool equal(std::size_t p, std::size_t q) const
  {
    for(int k = 0; k < d_; ++k)
      if(!(coordinate(p, k) == coordinate(q, k))) return false;
    return true;
  }

  // D(p,a) against D(p,b).
  Comparison_result compare_distance(std::size_t p, std::size_t a, std::size_t b) const
  {
    return to_comparison(sign_of([&](const auto& cv) { return squared_distance(cv, p, a) - squared_distance(cv, p, b); }));
  }

  // D(x,a) against D(x,b) for a point x that is not in the set (its d coordinates at `x`).
  Comparison_result compare_distance_from(const FT* x, std::size_t a, std::size_t b) const
  {
    return to_comparison(sign_of([&](const auto& cv) {
      return squared_distance_of(cv, x, &coordinate(a, 0)) - squared_distance_of(cv, x, &coordinate(b, 0));
    }));
  }

  // d(p,q) against d(p,wp) + d(q,wq), without square roots: with A = D(p,q), B = D(p,wp),
  // C = D(q,wq) and t = A - B - C, d(p,q) < r_p + r_q iff t < 0 or t^2 < 4BC, and equality iff
  // t >= 0 and t^2 = 4BC.
  Comparison_result compare_distance_to_radius_sum(std::size_t p, std::size_t wp, std::size_t q, std::size_t wq) const
  {
    const Sign t = sign_of([&](const auto& cv) {
      return squared_distance(cv, p, q) - squared_distance(cv, p, wp) - squared_distance(cv, q, wq);
    });
    if(t == NEGATIVE) return SMALLER;
    return to_comparison(sign_of([&](const auto& cv) {
      const auto a = squared_distance(cv, p, q), b = squared_distance(cv, p, wp), c = squared_distance(cv, q, wq);
      const auto s = a - b - c;
      return s * s - 4 * b * c;
    }));
  }

  // d(p,q) against rho_p + rho_q, the radii in the direction w = q - p of the ellipsoids
  // (x - p)^T S_p (x - p) <= s_p^2 D(p,wp) and the same at q (manual, section "The Ellipsoid Test
  // Without Square Roots"). The shapes (d x d, row-major) and scales are doubles, taken exactly.
  // With N_p = w^T S_p w and M_p = s_p^2 D(p,wp), rho_p^2 = |w|^2 M_p / N_p, so d(p,q) <= rho_p
  // + rho_q iff 1 <= sqrt(M_p / N_p) + sqrt(M_q / N_q); with T = N_p N_q - N_p M_q - N_q M_p this
  // is T <= 0 or T^2 <= 4 N_p N_q M_p M_q, and equality iff T >= 0 and T^2 = 4 N_p N_q M_p M_q.
  Comparison_result compare_distance_to_ellipsoid_sum(std::size_t p, std::size_t wp, const double* shape_p, double scale_p,
                                                      std::size_t q, std::size_t wq, const double* shape_q,
                                                      double scale_q) const
  {
    const auto terms = [&](const auto& cv) {
      const auto form = [&](const double* shape) {
        auto n = cv(FT(0));
        for(int j = 0; j < d_; ++j) {
          const auto wj = cv(coordinate(q, j)) - cv(coordinate(p, j));
          auto row = cv(FT(shape[std::size_t(j) * std::size_t(d_) + std::size_t(j)])) * wj;
          for(int k = j + 1; k < d_; ++k) {
            const auto wk = cv(coordinate(q, k)) - cv(coordinate(p, k));
            const auto two_s = cv(FT(2 * shape[std::size_t(j) * std::size_t(d_) + std::size_t(k)]));
            row = row + two_s * wk;
          }
          n = n + row * wj;
        }
        return n;
      };
      const auto sp = cv(FT(scale_p)), sq = cv(FT(scale_q));
      const auto np = form(shape_p), nq = form(shape_q);
      const auto mp = sp * sp * squared_distance(cv, p, wp), mq = sq * sq * squared_distance(cv, q, wq);
      return std::array<decltype(np), 4>{{np, nq, mp, mq}};
    };
    const Sign t = sign_of([&](const auto& cv) {
      const auto x = terms(cv);
      return x[0] * x[1] - x[0] * x[3] - x[1] * x[2];
    });
    if(t == NEGATIVE) return SMALLER;
    return to_comparison(sign_of([&](const auto& cv) {
      const auto x = terms(cv);
      const auto s = x[0] * x[1] - x[0] * x[3] - x[1] * x[2];
      return s * s - 4 * x[0] * x[1] * x[2] * x[3];
    }));
  }

  // D(p, centroid of C + a) against D(p, centroid of C + b), C the `count` points at `chosen`:
  // with m = count + 1 and r = m p - sum(C), m^2 times each distance is D(r,a) and D(r,b), whose
  // difference is (b - a).(2r - a - b), of degree 2 in the coordinates.
  Comparison_result compare_centroid_distance(std::size_t p, const std::size_t* chosen, std::size_t count, std::size_t a,
                                              std::size_t b) const
  {
    const FT m(double(count + 1));
    return to_comparison(sign_of([&](const auto& cv) {
      auto s = cv(coordinate(a, 0)) - cv(coordinate(a, 0)); // 0 in the number type of cv
      for(int k = 0; k < d_; ++k) {
        auto r = cv(m) * cv(coordinate(p, k));
        for(std::size_t c = 0; c < count; ++c) r = r - cv(coordinate(chosen[c], k));
        s = s + (cv(coordinate(b, k)) - cv(coordinate(a, k))) * (r + r - cv(coordinate(a, k)) - cv(coordinate(b, k)));
      }
      return s;
    }));
  }

  // D(a,b) against D(c,d).
  Comparison_result compare_lengths(std::size_t a, std::size_t b, std::size_t c, std::size_t d) const
  {
    return to_comparison(sign_of([&](const auto& cv) { return squared_distance(cv, a, b) - squared_distance(cv, c, d); }));
  }

  // The sign of (v-p).(v-q): NEGATIVE iff v is strictly inside the ball of diameter pq.
  Sign diametral_ball_sign(std::size_t p, std::size_t q, std::size_t v) const
  {
    return sign_of([&](const auto& cv) { return dot(cv, v, p, v, q); });
  }

  // v against the lune of the beta-skeleton of p and q (beta >= 1): inside the ball on p's side iff
  // beta (v-p).(q-p) > |pv|^2, and on q's side iff beta (v-q).(p-q) > |qv|^2 (manual, section
  // "The β-Lune Test Without Square Roots").
  Bounded_side lune_side(std::size_t p, std::size_t q, std::size_t v, const FT& beta) const
  {
    const Sign a = sign_of([&](const auto& cv) { return cv(beta) * dot(cv, v, p, q, p) - dot(cv, v, p, v, p); });
    if(a == NEGATIVE) return ON_UNBOUNDED_SIDE;
    const Sign b = sign_of([&](const auto& cv) { return cv(beta) * dot(cv, v, q, p, q) - dot(cv, v, q, v, q); });
    if(b == NEGATIVE) return ON_UNBOUNDED_SIDE;
    return (a == POSITIVE && b == POSITIVE) ? ON_BOUNDED_SIDE : ON_BOUNDARY;
  }

  // D(p,q) against radius^2, `radius` exact.
  Comparison_result compare_squared_distance(std::size_t p, std::size_t q, const FT& radius) const
  {
    return to_comparison(sign_of([&](const auto& cv) {
      const auto r = cv(radius);
      return squared_distance(cv, p, q) - r * r;
    }));
  }

private:
  static void two_sum(double a, double b, double& s, double& error)
  {
    s = a + b;
    const double bb = s - a;
    error = (a - (s - bb)) + (b - bb);
  }
  static void two_product(double a, double b, double& product, double& error)
  {
    product = a * b;
    error = std::fma(a, b, -product);
  }
  static double approximate(const FT& x)
  {
    if constexpr(is_double) return x;
    else return interval_midpoint(CGAL::to_interval(x));
  }

  // (a - b).(c - d)
  template <class Converter>
  auto dot(const Converter& cv, std::size_t a, std::size_t b, std::size_t c, std::size_t d) const
  {
    auto s = (cv(coordinate(a, 0)) - cv(coordinate(b, 0))) * (cv(coordinate(c, 0)) - cv(coordinate(d, 0)));
    for(int k = 1; k < d_; ++k) s = s + (cv(coordinate(a, k)) - cv(coordinate(b, k))) * (cv(coordinate(c, k)) - cv(coordinate(d, k)));
    return s;
  }

  template <class Converter>
  auto squared_distance(const Converter& cv, std::size_t p, std::size_t q) const
  {
    return squared_distance_of(cv, &coordinate(p, 0), &coordinate(q, 0));
  }

  template <class Converter>
  auto squared_distance_of(const Converter& cv, const FT* x, const FT* y) const
  {
    auto t = cv(x[0]) - cv(y[0]);
    auto s = t * t;
    for(int k = 1; k < d_; ++k) {
      t = cv(x[k]) - cv(y[k]);
      s = s + t * t;
    }
    return s;
  }

  static Comparison_result to_comparison(Sign s)
  {
    return s == NEGATIVE ? SMALLER : (s == POSITIVE ? LARGER : EQUAL);
  }

  // The sign of `expression(cv)`, where `cv` converts a coordinate to the number type used.
  template <class Expression>
  static Sign sign_of(const Expression& expression)
  {
    if constexpr(is_double) {
      {
        CGAL::Protect_FPU_rounding<true> protection;
        try {
          const Uncertain<Sign> s = CGAL::sign(expression([](double x) { return Interval_nt<false>(x); }));
          if(is_certain(s)) return get_certain(s);
        } catch(Uncertain_conversion_exception&) {
        }
      }
      return CGAL::sign(expression([](double x) { return Mpzf(x); }));
    } else {
      return CGAL::sign(expression([](const FT& x) -> const FT& { return x; }));
    }
  }

  int d_ = 0;
  Huge_page_vector<FT> c_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_ARITHMETIC_EXACT_COORDINATES_H
