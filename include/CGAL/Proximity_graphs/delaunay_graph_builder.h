// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_DELAUNAY_GRAPH_BUILDER_H
#define CGAL_PROXIMITY_GRAPHS_DELAUNAY_GRAPH_BUILDER_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Neighborhood.h>
#include <CGAL/Proximity_graphs/internal/front_end/Graph_front_end.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/tags.h>

#include <cstddef>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

The graphs of the Delaunay family of one 2D or 3D point set on one triangulation: the constructor
reads the points (as the graph functions do: finiteness, duplicates) and triangulates the sites
once; each member function then computes one graph from that triangulation. This pays the
triangulation once when several graphs of the same points are needed (and lets the cost of each
graph be measured apart from it). The results are those of the corresponding functions
(`delaunay_triangulation_edges()`, `delaunay_graph()`, `gabriel_graph()`,
`relative_neighborhood_graph()`, `beta_skeleton()`, `euclidean_minimum_spanning_tree()`).

\tparam Traits a model of `ProximityGraphTraits_2` (`D` = 2) or `ProximityGraphTraits_3` (`D` = 3)
\tparam D the dimension, 2 or 3
\tparam ConcurrencyTag `CGAL::Sequential_tag` (default), `CGAL::Parallel_tag` or
        `CGAL::Parallel_if_available_tag`; the parallel run gives the same output
*/
template <class Traits, int D, class ConcurrencyTag = CGAL::Sequential_tag>
class Delaunay_graph_builder
{
  typedef internal::Dimension_tools<Traits, D> Tools;
  typedef internal::Graph_builder<ConcurrencyTag, Traits, D> Builder;

public:
  /// the number type of β
  typedef typename Traits::FT FT;

  /*!
  reads and triangulates `points`.
  \param points a range of points (through `point_map`) of the traits' point type
  \param np `point_map`, `geom_traits` (a `Traits` object) and `duplicates`, as for the graph functions
  \throws Invalid_input as the graph functions
  */
  template <class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Delaunay_graph_builder(const PointRange& points, const NamedParameters& np = CGAL::parameters::default_values())
    : traits_(internal::Geom_traits_of<NamedParameters, Traits>::get(np)), triangulation_(traits_)
  {
    typedef internal::Point_range<PointRange, NamedParameters, Traits> Range;
    sites_ = internal::make_triangulated_site_set<Traits, D>(points, Range::point_map(np), traits_,
                                                             internal::duplicates_policy_of(np), triangulation_);
    ids_.resize(sites_.size());
    std::iota(ids_.begin(), ids_.end(), internal::Local_id(0)); // sites are numbered in Hilbert order
  }

  /// the number of input points, duplicates included
  std::size_t number_of_points() const { return sites_.number_of_points; }
  /// the number of distinct points
  std::size_t number_of_sites() const { return sites_.size(); }
  /// the groups of coincident points, as in `Edge_list::duplicate_groups`
  const std::vector<std::vector<std::size_t>>& duplicate_groups() const { return sites_.duplicate_groups; }

  /// the edges of the triangulation, sorted
  std::vector<Edge> triangulation_edges() const { return builder().triangulation_edges(); }
  /// the Delaunay graph, sorted
  std::vector<Edge> delaunay_graph() const { return builder().delaunay_graph(); }
  /// the Gabriel graph under `policy`, sorted
  std::vector<Edge> gabriel_graph(Neighborhood policy = Neighborhood::open) const { return builder().gabriel(policy); }
  /// the relative neighbourhood graph under `policy`, sorted
  std::vector<Edge> relative_neighborhood_graph(Neighborhood policy = Neighborhood::open) const
  {
    return builder().lune_graph(FT(2), policy);
  }
  /// the β-skeleton under `policy`, sorted; \throws Invalid_input unless β is finite and at least 1
  std::vector<Edge> beta_skeleton(const FT& beta, Neighborhood policy = Neighborhood::open) const
  {
    internal::check_beta(beta);
    return beta == FT(1) ? builder().gabriel(policy) : builder().lune_graph(beta, policy);
  }
  /// the Euclidean minimum spanning tree, sorted
  std::vector<Edge> euclidean_minimum_spanning_tree() const { return builder().minimum_spanning_tree(); }

private:
  Builder builder() const { return Builder(traits_, triangulation_, sites_.points, sites_.input_index, ids_); }

  Traits traits_;
  typename Tools::Triangulation triangulation_;
  internal::Site_set<Traits, D> sites_;
  std::vector<internal::Local_id> ids_;
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_DELAUNAY_GRAPH_BUILDER_H
