// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_UNIT_DISK_GRAPH_H
#define CGAL_PROXIMITY_GRAPHS_UNIT_DISK_GRAPH_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/internal/metric/Influence_graphs.h>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

computes the unit disk graph of radius `R` of a point set in any dimension: `pq` is an edge iff
\f$ |pq|^2 \le R^2 \f$ (or `<` with `strict(true)`), decided exactly, `R` included: with an exact
kernel `R` may be any exact number (for instance a rational), with `double` coordinates it is the
double given.

Algorithm: a uniform grid of cells at least `R` wide (the kd-tree for clustered input and
dimensions above 3), each site compared with the sites of the cells its ball meets; output
sensitive, linear on average for a fixed mean degree.

\tparam Radius a number type convertible to the kernel's `FT`

\param points the input points (`Point_2`, `Point_3` or `Point_d` of a \cgal kernel)
\param radius the radius R, finite and positive
\param out receives the edges `(i, j)`, `i < j`, in ascending order
\param np the named parameters `point_map`, `geom_traits`, `strict`, `duplicates`,
       `duplicate_groups_output` and `spatial_index`, as for `make_r_sphere_of_influence_graph()`

\throws Invalid_input if `R` is not positive or not finite, if a coordinate is not finite, if the
points have different dimensions, or on duplicates with `Duplicates_policy::reject`
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class Radius, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator unit_disk_graph(const PointRange& points, const Radius& radius, OutputIterator out,
                               const NamedParameters& np = CGAL::parameters::default_values())
{
  const Edge_list g = internal::unit_disk_graph<ConcurrencyTag>(points, radius, np);
  internal::report_duplicate_groups(g.duplicate_groups, np);
  for(const Edge& e : g.edges) *out++ = e;
  return out;
}

/*!
\ingroup PkgProximityGraphsRef
The unit disk graph as an `Edge_list`; the parameters are those of `unit_disk_graph()`.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class Radius,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Edge_list make_unit_disk_graph(const PointRange& points, const Radius& radius,
                               const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::unit_disk_graph<ConcurrencyTag>(points, radius, np);
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_UNIT_DISK_GRAPH_H
