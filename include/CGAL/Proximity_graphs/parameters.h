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
#include <CGAL/Proximity_graphs/Intersection_point.h>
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
enum coverage_probability_t { coverage_probability };
enum precision_t { precision };
enum refinement_t { refinement };
enum use_virtual_edges_t { use_virtual_edges };
enum paths_t { paths };
enum all_brackets_t { all_brackets };
enum symmetric_t { symmetric };
enum weighted_sampling_t { weighted_sampling };
enum max_evaluations_per_point_t { max_evaluations_per_point };
enum max_points_t { max_points };
enum exhaustive_t { exhaustive };
enum brackets_output_t { brackets_output };
enum polylines_output_t { polylines_output };
enum statistics_t { statistics };
enum status_t { status };
enum path_tables_t { path_tables };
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
  /// adds the probability that the samples cover every surfel (default 0.97)
  Named_parameters<double, internal_np::coverage_probability_t, Cgal_chain>
  coverage_probability(double p) const { return {p, *this}; }
  /// adds the precision \f$ \varepsilon_2 \f$ of refined intersection points (default 0: none)
  Named_parameters<double, internal_np::precision_t, Cgal_chain>
  precision(double e) const { return {e, *this}; }
  /// adds how approximate points are refined (default `Intersection_refinement::sphere_sampling`)
  Named_parameters<Intersection_refinement, internal_np::refinement_t, Cgal_chain>
  refinement(Intersection_refinement r) const { return {r, *this}; }
  /// adds whether paths may take virtual edges (default `true`)
  Named_parameters<bool, internal_np::use_virtual_edges_t, Cgal_chain>
  use_virtual_edges(bool b) const { return {b, *this}; }
  /// adds where the paths come from (default `Intersection_paths::on_the_fly`)
  Named_parameters<Intersection_paths, internal_np::paths_t, Cgal_chain>
  paths(Intersection_paths p) const { return {p, *this}; }
  /// adds whether every partner of opposite sign makes a bracket (default `false`)
  Named_parameters<bool, internal_np::all_brackets_t, Cgal_chain>
  all_brackets(bool b) const { return {b, *this}; }
  /// adds whether the second cloud is also bracketed against the first (default `false`)
  Named_parameters<bool, internal_np::symmetric_t, Cgal_chain>
  symmetric(bool b) const { return {b, *this}; }
  /// adds whether samples are drawn in proportion to their area (default `false`)
  Named_parameters<bool, internal_np::weighted_sampling_t, Cgal_chain>
  weighted_sampling(bool b) const { return {b, *this}; }
  /// adds the most evaluations the refinement of one point may take (default \f$ 10^5 \f$)
  Named_parameters<std::size_t, internal_np::max_evaluations_per_point_t, Cgal_chain>
  max_evaluations_per_point(std::size_t n) const { return {n, *this}; }
  /// adds the most intersection points written (default \f$ 10^5 \f$)
  Named_parameters<std::size_t, internal_np::max_points_t, Cgal_chain>
  max_points(std::size_t n) const { return {n, *this}; }
  /// adds whether every graph edge in the common box is tested instead of samples (default `false`)
  Named_parameters<bool, internal_np::exhaustive_t, Cgal_chain>
  exhaustive(bool b) const { return {b, *this}; }
  /// adds an output iterator that receives the confirmed brackets
  template <class OutputIterator>
  Named_parameters<OutputIterator, internal_np::brackets_output_t, Cgal_chain>
  brackets_output(OutputIterator out) const { return {out, *this}; }
  /// adds an output iterator that receives the intersection points chained into polylines
  template <class OutputIterator>
  Named_parameters<OutputIterator, internal_np::polylines_output_t, Cgal_chain>
  polylines_output(OutputIterator out) const { return {out, *this}; }
  /// adds an `Intersection_statistics` that receives what the query did
  Named_parameters<Intersection_statistics*, internal_np::statistics_t, Cgal_chain>
  statistics(Intersection_statistics& x) const { return {&x, *this}; }
  /// adds a `Point_cloud_intersection_status` that receives the outcome
  Named_parameters<Point_cloud_intersection_status*, internal_np::status_t, Cgal_chain>
  status(Point_cloud_intersection_status& x) const { return {&x, *this}; }
  /// adds the precomputed path tables of the first surface (a `Surface_path_tables`)
  template <class Tables>
  Named_parameters<const Tables*, internal_np::path_tables_t, Cgal_chain>
  path_tables(const Tables& t) const { return {&t, *this}; }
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

/*!
\ingroup PkgProximityGraphsRef
The probability p in (0, 1) that the samples of `point_cloud_intersection()` occupy every surfel
(Lemma 5 of the manual's section "Samples and Surfels"; \f$ c = -\ln(-\ln p) \f$). Default: 0.97.
*/
inline Named_parameters<double, internal_np::coverage_probability_t>
coverage_probability(double p) { return Named_parameters<double, internal_np::coverage_probability_t>(p); }

/*!
\ingroup PkgProximityGraphsRef
The precision \f$ \varepsilon_2 \ge 0 \f$ of the precise intersection points of `point_cloud_intersection()`;
0 writes the approximate points only. Default: 0.
*/
inline Named_parameters<double, internal_np::precision_t>
precision(double e) { return Named_parameters<double, internal_np::precision_t>(e); }

