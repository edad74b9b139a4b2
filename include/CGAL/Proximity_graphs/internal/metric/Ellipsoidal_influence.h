// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_ELLIPSOIDAL_INFLUENCE_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_ELLIPSOIDAL_INFLUENCE_H

#include <CGAL/Proximity_graphs/Ellipsoidal_influence_graph.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/parameters.h>
#include <CGAL/Proximity_graphs/internal/metric/Influence_graphs.h>
#include <CGAL/Proximity_graphs/internal/metric/Local_ellipsoids.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The test d(p,q) <= rho_p + rho_q of two sites (positions) on their ellipsoids (manual, section
// "Ellipsoids of Influence"): floating-point bounds first, the exact predicate when they do not
// decide. In frame units, with w~ the difference of the mapped coordinates, off the true w by at
// most eps = delta + 2u |w~| in length:
//  - N = w^T S w differs from w~^T S w~ by at most |S| eps (2 |w~| + eps), |S| <= the largest
//    absolute row sum, and evaluating w~^T S w~ rounds by at most 2.02 d u |S| |w~|^2;
//  - with the bounds of r_p from the frame, a = N / (s^2 r_p^2) lies in [a_lo, a_hi], and the
//    edge condition 1 <= 1/sqrt(a_p) + 1/sqrt(a_q) is decreasing in both.
// D is the dimension, or 0 for any.
template <int D, class Sites>
class Ellipsoid_edge_test
{
public:
  Ellipsoid_edge_test(const Sites& sites, const Local_ellipsoids& shapes, const std::vector<double>& radius,
                      const Huge_page_vector<std::uint32_t>& witness, bool strict)
    : sites_(sites), shapes_(shapes), witness_(witness), strict_(strict), d_(shapes.dimension()), site_(sites.size())
  {
    const Approximate_frame& f = sites.frame();
    for(std::size_t p = 0; p < sites.size(); ++p) {
      const double r_low = f.lower(radius[p]), r_high = f.upper(radius[p]), s = shapes.scale(p);
      Site& t = site_[p];
      t.reach = shapes.reach(p) * r_high * (1 + 4 * unit);
      t.m_high = s * s * r_high * r_high * (1 + 8 * unit);
      t.m_low = s * s * r_low * r_low * (1 - 8 * unit);
    }
  }

  // an upper bound of the radius of E_p in any direction, frame units
  double reach(std::size_t p) const { return site_[p].reach; }

  // `s` is the approximate squared distance of p and q
  bool operator()(std::size_t p, std::size_t q, double s) const
  {
    const Approximate_frame& f = sites_.frame();
    const Site& a = site_[p];
    const Site& b = site_[q];
    if(s > f.approximate_squared_bound((a.reach + b.reach) * (1 + 4 * unit))) return false;
    const int d = dimension();
    const double* x = sites_.point(p);
    const double* y = sites_.point(q);
    double small[D > 0 ? D : 16];
    std::vector<double> big;
    double* w = small;
    if(D == 0 && d > 16) {
      big.resize(std::size_t(d));
      w = big.data();
    }
    double w2 = 0;
    for(int k = 0; k < d; ++k) {
      w[k] = y[k] - x[k];
      w2 += w[k] * w[k];
    }
    const double length = std::sqrt(w2);
    const double eps = (f.delta + 2 * unit * length) * (1 + 4 * unit);
    // One ellipsoid that reaches the other end (a < 1) decides alone; both far short of it
    // (a > 4: each radius below half the distance) decide without a square root.
    const Bounds bp = bounds(p, a, w, w2, length, eps);
    if(bp.high < 1) return true;
    const Bounds bq = bounds(q, b, w, w2, length, eps);
    if(bq.high < 1) return true;
    if(bp.low > 4 && bq.low > 4) return false;
    const double inf = std::numeric_limits<double>::infinity();
    const double high = (root_inverse(bp.low, inf) + root_inverse(bq.low, inf)) * (1 + 8 * unit);
    if(high < 1) return false;
    const double low = (root_inverse(bp.high, 0) + root_inverse(bq.high, 0)) * (1 - 8 * unit);
    if(low > 1) return true;
    const Comparison_result c = sites_.exact().compare_distance_to_ellipsoid_sum(
      p, witness_[p], shapes_.shape(p), shapes_.scale(p), q, witness_[q], shapes_.shape(q), shapes_.scale(q));
    return c == SMALLER || (c == EQUAL && !strict_);
  }

private:
  static constexpr double unit = Approximate_frame::unit;

  struct Site
  {
    double reach, m_high, m_low; // frame units: the reach, and bounds of s^2 r_p^2
  };
  struct Bounds
  {
    double low, high; // of a = N / (s^2 r^2)
  };

  int dimension() const { return D > 0 ? D : d_; }
  static double root_inverse(double a, double at_zero) { return a > 0 ? 1 / std::sqrt(a) : (a == 0 ? at_zero : 0); }

  Bounds bounds(std::size_t p, const Site& t, const double* w, double w2, double length, double eps) const
  {
    const int d = dimension();
    const double* s = shapes_.shape(p);
    double n = 0;
    for(int j = 0; j < d; ++j) {
      double row = 0;
      for(int k = 0; k < d; ++k) row += s[j * d + k] * w[k];
      n += row * w[j];
    }
    const double norm = shapes_.norm(p);
    const double error = (norm * eps * (2 * length + eps) + 2.02 * double(d) * unit * norm * w2) * (1 + 8 * unit) +
                         8 * double(d) * std::numeric_limits<double>::denorm_min();
    Bounds b;
    b.low = (n - error) / t.m_high * (1 - 4 * unit);
    b.high = t.m_low > 0 ? (n + error) / t.m_low * (1 + 4 * unit) : std::numeric_limits<double>::infinity();
    if(!(b.low > 0)) b.low = 0; // a is positive: S is positive definite and w is not 0
    return b;
  }

