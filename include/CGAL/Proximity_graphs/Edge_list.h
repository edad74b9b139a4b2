// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_EDGE_LIST_H
#define CGAL_PROXIMITY_GRAPHS_EDGE_LIST_H

#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/// \ingroup PkgProximityGraphsRef
/// An undirected edge as a pair of positions in the input range, `first < second`.
using Edge = std::pair<std::size_t, std::size_t>;

/*!
\ingroup PkgProximityGraphsRef

A proximity graph as a value: what the `make_*()` functions return.

Vertex `i` is the point at position `i` of the input range. `edges` is sorted ascending and
every edge has `first < second`. When the input had coincident points, each group is listed in
`duplicate_groups` (sorted, lowest index first); only the first member of a group appears in edges.
*/
struct Edge_list
{
  /// number of points of the input range (including duplicates)
  std::size_t number_of_points = 0;
  /// the edges, sorted ascending, `first < second`
  std::vector<Edge> edges;
  /// the groups of coincident input points, each sorted, with at least two members
  std::vector<std::vector<std::size_t>> duplicate_groups;
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_EDGE_LIST_H
