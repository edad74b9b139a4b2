// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_LUNE_GRAPHS_D_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_LUNE_GRAPHS_D_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Neighborhood.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Approximate_frame.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Edge_sorting.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Exact_coordinates.h>
#include <CGAL/Proximity_graphs/internal/metric/Point_kd_tree.h>
#include <CGAL/Proximity_graphs/internal/metric/Relative_sites.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Exact_kruskal.h>
#include <CGAL/Proximity_graphs/internal/platform/parallel.h>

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
// each site p, the other sites are visited nearest first (with a kd-tree, or by buckets of
// distance where the tree would visit most sites anyway); each site found becomes
// an eliminator, and every later site, or kd-tree box, lying in some H(p,q) is discarded without
// further test (the half-space elimination heuristic, made exact; manual, section "Gabriel Graph,
// β-Skeletons and EMST in Higher Dimensions"): a point or a box is discarded only when the
// approximate test is beyond its error bound, else the exact predicate decides for points and
// boxes are kept. The sites that survive are candidates; each
// candidate pr with p before r is confirmed against every site that can lie in its diametral ball
// (stopping at the first inside): those are nearer to p than r, so when no kd-tree box that near
// was skipped they are all among the sites visited, else the ball is searched with the kd-tree.
// Any site can serve as eliminator, whether or not it is itself a neighbour of p, so the order of
// the visit changes only the speed, and so does leaving out a site whose edge to p is already
// known from its own computation (gabriel_of() has the details).
//
// beta > 1 (RNG: beta = 2): the skeleton is a subgraph of the closed Gabriel graph on any input
// (manual, section "Inclusions Between the Graphs"), so its candidates are those edges, each
// confirmed by an exact search of its lune, which lies in the ball centred at the midpoint of
// radius |pq| sqrt(2 beta - 1) / 2.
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
    tree_ = Point_kd_tree::of_points(d_, m, approximate);
    input_index_.resize(m);
    for(std::size_t j = 0; j < m; ++j) input_index_[j] = site_input[tree_->order()[j]];
    // Bound of the error of an approximate dot product (a - b).(c - d) of mapped coordinates: each
    // difference is off by at most 2 e (e the coordinate error) plus its rounding.
    e_ = frame_.coordinate_error * (1 + 1e-10);
    const double c = 2 * e_ + Approximate_frame::unit; // see Relative_sites::ball_sign()
    ball_factors_.coordinate = 1.01 * c;
    ball_factors_.absolute = 1.01 * 2 * d_ * c * c + 1e-300;
    ball_factors_.relative = 1.01 * 2 * (d_ + 2) * Approximate_frame::unit;
    ball_factors_.float_relative = 1.01 * (d_ + 4) * std::ldexp(1.0, -24);
    ball_factors_.float_absolute = d_ * std::ldexp(1.0, -120);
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
    std::vector<Kruskal_item<Id>> items;
    items.reserve(candidates.size());
    for(const Local_edge& c : candidates) {
      std::size_t i = input_index_[c.first], j = input_index_[c.second];
      Id a = c.first, b = c.second;
      if(j < i) { std::swap(i, j); std::swap(a, b); }
      items.push_back({frame_.squared_distance(point(a), point(b)), i, j, a, b});
    }
    std::vector<Edge> tree = exact_kruskal(
      std::move(items), size(), [&](double w1, double w2) { return frame_.may_be_reordered(w1, w2); },
      [&](const Kruskal_item<Id>& x, const Kruskal_item<Id>& y) { return exact_->compare_lengths(x.i, x.j, y.i, y.j); });
    std::sort(tree.begin(), tree.end());
    return tree;
  }

