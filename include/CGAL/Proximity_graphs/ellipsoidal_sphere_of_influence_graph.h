// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_ELLIPSOIDAL_SPHERE_OF_INFLUENCE_GRAPH_H
#define CGAL_PROXIMITY_GRAPHS_ELLIPSOIDAL_SPHERE_OF_INFLUENCE_GRAPH_H

#include <CGAL/Proximity_graphs/Ellipsoidal_influence_graph.h>
#include <CGAL/Proximity_graphs/internal/metric/Ellipsoidal_influence.h>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

computes the ellipsoidal r-sphere-of-influence graph of a point set in any dimension: the r-SIG
with every sphere of influence replaced by an ellipsoid of the same volume, stretched along the
directions in which the point's neighbourhood spreads most (manual, section "Ellipsoids of
Influence"). Close sheets of a sampled surface are then joined by fewer edges.

Each site `p` has its radius of influence \f$ r_p \f$ (the distance to its r-th nearest other site, as
in `make_r_sphere_of_influence_graph()`) and the covariance, about their centroid, of `p` and its
k nearest other sites (k = `pca_neighbors`, ties by index), with eigenvalues
\f$ \lambda_1 \le \dots \le \lambda_d \f$ and unit eigenvectors \f$ e_i \f$. Its ellipsoid has the
semi-axes \f$ t_i s_p r_p \f$ along \f$ e_i \f$, where
\f$ t_i = \max(\sqrt{\lambda_i / \lambda_d}, \rho) \f$ (ρ = `minimum_axis_ratio`) and
\f$ s_p = (t_1 \cdots t_d)^{-1/d} \f$, so that its volume is that of the ball of radius \f$ r_p \f$.
As a quadric it is \f$ (x-p)^T S_p (x-p) \le s_p^2 r_p^2 \f$ with
\f$ S_p = I + \sum_i (t_i^{-2} - 1) e_i e_i^T \f$, evaluated in double precision; the result
keeps \f$ S_p \f$ and \f$ s_p \f$ (`Ellipsoidal_influence_graph`).

With \f$ \rho_p(w) \f$ the radius of \f$ E_p \f$ in the direction of `w = q - p`, `pq` is an edge iff
\f$ |w| \le \rho_p(w) + \rho_q(w) \f$ (or `<` with `strict(true)`): the two ellipsoids together
cover the segment pq. The test is decided exactly, without square roots, with respect to the
double entries of \f$ S_p, S_q \f$ and the scales taken as exact rationals and the exact squared
radii. Equal eigenvalues give the sphere of radius \f$ r_p \f$, and ρ = 1 gives every point its
sphere: the graph is then the r-SIG, edge for edge.

Every edge joins two points within the sum of their longest semi-axes, and every pair within
the sum of their shortest semi-axes is an edge.

Pruning with `prune_factor(F)`, the virtual edges, the duplicates and the search structure are as
in `make_r_sphere_of_influence_graph()`; candidates come from the same grid or kd-tree, by range
queries of twice the longest semi-axis (an ellipsoid lies in the ball of its longest semi-axis).

\tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
        `CGAL::Parallel_if_available_tag`; the parallel run gives the same output.
\tparam PointRange a model of `ConstRange` whose value type is the key type of the point map

\param points the input points: `Point_2`, `Point_3` or `Point_d` of a \cgal kernel, of one dimension
\param r the rank of the neighbour that defines the radii, at least 1

\param np optional named parameters among those of `make_r_sphere_of_influence_graph()` and:
\cgalNamedParamsBegin
  \cgalParamNBegin{pca_neighbors}
    \cgalParamDescription{k, the number of nearest other sites that orient each ellipsoid}
    \cgalParamType{`std::size_t`, at least 1}
    \cgalParamDefault{8}
  \cgalParamNEnd
  \cgalParamNBegin{minimum_axis_ratio}
    \cgalParamDescription{ρ, the smallest ratio of a semi-axis to the longest one}
    \cgalParamType{`double` in (0, 1]}
    \cgalParamDefault{1/4}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws Invalid_input if `r` or k is 0, if ρ is not in (0, 1], if there are fewer than
max(r, k) + 1 sites, and in the cases of `make_r_sphere_of_influence_graph()`
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Ellipsoidal_influence_graph
make_ellipsoidal_sphere_of_influence_graph(const PointRange& points, std::size_t r,
                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::ellipsoidal_sphere_of_influence_graph<ConcurrencyTag>(points, r, np);
}

/*!
\ingroup PkgProximityGraphsRef
writes the real (not pruned) edges of the ellipsoidal r-sphere-of-influence graph to `out`, as
pairs `(i, j)` with `i < j` in ascending order; the parameters are those of
`make_ellipsoidal_sphere_of_influence_graph()`, and `duplicate_groups_output` receives the groups of
coincident points.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator ellipsoidal_sphere_of_influence_graph(const PointRange& points, std::size_t r, OutputIterator out,
                                                     const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::write_real_edges(internal::ellipsoidal_sphere_of_influence_graph<ConcurrencyTag>(points, r, np),
                                    out, np);
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_ELLIPSOIDAL_SPHERE_OF_INFLUENCE_GRAPH_H
