// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_LUNE_GRAPHS_D_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_LUNE_GRAPHS_D_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Neighborhood.h>
#include <CGAL/Proximity_graphs/internal/Approximate_frame.h>
#include <CGAL/Proximity_graphs/internal/Edge_sorting.h>
#include <CGAL/Proximity_graphs/internal/Exact_coordinates.h>
#include <CGAL/Proximity_graphs/internal/Point_kd_tree.h>
#include <CGAL/Proximity_graphs/internal/Union_find.h>
#include <CGAL/Proximity_graphs/internal/parallel.h>

#include <CGAL/enum.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The Gabriel graph, the beta-skeletons (beta >= 1) and the Euclidean minimum spanning tree of
// sites in any dimension, without a triangulation.
//
// Gabriel: every site q that is strictly inside the ball of diameter pr removes the edge pr
// (closed policy: also on its sphere). Equivalently, r lies in the open half-space
// H(p,q) = { x : (x - q).(q - p) > 0 } beyond the hyperplane through q orthogonal to pq. So, for
// each site p, the other sites are visited nearest first with a kd-tree; each site found becomes
// an eliminator, and every later site, or kd-tree box, lying in some H(p,q) is discarded without
// further test (the heuristic of the reference text's Algorithm 7.2, made exact: a point or a box
// is discarded only when the approximate test is beyond its error bound, else the exact
// predicate decides for points and boxes are kept). The sites that survive are candidates; each
// candidate pr with p before r is confirmed against every site that can lie in its diametral ball
// (stopping at the first inside): those are nearer to p than r, so when no kd-tree box that near
// was skipped they are all among the sites visited, else the ball is searched with the kd-tree.
// Any site can serve as eliminator, whether or not it is itself a neighbour of p, so the order of
// the visit changes only the speed (gabriel_of() has the details).
//
// beta > 1 (RNG: beta = 2): the skeleton is a subgraph of the closed Gabriel graph on any input
// (DESIGN §2), so its candidates are those edges, each confirmed by an exact search of its lune,
// which lies in the ball centred at the midpoint of radius |pq| sqrt(2 beta - 1) / 2.
//
// EMST: a subgraph of the open RNG; Kruskal's algorithm on its edges, lengths compared exactly,
// ties broken by the index pair.
template <class ConcurrencyTag, class FT>
class Lune_graphs_d
{
public:
  typedef std::uint32_t Id;
  typedef std::pair<Id, Id> Local_edge;

  // `exact` holds every input point (input order; it must outlive this object), the sites are
  // the input points `site_input`, `approximate(i, k)` the mapped coordinate k of site i.
  template <class Approximate>
  Lune_graphs_d(const Exact_coordinates<FT>& exact, const std::vector<std::size_t>& site_input,
                const Approximate_frame& frame, const Approximate& approximate)
    : exact_(&exact), frame_(frame), d_(frame.d)
  {
    const std::size_t m = site_input.size();
    std::vector<double> mapped(m * std::size_t(d_));
    for(std::size_t i = 0; i < m; ++i)
      for(int k = 0; k < d_; ++k) mapped[i * std::size_t(d_) + std::size_t(k)] = approximate(i, k);
    std::vector<Id> ids(m);
    for(std::size_t i = 0; i < m; ++i) ids[i] = Id(i);
    tree_ = std::make_unique<Point_kd_tree>(d_, mapped, ids);
    input_index_.resize(m);
    for(std::size_t j = 0; j < m; ++j) input_index_[j] = site_input[tree_->order()[j]];
    // Bound of the error of an approximate dot product (a - b).(c - d) of mapped coordinates: each
    // difference is off by at most 2 e (e the coordinate error) plus its rounding.
    e_ = frame_.coordinate_error * (1 + 1e-10);
    const double c = 2 * e_ + Approximate_frame::unit; // see ball_sign()
    ball_coordinate_ = 1.01 * c;
    ball_absolute_ = 1.01 * 2 * d_ * c * c + 1e-300;
    ball_relative_ = 1.01 * 2 * (d_ + 2) * Approximate_frame::unit;
    float_relative_ = 1.01 * (d_ + 4) * std::ldexp(1.0, -24);
    float_absolute_ = d_ * std::ldexp(1.0, -120);
  }

  std::size_t size() const { return input_index_.size(); }
  const std::vector<std::size_t>& input_index() const { return input_index_; }

