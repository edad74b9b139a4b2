// Exact brute-force reference implementations of the proximity graphs.
//
// Every function here is written from the definitions (manual, sections "Definitions",
// "Neighbourhood Policies" and "Duplicate Points") and nothing else: no triangulation,
// no candidate filtering, no shared code with the library or with CGAL. All arithmetic
// is done with GMP rationals (mpq_class), and every double input is converted exactly
// (mpq_set_d is exact), so the answers are the true answers for the given coordinates.
// The algorithms are deliberately naive (O(n^2) pairs, O(n) witnesses each); inputs are
// expected to be small.
//
// Conventions shared by all graph functions:
//  * exactly equal points are one site, represented by the lowest input index; only
//    representatives appear in edges (see duplicate_groups());
//  * an edge is a pair (i, j) of input indices with i < j; results are sorted.

#ifndef PG_ORACLE_EXACT_ORACLE_H
#define PG_ORACLE_EXACT_ORACLE_H

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <numeric>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

namespace pg_oracle {

using Q = mpq_class;
using Edge = std::pair<std::size_t, std::size_t>;
using Edges = std::vector<Edge>;

template <std::size_t D>
using Rational_point = std::array<Q, D>;

template <std::size_t D>
using Rational_points = std::vector<Rational_point<D>>;

// ---------------------------------------------------------------------------
// Input conversion and small vector helpers
// ---------------------------------------------------------------------------

template <std::size_t D>
Rational_points<D> to_rational(const std::vector<std::array<double, D>>& points)
{
  Rational_points<D> result(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t k = 0; k < D; ++k) {
      if (!std::isfinite(points[i][k]))
        throw std::invalid_argument("pg_oracle: non-finite coordinate");
      result[i][k] = Q(points[i][k]); // exact: every finite double is a rational
    }
  return result;
}

// Already rational: copied in canonical form, which GMP's arithmetic requires (a
// fraction built as mpq_class(n, d) is not canonicalized by the constructor).
template <std::size_t D>
Rational_points<D> to_rational(const Rational_points<D>& points)
{
  Rational_points<D> result = points;
  for (auto& p : result)
    for (auto& x : p) x.canonicalize();
  return result;
}

template <std::size_t D>
Q dot(const Rational_point<D>& a, const Rational_point<D>& b)
{
  Q s = 0;
  for (std::size_t k = 0; k < D; ++k) s += a[k] * b[k];
  return s;
}

template <std::size_t D>
Rational_point<D> minus(const Rational_point<D>& a, const Rational_point<D>& b)
{
  Rational_point<D> r;
  for (std::size_t k = 0; k < D; ++k) r[k] = a[k] - b[k];
  return r;
}

template <std::size_t D>
Q squared_distance(const Rational_point<D>& a, const Rational_point<D>& b)
{
  const Rational_point<D> d = minus(a, b);
  return dot(d, d);
}

// s*a + t*b
template <std::size_t D>
Rational_point<D> combine(const Q& s, const Rational_point<D>& a, const Q& t,
                          const Rational_point<D>& b)
{
  Rational_point<D> r;
  for (std::size_t k = 0; k < D; ++k) r[k] = s * a[k] + t * b[k];
  return r;
}

// ---------------------------------------------------------------------------
// Duplicates
// ---------------------------------------------------------------------------

struct Sites {
  // Representatives (lowest index of each group of equal points), ascending.
  std::vector<std::size_t> representatives;
  // Groups of size >= 2, each ascending; groups ordered by their first index.
  std::vector<std::vector<std::size_t>> duplicate_groups;
};

// Quadratic scan: point i is a representative iff no earlier point equals it.
template <std::size_t D>
Sites merge_duplicates(const Rational_points<D>& pts)
{
  Sites s;
  std::vector<bool> taken(pts.size(), false);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (taken[i]) continue;
    s.representatives.push_back(i);
    std::vector<std::size_t> group{i};
    for (std::size_t j = i + 1; j < pts.size(); ++j)
      if (!taken[j] && pts[j] == pts[i]) {
        taken[j] = true;
        group.push_back(j);
      }
    if (group.size() >= 2) s.duplicate_groups.push_back(group);
  }
  return s;
}

