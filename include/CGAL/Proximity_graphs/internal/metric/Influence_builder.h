// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_INFLUENCE_BUILDER_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_INFLUENCE_BUILDER_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Approximate_frame.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Edge_sorting.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Exact_coordinates.h>
#include <CGAL/Proximity_graphs/internal/platform/Memory_hints.h>
#include <CGAL/Proximity_graphs/internal/metric/Point_grid.h>
#include <CGAL/Proximity_graphs/internal/metric/Point_kd_tree.h>
#include <CGAL/Proximity_graphs/internal/metric/Sparse_grid.h>
#include <CGAL/Proximity_graphs/internal/platform/parallel.h>

#include <CGAL/assertions.h>
#include <CGAL/enum.h>

#include <algorithm>
#include <array>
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

// D(x,a) - D(x,c) = (a - c).((a - x) + (c - x)), D the squared distance, from mapped
// coordinates, with a bound on its error relative to |a - c| times the distances from x rather
// than to the squared distances themselves: when x is far from a and c, their distances from it
// agree to the last bit while this difference still tells them apart. Per coordinate, the two
// products are off by (a - c) 2u (|a - x| + |c - x|) plus their own rounding, the sum adds
// (d - 1) u of the terms' magnitude (u = 2^-53), and the coordinate errors e of the frame add
// 2e |(a - x) + (c - x)| + 4e |a - c| + 8e^2.
struct Distance_difference
{
  double value = 0, error = 0;

  Distance_difference(const Approximate_frame& frame, const double* x, const double* a, const double* c)
  {
    const int d = frame.d;
    const double e = frame.coordinate_error, u = Approximate_frame::unit;
    double magnitude = 0, input = 0;
    for(int k = 0; k < d; ++k) {
      const double w = a[k] - c[k], ap = a[k] - x[k], cp = c[k] - x[k], v = ap + cp;
      value += w * v;
      magnitude += std::abs(w) * (std::abs(ap) + std::abs(cp));
      input += 2 * e * std::abs(v) + 4 * e * std::abs(w) + 8 * e * e;
    }
    error = ((double(d) + 5) * u * 1.01 * magnitude + input * (1 + 4 * u) +
             8 * double(d) * std::numeric_limits<double>::denorm_min()) * (1 + 4 * u);
  }
};

// Collects the candidates for the k nearest neighbours of one point from approximate squared
// distances, keeping every point that can still be among the k nearest once rounding is accounted
// for, then orders them exactly. The k best so far are kept sorted (k is small); `cut()` is the
// largest approximate squared distance a candidate may have: infinite until k candidates are known,
// then derived from the k-th smallest through the error bound of the frame. Candidates beyond the
// k-th but within the cut (near-ties) are kept aside and decided exactly at the end.
template <class Exact>
class Knn_collector
{
public:
  typedef std::pair<double, std::uint32_t> Candidate;

  Knn_collector(const Approximate_frame& frame, const Exact& exact, std::size_t k)
    : frame_(frame), exact_(exact), k_(k), best_(k) {}

  void reset()
  {
    count_ = 0;
    aside_.clear();
    cut_ = std::numeric_limits<double>::infinity();
  }
  double cut() const { return cut_; }
  bool full() const { return count_ >= k_; }
  void tighten()
  {
    if(count_ >= k_) cut_ = frame_.squared_cut(best_[k_ - 1].first);
  }

  void offer(std::size_t position, double squared_distance)
  {
    if(squared_distance > cut_) return;
    const Candidate c(squared_distance, std::uint32_t(position));
    if(count_ < k_) {
      insert(c, count_++);
      if(count_ == k_) tighten();
      return;
    }
    if(c < best_[k_ - 1]) {
      const Candidate evicted = best_[k_ - 1];
      insert(c, k_ - 1);
      tighten();
      if(evicted.first <= cut_) aside_.push_back(evicted);
    } else {
      aside_.push_back(c);
    }
  }

