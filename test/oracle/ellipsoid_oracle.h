// Exact brute-force reference for the ellipsoidal r-sphere-of-influence graph (manual, section
// "Ellipsoids of Influence"), with respect to GIVEN ellipsoid matrices.
//
// The ellipsoid of site p is E_p = {x : (x-p)^T S_p (x-p) <= s_p^2 r_p^2}: r_p is the distance from
// p to its r-th nearest other site (exact, from pg_influence_oracle::Influence_oracle), and the
// shape matrix S_p and the scale s_p are the double values the library reports for p, taken as
// exact rationals. The oracle does not recompute the principal component analysis that produced
// them (a floating-point computation with no exact counterpart); it decides the graph from the
// definition for those ellipsoids:
//
//   with w = q - p, rho_p(w)^2 = |w|^2 s_p^2 r_p^2 / (w^T S_p w), pq is an edge iff
//   |w| <= rho_p(w) + rho_q(w) (strict: <).
//
// Without square roots: N_p = w^T S_p w, M_p = s_p^2 r_p^2 and T = N_p N_q - N_p M_q - N_q M_p;
// the condition 1 <= sqrt(M_p/N_p) + sqrt(M_q/N_q) is T <= 0 or T^2 <= 4 N_p N_q M_p M_q (strict:
// T < 0 or T^2 < 4 N_p N_q M_p M_q). All of it in GMP rationals; quadratic in the number of sites,
// for small inputs. The form w^T S_p w is summed over the whole matrix (not twice its upper
// triangle), so it is the definition even if a reported S_p were not symmetric.
//
// Conventions are those of influence_oracle.h: exactly equal points are one site, the lowest input
// index of the group; edges are pairs (i, j) of input indices, i < j, sorted; an input point's
// ellipsoid is read at its site's index.

#ifndef PG_ORACLE_ELLIPSOID_ORACLE_H
#define PG_ORACLE_ELLIPSOID_ORACLE_H

#include "oracle/influence_oracle.h"

#include <gmpxx.h>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pg_ellipsoid_oracle {

using pg_influence_oracle::Edge;
using pg_influence_oracle::Edges;
using pg_influence_oracle::Influence_oracle;
using pg_influence_oracle::Point;
using pg_influence_oracle::Points;
using pg_influence_oracle::Q;
using pg_influence_oracle::squared_distance;
using pg_influence_oracle::to_q;

// ---------------------------------------------------------------------------
// The exact tests of the definition
// ---------------------------------------------------------------------------

// The closed and the strict decision of one pair.
struct Decision {
  bool closed = false, strict = false;
};

// |w| <= rho_p + rho_q (closed) and |w| < rho_p + rho_q (strict) from N_p, N_q > 0 and M_p, M_q >= 0.
inline Decision ellipsoid_sum_test(const Q& Np, const Q& Nq, const Q& Mp, const Q& Mq)
{
  const Q T = Np * Nq - Np * Mq - Nq * Mp;
  const Q U = T * T - 4 * Np * Nq * Mp * Mq; // only its sign matters when T >= 0
  Decision d;
  d.closed = sgn(T) <= 0 || sgn(U) <= 0;
  d.strict = sgn(T) < 0 || sgn(U) < 0;
  return d;
}

// w^T S w for the d x d row-major S (every entry, both triangles).
inline Q quadratic_form(const std::vector<Q>& S, const Point& w)
{
  const std::size_t d = w.size();
  Q n = 0, row;
  for (std::size_t j = 0; j < d; ++j) {
    row = 0;
    for (std::size_t k = 0; k < d; ++k) row += S[j * d + k] * w[k];
    n += row * w[j];
  }
  return n;
}

inline Point difference(const Point& q, const Point& p)
{
  Point w(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) w[k] = q[k] - p[k];
  return w;
}

// A double that must be finite, as an exact rational.
inline Q exact_double(double x, const char* what)
{
  if (!std::isfinite(x)) throw std::domain_error(std::string("ellipsoid oracle: non-finite ") + what);
  return Q(x);
}

// The ellipsoids of the sites, as exact rationals, read from per-input-point arrays (the layout of
// Ellipsoidal_influence_graph: `shape` d*d entries per point, `scale` one per point).
struct Given_ellipsoids {
  std::vector<std::vector<Q>> shape; // per site slot
  std::vector<Q> scale2;             // per site slot: s_p^2
};

// ---------------------------------------------------------------------------
// The oracle on a small point set
// ---------------------------------------------------------------------------

