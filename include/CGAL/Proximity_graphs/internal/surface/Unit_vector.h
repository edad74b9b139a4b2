// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_UNIT_VECTOR_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_UNIT_VECTOR_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The unit vector along (x, y, z), or nothing if a component is not finite or all are zero. The
// components are first scaled by the power of two that brings the largest into [1, 2): the
// scaling is exact, and the sum of squares then neither overflows (components near 1e308) nor
// underflows (subnormal components such as 1e-320), so that every nonzero finite vector has a
// direction.
inline std::optional<std::array<double, 3>> unit_vector(double x, double y, double z)
{
  if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return std::nullopt;
  const double largest = (std::max)(std::abs(x), (std::max)(std::abs(y), std::abs(z)));
  if(largest == 0) return std::nullopt;
  const int exponent = std::ilogb(largest);
  const std::array<double, 3> v{{std::ldexp(x, -exponent), std::ldexp(y, -exponent), std::ldexp(z, -exponent)}};
  const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return std::array<double, 3>{{v[0] / length, v[1] / length, v[2] / length}};
}

// "1st", "2nd", "3rd", "4th", ..., "11th", "12th", "13th", "21st": how the messages of the
// surface name the point at position i of an input range (the (i + 1)-th), so that no message
// counts from 0 while Invalid_input::index() keeps the position.
inline std::string ordinal(std::size_t n)
{
  const std::size_t tens = n % 100, units = n % 10;
  const char* suffix = (tens >= 11 && tens <= 13) ? "th" : units == 1 ? "st" : units == 2 ? "nd" : units == 3 ? "rd" : "th";
  return std::to_string(n) + suffix;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_UNIT_VECTOR_H
