// Seeded generators of small, mostly degenerate point sets for the property tests.
//
// Every generator is deterministic given the engine state. Coordinates are doubles
// that represent the intended values exactly (small integers, dyadic fractions,
// integers scaled by powers of two), except in the families that are meant to be
// inexact (uniform random doubles, near-collinear sets, 1-ulp perturbations).
// Sizes are kept small (0 to about 14 points) so that the brute-force oracle is fast.

#ifndef PG_GENERATORS_POINT_GENERATORS_H
#define PG_GENERATORS_POINT_GENERATORS_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace pg_gen {

using Engine = std::mt19937_64;

template <std::size_t D>
using Point = std::array<double, D>;

template <std::size_t D>
using Points = std::vector<Point<D>>;

template <std::size_t D>
struct Named_points {
  std::string family;
  Points<D> points;
};

// ---------------------------------------------------------------------------
// Small random helpers
// ---------------------------------------------------------------------------

inline long long random_int(Engine& e, long long lo, long long hi) // inclusive
{
  return std::uniform_int_distribution<long long>(lo, hi)(e);
}

inline double random_real(Engine& e, double lo, double hi)
{
  return std::uniform_real_distribution<double>(lo, hi)(e);
}

inline bool coin(Engine& e, double p = 0.5) { return std::bernoulli_distribution(p)(e); }

template <class T>
void shuffle(Engine& e, std::vector<T>& v)
{
  // std::shuffle's algorithm is unspecified; this Fisher-Yates keeps runs reproducible
  // across standard libraries.
  for (std::size_t i = v.size(); i > 1; --i) {
    const std::size_t j = std::size_t(random_int(e, 0, (long long)i - 1));
    std::swap(v[i - 1], v[j]);
  }
}

// k distinct elements of v, in random order (all of v if k >= size).
template <class T>
std::vector<T> random_subset(Engine& e, std::vector<T> v, std::size_t k)
{
  shuffle(e, v);
  if (k < v.size()) v.resize(k);
  return v;
}

// ---------------------------------------------------------------------------
// Basic families
// ---------------------------------------------------------------------------

template <std::size_t D>
Points<D> uniform_doubles(Engine& e, std::size_t n, double lo = -1.0, double hi = 1.0)
{
  Points<D> pts(n);
  for (auto& p : pts)
    for (auto& x : p) x = random_real(e, lo, hi);
  return pts;
}

// All points of {0, ..., side-1}^D (side^D points).
template <std::size_t D>
Points<D> integer_grid(std::size_t side)
{
  Points<D> pts;
  std::size_t total = 1;
  for (std::size_t k = 0; k < D; ++k) total *= side;
  for (std::size_t idx = 0; idx < total; ++idx) {
    Point<D> p;
    std::size_t r = idx;
    for (std::size_t k = 0; k < D; ++k) {
      p[k] = double(r % side);
      r /= side;
    }
    pts.push_back(p);
  }
  return pts;
}

// A box grid with the given side lengths (2D or 3D).
template <std::size_t D>
Points<D> integer_box(const std::array<std::size_t, D>& sides)
{
  Points<D> pts;
  std::array<std::size_t, D> c{};
  while (true) {
    Point<D> p;
    for (std::size_t k = 0; k < D; ++k) p[k] = double(c[k]);
    pts.push_back(p);
    std::size_t k = 0;
    while (k < D && ++c[k] == sides[k]) c[k++] = 0;
    if (k == D) break;
  }
  return pts;
}

// Integer solutions of x^2 + y^2 = r^2.
inline Points<2> circle_lattice_points(long long r)
{
  Points<2> pts;
  for (long long x = -r; x <= r; ++x) {
    const long long y2 = r * r - x * x;
    const long long y = (long long)std::llround(std::sqrt((double)y2));
    if (y * y != y2) continue;
    pts.push_back({double(x), double(y)});
    if (y != 0) pts.push_back({double(x), double(-y)});
  }
  return pts;
}

