// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_FRONT_END_GRAPH_FRONT_END_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_FRONT_END_GRAPH_FRONT_END_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/Proximity_graph_traits_2.h>
#include <CGAL/Proximity_graphs/Proximity_graph_traits_3.h>
#include <CGAL/Proximity_graphs/parameters.h>
#include <CGAL/Proximity_graphs/internal/delaunay/Delaunay_graph_d.h>
#include <CGAL/Proximity_graphs/internal/delaunay/Graph_builder.h>
#include <CGAL/Proximity_graphs/internal/metric/Search_structure_choice.h>
#include <CGAL/Proximity_graphs/internal/metric/Lune_graphs_d.h>
#include <CGAL/Proximity_graphs/internal/input/Point_dimension.h>
#include <CGAL/Proximity_graphs/internal/input/Point_range.h>
#include <CGAL/Proximity_graphs/internal/delaunay/Site_set.h>
#include <CGAL/Proximity_graphs/internal/platform/parallel.h>

#include <CGAL/Dimension.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/iterator.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <iterator>
#include <numeric>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The graphs of the Delaunay family as the engines build them: the RNG and the β-skeleton are one
// lune graph of the engines (β = 2 and β ≥ 1); `Graph_kind` (graph_kinds.h) names them for users.
enum class Lune_family { triangulation_edges, delaunay, gabriel, lune, minimum_spanning_tree };

// The default traits of the triangulation graphs: `Proximity_graph_traits_2/3` of the kernel of
// 2D and 3D points, the kernel itself for `Point_d` (the triangulation-free engine).
template <class PointRange, class NP>
struct Graph_traits_default
{
  typedef typename Point_range<PointRange, NP>::Point Point;
  typedef typename Point_range<PointRange, NP>::Kernel Kernel;
  static constexpr bool is_dd = !Is_point_2<Kernel, Point>::value && !Is_point_3<Kernel, Point>::value;
  static constexpr int dimension = Is_point_2<Kernel, Point>::value ? 2 : (Is_point_3<Kernel, Point>::value ? 3 : 0);
  typedef std::conditional_t<is_dd, Kernel,
                             std::conditional_t<dimension == 2, Proximity_graph_traits_2<Kernel>, Proximity_graph_traits_3<Kernel>>>
    type;
};

// A point range of the Delaunay family with its named parameters (point map, traits).
template <class PointRange, class NP>
struct Point_range_helper : Point_range<PointRange, NP, typename Graph_traits_default<PointRange, NP>::type>
{
  static constexpr bool is_dd = Graph_traits_default<PointRange, NP>::is_dd;
  static constexpr int dimension = Graph_traits_default<PointRange, NP>::dimension;
};

template <class NP>
Neighborhood neighborhood_of(const NP& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::neighborhood), Neighborhood::open);
}

template <class FT>
void check_beta(const FT& beta)
{
  if(!CGAL::is_finite(beta) || !(beta >= FT(1)))
    throw Invalid_input("beta must be a finite number at least 1");
}

template <class ConcurrencyTag, class GT, int D, class Triangulation>
std::vector<Edge> run_graph(const Graph_builder<ConcurrencyTag, GT, D, Triangulation>& builder,
                            Lune_family kind, Neighborhood policy, const typename GT::FT& beta)
{
  switch(kind) {
  case Lune_family::triangulation_edges: return builder.triangulation_edges();
  case Lune_family::delaunay: return builder.delaunay_graph();
  case Lune_family::gabriel: return builder.gabriel(policy);
  case Lune_family::lune:
    // β = 1 is the Gabriel graph, including its co-spherical candidates under the open policy.
    return beta == typename GT::FT(1) ? builder.gabriel(policy) : builder.lune_graph(beta, policy);
  case Lune_family::minimum_spanning_tree: return builder.minimum_spanning_tree();
  }
  return {};
}

// Points of any dimension (Point_d): the Delaunay graphs through CGAL's dD Delaunay triangulation
// (at most 6 dimensions, Delaunay_graph_d.h), the others without a triangulation; writes the edges
// to `out` and the duplicate groups to the `duplicate_groups_output` parameter.
template <class ConcurrencyTag, class PointRange, class FT, class OutputIterator, class NP>
OutputIterator dd_graph_of_points(const PointRange& range, Lune_family kind, const FT& beta, OutputIterator out, const NP& np)
{
  if(kind == Lune_family::triangulation_edges || kind == Lune_family::delaunay)
    return delaunay_graph_of_points_d<ConcurrencyTag>(range, kind == Lune_family::triangulation_edges, out, np);
  if(kind == Lune_family::lune) check_beta(beta);
  const auto input = read_input_sites(range, np);
  report_duplicate_groups(input.duplicate_groups, np);
  if(input.size() < 2) return out;
  const Approximate_frame frame = frame_of(input);
  const Lune_graphs_d<ConcurrencyTag, FT> graphs(input.exact, input.input_index, frame, mapped_coordinates(input, frame));
  std::vector<Edge> edges;
  switch(kind) {
  case Lune_family::gabriel: edges = graphs.gabriel(neighborhood_of(np)); break;
  case Lune_family::lune: edges = graphs.lune_graph(beta, neighborhood_of(np)); break;
  case Lune_family::minimum_spanning_tree: edges = graphs.minimum_spanning_tree(); break;
  default: break;
  }
  for(const Edge& e : edges) *out++ = e;
  return out;
}

