// Property tests of the lune graphs in 4, 8 and 16 dimensions: the Gabriel graph, the
// relative neighbourhood graph and the lune beta-skeleton (beta = 1.5 and 3), each with
// both neighbourhood policies, and the Euclidean minimum spanning tree, against the
// exact brute-force oracle of test/oracle/lune_oracle_dd.h, edge for edge, on generated
// inputs: random doubles, integer lattices (many co-spherical points and exact ties),
// duplicated rows, points on one hypersphere, points in a lower-dimensional affine
// subspace, 1-ulp perturbations and 2^+-300 scales. The main kernel is
// CGAL::Epick_d<CGAL::Dimension_tag<D>>; a share of the inputs also goes through
// CGAL::Epick_d<CGAL::Dynamic_dimension_tag>, CGAL::Epeck_d, the parallel code path and
// the output-iterator and named-parameter forms. Exact rational input (thirds,
// rational points of hyperspheres) is checked with Epeck_d. On larger inputs (200 to
// 2000 points), where the oracle is too slow, the inclusion chain
// EMST <= RNG <= GG(closed) <= GG(open), the beta monotonicity and sampled exact
// decisions are checked.
// The Delaunay graph of Point_d (through CGAL's dD Delaunay triangulation, d <= 6) is
// checked in 4, 5 and 6 dimensions against the exact LP oracle of
// test/oracle/delaunay_oracle_dd.h (see the section at the end of this file).
// The nearest centroid neighbours are checked on the same generated and rational inputs
// against test/oracle/influence_oracle.h, with the kd-tree and with the scan.
//
// Catch2 tags: [4d], [5d], [6d], [8d], [16d] (one CTest entry each); within them [sweep]
// (generated inputs), [exact] (rational input with Epeck_d), [large] (invariants on
// larger inputs), [named] (hand-worked cases and errors), [oracle] (the oracle against
// exact_oracle.h), [delaunay] (the Delaunay graph; the only tests of [5d] and [6d]).
// Options (besides Catch2's): --pg-seed N, --pg-inputs N, --pg-first N (see
// property_test_support.h). Every failing generated input is printed with the options
// that regenerate exactly that input.

#include "property_test_support.h"

#include "generators/point_generators.h"
#include "generators/rational_generators.h"
#include "oracle/delaunay_oracle_dd.h"
#include "oracle/exact_oracle.h"
#include "oracle/influence_oracle.h"
#include "oracle/lune_oracle_dd.h"

#include <CGAL/Epeck_d.h>
#include <CGAL/Epick_d.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <CGAL/proximity_graphs.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <iostream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace pt = pg_property_test;
namespace O = pg_lune_oracle_dd;
namespace PG = CGAL::Proximity_graphs;
namespace P = CGAL::Proximity_graphs::parameters;

using O::Edge;
using O::Edges;
using O::Q;

namespace {

template <std::size_t D>
using Kd = CGAL::Epick_d<CGAL::Dimension_tag<D>>;
using Kdyn = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;
template <std::size_t D>
using Ked = CGAL::Epeck_d<CGAL::Dimension_tag<D>>;
using Kedyn = CGAL::Epeck_d<CGAL::Dynamic_dimension_tag>;

// The shared plumbing of property_test_support.h.
using pt::Groups, pt::Problems, pt::have_parallel, pt::inf;
using pt::compare_edges, pt::difference, pt::expect_invalid, pt::report;

// ---------------------------------------------------------------------------
// Points of the kernels under test
// ---------------------------------------------------------------------------

using pt::to_kernel;

// Exact conversion of rationals (or doubles) into an exact dD kernel.
template <class K>
typename K::FT exact_ft(const Q& q)
{
  using ET = typename K::FT::ET;
  return typename K::FT(ET(q.get_mpq_t()));
}

template <class K, std::size_t D>
std::vector<typename K::Point_d> to_exact_kernel(const pg_gen::Rational_points<D>& in)
{
  std::vector<typename K::Point_d> out;
  for (const auto& p : in) {
    std::vector<typename K::FT> c;
    for (const auto& x : p) {
      Q q = x;
      q.canonicalize();
      c.push_back(exact_ft<K>(q));
    }
    out.emplace_back(c.begin(), c.end());
  }
  return out;
}

template <class K, std::size_t D>
std::vector<typename K::Point_d> to_exact_kernel(const pg_gen::Points<D>& in)
{
  std::vector<typename K::Point_d> out;
  for (const auto& p : in) {
    std::vector<typename K::FT> c;
    for (double x : p) c.push_back(exact_ft<K>(Q(x)));
    out.emplace_back(c.begin(), c.end());
  }
  return out;
}

// ---------------------------------------------------------------------------
// Inputs
// ---------------------------------------------------------------------------

using pg_gen::coin;
using pg_gen::Engine;
using pg_gen::random_int;
using pg_gen::small_size;

template <std::size_t D>
using Points = pg_gen::Points<D>;
template <std::size_t D>
using Point = pg_gen::Point<D>;
template <std::size_t D>
using Family = std::pair<const char*, std::function<Points<D>(Engine&)>>;

// Up to n distinct points from `draw` (fewer if draw runs out of new points).
template <std::size_t D, class Draw>
Points<D> distinct_points(Engine& e, std::size_t n, Draw draw)
{
  std::set<Point<D>> seen;
  Points<D> p;
  for (std::size_t attempt = 0; p.size() < n && attempt < 60 * n + 100; ++attempt) {
    const Point<D> q = draw(e);
    if (seen.insert(q).second) p.push_back(q);
  }
  return p;
}

template <std::size_t D>
Points<D> random_lattice(Engine& e, std::size_t n, long long lo, long long hi)
{
  Points<D> p;
  for (std::size_t k = 0; k < n; ++k) p.push_back(pg_gen::random_integer_point<D>(e, lo, hi));
  return p;
}

// Vertices of the unit hypercube {0,1}^D: all on the sphere around (1/2, ..., 1/2).
template <std::size_t D>
Point<D> hypercube_vertex(Engine& e)
{
  Point<D> q;
  for (auto& x : q) x = coin(e) ? 1.0 : 0.0;
  return q;
}

// A point of {-1,0,1}^D with exactly k non-zero coordinates: all on the sphere of
// radius sqrt(k) around the origin.
template <std::size_t D>
Point<D> sign_vector(Engine& e, std::size_t k)
{
  std::vector<std::size_t> idx(D);
  for (std::size_t i = 0; i < D; ++i) idx[i] = i;
  idx = pg_gen::random_subset(e, idx, k);
  Point<D> q{};
  for (std::size_t i : idx) q[i] = coin(e) ? 1.0 : -1.0;
  return q;
}

// An integer vector of squared norm r2, by random search (r2 is chosen so that many
// exist in every dimension used here: a sum of at most D squares).
template <std::size_t D>
Point<D> integer_vector_of_norm(Engine& e, long long r2)
{
  for (int attempt = 0; attempt < 1000; ++attempt) {
    std::vector<std::size_t> idx(D);
    for (std::size_t i = 0; i < D; ++i) idx[i] = i;
    pg_gen::shuffle(e, idx);
    Point<D> q{};
    long long rem = r2;
    bool ok = true;
    for (std::size_t k = 0; k < D && rem > 0; ++k) {
      const long long m = (long long)std::floor(std::sqrt((double)rem) + 1e-9);
      long long v;
      if (k + 1 == D) {
        if (m * m != rem) {
          ok = false;
          break;
        }
        v = m;
      } else {
        v = random_int(e, 0, m);
        if (coin(e, 0.3)) v = m; // drain: reach zero before running out of coordinates
      }
      rem -= v * v;
      q[idx[k]] = double(coin(e) ? v : -v);
    }
    if (ok && rem == 0) return q;
  }
  Point<D> q{};
  q[0] = std::sqrt(double(r2)); // r2 is a perfect square in the fall-back uses
  return q;
}

// The Sylvester Hadamard matrix of order D (a power of two): orthogonal rows of
// squared norm D, so that a configuration embedded through some of its rows keeps
// every ball and lune predicate (a similarity).
template <std::size_t D>
std::vector<Point<D>> hadamard_rows()
{
  static_assert((D & (D - 1)) == 0, "D must be a power of two");
  std::vector<std::vector<double>> h{{1.0}};
  while (h.size() < D) {
    const std::size_t m = h.size();
    std::vector<std::vector<double>> g(2 * m, std::vector<double>(2 * m));
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t j = 0; j < m; ++j) {
        g[i][j] = g[i][j + m] = g[i + m][j] = h[i][j];
        g[i + m][j + m] = -h[i][j];
      }
    h = g;
  }
  std::vector<Point<D>> rows(D);
  for (std::size_t i = 0; i < D; ++i)
    for (std::size_t j = 0; j < D; ++j) rows[i][j] = h[i][j];
  return rows;
}

// Orthogonal rows of equal norm in R^D: the Hadamard rows of order D when D is a power of
// two, else those of the largest power of two below D, padded with zeros (5D, 6D).
template <std::size_t D>
std::vector<Point<D>> similarity_rows()
{
  if constexpr ((D & (D - 1)) == 0) {
    return hadamard_rows<D>();
  } else {
    constexpr std::size_t P = D >= 4 ? 4 : 2;
    std::vector<Point<D>> rows;
    for (const auto& r : hadamard_rows<P>()) {
      Point<D> q{};
      for (std::size_t k = 0; k < P; ++k) q[k] = r[k];
      rows.push_back(q);
    }
    return rows;
  }
}

// o + sum_j g_j u_j for every configuration point g (dimension k <= D).
template <std::size_t D, std::size_t K>
Points<D> embed(const std::vector<std::array<double, K>>& config, const std::vector<Point<D>>& frame, const Point<D>& o)
{
  Points<D> out;
  for (const auto& g : config) {
    Point<D> q = o;
    for (std::size_t j = 0; j < K; ++j)
      for (std::size_t k = 0; k < D; ++k) q[k] += g[j] * frame[j][k];
    out.push_back(q);
  }
  return out;
}

// Co-spherical lattice points of a circle or a 3D sphere, embedded by Hadamard rows
// into a 2- or 3-flat of R^D, optionally with lattice points of the flat off the sphere.
template <std::size_t D>
Points<D> cospherical_in_flat(Engine& e, std::size_t n, std::size_t extras)
{
  auto rows = pg_gen::random_subset(e, similarity_rows<D>(), 3);
  const Point<D> o = pg_gen::random_integer_point<D>(e, -3, 3);
  if (coin(e)) {
    static const long long radii[] = {5, 25, 65};
    const long long r = radii[random_int(e, 0, 2)];
    auto c = pg_gen::random_subset(e, pg_gen::circle_lattice_points(r), n);
    for (std::size_t k = 0; k < extras; ++k) c.push_back(pg_gen::random_integer_point<2>(e, -r - 2, r + 2));
    pg_gen::shuffle(e, c);
    return embed<D, 2>(c, rows, o);
  }
  static const long long radii[] = {1, 3, 5, 7};
  const long long r = radii[random_int(e, 0, 3)];
  auto c = pg_gen::random_subset(e, pg_gen::sphere_lattice_points(r), n);
  for (std::size_t k = 0; k < extras; ++k) c.push_back(pg_gen::random_integer_point<3>(e, -r - 1, r + 1));
  pg_gen::shuffle(e, c);
  return embed<D, 3>(c, rows, o);
}

// Integer points of a random m-flat: o + sum_j g_j u_j, g in {0..side-1}^m distinct
// (side >= 4), u_j random integer vectors (m = 1, 2, 3 or D/2).
template <std::size_t D>
Points<D> affine_subspace(Engine& e, std::size_t n, bool large = false)
{
  static const std::size_t ms[] = {1, 2, 3, D / 2};
  const std::size_t m = ms[random_int(e, 0, 3)];
  // g in {0..side-1}^m, with enough distinct g for n points.
  long long side = 4;
  while (std::pow(double(side), double(m)) < (large ? 2.0 : 1.5) * double(n)) ++side;
  std::vector<Point<D>> u(m);
  for (auto& v : u) do {
      v = pg_gen::random_integer_point<D>(e, -2, 2);
    } while (std::all_of(v.begin(), v.end(), [](double x) { return x == 0; }));
  const Point<D> o = pg_gen::random_integer_point<D>(e, -4, 4);
  std::set<std::vector<long long>> seen;
  Points<D> p;
  for (std::size_t attempt = 0; p.size() < n && attempt < 50 * n; ++attempt) {
    std::vector<long long> g(m);
    for (auto& x : g) x = random_int(e, 0, side - 1);
    if (!seen.insert(g).second) continue;
    Point<D> q = o;
    for (std::size_t j = 0; j < m; ++j)
      for (std::size_t k = 0; k < D; ++k) q[k] += double(g[j]) * u[j][k];
    p.push_back(q);
  }
  return p;
}

// Integer vectors of one squared norm around an integer centre, scaled by 2^s.
template <std::size_t D>
Points<D> norm_shell(Engine& e, std::size_t n, std::size_t extras)
{
  static const long long norms[] = {9, 25, 27, 49, 50};
  const long long r2 = norms[random_int(e, 0, 4)];
  const Point<D> c = pg_gen::random_integer_point<D>(e, -3, 3);
  Points<D> p = distinct_points<D>(e, n, [&](Engine& g) {
    Point<D> q = integer_vector_of_norm<D>(g, r2);
    for (std::size_t k = 0; k < D; ++k) q[k] += c[k];
    return q;
  });
  const long long r = (long long)std::ceil(std::sqrt(double(r2)));
  for (std::size_t k = 0; k < extras; ++k) {
    Point<D> q = pg_gen::random_integer_point<D>(e, -r, r);
    for (std::size_t i = 0; i < D; ++i) q[i] += c[i];
    p.push_back(q);
  }
  pg_gen::shuffle(e, p);
  return pg_gen::scaled<D>(p, -int(random_int(e, 0, 3)));
}