// Integer solutions of x^2 + y^2 + z^2 = r^2.
inline Points<3> sphere_lattice_points(long long r)
{
  Points<3> pts;
  for (long long x = -r; x <= r; ++x)
    for (long long y = -r; y <= r; ++y) {
      const long long z2 = r * r - x * x - y * y;
      if (z2 < 0) continue;
      const long long z = (long long)std::llround(std::sqrt((double)z2));
      if (z * z != z2) continue;
      pts.push_back({double(x), double(y), double(z)});
      if (z != 0) pts.push_back({double(x), double(y), double(-z)});
    }
  return pts;
}

// The RNG counterexample (manual, section "Algorithms"; 2D, indices as listed there): the
// triangulation edge 6-7 has point 3 strictly inside its lune, and 3 is a Delaunay
// neighbour of neither 6 nor 7.
inline Points<2> rng_counterexample()
{
  return {{32, 80}, {5, 37}, {5, 79}, {7, 53}, {23, 88}, {30, 12}, {60, 83}, {61, 13}};
}

// Multiplies every coordinate by 2^exponent (exact unless it over- or underflows,
// which does not happen for the exponents and magnitudes used here).
template <std::size_t D>
Points<D> scaled(Points<D> pts, int exponent)
{
  for (auto& p : pts)
    for (auto& x : p) x = std::ldexp(x, exponent);
  return pts;
}

// Moves some coordinates by one ulp up or down.
template <std::size_t D>
Points<D> ulp_perturbed(Engine& e, Points<D> pts, double probability = 0.3)
{
  for (auto& p : pts)
    for (auto& x : p)
      if (coin(e, probability))
        x = std::nextafter(x, coin(e) ? std::numeric_limits<double>::infinity()
                                      : -std::numeric_limits<double>::infinity());
  return pts;
}

// Appends copies of randomly chosen points, then shuffles.
template <std::size_t D>
Points<D> with_duplicates(Engine& e, Points<D> pts, std::size_t copies)
{
  if (pts.empty()) return pts;
  for (std::size_t c = 0; c < copies; ++c)
    pts.push_back(pts[std::size_t(random_int(e, 0, (long long)pts.size() - 1))]);
  shuffle(e, pts);
  return pts;
}

template <std::size_t D>
Point<D> random_integer_point(Engine& e, long long lo, long long hi)
{
  Point<D> p;
  for (auto& x : p) x = double(random_int(e, lo, hi));
  return p;
}

// Exactly collinear points o + t*d: o and d small integer vectors (d not axis
// aligned in general), t distinct dyadic rationals k/4 or integers.
template <std::size_t D>
Points<D> collinear(Engine& e, std::size_t n)
{
  const Point<D> o = random_integer_point<D>(e, -5, 5);
  Point<D> d;
  do {
    d = random_integer_point<D>(e, -7, 7);
  } while (std::all_of(d.begin(), d.end(), [](double x) { return x == 0; }));
  const double denom = coin(e) ? 1.0 : 4.0;
  std::vector<long long> ks;
  for (long long k = -12; k <= 12; ++k) ks.push_back(k);
  ks = random_subset(e, ks, n);
  Points<D> pts;
  for (long long k : ks) {
    Point<D> p;
    for (std::size_t i = 0; i < D; ++i) p[i] = o[i] + (double(k) / denom) * d[i];
    pts.push_back(p);
  }
  return pts;
}

// Points o + t*d with random double t: collinear up to rounding, which the exact
// predicates must sort out.
template <std::size_t D>
Points<D> nearly_collinear(Engine& e, std::size_t n)
{
  const Point<D> o = uniform_doubles<D>(e, 1)[0];
  const Point<D> d = uniform_doubles<D>(e, 1)[0];
  Points<D> pts;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = random_real(e, -1, 1);
    Point<D> p;
    for (std::size_t i = 0; i < D; ++i) p[i] = o[i] + t * d[i];
    pts.push_back(p);
  }
  return pts;
}