  // The k nearest of point `p`, nearest first, ties by input index: sorted by approximate distance,
  // then every run of candidates whose distance intervals overlap is ordered by `order_run()`;
  // outside such runs the approximate order is the true one. `point(position)` gives the mapped
  // coordinates of a site.
  template <class Output, class Point>
  void finish(std::size_t p, Output& out, const Point& point)
  {
    tighten();
    std::vector<Candidate>& all = aside_;
    all.erase(std::remove_if(all.begin(), all.end(), [&](const Candidate& c) { return c.first > cut_; }), all.end());
    all.insert(all.end(), best_.begin(), best_.begin() + std::ptrdiff_t(count_));
    std::sort(all.begin(), all.end());
    const std::size_t m = all.size(), wanted = (std::min)(m, k_);
    std::size_t begin = 0;
    while(begin < wanted) {
      // [begin, end): candidates each of which may be nearer than one before it in the run
      std::size_t end = begin + 1;
      while(end < m && frame_.may_be_reordered(all[end - 1].first, all[end].first)) ++end;
      if(end - begin > 1) order_run(p, begin, end, wanted, point);
      begin = end;
    }
    for(std::size_t i = 0; i < wanted; ++i) out[i] = all[i].second;
  }

private:
  struct Keyed
  {
    double key, error;
    Candidate candidate;
  };

  // Puts the nearest of the run all[begin, end) of near-ties in order in all[begin, min(end,
  // wanted)), the later places being output by no one. The run is compared on the
  // `Distance_difference` of every candidate a to c, the first of the run, as seen from p, and
  // exactly where its error bound does not decide (the neighbours of a far outlier).
  template <class Point>
  void order_run(std::size_t p, std::size_t begin, std::size_t end, std::size_t wanted, const Point& point)
  {
    const double* x = point(p);
    const double* c = point(aside_[begin].second);
    const double u = Approximate_frame::unit;
    keyed_.clear();
    for(std::size_t i = begin; i < end; ++i) {
      const Distance_difference key(frame_, x, point(aside_[i].second), c);
      keyed_.push_back({key.value, key.error, aside_[i]});
    }
    const auto nearer = [&](const Keyed& a, const Keyed& b) {
      const double difference = a.key - b.key, bound = (a.error + b.error) * (1 + 4 * u);
      if(difference < -bound) return true;
      if(difference > bound) return false;
      return exact_.nearer(p, a.candidate.second, b.candidate.second);
    };
    const std::size_t needed = (std::min)(end, wanted) - begin;
    if(needed < end - begin) std::partial_sort(keyed_.begin(), keyed_.begin() + std::ptrdiff_t(needed), keyed_.end(), nearer);
    else std::sort(keyed_.begin(), keyed_.end(), nearer);
    for(std::size_t i = begin; i < end; ++i) aside_[i] = keyed_[i - begin].candidate;
  }

  void insert(const Candidate& c, std::size_t at)
  {
    while(at > 0 && c < best_[at - 1]) {
      best_[at] = best_[at - 1];
      --at;
    }
    best_[at] = c;
  }

  const Approximate_frame& frame_;
  const Exact& exact_;
  std::size_t k_, count_ = 0;
  double cut_ = std::numeric_limits<double>::infinity();
  std::vector<Candidate> best_, aside_;
  std::vector<Keyed> keyed_;
};

// The exact predicates on sites given by their positions in a search structure: the coordinates
// stay in input order (copying them into the structure's order would cost more than the rare
// exact evaluations save), `input_index` maps positions to input indices.
template <class FT>
struct Exact_by_position
{
  const Exact_coordinates<FT>* coordinates;
  const std::vector<std::size_t>* input_index;

  std::size_t at(std::size_t position) const { return (*input_index)[position]; }
  // a nearer to p than b, ties by input index
  bool nearer(std::size_t p, std::size_t a, std::size_t b) const
  {
    const Comparison_result c = coordinates->compare_distance(at(p), at(a), at(b));
    return c == SMALLER || (c == EQUAL && at(a) < at(b));
  }
  Comparison_result compare_distance_to_radius_sum(std::size_t p, std::size_t wp, std::size_t q, std::size_t wq) const
  {
    return coordinates->compare_distance_to_radius_sum(at(p), at(wp), at(q), at(wq));
  }
  Comparison_result compare_squared_distance(std::size_t p, std::size_t q, const FT& radius) const
  {
    return coordinates->compare_squared_distance(at(p), at(q), radius);
  }
  Comparison_result compare_distance_to_ellipsoid_sum(std::size_t p, std::size_t wp, const double* shape_p, double scale_p,
                                                      std::size_t q, std::size_t wq, const double* shape_q,
                                                      double scale_q) const
  {
    return coordinates->compare_distance_to_ellipsoid_sum(at(p), at(wp), shape_p, scale_p, at(q), at(wq), shape_q, scale_q);
  }
};

