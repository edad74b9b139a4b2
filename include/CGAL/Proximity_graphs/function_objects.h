// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_FUNCTION_OBJECTS_H
#define CGAL_PROXIMITY_GRAPHS_FUNCTION_OBJECTS_H

#include <CGAL/enum.h>
#include <CGAL/number_utils.h>
#include <CGAL/Uncertain.h>

namespace CGAL {
namespace Proximity_graphs {
namespace Functors {

/*!
\ingroup PkgProximityGraphsRef

Position of a point `v` relative to the lune of the β-skeleton of `p` and `q`, \f$ \beta \ge 1 \f$:
the intersection of the two balls of radius \f$ \beta\,|pq|/2 \f$ centred at
\f$ (1-\beta/2)p + (\beta/2)q \f$ and \f$ (1-\beta/2)q + (\beta/2)p \f$.

Expanding \f$ |v - p - (\beta/2)(q-p)|^2 < (\beta/2)^2 |pq|^2 \f$ gives the division-free form used
here: `v` is strictly inside the first ball iff \f$ \beta\,(v-p)\cdot(q-p) > |pv|^2 \f$, and inside
the second iff \f$ \beta\,(v-q)\cdot(p-q) > |qv|^2 \f$. Degree 2 in the coordinates, so a filtered
kernel decides it exactly. β = 1 is the diametral ball of the Gabriel graph, β = 2 the lune of the
relative neighbourhood graph.

The computation is written once for any kernel `K` (`Point`, `Vector` and `FT` of one dimension);
`Proximity_graph_traits_2` and `Proximity_graph_traits_3` wrap it in a `Filtered_predicate` when `K`
is a filtered kernel.

\returns `ON_BOUNDED_SIDE` if `v` is strictly inside both balls, `ON_UNBOUNDED_SIDE` if it is
strictly outside one of them, and `ON_BOUNDARY` otherwise. `p` and `q` themselves are on the boundary.
*/
template <class K, class Point, class Vector>
class Side_of_beta_lune
{
public:
  /// the result type
  typedef Bounded_side result_type;
  /// the number type of the kernel
  typedef typename K::FT FT;

  /// returns the side of `v` with respect to the β-lune of `p` and `q`; `beta` must be at least 1
  result_type operator()(const Point& p, const Point& q, const Point& v, const FT& beta) const
  {
    // Written with Uncertain-aware tests so that an interval kernel answers whenever one of the
    // two signs already decides, and throws (falls back to exact) only when it must.
    const Vector pq = q - p, pv = v - p, qv = v - q;
    const FT in_p = beta * (pv * pq) - pv * pv;  // > 0: strictly inside the ball on p's side
    const auto sp = CGAL::sign(in_p);
    if(CGAL::certainly(sp == NEGATIVE))
      return ON_UNBOUNDED_SIDE;
    const FT in_q = - beta * (qv * pq) - qv * qv; // (v-q).(p-q) = -(qv.pq)
    const auto sq = CGAL::sign(in_q);
    if(CGAL::certainly(sq == NEGATIVE))
      return ON_UNBOUNDED_SIDE;
    const Sign a = sp, b = sq; // may throw Uncertain_conversion_exception: the filter then fails
    if(a == NEGATIVE || b == NEGATIVE)
      return ON_UNBOUNDED_SIDE;
    return (a == POSITIVE && b == POSITIVE) ? ON_BOUNDED_SIDE : ON_BOUNDARY;
  }
};

/// \ingroup PkgProximityGraphsRef
/// `Side_of_beta_lune` on `K::Point_2`.
template <class K>
using Side_of_beta_lune_2 = Side_of_beta_lune<K, typename K::Point_2, typename K::Vector_2>;

/// \ingroup PkgProximityGraphsRef
/// `Side_of_beta_lune` on `K::Point_3`.
template <class K>
using Side_of_beta_lune_3 = Side_of_beta_lune<K, typename K::Point_3, typename K::Vector_3>;

} // namespace Functors
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_FUNCTION_OBJECTS_H