// Random subset of a co-circular lattice set, plus a few integer points inside or
// outside the circle.
inline Points<2> circle_with_extras(Engine& e, std::size_t on_circle, std::size_t extras)
{
  static const long long radii[] = {5, 25, 65, 325};
  const long long r = radii[random_int(e, 0, 3)];
  Points<2> pts = random_subset(e, circle_lattice_points(r), on_circle);
  for (std::size_t k = 0; k < extras; ++k)
    pts.push_back(random_integer_point<2>(e, -r - r / 4, r + r / 4));
  shuffle(e, pts);
  return pts;
}

// The same in 3D: lattice points on a sphere, plus a few integer points.
inline Points<3> sphere_with_extras(Engine& e, std::size_t on_sphere, std::size_t extras)
{
  static const long long radii[] = {1, 3, 5, 7, 9};
  const long long r = radii[random_int(e, 0, 4)];
  Points<3> pts = random_subset(e, sphere_lattice_points(r), on_sphere);
  for (std::size_t k = 0; k < extras; ++k)
    pts.push_back(random_integer_point<3>(e, -r - 1, r + 1));
  shuffle(e, pts);
  return pts;
}

// Planar point sets in 3D: a plane spanned by integer vectors u, v (generally tilted)
// through an integer origin; the planar coordinates come from a 2D family.
inline Points<3> embed_in_plane(Engine& e, const Points<2>& planar, bool orthonormal_like)
{
  Point<3> u, v;
  if (orthonormal_like) {
    // Orthogonal integer vectors of equal length 3, so circles stay circles.
    static const std::array<std::array<Point<3>, 2>, 3> frames = {{
        {{{1, 2, 2}, {2, 1, -2}}},
        {{{2, -2, 1}, {1, 2, 2}}},
        {{{1, 0, 0}, {0, 0, 1}}},
    }};
    const auto& f = frames[std::size_t(random_int(e, 0, 2))];
    u = f[0];
    v = f[1];
  } else {
    do {
      u = random_integer_point<3>(e, -3, 3);
      v = random_integer_point<3>(e, -3, 3);
    } while (u[1] * v[2] - u[2] * v[1] == 0 && u[2] * v[0] - u[0] * v[2] == 0 &&
             u[0] * v[1] - u[1] * v[0] == 0);
  }
  const Point<3> o = random_integer_point<3>(e, -4, 4);
  Points<3> pts;
  for (const auto& p : planar)
    pts.push_back({o[0] + p[0] * u[0] + p[1] * v[0], o[1] + p[0] * u[1] + p[1] * v[1],
                   o[2] + p[0] * u[2] + p[1] * v[2]});
  return pts;
}

inline Points<2> integer_points_2(Engine& e, std::size_t n, long long range)
{
  Points<2> pts;
  for (std::size_t k = 0; k < n; ++k) pts.push_back(random_integer_point<2>(e, 0, range));
  return pts;
}

// ---------------------------------------------------------------------------
// Family tables
// ---------------------------------------------------------------------------

inline std::size_t small_size(Engine& e, std::size_t lo = 2, std::size_t hi = 14)
{
  return std::size_t(random_int(e, (long long)lo, (long long)hi));
}

