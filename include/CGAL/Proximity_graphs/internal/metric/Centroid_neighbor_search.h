// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_CENTROID_NEIGHBOR_SEARCH_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_CENTROID_NEIGHBOR_SEARCH_H

#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Distance_bracket.h>
#include <CGAL/Proximity_graphs/internal/input/Duplicate_groups.h>
#include <CGAL/Proximity_graphs/internal/metric/Search_structure_choice.h>
#include <CGAL/Proximity_graphs/internal/metric/Point_kd_tree.h>
#include <CGAL/Proximity_graphs/internal/platform/parallel.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The k nearest centroid neighbours of every site. The j-th neighbour of p is the site q, not p and
// not chosen before, that brings the centroid of the chosen sites and q nearest to p. With m = j and
// S the sum of the j - 1 sites chosen, m^2 D(p, (S + q) / m) = D(m p - S, q): each step is a
// nearest-site query from the point r = m p - S, which is not a site and is known only
// approximately in double. So every candidate's distance to r is bracketed in double, and only the
// candidates whose brackets overlap the smallest upper end are compared exactly
// (`Exact_coordinates::compare_centroid_distance`); equal ones go to the lowest input index.
//
// The search from r: a kd-tree visited nearest box first, up to 8 dimensions (or when asked for),
// and a scan of all sites above, where a kd-tree prunes nothing. O(k n^2 (d + k)) for the scan
// (each candidate is also looked up among the k chosen), about O(k n log n) for the kd-tree on
// spread-out points of low dimension.
template <class FT>
class Centroid_neighbor_search
{
public:
  static constexpr int kd_tree_max_dimension = 8;

  Centroid_neighbor_search(const Input_sites<FT>& input, bool kd_tree)
    : input_(input), d_(input.d), n_(input.size()), bracket_(input.d)
  {
    // The approximate coordinates are scaled by a power of two that brings the largest to [1/2, 1),
    // so that neither r nor the squared distances overflow or underflow for huge or tiny input (the
    // comparisons do not change under scaling, and a power of two scales exactly, except for
    // results that become subnormal: 2^-1074 more error each). Such absolute terms are bounded by
    // the smallest normal number instead: a subnormal operand costs a microcode assist on every
    // operation it enters, and these enter every bracket.
    approximate_.resize(n_ * std::size_t(d_));
    error_.assign(n_, 0.0);
    double largest = 0;
    for(std::size_t s = 0; s < n_; ++s)
      for(int k = 0; k < d_; ++k) {
        const double x = input.exact.approximate_coordinate(input.input_index[s], k);
        approximate_[s * std::size_t(d_) + std::size_t(k)] = x;
        largest = (std::max)(largest, std::abs(x));
        error_[s] = (std::max)(error_[s], input.exact.approximation_error(input.input_index[s], k));
      }
    int exponent = 0;
    std::frexp(largest, &exponent);
    for(double& x : approximate_) x = std::ldexp(x, -exponent);
    for(double& e : error_) e = std::ldexp(e, -exponent) * (1 + 4 * unit) + smallest_normal;
    largest_error_ = n_ == 0 ? 0.0 : *std::max_element(error_.begin(), error_.end());
    if(kd_tree)
      tree_ = Point_kd_tree::of_points(d_, n_, [&](std::size_t s, int k) { return approximate_[s * std::size_t(d_) + std::size_t(k)]; });
  }

  // The k neighbours of site p, in the order chosen, as sites.
  void neighbors(std::size_t p, std::size_t k, std::vector<std::size_t>& chosen) const
  {
    chosen.clear();
    std::vector<std::size_t> chosen_input; // the same, as input indices (for the exact predicate)
    std::vector<double> sum(std::size_t(d_), 0.0), magnitude(std::size_t(d_), 0.0), r(static_cast<std::size_t>(d_));
    std::vector<Candidate> candidates;
    const double* a = site(p);
    double chosen_error = 0; // sum of the coordinate errors of the sites chosen
    for(std::size_t m = 1; m <= k; ++m) {
      // r = m p - S in double; each of its coordinates is within `e` of the exact one: m - 1
      // additions for S and two more operations, each off by u times a bound on its magnitude, plus
      // an absolute 2^-1074 each for subnormal results (bounded by `smallest_normal`), plus the
      // coordinate errors of the sites.
      double e = 0;
      for(int j = 0; j < d_; ++j) {
        r[std::size_t(j)] = double(m) * a[j] - sum[std::size_t(j)];
        e = (std::max)(e, double(m) * std::abs(a[j]) + magnitude[std::size_t(j)]);
      }
      e = (double(m) + 1) * unit * 1.01 * e + (double(m) + 1) * smallest_normal + double(m) * error_[p] + chosen_error;
      const double shift = bracket_.root_d() * e * (1 + 4 * unit);
      candidates.clear();
      double cut = std::numeric_limits<double>::infinity(); // the smallest upper end so far
      const auto offer = [&](std::size_t q) {
        if(q == p || std::find(chosen.begin(), chosen.end(), q) != chosen.end()) return;
        const Candidate c = bracket(r.data(), shift, q);
        if(c.lower > cut) return;
        cut = (std::min)(cut, c.upper);
        candidates.push_back(c);
      };
      if(tree_) {
        const std::vector<Point_kd_tree::Id>& order = tree_->order();
        tree_->nearest_first(
          r.data(),
          [&](const double* lo, const double* hi) { return lower_bound_to_box(r.data(), lo, hi, shift) > cut; },
          [&](std::size_t begin, std::size_t end) {
            for(std::size_t i = begin; i < end; ++i) offer(order[i]);
          });
      } else
        for(std::size_t q = 0; q < n_; ++q) offer(q);
      const auto nearer = [&](const Candidate& x, const Candidate& y) {
        if(x.upper < y.lower) return true;
        if(y.upper < x.lower) return false;
        const Comparison_result c = input_.exact.compare_centroid_distance(
          input_.input_index[p], chosen_input.data(), chosen_input.size(), input_.input_index[x.site], input_.input_index[y.site]);
        return c != EQUAL ? c == SMALLER : x.site < y.site; // sites are numbered by ascending input index
      };
      const Candidate* best = nullptr;
      for(const Candidate& c : candidates)
        if(c.lower <= cut && (best == nullptr || nearer(c, *best))) best = &c;
      CGAL_assertion(best != nullptr);
      const std::size_t q = best->site;
      chosen.push_back(q);
      chosen_input.push_back(input_.input_index[q]);
      chosen_error += error_[q];
      for(int j = 0; j < d_; ++j) {
        sum[std::size_t(j)] += site(q)[j];
        magnitude[std::size_t(j)] += std::abs(site(q)[j]);
      }
    }
  }

private:
  struct Candidate
  {
    std::size_t site;
    double lower, upper; // bounds on the exact distance from r
  };

