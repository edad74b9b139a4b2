// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_SITE_SET_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_SITE_SET_H

#include <CGAL/Proximity_graphs/Duplicates_policy.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/internal/delaunay/Dimension_tools.h>
#include <CGAL/Proximity_graphs/internal/input/Point_range.h>

#include <CGAL/number_utils.h>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <utility>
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
    if(!is_finite_coordinate(p.cartesian(i))) return false;
  return true;
}

// The order in which to insert `n` points already sorted along a Hilbert curve: CGAL's biased
// randomized insertion order (rounds of random subsets, each swept along the curve, the small
// rounds first), built from the one curve: a random subsequence of a Hilbert order is an order of
// that subset along the same curve, so the rounds need not be sorted again as CGAL::spatial_sort
// does (each round keeps the locality of a curve order, and one sort of n points is saved).
// Returns positions on the curve; fixed seed, so the result is deterministic.
template <class Tools>
std::vector<Local_id> biased_randomized_order(std::size_t n)
{
  // CGAL's Multiscale_sort: the prefix of length n*ratio is done first, recursively, until a
  // prefix is shorter than brio_first_round_limit; prefix[] holds those lengths, n first
  std::vector<std::size_t> prefix{n};
  while(prefix.back() >= Tools::brio_first_round_limit)
    prefix.push_back(std::size_t(double(prefix.back()) * Tools::brio_ratio));
  const std::size_t rounds = prefix.size();
  CGAL_assertion(rounds < 256);
  std::vector<unsigned char> round_of(n); // round of each position, in blocks before the shuffle
  std::size_t k = 0;
  for(std::size_t r = 0; r < rounds; ++r)
    for(; k < prefix[rounds - 1 - r]; ++k) round_of[k] = (unsigned char)r;
  std::mt19937 random(0x5eed);               // Fisher-Yates with a generator the standard fixes,
  for(std::size_t i = n; i > 1; --i)         // so that every platform makes the same order
    std::swap(round_of[i - 1], round_of[std::size_t(random()) % i]);

  std::vector<std::size_t> start(rounds + 1, 0); // counting sort by round, stable along the curve
  for(unsigned char r : round_of) ++start[std::size_t(r) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<Local_id> order(n);
  for(std::size_t position = 0; position < n; ++position)
    order[start[round_of[position]]++] = Local_id(position);
  return order;
}

// Reads the range through the point map, rejects non-finite coordinates, and triangulates the
// points. The sites are numbered along one Hilbert curve (the filters look points up by id, cell
// after cell, and neighbouring ids are then neighbouring points); the insertion follows the biased
// randomized order made from that curve, each insertion hinted by the previous vertex. The
// triangulation's exact point location finds coincident points: they form one site, recorded
// under the lowest input index of the group.
template <class GT, int D, class PointRange, class PointMap>
Site_set<GT, D> make_triangulated_site_set(const PointRange& range, PointMap point_map, const GT& gt,
                                           Duplicates_policy policy,
                                           typename Dimension_tools<GT, D>::Triangulation& dt)
{
  typedef Dimension_tools<GT, D> Tools;
  typedef typename Tools::Point Point;
  typedef typename Tools::Triangulation::Vertex_handle Vertex_handle;

  Site_set<GT, D> sites;
  std::vector<Point> along_curve; // the input points, first in input order, then along the curve
  check_number_of_points(std::size_t(std::distance(range.begin(), range.end())));
  for(const auto& item : range) {
    const Point& p = get(point_map, item);
    if(!has_finite_coordinates<Point, D>(p)) throw not_finite_error(along_curve.size());
    along_curve.push_back(p);
  }
  const std::size_t n = along_curve.size();
  sites.number_of_points = n;
  static_assert(maximum_number_of_points < std::size_t((std::numeric_limits<Local_id>::max)()) / 4,
                "site ids keep two bits for flags");

  std::vector<Local_id> input_at(n); // position on the curve -> input index
  std::iota(input_at.begin(), input_at.end(), Local_id(0));
  Tools::hilbert_sort(gt, input_at, along_curve);
  {
    std::vector<Point> sorted(n);
    for(std::size_t k = 0; k < n; ++k) sorted[k] = along_curve[input_at[k]];
    along_curve.swap(sorted);
  }

  // Insert; a vertex's info is the curve position of the first point inserted there.
  std::vector<unsigned char> is_site(n, 0);
  std::vector<std::pair<Local_id, Local_id>> repeats; // (curve position of the site, input index)
  Vertex_handle hint;
  for(Local_id position : biased_randomized_order<Tools>(n)) {
    const std::size_t before = dt.number_of_vertices();
    if constexpr(D == 2) {
      typename Tools::Cell_handle face;
      if(hint != nullptr) face = hint->face();
      hint = dt.insert(along_curve[position], face);
    } else {
      hint = dt.insert(along_curve[position], hint);
    }
    if(dt.number_of_vertices() == before) { // the point is an existing vertex
      repeats.emplace_back(hint->info(), input_at[position]);
      continue;
    }
    hint->info() = position;
    is_site[position] = 1;
  }

  // Number the sites by their order along the curve.
  std::vector<Local_id> site_at(n); // curve position of a site -> local id
  sites.points.reserve(n - repeats.size());
  sites.input_index.reserve(n - repeats.size());
  for(std::size_t k = 0; k < n; ++k)
    if(is_site[k]) {
      site_at[k] = Local_id(sites.points.size());
      sites.points.push_back(along_curve[k]);
      sites.input_index.push_back(input_at[k]);
    }
  for(auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) v->info() = site_at[v->info()];

  std::sort(repeats.begin(), repeats.end());
  for(std::size_t i = 0; i < repeats.size();) {
    const Local_id site = site_at[repeats[i].first];
    std::vector<std::size_t> group{sites.input_index[site]};
    for(; i < repeats.size() && site_at[repeats[i].first] == site; ++i) group.push_back(repeats[i].second);
    std::sort(group.begin(), group.end());
    sites.input_index[site] = group.front();
    sites.duplicate_groups.push_back(std::move(group));
  }
  std::sort(sites.duplicate_groups.begin(), sites.duplicate_groups.end());
  if(policy == Duplicates_policy::reject) reject_duplicate_groups(sites.duplicate_groups);
  return sites;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_SITE_SET_H
