// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_DIMENSION_TOOLS_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_DIMENSION_TOOLS_H

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_data_structure_2.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>
#ifdef CGAL_LINKED_WITH_TBB
#include <CGAL/Spatial_lock_grid_3.h>
#endif

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// Local vertex ids: positions of the sites along a Hilbert curve, stored as the vertices' info.
typedef std::uint32_t Local_id;

// What the dimension-generic code needs from one ambient dimension: the point type, the
// triangulation, and the kernel tests used on triangulation cells.
template <class GT, int D>
struct Dimension_tools;

template <class GT>
struct Dimension_tools<GT, 2>
{
  static constexpr int dimension = 2;
  typedef typename GT::Point_2 Point;
  typedef CGAL::Triangulation_vertex_base_with_info_2<Local_id, GT> Vb;
  typedef CGAL::Triangulation_data_structure_2<Vb> Tds;
  typedef CGAL::Delaunay_triangulation_2<GT, Tds> Triangulation;
  typedef typename Triangulation::Face_handle Cell_handle;

  // The rounds of CGAL's biased randomized insertion order in this dimension (the defaults of
  // CGAL::spatial_sort): the points inserted before a round are the fraction `brio_ratio` of
  // those inserted up to its end; the first round has fewer than `brio_first_round_limit` points.
  static constexpr double brio_ratio = 0.25;
  static constexpr std::size_t brio_first_round_limit = 16;

  // Orders ids along a Hilbert curve (median policy, as CGAL's spatial sort).
  static void hilbert_sort(const GT& gt, std::vector<Local_id>& ids, const std::vector<Point>& pts)
  {
    if(ids.size() < 2) return; // (make_property_map needs a non-empty vector)
    typedef typename CGAL::Pointer_property_map<Point>::const_type Map;
    CGAL::Spatial_sort_traits_adapter_2<GT, Map> traits(CGAL::make_property_map(pts), gt);
    std::vector<std::size_t> keys(ids.begin(), ids.end()); // the adapter's key type
    CGAL::hilbert_sort(keys.begin(), keys.end(), traits, CGAL::Hilbert_sort_median_policy());
    std::copy(keys.begin(), keys.end(), ids.begin());
  }

  // Is `s` on the circumcircle of the (finite, full-dimensional) face `a b c`?
  static bool cocircular(const GT& gt, const Point& a, const Point& b, const Point& c, const Point& s)
  { return gt.side_of_oriented_circle_2_object()(a, b, c, s) == ON_ORIENTED_BOUNDARY; }

  // Is `v` in the diametral ball of `p q`: strictly (ON_BOUNDED_SIDE), on its sphere, or outside.
  static Bounded_side side_of_diametral_ball(const GT& gt, const Point& p, const Point& q, const Point& v)
  { return gt.side_of_bounded_circle_2_object()(p, q, v); }

  static Bounded_side side_of_lune(const GT& gt, const Point& p, const Point& q, const Point& v,
                                   const typename GT::FT& beta)
  { return gt.side_of_beta_lune_2_object()(p, q, v, beta); }

  static Comparison_result compare_distance(const GT& gt, const Point& p, const Point& q,
                                            const Point& r, const Point& s)
  { return gt.compare_distance_2_object()(p, q, r, s); }
};

template <class GT>
struct Dimension_tools<GT, 3>
{
  static constexpr int dimension = 3;
  typedef typename GT::Point_3 Point;
  typedef CGAL::Triangulation_vertex_base_with_info_3<Local_id, GT> Vb;
  typedef CGAL::Delaunay_triangulation_cell_base_3<GT> Cb;
  typedef CGAL::Triangulation_data_structure_3<Vb, Cb> Tds;
  typedef CGAL::Delaunay_triangulation_3<GT, Tds> Triangulation;
  typedef typename Triangulation::Cell_handle Cell_handle;
#ifdef CGAL_LINKED_WITH_TBB
  // CGAL's parallel triangulation (manual, section "Parallelism"): a concurrent data structure and
  // a grid of locks over the points' box, in which the threads insert at once.
  typedef CGAL::Triangulation_data_structure_3<Vb, Cb, CGAL::Parallel_tag> Parallel_tds;
  typedef CGAL::Spatial_lock_grid_3<CGAL::Tag_priority_blocking> Lock_grid;
  typedef CGAL::Delaunay_triangulation_3<GT, Parallel_tds, CGAL::Default, Lock_grid> Parallel_triangulation;
  // Cells of the lock grid along each axis (CGAL's examples use 50).
  static constexpr int lock_grid_cells = 50;
#endif

  // The rounds of CGAL's biased randomized insertion order in this dimension (the defaults of
  // CGAL::spatial_sort): the points inserted before a round are the fraction `brio_ratio` of
  // those inserted up to its end; the first round has fewer than `brio_first_round_limit` points.
  static constexpr double brio_ratio = 0.125;
  static constexpr std::size_t brio_first_round_limit = 64;

  // Orders ids along a Hilbert curve (median policy, as CGAL's spatial sort).
  static void hilbert_sort(const GT& gt, std::vector<Local_id>& ids, const std::vector<Point>& pts)
  {
    if(ids.size() < 2) return; // (make_property_map needs a non-empty vector)
    typedef typename CGAL::Pointer_property_map<Point>::const_type Map;
    CGAL::Spatial_sort_traits_adapter_3<GT, Map> traits(CGAL::make_property_map(pts), gt);
    std::vector<std::size_t> keys(ids.begin(), ids.end()); // the adapter's key type
    CGAL::hilbert_sort(keys.begin(), keys.end(), traits, CGAL::Hilbert_sort_median_policy());
    std::copy(keys.begin(), keys.end(), ids.begin());
  }

  static bool cospherical(const GT& gt, const Point& a, const Point& b, const Point& c, const Point& d,
                          const Point& s)
  { return gt.side_of_oriented_sphere_3_object()(a, b, c, d, s) == ON_ORIENTED_BOUNDARY; }

  // For a 3D triangulation of coplanar points: is `s` on the circle through `a b c`?
  static bool coplanar_cocircular(const GT& gt, const Point& a, const Point& b, const Point& c,
                                  const Point& s)
  { return gt.coplanar_side_of_bounded_circle_3_object()(a, b, c, s) == ON_BOUNDARY; }

  static Bounded_side side_of_diametral_ball(const GT& gt, const Point& p, const Point& q, const Point& v)
  { return gt.side_of_bounded_sphere_3_object()(p, q, v); }

  static Bounded_side side_of_lune(const GT& gt, const Point& p, const Point& q, const Point& v,
                                   const typename GT::FT& beta)
  { return gt.side_of_beta_lune_3_object()(p, q, v, beta); }

  static Comparison_result compare_distance(const GT& gt, const Point& p, const Point& q,
                                            const Point& r, const Point& s)
  { return gt.compare_distance_3_object()(p, q, r, s); }
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_DIMENSION_TOOLS_H