  static constexpr double unit = Distance_bracket::unit;
  static constexpr double smallest_normal = (std::numeric_limits<double>::min)();

  const double* site(std::size_t s) const { return approximate_.data() + s * std::size_t(d_); }

  // The distance from the exact r to site q lies in [lower, upper] (see `Distance_bracket`): r and
  // q are within `shift` and sqrt(d) error(q) of the approximate points.
  Candidate bracket(const double* r, double shift, std::size_t q) const
  {
    const double* y = site(q);
    double s = 0;
    for(int j = 0; j < d_; ++j) {
      const double t = r[j] - y[j];
      s += t * t;
    }
    const double t = std::sqrt(s), total = shift + bracket_.root_d() * error_[q] * (1 + 4 * unit);
    if(!std::isfinite(t)) return {q, 0.0, std::numeric_limits<double>::infinity()}; // overflow: no bound
    return {q, bracket_.lower(t, total), bracket_.upper(t, total)};
  }

  // A lower bound on the exact distance from r to any site in the box [lo, hi] of approximate points.
  double lower_bound_to_box(const double* r, const double* lo, const double* hi, double shift) const
  {
    double s = 0;
    for(int j = 0; j < d_; ++j) {
      const double g = r[j] < lo[j] ? lo[j] - r[j] : (r[j] > hi[j] ? r[j] - hi[j] : 0.0);
      s += g * g;
    }
    const double t = std::sqrt(s);
    if(!std::isfinite(t)) return 0;
    return bracket_.lower(t, shift + bracket_.root_d() * largest_error_ * (1 + 4 * unit));
  }

  const Input_sites<FT>& input_;
  int d_;
  std::size_t n_;
  Distance_bracket bracket_;
  double largest_error_ = 0;
  std::vector<double> approximate_; // n_ * d_ doubles near the coordinates of the sites
  std::vector<double> error_;       // per site, a bound on |approximate - exact| of its coordinates
  std::unique_ptr<Point_kd_tree> tree_;
};

// How the nearest-site queries are answered; `automatic` and `kd_tree` come from `Spatial_index`,
// `scan` serves the tests of the scan in low dimensions.
enum class Centroid_search { automatic, kd_tree, scan };

template <class ConcurrencyTag, class PointRange, class NP>
Nearest_neighbor_lists nearest_centroid_neighbors(const PointRange& points, std::size_t k, const NP& np,
                                                  Centroid_search how = Centroid_search::automatic)
{
  typedef typename Metric_range_helper<PointRange, NP>::FT FT;
  if(k == 0) throw Invalid_input("k must be at least 1");
  const Input_sites<FT> input = read_input_sites(points, np);
  if(input.size() <= k)
    throw Invalid_input("the " + std::to_string(k) + " nearest centroid neighbours need at least " + std::to_string(k + 1) +
                        " distinct points, there are " + std::to_string(input.size()));
  if(how == Centroid_search::automatic && spatial_index_of(np) == Spatial_index::kd_tree) how = Centroid_search::kd_tree;
  const bool kd_tree = how == Centroid_search::kd_tree ||
                       (how == Centroid_search::automatic && input.d <= Centroid_neighbor_search<FT>::kd_tree_max_dimension);
  const Centroid_neighbor_search<FT> search(input, kd_tree);
  Nearest_neighbor_lists lists;
  lists.number_of_points = input.number_of_points;
  lists.k = k;
  lists.duplicate_groups = input.duplicate_groups;
  lists.neighbors.resize(input.number_of_points * k);
  const std::vector<std::size_t>& index = input.input_index;
  for_each_chunk<ConcurrencyTag>(
    input.size(),
    [&](std::size_t begin, std::size_t end) {
      std::vector<std::size_t> row;
      for(std::size_t p = begin; p < end; ++p) {
        search.neighbors(p, k, row);
        std::size_t* out = lists.neighbors.data() + index[p] * k;
        for(std::size_t j = 0; j < k; ++j) out[j] = index[row[j]];
      }
    },
    16);
  for_each_duplicate(input.duplicate_groups, [&](std::size_t m, std::size_t r) { // coincident points share a row
    std::copy_n(lists.neighbors.data() + r * k, k, lists.neighbors.data() + m * k);
  });
  return lists;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_CENTROID_NEIGHBOR_SEARCH_H
