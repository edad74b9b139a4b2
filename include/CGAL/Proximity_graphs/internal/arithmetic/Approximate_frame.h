// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_ARITHMETIC_APPROXIMATE_FRAME_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_ARITHMETIC_APPROXIMATE_FRAME_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The squared distance of two points of d double coordinates, as the search structures compute it.
inline double squared_distance_of(const double* a, const double* b, int d)
{
  double s = 0;
  for(int k = 0; k < d; ++k) {
    const double t = a[k] - b[k];
    s += t * t;
  }
  return s;
}

// Where a frame puts the origin of the mapped coordinates (see `Approximate_frame`).
enum class Frame_origin
{
  lower_corner, // at the lower corner of the bounding box: mapped coordinates in [0,1]^d
  zero          // at the input's origin: mapped coordinates exact for double input
};

// Approximate coordinates for the search structures, and the bound on how far distances between
// them are from the true ones.
//
// Each point x is mapped to a = x * s - o * s, s a power of two with s * (largest extent) <= 1 and
// o the lower corner of the bounding box (`Frame_origin::lower_corner`) or 0 (`Frame_origin::zero`),
// so that the mapped box has extents at most 1 and squared distances neither overflow nor
// underflow whatever the input's magnitude. Rounding makes each approximate coordinate differ from
// the true mapped one by at most `coordinate_error`: with the lower corner, one unit of 2^-53
// (x * s - o * s <= 1 is rounded once), with origin 0 nothing but underflow (x * s is exact), plus
// the conversion error of an exact number type. Then for the true mapped distance t and the
// distance t~ computed from approximate coordinates,
//     |t - t~| <= eta * t~ + delta,   eta = (d + 4) 2^-53 * 2,  delta = 2.5 sqrt(d) coordinate_error,
// plus an absolute term for squares that underflow, with a factor 2 of safety over the rounding
// analysis (two coordinate errors per difference, the relative error of each difference, of d
// squares and a sum, and of the final square root). Every search threshold is widened by this
// bound, so approximate distances only select candidates; exact predicates decide.
//
// An absolute delta of 2^-53 is far below every distance of points spread over the box, but not
// when one far point stretches the box: the distances among the others then shrink below it, every
// pair is a near-tie and searches degrade to all pairs. With origin 0 only the errors of the
// coordinates themselves remain, relative to the distances (a difference of two doubles is rounded
// relative to itself), so the frame costs nothing for such input. The lower corner is kept for
// the users whose bounds assume mapped coordinates of magnitude at most 1 (midpoints of sites).
struct Approximate_frame
{
  int d = 0;
  double scale = 1;            // s
  std::vector<double> lo;      // lower corner of the input's bounding box
  std::vector<double> shift;   // o * s: lo * s or 0
  std::vector<double> corner;  // mapped lower corner of the box: 0 or lo * s
  std::vector<double> extent;  // mapped extents, each in [0,1]
  double coordinate_error = 0;
  double eta = 0, delta = 0;
  // the square-root-free bounds of `squared_cut()` and `may_be_reordered()`: (delta / rho)^2 and
  // 1 + 4.2 (eta + rho) + 16u, rho = 2^-40 (the factor 4.2 covers the second-order terms)
  double tight_threshold = std::numeric_limits<double>::infinity(), tight_factor = 1;

  static constexpr double unit = std::numeric_limits<double>::epsilon() / 2; // 2^-53

  // true mapped distance <= upper(t~), >= lower(t~)
  double upper(double approximate) const { return approximate * (1 + eta) + delta; }
  double lower(double approximate) const { return (std::max)(0.0, approximate * (1 - eta) - delta); }

  // The largest approximate squared distance whose true distance can be at most `true_bound`.
  double approximate_squared_bound(double true_bound) const
  {
    const double t = (true_bound + delta) / (1 - eta);
    return t * t * (1 + 8 * unit);
  }
  // approximate_squared_bound(upper(sqrt(s))), the cut of a nearest-neighbour search whose k-th
  // candidate is at approximate squared distance s, without a square root when delta is below
  // rho = 2^-40 of the distance: then the bound is at most s ((1 + eta + 2 rho) / (1 - eta))^2
  // (1 + 8u) <= s `tight_factor`. Failing that, when delta is below 1e-8 of the distance, the bound
  // is at most s (1 + 4.01e-8) for any dimension up to 10^6. The tight factor keeps apart what the
  // error bound keeps apart: distances that differ in their 12th digit (from a far point, all
  // distances to the others agree to many digits) are not near-ties.
  double squared_cut(double s) const
  {
    if(s > tight_threshold) return s * tight_factor;
    if(s > 1e16 * delta * delta) return s * (1 + 1e-7);
    return approximate_squared_bound(upper(std::sqrt(s)));
  }
  // Whether true distances whose approximate squares are a <= b may be in either order (their
  // intervals overlap); square-root-free sufficient tests when delta is small against them (as in
  // `squared_cut()`: b beyond a times the factor keeps the intervals apart).
  bool may_be_reordered(double a, double b) const
  {
    if(a > tight_threshold) return b <= a * tight_factor;
    if(a > 1e16 * delta * delta) return b <= a * (1 + 1e-7);
    return lower(std::sqrt(b)) <= upper(std::sqrt(a));
  }
  // An approximate squared distance at most this certainly has a true distance below `true_bound`.
  double certain_squared_bound(double true_bound) const
  {
    const double t = (true_bound - delta) / (1 + eta);
    return t <= 0 ? -1 : t * t * (1 - 8 * unit);
  }