// The distinct sites of a point set in the order of a spatial index (uniform grid or kd-tree) with
// their approximate coordinates, and the constructions of the sphere-of-influence, unit-disk and
// nearest-neighbour graphs on them. Positions 0..size()-1 are the sites in index order;
// `input_index()[position]` is the input index reported for the site (the lowest of its group).
template <class ConcurrencyTag, class FT>
class Influence_sites
{
public:
  typedef std::uint32_t Id;
  typedef std::pair<Id, Id> Local_edge;
  typedef std::vector<std::vector<Local_edge>> Edge_chunks;
  // Position pairs stored as `Edge`s, the result type: mapping them to input indices and sorting
  // them then reuses their array (see `sorted_input_edges()`).
  typedef std::vector<std::vector<Edge>> Wide_edge_chunks;

  // `exact` holds every input point (input order, it must outlive this object); the sites are the
  // input points `site_input[0..m-1]`, `approximate(i, k)` the mapped approximate coordinate k of
  // site i. `grid`, a complete grid of the sites built from `approximate`, is used if given, else
  // a kd-tree is built.
  template <class Approximate>
  Influence_sites(const Exact_coordinates<FT>& exact, const std::vector<std::size_t>& site_input,
                  const Approximate_frame& frame, const Approximate& approximate, std::unique_ptr<Point_grid> grid)
    : frame_(frame), d_(frame.d), grid_(std::move(grid))
  {
    if(!grid_) tree_ = Point_kd_tree::of_points(d_, site_input.size(), approximate);
    finish(exact, site_input);
  }
  // The same on a sparse grid, which serves `disk_edges()` only (the unit disk graph of clustered
  // points, with cells at least as wide as the disk).
  Influence_sites(const Exact_coordinates<FT>& exact, const std::vector<std::size_t>& site_input,
                  const Approximate_frame& frame, std::unique_ptr<Sparse_grid> sparse)
    : frame_(frame), d_(frame.d), sparse_(std::move(sparse))
  {
    finish(exact, site_input);
  }
  Influence_sites(const Influence_sites&) = delete;
  Influence_sites& operator=(const Influence_sites&) = delete;

private:
  void finish(const Exact_coordinates<FT>& exact, const std::vector<std::size_t>& site_input)
  {
    const std::size_t m = site_input.size();
    const Id* const order = grid_ ? grid_->order().data() : sparse_ ? sparse_->order().data() : tree_->order().data();
    reserve_on_huge_pages(input_index_, m);
    input_index_.resize(m);
    for(std::size_t j = 0; j < m; ++j) input_index_[j] = site_input[order[j]];
    exact_ = Exact_by_position<FT>{&exact, &input_index_};
  }

public:
  // "grid", "sparse grid" or "kd-tree": the structure in use, for tests and diagnostics
  const char* structure_name() const { return grid_ ? "grid" : sparse_ ? "sparse grid" : "kd-tree"; }
  std::size_t size() const { return input_index_.size(); }
  const std::vector<std::size_t>& input_index() const { return input_index_; }
  const Approximate_frame& frame() const { return frame_; }
  const Exact_by_position<FT>& exact() const { return exact_; }
  const double* point(std::size_t position) const
  {
    return grid_ ? grid_->point(position) : sparse_ ? sparse_->point(position) : tree_->point(position);
  }
  double approximate_distance(std::size_t p, std::size_t q) const { return std::sqrt(frame_.squared_distance(point(p), point(q))); }

  // Calls `row(p, ids)` for every site p with its k nearest other sites (positions, nearest first,
  // ties by input index); in parallel when asked, each p once.
  template <class Row>
  void for_each_nearest_neighbors(std::size_t k, const Row& row) const
  {
    for_each_chunk<ConcurrencyTag>(size(), [&](std::size_t begin, std::size_t end) {
      Knn_collector<Exact_by_position<FT>> collector(frame_, exact_, k);
      std::vector<Id> ids(k);
      for(std::size_t p = begin; p < end; ++p) {
        collector.reset();
        if(grid_) grid_->nearest(p, collector);
        else tree_->nearest(p, collector);
        collector.finish(p, ids, [&](std::size_t q) { return point(q); });
        row(p, ids);
      }
    });
  }

  // Edges pq with d(p,q) <= r_p + r_q (strict: <), r_p = d(p, witness[p]), as position pairs.
  Edge_chunks influence_edges(const Huge_page_vector<Id>& witness, bool strict) const
  {
    const Radii radii(*this, witness);
    return influence_edges_by_queries(radii, strict);
  }

