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

#include <CGAL/Bbox_3.h>
#include <CGAL/number_utils.h>
#include <boost/property_map/property_map.hpp>
#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_sort.h>
#endif

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <string>
#include <type_traits>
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

// Whether `Triangulation` is CGAL's parallel 3D triangulation (Dimension_tools<GT, 3>::Parallel_triangulation).
template <class Triangulation, class = void>
struct Inserts_in_parallel : std::false_type {};
#ifdef CGAL_LINKED_WITH_TBB
template <class Triangulation>
struct Inserts_in_parallel<Triangulation, std::void_t<typename Triangulation::Concurrency_tag>>
  : std::is_same<typename Triangulation::Concurrency_tag, CGAL::Parallel_tag> {};
#endif

// Inserts the points one after the other in the biased randomized order made from the curve, each
// insertion hinted by the previous vertex; the triangulation's exact point location finds the
// coincident points. Marks the curve positions that became vertices (a vertex's info is the
// curve position of the first point inserted there) and records every other point as
// (curve position of its site, input index).
template <class Tools, class Triangulation>
void insert_one_by_one(const std::vector<typename Tools::Point>& along_curve, const std::vector<Local_id>& input_at,
                       Triangulation& dt, std::vector<unsigned char>& is_site,
                       std::vector<std::pair<Local_id, Local_id>>& repeats)
{
  typedef typename Triangulation::Vertex_handle Vertex_handle;
  Vertex_handle hint;
  for(Local_id position : biased_randomized_order<Tools>(along_curve.size())) {
    const std::size_t before = dt.number_of_vertices();
    if constexpr(Tools::dimension == 2) {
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
}

#ifdef CGAL_LINKED_WITH_TBB
// The box of the points for CGAL's lock grid, or nothing if the grid cannot hold it: the grid maps
// coordinates to its cells in doubles, so a box that is flat, or so large or so small that its
// cells are not finite doubles, does not fit (nor does a flat set need the parallel insertion).
template <class Tools>
std::optional<CGAL::Bbox_3> lock_grid_box(const std::vector<typename Tools::Point>& points)
{
  CGAL::Bbox_3 box;
  for(const auto& p : points) box += p.bbox();
  for(int i = 0; i < 3; ++i) {
    const double extent = box.max(i) - box.min(i);
    if(!(extent > 0 && std::isfinite(extent) && std::isfinite(Tools::lock_grid_cells / extent))) return std::nullopt;
  }
  return box;
}

// The same as insert_one_by_one() with CGAL's parallel insertion. Coincident points are found
// first, by sorting the curve positions by the exact coordinates of their points, so that only
// distinct points reach the threads (which would otherwise race for the info of a shared vertex);
// the site of a group is its first position on the curve. The Delaunay triangulation of distinct
// points with CGAL's symbolic perturbation does not depend on the insertion order, so the graphs
// are those of the sequential insertion.
template <class Tools, class Triangulation>
void insert_in_parallel(const std::vector<typename Tools::Point>& along_curve, const CGAL::Bbox_3& box,
                        const std::vector<Local_id>& input_at, Triangulation& dt, std::vector<unsigned char>& is_site,
                        std::vector<std::pair<Local_id, Local_id>>& repeats)
{
  typedef typename Tools::Point Point;
  const std::size_t n = along_curve.size();
  std::vector<Local_id> by_point(n);
  std::iota(by_point.begin(), by_point.end(), Local_id(0));
  const auto lexicographic = [&](Local_id a, Local_id b) {
    for(int i = 0; i < Tools::dimension; ++i) {
      const CGAL::Comparison_result c = CGAL::compare(along_curve[a].cartesian(i), along_curve[b].cartesian(i));
      if(c != CGAL::EQUAL) return c;
    }
    return CGAL::EQUAL;
  };
  const auto compare = [&](Local_id a, Local_id b) {
    const CGAL::Comparison_result c = lexicographic(a, b);
    return c == CGAL::EQUAL ? a < b : c == CGAL::SMALLER;
  };
  tbb::parallel_sort(by_point.begin(), by_point.end(), compare);

  std::vector<std::pair<Point, Local_id>> distinct;
  distinct.reserve(n);
  for(std::size_t k = 0; k < n;) {
    const Local_id site = by_point[k];
    is_site[site] = 1;
    distinct.emplace_back(along_curve[site], site);
    for(++k; k < n && lexicographic(by_point[k], site) == CGAL::EQUAL; ++k) repeats.emplace_back(site, input_at[by_point[k]]);
  }
  typename Tools::Lock_grid locks(box, Tools::lock_grid_cells);
  dt.set_lock_data_structure(&locks);
  dt.insert(distinct.begin(), distinct.end());
  dt.set_lock_data_structure(nullptr);
}
#endif

// Reads the range through the point map, rejects non-finite coordinates, and triangulates the
// points. The sites are numbered along one Hilbert curve (the filters look points up by id, cell
// after cell, and neighbouring ids are then neighbouring points); coincident points form one
// site, recorded under the lowest input index of the group. `Triangulation` is the sequential
// triangulation of Dimension_tools, or in 3D with TBB its parallel one.
template <class GT, int D, class PointRange, class PointMap, class Triangulation>
Site_set<GT, D> make_triangulated_site_set(const PointRange& range, PointMap point_map, const GT& gt,
                                           Duplicates_policy policy, Triangulation& dt)
{
  typedef Dimension_tools<GT, D> Tools;
  typedef typename Tools::Point Point;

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

  std::vector<unsigned char> is_site(n, 0);
  std::vector<std::pair<Local_id, Local_id>> repeats; // (curve position of the site, input index)
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(Inserts_in_parallel<Triangulation>::value) {
    if(const std::optional<CGAL::Bbox_3> box = lock_grid_box<Tools>(along_curve)) {
      insert_in_parallel<Tools>(along_curve, *box, input_at, dt, is_site, repeats);
    } else {
      insert_one_by_one<Tools>(along_curve, input_at, dt, is_site, repeats);
    }
  } else
#endif
    insert_one_by_one<Tools>(along_curve, input_at, dt, is_site, repeats);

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