  // The mapped coordinate k of a point whose approximate coordinate k is x.
  double map(double x, int k) const { return x * scale - shift[std::size_t(k)]; }

  double squared_distance(const double* a, const double* b) const { return squared_distance_of(a, b, d); }
};

// The smallest box that contains the `n` points given by `approximate(i, k)` (a double): its lower
// corner in `lo[0..d)`, its upper corner in `hi[0..d)`; empty (+inf, -inf) when n = 0.
template <class Approximate>
void approximate_bounding_box(int d, std::size_t n, const Approximate& approximate, double* lo, double* hi)
{
  std::fill(lo, lo + d, std::numeric_limits<double>::infinity());
  std::fill(hi, hi + d, -std::numeric_limits<double>::infinity());
  for(std::size_t i = 0; i < n; ++i)
    for(int k = 0; k < d; ++k) {
      const double x = approximate(i, k);
      lo[k] = (std::min)(lo[k], x);
      hi[k] = (std::max)(hi[k], x);
    }
}

// The frame of `n` points given by `approximate(i, k)` (a double) and `error(i, k)` (a bound on how
// far it is from the true coordinate); `Approximate_frame::map()` then gives mapped coordinates.
template <class Approximate, class Error>
Approximate_frame make_approximate_frame(int d, std::size_t n, const Approximate& approximate, const Error& error,
                                         Frame_origin origin = Frame_origin::lower_corner)
{
  Approximate_frame f;
  f.d = d;
  f.lo.resize(std::size_t(d));
  std::vector<double> hi(f.lo.size());
  approximate_bounding_box(d, n, approximate, f.lo.data(), hi.data());
  double input_error = 0;
  for(std::size_t i = 0; i < n; ++i)
    for(int k = 0; k < d; ++k) input_error = (std::max)(input_error, error(i, k));
  double largest = 0, magnitude = 0;
  for(int k = 0; k < d && n > 0; ++k) {
    largest = (std::max)(largest, hi[std::size_t(k)] - f.lo[std::size_t(k)]);
    magnitude = (std::max)(magnitude, (std::max)(std::abs(hi[std::size_t(k)]), std::abs(f.lo[std::size_t(k)])));
  }
  // The exponent of s: at most 1000, so that s is finite even for subnormal extents (the mapped box
  // is then smaller than [0,1]^d, which only matters for the absolute error terms).
  int e = 0, exponent = 0;
  if(largest > 0 && std::isfinite(largest)) {
    std::frexp(largest, &e); // largest < 2^e
    exponent = (std::min)(-e, 1000);
  } else if(!std::isfinite(largest)) {
    exponent = -1024; // the extent overflowed: coordinates near ±DBL_MAX
  }
  if(magnitude > 0) {
    // Keep x * s finite when a tiny extent sits on huge coordinates; distances may then underflow,
    // which `delta` covers (only more candidates reach the exact predicates).
    std::frexp(magnitude, &e);
    exponent = (std::min)(exponent, 1000 - e);
  }
  f.scale = std::ldexp(1.0, exponent);
  f.shift.resize(std::size_t(d));
  f.corner.resize(std::size_t(d));
  f.extent.resize(std::size_t(d));
  for(int k = 0; k < d; ++k) {
    const std::size_t kk = std::size_t(k);
    const double lo_s = n == 0 ? 0 : f.lo[kk] * f.scale;
    f.shift[kk] = origin == Frame_origin::lower_corner ? lo_s : 0.0;
    f.corner[kk] = origin == Frame_origin::lower_corner ? 0.0 : lo_s;
    f.extent[kk] = n == 0 ? 0 : f.map(hi[kk], k) - f.corner[kk];
  }
  // x*s and lo*s are exact unless they underflow (an absolute error of at most 2^-1074). With the
  // lower corner their difference is rounded once (relative error 2^-53, at most 2^-53 in absolute
  // since it is <= 1); with origin 0 there is no difference. The conversion error of the input
  // scales with s.
  const double mapping_error = origin == Frame_origin::lower_corner ? 2 * Approximate_frame::unit : 0.0;
  f.coordinate_error = mapping_error + input_error * f.scale * (1 + 4 * Approximate_frame::unit) +
                       std::numeric_limits<double>::denorm_min() * 4;
  f.eta = 2 * (d + 4) * Approximate_frame::unit;
  // The second term bounds the error of squares that underflow (below sqrt(DBL_MIN) ~ 1.5e-154).
  f.delta = 2.5 * std::sqrt(double(d)) * f.coordinate_error + 4 * std::sqrt(double(d)) * 1.5e-154;
  const double rho = std::ldexp(1.0, -40), t = std::ldexp(f.delta, 40);
  f.tight_threshold = t * t;
  f.tight_factor = 1 + 4.2 * (f.eta + rho) + 16 * Approximate_frame::unit;
  return f;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_ARITHMETIC_APPROXIMATE_FRAME_H
