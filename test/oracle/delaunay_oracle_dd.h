// Exact brute-force Delaunay graph in any dimension, by exact linear programming.
//
// Written from the definition (manual, section "Delaunay Graph and Delaunay Triangulation
// Edges") only: pq is an edge iff some sphere through p and q has no site strictly inside.
// With c the centre, squaring and cancelling |c|^2 makes both conditions linear in c:
//     2 c'.(q-p)  = |q-p|^2            (c on the bisector of pq; c' = c - p)
//     2 c'.(v-p) <= |v-p|^2            (v not strictly inside), every other site v
// so pq is an edge iff this system is feasible over R^D. exact_oracle.h decides it by
// Fourier-Motzkin elimination, which is doubly exponential in D; here it is decided by the
// phase 1 of the simplex method in exact rationals (GMP), with Bland's rule (which cannot
// cycle), so every answer is exact and the time is polynomial in practice: 5D and 6D
// inputs of a dozen points take milliseconds. Nothing is shared with the library or CGAL;
// the equality is kept as two inequalities (not eliminated as in exact_oracle.h), so the
// two oracles compute the same answer by different algebra.
//
// Conventions as in exact_oracle.h: equal points are one site (lowest index); edges (i, j),
// i < j, of input indices, sorted.

#ifndef PG_ORACLE_DELAUNAY_ORACLE_DD_H
#define PG_ORACLE_DELAUNAY_ORACLE_DD_H

#include "exact_oracle.h"

#include <gmpxx.h>

#include <algorithm>
#include <cstddef>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

namespace pg_delaunay_oracle {

using Q = mpq_class;
using pg_oracle::Edge;
using pg_oracle::Edges;

// Whether some x in R^m satisfies a_i.x <= b_i for every row i, decided exactly: free
// variables split as x = x+ - x-, one slack per row, an artificial variable for each row
// with b_i < 0, and phase 1 of the simplex method (minimise the sum of the artificial
// variables; the system is feasible iff the minimum is 0).
inline bool feasible(const std::vector<std::vector<Q>>& a, const std::vector<Q>& b)
{
  const std::size_t rows = a.size();
  if (rows == 0) return true;
  const std::size_t m = a[0].size();
  std::vector<std::size_t> artificial_of(rows, std::size_t(-1));
  std::size_t artificials = 0;
  for (std::size_t i = 0; i < rows; ++i)
    if (b[i] < 0) artificial_of[i] = artificials++;
  // Columns: x+ (m), x- (m), slacks (rows), artificials; then the right-hand side.
  const std::size_t cols = 2 * m + rows + artificials;
  const std::size_t rhs = cols;
  std::vector<std::vector<Q>> t(rows, std::vector<Q>(cols + 1, Q(0)));
  std::vector<std::size_t> basis(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    const int s = b[i] < 0 ? -1 : 1; // rows with b < 0 are negated, so every rhs is >= 0
    for (std::size_t j = 0; j < m; ++j) {
      t[i][j] = s * a[i][j];
      t[i][m + j] = -s * a[i][j];
    }
    t[i][2 * m + i] = s;
    t[i][rhs] = s * b[i];
    if (s < 0) {
      t[i][2 * m + rows + artificial_of[i]] = 1;
      basis[i] = 2 * m + rows + artificial_of[i];
    } else {
      basis[i] = 2 * m + i;
    }
  }
  if (artificials == 0) return true; // x = 0 is feasible
  // Objective row: W = r[rhs] - sum_j r[j] x_j, zero on the basic columns.
  std::vector<Q> r(cols + 1, Q(0));
  for (std::size_t i = 0; i < rows; ++i)
    if (b[i] < 0)
      for (std::size_t j = 0; j <= cols; ++j) r[j] += t[i][j];
  for (std::size_t k = 0; k < artificials; ++k) r[2 * m + rows + k] -= 1;
  for (;;) {
    // Bland's rule: the lowest column that decreases W enters ...
    std::size_t enter = cols;
    for (std::size_t j = 0; j < cols; ++j)
      if (r[j] > 0) {
        enter = j;
        break;
      }
    if (enter == cols) break; // optimal
    // ... and among the rows of minimum ratio the one of lowest basic variable leaves.
    std::size_t leave = rows;
    Q best;
    for (std::size_t i = 0; i < rows; ++i) {
      if (!(t[i][enter] > 0)) continue;
      const Q ratio = t[i][rhs] / t[i][enter];
      if (leave == rows || ratio < best || (ratio == best && basis[i] < basis[leave])) {
        leave = i;
        best = ratio;
      }
    }
    if (leave == rows) break; // cannot happen: W >= 0 is bounded below
    const Q pivot = t[leave][enter];
    for (std::size_t j = 0; j <= cols; ++j) t[leave][j] /= pivot;
    for (std::size_t i = 0; i < rows; ++i) {
      if (i == leave || t[i][enter] == 0) continue;
      const Q f = t[i][enter];
      for (std::size_t j = 0; j <= cols; ++j) t[i][j] -= f * t[leave][j];
    }
    if (r[enter] != 0) {
      const Q f = r[enter];
      for (std::size_t j = 0; j <= cols; ++j) r[j] -= f * t[leave][j];
    }
    basis[leave] = enter;
  }
  return r[rhs] == 0;
}

// Is there a sphere through sites ip and iq with no site strictly inside?
template <std::size_t D>
bool has_empty_sphere(const pg_oracle::Rational_points<D>& pts, const std::vector<std::size_t>& reps, std::size_t ip,
                      std::size_t iq)
{
  // The centre relative to p, c' = c - p: then every right-hand side |v-p|^2 is >= 0 and
  // only the reversed bisector equation needs an artificial variable.
  const auto& p = pts[ip];
  std::vector<std::vector<Q>> a;
  std::vector<Q> b;
  auto add = [&](const pg_oracle::Rational_point<D>& v, int sign) { // sign 2 c'.(v-p) <= sign |v-p|^2
    const auto w = pg_oracle::minus(v, p);
    std::vector<Q> row(D);
    for (std::size_t k = 0; k < D; ++k) row[k] = sign * 2 * w[k];
    Q rhs = sign * pg_oracle::dot(w, w);
    // A positive multiple of a row is the same constraint: integer rows keep the pivots'
    // numbers short (inputs from doubles have large power-of-two denominators).
    mpz_class l = rhs.get_den();
    for (const Q& x : row) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den_mpz_t());
    for (Q& x : row) x *= l;
    rhs *= l;
    a.push_back(std::move(row));
    b.push_back(std::move(rhs));
  };
  add(pts[iq], 1);
  add(pts[iq], -1);
  for (std::size_t iv : reps)
    if (iv != ip && iv != iq) add(pts[iv], 1);
  return feasible(a, b);
}

// The Delaunay graph of the points (doubles or rationals, any dimension D).
template <class Points>
Edges delaunay_graph(const Points& points)
{
  const auto pts = pg_oracle::to_rational(points);
  constexpr std::size_t D = std::tuple_size<typename std::decay_t<decltype(pts)>::value_type>::value;
  const pg_oracle::Sites s = pg_oracle::merge_duplicates<D>(pts);
  const auto& r = s.representatives;
  Edges out;
  for (std::size_t x = 0; x < r.size(); ++x)
    for (std::size_t y = x + 1; y < r.size(); ++y)
      if (has_empty_sphere<D>(pts, r, r[x], r[y])) out.emplace_back(r[x], r[y]);
  std::sort(out.begin(), out.end());
  return out;
}

} // namespace pg_delaunay_oracle

#endif // PG_ORACLE_DELAUNAY_ORACLE_DD_H
