// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_PARAMETERS_H
#define CGAL_PROXIMITY_GRAPHS_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Proximity_graphs/Duplicates_policy.h>
#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/Neighborhood.h>

#include <cstddef>

namespace CGAL {
namespace Proximity_graphs {

namespace internal_np {
enum neighborhood_t { neighborhood };
enum duplicates_policy_t { duplicates_policy };
enum duplicate_groups_output_t { duplicate_groups_output };
enum strict_t { strict };
enum prune_factor_t { prune_factor };
enum spatial_index_t { spatial_index };
enum pca_neighbors_t { pca_neighbors };
enum minimum_axis_ratio_t { minimum_axis_ratio };
} // namespace internal_np

/*!
\ingroup PkgProximityGraphsRef

A named-parameter chain that starts with options of this package. It is a
`CGAL::Named_function_parameters`, so it can be passed wherever \cgal expects one and can be
continued with \cgal's own options (`.point_map(pm)`, `.geom_traits(gt)`, ...). \cgal's members
return \cgal's chain type, so the options of this package come first in a chain.
*/
template <class T, class Tag, class Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// the \cgal chain type this class extends
  using Cgal_chain = CGAL::Named_function_parameters<T, Tag, Base>;
  using Cgal_chain::Cgal_chain;
  /// converts a \cgal chain so that options of this package can be appended to it
  Named_parameters(const Cgal_chain& c) : Cgal_chain(c) {}

  /// adds the neighbourhood policy of lune and ball graphs (default `Neighborhood::open`)
  Named_parameters<Neighborhood, internal_np::neighborhood_t, Cgal_chain>
  neighborhood(Neighborhood n) const { return {n, *this}; }

  /// adds the handling of coincident points (default `Duplicates_policy::merge`)
  Named_parameters<Duplicates_policy, internal_np::duplicates_policy_t, Cgal_chain>
  duplicates(Duplicates_policy d) const { return {d, *this}; }

  /// adds an output iterator that receives one `std::vector<std::size_t>` per group of coincident points
  template <class OutputIterator>
  Named_parameters<OutputIterator, internal_np::duplicate_groups_output_t, Cgal_chain>
  duplicate_groups_output(OutputIterator out) const { return {out, *this}; }

  /// makes the sphere-of-influence and unit-disk tests strict (default `false`: distances equal to the bound give an edge)
  Named_parameters<bool, internal_np::strict_t, Cgal_chain>
  strict(bool s) const { return {s, *this}; }

  /// prunes r-SIG edges at least \f$ Q_3 + F \cdot IQR \f$ long, keeping them as virtual edges (default: no pruning)
  Named_parameters<double, internal_np::prune_factor_t, Cgal_chain>
  prune_factor(double f) const { return {f, *this}; }

  /// chooses the search structure of the grid-based graphs (default `Spatial_index::automatic`)
  Named_parameters<Spatial_index, internal_np::spatial_index_t, Cgal_chain>
  spatial_index(Spatial_index s) const { return {s, *this}; }
  /// adds the number of nearest sites that orient an ellipsoid of influence (default 8)
  Named_parameters<std::size_t, internal_np::pca_neighbors_t, Cgal_chain>
  pca_neighbors(std::size_t k) const { return {k, *this}; }
  /// adds the smallest ratio of an ellipsoid of influence's semi-axis to its longest one (default 1/4)
  Named_parameters<double, internal_np::minimum_axis_ratio_t, Cgal_chain>
  minimum_axis_ratio(double ratio) const { return {ratio, *this}; }
};

/// Named parameters of the package; all of \cgal's named parameters are available here too.
namespace parameters {

using namespace CGAL::parameters;

/*!
\ingroup PkgProximityGraphsRef
Neighbourhood policy of the Gabriel graph, the relative neighbourhood graph and the β-skeleton.
Default: `Neighborhood::open`.
*/
inline Named_parameters<Neighborhood, internal_np::neighborhood_t>
neighborhood(Neighborhood n) { return Named_parameters<Neighborhood, internal_np::neighborhood_t>(n); }

/*!
\ingroup PkgProximityGraphsRef
Handling of coincident input points. Default: `Duplicates_policy::merge`.
*/
inline Named_parameters<Duplicates_policy, internal_np::duplicates_policy_t>
duplicates(Duplicates_policy d) { return Named_parameters<Duplicates_policy, internal_np::duplicates_policy_t>(d); }

/*!
\ingroup PkgProximityGraphsRef
An output iterator that receives, as `std::vector<std::size_t>`, each group of coincident input
points (sorted, at least two members). Default: the groups are not reported.
*/
template <class OutputIterator>
Named_parameters<OutputIterator, internal_np::duplicate_groups_output_t>
duplicate_groups_output(OutputIterator out)
{ return Named_parameters<OutputIterator, internal_np::duplicate_groups_output_t>(out); }

/*!
\ingroup PkgProximityGraphsRef
Whether the sphere-of-influence test \f$ d(p,q) \le r_p + r_q \f$ and the unit-disk test
\f$ d(p,q) \le R \f$ become strict (`<`). Default: `false`.
*/
inline Named_parameters<bool, internal_np::strict_t>
strict(bool s) { return Named_parameters<bool, internal_np::strict_t>(s); }

/*!
\ingroup PkgProximityGraphsRef
Prunes the r-sphere-of-influence graph: edges whose length is at least \f$ Q_3 + F \cdot IQR \f$
of all its edge lengths become virtual. `F` must be finite and non-negative. Default: no pruning.
*/
inline Named_parameters<double, internal_np::prune_factor_t>
prune_factor(double f) { return Named_parameters<double, internal_np::prune_factor_t>(f); }

/*!
\ingroup PkgProximityGraphsRef
The search structure of the sphere-of-influence, unit-disk and nearest-neighbour graphs.
Default: `Spatial_index::automatic`. The output does not depend on it.
*/
inline Named_parameters<Spatial_index, internal_np::spatial_index_t>
spatial_index(Spatial_index s) { return Named_parameters<Spatial_index, internal_np::spatial_index_t>(s); }

/*!
\ingroup PkgProximityGraphsRef
The number k of nearest other sites whose covariance (with the point itself) orients the ellipsoid
of influence of a point, at least 1. Default: 8.
*/
inline Named_parameters<std::size_t, internal_np::pca_neighbors_t>
pca_neighbors(std::size_t k) { return Named_parameters<std::size_t, internal_np::pca_neighbors_t>(k); }

/*!
\ingroup PkgProximityGraphsRef
The smallest ratio of a semi-axis of an ellipsoid of influence to its longest one, in (0, 1]; 1
makes every ellipsoid the sphere of influence. Default: 1/4.
*/
inline Named_parameters<double, internal_np::minimum_axis_ratio_t>
minimum_axis_ratio(double ratio) { return Named_parameters<double, internal_np::minimum_axis_ratio_t>(ratio); }

} // namespace parameters
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_PARAMETERS_H