  std::vector<Edge> gabriel(Neighborhood policy) const
  {
    return sorted_input_edges<ConcurrencyTag>(gabriel_local(policy), input_index_);
  }

  std::vector<Edge> lune_graph(const FT& beta, Neighborhood policy) const
  {
    return sorted_input_edges<ConcurrencyTag>(lune_local(beta, policy), input_index_);
  }

  std::vector<Edge> minimum_spanning_tree() const
  {
    std::vector<Local_edge> candidates = lune_local(FT(2), Neighborhood::open);
    struct Item { double w; std::size_t i, j; Id a, b; };
    std::vector<Item> items;
    items.reserve(candidates.size());
    for(const Local_edge& c : candidates) {
      std::size_t i = input_index_[c.first], j = input_index_[c.second];
      Id a = c.first, b = c.second;
      if(j < i) { std::swap(i, j); std::swap(a, b); }
      items.push_back({frame_.squared_distance(point(a), point(b)), i, j, a, b});
    }
    std::sort(items.begin(), items.end(), [](const Item& x, const Item& y) {
      return x.w != y.w ? x.w < y.w : std::make_pair(x.i, x.j) < std::make_pair(y.i, y.j);
    });
    // Runs of lengths that the rounding bound cannot order are sorted exactly.
    for(std::size_t k = 0; k < items.size();) {
      std::size_t end = k + 1;
      while(end < items.size() && frame_.may_be_reordered(items[end - 1].w, items[end].w)) ++end;
      if(end - k > 1)
        std::sort(items.begin() + std::ptrdiff_t(k), items.begin() + std::ptrdiff_t(end), [&](const Item& x, const Item& y) {
          const Comparison_result c = exact_->compare_lengths(x.i, x.j, y.i, y.j);
          return c != EQUAL ? c == SMALLER : std::make_pair(x.i, x.j) < std::make_pair(y.i, y.j);
        });
      k = end;
    }
    Union_find components(size());
    std::vector<Edge> tree;
    for(const Item& it : items)
      if(components.unite(it.a, it.b)) tree.emplace_back(it.i, it.j);
    std::sort(tree.begin(), tree.end());
    return tree;
  }

private:
  const double* point(std::size_t position) const { return tree_->point(position); }
  std::size_t at(std::size_t position) const { return input_index_[position]; }

  // Sites seen from one site p, relative to it: w = (mapped site) - (mapped p), computed once per
  // site and p, with |w|^2 (summed as squared_distance_of() sums, so that the frame's distance
  // bounds apply to it), |w| and the L1 norm of w, which the error bound of ball_sign() needs.
  struct Relative_sites
  {
    int d = 0, df = 0; // df: d rounded up to a multiple of 4, the stride of `f`
    std::vector<double> w, norm2, norm, l1;
    std::vector<float> f; // w rounded to float, padded with zeros: for the first filter
    std::vector<Id> site;

    void set_dimension(int dimension)
    {
      d = dimension;
      df = (d + 3) / 4 * 4;
    }
    std::size_t size() const { return site.size(); }
    const double* at(std::size_t i) const { return w.data() + i * std::size_t(d); }
    const float* at_float(std::size_t i) const { return f.data() + i * std::size_t(df); }
    void clear() { w.clear(); f.clear(); norm2.clear(); norm.clear(); l1.clear(); site.clear(); }
    void push(Id s, const double* y, const double* x)
    {
      double n2 = 0, l = 0;
      for(int k = 0; k < d; ++k) {
        const double t = y[k] - x[k];
        w.push_back(t);
        f.push_back(float(t));
        n2 += t * t;
        l += std::abs(t);
      }
      f.resize(f.size() + std::size_t(df - d), 0.0f);
      site.push_back(s);
      norm2.push_back(n2);
      norm.push_back(std::sqrt(n2));
      l1.push_back(l);
    }
    void pop()
    {
      w.resize(w.size() - std::size_t(d));
      f.resize(f.size() - std::size_t(df));
      site.pop_back();
      norm2.pop_back();
      norm.pop_back();
      l1.pop_back();
    }
    void swap_entries(std::size_t i, std::size_t j)
    {
      std::swap_ranges(w.begin() + std::ptrdiff_t(i * std::size_t(d)), w.begin() + std::ptrdiff_t((i + 1) * std::size_t(d)),
                       w.begin() + std::ptrdiff_t(j * std::size_t(d)));
      std::swap_ranges(f.begin() + std::ptrdiff_t(i * std::size_t(df)), f.begin() + std::ptrdiff_t((i + 1) * std::size_t(df)),
                       f.begin() + std::ptrdiff_t(j * std::size_t(df)));
      std::swap(site[i], site[j]);
      std::swap(norm2[i], norm2[j]);
      std::swap(norm[i], norm[j]);
      std::swap(l1[i], l1[j]);
    }
  };

