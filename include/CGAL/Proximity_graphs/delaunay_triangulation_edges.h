// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_DELAUNAY_TRIANGULATION_EDGES_H
#define CGAL_PROXIMITY_GRAPHS_DELAUNAY_TRIANGULATION_EDGES_H

#include <CGAL/Proximity_graphs/internal/front_end/Graph_front_end.h>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

computes the edges of the Delaunay triangulation that \cgal builds for a 2D or 3D point set, or
for `Point_d` points of CGAL's dD kernels (`Epick_d`, `Epeck_d`, fixed or dynamic dimension) in at
most 6 dimensions (with `CGAL::Delaunay_triangulation`; points in a lower-dimensional affine
subspace are triangulated inside it).

On degenerate input (co-circular or co-spherical points) a Delaunay triangulation is not
unique; this is the one \cgal's `Delaunay_triangulation_2` / `_3` / `Delaunay_triangulation` builds (its symbolic perturbation makes
it deterministic for a given input). Use `delaunay_graph()` for the unique graph of the definition.

Sites are the distinct points of the range (see `Duplicates_policy`); vertex `i` is the point at
position `i` of `points`. Fewer than two sites give no edge.

\tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
        `CGAL::Parallel_if_available_tag`; the parallel run gives the same output.
\tparam PointRange a model of `ConstRange` whose value type is the key type of the point map
\tparam OutputIterator an output iterator accepting `std::pair<std::size_t, std::size_t>`

\param points the input points
\param out receives the edges `(i, j)`, `i < j`, in ascending order

\param np optional named parameters among:
\cgalNamedParamsBegin
  \cgalParamNBegin{point_map}
    \cgalParamDescription{a property map from the range's value type to the points}
    \cgalParamType{a model of `ReadablePropertyMap` whose value type is `Point_2`, `Point_3` or `Point_d`}
    \cgalParamDefault{`CGAL::Identity_property_map`}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{the traits class}
    \cgalParamType{a model of `ProximityGraphTraits_2` or `ProximityGraphTraits_3`; for `Point_d`, the dD kernel}
    \cgalParamDefault{`Proximity_graph_traits_2<K>` or `Proximity_graph_traits_3<K>`, `K` the kernel of the point type; for `Point_d`, `K`}
  \cgalParamNEnd
  \cgalParamNBegin{duplicates}
    \cgalParamDescription{what to do with coincident points}
    \cgalParamType{`Duplicates_policy`}
    \cgalParamDefault{`Duplicates_policy::merge`}
  \cgalParamNEnd
  \cgalParamNBegin{duplicate_groups_output}
    \cgalParamDescription{receives each group of coincident points as a sorted `std::vector<std::size_t>`}
    \cgalParamType{an output iterator}
    \cgalParamDefault{the groups are not reported}
  \cgalParamNEnd
\cgalNamedParamsEnd

\returns the output iterator after the last edge
\throws Invalid_input if a coordinate is not finite, on duplicates with `Duplicates_policy::reject`,
        if `Point_d` points have different dimensions or more than 6 coordinates
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator delaunay_triangulation_edges(const PointRange& points, OutputIterator out,
          const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::graph_of_points<ConcurrencyTag>(points, internal::Lune_family::triangulation_edges,
                                                   typename internal::Point_range_helper<PointRange, NamedParameters>::Geom_traits::FT(1), out, np);
}

/*!
\ingroup PkgProximityGraphsRef

computes the edges of the Delaunay triangulation that \cgal builds for a 2D or 3D point set, or for
`Point_d` points in at most 6 dimensions, and returns it as an `Edge_list` (edges and duplicate groups).
The parameters are those of `delaunay_triangulation_edges()`.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Edge_list make_delaunay_triangulation_edges(const PointRange& points, const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::edge_list_of_points<ConcurrencyTag>(points, internal::Lune_family::triangulation_edges,
                                                       typename internal::Point_range_helper<PointRange, NamedParameters>::Geom_traits::FT(1), np);
}

/*!
\ingroup PkgProximityGraphsRef

computes the same graph on an existing `CGAL::Delaunay_triangulation_2` or `_3` instead of
building one. Its vertex base must store a `std::size_t` info (for example
`CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K>`): the infos are the indices the edges
are reported with. Points the triangulation merged as duplicates are simply absent.
The named parameters `geom_traits` apply.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class Traits, class Tds, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator delaunay_triangulation_edges(const CGAL::Delaunay_triangulation_2<Traits, Tds>& triangulation, OutputIterator out,
          const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::graph_of_triangulation<ConcurrencyTag>(triangulation, internal::Lune_family::triangulation_edges,
                                                          1, out, np);
}

/// \ingroup PkgProximityGraphsRef
/// The same as the previous function, for a `CGAL::Delaunay_triangulation_3`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Traits, class Tds, class Location_policy,
          class OutputIterator, class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator delaunay_triangulation_edges(const CGAL::Delaunay_triangulation_3<Traits, Tds, Location_policy>& triangulation,
          OutputIterator out, const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::graph_of_triangulation<ConcurrencyTag>(triangulation, internal::Lune_family::triangulation_edges,
                                                          1, out, np);
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_DELAUNAY_TRIANGULATION_EDGES_H
