// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_NEAREST_CENTROID_NEIGHBORS_H
#define CGAL_PROXIMITY_GRAPHS_NEAREST_CENTROID_NEIGHBORS_H

#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/internal/metric/Centroid_neighbor_search.h>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

computes, for every input point p, its k nearest centroid neighbours, in the order they are chosen:
the first is the nearest other site; each next one is the site, among those not chosen yet, that
brings the centroid of the sites chosen so far and itself nearest to p. Unlike the k nearest
neighbours, which may all lie on one side of p, these tend to surround it: a site that pulls the
centroid back towards p wins over a nearer one beside those already taken. Editing and cleaning use
them as the neighbourhood of a training sample (`Training_graph::nearest_centroid_neighbors`).

Every comparison of two centroid distances is exact (as the sign of a polynomial of degree 2 in the
coordinates); equal distances go to the site with the lowest input index, so every list is unique
and reproducible. The first neighbour equals that of `k_nearest_neighbors()`.

Algorithm: each step is a nearest-site query from the point m p - S (S the sum of the m - 1 sites
chosen), answered by a kd-tree in up to 8 dimensions and by a scan of all sites above, with
distances bracketed in double and compared exactly only where the brackets overlap. The scan costs
O(k n^2 (d + k)); the kd-tree about O(k n log n) on spread-out points of low dimension.

\param points the input points (`Point_2`, `Point_3` or `Point_d` of a \cgal kernel)
\param k the number of neighbours, at least 1
\param np the named parameters `point_map`, `geom_traits`, `duplicates` (as for
       `make_r_sphere_of_influence_graph()`) and `spatial_index`: `Spatial_index::kd_tree` uses the
       kd-tree in every dimension; the other values leave the choice above

\throws Invalid_input if `k` is 0 or not smaller than the number of sites, if a coordinate is not
finite, if the points have different dimensions, or on duplicates with `Duplicates_policy::reject`
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Nearest_neighbor_lists nearest_centroid_neighbors(const PointRange& points, std::size_t k,
                                                  const NamedParameters& np = CGAL::parameters::default_values())
{
  return internal::nearest_centroid_neighbors<ConcurrencyTag>(points, k, np);
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_NEAREST_CENTROID_NEIGHBORS_H
