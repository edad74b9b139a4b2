// Exact brute-force reference for the radius-based graphs: the r-sphere-of-influence
// graph (r-SIG), the unit disk graph (UDG), the k-nearest-neighbour lists and their
// symmetric and mutual graphs, the k nearest centroid neighbours, and a checker for the
// interquartile pruning of r-SIG edges.
//
// Everything is computed from the definitions (manual, section "Sphere-of-Influence,
// Unit Disk and Nearest-Neighbour Graphs") with GMP rationals on the input
// coordinates, in any dimension: a point is a std::vector of
// mpq_class. Finite doubles convert exactly, so the answers are the true answers for
// the given coordinates. There is no spatial search, no filtering and no code shared
// with the library; the algorithms are quadratic (all pairs of sites) and meant for
// small inputs. The only exception is `Filtered_radii`, which serves the large
// clustered test: a quadratic double-precision scan with an error bound selects
// candidates, and the decision is again exact.
//
// Conventions (the same as the library's):
//  * exactly equal points are one site, represented by the lowest input index; only
//    representatives appear in edges and neighbour lists;
//  * an edge is a pair (i, j) of input indices with i < j; edge lists are sorted.

#ifndef PG_ORACLE_INFLUENCE_ORACLE_H
#define PG_ORACLE_INFLUENCE_ORACLE_H

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace pg_influence_oracle {

using Q = mpq_class;
using Point = std::vector<Q>;
using Points = std::vector<Point>;
using Edge = std::pair<std::size_t, std::size_t>;
using Edges = std::vector<Edge>;

// ---------------------------------------------------------------------------
// Input conversion
// ---------------------------------------------------------------------------

inline Q to_q(double x)
{
  if (!std::isfinite(x)) throw std::invalid_argument("influence oracle: non-finite coordinate");
  return Q(x); // exact: mpq_set_d converts every finite double exactly
}

// A copy in canonical form: GMP's arithmetic requires canonical operands, and a
// fraction built by mpq_class(n, d) is not canonicalized by the constructor.
inline Q to_q(const Q& x)
{
  Q c = x;
  c.canonicalize();
  return c;
}

// Any range of points whose coordinates are doubles or rationals (std::array or
// std::vector per point). All points must have the same dimension.
template <class Range>
Points to_points(const Range& in)
{
  Points out;
  out.reserve(in.size());
  for (const auto& p : in) {
    Point q;
    for (const auto& x : p) q.push_back(to_q(x));
    if (!out.empty() && q.size() != out.front().size())
      throw std::invalid_argument("influence oracle: points of different dimensions");
    out.push_back(std::move(q));
  }
  return out;
}

inline Q squared_distance(const Point& a, const Point& b)
{
  Q s = 0, d;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d = a[k] - b[k];
    s += d * d;
  }
  return s;
}

// ---------------------------------------------------------------------------
// Exact tests of the definitions
// ---------------------------------------------------------------------------

// d(p,q) <= r_p + r_q (strict: <) from a = D(p,q), b = r_p^2, c = r_q^2, all >= 0.
// With s = a - b - c, the test reads s <= 2 sqrt(bc): true when s <= 0, otherwise
// equivalent to s^2 <= 4bc. The strict form: s < 0, or s^2 < 4bc (for s = 0 the
// second clause decides, and it holds iff bc > 0).
inline bool sphere_of_influence_test(const Q& a, const Q& b, const Q& c, bool strict)
{
  const Q s = a - b - c;
  if (strict) return sgn(s) < 0 || Q(s * s) < Q(4 * b * c);
  return sgn(s) <= 0 || Q(s * s) <= Q(4 * b * c);
}

// D(p,q) <= R^2 (strict: <).
inline bool unit_disk_test(const Q& a, const Q& squared_radius, bool strict)
{
  return strict ? a < squared_radius : a <= squared_radius;
}