  // The sign of (v-p).(v-r) = a.a - a.b, a = v - p and b = r - p (entries i of `va` and j of `vb`)
  // when an error bound decides it, else 0. The bound of the double evaluation (factors `ball_*_`,
  // set in the constructor):
  //  - each computed coordinate of a and b is within c = 2e + u of the true mapped difference
  //    (e the coordinate error, u = 2^-53 the rounding of the difference, which is at most 1), so
  //    the true value differs from a.(a - b) by at most c (|a|_1 + |a - b|_1) + c |a|_1 + 2 d c^2
  //    <= c (3 |a|_1 + |b|_1) + 2 d c^2;
  //  - a.a and a.b are sums of d products, each within d u / (1 - d u) times the sum of the
  //    absolute products, that is |a|^2 and |a| |b| at most; their difference adds a rounding u;
  //    all of this is below 2 (d + 2) u (|a|^2 + |a| |b|) with the roundings of |a|_1, |a|^2 and
  //    |a| themselves, and the factor 1.01 covers their products;
  //  - 1e-300 covers products that underflow.
  // A first filter computes a.b in float from a and b rounded to float: that adds at most
  // (d + 4) 2^-24 |a| |b| (two conversions, the products, the sums; `float_relative_`) and, for
  // conversions and products that underflow, d 2^-120 (`float_absolute_`). Only when that does not
  // decide is a.b computed in double.
  int ball_sign(const Relative_sites& va, std::size_t i, const Relative_sites& vb, std::size_t j) const
  {
    const double nn = va.norm[i] * vb.norm[j];
    const double bound = ball_coordinate_ * (3 * va.l1[i] + vb.l1[j]) + ball_absolute_ +
                         ball_relative_ * (va.norm2[i] + nn);
    {
      const float* a = va.at_float(i);
      const float* b = vb.at_float(j);
      // four partial sums (one SIMD register): the error bounds hold for any order of the sum
      float s0 = 0, s1 = 0, s2 = 0, s3 = 0;
      for(int k = 0; k < va.df; k += 4) {
        s0 += a[k] * b[k];
        s1 += a[k + 1] * b[k + 1];
        s2 += a[k + 2] * b[k + 2];
        s3 += a[k + 3] * b[k + 3];
      }
      const double s = va.norm2[i] - double((s0 + s1) + (s2 + s3));
      const double float_bound = bound + float_relative_ * nn + float_absolute_;
      if(s > float_bound) return 1;
      if(s < -float_bound) return -1;
    }
    const double* a = va.at(i);
    const double* b = vb.at(j);
    double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
    int k = 0;
    for(; k + 4 <= d_; k += 4) {
      s0 += a[k] * b[k];
      s1 += a[k + 1] * b[k + 1];
      s2 += a[k + 2] * b[k + 2];
      s3 += a[k + 3] * b[k + 3];
    }
    for(; k < d_; ++k) s0 += a[k] * b[k];
    const double s = va.norm2[i] - ((s0 + s1) + (s2 + s3));
    return s > bound ? 1 : (s < -bound ? -1 : 0);
  }

  // Whether site v (entry i of `vv`) removes the edge pr (r entry j of `vr`) under the policy.
  bool kills_gabriel(std::size_t p, const Relative_sites& vv, std::size_t i, const Relative_sites& vr, std::size_t j,
                     Neighborhood policy) const
  {
    const int a = ball_sign(vv, i, vr, j);
    if(a != 0) return a < 0;
    const Sign s = exact_->diametral_ball_sign(at(p), at(vr.site[j]), at(vv.site[i]));
    return s == NEGATIVE || (s == ZERO && policy == Neighborhood::closed);
  }