  // Edges pq with D(p,q) <= R^2 (strict: <), as position pairs; `lower` and `upper` bound the radius
  // in frame units.
  Wide_edge_chunks disk_edges(const FT& radius, double lower, double upper, bool strict) const
  {
    const double accept = frame_.certain_squared_bound(lower);
    const double bound = frame_.approximate_squared_bound(upper);
    // `test` gets only pairs within `bound`: every pass below filters on it first
    const auto test = [&](std::size_t p, std::size_t q, double s, std::vector<Edge>& out) {
      bool edge = s < accept;
      if(!edge) {
        const Comparison_result c = exact_.compare_squared_distance(p, q, radius);
        edge = c == SMALLER || (c == EQUAL && !strict);
      }
      if(edge) out.emplace_back(p, q);
    };
    if(sparse_) {
      CGAL_precondition(sparse_->side() >= std::sqrt(bound));
      if(d_ == 2) return disk_edges_on_sparse_grid<2>(bound, test);
      return disk_edges_on_sparse_grid<3>(bound, test);
    }
    if(grid_ && grid_->side() >= std::sqrt(bound)) {
      if(d_ == 2) return disk_edges_on_grid<2>(bound, test);
      return disk_edges_on_grid<3>(bound, test);
    }
    return collect_edges<Edge>(size(), [&](std::size_t p, std::vector<Edge>& out) {
      for_each_in_ball(point(p), bound, [&](std::size_t q, double s) {
        if(q > p) test(p, q, s, out);
      });
    });
  }

  template <class F>
  void for_each_in_ball(const double* x, double bound, const F& f) const
  {
    CGAL_precondition(!sparse_);
    if(grid_) grid_->for_each_in_ball(x, bound, f);
    else tree_->for_each_in_ball(x, bound, f);
  }

private:
  // Cells at least as wide as the ball: every pair is in one cell or in two neighbouring cells.
  // Each cell is paired with itself and with the neighbours that follow it in cell order: the next
  // cell of its row, then the rows (y+1, z) and, in 3D, (y-1..y+1, z+1), three cells each. A row is
  // contiguous in the grid's point order, so these are five ranges of positions, all after the cell.
  template <int D, class Test>
  Wide_edge_chunks disk_edges_on_grid(double bound, const Test& test) const
  {
    const Point_grid& g = *grid_;
    const std::array<int, 3> dims = g.dims();
    return collect_edges<Edge>(g.number_of_cells(), [&](std::size_t ci, std::vector<Edge>& out) {
      if(g.cell_size(ci) == 0) return;
      const std::array<int, 3> c = g.cell_coordinates(ci);
      const int x0 = (std::max)(0, c[0] - 1), x1 = (std::min)(dims[0] - 1, c[0] + 1);
      const std::pair<Id, Id> own = g.row_range(c[0], x1, c[1], c[2]); // this cell and the next one
      std::array<std::pair<Id, Id>, 4> rows;
      std::size_t count = 0;
      for(int r = 0; r < (D > 2 ? 4 : 1); ++r) {
        const int y = c[1] + following_rows[r][0], z = c[2] + following_rows[r][1];
        if(y >= 0 && y < dims[1] && z < dims[2]) rows[count++] = g.row_range(x0, x1, y, z);
      }
      pairs_of_cell<D>(g.points().data(), own.first, own.first + Id(g.cell_size(ci)), own.second, rows, count, bound,
                       test, out);
    });
  }

  // The same over the occupied cells of a sparse grid; the rows are found by hashing.
  template <int D, class Test>
  Wide_edge_chunks disk_edges_on_sparse_grid(double bound, const Test& test) const
  {
    const Sparse_grid& g = *sparse_;
    const Huge_page_vector<Sparse_grid::Cell>& cells = g.cells();
    return collect_edges<Edge>(cells.size(), [&](std::size_t ci, std::vector<Edge>& out) {
      const Sparse_grid::Cell& cell = cells[ci];
      const std::array<Sparse_grid::Index, 3>& c = cell.c;
      Id own_end = cell.end; // and the next cell of the row, if it is the neighbour
      if(ci + 1 < cells.size()) {
        const std::array<Sparse_grid::Index, 3>& n = cells[ci + 1].c;
        if(n[2] == c[2] && n[1] == c[1] && n[0] == c[0] + 1) own_end = cells[ci + 1].end;
      }
      std::array<std::pair<Id, Id>, 4> rows;
      std::size_t count = 0;
      for(int r = 0; r < (D > 2 ? 4 : 1); ++r) {
        const std::pair<Id, Id> range =
          g.row_range(c[0] - 1, c[0] + 1, c[1] + following_rows[r][0], c[2] + following_rows[r][1]);
        if(range.first < range.second) rows[count++] = range;
      }
      pairs_of_cell<D>(g.points().data(), cell.begin, cell.end, own_end, rows, count, bound, test, out);
    });
  }