  const Sites& sites_;
  const Local_ellipsoids& shapes_;
  const Huge_page_vector<std::uint32_t>& witness_;
  bool strict_;
  int d_;
  std::vector<Site> site_;
};

// The ellipsoid edges as position pairs, with the test for the dimension.
template <class Sites>
typename Sites::Edge_chunks ellipsoid_edges(const Sites& sites, const Local_ellipsoids& shapes,
                                            const std::vector<double>& radius,
                                            const Huge_page_vector<std::uint32_t>& witness, bool strict)
{
  const auto run = [&](const auto& test) {
    return sites.edges_within_reach([&](std::size_t p) { return test.reach(p); }, test);
  };
  if(shapes.dimension() == 2) return run(Ellipsoid_edge_test<2, Sites>(sites, shapes, radius, witness, strict));
  if(shapes.dimension() == 3) return run(Ellipsoid_edge_test<3, Sites>(sites, shapes, radius, witness, strict));
  return run(Ellipsoid_edge_test<0, Sites>(sites, shapes, radius, witness, strict));
}

template <class NP>
std::size_t pca_neighbors_of(const NP& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::pca_neighbors), std::size_t(8));
}

template <class NP>
double minimum_axis_ratio_of(const NP& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::minimum_axis_ratio), 0.25);
}

template <class ConcurrencyTag, class PointRange, class NP>
Ellipsoidal_influence_graph ellipsoidal_sphere_of_influence_graph(const PointRange& points, std::size_t r, const NP& np)
{
  if(r == 0) throw Invalid_input("r must be at least 1");
  const std::size_t k = pca_neighbors_of(np);
  if(k == 0) throw Invalid_input("the number of PCA neighbours must be at least 1");
  const double ratio = minimum_axis_ratio_of(np);
  if(!(ratio > 0 && ratio <= 1)) throw Invalid_input("the minimum axis ratio must be a number in (0, 1]");
  const bool prune = !parameters::is_default_parameter<NP, internal_np::prune_factor_t>::value;
  const double factor = parameters::choose_parameter(parameters::get_parameter(np, internal_np::prune_factor), 0.0);
  if(prune && !(std::isfinite(factor) && factor >= 0))
    throw Invalid_input("the prune factor must be a finite number at least 0");

  const auto input = read_input_sites(points, np);
  const std::size_t needed = (std::max)(r, k) + 1;
  if(input.size() < needed)
    throw Invalid_input("the ellipsoidal " + std::to_string(r) + "-sphere-of-influence graph with " + std::to_string(k) +
                        " PCA neighbours needs at least " + std::to_string(needed) + " distinct points, there are " +
                        std::to_string(input.size()));
  const int d = input.exact.dimension();
  const Approximate_frame frame = influence_frame_of(input);
  const auto sites_pointer =
    make_influence_sites<ConcurrencyTag>(input, frame, spatial_index_of(np), points_per_cell((std::max)(r, k)));
  const auto& sites = *sites_pointer;

  // One search for the r-th neighbour (the radius) and the k nearest (the orientation).
  Huge_page_vector<std::uint32_t> witness(sites.size());
  Local_ellipsoids shapes(d, sites.size(), ratio);
  sites.for_each_nearest_neighbors((std::max)(r, k), [&](std::size_t p, const std::vector<std::uint32_t>& row) {
    witness[p] = row[r - 1];
    shapes.set(p, sites.point(p), k, [&](std::size_t j) { return sites.point(row[j]); });
  });
  std::vector<double> radius(sites.size()); // frame units
  for(std::size_t p = 0; p < sites.size(); ++p) radius[p] = sites.approximate_distance(p, witness[p]);

  Ellipsoidal_influence_graph g;
  g.number_of_points = input.number_of_points;
  g.r = r;
  g.dimension = d;
  g.pca_neighbors = k;
  g.minimum_axis_ratio = ratio;
  g.duplicate_groups = input.duplicate_groups;
  const auto local = ellipsoid_edges(sites, shapes, radius, witness, strict_of(np));
  g.edges = sorted_input_edges<ConcurrencyTag>(local, sites.input_index());
  resize_on_huge_pages(g.is_virtual, g.edges.size());

  const Huge_page_vector<std::uint32_t> position = positions_of_points(input, sites);
  assign_radii(input, sites, witness, position, g);
  const std::size_t n = input.number_of_points, dd = std::size_t(d) * std::size_t(d);
  g.shape.resize(n * dd);
  g.axes.resize(n * dd);
  g.semi_axes.resize(n * std::size_t(d));
  g.scale.resize(n);
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t p = position[i];
    std::copy_n(shapes.shape(p), dd, g.shape.data() + i * dd);
    std::copy_n(shapes.axes(p), dd, g.axes.data() + i * dd);
    g.scale[i] = shapes.scale(p);
    for(int j = 0; j < d; ++j) g.semi_axes[i * std::size_t(d) + std::size_t(j)] = shapes.stretch(p)[j] * g.scale[i] * g.radius[i];
  }
  if(prune && !g.edges.empty()) mark_virtual_edges(input, sites, position, factor, g);
  return g;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_ELLIPSOIDAL_INFLUENCE_H