// Is x a perfect square of a rational (x >= 0)? If so, stores the root.
inline bool rational_sqrt(const Q& x, Q& root)
{
  if (sgn(x) < 0) return false;
  mpz_class n = x.get_num(), d = x.get_den();
  if (!mpz_perfect_square_p(n.get_mpz_t()) || !mpz_perfect_square_p(d.get_mpz_t())) return false;
  mpz_class rn, rd;
  mpz_sqrt(rn.get_mpz_t(), n.get_mpz_t());
  mpz_sqrt(rd.get_mpz_t(), d.get_mpz_t());
  root = Q(rn, rd);
  root.canonicalize();
  return true;
}

// sqrt(x) to 256 bits.
inline mpf_class precise_sqrt(const Q& x)
{
  mpf_class f(x, 256);
  return mpf_class(sqrt(f), 256);
}

// sqrt(x) rounded to the nearest double (ties to even), also when the root is
// subnormal or overflows. The 256-bit root is rounded at the position of the last bit
// of a double of its magnitude: m = root * 2^-e' with e' the exponent of that bit,
// rounded to an integer, gives m * 2^e' exactly. (A tie at 256 bits cannot occur for
// an irrational root; a rational root of a double-sized square has few bits.)
inline double length_of(const Q& squared_length)
{
  if (sgn(squared_length) <= 0) return 0;
  const mpf_class f = precise_sqrt(squared_length);
  long exponent = 0; // f = mantissa * 2^exponent, mantissa in [0.5, 1)
  mpf_get_d_2exp(&exponent, f.get_mpf_t());
  // The last bit of a double in [2^(exponent-1), 2^exponent) has weight 2^(exponent-53),
  // but never below the subnormal step 2^-1074.
  const long last_bit = std::max(exponent - 53, -1074L);
  if (exponent > 1024) return std::numeric_limits<double>::infinity();
  mpf_class m(0, 256);
  if (last_bit >= 0) mpf_div_2exp(m.get_mpf_t(), f.get_mpf_t(), mp_bitcnt_t(last_bit));
  else mpf_mul_2exp(m.get_mpf_t(), f.get_mpf_t(), mp_bitcnt_t(-last_bit));
  mpf_class fl(0, 256);
  mpf_floor(fl.get_mpf_t(), m.get_mpf_t());
  const mpf_class frac(m - fl, 256);
  mpz_class n(fl);
  if (frac > 0.5 || (frac == 0.5 && mpz_odd_p(n.get_mpz_t()))) ++n;
  // n < 2^54 fits a double exactly; scaling by a power of two is exact in range.
  return std::ldexp(n.get_d(), int(last_bit));
}

// The error of a double against sqrt(squared) in units of the last place of length_of(squared),
// the double nearest the exact root (0.5 or less: correctly rounded; below 1: faithfully rounded).
// +infinity for a double that is not finite.
inline double error_in_ulps(double got, const Q& squared)
{
  const double inf = std::numeric_limits<double>::infinity();
  if (!std::isfinite(got)) return inf;
  const mpf_class ref = precise_sqrt(squared);
  const double nearest = length_of(squared);
  const double ulp = std::nextafter(nearest, inf) - nearest;
  const mpf_class diff(mpf_class(got, 256) - ref, 256);
  return mpf_class(abs(diff) / mpf_class(ulp, 256), 256).get_d();
}

// ---------------------------------------------------------------------------
// Quartiles and the pruning threshold
// ---------------------------------------------------------------------------

// Quantile p of sorted values by linear interpolation between order statistics
// (Hyndman and Fan's type 7): h = (m-1)p, Q = x[floor h] + (h - floor h)(x[floor h + 1] - x[floor h]).
inline long double type7_quantile(const std::vector<long double>& sorted, long double p)
{
  const std::size_t m = sorted.size();
  if (m == 0) return std::numeric_limits<long double>::quiet_NaN();
  const long double h = (long double)(m - 1) * p;
  const std::size_t lo = std::size_t(std::floor(h));
  if (lo + 1 >= m) return sorted[m - 1];
  return sorted[lo] + (h - (long double)lo) * (sorted[lo + 1] - sorted[lo]);
}

