// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_BOOST_GRAPH_H
#define CGAL_PROXIMITY_GRAPHS_BOOST_GRAPH_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/internal/input/Point_dimension.h>

#include <CGAL/Dimension.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>
#include <boost/graph/adjacency_list.hpp>
#include <boost/property_map/property_map.hpp>

#include <cmath>
#include <cstddef>
#include <iterator>
#include <type_traits>

namespace CGAL {
namespace Proximity_graphs {

/// \ingroup PkgProximityGraphsRef
/// The Boost.Graph type returned by `to_boost_graph()`: vertex descriptors are the input indices.
typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> Boost_graph;

/// \ingroup PkgProximityGraphsRef
/// The Boost.Graph type returned by `to_weighted_boost_graph()`, with a `double` edge weight.
typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                              boost::property<boost::edge_weight_t, double>>
  Weighted_boost_graph;

/*!
\ingroup PkgProximityGraphsRef
returns `graph` as a Boost.Graph `adjacency_list` with one vertex per input point (duplicates
included, as isolated vertices), so that every BGL algorithm applies.
*/
inline Boost_graph to_boost_graph(const Edge_list& graph)
{
  return Boost_graph(graph.edges.begin(), graph.edges.end(), graph.number_of_points);
}

/*!
\ingroup PkgProximityGraphsRef
returns `graph` as a Boost.Graph `adjacency_list` whose `edge_weight` is the Euclidean length of each
edge, rounded to `double`. The weights are approximations, suited to shortest paths and display; the
graph itself was decided exactly.

\tparam PointRange a random-access range of `Point_2`, `Point_3` or `Point_d` (the points the graph was built on)
\tparam PointMap a `ReadablePropertyMap` from the range's value type to the points
*/
template <class PointRange, class PointMap>
Weighted_boost_graph to_weighted_boost_graph(const PointRange& points, const Edge_list& graph, PointMap point_map)
{
  Weighted_boost_graph g(graph.number_of_points);
  const auto begin = std::begin(points);
  for(const Edge& e : graph.edges) {
    const auto& p = get(point_map, *(begin + e.first));
    const auto& q = get(point_map, *(begin + e.second));
    typedef std::decay_t<decltype(p)> Point;
    typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
    const int dimension = internal::point_dimension<Kernel>(p);
    double squared_length = 0;
    for(int i = 0; i < dimension; ++i) {
      const double d = CGAL::to_double(p[i]) - CGAL::to_double(q[i]);
      squared_length += d * d;
    }
    const double length = std::sqrt(squared_length);
    boost::add_edge(e.first, e.second, length, g);
  }
  return g;
}

/// \ingroup PkgProximityGraphsRef
/// `to_weighted_boost_graph()` for a range of points.
template <class PointRange>
Weighted_boost_graph to_weighted_boost_graph(const PointRange& points, const Edge_list& graph)
{
  typedef typename std::iterator_traits<decltype(std::begin(points))>::value_type Point;
  return to_weighted_boost_graph(points, graph, CGAL::Identity_property_map<Point>());
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_BOOST_GRAPH_H
