// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_INTERPOLATION_SEARCH_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_INTERPOLATION_SEARCH_H

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// Two adjacent positions of a path whose values straddle zero (manual, section "Brackets and Paths").
struct Straddle
{
  std::size_t low = 0, high = 0;         // low < high, or low == high at an exact zero at an end
  double value_low = 0, value_high = 0;  // the values there
  std::size_t evaluations = 0;           // the values asked of `value` (the two ends not included)
  bool defined = false;                  // false if the ends do not straddle zero or a value was NaN
};

// Interpolation search for the sign change of f along positions 0 .. m-1 of a path, f(0) = first and
// f(m-1) = last of opposite signs (or one of them zero): the search keeps a negative value at one
// end l of the interval and a non-negative one at the other end r (the path is read backwards
// when the negative value is at its end), guesses the zero by linear interpolation of the two,
// clamped into the open interval so that each step shrinks it, and halves the interval instead
// after an interpolation step that did not halve it (so it takes O(log log m) steps on
// near-linear values and never more than about 2 log m). It stops when l and r are adjacent.
template <class Value>
Straddle interpolation_search(std::size_t m, double first, double last, const Value& value)
{
  Straddle s;
  if(m == 0 || std::isnan(first) || std::isnan(last)) return s;
  if(first == 0 || last == 0 || m == 1) {
    if(first != 0 && last != 0) return s; // one position, nonzero: no sign change
    const std::size_t at = first == 0 ? 0 : m - 1;
    s.low = s.high = at;
    s.value_low = s.value_high = 0;
    s.defined = true;
    return s;
  }
  if((first < 0) == (last < 0)) return s;
  const bool backwards = !(first < 0);
  // position k of the search is position index(k) of the path
  const auto index = [&](std::size_t k) { return backwards ? m - 1 - k : k; };
  std::size_t l = 0, r = m - 1;
  double vl = backwards ? last : first, vr = backwards ? first : last;
  bool bisect = false;
  while(r > l + 1) {
    std::size_t x;
    if(bisect) {
      x = l + (r - l) / 2;
    } else {
      const double t = -vl / (vr - vl) * double(r - l); // vl < 0 <= vr: 0 < t <= r - l
      x = l + std::size_t(std::ceil(t));
      x = (std::max)(l + 1, (std::min)(r - 1, x));
    }
    const double vx = value(index(x));
    ++s.evaluations;
    if(std::isnan(vx)) return s;
    const std::size_t before = r - l;
    if(vx < 0) {
      l = x;
      vl = vx;
    } else {
      r = x;
      vr = vx;
    }
    // after interpolation: bisect next if the interval did not at least halve
    bisect = !bisect && 2 * (r - l) > before;
  }
  s.defined = true;
  if(backwards) {
    s.low = index(r);
    s.high = index(l);
    s.value_low = vr;
    s.value_high = vl;
  } else {
    s.low = l;
    s.high = r;
    s.value_low = vl;
    s.value_high = vr;
  }
  return s;
}

// The first position k of the ascending `keys` [0, m) with keys[k] >= bound (m if none), by
// interpolation search on the keys, halving instead after a step that did not halve the interval.
template <class Key>
std::size_t interpolation_lower_bound(std::size_t m, const Key& key, double bound)
{
  if(m == 0 || !(key(0) < bound)) return 0;
  if(key(m - 1) < bound) return m;
  // invariant: key(l) < bound <= key(r)
  std::size_t l = 0, r = m - 1;
  bool bisect = false;
  while(r > l + 1) {
    std::size_t x;
    const double kl = key(l), kr = key(r);
    if(bisect || !(kr > kl)) {
      x = l + (r - l) / 2;
    } else {
      const double t = (bound - kl) / (kr - kl) * double(r - l);
      x = l + std::size_t(std::ceil(t));
      x = (std::max)(l + 1, (std::min)(r - 1, x));
    }
    const std::size_t before = r - l;
    (key(x) < bound ? l : r) = x;
    bisect = !bisect && 2 * (r - l) > before;
  }
  return r;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_INTERPOLATION_SEARCH_H
