// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// Measures of the intersection of two point-cloud surfaces against the analytic answer, shared by
// its tests and its benchmark: the unit spheres about 0 and (d, 0, 0) meet in the circle x = d / 2
// of radius sqrt(1 - d^2 / 4).

#ifndef PG_TEST_INTERSECTION_MEASURES_H
#define PG_TEST_INTERSECTION_MEASURES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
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

inline double median(std::vector<double> v)
{
  if(v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

} // namespace pg_gen

#endif // PG_TEST_INTERSECTION_MEASURES_H