template <std::size_t D>
Points<D> sign_shell(Engine& e, std::size_t n)
{
  const std::size_t k = std::size_t(random_int(e, 1, std::min<long long>(D, 4)));
  const bool centre = coin(e);
  Points<D> p = distinct_points<D>(e, centre ? n - 1 : n, [k](Engine& g) { return sign_vector<D>(g, k); });
  if (centre) p.push_back(Point<D>{});
  pg_gen::shuffle(e, p);
  return p;
}

template <std::size_t D>
Points<D> clustered(Engine& e, std::size_t n, std::size_t inside)
{
  if (inside > n) inside = n / 2;
  Points<D> p = pg_gen::uniform_doubles<D>(e, n - inside, 0.0, 1.0);
  const auto corner = pg_gen::uniform_doubles<D>(e, 1, 0.2, 0.8)[0];
  for (std::size_t k = 0; k < inside; ++k) {
    Point<D> q;
    for (std::size_t c = 0; c < D; ++c) q[c] = corner[c] + pg_gen::random_real(e, 0.0, 1e-6);
    p.push_back(q);
  }
  pg_gen::shuffle(e, p);
  return p;
}

// Families with small integer (or dyadic) coordinates: the bases of the scaled and
// perturbed variants.
template <std::size_t D>
Points<D> integer_base(Engine& e)
{
  const std::size_t n = small_size(e, 3, 30);
  switch (random_int(e, 0, 5)) {
  case 0: return random_lattice<D>(e, n, 0, 2);
  case 1: return distinct_points<D>(e, n, hypercube_vertex<D>);
  case 2: return sign_shell<D>(e, n);
  case 3: return norm_shell<D>(e, n, 0);
  case 4: return affine_subspace<D>(e, n);
  default: return cospherical_in_flat<D>(e, std::min<std::size_t>(n, 20), 0);
  }
}

template <std::size_t D>
std::vector<Family<D>> families()
{
  std::vector<Family<D>> f;
  f.emplace_back("uniform", [](Engine& e) { return pg_gen::uniform_doubles<D>(e, small_size(e, 3, 30)); });
  f.emplace_back("uniform-large", [](Engine& e) {
    return pg_gen::uniform_doubles<D>(e, small_size(e, 3, 30), -1e6, 1e6);
  });
  f.emplace_back("lattice", [](Engine& e) { return random_lattice<D>(e, small_size(e, 3, 30), 0, 2); });
  f.emplace_back("lattice-distinct", [](Engine& e) {
    return distinct_points<D>(e, small_size(e, 3, 30), [](Engine& g) { return pg_gen::random_integer_point<D>(g, -1, 1); });
  });
  f.emplace_back("hypercube-vertices", [](Engine& e) {
    return distinct_points<D>(e, small_size(e, 3, 30), hypercube_vertex<D>);
  });
  f.emplace_back("sign-shell", [](Engine& e) { return sign_shell<D>(e, small_size(e, 3, 30)); });
  f.emplace_back("norm-shell", [](Engine& e) { return norm_shell<D>(e, small_size(e, 3, 30), 0); });
  f.emplace_back("norm-shell-with-extras", [](Engine& e) {
    return norm_shell<D>(e, small_size(e, 3, 24), small_size(e, 1, 6));
  });
  f.emplace_back("cospherical-in-flat", [](Engine& e) {
    return cospherical_in_flat<D>(e, small_size(e, 3, 24), coin(e) ? 0 : small_size(e, 1, 5));
  });
  f.emplace_back("affine-subspace", [](Engine& e) { return affine_subspace<D>(e, small_size(e, 3, 30)); });
  f.emplace_back("collinear", [](Engine& e) { return pg_gen::collinear<D>(e, small_size(e, 3, 25)); });
  f.emplace_back("duplicated-rows", [](Engine& e) {
    Points<D> base = coin(e) ? pg_gen::uniform_doubles<D>(e, small_size(e, 2, 20)) : integer_base<D>(e);
    if (base.size() > 22) base.resize(22);
    return pg_gen::with_duplicates(e, base, small_size(e, 1, 8));
  });
  f.emplace_back("all-equal", [](Engine& e) {
    return Points<D>(small_size(e, 3, 6), pg_gen::uniform_doubles<D>(e, 1)[0]);
  });
  f.emplace_back("ulp-perturbed", [](Engine& e) { return pg_gen::ulp_perturbed<D>(e, integer_base<D>(e), 0.2); });
  f.emplace_back("huge", [](Engine& e) { return pg_gen::scaled<D>(integer_base<D>(e), 300); });
  f.emplace_back("tiny", [](Engine& e) { return pg_gen::scaled<D>(integer_base<D>(e), -300); });
  f.emplace_back("huge-or-tiny-ulp", [](Engine& e) {
    return pg_gen::ulp_perturbed<D>(e, pg_gen::scaled<D>(integer_base<D>(e), coin(e) ? 300 : -300), 0.2);
  });
  f.emplace_back("uniform-huge-or-tiny", [](Engine& e) {
    return pg_gen::scaled<D>(pg_gen::uniform_doubles<D>(e, small_size(e, 3, 30)), coin(e) ? 300 : -300);
  });
  f.emplace_back("clustered", [](Engine& e) {
    const std::size_t n = small_size(e, 6, 30);
    return clustered<D>(e, n, coin(e) ? n / 2 : n - 2);
  });
  f.emplace_back("lattice-and-uniform", [](Engine& e) {
    Points<D> p = random_lattice<D>(e, small_size(e, 3, 20), 0, 2);
    for (const auto& q : pg_gen::uniform_doubles<D>(e, small_size(e, 1, 8), 0.0, 2.0)) p.push_back(q);
    pg_gen::shuffle(e, p);
    return p;
  });
  f.emplace_back("few", [](Engine& e) {
    return coin(e) ? pg_gen::uniform_doubles<D>(e, small_size(e, 0, 3)) : random_lattice<D>(e, small_size(e, 2, 4), 0, 1);
  });
  return f;
}

template <std::size_t D>
const std::vector<Family<D>>& family_table()
{
  static const auto f = families<D>();
  return f;
}

// Input number `index` of the sweep; it depends on (seed, index, dimension) only.
template <std::size_t D>
pg_gen::Named_points<D> generate(std::uint64_t seed, std::size_t index)
{
  const auto& fam = family_table<D>();
  const auto& f = fam[index % fam.size()];
  std::seed_seq seq{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(index),
                    std::uint32_t(std::uint64_t(index) >> 32), std::uint32_t(0xdd), std::uint32_t(D)};
  Engine e(seq);
  return {f.first, f.second(e)};
}

// --- exact (rational) inputs -----------------------------------------------

template <std::size_t D>
using Rational_points = pg_gen::Rational_points<D>;
template <std::size_t D>
using Rational_point = std::array<Q, D>;

template <std::size_t D>
Rational_points<D> to_rationals(const Points<D>& p, const Q& scale, const Rational_point<D>& shift)
{
  Rational_points<D> out;
  for (const auto& q : p) {
    Rational_point<D> r;
    for (std::size_t k = 0; k < D; ++k) {
      r[k] = Q(q[k]) * scale + shift[k];
      r[k].canonicalize();
    }
    out.push_back(r);
  }
  return out;
}

// Rational points of the sphere with rational centre c and radius R, by the inverse
// stereographic projection c + R (2u, |u|^2 - 1) / (1 + |u|^2), u in Q^(D-1) with a
// few non-zero coordinates (so that the denominators stay small).
template <std::size_t D>
Rational_points<D> rational_sphere(Engine& e, std::size_t n)
{
  Rational_point<D> c;
  for (auto& x : c) x = pg_gen::random_rational(e, 4, 3);
  const Q R = pg_gen::fraction(long(random_int(e, 1, 5)), long(random_int(e, 1, 3)));
  Rational_points<D> pts;
  for (std::size_t k = 0; k < n; ++k) {
    std::array<Q, D - 1> u;
    for (auto& x : u) x = 0;
    const std::size_t nonzero = std::size_t(random_int(e, 1, std::min<long long>(D - 1, 4)));
    for (std::size_t j = 0; j < nonzero; ++j) u[std::size_t(random_int(e, 0, D - 2))] = pg_gen::random_rational(e, 4, 3);
    Q s = 0;
    for (const auto& x : u) s += x * x;
    const Q den = 1 + s;
    Rational_point<D> p;
    for (std::size_t j = 0; j + 1 < D; ++j) p[j] = c[j] + R * 2 * u[j] / den;
    p[D - 1] = c[D - 1] + R * (s - 1) / den;
    for (auto& x : p) x.canonicalize();
    pts.push_back(p);
  }
  return pts;
}

template <std::size_t D>
Rational_points<D> rational_random(Engine& e, std::size_t n)
{
  Rational_points<D> pts(n);
  for (auto& p : pts)
    for (auto& x : p) x = pg_gen::random_rational(e, 9, 7);
  return pts;
}

// o + sum_j g_j u_j with rational u_j (thirds and sevenths), g in {0..3}^m.
template <std::size_t D>
Rational_points<D> rational_subspace(Engine& e, std::size_t n)
{
  const std::size_t m = std::size_t(random_int(e, 1, 3));
  std::vector<Rational_point<D>> u(m);
  for (auto& v : u)
    for (auto& x : v) x = pg_gen::fraction(long(random_int(e, -3, 3)), coin(e) ? 3L : 7L);
  Rational_point<D> o;
  for (auto& x : o) x = pg_gen::random_rational(e, 5, 3);
  Rational_points<D> pts;
  for (std::size_t k = 0; k < n; ++k) {
    Rational_point<D> p = o;
    for (std::size_t j = 0; j < m; ++j) {
      const long g = long(random_int(e, 0, 3));
      for (std::size_t i = 0; i < D; ++i) p[i] += g * u[j][i];
    }
    for (auto& x : p) x.canonicalize();
    pts.push_back(p);
  }
  return pts;
}

template <std::size_t D>
pg_gen::Named_rational_points<D> generate_rational(std::uint64_t seed, std::size_t index)
{
  std::seed_seq seq{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(index),
                    std::uint32_t(0x5eedd), std::uint32_t(D)};
  Engine e(seq);
  pg_gen::Named_rational_points<D> out;
  Rational_point<D> zero;
  for (auto& x : zero) x = 0;
  switch (index % 8) {
  case 0:
    out.family = "thirds-lattice";
    out.points = to_rationals<D>(random_lattice<D>(e, small_size(e, 3, 16), 0, 3), Q(1, 3), zero);
    break;
  case 1:
    out.family = "rational-sphere";
    out.points = rational_sphere<D>(e, small_size(e, 3, 14));
    break;
  case 2: {
    out.family = "rational-sphere-and-random";
    out.points = rational_sphere<D>(e, small_size(e, 3, 10));
    for (const auto& p : rational_random<D>(e, small_size(e, 1, 4))) out.points.push_back(p);
    pg_gen::shuffle(e, out.points);
    break;
  }
  case 3:
    out.family = "rational-random";
    out.points = rational_random<D>(e, small_size(e, 3, 14));
    break;
  case 4:
    out.family = "rational-subspace";
    out.points = rational_subspace<D>(e, small_size(e, 3, 14));
    break;
  case 5:
    out.family = "rational-collinear";
    out.points = pg_gen::rational_collinear<D>(e, small_size(e, 3, 12));
    break;
  case 6: {
    // Points of {-1,0,1}^D with k non-zeros, divided by 3 and moved by sevenths:
    // co-spherical with a non-dyadic centre and radius.
    out.family = "thirds-sign-shell";
    Rational_point<D> c;
    for (auto& x : c) x = pg_gen::fraction(long(random_int(e, -6, 6)), 7L);
    out.points = to_rationals<D>(sign_shell<D>(e, small_size(e, 3, 16)), Q(1, 3), c);
    break;
  }
  default: {
    out.family = "rational-duplicates";
    out.points = rational_random<D>(e, small_size(e, 2, 10));
    for (std::size_t k = 0, m = small_size(e, 1, 4); k < m; ++k)
      out.points.push_back(out.points[std::size_t(random_int(e, 0, (long long)out.points.size() - 1))]);
    pg_gen::shuffle(e, out.points);
    break;
  }
  }
  return out;
}

template <std::size_t D>
std::string describe_rational(std::uint64_t seed, std::size_t index, const pg_gen::Named_rational_points<D>& in)
{
  std::string d = "exact input " + std::to_string(index) + " of seed " + std::to_string(seed) + " (rerun: --pg-seed " +
                  std::to_string(seed) + " --pg-first " + std::to_string(index) + " --pg-inputs 1), family " +
                  in.family + ", " + std::to_string(in.points.size()) + " points in " + std::to_string(D) + "D:\n";
  for (std::size_t k = 0; k < in.points.size(); ++k) {
    d += "  [" + std::to_string(k) + "]";
    for (const auto& x : in.points[k]) d += " " + x.get_str();
    d += "\n";
  }
  return d;
}

// ---------------------------------------------------------------------------
// The graphs under test
// ---------------------------------------------------------------------------

enum class Kind { gabriel, rng, beta, mst };

struct Graph {
  std::string name;
  Kind kind;
  bool closed;
  Q beta;             // for Kind::beta
  double beta_double; // the same value as a double, when it is one (else NaN)
  bool beta_as_ft;    // pass beta as the kernel's FT (exact kernels), else as a double
};

Graph lune(const std::string& name, Kind kind, bool closed) { return {name, kind, closed, Q(0), 0.0, false}; }

Graph beta_graph(double beta, bool closed, bool as_ft = false)
{
  return {"beta=" + pt::format_double(beta) + (closed ? " closed" : " open"), Kind::beta, closed, Q(beta), beta,
          as_ft};
}

Graph beta_fraction(long num, long den, bool closed)
{
  Q b = pg_gen::fraction(num, den);
  return {"beta=" + std::to_string(num) + "/" + std::to_string(den) + (closed ? " closed" : " open"), Kind::beta, closed,
          b, std::nan(""), true};
}

