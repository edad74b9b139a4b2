// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_EXACT_RATIONALS_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_EXACT_RATIONALS_H

#include <CGAL/Exact_rational.h>
#include <CGAL/number_utils.h>

#include <sstream>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The certificates' numbers: input coordinates as exact rationals, and rationals as text.
template <class FT>
Exact_rational exact_rational_of(const FT& x)
{
  if constexpr(std::is_same<FT, double>::value) return Exact_rational(x);
  else return Exact_rational(CGAL::exact(x));
}

inline std::string fraction_text(const Exact_rational& x)
{
  std::ostringstream s;
  s << x; // "p/q", or "p" for an integer
  return s.str();
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_VERIFICATION_EXACT_RATIONALS_H
