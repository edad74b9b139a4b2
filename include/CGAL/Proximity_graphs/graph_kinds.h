// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_GRAPH_KINDS_H
#define CGAL_PROXIMITY_GRAPHS_GRAPH_KINDS_H

#include <cstddef>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef
The graphs of the package, one value per definition. `graph_kinds()` describes each of them; the
training-set functions (through `Training_graph`), `make_graph()` and the command-line program
take their lists from that one table (manual, section "Architecture").
*/
enum class Graph_kind
{
  delaunay,                   ///< the Delaunay graph (empty-sphere definition, unique)
  delaunay_triangulation,     ///< the edges of one Delaunay triangulation (CGAL's)
  gabriel,                    ///< the Gabriel graph
  relative_neighborhood,      ///< the relative neighbourhood graph
  beta_skeleton,              ///< the lune-based β-skeleton, β ≥ 1
  minimum_spanning_tree,      ///< the Euclidean minimum spanning tree
  sphere_of_influence,        ///< the r-sphere-of-influence graph (r = 1: the sphere-of-influence graph)
  ellipsoidal_sphere_of_influence, ///< the ellipsoidal r-sphere-of-influence graph (ellipsoids from a local PCA)
  unit_disk,                  ///< the unit disk graph of a radius
  k_nearest_neighbors,        ///< the k nearest other sites of each point (directed lists)
  nearest_centroid_neighbors  ///< the k nearest centroid neighbours of each point (directed lists)
};

/*!
\ingroup PkgProximityGraphsRef
The parameters a graph kind takes, as bits of `Graph_kind_info::parameters` and
`Graph_kind_info::required`; `Graph_arguments` holds their values.
*/
enum Graph_parameter : unsigned
{
  graph_parameter_neighborhood = 1u << 0, ///< open or closed neighbourhood (`Graph_arguments::neighborhood`)
  graph_parameter_beta = 1u << 1,         ///< β of the β-skeleton (`Graph_arguments::beta`)
  graph_parameter_r = 1u << 2,            ///< r of the r-sphere-of-influence graph (`Graph_arguments::r`)
  graph_parameter_prune = 1u << 3,        ///< the prune factor of virtual edges (`Graph_arguments::prune_factor`)
  graph_parameter_strict = 1u << 4,       ///< strict instead of closed radius test (`Graph_arguments::strict`)
  graph_parameter_radius = 1u << 5,       ///< the radius of the unit disk graph (`Graph_arguments::radius`)
  graph_parameter_k = 1u << 6,            ///< k of the neighbour lists (`Graph_arguments::k`)
  graph_parameter_symmetry = 1u << 7,     ///< the lists as an undirected graph (`Graph_arguments::symmetry`)
  graph_parameter_ellipsoid = 1u << 8     ///< the PCA neighbours and the axis ratio of the ellipsoids
                                          ///< (`Graph_arguments::pca_neighbors`, `Graph_arguments::minimum_axis_ratio`)
};

/*!
\ingroup PkgProximityGraphsRef
What `make_graph()` returns for a graph kind.
*/
enum class Graph_result
{
  edge_list,             ///< an `Edge_list`
  influence_graph,       ///< an `Influence_graph` (radii, virtual edges)
  ellipsoidal_influence_graph, ///< an `Ellipsoidal_influence_graph` (radii, virtual edges, ellipsoids)
  nearest_neighbor_lists ///< a `Nearest_neighbor_lists` (directed, ordered lists)
};

/*!
\ingroup PkgProximityGraphsRef
The description of one graph kind: its names, the points it accepts, its parameters, and where
the training-set functions can use it.
*/
struct Graph_kind_info
{
  /// the kind described
  Graph_kind kind;
  /// its short name (the command-line program's), e.g. `"rng"`
  const char* name;
  /// another accepted name, or `nullptr`
  const char* alias;
  /// its name in words, e.g. `"relative neighbourhood graph"`
  const char* title;
  /// the definition in a few sentences of plain text, lines of at most 72 characters
  const char* description;
  /// the smallest dimension of the points it takes
  int min_dimension;
  /// the largest dimension of the points it takes, or `any_dimension`
  int max_dimension;
  /// the `Graph_parameter` bits it takes
  unsigned parameters;
  /// the `Graph_parameter` bits that must be given
  unsigned required;
  /// what `make_graph()` returns for it (an `Edge_list` for the neighbour lists when
  /// `Graph_arguments::symmetry` is set)
  Graph_result result;
  /// whether the command-line program's `edit` offers it: the graphs whose editing has a known
  /// effect on the 1-NN boundary (Delaunay: unchanged; Gabriel, RNG: moved a little). The library's
  /// `edit_training_set()` takes every kind with `cleaning`.
  bool editing;
  /// whether `clean_training_set()`, `edit_training_set()` and `make_training_neighborhoods()` take it
  bool cleaning;

  /// `max_dimension` when the kind takes points of any dimension
  static constexpr int any_dimension = 0;
  /// whether `parameter` (a `Graph_parameter` bit) applies
  bool takes(unsigned parameter) const { return (parameters & parameter) != 0; }
  /// whether the points of `dimension` coordinates are accepted
  bool accepts_dimension(int dimension) const
  {
    return dimension >= min_dimension && (max_dimension == any_dimension || dimension <= max_dimension);
  }
};

