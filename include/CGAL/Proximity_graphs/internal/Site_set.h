// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_SITE_SET_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_SITE_SET_H

#include <CGAL/Proximity_graphs/Duplicates_policy.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/internal/Dimension_tools.h>

#include <CGAL/number_utils.h>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <limits>
#include <numeric>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The distinct input points ("sites"), numbered along a Hilbert curve so that the arrays indexed
// by local ids, the triangulation built in that order and the box hierarchy are all cache-friendly.
template <class GT, int D>
struct Site_set
{
  typedef typename Dimension_tools<GT, D>::Point Point;

  std::size_t number_of_points = 0;       // size of the input range, duplicates included
  std::vector<Point> points;              // local id -> site
  std::vector<std::size_t> input_index;   // local id -> lowest input index of the site's group
  std::vector<std::vector<std::size_t>> duplicate_groups; // sorted groups of size >= 2

  std::size_t size() const { return points.size(); }
};

template <class Point, int D>
bool has_finite_coordinates(const Point& p)
{
  for(int i = 0; i < D; ++i)
    if(!CGAL::is_finite(p.cartesian(i))) return false;
  return true;
}

// Reads the range through the point map, rejects non-finite coordinates, merges (or rejects)
// exact duplicates and numbers the sites along a Hilbert curve.
template <class GT, int D, class PointRange, class PointMap>
Site_set<GT, D> make_site_set(const PointRange& range, PointMap point_map, const GT& gt,
                              Duplicates_policy policy)
{
  typedef Dimension_tools<GT, D> Tools;
  typedef typename Tools::Point Point;
  typedef typename GT::FT FT;

  Site_set<GT, D> sites;
  std::vector<Point> all;
  for(const auto& item : range) {
    const Point& p = get(point_map, item);
    if(!has_finite_coordinates<Point, D>(p))
      throw Invalid_input("point " + std::to_string(all.size()) + " has a coordinate that is not finite",
                          all.size());
    all.push_back(p);
  }
  const std::size_t n = all.size();
  sites.number_of_points = n;
  if(n > std::size_t((std::numeric_limits<Local_id>::max)()) / 4)
    throw Invalid_input("too many points: at most " +
                        std::to_string((std::numeric_limits<Local_id>::max)() / 4) + " are supported");

  // Duplicates: sort by coordinates, ties by index, so each group is consecutive and starts with
  // its lowest index. Doubles compare exactly, so they are compared directly.
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  auto less = [&](std::size_t a, std::size_t b) {
    if constexpr(std::is_same<FT, double>::value) {
      for(int i = 0; i < D; ++i) {
        const double x = all[a].cartesian(i), y = all[b].cartesian(i);
        if(x != y) return x < y;
      }
      return a < b;
    } else {
      if(Tools::less(gt, all[a], all[b])) return true;
      if(Tools::less(gt, all[b], all[a])) return false;
      return a < b;
    }
  };
  std::sort(order.begin(), order.end(), less);

  std::vector<std::size_t> representatives;
  representatives.reserve(n);
  for(std::size_t k = 0; k < n;) {
    std::size_t end = k + 1;
    while(end < n && Tools::equal(gt, all[order[k]], all[order[end]])) ++end;
    if(end - k > 1) {
      if(policy == Duplicates_policy::reject)
        throw Invalid_input("point " + std::to_string(order[k + 1]) + " coincides with point " +
                            std::to_string(order[k]), order[k + 1]);
      sites.duplicate_groups.emplace_back(order.begin() + k, order.begin() + end);
    }
    representatives.push_back(order[k]);
    k = end;
  }
  std::sort(sites.duplicate_groups.begin(), sites.duplicate_groups.end());

  // Hilbert order of the sites.
  std::vector<Point> unique_points;
  unique_points.reserve(representatives.size());
  for(std::size_t r : representatives) unique_points.push_back(all[r]);
  std::vector<Local_id> ids(representatives.size());
  std::iota(ids.begin(), ids.end(), Local_id(0));
  Tools::hilbert_sort(gt, ids, unique_points);

  sites.points.reserve(ids.size());
  sites.input_index.reserve(ids.size());
  for(Local_id id : ids) {
    sites.points.push_back(unique_points[id]);
    sites.input_index.push_back(representatives[id]);
  }
  return sites;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_SITE_SET_H
