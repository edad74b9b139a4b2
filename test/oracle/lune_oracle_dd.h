// Exact brute-force lune graphs (Gabriel, relative neighbourhood graph, lune
// beta-skeleton) and the Euclidean minimum spanning tree in any dimension.
//
// Written from the definitions (manual, sections "Definitions" and "Neighbourhood
// Policies"), independently of the library.
// exact_oracle.h computes the same graphs from literal ball centres with rational
// coordinates; that costs O(D) rational operations per (pair, witness) and is too slow
// for thousands of inputs in 16 dimensions. This oracle reduces every ball test to the
// exact squared distances of the sites:
//
//  * the coordinates are brought to one common denominator L (the lcm of all their
//    denominators; a power of two for double input), so that the scaled squared
//    distances S(p,q) = L^2 |p-q|^2 are integers, computed once per pair;
//  * for a ball of centre c = a p + b q (a + b = 1) and squared radius rho |p-q|^2,
//    Stewart's identity  |v-c|^2 = a |v-p|^2 + b |v-q|^2 - a b |p-q|^2  gives
//        |v-c|^2 - rho |p-q|^2 = a S(v,p) + b S(v,q) - (a b + rho) S(p,q)   (over L^2),
//    which is one exact integer sign per (pair, witness, ball).
//
// The balls, from the definitions:
//    Gabriel:  c = (p+q)/2, rho = 1/4                  -> sign of S(v,p) + S(v,q) - S(p,q)
//    RNG:      c = p and c = q, rho = 1                -> signs of S(v,p) - S(p,q), S(v,q) - S(p,q)
//    beta:     c = (1-beta/2) p + (beta/2) q (and p, q swapped), rho = beta^2/4
//              -> with beta = s/t: signs of (2t-s) S(v,p) + s S(v,q) - s S(p,q) and the swap.
// An edge pq is killed by another site v inside every ball (open policy: all signs
// < 0; closed policy: all signs <= 0). The test file checks this oracle against
// exact_oracle.h, whose centres are computed literally, on a share of the inputs.
//
// Conventions as in exact_oracle.h: equal points are one site represented by the
// lowest input index, edges are pairs (i, j), i < j, of representatives, sorted; the
// minimum spanning tree is Kruskal's over (squared length, i, j), unique under that
// order.

#ifndef PG_ORACLE_LUNE_ORACLE_DD_H
#define PG_ORACLE_LUNE_ORACLE_DD_H

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <stdexcept>
#include <utility>
#include <vector>

