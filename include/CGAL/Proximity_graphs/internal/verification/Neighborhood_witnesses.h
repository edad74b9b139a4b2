// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_NEIGHBORHOOD_WITNESSES_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_NEIGHBORHOOD_WITNESSES_H

#include <CGAL/Proximity_graphs/internal/arithmetic/Approximate_frame.h>
#include <CGAL/Proximity_graphs/internal/input/Input_sites.h>
#include <CGAL/Proximity_graphs/internal/metric/Point_kd_tree.h>
#include <CGAL/Proximity_graphs/internal/metric/Search_structure_choice.h>
#include <CGAL/Proximity_graphs/internal/verification/Exact_rationals.h>

#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The site of lowest input index in the open (or closed) β-lune of a pair of sites (β = 1: the
// diametral ball; β = 2: the lune of the RNG), the certificate of an extra edge of the lune graphs
// (manual, section "Verifying Other Implementations").
//
// The lune of p and q, of length L = |pq|, is the intersection of two balls of radius βL/2 whose
// centres lie (β - 1) L / 2 from the midpoint m on either side; for x in both, the parallelogram
// law gives |x - m|^2 = (|x - c1|^2 + |x - c2|^2) / 2 - |c1 - c2|^2 / 4 <= (2β - 1) L^2 / 4. So the
// lune lies in the ball of radius sqrt(2β - 1) L / 2 about m, searched in a kd-tree of the mapped
// sites with the frame's error bounds (and the rounding of m) added to its radius; each site found
// is then placed exactly, in increasing input index, and the first inside (closed: inside or on)
// is the witness.
template <class FT>
class Neighborhood_witnesses
{
public:
  explicit Neighborhood_witnesses(const Input_sites<FT>& input) : input_(input), frame_(frame_of(input))
  {
    tree_ = Point_kd_tree::of_points(input.d, input.size(), mapped_coordinates(input, frame_));
  }

  struct Witness
  {
    std::size_t site;  // input index
    Bounded_side side; // ON_BOUNDED_SIDE (strictly inside) or ON_BOUNDARY
  };

  // p and q are sites (input indices of representatives) at positions sp, sq of the input's sites.
  std::optional<Witness> lowest(std::size_t sp, std::size_t sq, const FT& beta, bool closed) const
  {
    const int d = input_.d;
    const std::size_t p = input_.input_index[sp], q = input_.input_index[sq];
    const double u = Approximate_frame::unit;
    std::vector<double> x(static_cast<std::size_t>(d)), m(static_cast<std::size_t>(d));
    for(int k = 0; k < d; ++k) {
      x[std::size_t(k)] = frame_.map(input_.exact.approximate_coordinate(p, k), k);
      m[std::size_t(k)] = frame_.map(input_.exact.approximate_coordinate(q, k), k);
    }
    const double length = frame_.upper(std::sqrt(frame_.squared_distance(x.data(), m.data())));
    for(int k = 0; k < d; ++k) m[std::size_t(k)] = (x[std::size_t(k)] + m[std::size_t(k)]) / 2;
    const double b = CGAL::to_interval(beta).second;
    const double factor = std::sqrt((2 * b - 1) * (1 + 4 * u)) * (1 + 4 * u) / 2;
    // m is the rounded midpoint of two mapped points: off the true one by at most their coordinate
    // error and one rounding per coordinate (mapped coordinates are at most 1 in magnitude).
    const double shift = std::sqrt(double(d)) * (frame_.coordinate_error + 2 * u) * (1 + 4 * u);
    const double bound = frame_.approximate_squared_bound((factor * length + shift) * (1 + 4 * u));

    std::vector<std::size_t> found;
    tree_->for_each_in_ball(m.data(), bound, [&](std::size_t position, double) {
      const std::size_t v = input_.input_index[tree_->order()[position]];
      if(v != p && v != q) found.push_back(v);
    });
    std::sort(found.begin(), found.end());
    for(std::size_t v : found) {
      const Bounded_side side = beta == FT(1)
                                  ? side_of(input_.exact.diametral_ball_sign(p, q, v))
                                  : input_.exact.lune_side(p, q, v, beta);
      if(side == ON_BOUNDED_SIDE || (closed && side == ON_BOUNDARY)) return Witness{v, side};
    }
    return std::nullopt;
  }

  // The rank of site j among the sites by distance from site i (input indices of representatives at
  // positions si, sj): 1 + the number of sites v other than i nearer to i than j, or as near with a
  // lower index (the order of the k-nearest-neighbour lists). The sites within the distance's upper
  // bound are counted exactly.
  std::size_t rank(std::size_t si, std::size_t sj) const
  {
    const int d = input_.d;
    const std::size_t i = input_.input_index[si], j = input_.input_index[sj];
    std::vector<double> x(static_cast<std::size_t>(d)), y(static_cast<std::size_t>(d));
    for(int k = 0; k < d; ++k) {
      x[std::size_t(k)] = frame_.map(input_.exact.approximate_coordinate(i, k), k);
      y[std::size_t(k)] = frame_.map(input_.exact.approximate_coordinate(j, k), k);
    }
    const double length = frame_.upper(std::sqrt(frame_.squared_distance(x.data(), y.data())));
    std::size_t nearer = 0;
    tree_->for_each_in_ball(x.data(), frame_.approximate_squared_bound(length), [&](std::size_t position, double) {
      const std::size_t v = input_.input_index[tree_->order()[position]];
      if(v == i || v == j) return;
      const Comparison_result c = input_.exact.compare_distance(i, v, j);
      if(c == SMALLER || (c == EQUAL && v < j)) ++nearer;
    });
    return nearer + 1;
  }

  // The exact values of the test of v against the ball or lune of p and q (input indices), as
  // Edge_report::values describes them.
  std::vector<std::string> values(std::size_t p, std::size_t q, std::size_t v, const FT& beta) const
  {
    const int d = input_.d;
    const auto& e = input_.exact;
    const auto x = [&](std::size_t i, int k) -> Exact_rational { return exact_rational_of(e.coordinate(i, k)); };
    const auto dot = [&](std::size_t a, std::size_t b, std::size_t c, std::size_t f) -> Exact_rational {
      Exact_rational s(0);
      for(int k = 0; k < d; ++k) s += (x(a, k) - x(b, k)) * (x(c, k) - x(f, k));
      return s;
    };
    if(beta == FT(1)) return {fraction_text(dot(v, p, v, q))};
    const Exact_rational b = exact_rational_of(beta);
    const Exact_rational at_p = b * dot(v, p, q, p) - dot(v, p, v, p);
    const Exact_rational at_q = b * dot(v, q, p, q) - dot(v, q, v, q);
    return {fraction_text(at_p), fraction_text(at_q)};
  }

private:
  static Bounded_side side_of(Sign s)
  {
    return s == NEGATIVE ? ON_BOUNDED_SIDE : (s == ZERO ? ON_BOUNDARY : ON_UNBOUNDED_SIDE);
  }

  const Input_sites<FT>& input_;
  Approximate_frame frame_;
  std::unique_ptr<Point_kd_tree> tree_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_NEIGHBORHOOD_WITNESSES_H
