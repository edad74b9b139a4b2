// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_RELATIVE_NEIGHBORHOOD_GRAPH_H
#define CGAL_PROXIMITY_GRAPHS_RELATIVE_NEIGHBORHOOD_GRAPH_H

#include <CGAL/Proximity_graphs/internal/front_end/Graph_front_end.h>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

computes the relative neighbourhood graph of a point set in 2D, 3D or any dimension.

`pq` is an edge iff no other site `v` is closer to both `p` and `q` than they are to each other:
\f$ |pv| < |pq| \f$ and \f$ |qv| < |pq| \f$ (open policy, the default), or \f$ \le \f$ in both
(closed policy). This is the β-skeleton with β = 2.

Algorithm: candidates are the Delaunay edges that survive the tests against the vertices of their
incident cells; each survivor is then confirmed by an exact search of its lune over all sites
(testing only Delaunay neighbours is not enough, even for points in general position).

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
  \cgalParamNBegin{neighborhood}
    \cgalParamDescription{whether points on the boundary of the neighbourhood remove an edge}
    \cgalParamType{`Neighborhood`}
    \cgalParamDefault{`Neighborhood::open`}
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
OutputIterator relative_neighborhood_graph(const PointRange& points, OutputIterator out,
          const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::graph_of_points<ConcurrencyTag>(points, internal::Lune_family::lune,
                                                   typename internal::Point_range_helper<PointRange, NamedParameters>::Geom_traits::FT(2), out, np);
}

/*!
\ingroup PkgProximityGraphsRef

computes the relative neighbourhood graph of a point set in 2D, 3D or any dimension and returns it as an `Edge_list` (edges and duplicate groups).
The parameters are those of `relative_neighborhood_graph()`.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Edge_list make_relative_neighborhood_graph(const PointRange& points, const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::edge_list_of_points<ConcurrencyTag>(points, internal::Lune_family::lune,
                                                       typename internal::Point_range_helper<PointRange, NamedParameters>::Geom_traits::FT(2), np);
}

/*!
\ingroup PkgProximityGraphsRef

computes the same graph on an existing `CGAL::Delaunay_triangulation_2` or `_3` instead of
building one. Its vertex base must store a `std::size_t` info (for example
`CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K>`): the infos are the indices the edges
are reported with. Points the triangulation merged as duplicates are simply absent.
The named parameters `geom_traits` and `neighborhood` apply.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class Traits, class Tds, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator relative_neighborhood_graph(const CGAL::Delaunay_triangulation_2<Traits, Tds>& triangulation, OutputIterator out,
          const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::graph_of_triangulation<ConcurrencyTag>(triangulation, internal::Lune_family::lune,
                                                          2, out, np);
}

/// \ingroup PkgProximityGraphsRef
/// The same as the previous function, for a `CGAL::Delaunay_triangulation_3`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class Traits, class Tds, class Location_policy,
          class OutputIterator, class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator relative_neighborhood_graph(const CGAL::Delaunay_triangulation_3<Traits, Tds, Location_policy>& triangulation,
          OutputIterator out, const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::graph_of_triangulation<ConcurrencyTag>(triangulation, internal::Lune_family::lune,
                                                          2, out, np);
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_RELATIVE_NEIGHBORHOOD_GRAPH_H