template <class Points>
auto duplicate_groups(const Points& points)
{
  return merge_duplicates(to_rational(points)).duplicate_groups;
}

// ---------------------------------------------------------------------------
// Lune and ball graphs: an edge pq survives unless some other site v "kills" it.
// ---------------------------------------------------------------------------

namespace detail {

// Runs over all pairs of representatives p < q and keeps pq when no third site
// satisfies kills(p, q, v).
template <std::size_t D, class Kill>
Edges filter_all_pairs(const Rational_points<D>& pts, Kill kills)
{
  const Sites s = merge_duplicates(pts);
  const auto& r = s.representatives;
  Edges out;
  for (std::size_t a = 0; a < r.size(); ++a)
    for (std::size_t b = a + 1; b < r.size(); ++b) {
      bool alive = true;
      for (std::size_t c = 0; c < r.size() && alive; ++c) {
        if (c == a || c == b) continue;
        if (kills(pts[r[a]], pts[r[b]], pts[r[c]])) alive = false;
      }
      if (alive) out.emplace_back(r[a], r[b]);
    }
  std::sort(out.begin(), out.end());
  return out;
}

// Membership of v in the ball with centre c and squared radius r2.
// closed == false: open ball (strict), closed == true: closed ball.
template <std::size_t D>
bool in_ball(const Rational_point<D>& v, const Rational_point<D>& c, const Q& r2, bool closed)
{
  const Q d2 = squared_distance(v, c);
  return closed ? (d2 <= r2) : (d2 < r2);
}

} // namespace detail

// Gabriel graph: pq is killed by v lying in the ball with diameter pq
// (centre (p+q)/2, squared radius D(p,q)/4); open ball by default, closed ball
// when closed == true.
template <class Points>
Edges gabriel(const Points& points, bool closed)
{
  const auto& pts = to_rational(points);
  constexpr std::size_t D = std::tuple_size<typename std::decay_t<decltype(pts)>::value_type>::value;
  return detail::filter_all_pairs<D>(pts, [closed](const auto& p, const auto& q, const auto& v) {
    const Rational_point<D> centre = combine<D>(Q(1, 2), p, Q(1, 2), q);
    const Q r2 = squared_distance(p, q) / 4;
    return detail::in_ball<D>(v, centre, r2, closed);
  });
}

// Relative neighbourhood graph: pq is killed by v in the lune B(p,d) ∩ B(q,d),
// d = |pq|; both balls open by default, both closed when closed == true.
template <class Points>
Edges rng(const Points& points, bool closed)
{
  const auto& pts = to_rational(points);
  constexpr std::size_t D = std::tuple_size<typename std::decay_t<decltype(pts)>::value_type>::value;
  return detail::filter_all_pairs<D>(pts, [closed](const auto& p, const auto& q, const auto& v) {
    const Q d2 = squared_distance(p, q);
    return detail::in_ball<D>(v, p, d2, closed) && detail::in_ball<D>(v, q, d2, closed);
  });
}

// Lune-based beta-skeleton, beta >= 1: pq is killed by v in the intersection of the
// two balls of radius beta*d/2 centred at (1-beta/2)p + (beta/2)q and at
// (1-beta/2)q + (beta/2)p. The centres and radius are computed literally (not via
// the simplified dot-product form the library uses), so agreement with the library
// also checks that simplification.
template <class Points>
Edges beta_skeleton(const Points& points, const Q& beta, bool closed)
{
  if (beta < 1) throw std::invalid_argument("pg_oracle: beta < 1");
  const auto& pts = to_rational(points);
  constexpr std::size_t D = std::tuple_size<typename std::decay_t<decltype(pts)>::value_type>::value;
  const Q half_beta = beta / 2;
  const Q one_minus = 1 - half_beta;
  return detail::filter_all_pairs<D>(pts, [&](const auto& p, const auto& q, const auto& v) {
    const Rational_point<D> c1 = combine<D>(one_minus, p, half_beta, q);
    const Rational_point<D> c2 = combine<D>(one_minus, q, half_beta, p);
    const Q r2 = half_beta * half_beta * squared_distance(p, q);
    return detail::in_ball<D>(v, c1, r2, closed) && detail::in_ball<D>(v, c2, r2, closed);
  });
}