// Q3 + F (Q3 - Q1) of the given lengths; +infinity when there are none.
inline long double reference_prune_threshold(std::vector<long double> lengths, long double F)
{
  if (lengths.empty()) return std::numeric_limits<long double>::infinity();
  std::sort(lengths.begin(), lengths.end());
  const long double q1 = type7_quantile(lengths, 0.25L), q3 = type7_quantile(lengths, 0.75L);
  return q3 + F * (q3 - q1);
}

// Checks a pruned edge set. `squared_lengths[e]` is the exact D of edge e (all edges
// of the graph, real and virtual), `is_virtual[e]` the classification produced,
// `threshold` the threshold T reported and F the prune factor. The lengths behind T
// are approximations, so T is only required to be within `relative_tolerance` of the
// threshold of the correctly rounded lengths; the classification is required to be
// exactly consistent with the reported T: virtual iff D >= T^2, T taken as the exact
// value of the double. Returns a list of problems (empty: consistent).
inline std::vector<std::string> check_pruning(const std::vector<Q>& squared_lengths,
                                              const std::vector<unsigned char>& is_virtual, double threshold,
                                              double F, double relative_tolerance = 1e-12)
{
  std::vector<std::string> problems;
  if (is_virtual.size() != squared_lengths.size()) {
    problems.push_back("pruning: is_virtual has " + std::to_string(is_virtual.size()) + " entries for " +
                       std::to_string(squared_lengths.size()) + " edges");
    return problems;
  }
  std::vector<long double> lengths;
  for (const Q& d : squared_lengths) lengths.push_back((long double)length_of(d));
  const long double ref = reference_prune_threshold(lengths, F);
  std::ostringstream os;
  os.precision(21);
  if (std::isinf(ref)) {
    if (!(std::isinf(threshold) && threshold > 0)) {
      os << "pruning: threshold " << threshold << " for an empty edge set, expected +inf";
      problems.push_back(os.str());
    }
    return problems;
  }
  // Below DBL_MIN doubles have a fixed absolute spacing (denorm_min), so the threshold, a sum of
  // a few rounded lengths, is allowed a few of those spacings there.
  const long double tolerance = relative_tolerance * std::fabs(ref) +
                                16.0L * (1 + F) * (long double)std::numeric_limits<double>::denorm_min();
  if (!std::isfinite(threshold) || std::fabs((long double)threshold - ref) > tolerance) {
    os << "pruning: threshold " << threshold << ", expected " << ref << " (Q3 + F*IQR, F = " << F
       << "), relative error " << double(std::fabs((long double)threshold - ref) / ref);
    problems.push_back(os.str());
    if (!std::isfinite(threshold)) return problems;
  }
  const Q t = to_q(threshold);
  const Q t2 = t * t;
  for (std::size_t e = 0; e < squared_lengths.size(); ++e) {
    const bool expected = sgn(t) <= 0 ? true : squared_lengths[e] >= t2;
    if ((is_virtual[e] != 0) != expected) {
      std::ostringstream m;
      m.precision(21);
      m << "pruning: edge #" << e << " of length " << length_of(squared_lengths[e]) << " is "
        << (is_virtual[e] ? "virtual" : "real") << " but the threshold is " << threshold;
      problems.push_back(m.str());
    }
  }
  return problems;
}

// ---------------------------------------------------------------------------
// The oracle on a small point set
// ---------------------------------------------------------------------------

enum class Knn_kind { symmetric, mutual };