  // The rows (dy, dz) that follow a cell's row among its neighbours: (y+1, z), then three at z+1.
  static constexpr int following_rows[4][2] = {{1, 0}, {-1, 1}, {0, 1}, {1, 1}};

  // Tests the points p of [begin, end) against the later points of their cell and of the next one,
  // up to `own_end`, and against the `count` ranges of `rows`. Most pairs are rejected,
  // unpredictably: the candidates within `bound` are first listed without a branch, then tested.
  template <int D, class Test, class Out>
  void pairs_of_cell(const double* points, Id begin, Id end, Id own_end, const std::array<std::pair<Id, Id>, 4>& rows,
                     std::size_t count, double bound, const Test& test, Out& out) const
  {
    for(Id p = begin; p < end; ++p) {
      const double* x = points + std::size_t(p) * D;
      const auto scan = [&](Id first_q, Id end_q) {
        constexpr Id block = 32;
        Id near[block];
        double squared[block];
        for(Id first = first_q; first < end_q; first += block) {
          const Id last = (std::min)(end_q, first + block);
          Id found = 0;
          for(Id q = first; q < last; ++q) {
            const double s = squared_distance_of(x, points + std::size_t(q) * D, D); // as frame_.squared_distance()
            near[found] = q;
            squared[found] = s;
            found += Id(s <= bound);
          }
          for(Id k = 0; k < found; ++k) test(p, near[k], squared[k], out);
        }
      };
      scan(p + 1, own_end);
      for(std::size_t r = 0; r < count; ++r) scan(rows[r].first, rows[r].second);
    }
  }

  // Approximate radii (frame units); `upper()` and `lower()` bound the true ones.
  struct Radii
  {
    Radii(const Influence_sites& s, const Huge_page_vector<Id>& w) : frame(s.frame_), witness(w), approximate(s.size())
    {
      for(std::size_t p = 0; p < s.size(); ++p) approximate[p] = s.approximate_distance(p, w[p]);
    }
    double upper(std::size_t p) const { return frame.upper(approximate[p]); }
    double lower(std::size_t p) const { return frame.lower(approximate[p]); }
    const Approximate_frame& frame;
    const Huge_page_vector<Id>& witness;
    Huge_page_vector<double> approximate;
  };

  // The sphere-of-influence test of p and q: approximate bounds first, the exact predicate when
  // they do not decide.
  bool influence_test(const Radii& r, std::size_t p, std::size_t q, bool strict) const
  {
    const double sum_upper = (r.upper(p) + r.upper(q)) * (1 + 4 * Approximate_frame::unit);
    const double s = frame_.squared_distance(point(p), point(q));
    if(s > frame_.approximate_squared_bound(sum_upper)) return false;
    const double t = std::sqrt(s);
    if(frame_.lower(t) > sum_upper) return false;
    if(frame_.upper(t) < (r.lower(p) + r.lower(q)) * (1 - 4 * Approximate_frame::unit)) return true;
    const int relative = relative_influence_test(r, p, q, t);
    if(relative != 0) return relative > 0;
    const Comparison_result c = exact_.compare_distance_to_radius_sum(p, r.witness[p], q, r.witness[q]);
    return c == SMALLER || (c == EQUAL && !strict);
  }

  // The test d(p,q) <= r_p + r_q as d(p,q) - d(p,w) <= r_q, w the witness of p, when the distances
  // from p cannot decide it (p far from q and w: the two distances then agree to the last bits):
  // d(p,q) - d(p,w) = (D(p,q) - D(p,w)) / (d(p,q) + d(p,w)), the numerator computed with the key
  // of `Knn_collector::order_run()`, whose error is relative to |q - w|. 1: an edge (also when
  // strict), -1: none, 0: undecided. `t` is the approximate d(p,q).
  int relative_influence_test(const Radii& r, std::size_t p, std::size_t q, double t) const
  {
    const double u = Approximate_frame::unit;
    const Distance_difference key(frame_, point(p), point(q), point(r.witness[p]));
    const double high = (key.value + key.error) * (1 + 4 * u), low = (key.value - key.error) * (1 - 4 * u);
    if(high < 0) return 1; // d(p,q) < d(p,w) <= r_p, and r_q > 0
    const double sum_lower = (frame_.lower(t) + frame_.lower(r.approximate[p])) * (1 - 4 * u);
    const double sum_upper = (frame_.upper(t) + frame_.upper(r.approximate[p])) * (1 + 4 * u);
    if(sum_lower > 0 && high / sum_lower * (1 + 4 * u) < r.lower(q) * (1 - 4 * u)) return 1;
    if(low > 0 && low / sum_upper * (1 - 4 * u) > r.upper(q) * (1 + 4 * u)) return -1;
    return 0;
  }