namespace pg_lune_oracle_dd {

using Q = mpq_class;
using Z = mpz_class;
using Edge = std::pair<std::size_t, std::size_t>;
using Edges = std::vector<Edge>;
using Groups = std::vector<std::vector<std::size_t>>;

// Points of any dimension with rational coordinates.
using Rational_point = std::vector<Q>;
using Rational_points = std::vector<Rational_point>;

template <std::size_t D>
Rational_points from_doubles(const std::vector<std::array<double, D>>& in)
{
  Rational_points out(in.size(), Rational_point(D));
  for (std::size_t i = 0; i < in.size(); ++i)
    for (std::size_t k = 0; k < D; ++k) {
      if (!std::isfinite(in[i][k])) throw std::invalid_argument("lune oracle: non-finite coordinate");
      out[i][k] = Q(in[i][k]); // exact
    }
  return out;
}

template <std::size_t D>
Rational_points from_rationals(const std::vector<std::array<Q, D>>& in)
{
  Rational_points out(in.size(), Rational_point(D));
  for (std::size_t i = 0; i < in.size(); ++i)
    for (std::size_t k = 0; k < D; ++k) {
      out[i][k] = in[i][k];
      out[i][k].canonicalize();
    }
  return out;
}

// A ball of a pair (p, q), as the integer coefficients of its sign form
// A S(v,p) + B S(v,q) - C S(p,q).
struct Ball {
  Z A, B, C;
};

namespace detail {

// Integer coordinates X = L x with L the lcm of all denominators.
inline std::vector<std::vector<Z>> common_denominator(const Rational_points& pts, Z& L)
{
  L = 1;
  for (const auto& p : pts)
    for (const auto& x : p) mpz_lcm(L.get_mpz_t(), L.get_mpz_t(), x.get_den_mpz_t());
  std::vector<std::vector<Z>> X(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    X[i].resize(pts[i].size());
    for (std::size_t k = 0; k < pts[i].size(); ++k) {
      Z f = L / pts[i][k].get_den();
      X[i][k] = pts[i][k].get_num() * f;
    }
  }
  return X;
}

inline Z scaled_squared_distance(const std::vector<Z>& a, const std::vector<Z>& b)
{
  Z s = 0, d;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d = a[k] - b[k];
    mpz_addmul(s.get_mpz_t(), d.get_mpz_t(), d.get_mpz_t());
  }
  return s;
}

// Sign of A svp + B svq - C spq.
inline int ball_sign(const Ball& b, const Z& svp, const Z& svq, const Z& spq, Z& tmp)
{
  mpz_mul(tmp.get_mpz_t(), b.A.get_mpz_t(), svp.get_mpz_t());
  mpz_addmul(tmp.get_mpz_t(), b.B.get_mpz_t(), svq.get_mpz_t());
  mpz_submul(tmp.get_mpz_t(), b.C.get_mpz_t(), spq.get_mpz_t());
  return mpz_sgn(tmp.get_mpz_t());
}

// Does v kill pq: inside every ball (open: strictly; closed: or on the sphere)?
inline bool kills(const std::vector<Ball>& balls, bool closed, const Z& svp, const Z& svq, const Z& spq, Z& tmp)
{
  for (const Ball& b : balls) {
    const int s = ball_sign(b, svp, svq, spq, tmp);
    if (closed ? s > 0 : s >= 0) return false;
  }
  return true;
}

} // namespace detail

inline std::vector<Ball> gabriel_balls() { return {Ball{1, 1, 1}}; }

inline std::vector<Ball> rng_balls() { return {Ball{1, 0, 1}, Ball{0, 1, 1}}; }

// beta >= 1: the two balls of radius beta d / 2 centred at (1 - beta/2) p + (beta/2) q
// and at (1 - beta/2) q + (beta/2) p.
inline std::vector<Ball> beta_balls(Q beta)
{
  beta.canonicalize();
  if (beta < 1) throw std::invalid_argument("lune oracle: beta < 1");
  const Z s = beta.get_num(), t = beta.get_den();
  return {Ball{2 * t - s, s, s}, Ball{s, 2 * t - s, s}};
}

// Sites: representatives and duplicate groups, by exact equality of coordinates.
struct Sites {
  std::vector<std::size_t> representatives; // ascending
  std::vector<std::size_t> site_of;         // representative of every input index
  Groups duplicate_groups;                  // size >= 2, ascending, ordered by first index
};

inline Sites merge_duplicates(const Rational_points& pts)
{
  const std::size_t n = pts.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return pts[a] < pts[b]; }); // lexicographic
  Sites s;
  s.site_of.assign(n, 0);
  for (std::size_t k = 0; k < n;) {
    std::size_t m = k + 1;
    while (m < n && pts[order[m]] == pts[order[k]]) ++m;
    // order[k..m) are equal points in ascending index order (stable sort).
    for (std::size_t r = k; r < m; ++r) s.site_of[order[r]] = order[k];
    if (m - k >= 2) s.duplicate_groups.emplace_back(order.begin() + std::ptrdiff_t(k), order.begin() + std::ptrdiff_t(m));
    k = m;
  }
  for (std::size_t i = 0; i < n; ++i)
    if (s.site_of[i] == i) s.representatives.push_back(i);
  std::sort(s.duplicate_groups.begin(), s.duplicate_groups.end());
  return s;
}