class Ellipsoid_oracle
{
public:
  template <class Range>
  explicit Ellipsoid_oracle(const Range& input) : sites_(input)
  {
    const auto& reps = sites_.representatives();
    const std::size_t m = reps.size();
    w_.resize(m * m);
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b)
        w_[a * m + b] = difference(sites_.points()[reps[b]], sites_.points()[reps[a]]);
  }

  /// the plain r-SIG oracle on the same points (sites, distances, radii, witnesses)
  const Influence_oracle& sites() const { return sites_; }
  std::size_t dimension() const { return sites_.dimension(); }
  std::size_t number_of_sites() const { return sites_.number_of_sites(); }

  /// The ellipsoids of the sites from the library's per-point arrays, read at each site's index.
  /// Throws std::domain_error on a non-finite entry or a scale that is not positive.
  Given_ellipsoids read(const std::vector<double>& shape, const std::vector<double>& scale) const
  {
    const std::size_t d = dimension(), n = sites_.number_of_points();
    if (shape.size() != n * d * d || scale.size() != n)
      throw std::domain_error("ellipsoid oracle: shape or scale arrays of the wrong size");
    Given_ellipsoids e;
    for (std::size_t rep : sites_.representatives()) {
      std::vector<Q> S(d * d);
      for (std::size_t k = 0; k < d * d; ++k) S[k] = exact_double(shape[rep * d * d + k], "shape entry");
      const Q s = exact_double(scale[rep], "scale");
      if (sgn(s) <= 0) throw std::domain_error("ellipsoid oracle: scale not positive at point " + std::to_string(rep));
      e.shape.push_back(std::move(S));
      e.scale2.push_back(s * s);
    }
    return e;
  }

  /// N_p(w) = w^T S_p w for every ordered pair of sites (slots a != b, w = the difference of the
  /// pair; the form is even in w). Row-major m x m; entry [a*m+b] uses S of a. Throws
  /// std::domain_error if a form is not positive (S_p not positive definite in that direction:
  /// the ellipsoid would be unbounded there and the definition breaks down).
  std::vector<Q> forms(const Given_ellipsoids& e) const
  {
    const std::size_t m = number_of_sites();
    std::vector<Q> n(m * m);
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b) {
        const Point& w = w_[a * m + b];
        n[a * m + b] = quadratic_form(e.shape[a], w);
        n[b * m + a] = quadratic_form(e.shape[b], w);
        for (std::size_t x : {a * m + b, b * m + a})
          if (sgn(n[x]) <= 0)
            throw std::domain_error("ellipsoid oracle: w^T S w <= 0 for the pair of points " +
                                    std::to_string(sites_.representatives()[a]) + " and " +
                                    std::to_string(sites_.representatives()[b]));
      }
    return n;
  }

  /// The closed and the strict graph for rank r, from the given ellipsoids and their forms.
  std::pair<Edges, Edges> graphs(std::size_t r, const Given_ellipsoids& e, const std::vector<Q>& n) const
  {
    const auto& reps = sites_.representatives();
    const std::size_t m = reps.size();
    std::vector<Q> M(m);
    for (std::size_t a = 0; a < m; ++a) M[a] = e.scale2[a] * sites_.squared_radius(reps[a], r);
    std::pair<Edges, Edges> out;
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b) {
        const Decision t = ellipsoid_sum_test(n[a * m + b], n[b * m + a], M[a], M[b]);
        if (t.closed) out.first.emplace_back(reps[a], reps[b]);
        if (t.strict) out.second.emplace_back(reps[a], reps[b]);
      }
    return out; // reps ascending: sorted
  }

  /// Convenience: the graph for rank r from the library's arrays.
  Edges graph(std::size_t r, const std::vector<double>& shape, const std::vector<double>& scale, bool strict) const
  {
    const Given_ellipsoids e = read(shape, scale);
    const auto g = graphs(r, e, forms(e));
    return strict ? g.second : g.first;
  }

  /// The exact test of one pair of input points (their sites), as the definition reads it.
  Decision test_pair(std::size_t i, std::size_t j, std::size_t r, const std::vector<double>& shape,
                     const std::vector<double>& scale) const
  {
    const std::size_t d = dimension(), p = sites_.site_of(i), q = sites_.site_of(j);
    if (p == q) throw std::invalid_argument("ellipsoid oracle: a pair of coincident points");
    const Point w = difference(sites_.points()[q], sites_.points()[p]);
    auto matrix = [&](std::size_t x) {
      std::vector<Q> S(d * d);
      for (std::size_t k = 0; k < d * d; ++k) S[k] = exact_double(shape[x * d * d + k], "shape entry");
      return S;
    };
    const Q sp = exact_double(scale[p], "scale"), sq = exact_double(scale[q], "scale");
    return ellipsoid_sum_test(quadratic_form(matrix(p), w), quadratic_form(matrix(q), w),
                              sp * sp * sites_.squared_radius(p, r), sq * sq * sites_.squared_radius(q, r));
  }

private:
  Influence_oracle sites_;
  std::vector<Point> w_; // [a*m+b], a < b: site b - site a
};

// ---------------------------------------------------------------------------
// Sums of semi-axes
// ---------------------------------------------------------------------------

// D(p,q) <= (x + y)^2 for exact D and doubles x, y >= 0 taken exactly.
inline bool within_sum(const Q& squared_distance_pq, double x, double y)
{
  const Q s = exact_double(x, "semi-axis") + exact_double(y, "semi-axis");
  return squared_distance_pq <= s * s;
}

} // namespace pg_ellipsoid_oracle

#endif // PG_ORACLE_ELLIPSOID_ORACLE_H