/*!
\ingroup PkgProximityGraphsRef
the table of all graph kinds, in the order of `Graph_kind`.
*/
inline const std::vector<Graph_kind_info>& graph_kinds()
{
  const unsigned influence = graph_parameter_r | graph_parameter_prune | graph_parameter_strict;
  const unsigned lists = graph_parameter_k | graph_parameter_symmetry;
  constexpr int any = Graph_kind_info::any_dimension;
  static const std::vector<Graph_kind_info> table = {
    {Graph_kind::delaunay, "delaunay", nullptr, "Delaunay graph",
     "pq is an edge iff some circle (sphere in 3D) through p and q has no\n"
     "input point inside. Unique; when several points are co-circular\n"
     "(co-spherical) all pairs of a Delaunay cell are edges, e.g. both\n"
     "diagonals of a square. Up to 6 dimensions.",
     2, 6, 0, 0, Graph_result::edge_list, true, true},
    {Graph_kind::delaunay_triangulation, "delaunay-triangulation", nullptr, "Delaunay triangulation edges",
     "the edges of one Delaunay triangulation (the one CGAL builds, with its\n"
     "symbolic perturbation on co-circular or co-spherical points). Up to 6\n"
     "dimensions.",
     2, 6, 0, 0, Graph_result::edge_list, false, false},
    {Graph_kind::gabriel, "gabriel", nullptr, "Gabriel graph",
     "pq is an edge iff no other point lies inside the ball with diameter pq\n"
     "(closed: inside or on its boundary).",
     2, any, graph_parameter_neighborhood, 0, Graph_result::edge_list, true, true},
    {Graph_kind::relative_neighborhood, "rng", nullptr, "relative neighbourhood graph",
     "pq is an edge iff no point v has d(p,v) < d(p,q) and d(q,v) < d(p,q)\n"
     "(closed: <= in both).",
     2, any, graph_parameter_neighborhood, 0, Graph_result::edge_list, true, true},
    {Graph_kind::beta_skeleton, "beta", nullptr, "lune-based beta-skeleton",
     "for beta >= 1: pq is an edge iff no point lies inside the intersection\n"
     "of the two balls of radius beta*d(p,q)/2 centred at\n"
     "(1-beta/2)p + (beta/2)q and (beta/2)p + (1-beta/2)q (closed: inside\n"
     "or on its boundary). beta = 1 gives the Gabriel graph, beta = 2 the\n"
     "relative neighbourhood graph.",
     2, any, graph_parameter_neighborhood | graph_parameter_beta, graph_parameter_beta, Graph_result::edge_list,
     false, false},
    {Graph_kind::minimum_spanning_tree, "mst", nullptr, "Euclidean minimum spanning tree",
     "among edges of equal length the one with the smaller index pair (i, j)\n"
     "is preferred, so the tree is unique.",
     2, any, 0, 0, Graph_result::edge_list, false, false},
    {Graph_kind::sphere_of_influence, "sig", "rsig", "r-sphere-of-influence graph",
     "pq is an edge iff d(p,q) <= r_p + r_q (strict: <), where the radius of\n"
     "influence r_p is the distance from p to its r-th nearest other point\n"
     "(r = 1 by default; equal distances counted with multiplicity). With a\n"
     "prune factor F the edges at least Q3 + F*IQR long (quartiles of all\n"
     "edge lengths) become virtual edges.",
     2, any, influence, 0, Graph_result::influence_graph, false, true},
    {Graph_kind::ellipsoidal_sphere_of_influence, "esig", nullptr, "ellipsoidal r-sphere-of-influence graph",
     "the r-SIG with each sphere of influence replaced by an ellipsoid of\n"
     "the same volume, oriented by the covariance of the point and its\n"
     "k-pca nearest others: semi-axes proportional to the square roots of\n"
     "the eigenvalues, none below the axis ratio times the longest. pq is an\n"
     "edge iff d(p,q) <= rho_p + rho_q (strict: <), rho the radii of the two\n"
     "ellipsoids in the direction of pq. The program's default r is 3.",
     2, any, influence | graph_parameter_ellipsoid, 0, Graph_result::ellipsoidal_influence_graph, false, false},
    {Graph_kind::unit_disk, "udg", nullptr, "unit disk graph",
     "pq is an edge iff d(p,q) <= R (strict: <) for the radius R.",
     2, any, graph_parameter_radius | graph_parameter_strict, graph_parameter_radius, Graph_result::edge_list, false,
     false},
    {Graph_kind::k_nearest_neighbors, "knn", nullptr, "k-nearest-neighbour graph",
     "the k nearest other points of every point, nearest first, equal\n"
     "distances ordered by index; as an undirected graph, pq iff q is among\n"
     "the k nearest of p or (mutual: and) p among those of q.",
     2, any, lists, graph_parameter_k, Graph_result::nearest_neighbor_lists, false, true},
    {Graph_kind::nearest_centroid_neighbors, "ncn", nullptr, "k nearest centroid neighbours",
     "for every point i the nearest other point, then each time the point\n"
     "whose centroid with those chosen is nearest to i (equal distances: the\n"
     "lower index), in the order chosen.",
     2, any, lists, graph_parameter_k, Graph_result::nearest_neighbor_lists, false, true},
  };
  return table;
}

/*!
\ingroup PkgProximityGraphsRef
the description of `kind`.
*/
inline const Graph_kind_info& graph_kind_info(Graph_kind kind) { return graph_kinds()[std::size_t(kind)]; }

/*!
\ingroup PkgProximityGraphsRef
the graph kind whose name or alias is `name`, or `nullptr`.
*/
inline const Graph_kind_info* find_graph_kind(std::string_view name)
{
  for(const Graph_kind_info& g : graph_kinds())
    if(name == g.name || (g.alias != nullptr && name == g.alias)) return &g;
  return nullptr;
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_GRAPH_KINDS_H
