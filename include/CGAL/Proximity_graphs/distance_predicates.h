// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_DISTANCE_PREDICATES_H
#define CGAL_PROXIMITY_GRAPHS_DISTANCE_PREDICATES_H

#include <CGAL/Proximity_graphs/internal/arithmetic/Exact_coordinates.h>
#include <CGAL/Proximity_graphs/internal/input/Point_dimension.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/enum.h>

#include <type_traits>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The coordinates of a few points of one kernel as an `Exact_coordinates` (point i at position i).
template <class Point>
auto exact_coordinates_of(std::initializer_list<const Point*> points)
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  typedef typename Kernel::FT FT;
  const int d = point_dimension<Kernel>(**points.begin());
  std::vector<FT> c;
  for(const Point* p : points)
    for(int k = 0; k < d; ++k) c.push_back(FT((*p)[k]));
  return Exact_coordinates<FT>(d, std::move(c));
}

} // namespace internal

/*!
\ingroup PkgProximityGraphsRef

compares \f$ d(p,q) \f$ with \f$ d(p,p_w) + d(q,q_w) \f$, the sum of the radii of the spheres of
influence of `p` and `q` whose r-th nearest neighbours are `p_w` and `q_w`: `SMALLER` when the
spheres overlap, `EQUAL` when they touch, `LARGER` when they are apart.

Exact for any kernel, without square roots: with \f$ a = |pq|^2, b = |pp_w|^2, c = |qq_w|^2 \f$ and
\f$ t = a - b - c \f$, \f$ d(p,q) < r_p + r_q \f$ iff \f$ t < 0 \f$ or \f$ t^2 < 4bc \f$. With double
coordinates it is evaluated with interval arithmetic and, when that does not decide, exactly.

\tparam Point `Point_2`, `Point_3` or `Point_d` of a \cgal kernel whose number type is `double` or exact
*/
template <class Point>
Comparison_result compare_distance_to_radius_sum(const Point& p, const Point& p_witness, const Point& q,
                                                 const Point& q_witness)
{
  return internal::exact_coordinates_of<Point>({&p, &p_witness, &q, &q_witness}).compare_distance_to_radius_sum(0, 1, 2, 3);
}

/*!
\ingroup PkgProximityGraphsRef

compares \f$ |pq|^2 \f$ with \f$ R^2 \f$ exactly (the unit-disk test), `radius` being converted to the
kernel's number type (so it is exact with an exact kernel, and the given double otherwise).
*/
template <class Point, class Radius>
Comparison_result compare_squared_distance_to_squared_radius(const Point& p, const Point& q, const Radius& radius)
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel::FT FT;
  return internal::exact_coordinates_of<Point>({&p, &q}).compare_squared_distance(0, 1, FT(radius));
}

/*!
\ingroup PkgProximityGraphsRef

compares \f$ |pa|^2 \f$ with \f$ |pb|^2 \f$ exactly: whether `a` is nearer to `p` than `b` is, the
decision the nearest-neighbour searches are made of.
*/
template <class Point>
Comparison_result compare_distance_to_point(const Point& p, const Point& a, const Point& b)
{
  return internal::exact_coordinates_of<Point>({&p, &a, &b}).compare_distance(0, 1, 2);
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_DISTANCE_PREDICATES_H
