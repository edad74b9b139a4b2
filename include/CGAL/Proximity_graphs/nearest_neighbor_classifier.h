// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_NEAREST_NEIGHBOR_CLASSIFIER_H
#define CGAL_PROXIMITY_GRAPHS_NEAREST_NEIGHBOR_CLASSIFIER_H

#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/internal/training/Class_votes.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Distance_bracket.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Exact_coordinates.h>
#include <CGAL/Proximity_graphs/internal/input/Input_sites.h>
#include <CGAL/Proximity_graphs/internal/input/Point_dimension.h>
#include <CGAL/Proximity_graphs/internal/platform/parallel.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

The nearest-neighbour decision rule over a labelled training set, in any dimension, with exact
distance comparisons.

The samples nearest to a query are ordered by their exact distance to it; samples at the same
distance are ordered by their index in the training range, lowest first. The k-NN rule takes the
first `k` samples of that order and returns the class with the most of them; when several classes
have that many, the one among them whose member comes first in the order wins (so `k = 1` returns
the class of the nearest sample, the one of lowest index on a tie). Coincident training samples are
distinct samples here: each one counts.

Algorithm: a scan of all samples per query with approximate distances and proven error bounds,
which leaves only the samples that may belong to the first `k`; those are ordered exactly
(interval arithmetic, then exact arithmetic on near-ties). \f$ O(n\,d + c \log c) \f$ per query, `c` the
number of samples whose distance cannot be told from the k-th one by the bounds (usually about `k`).
In the dimensions of feature spaces a scan is what search trees degrade to anyway.

\tparam Point `Point_2`, `Point_3` or a `Point_d` of a \cgal kernel with `double` or exact coordinates
\tparam Label the label type: copyable, with `operator<` and `operator==`
*/
template <class Point, class Label = std::string>
class Nearest_neighbor_classifier
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;

public:
  /// the coordinate number type
  typedef typename Kernel::FT FT;

  /*!
  builds the classifier of the samples `points[i]` with labels `labels[i]`.
  \tparam PointRange a range whose value type is `Point`
  \tparam LabelRange a range whose value type is convertible to `Label`
  \throws Invalid_input if the ranges are empty or differ in size, a coordinate is not finite, or the
          points differ in dimension
  */
  template <class PointRange, class LabelRange>
  Nearest_neighbor_classifier(const PointRange& points, const LabelRange& labels)
  {
    std::vector<FT> coordinates;
    size_ = internal::read_coordinates<Kernel>(points, CGAL::Identity_property_map<Point>(), coordinates, d_);
    std::vector<Label> sample_labels(labels.begin(), labels.end());
    if(size_ == 0) throw Invalid_input("the training set is empty");
    if(sample_labels.size() != size_)
      throw Invalid_input("the training set has " + std::to_string(size_) + " points but " +
                          std::to_string(sample_labels.size()) + " labels");
    exact_ = internal::Exact_coordinates<FT>(d_, std::move(coordinates));
    approximate_.resize(size_ * std::size_t(d_));
    error_.assign(size_, 0.0);
    for(std::size_t i = 0; i < size_; ++i)
      for(int k = 0; k < d_; ++k) {
        approximate_[i * std::size_t(d_) + std::size_t(k)] = exact_.approximate_coordinate(i, k);
        error_[i] = (std::max)(error_[i], exact_.approximation_error(i, k));
      }
    classes_ = internal::sorted_classes(sample_labels);
    class_of_ = internal::class_indices(sample_labels, classes_);
  }

  /// number of training samples
  std::size_t size() const { return size_; }
  /// dimension of the samples
  int dimension() const { return d_; }
  /// the distinct labels, sorted ascending; class `c` is `classes()[c]`
  const std::vector<Label>& classes() const { return classes_; }
  /// the class of sample `i`, an index into `classes()`
  std::size_t class_of(std::size_t i) const { return class_of_[i]; }
  /// the label of sample `i`
  const Label& label(std::size_t i) const { return classes_[class_of_[i]]; }

  /*!
  the `k` samples nearest to `query`, nearest first, equal distances by ascending index.
  \throws Invalid_input if `k` is 0 or exceeds `size()`, or `query` has another dimension or a
          coordinate that is not finite
  */
  std::vector<std::size_t> nearest_samples(const Point& query, std::size_t k) const
  {
    return nearest_to(query_coordinates(query), k, no_sample);
  }

  /*!
  the `k` samples other than sample `i` nearest to it (see `nearest_samples()`); coincident samples
  are at distance 0. This is the leave-one-out neighbourhood of Wilson's editing.
  \throws Invalid_input if `k` is 0 or at least `size()`
  */
  std::vector<std::size_t> nearest_other_samples(std::size_t i, std::size_t k) const
  {
    return nearest_to(std::vector<FT>(&exact_.coordinate(i, 0), &exact_.coordinate(i, 0) + d_), k, i);
  }

  /*!
  the class (index into `classes()`) that the k-NN rule gives `query`.
  \throws Invalid_input as `nearest_samples()`
  */
  std::size_t classify_index(const Point& query, std::size_t k = 1) const
  {
    return vote(nearest_samples(query, k));
  }

  /*!
  the label that the k-NN rule gives `query`.
  \throws Invalid_input as `nearest_samples()`
  */
  Label classify(const Point& query, std::size_t k = 1) const { return classes_[classify_index(query, k)]; }

  /*!
  the labels that the k-NN rule gives the points of `queries`, in their order; the queries are
  shared among the cores with `CGAL::Parallel_tag`, with the same result.
  \throws Invalid_input as `nearest_samples()`, naming the first bad query
  */
  template <class ConcurrencyTag = CGAL::Sequential_tag, class QueryRange>
  std::vector<Label> classify_all(const QueryRange& queries, std::size_t k = 1) const
  {
    std::vector<std::vector<FT>> q;
    for(const Point& p : queries) q.push_back(query_coordinates(p, q.size()));
    check_k(k, size_);
    std::vector<std::size_t> decision(q.size());
    internal::for_each_chunk<ConcurrencyTag>(q.size(), [&](std::size_t begin, std::size_t end) {
      for(std::size_t i = begin; i < end; ++i) decision[i] = vote(nearest_to(q[i], k, no_sample));
    });
    std::vector<Label> result;
    result.reserve(q.size());
    for(std::size_t c : decision) result.push_back(classes_[c]);
    return result;
  }

  /// the class that wins among `samples` (ordered nearest first) under the k-NN rule
  std::size_t vote(const std::vector<std::size_t>& samples) const
  {
    return internal::Class_votes(classes_.size()).winner_in_order(samples, class_of_);
  }

