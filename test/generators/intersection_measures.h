// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// Measures of the intersection of two point-cloud surfaces against the analytic answer, shared by
// its tests and its benchmark: the unit spheres about 0 and (d, 0, 0) meet in the circle x = d / 2
// of radius sqrt(1 - d^2 / 4); and the random poses of a cloud against itself.

#ifndef PG_TEST_INTERSECTION_MEASURES_H
#define PG_TEST_INTERSECTION_MEASURES_H

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <vector>

namespace pg_gen {

// the mean r-SIG edge length of the surface's cloud (its points that are not isolated)
template <class Surface>
double mean_spacing(const Surface& s)
{
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t i = 0; i < s.size(); ++i)
    if(!s.is_isolated(i)) {
      sum += s.spacing(i);
      ++count;
    }
  return sum / double(count);
}

// the distance of x to the circle where the unit spheres about 0 and (d, 0, 0) meet
inline double circle_distance(const CGAL::Epick::Point_3& x, double d)
{
  return std::hypot(x.x() - d / 2, std::hypot(x.y(), x.z()) - std::sqrt(1 - d * d / 4));
}

// the share of 1000 points equally spaced on that circle within `reach` of one of `points`
inline double circle_coverage(const std::vector<CGAL::Epick::Point_3>& points, double d, double reach)
{
  const double radius = std::sqrt(1 - d * d / 4);
  std::size_t covered = 0;
  for(int i = 0; i < 1000; ++i) {
    const double t = 2 * 3.141592653589793 * i / 1000;
    const CGAL::Epick::Point_3 c(d / 2, radius * std::cos(t), radius * std::sin(t));
    for(const CGAL::Epick::Point_3& p : points)
      if(CGAL::squared_distance(p, c) <= reach * reach) {
        ++covered;
        break;
      }
  }
  return double(covered) / 1000;
}

// the share of 1000 points equally spaced on the segment x = z = 0, y in [y0, y0 + span], within
// squared distance `reach2` of one of `points`
inline double segment_coverage(const std::vector<CGAL::Epick::Point_3>& points, double y0, double span, double reach2)
{
  std::size_t covered = 0;
  for(int i = 0; i < 1000; ++i) {
    const CGAL::Epick::Point_3 c(0, y0 + span * i / 999, 0);
    for(const CGAL::Epick::Point_3& p : points)
      if(CGAL::squared_distance(p, c) <= reach2) {
        ++covered;
        break;
      }
  }
  return double(covered) / 1000;
}

// A random rigid motion: a uniform rotation (a normalised Gaussian quaternion), then a shift whose
// coordinates are Gaussian of deviation `shift`, drawn by `normal` (a standard normal distribution,
// kept by the caller from one motion to the next) from g in that order (z, y, x for the shift).
inline CGAL::Aff_transformation_3<CGAL::Epick> random_rigid_motion(std::mt19937_64& g, std::normal_distribution<double>& normal,
                                                                   double shift)
{
  double q[4], l = 0;
  for(double& c : q) {
    c = normal(g);
    l += c * c;
  }
  l = std::sqrt(l);
  const double w = q[0] / l, x = q[1] / l, y = q[2] / l, z = q[3] / l;
  const double tz = shift * normal(g), ty = shift * normal(g), tx = shift * normal(g);
  return CGAL::Aff_transformation_3<CGAL::Epick>(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), tx,
                                                 2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), ty,
                                                 2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y), tz);
}

inline double median(std::vector<double> v)
{
  if(v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

} // namespace pg_gen

#endif // PG_TEST_INTERSECTION_MEASURES_H