// The k nearest centroid neighbours of `sites[a]` among the pairwise distinct `sites`, as
// positions, in the order chosen: the j-th is the site, not a and not chosen yet, that minimises
// the squared distance from sites[a] to the centroid of the j sites chosen with it; a tie goes to
// the lowest position. O(k n d) rational operations.
inline std::vector<std::size_t> centroid_neighbors_of(const Points& sites, std::size_t a, std::size_t k)
{
  const std::size_t m = sites.size(), d = sites[a].size();
  if (k == 0 || k >= m) throw std::invalid_argument("influence oracle: k must be in 1 .. sites-1");
  const Point& p = sites[a];
  Point sum(d, Q(0));
  std::vector<bool> taken(m, false);
  taken[a] = true;
  std::vector<std::size_t> out;
  for (std::size_t j = 1; j <= k; ++j) {
    std::size_t best = m;
    Q best_d;
    for (std::size_t b = 0; b < m; ++b) { // ascending: the first minimum wins ties
      if (taken[b]) continue;
      Q s(0);
      for (std::size_t c = 0; c < d; ++c) {
        const Q t = p[c] - (sum[c] + sites[b][c]) / Q(static_cast<long>(j));
        s += t * t;
      }
      if (best == m || s < best_d) {
        best = b;
        best_d = s;
      }
    }
    taken[best] = true;
    for (std::size_t c = 0; c < d; ++c) sum[c] += sites[best][c];
    out.push_back(best);
  }
  return out;
}