private:
  static constexpr std::size_t no_sample = std::size_t(-1);

  void append_coordinates(const Point& p, std::vector<FT>& coordinates, std::size_t index) const
  {
    for(int k = 0; k < d_; ++k) {
      coordinates.push_back(FT(p[k]));
      internal::check_double_range(coordinates.back(), index);
    }
  }

  std::vector<FT> query_coordinates(const Point& q, std::size_t index = 0) const
  {
    const int d = internal::point_dimension<Kernel>(q);
    if(d != d_)
      throw Invalid_input("query " + std::to_string(index) + " has " + std::to_string(d) +
                            " coordinates, the training samples have " + std::to_string(d_), index);
    std::vector<FT> x;
    append_coordinates(q, x, index);
    return x;
  }

  static void check_k(std::size_t k, std::size_t available)
  {
    if(k == 0) throw Invalid_input("k must be at least 1");
    if(k > available)
      throw Invalid_input("k = " + std::to_string(k) + " exceeds the " + std::to_string(available) + " samples available");
  }

  // The k samples nearest to x (except `self`). Each sample's distance t to x is bracketed by
  // [lower, upper] computed in double: with coordinates within e of the true ones (e = 0 for double
  // input), the distance of the approximate points is within sqrt(d) e of t, and the rounding of
  // that distance is bounded by `internal::Distance_bracket`. A sample whose lower bound exceeds the k-th
  // smallest upper bound cannot be among the first k, so only the others are ordered exactly.
  std::vector<std::size_t> nearest_to(const std::vector<FT>& x, std::size_t k, std::size_t self) const
  {
    check_k(k, self == no_sample ? size_ : size_ - 1);
    const std::size_t n = size_, d = std::size_t(d_);
    std::vector<double> xa(d);
    double xe = 0;
    for(std::size_t j = 0; j < d; ++j) {
      const std::pair<double, double> r = CGAL::to_interval(x[j]);
      xa[j] = internal::interval_midpoint(r);
      if(r.first != r.second) // not a double: the interval's width and the midpoint's rounding
        xe = (std::max)(xe, (r.second - r.first) + (std::max)(std::abs(r.first), std::abs(r.second)) * 2 * unit);
    }
    const internal::Distance_bracket bracket(d_);
    std::vector<double> lower(n), upper(n);
    for(std::size_t i = 0; i < n; ++i) {
      const double* y = approximate_.data() + i * d;
      double s = 0;
      for(std::size_t j = 0; j < d; ++j) {
        const double t = xa[j] - y[j];
        s += t * t;
      }
      const double t = std::sqrt(s), shift = bracket.root_d() * (xe + error_[i]) * (1 + 4 * unit);
      if(std::isfinite(t)) {
        lower[i] = bracket.lower(t, shift);
        upper[i] = bracket.upper(t, shift);
      } else { // overflow: no bound from the scan
        lower[i] = 0;
        upper[i] = std::numeric_limits<double>::infinity();
      }
    }
    if(self != no_sample) lower[self] = upper[self] = std::numeric_limits<double>::infinity();
    std::vector<double> uppers(upper);
    std::nth_element(uppers.begin(), uppers.begin() + std::ptrdiff_t(k - 1), uppers.end());
    const double cut = uppers[k - 1];
    std::vector<std::size_t> candidates;
    for(std::size_t i = 0; i < n; ++i)
      if(i != self && lower[i] <= cut) candidates.push_back(i);
    // Ascending by exact distance, then index; the brackets settle most comparisons.
    const auto nearer = [&](std::size_t a, std::size_t b) {
      if(upper[a] < lower[b]) return true;
      if(upper[b] < lower[a]) return false;
      const Comparison_result c = exact_.compare_distance_from(x.data(), a, b);
      return c != EQUAL ? c == SMALLER : a < b;
    };
    if(candidates.size() > k) {
      std::partial_sort(candidates.begin(), candidates.begin() + std::ptrdiff_t(k), candidates.end(), nearer);
      candidates.resize(k);
    } else
      std::sort(candidates.begin(), candidates.end(), nearer);
    return candidates;
  }

  static constexpr double unit = std::numeric_limits<double>::epsilon() / 2;

  std::size_t size_ = 0;
  int d_ = 0;
  internal::Exact_coordinates<FT> exact_;
  std::vector<double> approximate_; // size_ * d_ doubles near the coordinates
  std::vector<double> error_;       // per sample, a bound on |approximate - exact| of its coordinates
  std::vector<Label> classes_;
  std::vector<std::size_t> class_of_;
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_NEAREST_NEIGHBOR_CLASSIFIER_H