// Position of v with respect to the closed lune of pq for beta >= 1, from the same
// literal ball construction: -1 strictly inside both balls, +1 outside at least one
// closed ball, 0 otherwise (on the boundary of the lune).
template <std::size_t D>
int beta_lune_side(const Rational_point<D>& p, const Rational_point<D>& q, const Rational_point<D>& v,
                   const Q& beta)
{
  const Q half_beta = beta / 2;
  const Q one_minus = 1 - half_beta;
  const Q r2 = half_beta * half_beta * squared_distance(p, q);
  const int s1 = sgn(Q(squared_distance(v, combine<D>(one_minus, p, half_beta, q)) - r2));
  const int s2 = sgn(Q(squared_distance(v, combine<D>(one_minus, q, half_beta, p)) - r2));
  if (s1 < 0 && s2 < 0) return -1;
  if (s1 > 0 || s2 > 0) return 1;
  return 0;
}

template <class Points>
Edges beta_skeleton(const Points& points, double beta, bool closed)
{
  return beta_skeleton(points, Q(beta), closed);
}

// ---------------------------------------------------------------------------
// Delaunay graph (empty-sphere definition)
// ---------------------------------------------------------------------------
//
// pq is an edge iff some centre c satisfies |c-p| = |c-q| and |c-v| >= |c-p| for
// every site v. Squaring and cancelling |c|^2 turns both conditions into linear ones:
//     2 c.(q-p)  = |q|^2 - |p|^2            (c on the bisector of pq)
//     2 c.(v-p) <= |v|^2 - |p|^2            (v not strictly inside the sphere)
// so the question is the feasibility of a small linear system over the reals. We
// remove the equality by solving it for one coordinate and decide the remaining
// system of inequalities exactly by Fourier-Motzkin elimination. Since c ranges over
// all of R^D, very large spheres are covered; for collinear sites this yields exactly
// the consecutive pairs (a site strictly between p and q lies strictly inside every
// sphere through p and q).

namespace detail {

// A constraint a.y <= b.
struct Inequality {
  std::vector<Q> a;
  Q b;
};

// Exact feasibility of a system of inequalities a.y <= b in a.size() unknowns.
inline bool feasible(std::vector<Inequality> sys, std::size_t nvars)
{
  for (std::size_t m = nvars; m-- > 0;) {
    // Eliminate y_m: every lower bound on y_m must not exceed every upper bound.
    std::vector<Inequality> pos, neg, next;
    for (auto& c : sys) {
      if (c.a[m] > 0) pos.push_back(c);
      else if (c.a[m] < 0) neg.push_back(c);
      else next.push_back(c);
    }
    for (const auto& P : pos)
      for (const auto& N : neg) {
        // P/a_P + N/|a_N| cancels y_m.
        const Q sp = 1 / P.a[m];
        const Q sn = -1 / N.a[m];
        Inequality c;
        c.a.resize(m);
        for (std::size_t k = 0; k < m; ++k) c.a[k] = sp * P.a[k] + sn * N.a[k];
        c.b = sp * P.b + sn * N.b;
        next.push_back(std::move(c));
      }
    for (auto& c : next) c.a.resize(m);
    sys = std::move(next);
  }
  // No unknowns left: each constraint reads 0 <= b.
  for (const auto& c : sys)
    if (c.b < 0) return false;
  return true;
}

// Is there a sphere through p and q with no site strictly inside?
template <std::size_t D>
bool has_empty_sphere(const Rational_points<D>& pts, const std::vector<std::size_t>& reps,
                      std::size_t ip, std::size_t iq)
{
  const Rational_point<D>& p = pts[ip];
  const Rational_point<D>& q = pts[iq];
  const Rational_point<D> n = minus(q, p); // non-zero: p and q are distinct sites
  const Q rhs = dot(q, q) - dot(p, p);     // equality: 2 n.c = rhs
  std::size_t k = 0;
  while (n[k] == 0) ++k;
  // c_k = (rhs - sum_{j != k} 2 n_j c_j) / (2 n_k); the free unknowns are c_j, j != k.
  std::vector<Inequality> sys;
  for (std::size_t iv : reps) {
    if (iv == ip || iv == iq) continue;
    const Rational_point<D> w = minus(pts[iv], p);
    const Q b = dot(pts[iv], pts[iv]) - dot(p, p); // 2 w.c <= b
    // 2 w.c = sum_{j != k} 2 (w_j - w_k n_j / n_k) c_j + w_k rhs / n_k
    Inequality c;
    for (std::size_t j = 0; j < D; ++j)
      if (j != k) c.a.push_back(2 * (w[j] - w[k] * n[j] / n[k]));
    c.b = b - w[k] * rhs / n[k];
    sys.push_back(std::move(c));
  }
  return feasible(std::move(sys), D - 1);
}

} // namespace detail

