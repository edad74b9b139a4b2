// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// Samples of analytic surfaces for the tests of the point-cloud surface.

#ifndef PG_TEST_SURFACE_SAMPLES_H
#define PG_TEST_SURFACE_SAMPLES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

namespace pg_gen {

// n points uniform on the unit sphere, moved radially by Gaussian noise of deviation `noise`.
inline std::vector<CGAL::Epick::Point_3> noisy_unit_sphere(std::size_t n, double noise, std::mt19937_64& g)
{
  std::normal_distribution<double> normal(0, 1);
  std::vector<CGAL::Epick::Point_3> p;
  for(std::size_t i = 0; i < n; ++i) {
    const double x = normal(g), y = normal(g), z = normal(g), l = std::sqrt(x * x + y * y + z * z);
    const double r = 1 + noise * normal(g);
    p.emplace_back(r * x / l, r * y / l, r * z / l);
  }
  return p;
}

// n points uniform on the square [-1, 1]^2 of the plane z = 0 outside a hole of radius `hole` about
// the origin, moved along z by uniform noise in [-noise, noise] (no noise: exactly on the plane).
inline std::vector<CGAL::Epick::Point_3> holed_square(std::size_t n, double hole, double noise, std::mt19937_64& g)
{
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<CGAL::Epick::Point_3> p;
  while(p.size() < n) {
    const double x = u(g), y = u(g);
    if(x * x + y * y < hole * hole) continue;
    p.emplace_back(x, y, noise > 0 ? noise * u(g) : 0.0);
  }
  return p;
}

} // namespace pg_gen

#endif // PG_TEST_SURFACE_SAMPLES_H
