// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_COVERAGE_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_COVERAGE_H

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The constant c of the coverage probability p = exp(-exp(-c)) (manual, section "Samples and
// Surfels"): c = -ln(-ln p).
inline double coverage_constant(double probability) { return -std::log(-std::log(probability)); }

// The number of draws a ln a + c a that occupy each of a bins with the coverage probability.
inline double draws_for_surfels(double a, double c) { return a * std::log(a) + c * a; }

// The number a >= 1 of surfels that n draws occupy with the probability of c: the root of
// a ln a + c a = n (the function increases for a >= 1 when c > -1, which every p > exp(-e) gives;
// with a smaller c the largest root is taken), 1 if even one surfel needs more draws than n.
inline double surfels_for_draws(double n, double c)
{
  const auto g = [&](double a) { return draws_for_surfels(a, c); };
  double lo = (std::max)(1.0, std::exp(-1 - c)); // g is increasing from here
  if(!(g(lo) < n)) return lo;
  double hi = 2 * lo;
  while(g(hi) < n) hi *= 2;
  for(int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) < n ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// A seed for the random stream of item `k` of a query with seed `seed` (SplitMix64's finaliser):
// each sample and each refined point draws from its own stream, so that the result does not depend on
// the order in which threads take them.
inline unsigned int stream_seed(std::uint64_t seed, std::uint64_t k)
{
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (k + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<unsigned int>(z ^ (z >> 32));
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_COVERAGE_H