  // Sign of (a - b).(c - d) from the mapped coordinates when the error bound decides it, else 0
  // (undecided). The bound: each factor is off by at most 2e plus a rounding of its value, each
  // product and the sum add relative roundings.
  int approximate_dot_sign(const double* a, const double* b, const double* c, const double* d) const
  {
    double s = 0, magnitude = 0, spread = 0;
    for(int k = 0; k < d_; ++k) {
      const double x = a[k] - b[k], y = c[k] - d[k];
      s += x * y;
      magnitude += std::abs(x * y);
      spread += std::abs(x) + std::abs(y);
    }
    const double bound = (2.1 * e_ * spread + 5 * d_ * e_ * e_ + (d_ + 4) * 2 * Approximate_frame::unit * magnitude) * 1.01 +
                         1e-300;
    return s > bound ? 1 : (s < -bound ? -1 : 0);
  }

  // Whether no site removes the edge pr (Gabriel test), by an exact search of its diametral ball.
  bool gabriel_ball_is_empty(std::size_t p, std::size_t r, Neighborhood policy, std::vector<double>& centre) const
  {
    centre.resize(std::size_t(d_));
    for(int k = 0; k < d_; ++k) centre[std::size_t(k)] = (point(p)[k] + point(r)[k]) / 2;
    const double radius = frame_.upper(std::sqrt(frame_.squared_distance(point(p), point(r)))) / 2 +
                          2 * std::sqrt(double(d_)) * e_;
    const double bound = frame_.approximate_squared_bound(radius);
    return !tree_->any_in_ball(centre.data(), bound, [&](std::size_t v, double) {
      if(v == p || v == r) return false;
      const int a = approximate_dot_sign(point(v), point(p), point(v), point(r));
      if(a != 0) return a < 0;
      const Sign s = exact_->diametral_ball_sign(at(p), at(r), at(v));
      return s == NEGATIVE || (s == ZERO && policy == Neighborhood::closed);
    });
  }

  // Per-thread scratch of gabriel_of().
  struct Gabriel_scratch
  {
    Relative_sites eliminators;                 // the candidates of p, in move-to-front order
    std::vector<std::uint32_t> added;           // for each eliminator, when it was added
    std::vector<std::pair<Id, double>> visited; // each site met and its squared distance to p
    std::vector<std::size_t> survivors;         // the candidates r > p left for the last test
    std::vector<double> centre;
    std::vector<char> is_eliminator;            // by position, all 0 between two calls
    std::vector<std::size_t> bucket;            // where each bucket of `near` begins
    std::vector<Id> sorted;
    Relative_sites near;                        // the sites within the cut, by bucket of distance
  };

  // The box tests, which only save time: each box is tested against the first `box_tests`
  // eliminators (the last successful ones), and the tests stop for a site p when more than
  // box_trials + box_reward * (boxes skipped) boxes have been tested. In high dimensions boxes are
  // seldom beyond any hyperplane, and testing them would cost more than visiting them.
  static constexpr std::size_t box_tests = 32, box_trials = 256, box_reward = 4;
  static constexpr std::size_t buckets = 256;

