// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_SPHERE_OF_INFLUENCE_GRAPH_H
#define CGAL_PROXIMITY_GRAPHS_SPHERE_OF_INFLUENCE_GRAPH_H

#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/internal/metric/Influence_graphs.h>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

computes the r-sphere-of-influence graph (r-SIG) of a point set in any dimension and returns it
with the radii of influence and, when pruning is requested, its virtual edges.

The radius of influence \f$ r_p \f$ of a site `p` is its distance to the r-th nearest other site
(distances counted with multiplicity, so ties do not matter). `pq` is an edge iff
\f$ d(p,q) \le r_p + r_q \f$ (or `<` with `strict(true)`), decided exactly without square roots:
with \f$ a = |pq|^2, b = r_p^2, c = r_q^2 \f$, the test is \f$ a - b - c \le 0 \f$ or
\f$ (a-b-c)^2 \le 4bc \f$. r = 1 is the sphere-of-influence graph.

With `prune_factor(F)`, the edges whose length is at least \f$ Q_3 + F \cdot IQR \f$ of all edge
lengths are marked virtual (see `interquartile_prune_threshold()` for the quartiles); F = 1 is the
choice the r-SIG was designed with, F = 1.5 the classical outlier rule.

Algorithm: a uniform grid; the r nearest sites of every site by a spiral search over the cells;
every sphere of influence registered in the cells its bounding box meets; the pairs registered in
a cell tested there (each pair in one cell only). Linear on average for uniformly distributed
points. Strongly clustered input, where one cell would receive a large share of the points, and
dimensions above 3 use a kd-tree instead (O(n log n) construction, range queries of radius
\f$ 2 r_p \f$). Approximate distances only select candidates, with a margin larger than their
rounding error; every decision is an exact predicate on the input coordinates.

Sites are the distinct points of the range (see `Duplicates_policy`).

\tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
        `CGAL::Parallel_if_available_tag`; the parallel run gives the same output.
\tparam PointRange a model of `ConstRange` whose value type is the key type of the point map

\param points the input points: `Point_2`, `Point_3` or `Point_d` of a \cgal kernel (for instance
       `CGAL::Epick_d`), of one dimension
\param r the rank of the neighbour that defines the radii, at least 1

\param np optional named parameters among:
\cgalNamedParamsBegin
  \cgalParamNBegin{point_map}
    \cgalParamDescription{a property map from the range's value type to the points}
    \cgalParamType{a model of `ReadablePropertyMap`}
    \cgalParamDefault{`CGAL::Identity_property_map`}
  \cgalParamNEnd
  \cgalParamNBegin{geom_traits}
    \cgalParamDescription{the kernel of the points; with a floating-point number type the coordinates are taken as exact doubles, with an exact one the predicates are evaluated in it}
    \cgalParamType{a \cgal kernel}
    \cgalParamDefault{the kernel of the point type}
  \cgalParamNEnd
  \cgalParamNBegin{strict}
    \cgalParamDescription{`true`: an edge needs \f$ d(p,q) < r_p + r_q \f$}
    \cgalParamType{`bool`}
    \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{prune_factor}
    \cgalParamDescription{F: edges at least \f$ Q_3 + F \cdot IQR \f$ long become virtual}
    \cgalParamType{`double`, finite and non-negative}
    \cgalParamDefault{no pruning}
  \cgalParamNEnd
  \cgalParamNBegin{duplicates}
    \cgalParamDescription{what to do with coincident points}
    \cgalParamType{`Duplicates_policy`}
    \cgalParamDefault{`Duplicates_policy::merge`}
  \cgalParamNEnd
  \cgalParamNBegin{spatial_index}
    \cgalParamDescription{the search structure (the output does not depend on it)}
    \cgalParamType{`Spatial_index`}
    \cgalParamDefault{`Spatial_index::automatic`}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws Invalid_input if `r` is 0, if there are fewer than r + 1 sites, if a coordinate is not
finite, if the points have different dimensions, if the prune factor is negative or not finite, or
on duplicates with `Duplicates_policy::reject`
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Influence_graph make_r_sphere_of_influence_graph(const PointRange& points, std::size_t r,
                                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::r_sphere_of_influence_graph<ConcurrencyTag>(points, r, np);
}

/*!
\ingroup PkgProximityGraphsRef
The sphere-of-influence graph (r = 1) as an `Influence_graph`; see `make_r_sphere_of_influence_graph()`.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Influence_graph make_sphere_of_influence_graph(const PointRange& points,
                                               const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::r_sphere_of_influence_graph<ConcurrencyTag>(points, 1, np);
}

/*!
\ingroup PkgProximityGraphsRef
writes the real (not pruned) edges of the r-sphere-of-influence graph to `out`, as pairs `(i, j)`
with `i < j` in ascending order; the parameters are those of `make_r_sphere_of_influence_graph()`,
and `duplicate_groups_output` receives the groups of coincident points.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator r_sphere_of_influence_graph(const PointRange& points, std::size_t r, OutputIterator out,
                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::write_real_edges(internal::r_sphere_of_influence_graph<ConcurrencyTag>(points, r, np), out, np);
}

/*!
\ingroup PkgProximityGraphsRef
writes the edges of the sphere-of-influence graph (r = 1) to `out`; see `r_sphere_of_influence_graph()`.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator sphere_of_influence_graph(const PointRange& points, OutputIterator out,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  return r_sphere_of_influence_graph<ConcurrencyTag>(points, 1, out, np);
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_SPHERE_OF_INFLUENCE_GRAPH_H