/*!
\ingroup PkgProximityGraphsRef
How `point_cloud_intersection()` refines its approximate points. Default: `Intersection_refinement::sphere_sampling`.
*/
inline Named_parameters<Intersection_refinement, internal_np::refinement_t>
refinement(Intersection_refinement r) { return Named_parameters<Intersection_refinement, internal_np::refinement_t>(r); }

/*!
\ingroup PkgProximityGraphsRef
Whether the paths of `point_cloud_intersection()` may cross the virtual (pruned) edges of the first
cloud's graph, which bridge small holes. Default: `true`.
*/
inline Named_parameters<bool, internal_np::use_virtual_edges_t>
use_virtual_edges(bool b) { return Named_parameters<bool, internal_np::use_virtual_edges_t>(b); }

/*!
\ingroup PkgProximityGraphsRef
Where the shortest paths of `point_cloud_intersection()` come from. Default: `Intersection_paths::on_the_fly`.
*/
inline Named_parameters<Intersection_paths, internal_np::paths_t>
paths(Intersection_paths p) { return Named_parameters<Intersection_paths, internal_np::paths_t>(p); }

/*!
\ingroup PkgProximityGraphsRef
Whether `point_cloud_intersection()` keeps every partner of opposite sign of a sample (`true`) or
the first one (`false`, the default).
*/
inline Named_parameters<bool, internal_np::all_brackets_t>
all_brackets(bool b) { return Named_parameters<bool, internal_np::all_brackets_t>(b); }

/*!
\ingroup PkgProximityGraphsRef
Whether `point_cloud_intersection()` also samples the second cloud and brackets it against the
first surface. Default: `false`.
*/
inline Named_parameters<bool, internal_np::symmetric_t>
symmetric(bool b) { return Named_parameters<bool, internal_np::symmetric_t>(b); }

/*!
\ingroup PkgProximityGraphsRef
Whether the samples of `point_cloud_intersection()` are drawn in proportion to the area each cloud
point stands for (\f$ \pi \rho^2 / r \f$), for scans of uneven density. Default: `false`.
*/
inline Named_parameters<bool, internal_np::weighted_sampling_t>
weighted_sampling(bool b) { return Named_parameters<bool, internal_np::weighted_sampling_t>(b); }

/*!
\ingroup PkgProximityGraphsRef
The largest number of evaluations the refinement of one approximate point by
`point_cloud_intersection()` may take; more throws `Invalid_input`. Default: \f$ 10^5 \f$.
*/
inline Named_parameters<std::size_t, internal_np::max_evaluations_per_point_t>
max_evaluations_per_point(std::size_t n) { return Named_parameters<std::size_t, internal_np::max_evaluations_per_point_t>(n); }

/*!
\ingroup PkgProximityGraphsRef
The largest number of points `point_cloud_intersection()` writes. Default: \f$ 10^5 \f$.
*/
inline Named_parameters<std::size_t, internal_np::max_points_t>
max_points(std::size_t n) { return Named_parameters<std::size_t, internal_np::max_points_t>(n); }

/*!
\ingroup PkgProximityGraphsRef
Whether `point_cloud_intersection()` tests every graph edge of the first cloud inside the common box
for a sign change of the second surface's function instead of drawing samples: the exhaustive
reference the randomized query is checked against (its cost grows with the number of points in the
box). Default: `false`.
*/
inline Named_parameters<bool, internal_np::exhaustive_t>
exhaustive(bool b) { return Named_parameters<bool, internal_np::exhaustive_t>(b); }

/*!
\ingroup PkgProximityGraphsRef
An output iterator that receives each confirmed bracket of `point_cloud_intersection()` as an
`Intersection_bracket`. Default: none.
*/
template <class OutputIterator>
Named_parameters<OutputIterator, internal_np::brackets_output_t>
brackets_output(OutputIterator out) { return Named_parameters<OutputIterator, internal_np::brackets_output_t>(out); }

/*!
\ingroup PkgProximityGraphsRef
An output iterator that receives the points of `point_cloud_intersection()` chained into
polylines, each a `std::vector` of points. Default: none.
*/
template <class OutputIterator>
Named_parameters<OutputIterator, internal_np::polylines_output_t>
polylines_output(OutputIterator out) { return Named_parameters<OutputIterator, internal_np::polylines_output_t>(out); }

/*!
\ingroup PkgProximityGraphsRef
An `Intersection_statistics` that receives what the query of `point_cloud_intersection()` did. Default: none.
*/
inline Named_parameters<Intersection_statistics*, internal_np::statistics_t>
statistics(Intersection_statistics& x) { return Named_parameters<Intersection_statistics*, internal_np::statistics_t>(&x); }

/*!
\ingroup PkgProximityGraphsRef
A `Point_cloud_intersection_status` that receives the outcome of `point_cloud_intersection()`. Default: none.
*/
inline Named_parameters<Point_cloud_intersection_status*, internal_np::status_t>
status(Point_cloud_intersection_status& x) { return Named_parameters<Point_cloud_intersection_status*, internal_np::status_t>(&x); }

/*!
\ingroup PkgProximityGraphsRef
The precomputed path tables of the first surface of `point_cloud_intersection()`, a
`Surface_path_tables` of it, used with `paths(Intersection_paths::precomputed)`. Default: built by the query.
*/
template <class Tables>
Named_parameters<const Tables*, internal_np::path_tables_t>
path_tables(const Tables& t) { return Named_parameters<const Tables*, internal_np::path_tables_t>(&t); }

} // namespace parameters
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_PARAMETERS_H