  // The Gabriel edges pr with p < r, appended to `edges`.
  //
  // 1. The other sites are visited nearest first with the kd-tree; each site r is tested against
  //    the eliminators (the candidates found so far) and becomes one if none removes pr. A box
  //    beyond the hyperplane of an eliminator q (min over the box of (y - q).(q - p) > 0, with a
  //    margin for the rounding) holds no candidate and is skipped.
  // 2. A site v that removes pr is strictly inside the ball of diameter pr, so |pv| < |pr|: its
  //    approximate squared distance to p is within the cut of r (frame_.squared_cut() bounds the
  //    error of the approximate distances). Such an eliminator cannot remove pr, nor can any
  //    site beyond the cut, which saves the test. Each candidate r > p is tested against the
  //    eliminators added after it (those added before were tested in 1).
  // 3. When the cut of a surviving candidate r is below the distance of every skipped box, all
  //    sites within it were visited: they are tested (stopping at the first that removes pr),
  //    taken from buckets of distance so that only those within the cut are read. Otherwise the
  //    diametral ball of pr is searched with the kd-tree. pr is an edge when no site removes it.
  // Every test is exact (ball_sign() when its bound decides, else the exact predicate), so the
  // edges do not depend on the order of the visit, and each p is computed on its own: the
  // parallel code path gives the same edges.
  void gabriel_of(std::size_t p, Neighborhood policy, Gabriel_scratch& g, std::vector<Local_edge>& edges) const
  {
    Relative_sites& el = g.eliminators;
    el.set_dimension(d_);
    g.near.set_dimension(d_);
    el.clear();
    g.added.clear();
    g.visited.clear();
    const double* x = point(p);
    // a lower bound of the approximate squared distance to p of the sites in the skipped boxes
    double unvisited = std::numeric_limits<double>::infinity();
    bool any_after_p = false;
    std::size_t boxes_tested = 0, boxes_skipped = 0;
    const auto skip = [&](const double* lo, const double* hi) {
      if(boxes_tested > box_trials + box_reward * boxes_skipped) return false;
      ++boxes_tested;
      for(std::size_t e = 0; e < el.size() && e < box_tests; ++e) {
        const double* y = point(el.site[e]);
        double s = 0, spread = 0;
        for(int k = 0; k < d_; ++k) {
          const double wk = y[k] - x[k];
          s += (wk > 0 ? lo[k] - y[k] : hi[k] - y[k]) * wk;
          spread += std::abs(wk) + std::abs(hi[k] - lo[k]) + 1;
        }
        if(s > (2.1 * e_ * spread + (d_ + 4) * 4 * Approximate_frame::unit * spread) * 1.01 + 1e-300) {
          double b = 0;
          for(int k = 0; k < d_; ++k) {
            const double t = x[k] < lo[k] ? lo[k] - x[k] : (x[k] > hi[k] ? x[k] - hi[k] : 0.0);
            b += t * t;
          }
          // as Point_kd_tree: at most the squared distance computed for any point of the box
          unvisited = (std::min)(unvisited, b * (1 - 16 * std::numeric_limits<double>::epsilon()));
          ++boxes_skipped;
          return true;
        }
      }
      return false;
    };
    tree_->nearest_first(x, skip, [&](std::size_t begin_leaf, std::size_t end_leaf) {
      for(std::size_t r = begin_leaf; r < end_leaf; ++r) {
        if(r == p) continue;
        // r is appended to the eliminators, and removed again when an eliminator removes pr
        el.push(Id(r), point(r), x);
        const std::size_t j = el.size() - 1;
        g.visited.emplace_back(Id(r), el.norm2[j]);
        const double cut_r = frame_.squared_cut(el.norm2[j]);
        bool removed = false;
        for(std::size_t e = 0; e < j && !removed; ++e)
          if(el.norm2[e] <= cut_r && kills_gabriel(p, el, e, el, j, policy)) {
            removed = true;
            // the last successful eliminator first: it is likely to remove the next ones
            if(e > 0) {
              el.swap_entries(e, 0);
              std::swap(g.added[e], g.added[0]);
            }
          }
        if(removed) el.pop();
        else {
          g.added.push_back(std::uint32_t(j));
          any_after_p = any_after_p || r > p;
        }
      }
    });
    if(!any_after_p) return;

    // the candidates r > p that no later eliminator removes; the largest cut of those that can be
    // decided from the visited sites
    g.survivors.clear();
    double cut = 0;
    for(std::size_t j = 0; j < el.size(); ++j) {
      if(el.site[j] < p) continue;
      const double cut_r = frame_.squared_cut(el.norm2[j]);
      bool removed = false;
      for(std::size_t e = 0; e < el.size() && !removed; ++e)
        removed = g.added[e] > g.added[j] && el.norm2[e] <= cut_r && kills_gabriel(p, el, e, el, j, policy);
      if(removed) continue;
      g.survivors.push_back(j);
      if(cut_r < unvisited) cut = (std::max)(cut, cut_r);
    }
    if(g.survivors.empty()) return;
    // counting sort of the visited sites within the cut by bucket of squared distance
    const double scale = cut > 0 ? double(buckets) / cut : 0.0;
    const auto bucket_of = [&](double s) { return (std::min)(buckets - 1, std::size_t(s * scale)); };
    g.bucket.assign(buckets + 1, 0);
    for(const auto& v : g.visited)
      if(v.second <= cut) ++g.bucket[bucket_of(v.second) + 1];
    for(std::size_t b = 0; b < buckets; ++b) g.bucket[b + 1] += g.bucket[b];
    g.sorted.resize(g.bucket[buckets]);
    for(const auto& v : g.visited)
      if(v.second <= cut) g.sorted[g.bucket[bucket_of(v.second)]++] = v.first;
    for(std::size_t b = buckets; b > 0; --b) g.bucket[b] = g.bucket[b - 1]; // back to the starts
    g.bucket[0] = 0;
    g.near.clear();
    for(const Id v : g.sorted) g.near.push(v, point(v), x);
    g.is_eliminator.resize(size(), 0);
    for(std::size_t e = 0; e < el.size(); ++e) g.is_eliminator[el.site[e]] = 1;

    std::size_t last = 0; // the site of `near` that removed the last edge, tried first
    for(const std::size_t j : g.survivors) {
      const double cut_r = frame_.squared_cut(el.norm2[j]);
      if(!(cut_r < unvisited)) {
        // sites of skipped boxes may be in the ball: search it
        if(gabriel_ball_is_empty(p, el.site[j], policy, g.centre)) edges.emplace_back(Id(p), el.site[j]);
        continue;
      }
      // every site within the cut of r was visited, and every eliminator tested
      const std::size_t end = g.bucket[bucket_of(cut_r) + 1];
      const auto kills = [&](std::size_t i) {
        return g.near.norm2[i] <= cut_r && !g.is_eliminator[g.near.site[i]] && kills_gabriel(p, g.near, i, el, j, policy);
      };
      bool removed = last < end && kills(last);
      for(std::size_t i = 0; i < end && !removed; ++i)
        if(kills(i)) {
          removed = true;
          last = i;
        }
      if(!removed) edges.emplace_back(Id(p), el.site[j]);
    }
    for(std::size_t e = 0; e < el.size(); ++e) g.is_eliminator[el.site[e]] = 0;
  }