private:
  const double* point(std::size_t position) const { return tree_->point(position); }
  std::size_t at(std::size_t position) const { return input_index_[position]; }

  // Whether site v (entry i of `vv`) removes the edge pr, r the target, under the policy, where
  // the float filter of Relative_sites could not tell: the double evaluation, then the exact
  // predicate.
  bool kills_gabriel(std::size_t p, const Relative_sites& vv, std::size_t i, const Relative_sites::Target& r,
                     Neighborhood policy) const
  {
    if(vv.site(i) == r.site) return false; // r itself, on the sphere
    const int a = vv.ball_sign(i, r);
    if(a != 0) return a < 0;
    const Sign s = exact_->diametral_ball_sign(at(p), at(r.site), at(vv.site(i)));
    return s == NEGATIVE || (s == ZERO && policy == Neighborhood::closed);
  }

  // An entry of `vv` in [begin, end) that removes the edge pr, r the target, or end (see
  // Relative_sites::first_inside()).
  std::size_t first_killer(std::size_t p, const Relative_sites& vv, std::size_t begin, std::size_t end,
                           const Relative_sites::Target& r, Neighborhood policy) const
  {
    return vv.first_inside(r, begin, end, [&](std::size_t i) { return kills_gabriel(p, vv, i, r, policy); });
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
    Relative_sites eliminators;                 // the candidates of p, in the order they were found
    struct Visited
    {
      Id site;
      double norm2;          // squared distance to p
      const float* b;        // r - p in float (visit_by_distance()), or null
      double l1;             // |r - p|_1 where b is not null
    };
    std::vector<Visited> visited;               // each site met
    std::vector<std::size_t> survivors;         // entries of `eliminators`: those r > p left for step 3
    std::vector<double> centre;
    std::vector<char> is_eliminator;            // by position, all 0 between two calls
    std::vector<std::size_t> bucket;            // where each bucket of `near` begins
    std::vector<Id> sorted;                     // entries of `visited`
    Relative_sites near;                        // the other sites within the cut, by bucket of distance
    Relative_sites::Target target;
    std::vector<double> distance;               // visit_by_distance(): by position
    std::vector<Id> by_distance;                // the sites in the order of the visit
    std::vector<float> relative;                // their r - p in float, in that order
    std::vector<double> l1;                     // their |r - p|_1, in that order
    std::vector<std::size_t> count;
    bool visit_all = false;                     // visit by visit_by_distance(), not with the kd-tree
    double visit_scale = 0;                     // of the buckets of visit_by_distance()
    std::vector<Id> found;                      // the neighbours r > p
    std::vector<char> is_below;                 // by position: known neighbours r < p; 0 between calls
  };

  // What the sites computed before p by the same call of gabriel_local()'s loop (the sites
  // [begin, p)) tell about p: `below[p - begin]` lists those of them that are its neighbours, so
  // another site of that range is not one. Each call computes its range in increasing order; on
  // one thread that is every site, so each edge is tested from one side only.
  struct Known_neighbours
  {
    std::size_t begin, end;
    std::vector<std::vector<Id>> below;

    Known_neighbours(std::size_t b, std::size_t e) : begin(b), end(e), below(e - b) {}
    bool known(std::size_t r, std::size_t p) const { return r >= begin && r < p; }
    // p's neighbours r > p, for the sites r that come later in the range
    void publish(std::size_t p, const std::vector<Id>& above)
    {
      for(const Id r : above)
        if(r < end) below[r - begin].push_back(Id(p));
      std::vector<Id>().swap(below[p - begin]);
    }
  };

  // The bucket of visit_by_distance() of a squared distance s (sites are visited by increasing
  // bucket); Relative_sites::make_target() computes the same squared distances
  // (squared_distance_of(), as frame_.squared_distance()).
  static std::size_t visit_bucket(const Gabriel_scratch& g, double s)
  {
    return (std::min)(visit_buckets - 1, std::size_t(s * g.visit_scale));
  }

  // Calls visit(target) for every site r but p, roughly nearest first: by buckets of squared
  // distance (the order changes only the speed of gabriel_of()). In high dimensions the kd-tree
  // can skip almost no box, and computing every distance once costs less than its traversal. The
  // float vectors r - p are written in the order of the visit, which then reads memory in
  // sequence rather than at random.
  template <class Visit>
  void visit_by_distance(std::size_t p, Gabriel_scratch& g, const Visit& visit) const
  {
    const std::size_t n = size(), nb = visit_buckets, d = std::size_t(d_);
    const double* x = point(p);
    g.distance.resize(n);
    double largest = 0;
    for(std::size_t r = 0; r < n; ++r) {
      g.distance[r] = frame_.squared_distance(point(r), x); // squared_distance_of(), as make_target()
      largest = (std::max)(largest, g.distance[r]);
    }
    g.visit_scale = largest > 0 ? double(nb) / largest : 0.0;
    g.count.assign(nb + 1, 0);
    for(std::size_t r = 0; r < n; ++r) ++g.count[visit_bucket(g, g.distance[r]) + 1];
    for(std::size_t b = 0; b < nb; ++b) g.count[b + 1] += g.count[b];
    g.by_distance.resize(n);
    g.relative.resize(n * d);
    g.l1.resize(n);
    for(std::size_t r = 0; r < n; ++r) {
      const std::size_t slot = g.count[visit_bucket(g, g.distance[r])]++;
      g.l1[slot] = Relative_sites::float_difference(point(r), x, d_, g.relative.data() + slot * d);
      g.by_distance[slot] = Id(r);
    }
    for(std::size_t slot = 0; slot < n; ++slot) {
      const Id r = g.by_distance[slot];
      if(r == p) continue;
      Relative_sites::set_target(r, g.relative.data() + slot * d, g.distance[r], g.l1[slot], point(r), x, g.target);
      visit(g.target);
    }
  }

  // The box tests, which only save time: each box is tested against the first `box_tests`
  // eliminators (the nearest ones), and the tests stop for a site p when more than
  // box_trials + box_reward * (boxes skipped) boxes have been tested. In high dimensions boxes are
  // seldom beyond any hyperplane, and testing them would cost more than visiting them.
  static constexpr std::size_t box_tests = 32, box_trials = 256, box_reward = 4;
  static constexpr std::size_t buckets = 256;
  static constexpr int visit_all_dimension = 8;
  static constexpr std::size_t visit_buckets = 1024;

  // The Gabriel neighbours r > p of p, into g.found (find_gabriel_neighbours()), then made known
  // to the later sites of the range.
  //
  // 1. The other sites are visited nearest first (kd-tree or visit_by_distance()); each site r is
  //    tested against the eliminators (the candidates found so far) and becomes one if none
  //    removes pr; a site r < p whose edge to p is known (Known_neighbours) is an eliminator or
  //    left out without that test. With the kd-tree, a box beyond the hyperplane of an
  //    eliminator q (min over the box of (y - q).(q - p) > 0, with a margin for the rounding)
  //    holds no candidate and is skipped.
  // 2. Each candidate r > p is tested against the eliminators added after it (those added before
  //    were tested in 1); visited by buckets of distance, only those of the buckets up to its cut.
  // 3. A site v that removes pr is strictly inside the ball of diameter pr, so |pv| < |pr|: its
  //    approximate squared distance to p is within the cut of r (frame_.squared_cut() bounds the
  //    error of the approximate distances). When the cut of a surviving candidate r is below the
  //    distance of every skipped box, all sites within it were visited: those that are not
  //    eliminators (which were tested in 1 and 2) are tested, taken from buckets of distance so
  //    that only those within the cut are read. Otherwise the diametral ball of pr is searched with
  //    the kd-tree. pr is an edge when no site removes it.
  // The tests of one r against many sites run in blocks (Relative_sites::first_inside()), without
  // the early exit a test by test loop would have inside a block; sites beyond the cut are tested
  // too, which cannot change an answer. Every test is exact (the float or double filter when its
  // bound decides, else the exact predicate), so the edges do not depend on the order of the
  // visit nor on which edges are known: the parallel code path gives the same edges. The cost
  // is dominated by step 1: about c^2 / 2 tests for c candidates, which in high dimensions are
  // little more than the Gabriel neighbours.
  void gabriel_of(std::size_t p, Neighborhood policy, Gabriel_scratch& g, Known_neighbours& known,
                  std::vector<Id>& above) const
  {
    g.found.clear();
    g.is_below.resize(size(), 0);
    for(const Id r : known.below[p - known.begin]) g.is_below[r] = 1;
    find_gabriel_neighbours(p, policy, g, known);
    for(const Id r : known.below[p - known.begin]) g.is_below[r] = 0;
    known.publish(p, g.found);
    above = g.found;
    std::sort(above.begin(), above.end());
  }

  void find_gabriel_neighbours(std::size_t p, Neighborhood policy, Gabriel_scratch& g, const Known_neighbours& known) const
  {
    const double* x = point(p);
    Relative_sites& el = g.eliminators;
    el.reset(d_, ball_factors_, x);
    g.visited.clear();
    // a lower bound of the approximate squared distance to p of the sites in the skipped boxes
    double unvisited = std::numeric_limits<double>::infinity();
    bool any_after_p = false;
    std::size_t boxes_tested = 0, boxes_skipped = 0;
    const auto skip = [&](const double* lo, const double* hi) {
      if(boxes_tested > box_trials + box_reward * boxes_skipped) return false;
      ++boxes_tested;
      for(std::size_t e = 0; e < el.size() && e < box_tests; ++e) {
        const double* y = point(el.site(e));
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
    const auto visit = [&](const Relative_sites::Target& t) {
      // r becomes an eliminator unless one removes pr
      const std::size_t r = t.site;
      g.visited.push_back({Id(r), t.norm2, g.visit_all ? t.b : nullptr, t.l1});
      // Most sites are removed by the first block of eliminators (the nearest ones). For a site
      // r < p that survives it, the computation of r may already have told whether pr is an
      // edge: if so, r is an eliminator (a neighbour) untested.
      const std::size_t head = (std::min)(el.size(), Relative_sites::lanes);
      std::size_t e = first_killer(p, el, 0, head, t, policy);
      const bool is_known = e == head && known.known(r, p);
      // A known non-neighbour is left out, except with the kd-tree: its box tests need all the
      // eliminators they can get, and tested the site may become one.
      if(is_known && !g.is_below[r] && g.visit_all) return;
      if(e == head && !(is_known && g.is_below[r])) e = first_killer(p, el, head, el.size(), t, policy);
      if(e == el.size()) {
        el.push(t);
        any_after_p = any_after_p || r > p;
      }
    };
    if(g.visit_all) visit_by_distance(p, g, visit);
    else
      tree_->nearest_first(x, skip, [&](std::size_t begin_leaf, std::size_t end_leaf) {
        for(std::size_t r = begin_leaf; r < end_leaf; ++r)
          if(r != p) {
            el.make_target(Id(r), point(r), x, g.target);
            visit(g.target);
          }
      });
    if(!any_after_p) return;

    const std::size_t m = el.size();
    const Relative_sites& candidates = el; // in the order of the visit

    // the candidates r > p that no later eliminator removes; the largest cut of those that can be
    // decided from the visited sites
    g.survivors.clear();
    double cut = 0;
    for(std::size_t j = 0; j < m; ++j) {
      if(candidates.site(j) < p) continue;
      const double cut_r = frame_.squared_cut(candidates.norm2(j));
      // visited by buckets of distance: the eliminators after the bucket of the cut are beyond it
      std::size_t end = m;
      if(g.visit_all) {
        const std::size_t last_bucket = visit_bucket(g, cut_r);
        for(std::size_t lo = j + 1; lo < end;) {
          const std::size_t mid = lo + (end - lo) / 2;
          if(visit_bucket(g, candidates.norm2(mid)) <= last_bucket) lo = mid + 1;
          else end = mid;
        }
      }
      candidates.make_target(j, g.target);
      if(first_killer(p, candidates, j + 1, end, g.target, policy) < end) continue;
      g.survivors.push_back(j);
      if(cut_r < unvisited) cut = (std::max)(cut, cut_r);
    }
    if(g.survivors.empty()) return;
    // counting sort of the other visited sites within the cut by bucket of squared distance
    g.is_eliminator.resize(size(), 0);
    for(std::size_t e = 0; e < m; ++e) g.is_eliminator[el.site(e)] = 1;
    const double scale = cut > 0 ? double(buckets) / cut : 0.0;
    const auto bucket_of = [&](double s) { return (std::min)(buckets - 1, std::size_t(s * scale)); };
    const auto is_near = [&](const typename Gabriel_scratch::Visited& v) {
      return v.norm2 <= cut && !g.is_eliminator[v.site];
    };
    g.bucket.assign(buckets + 1, 0);
    for(const auto& v : g.visited)
      if(is_near(v)) ++g.bucket[bucket_of(v.norm2) + 1];
    for(std::size_t b = 0; b < buckets; ++b) g.bucket[b + 1] += g.bucket[b];
    g.sorted.resize(g.bucket[buckets]);
    for(std::size_t k = 0; k < g.visited.size(); ++k)
      if(is_near(g.visited[k])) g.sorted[g.bucket[bucket_of(g.visited[k].norm2)]++] = Id(k);
    for(std::size_t b = buckets; b > 0; --b) g.bucket[b] = g.bucket[b - 1]; // back to the starts
    g.bucket[0] = 0;
    for(std::size_t e = 0; e < m; ++e) g.is_eliminator[el.site(e)] = 0;
    g.near.reset(d_, ball_factors_, x);
    for(const Id k : g.sorted) {
      const auto& v = g.visited[k];
      // the float vector of the visit, if it kept one, rather than reading the site again
      if(v.b) Relative_sites::set_target(v.site, v.b, v.norm2, v.l1, point(v.site), x, g.target);
      else g.near.make_target(v.site, point(v.site), x, g.target);
      g.near.push(g.target);
    }

    std::size_t last = 0; // the site of `near` that removed the last edge, tried first
    for(const std::size_t j : g.survivors) {
      const Id r = candidates.site(j);
      const double cut_r = frame_.squared_cut(candidates.norm2(j));
      if(!(cut_r < unvisited)) {
        // sites of skipped boxes may be in the ball: search it
        if(gabriel_ball_is_empty(p, r, policy, g.centre)) g.found.push_back(r);
        continue;
      }
      // every site within the cut of r was visited, and every eliminator tested
      const std::size_t end = g.bucket[bucket_of(cut_r) + 1];
      candidates.make_target(j, g.target);
      bool removed = last < end && first_killer(p, g.near, last, last + 1, g.target, policy) == last;
      if(!removed) {
        const std::size_t i = first_killer(p, g.near, 0, end, g.target, policy);
        removed = i < end;
        if(removed) last = i;
      }
      if(!removed) g.found.push_back(r);
    }
  }

  // The Gabriel edges pr with p < r (positions).
  // Whether gabriel_of() should visit every site by distance rather than with the kd-tree: from
  // visit_all_dimension dimensions on, when the tree visits more than half of the sites for a
  // sample of them (uniform data; data near a low-dimensional subspace keeps the tree).
  bool kd_tree_visits_most(Neighborhood policy) const
  {
    if(d_ < visit_all_dimension || size() < 64) return false;
    Gabriel_scratch g;
    std::vector<Id> above;
    std::size_t visited = 0;
    const std::size_t samples = 16;
    for(std::size_t k = 0; k < samples; ++k) {
      const std::size_t p = k * (size() / samples);
      Known_neighbours alone(p, p + 1);
      gabriel_of(p, policy, g, alone, above);
      visited += g.visited.size();
    }
    return visited > samples * size() / 2;
  }

  std::vector<Local_edge> gabriel_local(Neighborhood policy) const
  {
    const bool visit_all = kd_tree_visits_most(policy);
    std::vector<std::vector<Id>> above(size());
    for_each_chunk<ConcurrencyTag>(size(), [&](std::size_t begin, std::size_t end) {
      Gabriel_scratch scratch;
      scratch.visit_all = visit_all;
      Known_neighbours known(begin, end);
      for(std::size_t p = begin; p < end; ++p) gabriel_of(p, policy, scratch, known, above[p]);
    });
    std::vector<Local_edge> edges;
    for(std::size_t p = 0; p < size(); ++p)
      for(const Id r : above[p]) edges.emplace_back(Id(p), r);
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
  Ball_filter_factors ball_factors_;
  std::vector<std::size_t> input_index_;
  std::unique_ptr<Point_kd_tree> tree_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_LUNE_GRAPHS_D_H