// The graphs of the main sweep: GG, RNG, beta = 1.5 and 3 with both policies, EMST.
std::vector<Graph> sweep_graphs()
{
  std::vector<Graph> g;
  for (bool c : {false, true}) g.push_back(lune(std::string("gabriel ") + (c ? "closed" : "open"), Kind::gabriel, c));
  for (bool c : {false, true}) g.push_back(lune(std::string("rng ") + (c ? "closed" : "open"), Kind::rng, c));
  for (double b : {1.5, 3.0})
    for (bool c : {false, true}) g.push_back(beta_graph(b, c));
  g.push_back(lune("emst", Kind::mst, false));
  return g;
}

// The exact sweep: the same, beta = 3 passed as FT, plus beta = 4/3 and 5/2.
std::vector<Graph> exact_graphs()
{
  std::vector<Graph> g = sweep_graphs();
  for (auto& x : g)
    if (x.kind == Kind::beta && x.beta_double == 3.0) x.beta_as_ft = true;
  const std::vector<Graph> extra = {beta_fraction(4, 3, false), beta_fraction(4, 3, true), beta_fraction(5, 2, false),
                                    beta_fraction(5, 2, true)};
  g.insert(g.end() - 1, extra.begin(), extra.end());
  return g;
}

PG::Neighborhood policy(bool closed) { return closed ? PG::Neighborhood::closed : PG::Neighborhood::open; }

template <class K>
auto beta_value(const Graph& g)
{
  if constexpr (std::is_same<typename K::FT, double>::value) {
    return g.beta_double;
  } else {
    return exact_ft<K>(g.beta);
  }
}

template <class Tag, class K, class Pts>
PG::Edge_list library_graph(const Pts& pts, const Graph& g)
{
  const auto np = P::neighborhood(policy(g.closed));
  switch (g.kind) {
  case Kind::gabriel: return PG::make_gabriel_graph<Tag>(pts, np);
  case Kind::rng: return PG::make_relative_neighborhood_graph<Tag>(pts, np);
  case Kind::beta:
    if (g.beta_as_ft) return PG::make_beta_skeleton<Tag>(pts, beta_value<K>(g), np);
    return PG::make_beta_skeleton<Tag>(pts, g.beta_double, np);
  default: return PG::make_euclidean_minimum_spanning_tree<Tag>(pts);
  }
}

Edges oracle_graph(const O::Oracle& o, const Graph& g)
{
  switch (g.kind) {
  case Kind::gabriel: return o.gabriel(g.closed);
  case Kind::rng: return o.rng(g.closed);
  case Kind::beta: return o.beta_skeleton(g.beta, g.closed);
  default: return o.mst();
  }
}

// ---------------------------------------------------------------------------
// Comparisons
// ---------------------------------------------------------------------------

bool is_subset(const Edges& a, const Edges& b) { return std::includes(b.begin(), b.end(), a.begin(), a.end()); }

void check_well_formed(const std::string& what, const PG::Edge_list& l, std::size_t n, Problems& pr)
{
  if (l.number_of_points != n) pr.push_back(what + ": number_of_points " + std::to_string(l.number_of_points));
  for (std::size_t k = 0; k < l.edges.size(); ++k) {
    const auto& e = l.edges[k];
    if (!(e.first < e.second) || e.second >= n || (k > 0 && !(l.edges[k - 1] < e))) {
      pr.push_back(what + ": edges are not sorted pairs i < j of input indices");
      return;
    }
  }
}

std::string describe_lengths(const std::vector<Q>& v)
{
  long double total = 0;
  for (const Q& x : v) total += std::sqrt((long double)x.get_d());
  return "total length ~ " + pt::format_double(double(total));
}

// The library's EMST against the oracle: edge for edge; on a difference, says whether
// it is a spanning tree at all, a minimal one (same exact squared lengths, so the
// same total length), or minimal with another tie-break than (length, i, j).
void compare_mst(const std::string& what, const Edges& lib, const Edges& ora, const O::Oracle& o, Problems& pr)
{
  if (lib == ora) return;
  std::string kind;
  if (!o.is_spanning_tree(lib)) kind = "not a spanning tree of the sites";
  else if (o.squared_lengths(lib) != o.squared_lengths(ora))
    kind = "not minimal: the exact squared lengths differ (library " + describe_lengths(o.squared_lengths(lib)) +
           ", oracle " + describe_lengths(o.squared_lengths(ora)) + ")";
  else kind = "minimal (the same exact lengths) but not the tie-break by (length, i, j)";
  compare_edges(what + " [" + kind + "]", lib, ora, pr);
}

// The nearest centroid neighbours (k = 1 and 3) against the influence oracle, with each search: the
// default (the kd-tree up to 8 dimensions, the scan above), the kd-tree and the scan.
template <class Pts, class Raw>
void check_centroid_neighbors(const Pts& pts, const Raw& raw, Problems& pr)
{
  namespace I = PG::internal;
  const pg_influence_oracle::Influence_oracle io(raw);
  for (std::size_t k : {std::size_t(1), std::size_t(3)}) {
    const std::string what = "NCN k=" + std::to_string(k);
    if (k >= io.number_of_sites()) {
      expect_invalid(what, [&] { PG::nearest_centroid_neighbors(pts, k); }, pr);
      continue;
    }
    const auto rows = io.nearest_centroid_neighbors(k);
    for (I::Centroid_search how : {I::Centroid_search::automatic, I::Centroid_search::kd_tree, I::Centroid_search::scan}) {
      const PG::Nearest_neighbor_lists l =
        I::nearest_centroid_neighbors<CGAL::Sequential_tag>(pts, k, CGAL::parameters::default_values(), how);
      for (std::size_t i = 0; i < rows.size(); ++i)
        if (l.neighbors_of(i) != rows[i]) {
          pr.push_back(what + " (search " + std::to_string(int(how)) + "): row " + std::to_string(i) + " differs");
          break;
        }
    }
  }
}

std::string seconds_since(std::chrono::steady_clock::time_point start)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f s",
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return buf;
}

// Counts per graph: how many inputs were compared with each kernel / code path.
struct Graph_tally {
  std::size_t main = 0, dynamic = 0, epeck = 0, parallel = 0, forms = 0;
  std::size_t policy_matters = 0; // inputs where the closed policy gives fewer edges
};

struct Tally {
  std::size_t inputs = 0, failures = 0, cross_checked = 0, with_duplicates = 0, mst_ties = 0, max_points = 0;
  std::size_t edges = 0;
  std::map<std::string, Graph_tally> graphs;
};

// All graphs of one kernel and concurrency tag against the expected edges; returns
// the library's edges.
template <class Tag, class K, class Pts>
std::vector<Edges> check_kernel(const std::string& label, const Pts& pts, const O::Oracle& o,
                                const std::vector<Graph>& graphs, const std::vector<Edges>& expected, bool against_oracle,
                                Problems& pr)
{
  std::vector<Edges> got(graphs.size());
  for (std::size_t k = 0; k < graphs.size(); ++k) {
    const Graph& g = graphs[k];
    const std::string what = label + g.name;
    try {
      const PG::Edge_list l = library_graph<Tag, K>(pts, g);
      check_well_formed(what, l, o.number_of_points(), pr);
      if (l.duplicate_groups != o.duplicate_groups()) pr.push_back(what + ": duplicate_groups differ");
      got[k] = Edges(l.edges.begin(), l.edges.end());
      if (g.kind == Kind::mst && against_oracle) compare_mst(what, got[k], expected[k], o, pr);
      else compare_edges(what, got[k], expected[k], pr);
    } catch (const std::exception& ex) {
      pr.push_back(what + ": unexpected exception: " + ex.what());
    }
  }
  return got;
}

// The output-iterator forms, duplicate_groups_output, the reject policy, a point map
// and geom_traits must agree with the make_ forms.
template <std::size_t D>
void check_forms(const std::vector<typename Kd<D>::Point_d>& pts, const O::Oracle& o, const std::vector<Graph>& graphs,
                 const std::vector<Edges>& expected, Problems& pr)
{
  using Seq = CGAL::Sequential_tag;
  auto collect = [](auto f) {
    Edges e;
    f(std::back_inserter(e));
    return e;
  };
  std::vector<std::pair<typename Kd<D>::Point_d, int>> tagged;
  for (std::size_t i = 0; i < pts.size(); ++i) tagged.emplace_back(pts[i], int(i));
  const CGAL::First_of_pair_property_map<std::pair<typename Kd<D>::Point_d, int>> map;
  for (std::size_t k = 0; k < graphs.size(); ++k) {
    const Graph& g = graphs[k];
    const auto np = P::neighborhood(policy(g.closed));
    const std::string what = g.name;
    try {
      Edges out, via_map, via_traits;
      switch (g.kind) {
      case Kind::gabriel:
        out = collect([&](auto it) { PG::gabriel_graph<Seq>(pts, it, np); });
        via_map = PG::make_gabriel_graph(tagged, P::neighborhood(policy(g.closed)).point_map(map)).edges;
        via_traits = PG::make_gabriel_graph(pts, P::neighborhood(policy(g.closed)).geom_traits(Kd<D>())).edges;
        break;
      case Kind::rng:
        out = collect([&](auto it) { PG::relative_neighborhood_graph<Seq>(pts, it, np); });
        via_map = PG::make_relative_neighborhood_graph(tagged, P::neighborhood(policy(g.closed)).point_map(map)).edges;
        via_traits =
            PG::make_relative_neighborhood_graph(pts, P::neighborhood(policy(g.closed)).geom_traits(Kd<D>())).edges;
        break;
      case Kind::beta:
        out = collect([&](auto it) { PG::beta_skeleton<Seq>(pts, g.beta_double, it, np); });
        via_map = PG::make_beta_skeleton(tagged, g.beta_double, P::neighborhood(policy(g.closed)).point_map(map)).edges;
        via_traits =
            PG::make_beta_skeleton(pts, g.beta_double, P::neighborhood(policy(g.closed)).geom_traits(Kd<D>())).edges;
        break;
      default:
        out = collect([&](auto it) { PG::euclidean_minimum_spanning_tree<Seq>(pts, it); });
        via_map = PG::make_euclidean_minimum_spanning_tree(tagged, P::point_map(map)).edges;
        via_traits = PG::make_euclidean_minimum_spanning_tree(pts, P::geom_traits(Kd<D>())).edges;
        break;
      }
      compare_edges(what + " (output iterator)", out, expected[k], pr);
      compare_edges(what + " (point_map)", via_map, expected[k], pr);
      compare_edges(what + " (geom_traits)", via_traits, expected[k], pr);
    } catch (const std::exception& ex) {
      pr.push_back(what + " (other forms): unexpected exception: " + ex.what());
    }
  }
  try {
    Groups groups;
    Edges e;
    PG::gabriel_graph(pts, std::back_inserter(e), P::duplicate_groups_output(std::back_inserter(groups)));
    if (groups != o.duplicate_groups()) pr.push_back("duplicate_groups_output differs from the oracle's groups");
    Groups groups_mst;
    Edges m;
    PG::euclidean_minimum_spanning_tree(pts, std::back_inserter(m),
                                        P::duplicate_groups_output(std::back_inserter(groups_mst)));
    if (groups_mst != o.duplicate_groups()) pr.push_back("duplicate_groups_output (emst) differs from the oracle's");
  } catch (const std::exception& ex) {
    pr.push_back(std::string("duplicate_groups_output: unexpected exception: ") + ex.what());
  }
  const bool has_duplicates = !o.duplicate_groups().empty();
  const auto reject = P::duplicates(PG::Duplicates_policy::reject);
  auto check_reject = [&](const std::string& what, auto f, const Edges& exp) {
    bool threw = false;
    try {
      const Edges r = f();
      compare_edges(what + " with Duplicates_policy::reject", r, exp, pr);
    } catch (const PG::Invalid_input&) {
      threw = true;
    } catch (const std::exception& ex) {
      pr.push_back(what + " with Duplicates_policy::reject: exception other than Invalid_input: " + ex.what());
      return;
    }
    if (threw != has_duplicates)
      pr.push_back(what + (threw ? ": reject threw without duplicates" : ": reject did not throw on duplicates"));
  };
  check_reject("rng open", [&] { return PG::make_relative_neighborhood_graph(pts, reject).edges; }, expected[2]);
  check_reject("emst", [&] { return PG::make_euclidean_minimum_spanning_tree(pts, reject).edges; }, expected.back());
}

struct Extras {
  bool dynamic = false, epeck = false, parallel = false, forms = false, cross_check = false;
};

// Shares of the sweep's inputs that get each extra check (Epeck_d is slow in 16D).
template <std::size_t D>
Extras extras_for(std::size_t i)
{
  Extras x;
  x.dynamic = i % 4 == 1;
  x.epeck = i % (D == 16 ? 32 : 16) == 3;
  x.parallel = have_parallel && i % 5 == 0;
  x.forms = i % 6 == 2;
  x.cross_check = i % 40 == 0;
  return x;
}

// exact_oracle.h (literal ball centres, rational coordinates) against this oracle.
template <std::size_t D, class Points_>
void cross_check_oracles(const Points_& points, const O::Oracle& o, const std::vector<Graph>& graphs,
                         const std::vector<Edges>& expected, Problems& pr)
{
  const auto rat = pg_oracle::to_rational(points);
  for (std::size_t k = 0; k < graphs.size(); ++k) {
    const Graph& g = graphs[k];
    Edges lit;
    switch (g.kind) {
    case Kind::gabriel: lit = pg_oracle::gabriel(rat, g.closed); break;
    case Kind::rng: lit = pg_oracle::rng(rat, g.closed); break;
    case Kind::beta: lit = pg_oracle::beta_skeleton(rat, g.beta, g.closed); break;
    default: lit = pg_oracle::mst(rat); break;
    }
    compare_edges("oracles disagree (lune_oracle_dd.h vs exact_oracle.h) on " + g.name, expected[k], lit, pr);
  }
  if (pg_oracle::merge_duplicates(rat).duplicate_groups != o.duplicate_groups())
    pr.push_back("oracles disagree on the duplicate groups");
}

