// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_POINT_FITS_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_POINT_FITS_H

#include <CGAL/Proximity_graphs/internal/surface/Cloud_graph.h>
#include <CGAL/Proximity_graphs/smallest_eigenvector.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// Whether the spread of the covariance `b`, whose smallest eigenvalue is `l1`, is a line: its
// middle eigenvalue at most 1e-6 times its largest (the spread across the line at most 1e-3 of
// that along it; an exact line leaves rounding errors near 1e-16 there, a row of points written
// with six digits about 1e-10). The two larger eigenvalues are the roots of t^2 - s t + p, with
// s = trace - l1 and p = (sum of the principal 2x2 minors) - l1 s.
inline bool spread_is_a_line(const Symmetric_matrix_3& b, double l1)
{
  const double trace = b[0] + b[3] + b[5];
  const double minors = b[0] * b[3] - b[1] * b[1] + b[0] * b[5] - b[2] * b[2] + b[3] * b[5] - b[4] * b[4];
  const double sum = trace - l1, product = (std::max)(0.0, minors - l1 * sum);
  if(!(sum > 0)) return true;
  const double largest = 0.5 * (sum + std::sqrt((std::max)(0.0, sum * sum - 4 * product)));
  return product / largest <= 1e-6 * largest;
}

// The plane of each cloud point's neighbourhood in the graph (manual, section "Accuracy and Speed"): the point
// and its graph neighbours (distinct sites), their centroid and the direction of least spread
// about it (unweighted). It gives the unoriented normals that the orientation propagates, and the
// tangent plane a location is first put on (its anchor, and the first step of a projection).
// A point whose neighbourhood spans no plane (fewer than three sites, or on a line) has a zero
// normal. Coincident points share their representative's plane.
class Point_fits
{
public:
  Point_fits() = default;

  explicit Point_fits(const Cloud_graph& graph)
  {
    const std::size_t n = graph.size();
    centroid_.assign(3 * n, 0.0);
    normal_.assign(3 * n, 0.0);
    for(std::size_t v = 0; v < n; ++v) {
      if(graph.representative(v) != v) continue;
      const double* o = graph.at(v);
      for(int k = 0; k < 3; ++k) centroid_[3 * v + std::size_t(k)] = o[k];
      const std::size_t count = 1 + graph.edges_end(v) - graph.edges_begin(v);
      if(count < 3) continue;
      // about the point itself, in units of its mean edge, for accuracy, then centred
      const double unit = graph.mean_edge(v);
      double s[3] = {0, 0, 0}, m[6] = {0, 0, 0, 0, 0, 0};
      for(std::size_t k = graph.edges_begin(v); k < graph.edges_end(v); ++k) {
        const double* p = graph.at(graph.neighbor(k));
        const double d[3] = {(p[0] - o[0]) / unit, (p[1] - o[1]) / unit, (p[2] - o[2]) / unit};
        for(int j = 0; j < 3; ++j) s[j] += d[j];
        m[0] += d[0] * d[0];
        m[1] += d[0] * d[1];
        m[2] += d[0] * d[2];
        m[3] += d[1] * d[1];
        m[4] += d[1] * d[2];
        m[5] += d[2] * d[2];
      }
      const double w = double(count);
      const double c[3] = {s[0] / w, s[1] / w, s[2] / w};
      const Symmetric_matrix_3 b{{m[0] - w * c[0] * c[0], m[1] - w * c[0] * c[1], m[2] - w * c[0] * c[2],
                                  m[3] - w * c[1] * c[1], m[4] - w * c[1] * c[2], m[5] - w * c[2] * c[2]}};
      const Smallest_eigenpair_3 e = smallest_eigenpair(b);
      for(int k = 0; k < 3; ++k) centroid_[3 * v + std::size_t(k)] = o[k] + c[k] * unit;
      if(spread_is_a_line(b, e.value)) continue;
      for(int k = 0; k < 3; ++k) normal_[3 * v + std::size_t(k)] = e.vector[std::size_t(k)];
    }
    for(std::size_t v = 0; v < n; ++v) {
      const std::size_t r = graph.representative(v);
      if(r == v) continue;
      for(std::size_t k = 0; k < 3; ++k) {
        centroid_[3 * v + k] = centroid_[3 * r + k];
        normal_[3 * v + k] = normal_[3 * r + k];
      }
    }
  }

  const double* centroid(std::size_t v) const { return centroid_.data() + 3 * v; }
  // the unit normal of point v's plane, zero if it has none
  const double* normal(std::size_t v) const { return normal_.data() + 3 * v; }
  bool has_plane(std::size_t v) const { return normal_[3 * v] != 0 || normal_[3 * v + 1] != 0 || normal_[3 * v + 2] != 0; }
  const std::vector<double>& normals() const { return normal_; }

  // the foot of x (3 coordinates) on the plane through `through` (3 coordinates) with point v's
  // normal, into `foot`; x itself if v has no plane
  void foot(std::size_t v, const double* through, const double* x, double* foot) const
  {
    const double* nv = normal(v);
    const double t = (x[0] - through[0]) * nv[0] + (x[1] - through[1]) * nv[1] + (x[2] - through[2]) * nv[2];
    for(int k = 0; k < 3; ++k) foot[k] = x[k] - t * nv[k];
  }

private:
  std::vector<double> centroid_; // 3 per point
  std::vector<double> normal_;   // 3 per point
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_POINT_FITS_H
