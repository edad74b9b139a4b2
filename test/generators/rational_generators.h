// Seeded generators of small point sets with rational coordinates that are not
// representable as doubles (thirds, sevenths, rational points on circles and
// spheres). They exercise the exact-input path: an exact kernel built from the
// rationals must give the same graphs as the oracle.

#ifndef PG_GENERATORS_RATIONAL_GENERATORS_H
#define PG_GENERATORS_RATIONAL_GENERATORS_H

#include "generators/point_generators.h"

#include <gmpxx.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace pg_gen {

template <std::size_t D>
using Rational_points = std::vector<std::array<mpq_class, D>>;

template <std::size_t D>
struct Named_rational_points {
  std::string family;
  Rational_points<D> points;
};

// n/d in canonical form (GMP's arithmetic requires canonical operands, and the
// two-argument constructor does not canonicalize).
inline mpq_class fraction(long n, long d)
{
  mpq_class q(n, d);
  q.canonicalize();
  return q;
}

inline mpq_class random_rational(Engine& e, long long num_range, long long max_den)
{
  return fraction(long(random_int(e, -num_range, num_range)), long(random_int(e, 1, max_den)));
}

// Rational points of the circle with rational centre c and radius R:
// c + R ((1 - t^2) / (1 + t^2), 2t / (1 + t^2)), t rational.
inline Rational_points<2> rational_circle(Engine& e, std::size_t n)
{
  const std::array<mpq_class, 2> c = {random_rational(e, 5, 3), random_rational(e, 5, 3)};
  const mpq_class R = fraction(long(random_int(e, 1, 7)), long(random_int(e, 1, 3)));
  Rational_points<2> pts;
  for (std::size_t k = 0; k < n; ++k) {
    const mpq_class t = random_rational(e, 6, 5);
    const mpq_class den = 1 + t * t;
    pts.push_back({c[0] + R * (1 - t * t) / den, c[1] + R * 2 * t / den});
  }
  return pts;
}

// Rational points of a sphere by inverse stereographic projection:
// c + R (2u, 2v, u^2 + v^2 - 1) / (1 + u^2 + v^2), u, v rational.
inline Rational_points<3> rational_sphere(Engine& e, std::size_t n)
{
  std::array<mpq_class, 3> c;
  for (auto& x : c) x = random_rational(e, 4, 3);
  const mpq_class R = fraction(long(random_int(e, 1, 5)), long(random_int(e, 1, 3)));
  Rational_points<3> pts;
  for (std::size_t k = 0; k < n; ++k) {
    const mpq_class u = random_rational(e, 4, 3), v = random_rational(e, 4, 3);
    const mpq_class den = 1 + u * u + v * v;
    pts.push_back({c[0] + R * 2 * u / den, c[1] + R * 2 * v / den, c[2] + R * (u * u + v * v - 1) / den});
  }
  return pts;
}

// A grid with spacing 1/3 (not representable in binary), random subset.
template <std::size_t D>
Rational_points<D> thirds_grid(Engine& e, std::size_t n)
{
  Rational_points<D> pts;
  for (const auto& p : integer_grid<D>(D == 2 ? 4 : 3)) {
    std::array<mpq_class, D> q;
    for (std::size_t k = 0; k < D; ++k) q[k] = fraction(long(p[k]), 3L);
    pts.push_back(q);
  }
  shuffle(e, pts);
  if (n < pts.size()) pts.resize(n);
  return pts;
}

// Exactly collinear: o + (k/7) d.
template <std::size_t D>
Rational_points<D> rational_collinear(Engine& e, std::size_t n)
{
  std::array<mpq_class, D> o, d;
  for (auto& x : o) x = random_rational(e, 5, 3);
  do {
    for (auto& x : d) x = random_rational(e, 4, 5);
  } while (d == std::array<mpq_class, D>{});
  std::vector<long long> ks;
  for (long long k = -10; k <= 10; ++k) ks.push_back(k);
  ks = random_subset(e, ks, n);
  Rational_points<D> pts;
  for (long long k : ks) {
    std::array<mpq_class, D> p;
    for (std::size_t i = 0; i < D; ++i) p[i] = o[i] + fraction(long(k), 7L) * d[i];
    pts.push_back(p);
  }
  return pts;
}

template <std::size_t D>
Rational_points<D> random_rationals(Engine& e, std::size_t n)
{
  Rational_points<D> pts(n);
  for (auto& p : pts)
    for (auto& x : p) x = random_rational(e, 9, 7);
  return pts;
}

// Input number `index` of the exact-input sweep.
template <std::size_t D>
Named_rational_points<D> generate_rational(std::uint64_t seed, std::size_t index)
{
  std::seed_seq seq{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(index),
                    std::uint32_t(0x5eed), std::uint32_t(D)};
  Engine e(seq);
  Named_rational_points<D> out;
  switch (index % 6) {
  case 0: {
    out.family = "rational-cospherical";
    if constexpr (D == 2) out.points = rational_circle(e, small_size(e, 3, 9));
    else out.points = rational_sphere(e, small_size(e, 4, 10));
    break;
  }
  case 1: {
    out.family = "rational-cospherical-and-random";
    if constexpr (D == 2) out.points = rational_circle(e, small_size(e, 3, 7));
    else out.points = rational_sphere(e, small_size(e, 4, 8));
    for (const auto& p : random_rationals<D>(e, small_size(e, 1, 4))) out.points.push_back(p);
    shuffle(e, out.points);
    break;
  }
  case 2:
    out.family = "thirds-grid";
    out.points = thirds_grid<D>(e, small_size(e, 2, 14));
    break;
  case 3:
    out.family = "rational-collinear";
    out.points = rational_collinear<D>(e, small_size(e, 2, 10));
    break;
  case 4:
    out.family = "rational-random";
    out.points = random_rationals<D>(e, small_size(e, 2, 12));
    break;
  default: {
    out.family = "rational-duplicates";
    out.points = random_rationals<D>(e, small_size(e, 1, 8));
    for (std::size_t k = 0, m = small_size(e, 1, 3); k < m; ++k)
      out.points.push_back(out.points[std::size_t(random_int(e, 0, (long long)out.points.size() - 1))]);
    shuffle(e, out.points);
    break;
  }
  }
  return out;
}

} // namespace pg_gen

#endif // PG_GENERATORS_RATIONAL_GENERATORS_H