void print_tally(const std::string& title, const Tally& t, const std::vector<Graph>& graphs, const std::string& time)
{
  std::cout << title << ": " << t.inputs << " inputs (up to " << t.max_points << " points, " << t.with_duplicates
            << " with duplicates, " << t.mst_ties << " whose EMST is decided by the tie rule), " << t.edges
            << " oracle edges, " << t.cross_checked << " also checked against exact_oracle.h, "
            << time << "\n";
  for (const Graph& g : graphs) {
    const Graph_tally& c = t.graphs.at(g.name);
    std::cout << "  " << g.name << ": " << c.main << " inputs";
    if (c.dynamic) std::cout << ", " << c.dynamic << " with Dynamic_dimension_tag";
    if (c.epeck) std::cout << ", " << c.epeck << " with Epeck_d";
    if (c.parallel) std::cout << ", " << c.parallel << " with Parallel_tag";
    if (c.forms) std::cout << ", " << c.forms << " through the other call forms";
    if (g.kind != Kind::mst && g.closed) std::cout << "; closed != open on " << c.policy_matters;
    std::cout << '\n';
  }
  std::cout << std::flush;
}

// The main sweep of dimension D: `count` generated inputs, each with
// Epick_d<Dimension_tag<D>> against the oracle, and the extras of extras_for().
template <std::size_t D>
Tally sweep(std::size_t count)
{
  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t s = pt::seed();
  const std::vector<Graph> graphs = sweep_graphs();
  Tally t;
  for (const Graph& g : graphs) t.graphs[g.name];
  for (std::size_t i = pt::first_input(); i < pt::first_input() + count; ++i) {
    const auto in = generate<D>(s, i);
    const Extras x = extras_for<D>(i);
    Problems pr;
    try {
      const O::Oracle o(O::from_doubles<D>(in.points));
      std::vector<Edges> expected;
      for (const Graph& g : graphs) expected.push_back(oracle_graph(o, g));
      ++t.inputs;
      t.max_points = std::max(t.max_points, in.points.size());
      t.with_duplicates += !o.duplicate_groups().empty();
      t.mst_ties += !o.mst_is_unique(expected.back());
      for (std::size_t k = 0; k < graphs.size(); ++k) {
        t.edges += expected[k].size();
        Graph_tally& c = t.graphs[graphs[k].name];
        ++c.main;
        if (graphs[k].closed && graphs[k].kind != Kind::mst && expected[k] != expected[k - 1]) ++c.policy_matters;
        c.dynamic += x.dynamic;
        c.epeck += x.epeck;
        c.parallel += x.parallel;
        c.forms += x.forms;
      }
      const auto pts = to_kernel<Kd<D>, D>(in.points);
      const auto lib = check_kernel<CGAL::Sequential_tag, Kd<D>>("", pts, o, graphs, expected, true, pr);
      if (x.dynamic)
        check_kernel<CGAL::Sequential_tag, Kdyn>("Dynamic_dimension_tag: ", to_kernel<Kdyn, D>(in.points), o, graphs,
                                                 expected, true, pr);
      if (x.epeck)
        check_kernel<CGAL::Sequential_tag, Ked<D>>("Epeck_d: ", to_exact_kernel<Ked<D>, D>(in.points), o, graphs,
                                                   expected, true, pr);
#ifdef CGAL_LINKED_WITH_TBB
      if (x.parallel)
        check_kernel<CGAL::Parallel_tag, Kd<D>>("Parallel_tag vs Sequential_tag: ", pts, o, graphs, lib, false, pr);
#endif
      if (x.forms) check_forms<D>(pts, o, graphs, expected, pr);
      check_centroid_neighbors(pts, in.points, pr);
      if (x.cross_check && in.points.size() <= 14) {
        cross_check_oracles<D>(in.points, o, graphs, expected, pr);
        ++t.cross_checked;
      }
    } catch (const std::exception& ex) {
      pr.push_back(std::string("unexpected exception: ") + ex.what());
    }
    if (!report(pt::describe(s, i, in), pr) && ++t.failures >= 10) {
      FAIL_CHECK("stopping after 10 failing inputs");
      break;
    }
  }
  print_tally(std::to_string(D) + "D sweep", t, graphs,
              seconds_since(start));
  return t;
}

// Exact rational input: Epeck_d<Dimension_tag<D>> (and on a share
// Epeck_d<Dynamic_dimension_tag>) against the oracle.
template <std::size_t D>
Tally rational_sweep(std::size_t count)
{
  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t s = pt::seed();
  const std::vector<Graph> graphs = exact_graphs();
  Tally t;
  for (const Graph& g : graphs) t.graphs[g.name];
  for (std::size_t i = pt::first_input(); i < pt::first_input() + count; ++i) {
    const auto in = generate_rational<D>(s, i);
    const bool dynamic = i % 4 == 1;
    Problems pr;
    try {
      const O::Oracle o(O::from_rationals<D>(in.points));
      std::vector<Edges> expected;
      for (const Graph& g : graphs) expected.push_back(oracle_graph(o, g));
      ++t.inputs;
      t.max_points = std::max(t.max_points, in.points.size());
      t.with_duplicates += !o.duplicate_groups().empty();
      t.mst_ties += !o.mst_is_unique(expected.back());
      for (std::size_t k = 0; k < graphs.size(); ++k) {
        t.edges += expected[k].size();
        Graph_tally& c = t.graphs[graphs[k].name];
        ++c.main;
        c.dynamic += dynamic;
        if (graphs[k].closed && graphs[k].kind != Kind::mst && expected[k] != expected[k - 1]) ++c.policy_matters;
      }
      check_kernel<CGAL::Sequential_tag, Ked<D>>("", to_exact_kernel<Ked<D>, D>(in.points), o, graphs, expected, true,
                                                 pr);
      check_centroid_neighbors(to_exact_kernel<Ked<D>, D>(in.points), in.points, pr);
      if (dynamic)
        check_kernel<CGAL::Sequential_tag, Kedyn>("Epeck_d<Dynamic_dimension_tag>: ",
                                                  to_exact_kernel<Kedyn, D>(in.points), o, graphs, expected, true, pr);
      if (i % 10 == 0 && in.points.size() <= 14) {
        cross_check_oracles<D>(in.points, o, graphs, expected, pr);
        ++t.cross_checked;
      }
    } catch (const std::exception& ex) {
      pr.push_back(std::string("unexpected exception: ") + ex.what());
    }
    if (!report(describe_rational<D>(s, i, in), pr) && ++t.failures >= 10) {
      FAIL_CHECK("stopping after 10 failing inputs");
      break;
    }
  }
  print_tally(std::to_string(D) + "D exact sweep (Epeck_d<Dimension_tag<" + std::to_string(D) +
                  ">>; Dynamic_dimension_tag: Epeck_d<Dynamic_dimension_tag>)",
              t, graphs,
              seconds_since(start));
  return t;
}

// ---------------------------------------------------------------------------
// Larger inputs: invariants and sampled exact decisions
// ---------------------------------------------------------------------------

// The beta values of the larger inputs besides beta = 1 (GG) and beta = 2 (RNG), which
// are computed as such; in 4D and 8D beta = 1 and 2 are also computed as
// beta-skeletons and compared with GG and RNG. Fewer values in higher dimensions,
// where the library takes longer.
template <std::size_t D>
std::vector<double> large_betas()
{
  if (D == 4) return {1.0, 1.25, 1.5, 2.0, 3.0, 5.0};
  if (D == 8) return {1.0, 1.5, 2.0, 3.0};
  return {1.5, 3.0};
}

struct Large_graphs {
  Edges gabriel[2], rng[2], mst;
  std::vector<double> betas;
  std::vector<Edges> beta[2]; // by betas
  Groups groups;

  const Edges& beta_edges(double b, int c) const
  {
    return beta[c][std::size_t(std::find(betas.begin(), betas.end(), b) - betas.begin())];
  }
};

template <class Tag, std::size_t D>
Large_graphs large_library_graphs(const std::vector<typename Kd<D>::Point_d>& pts)
{
  Large_graphs g;
  g.betas = large_betas<D>();
  for (int c = 0; c < 2; ++c) {
    const auto np = P::neighborhood(policy(c == 1));
    const auto gg = PG::make_gabriel_graph<Tag>(pts, np);
    g.gabriel[c] = gg.edges;
    if (c == 0) g.groups = gg.duplicate_groups;
    g.rng[c] = PG::make_relative_neighborhood_graph<Tag>(pts, np).edges;
    for (double b : g.betas) g.beta[c].push_back(PG::make_beta_skeleton<Tag>(pts, b, np).edges);
  }
  g.mst = PG::make_euclidean_minimum_spanning_tree<Tag>(pts).edges;
  return g;
}

void require_subset(const std::string& what, const Edges& a, const Edges& b, Problems& pr)
{
  if (!is_subset(a, b))
    pr.push_back("inclusion " + what + " fails: " + pt::describe_edges(difference(a, b)) + " not in the larger graph");
}

// Exact spot checks of single pairs with the Pair_checker: edges must have no
// witness, sampled non-edges (taken among the edges of a larger graph, so that they
// are close calls) must have one.
void spot_check(const std::string& what, const O::Pair_checker& pc, const std::vector<O::Ball>& balls, bool closed,
                const Edges& edges, const Edges& non_edge_pool, std::size_t samples, Engine& e, std::size_t& checked,
                Problems& pr)
{
  const Edges pool = difference(non_edge_pool, edges);
  for (std::size_t k = 0; k < samples && !edges.empty(); ++k) {
    const Edge& ed = edges[std::size_t(random_int(e, 0, (long long)edges.size() - 1))];
    std::size_t w = 0;
    ++checked;
    if (!pc.alive(balls, closed, ed.first, ed.second, &w))
      pr.push_back(what + ": edge " + std::to_string(ed.first) + "-" + std::to_string(ed.second) +
                   " has the witness " + std::to_string(w) + " in its neighbourhood");
  }
  for (std::size_t k = 0; k < samples && !pool.empty(); ++k) {
    const Edge& ed = pool[std::size_t(random_int(e, 0, (long long)pool.size() - 1))];
    ++checked;
    if (pc.alive(balls, closed, ed.first, ed.second))
      pr.push_back(what + ": pair " + std::to_string(ed.first) + "-" + std::to_string(ed.second) +
                   " is missing but has no witness in its neighbourhood");
  }
}

// The cycle property of the EMST with the tie rule, on sampled pairs outside the tree:
// every tree edge on the path between the ends of a pair precedes the pair in the
// order (exact squared length, i, j).
void spot_check_mst(const O::Pair_checker& pc, const Edges& tree, const Edges& pool, std::size_t samples, Engine& e,
                    std::size_t& checked, Problems& pr)
{
  const auto& reps = pc.sites().representatives;
  const std::size_t n = pc.sites().site_of.size();
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> adj(n); // (neighbour, tree edge index)
  std::vector<O::Z> len(tree.size());
  for (std::size_t k = 0; k < tree.size(); ++k) {
    adj[tree[k].first].emplace_back(tree[k].second, k);
    adj[tree[k].second].emplace_back(tree[k].first, k);
    len[k] = pc.scaled_squared_distance(tree[k].first, tree[k].second);
  }
  auto precedes = [&](const O::Z& la, const Edge& a, const O::Z& lb, const Edge& b) {
    const int c = cmp(la, lb);
    return c != 0 ? c < 0 : a < b;
  };
  const Edges candidates = difference(pool, tree);
  for (std::size_t k = 0; k < samples && !candidates.empty() && reps.size() >= 2; ++k) {
    const Edge p = candidates[std::size_t(random_int(e, 0, (long long)candidates.size() - 1))];
    const O::Z lp = pc.scaled_squared_distance(p.first, p.second);
    // Path from p.first to p.second in the tree (depth-first search with parents).
    std::vector<std::size_t> via(n, std::size_t(-1)), parent(n, std::size_t(-1));
    std::vector<bool> seen(n, false);
    std::vector<std::size_t> stack{p.first};
    seen[p.first] = true;
    while (!stack.empty()) {
      const std::size_t x = stack.back();
      stack.pop_back();
      for (const auto& [y, idx] : adj[x])
        if (!seen[y]) {
          seen[y] = true;
          parent[y] = x;
          via[y] = idx;
          stack.push_back(y);
        }
    }
    ++checked;
    if (!seen[p.second]) {
      pr.push_back("emst: sites " + std::to_string(p.first) + " and " + std::to_string(p.second) + " are not connected");
      continue;
    }
    for (std::size_t y = p.second; y != p.first; y = parent[y]) {
      const std::size_t idx = via[y];
      if (!precedes(len[idx], tree[idx], lp, p)) {
        pr.push_back("emst: the pair " + std::to_string(p.first) + "-" + std::to_string(p.second) +
                     " precedes the tree edge " + std::to_string(tree[idx].first) + "-" +
                     std::to_string(tree[idx].second) + " on the tree path between its ends (cycle property)");
        break;
      }
    }
  }
}