// The oracle of one (small) point set: all scaled squared distances of the sites are
// computed once; every graph is then O(n^3) integer sign evaluations.
class Oracle {
public:
  explicit Oracle(const Rational_points& pts) : n_(pts.size())
  {
    for (const auto& p : pts)
      if (p.size() != (pts.empty() ? 0 : pts[0].size()))
        throw std::invalid_argument("lune oracle: points of different dimensions");
    sites_ = merge_duplicates(pts);
    const auto X = detail::common_denominator(pts, L_);
    const auto& r = sites_.representatives;
    m_ = r.size();
    S_.assign(m_ * m_, Z(0));
    for (std::size_t a = 0; a < m_; ++a)
      for (std::size_t b = a + 1; b < m_; ++b) S_[a * m_ + b] = S_[b * m_ + a] = detail::scaled_squared_distance(X[r[a]], X[r[b]]);
    rank_.assign(n_, std::size_t(-1));
    for (std::size_t a = 0; a < m_; ++a) rank_[r[a]] = a;
  }

  std::size_t number_of_points() const { return n_; }
  std::size_t number_of_sites() const { return m_; }
  const std::vector<std::size_t>& representatives() const { return sites_.representatives; }
  const Groups& duplicate_groups() const { return sites_.duplicate_groups; }
  std::size_t site_of(std::size_t i) const { return sites_.site_of[i]; }

  // Exact squared distance of two input points.
  Q squared_distance(std::size_t i, std::size_t j) const
  {
    const std::size_t a = rank_[site_of(i)], b = rank_[site_of(j)];
    if (a == b) return Q(0);
    Q q(S_[a * m_ + b], Z(L_ * L_));
    q.canonicalize();
    return q;
  }

  // The graph of the given balls and policy.
  Edges lune_graph(const std::vector<Ball>& balls, bool closed) const
  {
    Edges out;
    Z tmp;
    const auto& r = sites_.representatives;
    for (std::size_t a = 0; a < m_; ++a)
      for (std::size_t b = a + 1; b < m_; ++b) {
        const Z& spq = S(a, b);
        bool alive = true;
        for (std::size_t c = 0; c < m_ && alive; ++c) {
          if (c == a || c == b) continue;
          if (detail::kills(balls, closed, S(c, a), S(c, b), spq, tmp)) alive = false;
        }
        if (alive) out.emplace_back(r[a], r[b]);
      }
    return out; // representatives ascending, so already sorted
  }

  Edges gabriel(bool closed) const { return lune_graph(gabriel_balls(), closed); }
  Edges rng(bool closed) const { return lune_graph(rng_balls(), closed); }
  Edges beta_skeleton(const Q& beta, bool closed) const { return lune_graph(beta_balls(beta), closed); }

