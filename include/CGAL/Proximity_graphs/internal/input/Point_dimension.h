// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_INPUT_POINT_DIMENSION_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_INPUT_POINT_DIMENSION_H

#include <type_traits>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

template <class K, class P, class = void>
struct Is_point_2 : std::false_type {};
template <class K, class P>
struct Is_point_2<K, P, std::void_t<typename K::Point_2>> : std::is_same<P, typename K::Point_2> {};
template <class K, class P, class = void>
struct Is_point_3 : std::false_type {};
template <class K, class P>
struct Is_point_3<K, P, std::void_t<typename K::Point_3>> : std::is_same<P, typename K::Point_3> {};

// The number of coordinates of a point of kernel K: 2 or 3 for `Point_2` and `Point_3`, else asked
// of the dD kernel (`Epick_d`, `Epeck_d`, fixed or dynamic dimension), whose points all answer it.
template <class Kernel, class Point>
int point_dimension(const Point& p)
{
  if constexpr(Is_point_2<Kernel, Point>::value) return 2;
  else if constexpr(Is_point_3<Kernel, Point>::value) return 3;
  else return int(Kernel().point_dimension_d_object()(p));
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_INPUT_POINT_DIMENSION_H
