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
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The distinct input points ("sites"), numbered along a Hilbert curve, so that the arrays indexed
// by local ids are cache-friendly.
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

// Reads the range through the point map, rejects non-finite coordinates, and triangulates the
// points in CGAL's spatial-sort order (measured 20% faster to insert than one Hilbert curve; its
// shuffle has a fixed seed, so the result is deterministic), each insertion hinted by the previous
// vertex. The triangulation's exact point location finds coincident points: they form one site,
// recorded under the lowest input index of the group.
template <class GT, int D, class PointRange, class PointMap>
Site_set<GT, D> make_triangulated_site_set(const PointRange& range, PointMap point_map, const GT& gt,
                                           Duplicates_policy policy,
                                           typename Dimension_tools<GT, D>::Triangulation& dt)
{
  typedef Dimension_tools<GT, D> Tools;
  typedef typename Tools::Point Point;
  typedef typename Tools::Triangulation::Vertex_handle Vertex_handle;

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
  if(n >= std::size_t((std::numeric_limits<Local_id>::max)()) / 4)
    throw Invalid_input("too many points: at most " +
                        std::to_string((std::numeric_limits<Local_id>::max)() / 4 - 1) + " are supported");

  std::vector<Local_id> order(n);
  std::iota(order.begin(), order.end(), Local_id(0));
  Tools::spatial_sort(gt, order, all, true);

  std::vector<std::vector<std::size_t>> members; // local id -> the other input indices of its group
  sites.points.reserve(n);
  sites.input_index.reserve(n);
  Vertex_handle hint;
  for(Local_id input : order) {
    const std::size_t before = dt.number_of_vertices();
    if constexpr(D == 2) {
      typename Tools::Cell_handle face;
      if(hint != nullptr) face = hint->face();
      hint = dt.insert(all[input], face);
    } else {
      hint = dt.insert(all[input], hint);
    }
    if(dt.number_of_vertices() == before) { // the point is an existing vertex
      const Local_id id = hint->info();
      if(members.size() <= id) members.resize(std::size_t(id) + 1);
      members[id].push_back(input);
      continue;
    }
    hint->info() = Local_id(sites.points.size());
    sites.points.push_back(all[input]);
    sites.input_index.push_back(input);
  }

  for(std::size_t id = 0; id < members.size(); ++id) {
    if(members[id].empty()) continue;
    std::vector<std::size_t> group = std::move(members[id]);
    group.push_back(sites.input_index[id]);
    std::sort(group.begin(), group.end());
    sites.input_index[id] = group.front();
    sites.duplicate_groups.push_back(std::move(group));
  }
  std::sort(sites.duplicate_groups.begin(), sites.duplicate_groups.end());
  if(policy == Duplicates_policy::reject && !sites.duplicate_groups.empty()) {
    // name the first input point that repeats an earlier one
    std::size_t first = n, earlier = n;
    for(const auto& g : sites.duplicate_groups)
      if(g[1] < first) { first = g[1]; earlier = g[0]; }
    throw Invalid_input("point " + std::to_string(first) + " coincides with point " + std::to_string(earlier),
                        first);
  }

  // Renumber the sites along one Hilbert curve: the filters look points up by id, cell after
  // cell, and neighbouring ids are then neighbouring points (the insertion order above is made
  // of rounds that each sweep the whole domain).
  const std::size_t m = sites.points.size();
  std::vector<Local_id> hilbert(m);
  std::iota(hilbert.begin(), hilbert.end(), Local_id(0));
  Tools::spatial_sort(gt, hilbert, sites.points, false);
  std::vector<Local_id> new_id(m);
  for(std::size_t k = 0; k < m; ++k) new_id[hilbert[k]] = Local_id(k);
  for(auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) v->info() = new_id[v->info()];
  std::vector<Point> points(m);
  std::vector<std::size_t> input_index(m);
  for(std::size_t k = 0; k < m; ++k) {
    points[k] = sites.points[hilbert[k]];
    input_index[k] = sites.input_index[hilbert[k]];
  }
  sites.points.swap(points);
  sites.input_index.swap(input_index);
  return sites;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_SITE_SET_H