// All pairwise squared distances of the sites, and each site's other sites ordered
// by (exact squared distance, index). Quadratic space; for small inputs.
class Influence_oracle
{
public:
  template <class Range>
  explicit Influence_oracle(const Range& input) : pts_(to_points(input))
  {
    const std::size_t n = pts_.size();
    site_.assign(n, n);
    for (std::size_t i = 0; i < n; ++i) {
      if (site_[i] != n) continue;
      site_[i] = i;
      reps_.push_back(i);
      std::vector<std::size_t> group{i};
      for (std::size_t j = i + 1; j < n; ++j)
        if (site_[j] == n && pts_[j] == pts_[i]) {
          site_[j] = i;
          group.push_back(j);
        }
      if (group.size() >= 2) groups_.push_back(group);
    }
    const std::size_t m = reps_.size();
    slot_.assign(n, m);
    for (std::size_t s = 0; s < m; ++s) slot_[reps_[s]] = s;
    dist_.assign(m * m, Q(0));
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b) dist_[a * m + b] = dist_[b * m + a] = squared_distance(pts_[reps_[a]], pts_[reps_[b]]);
    order_.resize(m);
    for (std::size_t a = 0; a < m; ++a) {
      auto& o = order_[a];
      for (std::size_t b = 0; b < m; ++b)
        if (b != a) o.push_back(b);
      std::sort(o.begin(), o.end(), [&](std::size_t x, std::size_t y) {
        const int c = cmp(dist_[a * m + x], dist_[a * m + y]);
        return c != 0 ? c < 0 : reps_[x] < reps_[y];
      });
    }
  }

  std::size_t number_of_points() const { return pts_.size(); }
  std::size_t number_of_sites() const { return reps_.size(); }
  std::size_t dimension() const { return pts_.empty() ? 0 : pts_.front().size(); }
  const Points& points() const { return pts_; }
  /// representatives, ascending
  const std::vector<std::size_t>& representatives() const { return reps_; }
  /// the representative of input point i
  std::size_t site_of(std::size_t i) const { return site_[i]; }
  const std::vector<std::vector<std::size_t>>& duplicate_groups() const { return groups_; }

  /// exact squared distance between input points i and j
  const Q& squared_distance_between(std::size_t i, std::size_t j) const
  {
    static const Q zero(0);
    const std::size_t a = slot_[site_[i]], b = slot_[site_[j]];
    return a == b ? zero : dist_[a * reps_.size() + b];
  }

  /// the other sites of input point i (representatives), ordered by (exact D, index)
  std::vector<std::size_t> neighbor_order(std::size_t i) const
  {
    std::vector<std::size_t> out;
    for (std::size_t b : order_[slot_[site_[i]]]) out.push_back(reps_[b]);
    return out;
  }

  /// r_p^2 of input point i: squared distance to its r-th nearest other site
  Q squared_radius(std::size_t i, std::size_t r) const { return squared_distance_between(i, radius_witness(i, r)); }

  /// the r-th entry of i's neighbour order
  std::size_t radius_witness(std::size_t i, std::size_t r) const
  {
    require_rank(r, "r");
    return reps_[order_[slot_[site_[i]]][r - 1]];
  }

  /// Edges pq of the r-SIG: d(p,q) <= r_p + r_q (strict: <).
  Edges sphere_of_influence_graph(std::size_t r, bool strict) const
  {
    require_rank(r, "r");
    const std::size_t m = reps_.size();
    std::vector<Q> rad(m);
    for (std::size_t a = 0; a < m; ++a) rad[a] = squared_radius(reps_[a], r);
    Edges out;
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b)
        if (sphere_of_influence_test(dist_[a * m + b], rad[a], rad[b], strict)) out.emplace_back(reps_[a], reps_[b]);
    return out; // reps_ ascending, so already sorted
  }

  /// Edges pq of the unit disk graph: D(p,q) <= R^2 (strict: <).
  Edges unit_disk_graph(const Q& squared_radius, bool strict) const
  {
    const std::size_t m = reps_.size();
    Edges out;
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b)
        if (unit_disk_test(dist_[a * m + b], squared_radius, strict)) out.emplace_back(reps_[a], reps_[b]);
    return out;
  }

  /// The k nearest other sites of every input point (duplicates share their site's row).
  std::vector<std::vector<std::size_t>> k_nearest_neighbors(std::size_t k) const
  {
    require_rank(k, "k");
    std::vector<std::vector<std::size_t>> rows(pts_.size());
    for (std::size_t i = 0; i < pts_.size(); ++i) {
      const auto& o = order_[slot_[site_[i]]];
      for (std::size_t j = 0; j < k; ++j) rows[i].push_back(reps_[o[j]]);
    }
    return rows;
  }

  /// The k nearest centroid neighbours of every input point, in the order chosen (duplicates
  /// share their site's row); see `centroid_neighbors_of()`.
  std::vector<std::vector<std::size_t>> nearest_centroid_neighbors(std::size_t k) const
  {
    require_rank(k, "k");
    Points sites;
    for (std::size_t r : reps_) sites.push_back(pts_[r]);
    std::vector<std::vector<std::size_t>> by_slot(reps_.size());
    for (std::size_t a = 0; a < reps_.size(); ++a)
      for (std::size_t b : centroid_neighbors_of(sites, a, k)) by_slot[a].push_back(reps_[b]);
    std::vector<std::vector<std::size_t>> rows(pts_.size());
    for (std::size_t i = 0; i < pts_.size(); ++i) rows[i] = by_slot[slot_[site_[i]]];
    return rows;
  }

  /// symmetric: q in N(p) or p in N(q); mutual: both. Between representatives only.
  Edges k_nearest_neighbor_graph(std::size_t k, Knn_kind kind) const
  {
    const auto rows = k_nearest_neighbors(k);
    auto in = [&](std::size_t p, std::size_t q) {
      return std::find(rows[p].begin(), rows[p].end(), q) != rows[p].end();
    };
    Edges out;
    for (std::size_t a = 0; a < reps_.size(); ++a)
      for (std::size_t b = a + 1; b < reps_.size(); ++b) {
        const std::size_t p = reps_[a], q = reps_[b];
        const bool pq = in(p, q), qp = in(q, p);
        if (kind == Knn_kind::symmetric ? (pq || qp) : (pq && qp)) out.emplace_back(p, q);
      }
    return out;
  }

  /// exact squared lengths of the given edges (of input indices)
  std::vector<Q> squared_lengths(const Edges& edges) const
  {
    std::vector<Q> out;
    for (const Edge& e : edges) out.push_back(squared_distance_between(e.first, e.second));
    return out;
  }

  /// distinct squared distances between sites, ascending
  std::vector<Q> distinct_squared_distances() const
  {
    std::vector<Q> v;
    const std::size_t m = reps_.size();
    for (std::size_t a = 0; a < m; ++a)
      for (std::size_t b = a + 1; b < m; ++b) v.push_back(dist_[a * m + b]);
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
    return v;
  }