template <class Points>
Edges delaunay_graph(const Points& points)
{
  const auto& pts = to_rational(points);
  constexpr std::size_t D = std::tuple_size<typename std::decay_t<decltype(pts)>::value_type>::value;
  const Sites s = merge_duplicates<D>(pts);
  const auto& r = s.representatives;
  Edges out;
  for (std::size_t a = 0; a < r.size(); ++a)
    for (std::size_t b = a + 1; b < r.size(); ++b)
      if (detail::has_empty_sphere<D>(pts, r, r[a], r[b])) out.emplace_back(r[a], r[b]);
  std::sort(out.begin(), out.end());
  return out;
}

// ---------------------------------------------------------------------------
// Euclidean minimum spanning tree
// ---------------------------------------------------------------------------
//
// Kruskal over all pairs of representatives, ordered by (exact squared length, i, j).
// With that total order the greedy tree is unique, so it can be compared edge by edge.

template <class Points>
Edges mst(const Points& points)
{
  const auto& pts = to_rational(points);
  constexpr std::size_t D = std::tuple_size<typename std::decay_t<decltype(pts)>::value_type>::value;
  const Sites s = merge_duplicates<D>(pts);
  const auto& r = s.representatives;

  struct Candidate {
    Q len2;
    std::size_t i, j;
  };
  std::vector<Candidate> cand;
  for (std::size_t a = 0; a < r.size(); ++a)
    for (std::size_t b = a + 1; b < r.size(); ++b)
      cand.push_back({squared_distance(pts[r[a]], pts[r[b]]), r[a], r[b]});
  std::sort(cand.begin(), cand.end(), [](const Candidate& x, const Candidate& y) {
    if (x.len2 != y.len2) return x.len2 < y.len2;
    return std::make_pair(x.i, x.j) < std::make_pair(y.i, y.j);
  });

  std::vector<std::size_t> parent(pts.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  Edges out;
  for (const Candidate& c : cand) {
    const std::size_t x = find(c.i), y = find(c.j);
    if (x == y) continue;
    parent[x] = y;
    out.emplace_back(c.i, c.j);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Sorted exact squared lengths of the given edges: two spanning trees are both
// minimal iff these multisets coincide (the sorted weight sequence of a minimum
// spanning tree is unique).
template <class Points>
std::vector<Q> squared_lengths(const Points& points, const Edges& edges)
{
  const auto& pts = to_rational(points);
  std::vector<Q> out;
  for (const Edge& e : edges) out.push_back(squared_distance(pts[e.first], pts[e.second]));
  std::sort(out.begin(), out.end());
  return out;
}

// Total Euclidean length, for reports (not used for exact comparisons).
template <class Points>
long double total_length(const Points& points, const Edges& edges)
{
  long double sum = 0;
  for (const Q& l2 : squared_lengths(points, edges)) sum += std::sqrt((long double)l2.get_d());
  return sum;
}

// ---------------------------------------------------------------------------
// Helpers for checking triangulations
// ---------------------------------------------------------------------------

// Number of distinct sites.
template <class Points>
std::size_t number_of_sites(const Points& points)
{
  return merge_duplicates(to_rational(points)).representatives.size();
}

// Orientation of (a, b, c) in the plane: sign of the 2x2 determinant.
inline int orientation_2(const Rational_point<2>& a, const Rational_point<2>& b,
                         const Rational_point<2>& c)
{
  const Q det = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  return sgn(det);
}

// True iff all sites lie on one line (also true for fewer than three sites).
template <std::size_t D>
bool all_collinear(const Rational_points<D>& pts)
{
  const Sites s = merge_duplicates<D>(pts);
  const auto& r = s.representatives;
  if (r.size() < 3) return true;
  const Rational_point<D> u = minus(pts[r[1]], pts[r[0]]);
  for (std::size_t i = 2; i < r.size(); ++i) {
    const Rational_point<D> w = minus(pts[r[i]], pts[r[0]]);
    // w parallel to u iff |u|^2 |w|^2 = (u.w)^2 (Cauchy-Schwarz equality).
    const Q uw = dot(u, w);
    if (dot(u, u) * dot(w, w) != uw * uw) return false;
  }
  return true;
}

inline Rational_point<3> cross(const Rational_point<3>& a, const Rational_point<3>& b)
{
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// True iff all sites of a 3D set lie on one plane (also true for fewer than four).
inline bool all_coplanar(const Rational_points<3>& pts)
{
  const Sites s = merge_duplicates<3>(pts);
  const auto& r = s.representatives;
  if (all_collinear<3>(pts)) return true;
  // Find a non-degenerate triangle r0, r1, rk, then test every site against its plane.
  const Rational_point<3> u = minus(pts[r[1]], pts[r[0]]);
  Rational_point<3> normal{0, 0, 0};
  for (std::size_t i = 2; i < r.size(); ++i) {
    normal = cross(u, minus(pts[r[i]], pts[r[0]]));
    if (dot(normal, normal) != 0) break;
  }
  for (std::size_t i : r)
    if (dot(normal, minus(pts[i], pts[r[0]])) != 0) return false;
  return true;
}

// Number of sites on the boundary of the convex hull of a planar, non-collinear set
// (a 2D set, or a coplanar 3D set): a site is on the boundary iff it lies on a line
// through two sites that has all sites on one closed side. In 3D the side of the
// line ab is the sign of normal . ((b-a) x (c-a)) for a fixed normal of the plane.
template <std::size_t D>
std::size_t hull_boundary_count_planar(const Rational_points<D>& pts)
{
  static_assert(D == 2 || D == 3, "planar sets in 2D or 3D only");
  const Sites s = merge_duplicates<D>(pts);
  const auto& r = s.representatives;
  if (all_collinear<D>(pts)) throw std::invalid_argument("pg_oracle: collinear set");
  Rational_point<3> normal{0, 0, 0};
  if constexpr (D == 3) {
    if (!all_coplanar(pts)) throw std::invalid_argument("pg_oracle: set not coplanar");
    const Rational_point<3> u = minus(pts[r[1]], pts[r[0]]);
    for (std::size_t i = 2; i < r.size() && dot(normal, normal) == 0; ++i)
      normal = cross(u, minus(pts[r[i]], pts[r[0]]));
  }
  auto side = [&](const Rational_point<D>& a, const Rational_point<D>& b,
                  const Rational_point<D>& c) -> int {
    if constexpr (D == 2) {
      return orientation_2(a, b, c);
    } else {
      return sgn(dot(normal, cross(minus(b, a), minus(c, a))));
    }
  };
  std::vector<bool> on_boundary(r.size(), false);
  for (std::size_t a = 0; a < r.size(); ++a)
    for (std::size_t b = a + 1; b < r.size(); ++b) {
      bool left = false, right = false;
      for (std::size_t c = 0; c < r.size(); ++c) {
        const int o = side(pts[r[a]], pts[r[b]], pts[r[c]]);
        left |= (o > 0);
        right |= (o < 0);
      }
      if (left && right) continue;
      for (std::size_t c = 0; c < r.size(); ++c)
        if (side(pts[r[a]], pts[r[b]], pts[r[c]]) == 0) on_boundary[c] = true;
    }
  return std::size_t(std::count(on_boundary.begin(), on_boundary.end(), true));
}

// ---------------------------------------------------------------------------
// Set relations on sorted edge lists
// ---------------------------------------------------------------------------

inline bool is_subset(const Edges& a, const Edges& b)
{
  return std::includes(b.begin(), b.end(), a.begin(), a.end());
}

inline Edges difference(const Edges& a, const Edges& b)
{
  Edges out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

} // namespace pg_oracle

#endif // PG_ORACLE_EXACT_ORACLE_H
