// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_ELLIPSOIDAL_INFLUENCE_GRAPH_H
#define CGAL_PROXIMITY_GRAPHS_ELLIPSOIDAL_INFLUENCE_GRAPH_H

#include <CGAL/Proximity_graphs/Influence_graph.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

An ellipsoidal r-sphere-of-influence graph as a value: what
`make_ellipsoidal_sphere_of_influence_graph()` returns. It is an `Influence_graph` (edges sorted,
virtual flags, the radii of influence \f$ r_p \f$ and their witnesses, duplicate groups), so it can
be used wherever one is expected, for instance as the graph of a `Point_set_surface_3`; it adds
the ellipsoid of influence of every input point (manual, section "Ellipsoids of Influence").

The ellipsoid of point `p` is
\f$ E_p = \{ x : (x-p)^T S_p (x-p) \le s_p^2 r_p^2 \} \f$, with the dimensionless symmetric shape
matrix \f$ S_p \f$ (`shape_of(i)`, its eigenvalues at least 1) and the scale \f$ s_p \ge 1 \f$
(`scale[i]`): its longest semi-axis is \f$ s_p r_p \f$. The graph's edges are decided exactly with
respect to these double values, taken as exact rationals, and to the exact \f$ r_p^2 \f$; they come
from a floating-point principal component analysis. `semi_axes_of(i)` and `axes_of(i)` describe the
same ellipsoid in the input's units: semi-axis `j` (ascending) along the unit direction `j`. Both
are approximations (to a few units in the last place) for display and further computations.

Coincident points share the ellipsoid of their site.
*/
struct Ellipsoidal_influence_graph : Influence_graph
{
  /// the dimension of the points
  int dimension = 0;
  /// the number of nearest other sites whose spread orients each ellipsoid
  std::size_t pca_neighbors = 0;
  /// the smallest ratio of a semi-axis to the longest one
  double minimum_axis_ratio = 0;
  /// per input point, `dimension * dimension` entries, row-major: the shape matrix \f$ S_p \f$
  std::vector<double> shape;
  /// per input point: \f$ s_p \f$, the longest semi-axis in units of \f$ r_p \f$
  std::vector<double> scale;
  /// per input point, `dimension` entries: the semi-axes, ascending (0 where \f$ r_p \f$ is)
  std::vector<double> semi_axes;
  /// per input point, `dimension * dimension` entries: row `j` is the unit direction of semi-axis `j`
  std::vector<double> axes;

  /// the shape matrix of input point `i`, row-major
  const double* shape_of(std::size_t i) const { return shape.data() + i * square(); }
  /// the `dimension` semi-axes of input point `i`, ascending
  const double* semi_axes_of(std::size_t i) const { return semi_axes.data() + i * std::size_t(dimension); }
  /// the directions of the semi-axes of input point `i`: `dimension` rows of `dimension` entries
  const double* axes_of(std::size_t i) const { return axes.data() + i * square(); }

private:
  std::size_t square() const { return std::size_t(dimension) * std::size_t(dimension); }
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_ELLIPSOIDAL_INFLUENCE_GRAPH_H
