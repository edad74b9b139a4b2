// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_INPUT_INPUT_SITES_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_INPUT_INPUT_SITES_H

#include <CGAL/Proximity_graphs/Duplicates_policy.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Exact_coordinates.h>
#include <CGAL/Proximity_graphs/internal/input/Point_dimension.h>
#include <CGAL/Proximity_graphs/internal/input/Point_range.h>
#include <CGAL/Proximity_graphs/internal/platform/Memory_hints.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <numeric>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// Types deduced from a point range of any dimension and its named parameters.
template <class PointRange, class NP>
struct Metric_range_helper : Point_range<PointRange, NP>
{
  typedef Point_range<PointRange, NP> Base;
  typedef typename Base::Point Point;
  typedef typename Base::Geom_traits Kernel; // `geom_traits` defaults to the points' kernel
  typedef typename Kernel::FT FT;
  static_assert(std::is_same<FT, double>::value || !std::is_floating_point<FT>::value,
                "coordinates must be double or of an exact number type");

};

// The distinct points of the input: coordinates in input order of their representatives.
template <class FT>
struct Input_sites
{
  std::size_t number_of_points = 0;
  int d = 0;
  Exact_coordinates<FT> exact;             // every input point, in input order
  std::vector<std::size_t> input_index;    // site -> lowest input index of its group
  std::vector<std::vector<std::size_t>> duplicate_groups;
  std::size_t size() const { return input_index.size(); }
};

// Groups exactly coincident points: `group[i]` receives the lowest index of the points equal to i.
// Double coordinates are hashed on their bits (with -0 = +0); exact ones are sorted exactly.
template <class FT>
Huge_page_vector<std::uint32_t> coincident_groups(const Exact_coordinates<FT>& c)
{
  const std::size_t n = c.size(); // at most maximum_number_of_points, checked by the caller
  const int d = c.dimension();
  Huge_page_vector<std::uint32_t> group(n);
  std::iota(group.begin(), group.end(), std::uint32_t(0));
  if constexpr(std::is_same<FT, double>::value) {
    std::size_t buckets = 16;
    while(buckets < 2 * n) buckets *= 2;
    const std::uint32_t empty = std::numeric_limits<std::uint32_t>::max();
    Huge_page_vector<std::uint32_t> table(buckets, empty);
    const auto slot_of = [&](std::size_t i) {
      std::uint64_t h = 0x9E3779B97F4A7C15ull;
      for(int k = 0; k < d; ++k) {
        const double x = c.coordinate(i, k) + 0.0; // -0 becomes +0
        std::uint64_t bits;
        std::memcpy(&bits, &x, sizeof bits);
        h = (h ^ bits) * 0xFF51AFD7ED558CCDull;
        h ^= h >> 32;
      }
      return std::size_t(h) & (buckets - 1);
    };
    // The slots of a batch of points are computed and fetched from memory ahead of their probes,
    // so that the cache misses of a large table overlap.
    constexpr std::size_t batch = 16;
    std::size_t slots[batch];
    for(std::size_t first = 0; first < n; first += batch) {
      const std::size_t last = (std::min)(n, first + batch);
      for(std::size_t i = first; i < last; ++i) {
        slots[i - first] = slot_of(i);
        prefetch_for_write(table.data() + slots[i - first]);
      }
      for(std::size_t i = first; i < last; ++i)
        for(std::size_t b = slots[i - first];; b = (b + 1) & (buckets - 1)) {
          if(table[b] == empty) { table[b] = std::uint32_t(i); break; }
          if(c.equal(table[b], i)) { group[i] = table[b]; break; }
        }
    }
  } else {
    std::vector<std::size_t> order(group.begin(), group.end());
    const auto less = [&](std::size_t a, std::size_t b) {
      for(int k = 0; k < d; ++k) {
        const Comparison_result r = CGAL::compare(c.coordinate(a, k), c.coordinate(b, k));
        if(r != EQUAL) return r == SMALLER;
      }
      return a < b;
    };
    std::sort(order.begin(), order.end(), less);
    for(std::size_t i = 1; i < n; ++i)
      if(c.equal(order[i - 1], order[i])) group[order[i]] = group[order[i - 1]];
  }
  return group;
}

// Reads the coordinates of every point of `range` through `point_map` into `coordinates`, point
// after point, and their dimension into `d`; checks the number of points, that every point has
// the dimension of the first and that every coordinate is finite. Returns the number of points.
// With `double_range`, every coordinate must also have a finite double approximation (see
// `check_double_range()`); without, any finite number will do.
template <class Kernel, class PointRange, class PointMap, class Vector>
std::size_t read_coordinates(const PointRange& range, const PointMap& point_map, Vector& coordinates, int& d,
                             bool double_range = true)
{
  typedef typename Vector::value_type FT;
  const std::size_t count = std::size_t(std::distance(range.begin(), range.end()));
  check_number_of_points(count);
  std::size_t i = 0;
  for(const auto& value : range) {
    const auto& p = get(point_map, value);
    const int dp = point_dimension<Kernel>(p);
    if(i == 0) {
      d = dp;
      coordinates.reserve(count * std::size_t(d));
    } else if(dp != d) {
      throw dimension_error(i, dp, d);
    }
    for(int k = 0; k < dp; ++k) {
      coordinates.push_back(FT(p[k]));
      if(double_range) check_double_range(coordinates.back(), i);
      else if(!is_finite_coordinate(coordinates.back())) throw not_finite_error(i);
    }
    ++i;
  }
  return i;
}

// Reads the points of a range: checks dimensions and finiteness, merges or rejects duplicates.
template <class PointRange, class NP>
Input_sites<typename Metric_range_helper<PointRange, NP>::FT> read_input_sites(const PointRange& range, const NP& np,
                                                                               bool double_range = true)
{
  typedef Metric_range_helper<PointRange, NP> Helper;
  typedef typename Helper::FT FT;
  Input_sites<FT> s;
  Huge_page_vector<FT> coordinates;
  s.number_of_points = read_coordinates<typename Helper::Kernel>(range, Helper::point_map(np), coordinates, s.d, double_range);
  s.exact = Exact_coordinates<FT>(s.d, std::move(coordinates));
  const Huge_page_vector<std::uint32_t> group = coincident_groups(s.exact);

  const Duplicates_policy policy = duplicates_policy_of(np);
  std::vector<std::size_t> representatives;
  reserve_on_huge_pages(representatives, s.number_of_points);
  Huge_page_vector<std::uint32_t> slot; // representative -> its duplicate group + 1 (0: none yet)
  for(std::size_t j = 0; j < s.number_of_points; ++j) {
    if(group[j] == j) {
      representatives.push_back(j);
      continue;
    }
    if(slot.empty()) slot.assign(s.number_of_points, 0);
    std::uint32_t& g = slot[group[j]];
    if(g == 0) {
      s.duplicate_groups.push_back({group[j]});
      g = std::uint32_t(s.duplicate_groups.size());
    }
    s.duplicate_groups[g - 1].push_back(j);
  }
  std::sort(s.duplicate_groups.begin(), s.duplicate_groups.end()); // by lowest member
  if(policy == Duplicates_policy::reject) reject_duplicate_groups(s.duplicate_groups);
  s.input_index = std::move(representatives);
  return s;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_INPUT_INPUT_SITES_H