private:
  // A rank must be in 1 .. sites-1: the library reports such input as invalid, and
  // the oracle refuses it too, so a test can assert the library throws exactly then.
  void require_rank(std::size_t r, const char* name) const
  {
    if (r == 0 || r >= reps_.size())
      throw std::invalid_argument(std::string("influence oracle: ") + name + " must be in 1 .. sites-1");
  }

  Points pts_;
  std::vector<std::size_t> site_;                  // input index -> representative
  std::vector<std::size_t> reps_;                  // representatives ascending
  std::vector<std::size_t> slot_;                  // representative -> position in reps_
  std::vector<std::vector<std::size_t>> groups_;   // duplicate groups
  std::vector<Q> dist_;                            // m x m squared distances between sites
  std::vector<std::vector<std::size_t>> order_;    // per site: other sites by (D, index), as slots
};

// ---------------------------------------------------------------------------
// Large inputs: one site against all points
// ---------------------------------------------------------------------------
//
// For inputs of many thousands of distinct points the quadratic oracle above is too
// expensive, but single sites can be checked against all points in O(n) exact
// operations each. The points must be pairwise distinct (checked by the caller).

// Squared distances from point i to every point (entry i is 0).
inline std::vector<Q> squared_distances_from(const Points& pts, std::size_t i)
{
  std::vector<Q> d(pts.size());
  for (std::size_t j = 0; j < pts.size(); ++j) d[j] = (j == i) ? Q(0) : squared_distance(pts[i], pts[j]);
  return d;
}

// The other points ordered by (exact D, index), first k only.
inline std::vector<std::size_t> nearest_from_row(const std::vector<Q>& row, std::size_t i, std::size_t k)
{
  std::vector<std::size_t> idx;
  for (std::size_t j = 0; j < row.size(); ++j)
    if (j != i) idx.push_back(j);
  k = std::min(k, idx.size());
  std::partial_sort(idx.begin(), idx.begin() + std::ptrdiff_t(k), idx.end(), [&](std::size_t a, std::size_t b) {
    const int c = cmp(row[a], row[b]);
    return c != 0 ? c < 0 : a < b;
  });
  idx.resize(k);
  return idx;
}

// r_p^2 of every point of a large set of distinct double points, exactly. A
// quadratic scan in double precision finds, per point, t = the r-th smallest computed
// squared distance. Each computed D has relative error below 8u (u = 2^-53: one
// rounding per difference, square and sum in up to 8 dimensions, no overflow or
// underflow for coordinates of ordinary magnitude), so every point whose true D is at
// most the true r-th smallest has computed D <= t (1 + 20u) / (1 - 20u), which the
// margin 1e-12 covers; those candidates are ranked exactly.
template <std::size_t D>
std::vector<Q> filtered_squared_radii(const std::vector<std::array<double, D>>& in, const Points& exact,
                                      std::size_t r)
{
  const std::size_t n = in.size();
  std::vector<Q> out(n);
  std::vector<double> best; // the r smallest computed D so far, ascending
  std::vector<Q> cand;
  for (std::size_t i = 0; i < n; ++i) {
    best.assign(r, std::numeric_limits<double>::infinity());
    const auto& p = in[i];
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      double s = 0;
      for (std::size_t k = 0; k < D; ++k) {
        const double d = p[k] - in[j][k];
        s += d * d;
      }
      if (s < best.back()) {
        std::size_t pos = r - 1;
        while (pos > 0 && best[pos - 1] > s) {
          best[pos] = best[pos - 1];
          --pos;
        }
        best[pos] = s;
      }
    }
    const double t = best.back() * (1 + 1e-12);
    cand.clear();
    for (std::size_t j = 0; j < n; ++j) {
      if (j == i) continue;
      double s = 0;
      for (std::size_t k = 0; k < D; ++k) {
        const double d = p[k] - in[j][k];
        s += d * d;
      }
      if (s <= t) cand.push_back(squared_distance(exact[i], exact[j]));
    }
    if (cand.size() < r) throw std::logic_error("filtered_squared_radii: filter lost candidates");
    std::nth_element(cand.begin(), cand.begin() + std::ptrdiff_t(r - 1), cand.end());
    out[i] = cand[r - 1];
  }
  return out;
}

} // namespace pg_influence_oracle

#endif // PG_ORACLE_INFLUENCE_ORACLE_H