// Close pairs of sites, for the spot checks: for some random sites, their nearest
// other sites (by squared distances in long double, whose range covers the 2^+-300
// scales; approximate, which is enough to choose pairs).
template <std::size_t D>
Edges near_pairs(const Points<D>& p, const std::vector<std::size_t>& reps, std::size_t sources, std::size_t k, Engine& e)
{
  Edges out;
  if (reps.size() < 2) return out;
  for (std::size_t s = 0; s < sources; ++s) {
    const std::size_t i = reps[std::size_t(random_int(e, 0, (long long)reps.size() - 1))];
    std::vector<std::pair<long double, std::size_t>> d;
    for (std::size_t j : reps) {
      if (j == i) continue;
      long double x = 0;
      for (std::size_t c = 0; c < D; ++c) {
        const long double t = (long double)p[i][c] - (long double)p[j][c];
        x += t * t;
      }
      d.emplace_back(x, j);
    }
    const std::size_t m = std::min(k, d.size());
    std::partial_sort(d.begin(), d.begin() + std::ptrdiff_t(m), d.end());
    for (std::size_t r = 0; r < m; ++r) out.emplace_back(std::min(i, d[r].second), std::max(i, d[r].second));
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

Edges merged(const Edges& a, const Edges& b)
{
  Edges out;
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

struct Large_tally {
  std::size_t inputs = 0, max_points = 0, parallel = 0, spot_checks = 0, failures = 0;
};

template <std::size_t D>
void check_large(const pg_gen::Named_points<D>& in, bool parallel, Engine& e, Large_tally& t, Problems& pr)
{
  const auto pts = to_kernel<Kd<D>, D>(in.points);
  const Large_graphs g = large_library_graphs<CGAL::Sequential_tag, D>(pts);
  // The chain and the policies.
  require_subset("EMST in RNG(open)", g.mst, g.rng[0], pr);
  require_subset("RNG(open) in GG(closed)", g.rng[0], g.gabriel[1], pr);
  require_subset("GG(closed) in GG(open)", g.gabriel[1], g.gabriel[0], pr);
  require_subset("RNG(closed) in RNG(open)", g.rng[1], g.rng[0], pr);
  for (int c = 0; c < 2; ++c) {
    const std::string pol = c ? " closed" : " open";
    // beta monotonicity along GG (beta = 1), the betas, RNG (beta = 2), in ascending order.
    std::vector<std::pair<double, const Edges*>> chain = {{1.0, &g.gabriel[c]}, {2.0, &g.rng[c]}};
    for (std::size_t b = 0; b < g.betas.size(); ++b) {
      if (g.betas[b] == 1.0) compare_edges("beta=1 vs GG" + pol, g.beta[c][b], g.gabriel[c], pr);
      else if (g.betas[b] == 2.0) compare_edges("beta=2 vs RNG" + pol, g.beta[c][b], g.rng[c], pr);
      else chain.emplace_back(g.betas[b], &g.beta[c][b]);
    }
    std::sort(chain.begin(), chain.end());
    for (std::size_t k = 1; k < chain.size(); ++k)
      require_subset("beta=" + pt::format_double(chain[k].first) + " in beta=" + pt::format_double(chain[k - 1].first) +
                         pol,
                     *chain[k].second, *chain[k - 1].second, pr);
  }
  for (std::size_t b = 0; b < g.betas.size(); ++b) {
    require_subset("beta=" + pt::format_double(g.betas[b]) + " closed in open", g.beta[1][b], g.beta[0][b], pr);
    if (g.betas[b] > 1)
      require_subset("beta=" + pt::format_double(g.betas[b]) + " open in GG(closed)", g.beta[0][b], g.gabriel[1], pr);
  }
  // Sites, the spanning tree, and exact spot checks.
  const O::Pair_checker pc(O::from_doubles<D>(in.points));
  if (g.groups != pc.sites().duplicate_groups) pr.push_back("duplicate groups differ from the exact ones");
  const std::size_t sites = pc.sites().representatives.size();
  if (g.mst.size() != (sites == 0 ? 0 : sites - 1))
    pr.push_back("emst has " + std::to_string(g.mst.size()) + " edges for " + std::to_string(sites) + " sites");
  for (const Edges* es : {&g.gabriel[0], &g.gabriel[1], &g.rng[0], &g.rng[1], &g.mst})
    for (const Edge& ed : *es)
      if (pc.sites().site_of[ed.first] != ed.first || pc.sites().site_of[ed.second] != ed.second) {
        pr.push_back("an edge " + std::to_string(ed.first) + "-" + std::to_string(ed.second) +
                     " has an end that is not the representative of its site");
        break;
      }
  const std::size_t samples = 2;
  const Edges near = near_pairs<D>(in.points, pc.sites().representatives, 30, 6, e);
  for (int c = 0; c < 2; ++c) {
    const std::string pol = c ? " closed" : " open";
    spot_check("gabriel" + pol, pc, O::gabriel_balls(), c == 1, g.gabriel[c], c ? g.gabriel[0] : near, samples, e,
               t.spot_checks, pr);
    spot_check("rng" + pol, pc, O::rng_balls(), c == 1, g.rng[c], merged(near, g.gabriel[1]), samples, e,
               t.spot_checks, pr);
    spot_check("beta=1.5" + pol, pc, O::beta_balls(Q(3, 2)), c == 1, g.beta_edges(1.5, c), merged(near, g.gabriel[1]),
               samples, e, t.spot_checks, pr);
    spot_check("beta=3" + pol, pc, O::beta_balls(Q(3)), c == 1, g.beta_edges(3.0, c), merged(near, g.rng[0]), samples,
               e, t.spot_checks, pr);
  }
  spot_check_mst(pc, g.mst, merged(near, g.rng[0]), 8, e, t.spot_checks, pr);
#ifdef CGAL_LINKED_WITH_TBB
  if (parallel) {
    const Large_graphs par = large_library_graphs<CGAL::Parallel_tag, D>(pts);
    for (int c = 0; c < 2; ++c) {
      const std::string pol = c ? " closed" : " open";
      compare_edges("Parallel_tag vs Sequential_tag: gabriel" + pol, par.gabriel[c], g.gabriel[c], pr);
      compare_edges("Parallel_tag vs Sequential_tag: rng" + pol, par.rng[c], g.rng[c], pr);
      for (std::size_t b = 0; b < g.betas.size(); ++b)
        compare_edges("Parallel_tag vs Sequential_tag: beta=" + pt::format_double(g.betas[b]) + pol, par.beta[c][b],
                      g.beta[c][b], pr);
    }
    compare_edges("Parallel_tag vs Sequential_tag: emst", par.mst, g.mst, pr);
    if (par.groups != g.groups) pr.push_back("Parallel_tag vs Sequential_tag: duplicate groups differ");
    ++t.parallel;
  }
#else
  (void)parallel;
#endif
  ++t.inputs;
  t.max_points = std::max(t.max_points, in.points.size());
}

// Sizes by dimension (4D, 8D, 16D): the library takes longer in higher dimensions.
template <std::size_t D>
constexpr std::size_t large_size(std::size_t n4, std::size_t n8, std::size_t n16)
{
  return D == 4 ? n4 : (D == 8 ? n8 : n16);
}

template <std::size_t D>
std::vector<Family<D>> large_families()
{
  std::vector<Family<D>> f;
  f.emplace_back("uniform", [](Engine& e) { return pg_gen::uniform_doubles<D>(e, 200); });
  f.emplace_back("uniform-many", [](Engine& e) { return pg_gen::uniform_doubles<D>(e, large_size<D>(2000, 500, 250)); });
  f.emplace_back("lattice-with-duplicates", [](Engine& e) {
    return random_lattice<D>(e, large_size<D>(2000, 400, 200), 0, 2);
  });
  f.emplace_back("sign-shell-and-lattice", [](Engine& e) {
    Points<D> p = distinct_points<D>(e, large_size<D>(300, 200, 160), [](Engine& g) { return sign_vector<D>(g, 2); });
    for (const auto& q : random_lattice<D>(e, large_size<D>(200, 50, 40), -1, 1)) p.push_back(q);
    pg_gen::shuffle(e, p);
    return p;
  });
  f.emplace_back("hypercube-vertices", [](Engine& e) {
    // 4D: all 16 vertices, ten copies each; otherwise distinct vertices.
    if (D == 4) return pg_gen::with_duplicates(e, distinct_points<D>(e, 16, hypercube_vertex<D>), 200);
    return distinct_points<D>(e, large_size<D>(0, 256, 200), hypercube_vertex<D>);
  });
  f.emplace_back("clustered", [](Engine& e) {
    const std::size_t n = large_size<D>(1000, 300, 200);
    return clustered<D>(e, n, n / 2);
  });
  f.emplace_back("affine-subspace", [](Engine& e) { return affine_subspace<D>(e, large_size<D>(600, 250, 200), true); });
  f.emplace_back("uniform-huge-or-tiny", [](Engine& e) {
    return pg_gen::scaled<D>(pg_gen::uniform_doubles<D>(e, large_size<D>(500, 250, 200)), coin(e) ? 300 : -300);
  });
  f.emplace_back("lattice-ulp", [](Engine& e) {
    return pg_gen::ulp_perturbed<D>(e, random_lattice<D>(e, large_size<D>(500, 250, 200), 0, 3), 0.2);
  });
  return f;
}

template <std::size_t D>
Large_tally large_sweep(std::size_t count)
{
  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t s = pt::seed();
  static const auto fam = large_families<D>();
  Large_tally t;
  for (std::size_t i = pt::first_input(); i < pt::first_input() + count; ++i) {
    const auto& f = fam[i % fam.size()];
    std::seed_seq seq{std::uint32_t(s), std::uint32_t(s >> 32), std::uint32_t(i), std::uint32_t(0x1a49e),
                      std::uint32_t(D)};
    Engine e(seq);
    const pg_gen::Named_points<D> in{f.first, f.second(e)};
    Problems pr;
    try {
      check_large<D>(in, have_parallel && i % 2 == 0, e, t, pr);
    } catch (const std::exception& ex) {
      pr.push_back(std::string("unexpected exception: ") + ex.what());
    }
    if (!pr.empty()) {
      // The full input is long; its family, size and rerun options identify it.
      report("large input " + std::to_string(i) + " of seed " + std::to_string(s) + " (rerun: --pg-seed " +
                 std::to_string(s) + " --pg-first " + std::to_string(i) + " --pg-inputs 1), family " + in.family +
                 ", " + std::to_string(in.points.size()) + " points in " + std::to_string(D) + "D\n",
             pr);
      if (++t.failures >= 5) break;
    }
  }
  std::cout << D << "D large inputs: " << t.inputs << " inputs of up to " << t.max_points
            << " points, inclusion chain EMST <= RNG(open) <= GG(closed) <= GG(open), beta monotonicity over "
            << large_betas<D>().size() + (D == 16 ? 2 : 0) << " values, " << t.spot_checks << " exact spot checks, " << t.parallel
            << " also with Parallel_tag, "
            << seconds_since(start) << std::endl;
  return t;
}

// ---------------------------------------------------------------------------
// Named cases
// ---------------------------------------------------------------------------

Edges complete_graph(const std::vector<std::size_t>& v)
{
  Edges e;
  for (std::size_t a = 0; a < v.size(); ++a)
    for (std::size_t b = a + 1; b < v.size(); ++b) e.emplace_back(std::min(v[a], v[b]), std::max(v[a], v[b]));
  std::sort(e.begin(), e.end());
  return e;
}

// All graphs of a fixed input against the oracle (all kernels), plus expected edges
// worked out by hand where given (graph name -> edges).
template <std::size_t D>
bool check_named(const std::string& name, const Points<D>& points, const std::map<std::string, Edges>& by_hand = {})
{
  Problems pr;
  const std::vector<Graph> graphs = sweep_graphs();
  try {
    const O::Oracle o(O::from_doubles<D>(points));
    std::vector<Edges> expected;
    for (const Graph& g : graphs) expected.push_back(oracle_graph(o, g));
    for (const auto& [graph, edges] : by_hand) {
      const auto it = std::find_if(graphs.begin(), graphs.end(), [&](const Graph& g) { return g.name == graph; });
      if (it == graphs.end()) {
        pr.push_back("no graph named " + graph);
        continue;
      }
      compare_edges("oracle vs worked by hand: " + graph, expected[std::size_t(it - graphs.begin())], edges, pr);
    }
    const auto pts = to_kernel<Kd<D>, D>(points);
    const auto lib = check_kernel<CGAL::Sequential_tag, Kd<D>>("", pts, o, graphs, expected, true, pr);
    check_kernel<CGAL::Sequential_tag, Kdyn>("Dynamic_dimension_tag: ", to_kernel<Kdyn, D>(points), o, graphs,
                                             expected, true, pr);
    if (points.size() <= 40)
      check_kernel<CGAL::Sequential_tag, Ked<D>>("Epeck_d: ", to_exact_kernel<Ked<D>, D>(points), o, graphs, expected,
                                                 true, pr);
#ifdef CGAL_LINKED_WITH_TBB
    check_kernel<CGAL::Parallel_tag, Kd<D>>("Parallel_tag vs Sequential_tag: ", pts, o, graphs, lib, false, pr);
#endif
    check_forms<D>(pts, o, graphs, expected, pr);
    if (points.size() <= 16) cross_check_oracles<D>(points, o, graphs, expected, pr);
  } catch (const std::exception& ex) {
    pr.push_back(std::string("unexpected exception: ") + ex.what());
  }
  std::string d = "named input " + name + " (" + std::to_string(points.size()) + " points in " + std::to_string(D) +
                  "D):\n";
  if (points.size() <= 40)
    for (std::size_t i = 0; i < points.size(); ++i) {
      d += "  [" + std::to_string(i) + "]";
      for (double x : points[i]) d += " " + pt::format_double(x);
      d += "\n";
    }
  return report(d, pr);
}

// The origin and the unit vectors: GG(open) is complete (the origin lies on the
// sphere with diameter e_i e_j), GG(closed), RNG and the EMST are the star at the origin.
template <std::size_t D>
void check_corner_simplex(double scale_exponent)
{
  Points<D> p(D + 1);
  for (std::size_t i = 0; i < D; ++i) p[i + 1][i] = 1.0;
  p = pg_gen::scaled<D>(p, int(scale_exponent));
  std::vector<std::size_t> all(D + 1);
  for (std::size_t i = 0; i <= D; ++i) all[i] = i;
  Edges star;
  for (std::size_t i = 1; i <= D; ++i) star.emplace_back(0, i);
  // beta = 1.5: the origin v is in the lune of (e_i, e_j), since D(p,v) = 1 < 1.5 (v-p).(q-p)
  // = 1.5 and symmetrically for q; no unit vector is in the lune of (0, e_i), since
  // 1.5 (e_j - 0).(e_i - 0) = 0 < D(0, e_j) = 1.
  const std::map<std::string, Edges> by_hand = {
      {"gabriel open", complete_graph(all)}, {"gabriel closed", star}, {"rng open", star}, {"rng closed", star},
      {"beta=1.5 open", star},               {"beta=1.5 closed", star}, {"emst", star}};
  CHECK(check_named<D>("corner-simplex-2^" + pt::format_double(scale_exponent), p, by_hand));
}

// All vertices of the hypercube {0,1}^m embedded in R^D (first m coordinates): for
// w another vertex, (w-p).(w-q) >= 0 with equality iff w agrees with p and q where
// they agree, so GG(open) is complete and GG(closed) is the hypercube's edge graph;
// RNG (both policies) is the edge graph as well; the EMST has 2^m - 1 unit edges.
template <std::size_t D>
void check_hypercube(std::size_t m, bool with_oracle)
{
  Points<D> p;
  for (std::size_t v = 0; v < (std::size_t(1) << m); ++v) {
    Point<D> q{};
    for (std::size_t k = 0; k < m; ++k) q[k] = double((v >> k) & 1);
    p.push_back(q);
  }
  Edges cube;
  for (std::size_t a = 0; a < p.size(); ++a)
    for (std::size_t b = a + 1; b < p.size(); ++b)
      if (__builtin_popcountll(a ^ b) == 1) cube.emplace_back(a, b);
  std::vector<std::size_t> all(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) all[i] = i;
  const std::string name = "hypercube-" + std::to_string(m) + "-in-" + std::to_string(D) + "d";
  if (with_oracle) {
    CHECK(check_named<D>(name, p,
                         {{"gabriel open", complete_graph(all)}, {"gabriel closed", cube}, {"rng open", cube},
                          {"rng closed", cube}}));
    return;
  }
  // Too many points for the oracle: the hand-worked graphs and the EMST's total.
  Problems pr;
  const auto pts = to_kernel<Kd<D>, D>(p);
  try {
    compare_edges("gabriel closed", PG::make_gabriel_graph(pts, P::neighborhood(PG::Neighborhood::closed)).edges, cube,
                  pr);
    compare_edges("rng open", PG::make_relative_neighborhood_graph(pts).edges, cube, pr);
    compare_edges("rng closed", PG::make_relative_neighborhood_graph(pts, P::neighborhood(PG::Neighborhood::closed)).edges,
                  cube, pr);
    const auto gg = PG::make_gabriel_graph(pts).edges;
    if (gg.size() != all.size() * (all.size() - 1) / 2)
      pr.push_back("gabriel open: " + std::to_string(gg.size()) + " edges, expected the complete graph");
    const auto mst = PG::make_euclidean_minimum_spanning_tree(pts).edges;
    if (mst.size() != p.size() - 1 || !is_subset(Edges(mst.begin(), mst.end()), cube))
      pr.push_back("emst is not a spanning tree of unit edges");
    // The tie rule: Kruskal over (length, i, j) takes, for each vertex v > 0, ...
    // all unit edges tie, so the result is the first spanning forest in (i, j) order.
    Edges first_forest;
    std::vector<std::size_t> parent(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) parent[i] = i;
    auto find = [&](std::size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (const Edge& ed : cube)
      if (find(ed.first) != find(ed.second)) {
        parent[find(ed.first)] = find(ed.second);
        first_forest.push_back(ed);
      }
    compare_edges("emst (tie rule by index pair)", Edges(mst.begin(), mst.end()), first_forest, pr);
  } catch (const std::exception& ex) {
    pr.push_back(std::string("unexpected exception: ") + ex.what());
  }
  report("named input " + name + " (" + std::to_string(p.size()) + " points)\n", pr);
}

template <std::size_t D>
void check_small_cases()
{
  CHECK(check_named<D>("empty", {}));
  Point<D> a{}, b{};
  for (std::size_t k = 0; k < D; ++k) a[k] = 0.5 * double(k), b[k] = -3.0 + double(k % 3);
  CHECK(check_named<D>("one-point", {a}));
  CHECK(check_named<D>("two-points", {a, b}, {{"gabriel open", {{0, 1}}}, {"rng closed", {{0, 1}}}, {"emst", {{0, 1}}}}));
  CHECK(check_named<D>("two-equal-points", {a, a}, {{"gabriel open", {}}, {"emst", {}}}));
  CHECK(check_named<D>("three-with-duplicate", {b, a, b}, {{"gabriel open", {{0, 1}}}, {"emst", {{0, 1}}}}));
  // Three collinear points: the middle one kills the outer pair under every policy.
  Point<D> mid;
  for (std::size_t k = 0; k < D; ++k) mid[k] = (a[k] + b[k]) / 2;
  CHECK(check_named<D>("collinear-three", {a, b, mid},
                       {{"gabriel open", {{0, 2}, {1, 2}}}, {"rng open", {{0, 2}, {1, 2}}}, {"emst", {{0, 2}, {1, 2}}}}));
}

template <std::size_t D>
void check_invalid()
{
  Problems pr;
  const double nan = std::nan("");
  Points<D> good; // the origin and four unit vectors
  for (std::size_t i = 0; i < 5; ++i) {
    Point<D> q{};
    if (i > 0) q[i - 1] = 1;
    good.push_back(q);
  }
  const auto four = to_kernel<Kd<D>, D>(good);
  auto all_graphs_invalid = [&](const std::string& what, const auto& pts) {
    expect_invalid(what + " (gabriel)", [&] { PG::make_gabriel_graph(pts); }, pr);
    expect_invalid(what + " (gabriel closed)",
                   [&] { PG::make_gabriel_graph(pts, P::neighborhood(PG::Neighborhood::closed)); }, pr);
    expect_invalid(what + " (rng)", [&] { PG::make_relative_neighborhood_graph(pts); }, pr);
    expect_invalid(what + " (beta)", [&] { PG::make_beta_skeleton(pts, 1.5); }, pr);
    expect_invalid(what + " (emst)", [&] { PG::make_euclidean_minimum_spanning_tree(pts); }, pr);
    expect_invalid(what + " (gabriel, output iterator)", [&] {
      Edges e;
      PG::gabriel_graph(pts, std::back_inserter(e));
    }, pr);
    expect_invalid(what + " (emst, output iterator)", [&] {
      Edges e;
      PG::euclidean_minimum_spanning_tree(pts, std::back_inserter(e));
    }, pr);
  };
  // Non-finite coordinates, static and dynamic dimension.
  for (double bad : {nan, inf, -inf}) {
    Points<D> p = good;
    p[2][D - 1] = bad;
    all_graphs_invalid("coordinate " + pt::format_double(bad), to_kernel<Kd<D>, D>(p));
    all_graphs_invalid("coordinate " + pt::format_double(bad) + " (Dynamic_dimension_tag)", to_kernel<Kdyn, D>(p));
  }
  // Mixed dimensions: D, D, D-1 and D, 2D.
  {
    std::vector<Kdyn::Point_d> mixed;
    std::vector<double> x(D, 0.0), y(D, 0.0), z(D - 1, 1.0), w(2 * D, 0.5);
    y[0] = 1;
    mixed.emplace_back(x.begin(), x.end());
    mixed.emplace_back(y.begin(), y.end());
    mixed.emplace_back(z.begin(), z.end());
    all_graphs_invalid("dimensions " + std::to_string(D) + ", " + std::to_string(D) + ", " + std::to_string(D - 1),
                       mixed);
    std::vector<Kdyn::Point_d> mixed2;
    mixed2.emplace_back(w.begin(), w.end());
    mixed2.emplace_back(x.begin(), x.end());
    all_graphs_invalid("dimensions " + std::to_string(2 * D) + ", " + std::to_string(D), mixed2);
  }
  // beta < 1 or not a number.
  for (double beta : {0.999, 0.0, -1.0, nan})
    expect_invalid("beta " + pt::format_double(beta), [&] { PG::make_beta_skeleton(four, beta); }, pr);
  // Duplicates rejected.
  Points<D> dup = good;
  dup.push_back(good[1]);
  const auto dpts = to_kernel<Kd<D>, D>(dup);
  const auto reject = P::duplicates(PG::Duplicates_policy::reject);
  expect_invalid("reject (gabriel)", [&] { PG::make_gabriel_graph(dpts, reject); }, pr);
  expect_invalid("reject (rng)", [&] { PG::make_relative_neighborhood_graph(dpts, reject); }, pr);
  expect_invalid("reject (beta)", [&] { PG::make_beta_skeleton(dpts, 3.0, reject); }, pr);
  expect_invalid("reject (emst)", [&] { PG::make_euclidean_minimum_spanning_tree(dpts, reject); }, pr);
  // The valid inputs still work.
  try {
    CHECK(PG::make_gabriel_graph(four).edges.size() == 10);
    CHECK(PG::make_euclidean_minimum_spanning_tree(dpts).duplicate_groups == Groups{{1, 5}});
  } catch (const std::exception& ex) {
    pr.push_back(std::string("valid input threw: ") + ex.what());
  }
  report(std::to_string(D) + "D invalid input:\n", pr);
}

// Exact rational coordinates (thirds) with Epeck_d: the corner simplex scaled by 1/3
// and moved by 1/7 has the same graphs as the unit one.
template <std::size_t D>
void check_exact_named()
{
  Rational_points<D> p(D + 1);
  for (auto& q : p)
    for (auto& x : q) x = Q(1, 7);
  for (std::size_t i = 0; i < D; ++i) {
    p[i + 1][i] = Q(1, 3) + Q(1, 7);
    p[i + 1][i].canonicalize();
  }
  const O::Oracle o(O::from_rationals<D>(p));
  Edges star;
  for (std::size_t i = 1; i <= D; ++i) star.emplace_back(0, i);
  Problems pr;
  try {
    const auto pts = to_exact_kernel<Ked<D>, D>(p);
    compare_edges("oracle rng open", o.rng(false), star, pr);
    compare_edges("gabriel closed", PG::make_gabriel_graph(pts, P::neighborhood(PG::Neighborhood::closed)).edges, star,
                  pr);
    const auto gg = PG::make_gabriel_graph(pts).edges;
    if (gg.size() != (D + 1) * D / 2) pr.push_back("gabriel open is not complete");
    compare_edges("rng open", PG::make_relative_neighborhood_graph(pts).edges, star, pr);
    compare_edges("rng closed", PG::make_relative_neighborhood_graph(pts, P::neighborhood(PG::Neighborhood::closed)).edges,
                  star, pr);
    compare_edges("beta=3 (FT) open", PG::make_beta_skeleton(pts, typename Ked<D>::FT(3)).edges, star, pr);
    compare_edges("emst", PG::make_euclidean_minimum_spanning_tree(pts).edges, star, pr);
    // The same input with Epick_d rounds 1/3 + 1/7: not checked against the hand result.
  } catch (const std::exception& ex) {
    pr.push_back(std::string("unexpected exception: ") + ex.what());
  }
  report(std::to_string(D) + "D corner simplex with coordinates 1/7 and 1/3 + 1/7 (Epeck_d):\n", pr);
}

template <std::size_t D>
void run_named()
{
  check_small_cases<D>();
  check_corner_simplex<D>(0);
  check_corner_simplex<D>(300);
  check_corner_simplex<D>(-300);
  check_hypercube<D>(4, true);
  if (D >= 8) check_hypercube<D>(8, false);
  check_exact_named<D>();
  check_invalid<D>();
}

} // namespace

// ===========================================================================
// Test cases
// ===========================================================================

TEST_CASE("4D: lune graphs and EMST equal the oracle", "[4d][sweep]") { CHECK(sweep<4>(pt::inputs(2000)).failures == 0); }
TEST_CASE("8D: lune graphs and EMST equal the oracle", "[8d][sweep]") { CHECK(sweep<8>(pt::inputs(2000)).failures == 0); }
TEST_CASE("16D: lune graphs and EMST equal the oracle", "[16d][sweep]")
{
  CHECK(sweep<16>(pt::inputs(2000)).failures == 0);
}

TEST_CASE("4D: exact rational input with Epeck_d", "[4d][exact]") { CHECK(rational_sweep<4>(pt::inputs(200)).failures == 0); }
TEST_CASE("8D: exact rational input with Epeck_d", "[8d][exact]") { CHECK(rational_sweep<8>(pt::inputs(200)).failures == 0); }
TEST_CASE("16D: exact rational input with Epeck_d", "[16d][exact]")
{
  CHECK(rational_sweep<16>(pt::inputs(200)).failures == 0);
}

TEST_CASE("4D: inclusion chain and beta monotonicity on larger inputs", "[4d][large]")
{
  CHECK(large_sweep<4>(pt::inputs(9)).failures == 0);
}
TEST_CASE("8D: inclusion chain and beta monotonicity on larger inputs", "[8d][large]")
{
  CHECK(large_sweep<8>(pt::inputs(9)).failures == 0);
}
TEST_CASE("16D: inclusion chain and beta monotonicity on larger inputs", "[16d][large]")
{
  CHECK(large_sweep<16>(pt::inputs(9)).failures == 0);
}

// Gabriel graphs of inputs large enough for every code path of the construction (the blocks of
// the float filter, the visit by distance above 8 dimensions, the edges known from the other end,
// several parallel ranges above 1024 sites), against a brute force on integer coordinates, where
// (v - p).(v - r) is exact in 32-bit integers (|coordinate| < 2^10, at most 16 dimensions). Both
// policies come from one pass: the smallest (v - p).(v - r) over v is >= 0 for an open edge and
// > 0 for a closed one. Coordinates up to 1023 are in general position in practice; those in
// [0, 3] (in [0, 7] in 4D) make many co-spherical sets, decided by the exact predicate.
template <std::size_t D>
std::array<Edges, 2> brute_force_gabriel(const std::vector<std::array<std::int32_t, D>>& x)
{
  std::array<Edges, 2> out;
  const std::size_t n = x.size();
  for (std::size_t p = 0; p < n; ++p)
    for (std::size_t r = p + 1; r < n; ++r) {
      std::int32_t least = std::numeric_limits<std::int32_t>::max();
      for (std::size_t v = 0; v < n && least >= 0; ++v) {
        if (v == p || v == r) continue;
        std::int32_t dot = 0;
        for (std::size_t k = 0; k < D; ++k) dot += (x[v][k] - x[p][k]) * (x[v][k] - x[r][k]);
        least = std::min(least, dot);
      }
      if (least >= 0) out[0].emplace_back(p, r);
      if (least > 0) out[1].emplace_back(p, r);
    }
  return out;
}

template <std::size_t D>
void check_gabriel_against_brute_force(std::size_t n, std::int32_t coordinate_bound, Engine& e)
{
  std::set<std::array<std::int32_t, D>> seen;
  std::vector<std::array<std::int32_t, D>> x;
  std::uniform_int_distribution<std::int32_t> c(0, coordinate_bound);
  while (x.size() < n) {
    std::array<std::int32_t, D> a;
    for (auto& v : a) v = c(e);
    if (seen.insert(a).second) x.push_back(a);
  }
  std::vector<typename Kd<D>::Point_d> pts;
  for (const auto& a : x) pts.emplace_back(a.begin(), a.end());
  const std::array<Edges, 2> expected = brute_force_gabriel<D>(x);
  Problems pr;
  for (int closed = 0; closed < 2; ++closed) {
    const auto np = P::neighborhood(policy(closed == 1));
    const std::string what = std::to_string(n) + " points in [0, " + std::to_string(coordinate_bound) + "]^" +
                             std::to_string(D) + (closed ? ", closed" : ", open");
    compare_edges("gabriel of " + what, PG::make_gabriel_graph<CGAL::Sequential_tag>(pts, np).edges, expected[closed], pr);
#ifdef CGAL_LINKED_WITH_TBB
    compare_edges("Parallel_tag gabriel of " + what, PG::make_gabriel_graph<CGAL::Parallel_tag>(pts, np).edges,
                  expected[closed], pr);
#endif
  }
  const std::string first_problem = pr.empty() ? std::string() : pr.front().substr(0, 2000);
  INFO(first_problem);
  CHECK(pr.empty());
  CHECK(expected[0].size() > n); // not a degenerate test: many edges
}

TEST_CASE("4D: Gabriel graph of 2500 integer points equals a brute force", "[4d][brute]")
{
  Engine e(4041);
  check_gabriel_against_brute_force<4>(2500, 1023, e);
  check_gabriel_against_brute_force<4>(2000, 7, e);
}
TEST_CASE("8D: Gabriel graph of 1300 integer points equals a brute force", "[8d][brute]")
{
  Engine e(8081);
  check_gabriel_against_brute_force<8>(1300, 1023, e);
  check_gabriel_against_brute_force<8>(1300, 3, e);
}
TEST_CASE("16D: Gabriel graph of 1100 integer points equals a brute force", "[16d][brute]")
{
  Engine e(16161);
  check_gabriel_against_brute_force<16>(1100, 1023, e);
  check_gabriel_against_brute_force<16>(1100, 3, e);
}

TEST_CASE("4D: hand-worked cases and invalid input", "[4d][named]") { run_named<4>(); }
TEST_CASE("8D: hand-worked cases and invalid input", "[8d][named]") { run_named<8>(); }
TEST_CASE("16D: hand-worked cases and invalid input", "[16d][named]") { run_named<16>(); }

// The oracle of this file against exact_oracle.h on inputs of every family (the sweep
// cross-checks a share as well).
template <std::size_t D>
void oracle_selftest(std::size_t count)
{
  const std::vector<Graph> graphs = exact_graphs();
  std::size_t checked = 0;
  for (std::size_t i = 0; i < count; ++i) {
    auto in = generate<D>(pt::seed() + 17, i);
    if (in.points.size() > 12) in.points.resize(12);
    Problems pr;
    const O::Oracle o(O::from_doubles<D>(in.points));
    std::vector<Edges> expected;
    for (const Graph& g : graphs) expected.push_back(oracle_graph(o, g));
    cross_check_oracles<D>(in.points, o, graphs, expected, pr);
    if (!o.is_spanning_tree(expected.back())) pr.push_back("oracle EMST is not a spanning tree");
    ++checked;
    if (!report(pt::describe(pt::seed() + 17, i, in), pr)) break;
  }
  std::cout << D << "D oracle self-test: " << checked << " inputs against exact_oracle.h" << std::endl;
}

TEST_CASE("4D: the oracle against exact_oracle.h", "[4d][oracle]") { oracle_selftest<4>(pt::inputs(60)); }
TEST_CASE("8D: the oracle against exact_oracle.h", "[8d][oracle]") { oracle_selftest<8>(pt::inputs(40)); }
TEST_CASE("16D: the oracle against exact_oracle.h", "[16d][oracle]") { oracle_selftest<16>(pt::inputs(25)); }

// ===========================================================================
// The Delaunay graph and the triangulation edges of Point_d (d <= 6)
// ===========================================================================
//
// Against the exact LP oracle of test/oracle/delaunay_oracle_dd.h (phase-1 simplex in GMP
// rationals), edge for edge, on the generated families above cut to a dozen points (the
// oracle solves one LP per pair): uniform, integer lattices, hypercube vertices, integer
// points of one hypersphere, co-spherical points of a 2- or 3-flat, points of 1-, 2-, 3- and
// D/2-dimensional affine subspaces, duplicated rows, 1-ulp perturbations, 2^+-300 scales.
// On every input also: triangulation edges <= Delaunay graph, GG(open) <= Delaunay graph,
// GG(closed) <= triangulation edges (manual, section "Subgraphs of Every Triangulation"), the
// duplicate groups, and on shares of the inputs Dynamic_dimension_tag, Epeck_d, Parallel_tag
// and the output-iterator forms. Exact rational input (points of a hypersphere, thirds,
// rational subspaces) goes through Epeck_d. Tags: [4d], [5d], [6d] with [delaunay].

namespace {

namespace DO = pg_delaunay_oracle;

struct Delaunay_tally {
  std::size_t inputs = 0, failures = 0, edges = 0, max_points = 0, with_duplicates = 0;
  std::size_t beyond_triangulation = 0; // inputs whose Delaunay graph has more edges than the triangulation
  std::size_t dynamic = 0, epeck = 0, parallel = 0, forms = 0, fm_checked = 0;
};

// The Delaunay graph and the triangulation edges of one kernel and tag against the
// expected graph; returns them in `dg`, `dt`.
template <class Tag, class Pts>
void check_delaunay_kernel(const std::string& label, const Pts& pts, std::size_t n, const Edges& expected,
                           const Groups& groups, Problems& pr, Edges& dg, Edges& dt)
{
  try {
    const PG::Edge_list g = PG::make_delaunay_graph<Tag>(pts);
    const PG::Edge_list t = PG::make_delaunay_triangulation_edges<Tag>(pts);
    check_well_formed(label + "delaunay", g, n, pr);
    check_well_formed(label + "delaunay triangulation", t, n, pr);
    if (g.duplicate_groups != groups) pr.push_back(label + "delaunay: duplicate_groups differ");
    if (t.duplicate_groups != groups) pr.push_back(label + "delaunay triangulation: duplicate_groups differ");
    dg = Edges(g.edges.begin(), g.edges.end());
    dt = Edges(t.edges.begin(), t.edges.end());
    compare_edges(label + "delaunay", dg, expected, pr);
    require_subset(label + "triangulation edges <= delaunay graph", dt, dg, pr);
  } catch (const std::exception& ex) {
    pr.push_back(label + "delaunay: unexpected exception: " + ex.what());
  }
}

// The inclusions with the Gabriel graphs (the library's, checked against their oracle by
// the lune sweeps): GG(open) <= DG and GG(closed) <= the triangulation edges.
template <class Pts>
void check_gabriel_inclusions(const Pts& pts, const Edges& dg, const Edges& dt, Problems& pr)
{
  try {
    const auto open = PG::make_gabriel_graph(pts).edges;
    const auto closed = PG::make_gabriel_graph(pts, P::neighborhood(PG::Neighborhood::closed)).edges;
    require_subset("gabriel open <= delaunay graph", Edges(open.begin(), open.end()), dg, pr);
    require_subset("gabriel closed <= triangulation edges", Edges(closed.begin(), closed.end()), dt, pr);
  } catch (const std::exception& ex) {
    pr.push_back(std::string("gabriel inclusions: unexpected exception: ") + ex.what());
  }
}

// The output-iterator forms, duplicate_groups_output, a point map, geom_traits and the
// reject policy agree with make_delaunay_graph().
template <std::size_t D>
void check_delaunay_forms(const std::vector<typename Kd<D>::Point_d>& pts, const Edges& dg, const Edges& dt,
                          const Groups& groups, Problems& pr)
{
  try {
    Edges out, tri;
    Groups g;
    PG::delaunay_graph(pts, std::back_inserter(out), P::duplicate_groups_output(std::back_inserter(g)));
    PG::delaunay_triangulation_edges(pts, std::back_inserter(tri));
    compare_edges("delaunay (output iterator)", out, dg, pr);
    compare_edges("delaunay triangulation (output iterator)", tri, dt, pr);
    if (g != groups) pr.push_back("delaunay: duplicate_groups_output differs");
    std::vector<std::pair<typename Kd<D>::Point_d, int>> tagged;
    for (std::size_t i = 0; i < pts.size(); ++i) tagged.emplace_back(pts[i], int(i));
    const CGAL::First_of_pair_property_map<std::pair<typename Kd<D>::Point_d, int>> map;
    const auto via_map = PG::make_delaunay_graph(tagged, P::point_map(map)).edges;
    compare_edges("delaunay (point_map)", Edges(via_map.begin(), via_map.end()), dg, pr);
    const auto via_traits = PG::make_delaunay_graph(pts, P::geom_traits(Kd<D>())).edges;
    compare_edges("delaunay (geom_traits)", Edges(via_traits.begin(), via_traits.end()), dg, pr);
  } catch (const std::exception& ex) {
    pr.push_back(std::string("delaunay (other forms): unexpected exception: ") + ex.what());
  }
  bool threw = false;
  try {
    const auto r = PG::make_delaunay_graph(pts, P::duplicates(PG::Duplicates_policy::reject)).edges;
    compare_edges("delaunay with Duplicates_policy::reject", Edges(r.begin(), r.end()), dg, pr);
  } catch (const PG::Invalid_input&) {
    threw = true;
  } catch (const std::exception& ex) {
    pr.push_back(std::string("delaunay reject: exception other than Invalid_input: ") + ex.what());
  }
  if (threw != !groups.empty()) pr.push_back(threw ? "delaunay reject threw without duplicates" : "delaunay reject did not throw");
}

template <std::size_t D>
constexpr std::size_t delaunay_max_points()
{
  return D == 4 ? 12 : 10;
}

template <std::size_t D>
Delaunay_tally delaunay_sweep(std::size_t count)
{
  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t s = pt::seed();
  Delaunay_tally t;
  for (std::size_t i = pt::first_input(); i < pt::first_input() + count; ++i) {
    auto in = generate<D>(s + 0xde1, i);
    if (in.points.size() > delaunay_max_points<D>()) in.points.resize(delaunay_max_points<D>());
    Problems pr;
    try {
      const Edges expected = DO::delaunay_graph(in.points);
      const Groups groups = pg_oracle::duplicate_groups(in.points);
      ++t.inputs;
      t.edges += expected.size();
      t.max_points = std::max(t.max_points, in.points.size());
      t.with_duplicates += !groups.empty();
      const auto pts = to_kernel<Kd<D>, D>(in.points);
      Edges dg, dt, other_dg, other_dt;
      check_delaunay_kernel<CGAL::Sequential_tag>("", pts, in.points.size(), expected, groups, pr, dg, dt);
      t.beyond_triangulation += dg.size() > dt.size();
      check_gabriel_inclusions(pts, dg, dt, pr);
      if (i % 4 == 1) {
        ++t.dynamic;
        check_delaunay_kernel<CGAL::Sequential_tag>("Dynamic_dimension_tag: ", to_kernel<Kdyn, D>(in.points),
                                                    in.points.size(), expected, groups, pr, other_dg, other_dt);
      }
      if (i % 8 == 3) {
        ++t.epeck;
        check_delaunay_kernel<CGAL::Sequential_tag>("Epeck_d: ", to_exact_kernel<Ked<D>, D>(in.points),
                                                    in.points.size(), expected, groups, pr, other_dg, other_dt);
      }
#ifdef CGAL_LINKED_WITH_TBB
      if (i % 5 == 0) {
        ++t.parallel;
        check_delaunay_kernel<CGAL::Parallel_tag>("Parallel_tag: ", pts, in.points.size(), expected, groups, pr,
                                                  other_dg, other_dt);
        compare_edges("Parallel_tag vs Sequential_tag: delaunay triangulation", other_dt, dt, pr);
      }
#endif
      if (i % 6 == 2) {
        ++t.forms;
        check_delaunay_forms<D>(pts, dg, dt, groups, pr);
      }
      // exact_oracle.h decides the same question by Fourier-Motzkin elimination (doubly
      // exponential in D: 4D and 5D, few points).
      if (D <= 5 && i % 3 == 0 && in.points.size() <= (D == 4 ? 9 : 7)) {
        ++t.fm_checked;
        compare_edges("oracles disagree (delaunay_oracle_dd.h vs exact_oracle.h)", expected,
                      pg_oracle::delaunay_graph(in.points), pr);
      }
    } catch (const std::exception& ex) {
      pr.push_back(std::string("unexpected exception: ") + ex.what());
    }
    if (!report(pt::describe(s + 0xde1, i, in), pr) && ++t.failures >= 10) {
      FAIL_CHECK("stopping after 10 failing inputs");
      break;
    }
  }
  std::cout << D << "D Delaunay sweep: " << t.inputs << " inputs (up to " << t.max_points << " points, "
            << t.with_duplicates << " with duplicates, " << t.beyond_triangulation
            << " whose Delaunay graph has more edges than the triangulation), " << t.edges << " oracle edges; "
            << t.dynamic << " also with Dynamic_dimension_tag, " << t.epeck << " with Epeck_d, " << t.parallel
            << " with Parallel_tag, " << t.forms << " through the other call forms, " << t.fm_checked
            << " oracle answers also by Fourier-Motzkin; " << seconds_since(start) << std::endl;
  return t;
}

// Exact rational input with Epeck_d (points of a hypersphere, thirds, rational subspaces,
// duplicates), against the oracle.
template <std::size_t D>
Delaunay_tally delaunay_rational_sweep(std::size_t count)
{
  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t s = pt::seed();
  Delaunay_tally t;
  for (std::size_t i = pt::first_input(); i < pt::first_input() + count; ++i) {
    auto in = generate_rational<D>(s + 0xde1, i);
    if (in.points.size() > delaunay_max_points<D>()) in.points.resize(delaunay_max_points<D>());
    Problems pr;
    try {
      const Edges expected = DO::delaunay_graph(in.points);
      const Groups groups = pg_oracle::duplicate_groups(in.points);
      ++t.inputs;
      t.edges += expected.size();
      t.max_points = std::max(t.max_points, in.points.size());
      t.with_duplicates += !groups.empty();
      Edges dg, dt;
      check_delaunay_kernel<CGAL::Sequential_tag>("", to_exact_kernel<Ked<D>, D>(in.points), in.points.size(),
                                                  expected, groups, pr, dg, dt);
      t.beyond_triangulation += dg.size() > dt.size();
      if (i % 4 == 1) {
        ++t.dynamic;
        check_delaunay_kernel<CGAL::Sequential_tag>("Epeck_d<Dynamic_dimension_tag>: ",
                                                    to_exact_kernel<Kedyn, D>(in.points), in.points.size(), expected,
                                                    groups, pr, dg, dt);
      }
    } catch (const std::exception& ex) {
      pr.push_back(std::string("unexpected exception: ") + ex.what());
    }
    if (!report(describe_rational<D>(s + 0xde1, i, in), pr) && ++t.failures >= 10) {
      FAIL_CHECK("stopping after 10 failing inputs");
      break;
    }
  }
  std::cout << D << "D Delaunay exact sweep (Epeck_d): " << t.inputs << " inputs (up to " << t.max_points
            << " points, " << t.with_duplicates << " with duplicates, " << t.beyond_triangulation
            << " whose Delaunay graph has more edges than the triangulation), " << t.edges << " oracle edges, "
            << t.dynamic << " also with Epeck_d<Dynamic_dimension_tag>; " << seconds_since(start) << std::endl;
  return t;
}

// Larger inputs, beyond the oracle: the inclusions, Parallel_tag == Sequential_tag, and the
// Delaunay graph of points in general position (uniform doubles) equal to the triangulation.
template <std::size_t D>
void delaunay_large(std::size_t count)
{
  const auto start = std::chrono::steady_clock::now();
  std::size_t edges = 0, points = 0;
  for (std::size_t i = 0; i < count; ++i) {
    std::seed_seq seq{std::uint32_t(pt::seed()), std::uint32_t(i), std::uint32_t(0xde1a), std::uint32_t(D)};
    Engine e(seq);
    const std::size_t n = D == 4 ? 400 : (D == 5 ? 200 : 120);
    Points<D> p;
    std::string family;
    switch (i % 3) {
    case 0: family = "uniform"; p = pg_gen::uniform_doubles<D>(e, n); break;
    case 1: family = "lattice {0..3}^D"; p = random_lattice<D>(e, n, 0, 3); break;
    default: family = "affine subspace"; p = affine_subspace<D>(e, n, true); break;
    }
    Problems pr;
    try {
      const auto pts = to_kernel<Kd<D>, D>(p);
      const auto dg = PG::make_delaunay_graph(pts);
      const auto dt = PG::make_delaunay_triangulation_edges(pts);
      const Edges g(dg.edges.begin(), dg.edges.end()), t(dt.edges.begin(), dt.edges.end());
      edges += g.size();
      points += p.size();
      require_subset("triangulation edges <= delaunay graph", t, g, pr);
      check_gabriel_inclusions(pts, g, t, pr);
      if (i % 3 == 0) compare_edges("general position: delaunay graph == triangulation edges", g, t, pr);
#ifdef CGAL_LINKED_WITH_TBB
      const auto parallel = PG::make_delaunay_graph<CGAL::Parallel_tag>(pts).edges;
      compare_edges("Parallel_tag vs Sequential_tag (delaunay)", Edges(parallel.begin(), parallel.end()), g, pr);
#endif
    } catch (const std::exception& ex) {
      pr.push_back(std::string("unexpected exception: ") + ex.what());
    }
    report(std::to_string(D) + "D larger Delaunay input " + std::to_string(i) + " (" + family + ", " +
               std::to_string(p.size()) + " points, seed " + std::to_string(pt::seed()) + ")\n",
           pr);
  }
  std::cout << D << "D Delaunay on larger inputs: " << count << " inputs, " << points << " points, " << edges
            << " edges; " << seconds_since(start) << std::endl;
}

template <std::size_t D>
Edges delaunay_of(const Points<D>& p)
{
  const auto l = PG::make_delaunay_graph(to_kernel<Kd<D>, D>(p));
  return Edges(l.edges.begin(), l.edges.end());
}

// Hand-worked inputs: with few points, co-spherical vertex sets, a line, and the dimension
// limit.
template <std::size_t D>
void delaunay_named()
{
  Problems pr;
  try {
    compare_edges("no point", delaunay_of<D>({}), {}, pr);
    Point<D> a{}, b{};
    b[D - 1] = 2;
    compare_edges("one point", delaunay_of<D>({a}), {}, pr);
    compare_edges("two points", delaunay_of<D>({a, b}), {{0, 1}}, pr);
    compare_edges("two equal points", delaunay_of<D>({b, b}), {}, pr);
    const auto dup = PG::make_delaunay_graph(to_kernel<Kd<D>, D>({b, a, b, a, b}));
    compare_edges("duplicates", Edges(dup.edges.begin(), dup.edges.end()), {{0, 1}}, pr);
    if (dup.duplicate_groups != Groups{{0, 2, 4}, {1, 3}}) pr.push_back("duplicates: wrong groups");
    // A line, out of order: the consecutive pairs.
    Points<D> line;
    for (double x : {3.0, 0.0, 4.0, 1.0, 2.0}) {
      Point<D> q;
      for (std::size_t k = 0; k < D; ++k) q[k] = x * double(k + 1) - 1;
      line.push_back(q);
    }
    compare_edges("collinear", delaunay_of<D>(line), {{0, 2}, {0, 4}, {1, 3}, {3, 4}}, pr);
    // Every vertex of the hypercube {0,1}^D lies on one empty sphere: the complete graph.
    Points<D> cube;
    for (std::size_t v = 0; v < (std::size_t(1) << D); ++v) {
      Point<D> q;
      for (std::size_t k = 0; k < D; ++k) q[k] = double((v >> k) & 1);
      cube.push_back(q);
    }
    const Edges cube_dg = delaunay_of<D>(cube);
    if (cube_dg.size() != cube.size() * (cube.size() - 1) / 2)
      pr.push_back("hypercube: " + std::to_string(cube_dg.size()) + " edges, expected the complete graph");
    // The cross-polytope +-e_i with its centre: complete but for the D antipodal pairs,
    // whose segment holds the centre.
    Points<D> cross;
    for (std::size_t k = 0; k < D; ++k)
      for (double sgn : {1.0, -1.0}) {
        Point<D> q{};
        q[k] = sgn;
        cross.push_back(q);
      }
    Edges cross_complete;
    for (std::size_t x = 0; x < cross.size(); ++x)
      for (std::size_t y = x + 1; y < cross.size(); ++y) cross_complete.emplace_back(x, y);
    compare_edges("cross-polytope", delaunay_of<D>(cross), cross_complete, pr);
    cross.push_back(Point<D>{});
    Edges with_centre;
    for (std::size_t x = 0; x < cross.size(); ++x)
      for (std::size_t y = x + 1; y < cross.size(); ++y)
        if (!(y < 2 * D && y == x + 1 && x % 2 == 0)) with_centre.emplace_back(x, y);
    compare_edges("cross-polytope and centre", delaunay_of<D>(cross), with_centre, pr);
    // A square of a 2-flat of R^D: both diagonals (the triangulation has one).
    Points<D> square(4, Point<D>{});
    square[1][0] = square[3][0] = 1;
    square[2][D - 1] = square[3][D - 1] = 1;
    compare_edges("square in a 2-flat", delaunay_of<D>(square), {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}, pr);
    const auto square_dt = PG::make_delaunay_triangulation_edges(to_kernel<Kd<D>, D>(square)).edges;
    if (square_dt.size() != 5) pr.push_back("square in a 2-flat: the triangulation has " + std::to_string(square_dt.size()) + " edges, expected 5");
  } catch (const std::exception& ex) {
    pr.push_back(std::string("unexpected exception: ") + ex.what());
  }
  // Invalid input: a coordinate that is not finite, duplicates with the reject policy.
  Points<D> bad(3, Point<D>{});
  bad[1][0] = 1;
  bad[2][D - 1] = std::nan("");
  expect_invalid("NaN coordinate", [&] { PG::make_delaunay_graph(to_kernel<Kd<D>, D>(bad)); }, pr);
  expect_invalid("NaN coordinate (triangulation)", [&] { PG::make_delaunay_triangulation_edges(to_kernel<Kdyn, D>(bad)); }, pr);
  Points<D> twice(2, Point<D>{});
  expect_invalid("reject", [&] {
    PG::make_delaunay_graph(to_kernel<Kd<D>, D>(twice), P::duplicates(PG::Duplicates_policy::reject));
  }, pr);
  report(std::to_string(D) + "D Delaunay named inputs:\n", pr);
}

// Beyond 6 dimensions: Invalid_input with a clear message, static and dynamic dimension.
void delaunay_dimension_limit()
{
  Problems pr;
  auto expect_limit = [&](const std::string& what, auto f) {
    try {
      f();
      pr.push_back(what + ": no exception, expected Invalid_input");
    } catch (const PG::Invalid_input& ex) {
      if (std::string(ex.what()).find("at most 6 dimensions") == std::string::npos)
        pr.push_back(what + ": unclear message: " + ex.what());
    } catch (const std::exception& ex) {
      pr.push_back(what + ": exception other than Invalid_input: " + ex.what());
    }
  };
  Engine e(7);
  const Points<7> p7 = pg_gen::uniform_doubles<7>(e, 20);
  const Points<8> p8 = pg_gen::uniform_doubles<8>(e, 12);
  expect_limit("7D, Dimension_tag<7>", [&] { PG::make_delaunay_graph(to_kernel<Kd<7>, 7>(p7)); });
  expect_limit("7D triangulation edges", [&] { PG::make_delaunay_triangulation_edges(to_kernel<Kd<7>, 7>(p7)); });
  expect_limit("7D, Dynamic_dimension_tag", [&] { PG::make_delaunay_graph(to_kernel<Kdyn, 7>(p7)); });
  expect_limit("7D, Epeck_d", [&] { PG::make_delaunay_graph(to_exact_kernel<Ked<7>, 7>(p7)); });
  expect_limit("7D, output iterator", [&] {
    Edges e;
    PG::delaunay_graph(to_kernel<Kdyn, 7>(p7), std::back_inserter(e));
  });
  expect_limit("8D", [&] { PG::make_delaunay_graph(to_kernel<Kd<8>, 8>(p8)); });
  expect_limit("8D triangulation edges, Dynamic_dimension_tag",
               [&] { PG::make_delaunay_triangulation_edges(to_kernel<Kdyn, 8>(p8)); });
  report("Delaunay graph beyond 6 dimensions:\n", pr);
}

} // namespace

TEST_CASE("4D: Delaunay graph equals the exact LP oracle", "[4d][delaunay]")
{
  CHECK(delaunay_sweep<4>(pt::inputs(400)).failures == 0);
  CHECK(delaunay_rational_sweep<4>(pt::inputs(60)).failures == 0);
}
TEST_CASE("5D: Delaunay graph equals the exact LP oracle", "[5d][delaunay]")
{
  CHECK(delaunay_sweep<5>(pt::inputs(200)).failures == 0);
  CHECK(delaunay_rational_sweep<5>(pt::inputs(40)).failures == 0);
}
TEST_CASE("6D: Delaunay graph equals the exact LP oracle", "[6d][delaunay]")
{
  CHECK(delaunay_sweep<6>(pt::inputs(150)).failures == 0);
  CHECK(delaunay_rational_sweep<6>(pt::inputs(30)).failures == 0);
}
TEST_CASE("4D: Delaunay graph on larger inputs, named inputs, dimension limit", "[4d][delaunay]")
{
  delaunay_large<4>(6);
  delaunay_named<4>();
  delaunay_dimension_limit();
}
TEST_CASE("5D: Delaunay graph on larger inputs and named inputs", "[5d][delaunay]")
{
  delaunay_large<5>(3);
  delaunay_named<5>();
}
TEST_CASE("6D: Delaunay graph on larger inputs and named inputs", "[6d][delaunay]")
{
  delaunay_large<6>(3);
  delaunay_named<6>();
}

int main(int argc, char* argv[]) { return pt::run_catch(argc, argv); }