  // The Gabriel edges pr with p < r (positions).
  std::vector<Local_edge> gabriel_local(Neighborhood policy) const
  {
    std::vector<std::vector<Local_edge>> parts((size() + 255) / 256);
    for_each_chunk<ConcurrencyTag>(parts.size(), [&](std::size_t begin, std::size_t end) {
      Gabriel_scratch scratch;
      for(std::size_t c = begin; c < end; ++c)
        for(std::size_t p = c * 256; p < (std::min)(size(), (c + 1) * 256); ++p) gabriel_of(p, policy, scratch, parts[c]);
    });
    std::vector<Local_edge> edges;
    for(const auto& part : parts) edges.insert(edges.end(), part.begin(), part.end());
    return edges;
  }

  // The beta-skeleton edges, beta >= 1, as position pairs.
  std::vector<Local_edge> lune_local(const FT& beta, Neighborhood policy) const
  {
    if(beta == FT(1)) return gabriel_local(policy);
    const std::vector<Local_edge> candidates = gabriel_local(Neighborhood::closed);
    const double b = CGAL::to_interval(beta).second * (1 + 4 * Approximate_frame::unit);
    const double widening = std::sqrt(2 * b - 1) * (1 + 4 * Approximate_frame::unit);
    std::vector<char> keep(candidates.size(), 0);
    for_each_chunk<ConcurrencyTag>(candidates.size(), [&](std::size_t begin, std::size_t end) {
      std::vector<double> centre(static_cast<std::size_t>(d_));
      for(std::size_t e = begin; e < end; ++e) {
        const std::size_t p = candidates[e].first, q = candidates[e].second;
        for(int k = 0; k < d_; ++k) centre[std::size_t(k)] = (point(p)[k] + point(q)[k]) / 2;
        const double radius = frame_.upper(std::sqrt(frame_.squared_distance(point(p), point(q)))) / 2 * widening +
                              2 * std::sqrt(double(d_)) * e_;
        const bool occupied = tree_->any_in_ball(centre.data(), frame_.approximate_squared_bound(radius), [&](std::size_t v, double) {
          if(v == p || v == q) return false;
          const Bounded_side side = exact_->lune_side(at(p), at(q), at(v), beta);
          return side == ON_BOUNDED_SIDE || (side == ON_BOUNDARY && policy == Neighborhood::closed);
        });
        keep[e] = occupied ? 0 : 1;
      }
    });
    std::vector<Local_edge> edges;
    for(std::size_t e = 0; e < candidates.size(); ++e)
      if(keep[e]) edges.push_back(candidates[e]);
    return edges;
  }

  const Exact_coordinates<FT>* exact_;
  Approximate_frame frame_;
  int d_;
  double e_;
  double ball_coordinate_, ball_absolute_, ball_relative_, float_relative_, float_absolute_;
  std::vector<std::size_t> input_index_;
  std::unique_ptr<Point_kd_tree> tree_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_LUNE_GRAPHS_D_H