  // d(p,q) <= r_p + r_q <= 2 max(r_p, r_q): see `edges_within_reach()`.
  Edge_chunks influence_edges_by_queries(const Radii& r, bool strict) const
  {
    return edges_within_reach([&](std::size_t p) { return r.upper(p); },
                              [&](std::size_t p, std::size_t q, double) { return influence_test(r, p, q, strict); });
  }

public:
  // The pairs pq with `test(p, q, s)` among those with d(p,q) <= reach(p) + reach(q), `reach(p)`
  // an upper bound in frame units (of the radius of influence, or of an ellipsoid of influence),
  // s their approximate squared distance, as position pairs. Since reach(p) + reach(q) <= 2 max(reach(p), reach(q)), every such pair is
  // found by a range query of radius 2 reach from the endpoint with the larger reach, its owner
  // (ties by position), which tests it; each pair is tested once.
  template <class Reach, class Test>
  Edge_chunks edges_within_reach(const Reach& reach, const Test& test) const
  {
    return collect_edges(size(), [&](std::size_t p, std::vector<Local_edge>& out) {
      const double own = reach(p);
      const double bound = frame_.approximate_squared_bound(2 * own * (1 + 4 * Approximate_frame::unit));
      for_each_in_ball(point(p), bound, [&](std::size_t q, double s) {
        if(q == p) return;
        const double other = reach(q);
        const bool owner = own > other || (own == other && p < q);
        if(owner && test(p, q, s)) out.emplace_back(Id((std::min)(p, q)), Id((std::max)(p, q)));
      });
    });
  }

private:
  // Runs `f(item, out)` over items [0, count) in chunks of consecutive items (in parallel when
  // asked). A run of chunks done by one thread writes into the vector of its first chunk, the
  // others stay empty: the concatenation of all, in item order, does not depend on the split.
  // After the first chunk of a run, its vector is reserved, on advised huge pages, for 1.5 times
  // what the run would produce at that chunk's rate: reserved pages that are never written cost no
  // memory, while regrowing would write everything twice. It doubles ahead of a chunk when the room
  // left is less than twice what the previous chunk wrote.
  template <class Out = Local_edge, class F>
  std::vector<std::vector<Out>> collect_edges(std::size_t count, const F& f) const
  {
    const std::size_t chunk = 4096;
    std::vector<std::vector<Out>> parts((count + chunk - 1) / chunk);
    for_each_chunk<ConcurrencyTag>(parts.size(), [&](std::size_t begin, std::size_t end) {
      std::vector<Out>& out = parts[begin];
      std::size_t previous = 0;
      for(std::size_t c = begin; c < end; ++c) {
        if(c == begin + 1) {
          const double estimate = 1.5 * double(out.size()) * double(end - begin) + 4096;
          reserve_on_huge_pages(out, std::size_t((std::min)(estimate, double(std::size_t(1) << 26))));
        }
        const std::size_t room = (std::max)(std::size_t(4096), 2 * previous);
        if(c > begin && out.size() + room > out.capacity()) reserve_on_huge_pages(out, (std::max)(2 * out.capacity(), out.size() + room));
        const std::size_t before = out.size();
        for(std::size_t i = c * chunk; i < (std::min)(count, (c + 1) * chunk); ++i) f(i, out);
        previous = out.size() - before;
      }
    }, 1);
    return parts;
  }

  Approximate_frame frame_;
  int d_;
  std::unique_ptr<Point_grid> grid_;
  std::unique_ptr<Sparse_grid> sparse_;
  std::unique_ptr<Point_kd_tree> tree_;
  std::vector<std::size_t> input_index_;
  Exact_by_position<FT> exact_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_INFLUENCE_BUILDER_H