template <class ConcurrencyTag, class PointRange, class OutputIterator, class NP>
OutputIterator triangulation_graph_of_points(const PointRange& range, Lune_family kind,
                                             const typename Point_range_helper<PointRange, NP>::Geom_traits::FT& beta,
                                             OutputIterator out, const NP& np)
{
  typedef Point_range_helper<PointRange, NP> Helper;
  typedef typename Helper::Geom_traits GT;
  constexpr int D = Helper::dimension;

  if(kind == Lune_family::lune) check_beta(beta);
  const GT gt = Helper::geom_traits(np);
  const Duplicates_policy duplicates = duplicates_policy_of(np);
  // In parallel mode with more than one thread allowed, 3D points are triangulated by CGAL's
  // parallel triangulation (manual, section "Parallelism"): the graphs are the same, and on one
  // thread the sequential insertion is faster.
  const auto build = [&](auto& dt) {
    typedef std::remove_reference_t<decltype(dt)> Triangulation;
    const Site_set<GT, D> sites = make_triangulated_site_set<GT, D>(range, Helper::point_map(np), gt, duplicates, dt);
    report_duplicate_groups(sites.duplicate_groups, np);
    std::vector<Local_id> ids(sites.size());
    std::iota(ids.begin(), ids.end(), Local_id(0)); // sites are numbered in Hilbert order
    const Graph_builder<ConcurrencyTag, GT, D, Triangulation> builder(gt, dt, sites.points, sites.input_index, ids);
    for(const Edge& e : run_graph(builder, kind, neighborhood_of(np), beta)) *out++ = e;
  };
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(D == 3 && is_parallel<ConcurrencyTag>()) {
    if(allowed_threads() > 1) {
      typename Dimension_tools<GT, D>::Parallel_triangulation dt(gt);
      build(dt);
      return out;
    }
  }
#endif
  typename Dimension_tools<GT, D>::Triangulation dt(gt);
  build(dt);
  return out;
}

// The whole pipeline on a point range: 2D and 3D points through a Delaunay triangulation, Point_d
// without one.
template <class ConcurrencyTag, class PointRange, class OutputIterator, class NP>
OutputIterator graph_of_points(const PointRange& range, Lune_family kind,
                               const typename Point_range_helper<PointRange, NP>::Geom_traits::FT& beta,
                               OutputIterator out, const NP& np)
{
  if constexpr(Point_range_helper<PointRange, NP>::is_dd)
    return dd_graph_of_points<ConcurrencyTag>(range, kind, beta, out, np);
  else
    return triangulation_graph_of_points<ConcurrencyTag>(range, kind, beta, out, np);
}

// The same on an existing triangulation whose vertex infos are the indices to report.
template <class ConcurrencyTag, class Triangulation, class Beta, class OutputIterator, class NP>
OutputIterator graph_of_triangulation(const Triangulation& dt, Lune_family kind, const Beta& beta_value,
                                      OutputIterator out, const NP& np)
{
  typedef typename Triangulation::Point Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  constexpr int D = CGAL::Ambient_dimension<Point, Kernel>::value;
  typedef std::conditional_t<D == 2, Proximity_graph_traits_2<Kernel>, Proximity_graph_traits_3<Kernel>> Default_traits;
  typedef typename Geom_traits_of<NP, Default_traits>::type GT;
  const typename GT::FT beta(beta_value);
  if(kind == Lune_family::lune) check_beta(beta);
  const GT gt = Geom_traits_of<NP, Default_traits>::get(np);

  std::size_t size = 0;
  for(auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
    if(v->info() >= std::size_t((std::numeric_limits<Local_id>::max)()) / 4)
      throw Invalid_input("vertex info " + std::to_string(v->info()) + " is too large an index");
    size = (std::max)(size, std::size_t(v->info()) + 1);
  }
  std::vector<Point> points(size);
  std::vector<std::size_t> input_index(size);
  std::iota(input_index.begin(), input_index.end(), std::size_t(0));
  std::vector<Local_id> ids;
  for(auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) {
    points[v->info()] = v->point();
    ids.push_back(Local_id(v->info()));
  }
  Dimension_tools<GT, D>::hilbert_sort(gt, ids, points); // for the search structure
  const Graph_builder<ConcurrencyTag, GT, D, Triangulation> builder(gt, dt, points, input_index, ids);
  for(const Edge& e : run_graph(builder, kind, neighborhood_of(np), beta)) *out++ = e;
  return out;
}

// `make_*()`: the graph as an `Edge_list`.
template <class ConcurrencyTag, class PointRange, class NP>
Edge_list edge_list_of_points(const PointRange& range, Lune_family kind,
                              const typename Point_range_helper<PointRange, NP>::Geom_traits::FT& beta,
                              const NP& np)
{
  Edge_list result;
  result.number_of_points = std::size_t(std::distance(range.begin(), range.end()));
  graph_of_points<ConcurrencyTag>(range, kind, beta, std::back_inserter(result.edges),
                                  extend(np).duplicate_groups_output(std::back_inserter(result.duplicate_groups)));
  return result;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_FRONT_END_GRAPH_FRONT_END_H
