// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_TRAINING_NEIGHBORHOODS_H
#define CGAL_PROXIMITY_GRAPHS_TRAINING_NEIGHBORHOODS_H

#include <CGAL/Proximity_graphs/Training_set_selection.h>
#include <CGAL/Proximity_graphs/internal/training/Training_graph.h>
#include <CGAL/Proximity_graphs/parameters.h>

#include <CGAL/tags.h>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

the neighbours of every sample of `points` in the graph of `graph`: the other samples at the same
place, and every sample at a site adjacent to the sample's site (for `Training_graph::k_nearest_neighbors`
and `Training_graph::nearest_centroid_neighbors`, the samples at the k sites of its list). Pass the result to `edit_training_set()` or
`clean_training_set()` to apply several rules to one graph.

\tparam ConcurrencyTag passed to the graph construction
\tparam PointRange a range of points (through `point_map`) of any dimension; `Training_graph::delaunay`
        needs `Point_2`, `Point_3` or a `Point_d` of at most 6 dimensions
\param points the training samples
\param graph the graph and its parameters
\param np the named parameters of the graph functions (`point_map`, `geom_traits`)
\throws Invalid_input as the graph functions, for example with fewer than `r + 1` sites for the r-SIG
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Training_neighborhoods make_training_neighborhoods(const PointRange& points,
                                                   const Training_graph_options& graph = Training_graph_options(),
                                                   const NamedParameters& np = CGAL::parameters::default_values())
{
  return {internal::training_neighbors<ConcurrencyTag>(points, graph, np)};
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_TRAINING_NEIGHBORHOODS_H