namespace detail {

template <std::size_t D>
using Family = std::pair<const char*, std::function<Points<D>(Engine&)>>;

// Families whose coordinates are small integers, used as a base for the scaled and
// perturbed variants.
template <std::size_t D>
Points<D> integer_base(Engine& e);

template <>
inline Points<2> integer_base<2>(Engine& e)
{
  switch (random_int(e, 0, 3)) {
  case 0: return random_subset(e, integer_grid<2>(4), small_size(e, 3, 12));
  case 1: return circle_with_extras(e, small_size(e, 3, 8), small_size(e, 0, 4));
  case 2: return collinear<2>(e, small_size(e, 2, 10));
  default: return integer_points_2(e, small_size(e, 2, 12), 6);
  }
}

template <>
inline Points<3> integer_base<3>(Engine& e)
{
  switch (random_int(e, 0, 3)) {
  case 0: return random_subset(e, integer_grid<3>(3), small_size(e, 4, 12));
  case 1: return sphere_with_extras(e, small_size(e, 4, 9), small_size(e, 0, 3));
  case 2: return collinear<3>(e, small_size(e, 2, 9));
  default: return embed_in_plane(e, random_subset(e, integer_grid<2>(4), small_size(e, 3, 10)), false);
  }
}

template <std::size_t D>
std::vector<Family<D>> common_families()
{
  std::vector<Family<D>> f;
  f.emplace_back("uniform", [](Engine& e) { return uniform_doubles<D>(e, small_size(e)); });
  f.emplace_back("uniform-large", [](Engine& e) {
    return uniform_doubles<D>(e, small_size(e, 2, 14), -1e6, 1e6);
  });
  f.emplace_back("fewer-than-two", [](Engine& e) {
    return uniform_doubles<D>(e, std::size_t(random_int(e, 0, 1)));
  });
  f.emplace_back("two-or-three", [](Engine& e) {
    return uniform_doubles<D>(e, std::size_t(random_int(e, 2, 3)));
  });
  f.emplace_back("grid-subset", [](Engine& e) {
    return random_subset(e, integer_grid<D>(D == 2 ? 4 : 3), small_size(e, 2, 14));
  });
  f.emplace_back("collinear", [](Engine& e) { return collinear<D>(e, small_size(e, 2, 12)); });
  f.emplace_back("nearly-collinear",
                 [](Engine& e) { return nearly_collinear<D>(e, small_size(e, 3, 10)); });
  f.emplace_back("duplicates", [](Engine& e) {
    Points<D> base = coin(e) ? uniform_doubles<D>(e, small_size(e, 1, 9)) : integer_base<D>(e);
    return with_duplicates(e, base, small_size(e, 1, 4));
  });
  f.emplace_back("all-equal", [](Engine& e) {
    return Points<D>(small_size(e, 2, 5), uniform_doubles<D>(e, 1)[0]);
  });
  f.emplace_back("ulp-perturbed", [](Engine& e) { return ulp_perturbed<D>(e, integer_base<D>(e)); });
  f.emplace_back("huge", [](Engine& e) { return scaled<D>(integer_base<D>(e), 400); });
  f.emplace_back("tiny", [](Engine& e) { return scaled<D>(integer_base<D>(e), -400); });
  f.emplace_back("huge-ulp", [](Engine& e) {
    return ulp_perturbed<D>(e, scaled<D>(integer_base<D>(e), 400));
  });
  return f;
}

inline std::vector<Family<2>> families_2()
{
  auto f = common_families<2>();
  f.emplace_back("full-grid", [](Engine& e) {
    const std::size_t a = small_size(e, 1, 4), b = small_size(e, 2, 4);
    Points<2> p = integer_box<2>({a, b});
    shuffle(e, p);
    return p;
  });
  f.emplace_back("circle", [](Engine& e) {
    return circle_with_extras(e, small_size(e, 3, 12), 0);
  });
  f.emplace_back("circle-with-extras", [](Engine& e) {
    return circle_with_extras(e, small_size(e, 3, 9), small_size(e, 1, 4));
  });
  f.emplace_back("cocircular-and-random", [](Engine& e) {
    // A co-circular group mixed with random points of similar magnitude.
    Points<2> p = circle_with_extras(e, small_size(e, 4, 8), 0);
    double r = 0;
    for (const auto& q : p) r = std::max(r, std::abs(q[0]));
    for (const auto& q : uniform_doubles<2>(e, small_size(e, 1, 5), -1.3 * r, 1.3 * r)) p.push_back(q);
    shuffle(e, p);
    return p;
  });
  f.emplace_back("small-integers", [](Engine& e) { return integer_points_2(e, small_size(e), 5); });
  f.emplace_back("rng-counterexample", [](Engine& e) {
    Points<2> p = rng_counterexample();
    if (coin(e)) shuffle(e, p);
    return p;
  });
  return f;
}

inline std::vector<Family<3>> families_3()
{
  auto f = common_families<3>();
  f.emplace_back("full-grid", [](Engine& e) {
    const std::size_t a = small_size(e, 1, 3), b = small_size(e, 2, 2), c = small_size(e, 2, 3);
    Points<3> p = integer_box<3>({a, b, c});
    shuffle(e, p);
    return p;
  });
  f.emplace_back("sphere", [](Engine& e) { return sphere_with_extras(e, small_size(e, 4, 12), 0); });
  f.emplace_back("sphere-with-extras", [](Engine& e) {
    return sphere_with_extras(e, small_size(e, 4, 9), small_size(e, 1, 4));
  });
  f.emplace_back("cospherical-and-random", [](Engine& e) {
    Points<3> p = sphere_with_extras(e, small_size(e, 5, 9), 0);
    double r = 0;
    for (const auto& q : p) r = std::max({r, std::abs(q[0]), std::abs(q[1]), std::abs(q[2])});
    for (const auto& q : uniform_doubles<3>(e, small_size(e, 1, 4), -1.3 * r, 1.3 * r)) p.push_back(q);
    shuffle(e, p);
    return p;
  });
  f.emplace_back("coplanar-grid", [](Engine& e) {
    return embed_in_plane(e, random_subset(e, integer_grid<2>(4), small_size(e, 3, 12)), false);
  });
  f.emplace_back("coplanar-circle", [](Engine& e) {
    return embed_in_plane(e, circle_with_extras(e, small_size(e, 3, 9), small_size(e, 0, 3)), true);
  });
  f.emplace_back("coplanar-and-off-plane", [](Engine& e) {
    Points<3> p = embed_in_plane(e, random_subset(e, integer_grid<2>(4), small_size(e, 3, 9)), true);
    for (std::size_t k = 0, m = small_size(e, 1, 2); k < m; ++k)
      p.push_back(random_integer_point<3>(e, -6, 6));
    shuffle(e, p);
    return p;
  });
  f.emplace_back("cocircular-in-space", [](Engine& e) {
    // Co-circular (not only co-spherical) points on a tilted circle, plus space points.
    Points<3> p = embed_in_plane(e, circle_with_extras(e, small_size(e, 4, 8), 0), true);
    for (std::size_t k = 0, m = small_size(e, 1, 4); k < m; ++k)
      p.push_back(random_integer_point<3>(e, -20, 20));
    shuffle(e, p);
    return p;
  });
  f.emplace_back("small-integers", [](Engine& e) {
    Points<3> p;
    for (std::size_t k = 0, n = small_size(e); k < n; ++k) p.push_back(random_integer_point<3>(e, 0, 3));
    return p;
  });
  f.emplace_back("rng-counterexample-flat", [](Engine& e) {
    // Either in the plane z = 0 or in a tilted plane through a similarity, which
    // keeps every lune and ball predicate of the planar set.
    if (coin(e)) return embed_in_plane(e, rng_counterexample(), true);
    Points<3> p;
    for (const auto& q : rng_counterexample()) p.push_back({q[0], q[1], 0.0});
    return p;
  });
  return f;
}

template <std::size_t D>
const std::vector<Family<D>>& families()
{
  if constexpr (D == 2) {
    static const auto f = families_2();
    return f;
  } else {
    static const auto f = families_3();
    return f;
  }
}

} // namespace detail

template <std::size_t D>
std::size_t number_of_families()
{
  return detail::families<D>().size();
}

template <std::size_t D>
std::string family_name(std::size_t family)
{
  return detail::families<D>()[family % number_of_families<D>()].first;
}

// Input number `index` of a run with base seed `seed`: the family cycles with the
// index, and each input has its own engine, so any single input can be regenerated
// from (seed, index) alone.
template <std::size_t D>
Named_points<D> generate(std::uint64_t seed, std::size_t index)
{
  const auto& fam = detail::families<D>()[index % number_of_families<D>()];
  std::seed_seq seq{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(index),
                    std::uint32_t(std::uint64_t(index) >> 32), std::uint32_t(D)};
  Engine e(seq);
  return {fam.first, fam.second(e)};
}

} // namespace pg_gen

#endif // PG_GENERATORS_POINT_GENERATORS_H
