// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_ARITHMETIC_DISTANCE_BRACKET_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_ARITHMETIC_DISTANCE_BRACKET_H

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// Bounds on an exact Euclidean distance in d dimensions from the distance t computed in double
// between approximate points. The double sum of d squares is within (d + 2) u of its value, plus
// d 2^-1074 for squares that underflow (`tiny`), and the square root adds u; `relative` is
// (d + 4) u (1.01), about twice that, which also covers the roundings of the bounds' own sums.
// `shift` is the caller's bound on how far, in total, the approximate points are from the exact
// ones (each of its terms carrying a factor 1 + 4u). A t that is not finite gives no bound.
class Distance_bracket
{
public:
  static constexpr double unit = std::numeric_limits<double>::epsilon() / 2;

  explicit Distance_bracket(int d)
    : relative_((double(d) + 4) * unit * 1.01), tiny_(std::sqrt(double(d) * 4.9e-324) * 1.01),
      root_d_(std::sqrt(double(d)) * (1 + 4 * unit))
  {}

  // sqrt(d), rounded up: turns a bound per coordinate into a bound on the distance.
  double root_d() const { return root_d_; }
  double lower(double t, double shift) const { return (std::max)(0.0, t * (1 - relative_) - tiny_ - shift); }
  double upper(double t, double shift) const { return t * (1 + relative_) + tiny_ + shift; }

private:
  double relative_, tiny_, root_d_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_ARITHMETIC_DISTANCE_BRACKET_H