  // Kruskal over (squared length, i, j).
  Edges mst() const
  {
    std::vector<std::pair<std::size_t, std::size_t>> cand; // site ranks (a, b), a < b
    for (std::size_t a = 0; a < m_; ++a)
      for (std::size_t b = a + 1; b < m_; ++b) cand.emplace_back(a, b);
    // Ranks are ascending with the representatives' indices, so (rank a, rank b)
    // orders like (i, j).
    std::sort(cand.begin(), cand.end(), [&](const auto& x, const auto& y) {
      const int c = cmp(S(x.first, x.second), S(y.first, y.second));
      if (c != 0) return c < 0;
      return x < y;
    });
    std::vector<std::size_t> parent(m_);
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto find = [&](std::size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    Edges out;
    for (const auto& c : cand) {
      const std::size_t x = find(c.first), y = find(c.second);
      if (x == y) continue;
      parent[x] = y;
      out.emplace_back(sites_.representatives[c.first], sites_.representatives[c.second]);
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  // True iff the minimum spanning tree is unique (no tie decides it): for every pair
  // outside the tree, its length exceeds every edge on the tree path between its ends.
  bool mst_is_unique(const Edges& tree) const
  {
    std::vector<std::vector<std::size_t>> adj(m_);
    for (const Edge& e : tree) {
      adj[rank_[e.first]].push_back(rank_[e.second]);
      adj[rank_[e.second]].push_back(rank_[e.first]);
    }
    for (std::size_t a = 0; a < m_; ++a) {
      // best[b]: the largest edge on the tree path from a to b (depth-first search).
      std::vector<bool> seen(m_, false);
      std::vector<std::size_t> stack{a};
      seen[a] = true;
      std::vector<const Z*> best(m_, nullptr);
      while (!stack.empty()) {
        const std::size_t x = stack.back();
        stack.pop_back();
        for (std::size_t y : adj[x]) {
          if (seen[y]) continue;
          seen[y] = true;
          const Z* w = &S(x, y);
          best[y] = (best[x] == nullptr || cmp(*w, *best[x]) > 0) ? w : best[x];
          stack.push_back(y);
        }
      }
      for (std::size_t b = a + 1; b < m_; ++b) {
        if (best[b] == nullptr) continue; // not connected (cannot happen for a tree)
        const bool tree_edge = std::binary_search(tree.begin(), tree.end(),
                                                  Edge(sites_.representatives[a], sites_.representatives[b]));
        if (!tree_edge && cmp(S(a, b), *best[b]) == 0) return false;
      }
    }
    return true;
  }

  // Exact squared lengths of the edges, sorted (equal for two spanning trees iff both
  // are minimal, when one of them is).
  std::vector<Q> squared_lengths(const Edges& edges) const
  {
    std::vector<Q> out;
    for (const Edge& e : edges) out.push_back(squared_distance(e.first, e.second));
    std::sort(out.begin(), out.end());
    return out;
  }

  // Is `edges` a spanning tree of the sites (only representatives, acyclic, n_sites - 1 edges)?
  bool is_spanning_tree(const Edges& edges) const
  {
    if (edges.size() != (m_ == 0 ? 0 : m_ - 1)) return false;
    std::vector<std::size_t> parent(m_);
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto find = [&](std::size_t x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (const Edge& e : edges) {
      if (e.first >= n_ || e.second >= n_ || site_of(e.first) != e.first || site_of(e.second) != e.second)
        return false;
      const std::size_t x = find(rank_[e.first]), y = find(rank_[e.second]);
      if (x == y) return false;
      parent[x] = y;
    }
    return true;
  }

private:
  const Z& S(std::size_t a, std::size_t b) const { return S_[a * m_ + b]; }

  std::size_t n_ = 0, m_ = 0;
  Sites sites_;
  Z L_;
  std::vector<Z> S_;              // scaled squared distances of the sites, by rank
  std::vector<std::size_t> rank_; // rank of each representative among the sites
};

// Exact decisions for single pairs of a large point set (no O(n^2) table): the
// distances are computed on demand from the common-denominator coordinates. Used to
// spot-check graphs of inputs too large for Oracle.
class Pair_checker {
public:
  explicit Pair_checker(const Rational_points& pts) : sites_(merge_duplicates(pts))
  {
    X_ = detail::common_denominator(pts, L_);
  }

  const Sites& sites() const { return sites_; }

  // Is the pair of sites (i, j) (representatives, i != j) an edge of the graph?
  // On false, `witness` is a site that kills it.
  bool alive(const std::vector<Ball>& balls, bool closed, std::size_t i, std::size_t j, std::size_t* witness = nullptr) const
  {
    const Z spq = detail::scaled_squared_distance(X_[i], X_[j]);
    Z tmp;
    for (std::size_t v : sites_.representatives) {
      if (v == i || v == j) continue;
      if (detail::kills(balls, closed, detail::scaled_squared_distance(X_[v], X_[i]),
                        detail::scaled_squared_distance(X_[v], X_[j]), spq, tmp)) {
        if (witness) *witness = v;
        return false;
      }
    }
    return true;
  }

  Z scaled_squared_distance(std::size_t i, std::size_t j) const
  {
    return detail::scaled_squared_distance(X_[i], X_[j]);
  }

private:
  Sites sites_;
  Z L_;
  std::vector<std::vector<Z>> X_;
};

} // namespace pg_lune_oracle_dd

#endif // PG_ORACLE_LUNE_ORACLE_DD_H
