// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERSECTION_POINT_H
#define CGAL_PROXIMITY_GRAPHS_INTERSECTION_POINT_H

#include <cstddef>
#include <cstdint>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef
How `point_cloud_intersection()` refines an approximate intersection point into a precise one
(manual, section "Precise Points").
*/
enum class Intersection_refinement
{
  sphere_sampling, ///< \f$ s \ln s + c\,s \f$ random points in the intersection sphere, s the number of balls of
                   ///< diameter \f$ \varepsilon_2 \f$ that cover it
  sphere_covering, ///< the s centres of such a covering (a cubic lattice) instead of random points
  newton           ///< Newton steps on the pair of equations \f$ f_A = f_B = 0 \f$ from the sphere's centre
};

/*!
\ingroup PkgProximityGraphsRef
Where the shortest paths along the graph of the first cloud come from (manual, section
"Brackets and Paths").
*/
enum class Intersection_paths
{
  on_the_fly, ///< a shortest-path search from each sample, bounded by the bracket radius
  precomputed ///< the lists of a `Surface_path_tables`, with a search where they are too short
};

/*!
\ingroup PkgProximityGraphsRef
What `point_cloud_intersection()` concluded.
*/
enum class Point_cloud_intersection_status
{
  disjoint_boxes,      ///< the bounding boxes, widened by the supports of the weights, do not meet: no query was made
  none_found,          ///< no bracket was confirmed
  intersecting,        ///< at least one approximate intersection point was confirmed
  overlapping_surfaces ///< more than half of the samples lie on the other surface (within one mean
                       ///< edge length): the surfaces coincide there rather than cross
};

/*!
\ingroup PkgProximityGraphsRef
the name of `status` as the command-line program writes it: `"disjoint-boxes"`, `"none-found"`,
`"intersecting"` or `"overlapping-surfaces"`.
*/
inline const char* point_cloud_intersection_status_name(Point_cloud_intersection_status status)
{
  switch(status) {
  case Point_cloud_intersection_status::disjoint_boxes: return "disjoint-boxes";
  case Point_cloud_intersection_status::none_found: return "none-found";
  case Point_cloud_intersection_status::intersecting: return "intersecting";
  case Point_cloud_intersection_status::overlapping_surfaces: return "overlapping-surfaces";
  }
  return "";
}

/*!
\ingroup PkgProximityGraphsRef
The kind of an `Intersection_point`.
*/
enum class Intersection_point_kind
{
  approximate, ///< a cloud point, the end nearer to the other surface of an edge of a path that straddles it
  precise      ///< a point found by refinement, where both functions are within the precision of zero
};

/*!
\ingroup PkgProximityGraphsRef
A point written by `point_cloud_intersection()`.
\tparam Kernel the kernel of the surfaces
*/
template <class Kernel>
struct Intersection_point
{
  /// the point, in the frame of the first cloud
  typename Kernel::Point_3 point;
  /// approximate (a cloud point) or precise
  Intersection_point_kind kind = Intersection_point_kind::approximate;
  /// the cloud the approximate point belongs to: 0 for the first, 1 for the second (`symmetric`)
  int cloud = 0;
  /// the input index of the approximate point in its cloud (for a precise point: of the approximate one it refines)
  std::size_t index = 0;
  /// \f$ f_A \f$ at the point (the raw value, without boundary detection)
  double value_a = 0;
  /// \f$ f_B \f$ at the point (raw, evaluated at the point mapped into the second cloud's frame)
  double value_b = 0;
  /// approximate: the length of the straddling edge; precise: the radius of the intersection sphere it was found in
  double radius = 0;
};

/*!
\ingroup PkgProximityGraphsRef
A confirmed bracket of `point_cloud_intersection()` (named parameter `brackets_output`): a sample
and a partner of it along the graph of the same cloud on the other side of the other surface.
*/
struct Intersection_bracket
{
  /// the cloud of the two points: 0 for the first, 1 for the second (`symmetric`)
  int cloud = 0;
  /// the input index of the sample
  std::size_t sample = 0;
  /// the input index of its partner
  std::size_t partner = 0;
  /// the other surface's function at the sample (raw value)
  double value_sample = 0;
  /// the other surface's function at the partner (raw value)
  double value_partner = 0;
};

/*!
\ingroup PkgProximityGraphsRef
What a query of `point_cloud_intersection()` did (named parameter `statistics`).
*/
struct Intersection_statistics
{
  /// the samples drawn (n), per direction summed when `symmetric`
  std::size_t samples = 0;
  /// the number of surfels a of Lemma 5 that n samples cover with the coverage probability
  double surfels = 0;
  /// the sampling radius \f$ r(A') \f$ (of the last direction)
  double sampling_radius = 0;
  /// the surfel radius \f$ r(A) \f$ of the sampled cloud (of the last direction)
  double surfel_radius = 0;
  /// \f$ |\bar A| \f$: the distinct cloud points (not isolated) in the common box
  std::size_t points_in_box = 0;
  /// the samples skipped because \f$ |f_B| > 2 r(A') \f$ there, or f is not defined or outside a boundary
  std::size_t samples_skipped = 0;
  /// the evaluations of \f$ f_A \f$
  std::size_t evaluations_a = 0;
  /// the evaluations of \f$ f_B \f$
  std::size_t evaluations_b = 0;
  /// the brackets found (pairs of cloud points on either side of the other surface)
  std::size_t brackets = 0;
  /// the brackets whose straddling edge is shorter than both values: jumps of f, not crossings
  std::size_t rejected_jumps = 0;
  /// the brackets whose approximate point lies farther from the other cloud than \f$ |f| \f$ and two local
  /// spacings: f is not reliable there (its sign can turn beside a cloud)
  std::size_t rejected_away = 0;
  /// the approximate points found, each once (`max_points` may write fewer)
  std::size_t approximate_points = 0;
  /// the precise points found
  std::size_t precise_points = 0;
  /// the approximate points for which no point within the precision was found
  std::size_t refinement_failures = 0;
  /// the points the refinements evaluated (each point: \f$ f_A \f$ and \f$ f_B \f$ once)
  std::size_t refinement_evaluations = 0;
  /// the samples whose partners and paths came from the precomputed table
  std::size_t table_hits = 0;
  /// the samples whose table did not reach the bracket radius, treated on the fly
  std::size_t table_misses = 0;
  /// partners of opposite sign found on the fly to which the graph has no path of at most twice the bracket radius
  std::size_t unreachable_partners = 0;
  /// the vertices settled by the path searches
  std::size_t settled_vertices = 0;
  /// the seconds of the query (the surfaces are built before)
  double seconds = 0;
  /// the random seed
  std::uint64_t seed = 0;
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERSECTION_POINT_H
