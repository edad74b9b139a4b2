// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_DUPLICATE_POINTS_H
#define CGAL_PROXIMITY_GRAPHS_DUPLICATE_POINTS_H

#include <CGAL/Proximity_graphs/Duplicates_policy.h>
#include <CGAL/Proximity_graphs/internal/input/Point_range.h>
#include <CGAL/Proximity_graphs/internal/input/Input_sites.h>

#include <CGAL/Named_function_parameters.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

returns the groups of exactly coincident points of `points`, as every graph reports them in
`Edge_list::duplicate_groups`: each group sorted ascending, with at least two members, the groups
sorted by their first (lowest) member, which represents the group in the graphs.

\tparam PointRange a range of points of any dimension (through `point_map`)
\param points the points
\param np `point_map` and `geom_traits` (a model of `ProximityGraphKernel_d`); a `duplicates` policy is ignored
\throws Invalid_input on a coordinate that is not finite or points of different dimensions
*/
template <class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<std::vector<std::size_t>> find_duplicate_groups(const PointRange& points,
                                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  // exact comparisons only: any finite coordinate will do, also beyond the range of double; the
  // groups are the result, so the `duplicates` policy does not apply
  return internal::read_input_sites(points, internal::extend(np).duplicates(Duplicates_policy::merge), false)
    .duplicate_groups;
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_DUPLICATE_POINTS_H
