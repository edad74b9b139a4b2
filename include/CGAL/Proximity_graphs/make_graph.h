// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_MAKE_GRAPH_H
#define CGAL_PROXIMITY_GRAPHS_MAKE_GRAPH_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Ellipsoidal_influence_graph.h>
#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/Neighborhood.h>
#include <CGAL/Proximity_graphs/beta_skeleton.h>
#include <CGAL/Proximity_graphs/delaunay_graph.h>
#include <CGAL/Proximity_graphs/delaunay_triangulation_edges.h>
#include <CGAL/Proximity_graphs/ellipsoidal_sphere_of_influence_graph.h>
#include <CGAL/Proximity_graphs/euclidean_minimum_spanning_tree.h>
#include <CGAL/Proximity_graphs/gabriel_graph.h>
#include <CGAL/Proximity_graphs/graph_kinds.h>
#include <CGAL/Proximity_graphs/k_nearest_neighbor_graph.h>
#include <CGAL/Proximity_graphs/nearest_centroid_neighbors.h>
#include <CGAL/Proximity_graphs/parameters.h>
#include <CGAL/Proximity_graphs/relative_neighborhood_graph.h>
#include <CGAL/Proximity_graphs/sphere_of_influence_graph.h>
#include <CGAL/Proximity_graphs/unit_disk_graph.h>

#include <CGAL/Named_function_parameters.h>

#include <cstddef>
#include <optional>
#include <variant>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef
The parameter values of `make_graph()`; each graph kind reads those of its
`Graph_kind_info::parameters` and ignores the others.

\tparam FT the number type of β and of the radius (the kernel's, so that they are taken exactly)
*/
template <class FT = double>
struct Graph_arguments
{
  /// open or closed neighbourhoods of the Gabriel graph, the RNG and the β-skeleton
  Neighborhood neighborhood = Neighborhood::open;
  /// β of the β-skeleton, at least 1; left at 1 it gives the Gabriel graph (the command-line
  /// program requires it, as `Graph_kind_info::required` says)
  FT beta = FT(1);
  /// r of the (ellipsoidal) r-sphere-of-influence graph, at least 1
  std::size_t r = 1;
  /// the prune factor of the (ellipsoidal) r-sphere-of-influence graph; none: no edge is virtual
  std::optional<double> prune_factor;
  /// the PCA neighbours of the ellipsoidal graph (`parameters::pca_neighbors()`)
  std::size_t pca_neighbors = 8;
  /// the smallest axis ratio of the ellipsoidal graph (`parameters::minimum_axis_ratio()`)
  double minimum_axis_ratio = 0.25;
  /// strict radius tests (`<` instead of `<=`) in the (ellipsoidal) r-sphere-of-influence and unit disk graphs
  bool strict = false;
  /// the radius of the unit disk graph, greater than 0 (the default 0 is refused)
  FT radius = FT(0);
  /// k of the neighbour lists, at least 1 (the default 0 is refused)
  std::size_t k = 0;
  /// none: the neighbour lists as they are; otherwise as an undirected graph of this kind
  std::optional<Knn_graph_kind> symmetry;
};

/*!
\ingroup PkgProximityGraphsRef
A graph of any kind, as `make_graph()` returns it: an `Edge_list`, an `Influence_graph` (for
`Graph_kind::sphere_of_influence`), an `Ellipsoidal_influence_graph` (for
`Graph_kind::ellipsoidal_sphere_of_influence`) or `Nearest_neighbor_lists` (for the neighbour lists
without `Graph_arguments::symmetry`).
*/
typedef std::variant<Edge_list, Influence_graph, Nearest_neighbor_lists, Ellipsoidal_influence_graph> Any_graph;

/*!
\ingroup PkgProximityGraphsRef

builds the graph of kind `kind` on `points` with the values of `arguments` that apply to it (see
`graph_kinds()`); the named parameters are those of the graph's own function (`point_map`,
`geom_traits`, `duplicates`, `spatial_index`, ...). A graph setting given both in `arguments` and as an
explicit named parameter (`neighborhood`, `strict`, `prune_factor`, `pca_neighbors`,
`minimum_axis_ratio`) is taken from the named parameter.

\tparam ConcurrencyTag passed to the graph construction
\throws Invalid_input as the graph's own function
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class FT,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Any_graph make_graph(Graph_kind kind, const PointRange& points, const Graph_arguments<FT>& arguments,
                     const NamedParameters& np = CGAL::parameters::default_values())
{
  // An explicit named parameter wins over the same setting in `arguments`.
  const Neighborhood neighborhood =
    parameters::choose_parameter(parameters::get_parameter(np, internal_np::neighborhood), arguments.neighborhood);
  const bool strict = parameters::choose_parameter(parameters::get_parameter(np, internal_np::strict), arguments.strict);
  const auto with = internal::extend(np).neighborhood(neighborhood).strict(strict);
  switch(kind) {
  case Graph_kind::delaunay: return make_delaunay_graph<ConcurrencyTag>(points, np);
  case Graph_kind::delaunay_triangulation: return make_delaunay_triangulation_edges<ConcurrencyTag>(points, np);
  case Graph_kind::gabriel: return make_gabriel_graph<ConcurrencyTag>(points, with);
  case Graph_kind::relative_neighborhood: return make_relative_neighborhood_graph<ConcurrencyTag>(points, with);
  case Graph_kind::beta_skeleton: return make_beta_skeleton<ConcurrencyTag>(points, arguments.beta, with);
  case Graph_kind::minimum_spanning_tree: return make_euclidean_minimum_spanning_tree<ConcurrencyTag>(points, np);
  case Graph_kind::sphere_of_influence: {
    if(!parameters::is_default_parameter<NamedParameters, internal_np::prune_factor_t>::value ||
       !arguments.prune_factor)
      return make_r_sphere_of_influence_graph<ConcurrencyTag>(points, arguments.r, with);
    return make_r_sphere_of_influence_graph<ConcurrencyTag>(points, arguments.r, with.prune_factor(*arguments.prune_factor));
  }
  case Graph_kind::ellipsoidal_sphere_of_influence: {
    const auto ellipsoid = with.pca_neighbors(parameters::choose_parameter(
                               parameters::get_parameter(np, internal_np::pca_neighbors), arguments.pca_neighbors))
                             .minimum_axis_ratio(parameters::choose_parameter(
                               parameters::get_parameter(np, internal_np::minimum_axis_ratio), arguments.minimum_axis_ratio));
    if(!parameters::is_default_parameter<NamedParameters, internal_np::prune_factor_t>::value ||
       !arguments.prune_factor)
      return make_ellipsoidal_sphere_of_influence_graph<ConcurrencyTag>(points, arguments.r, ellipsoid);
    return make_ellipsoidal_sphere_of_influence_graph<ConcurrencyTag>(points, arguments.r,
                                                                      ellipsoid.prune_factor(*arguments.prune_factor));
  }
  case Graph_kind::unit_disk: return make_unit_disk_graph<ConcurrencyTag>(points, arguments.radius, with);
  case Graph_kind::k_nearest_neighbors:
  case Graph_kind::nearest_centroid_neighbors: {
    Nearest_neighbor_lists lists = kind == Graph_kind::k_nearest_neighbors
                                     ? k_nearest_neighbors<ConcurrencyTag>(points, arguments.k, np)
                                     : nearest_centroid_neighbors<ConcurrencyTag>(points, arguments.k, np);
    if(arguments.symmetry) return k_nearest_neighbor_graph(lists, *arguments.symmetry);
    return lists;
  }
  }
  throw Invalid_input("unknown graph kind");
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_MAKE_GRAPH_H
