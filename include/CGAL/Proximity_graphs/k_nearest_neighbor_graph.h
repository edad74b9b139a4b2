// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_K_NEAREST_NEIGHBOR_GRAPH_H
#define CGAL_PROXIMITY_GRAPHS_K_NEAREST_NEIGHBOR_GRAPH_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/internal/metric/Influence_graphs.h>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

computes, for every input point, its k nearest other sites, nearest first, in any dimension.

Distances are compared exactly; equal distances are ordered by the sites' input indices (the lowest
index of a group of coincident points), so every list is unique and reproducible.

Algorithm: spiral search over a uniform grid (the kd-tree for clustered input and dimensions above
3); candidates are gathered with a margin above the rounding error of approximate distances, then
ordered by the exact comparison.

\param points the input points (`Point_2`, `Point_3` or `Point_d` of a \cgal kernel)
\param k the number of neighbours, at least 1
\param np the named parameters `point_map`, `geom_traits`, `duplicates` and `spatial_index`, as for
       `make_r_sphere_of_influence_graph()`

\throws Invalid_input if `k` is 0 or not smaller than the number of sites, if a coordinate is not
finite, if the points have different dimensions, or on duplicates with `Duplicates_policy::reject`
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Nearest_neighbor_lists k_nearest_neighbors(const PointRange& points, std::size_t k,
                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::k_nearest_neighbors<ConcurrencyTag>(points, k, np);
}

/*!
\ingroup PkgProximityGraphsRef
the undirected k-nearest-neighbour graph of `lists`: `pq` is an edge iff `q` is in the row of `p`
or (`Knn_graph_kind::symmetric`) / and (`Knn_graph_kind::mutual`) `p` in the row of `q` (the k
nearest sites, or the k centroid neighbours of `nearest_centroid_neighbors()`).
Edges sorted ascending, `first < second`.
*/
inline Edge_list k_nearest_neighbor_graph(const Nearest_neighbor_lists& lists, Knn_graph_kind kind)
{
  return internal::undirected_knn_graph(lists, kind);
}

/*!
\ingroup PkgProximityGraphsRef
writes the edges of the undirected k-nearest-neighbour graph of `points` to `out`, in ascending
order; the parameters are those of `k_nearest_neighbors()`, and `duplicate_groups_output` receives
the groups of coincident points.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator k_nearest_neighbor_graph(const PointRange& points, std::size_t k, Knn_graph_kind kind,
                                        OutputIterator out,
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  const Edge_list g = internal::undirected_knn_graph(internal::k_nearest_neighbors<ConcurrencyTag>(points, k, np), kind);
  internal::report_duplicate_groups(g.duplicate_groups, np);
  for(const Edge& e : g.edges) *out++ = e;
  return out;
}

/*!
\ingroup PkgProximityGraphsRef
the neighbour lists as directed edges `(i, j)`: for every site `i` (the lowest index of its group of
coincident points) in ascending order, its neighbours `j` in the order of its list. The other members
of a group have the same list and no edges of their own, as in the undirected graphs.
*/
inline std::vector<Edge> directed_neighbor_edges(const Nearest_neighbor_lists& lists)
{
  return internal::directed_site_edges(lists);
}

/*!
\ingroup PkgProximityGraphsRef
The undirected k-nearest-neighbour graph of `points` as an `Edge_list`; see `k_nearest_neighbor_graph()`.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Edge_list make_k_nearest_neighbor_graph(const PointRange& points, std::size_t k, Knn_graph_kind kind,
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::undirected_knn_graph(internal::k_nearest_neighbors<ConcurrencyTag>(points, k, np), kind);
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_K_NEAREST_NEIGHBOR_GRAPH_H
