// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_EUCLIDEAN_MINIMUM_SPANNING_TREE_H
#define CGAL_PROXIMITY_GRAPHS_EUCLIDEAN_MINIMUM_SPANNING_TREE_H

#include <CGAL/Proximity_graphs/internal/front_end/Graph_front_end.h>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

computes the Euclidean minimum spanning tree of a point set in 2D, 3D or any dimension.

Among trees of minimum total length, the one that Kruskal's algorithm selects when edges are
ordered by exact length and equal lengths by their pair of indices: the result is unique and does not
depend on the order of the input beyond the indices. It has one edge less than there are sites.

Algorithm: Kruskal's algorithm over the Delaunay edges that are not removed by a vertex of an incident
cell lying in their open lune or closed diametral ball (such edges are never in the tree). Lengths are
compared exactly.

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
    \cgalParamType{a model of `ReadablePropertyMap` whose value type is `Point_2`, `Point_3` or a `Point_d` of a dD kernel}
    \cgalParamDefault{`CGAL::Identity_property_map`}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{the traits class}
    \cgalParamType{a model of `ProximityGraphTraits_2` or `ProximityGraphTraits_3`}
    \cgalParamDefault{`Proximity_graph_traits_2<K>` or `Proximity_graph_traits_3<K>`, `K` the kernel of the point type}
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
Points of a dD kernel (`CGAL::Epick_d`, `CGAL::Epeck_d`) are handled without a triangulation: a
kd-tree search with half-space elimination gives the candidates, each confirmed by an exact search
of its ball or lune (see the user manual); the `geom_traits` parameter is then the dD kernel.

\throws Invalid_input if a coordinate is not finite, if `Point_d` points have different dimensions, or on duplicates with `Duplicates_policy::reject`
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator euclidean_minimum_spanning_tree(const PointRange& points, OutputIterator out,
          const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::graph_of_points<ConcurrencyTag>(points, internal::Lune_family::minimum_spanning_tree,
                                                   typename internal::Point_range_helper<PointRange, NamedParameters>::Geom_traits::FT(1), out, np);
}

/*!
\ingroup PkgProximityGraphsRef

computes the Euclidean minimum spanning tree of a point set in 2D, 3D or any dimension and returns it as an `Edge_list` (edges and duplicate groups).
The parameters are those of `euclidean_minimum_spanning_tree()`.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Edge_list make_euclidean_minimum_spanning_tree(const PointRange& points, const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::edge_list_of_points<ConcurrencyTag>(points, internal::Lune_family::minimum_spanning_tree,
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
OutputIterator euclidean_minimum_spanning_tree(const CGAL::Delaunay_triangulation_2<Traits, Tds>& triangulation, OutputIterator out,
          const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::graph_of_triangulation<ConcurrencyTag>(triangulation, internal::Lune_family::minimum_spanning_tree,
                                                          1, out, np);
}

/// \ingroup PkgProximityGraphsRef
/// The same as the previous function, for a `CGAL::Delaunay_triangulation_3`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Traits, class Tds, class Location_policy,
          class OutputIterator, class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator euclidean_minimum_spanning_tree(const CGAL::Delaunay_triangulation_3<Traits, Tds, Location_policy>& triangulation,
          OutputIterator out, const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::graph_of_triangulation<ConcurrencyTag>(triangulation, internal::Lune_family::minimum_spanning_tree,
                                                          1, out, np);
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_EUCLIDEAN_MINIMUM_SPANNING_TREE_H
