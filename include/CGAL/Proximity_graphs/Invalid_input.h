// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INVALID_INPUT_H
#define CGAL_PROXIMITY_GRAPHS_INVALID_INPUT_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

Exception thrown by every function of the package when the *input* (as opposed to the way the
function is called) is unusable: a coordinate that is not finite, a parameter out of its range
(for example \f$ \beta < 1 \f$), or duplicate points when `Duplicates_policy::reject` is requested.

Programming errors (a precondition on a type, a broken triangulation passed in) are reported with
`CGAL_precondition` instead, as in the rest of \cgal.

The message names the offending point by its position in the input range when there is one.
*/
class Invalid_input : public std::invalid_argument
{
public:
  /// an error about the whole input
  explicit Invalid_input(const std::string& what)
    : std::invalid_argument(what), index_(npos) {}

  /// an error about the point at position `index` of the input range
  Invalid_input(const std::string& what, std::size_t index)
    : std::invalid_argument(what), index_(index) {}

  /// value of `index()` when the error is not about one point
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  /// position in the input range of the point the error is about, or `npos`
  std::size_t index() const { return index_; }

private:
  std::size_t index_;
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INVALID_INPUT_H
