// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INFLUENCE_GRAPH_H
#define CGAL_PROXIMITY_GRAPHS_INFLUENCE_GRAPH_H

#include <CGAL/Proximity_graphs/Edge_list.h>

#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

An r-sphere-of-influence graph as a value: what `make_r_sphere_of_influence_graph()` returns.

Vertex `i` is the point at position `i` of the input range. `edges` holds every edge of the
r-SIG, sorted ascending with `first < second`; `is_virtual[e]` tells whether `edges[e]` was
pruned as too long (its length is at least `prune_threshold`). Pruned edges are kept, marked, so
that a search can still bridge a gap over them; a plain graph of the real edges is
`real_edges()`.

Every input point `i` has its radius of influence: the distance to its r-th nearest other site,
as a `double` within one unit in the last place in `radius[i]`, and given exactly by
`radius_witness[i]`, the input index of a site at exactly that distance. Coincident points share the radius of their site.
*/
struct Influence_graph
{
  /// number of points of the input range (including duplicates)
  std::size_t number_of_points = 0;
  /// the rank r of the neighbour that defines the radii (1 for the sphere-of-influence graph)
  std::size_t r = 1;
  /// all edges, real and virtual, sorted ascending, `first < second`
  std::vector<Edge> edges;
  /// `is_virtual[e] != 0` iff `edges[e]` was pruned; same size as `edges`
  std::vector<unsigned char> is_virtual;
  /// per input point: the distance to its r-th nearest other site, within one ulp
  std::vector<double> radius;
  /// per input point: the input index of a site at exactly that distance (lowest index of its group)
  std::vector<std::size_t> radius_witness;
  /// edges at least this long are virtual; `+infinity` when the graph was not pruned
  double prune_threshold = std::numeric_limits<double>::infinity();
  /// the groups of coincident input points, each sorted, with at least two members
  std::vector<std::vector<std::size_t>> duplicate_groups;

  /// the edges that were not pruned, sorted
  std::vector<Edge> real_edges() const { return select(false); }
  /// the pruned edges, sorted
  std::vector<Edge> virtual_edges() const { return select(true); }
  /// the real edges with the vertex count and duplicate groups, as an `Edge_list`
  Edge_list real_edge_list() const { return Edge_list{number_of_points, real_edges(), duplicate_groups}; }

private:
  std::vector<Edge> select(bool pruned) const
  {
    std::vector<Edge> out;
    for(std::size_t e = 0; e < edges.size(); ++e)
      if((is_virtual[e] != 0) == pruned) out.push_back(edges[e]);
    return out;
  }
};

/*!
\ingroup PkgProximityGraphsRef

The k nearest other sites of every input point: what `k_nearest_neighbors()` returns (and, with
the sites in the order chosen, `nearest_centroid_neighbors()`).

Row `i` (`neighbors_of(i)`) lists the k sites nearest to input point `i`, nearest first (for the
centroid neighbours: the k sites chosen, in the order chosen), each by its input index (the lowest
index of its group of coincident points). Equal distances are ordered by index, so the lists are
unique. Sites coincident with `i` are not its neighbours; coincident input points have equal rows.
*/
struct Nearest_neighbor_lists
{
  /// number of points of the input range (including duplicates)
  std::size_t number_of_points = 0;
  /// the number of neighbours per point
  std::size_t k = 0;
  /// row-major, `number_of_points * k` entries: `neighbors[i * k + j]` is the (j+1)-th nearest site of point `i`
  std::vector<std::size_t> neighbors;
  /// the groups of coincident input points, each sorted, with at least two members
  std::vector<std::vector<std::size_t>> duplicate_groups;

  /// pointer to the first of the k neighbours of input point `i`
  const std::size_t* neighbors_begin(std::size_t i) const { return neighbors.data() + i * k; }
  /// pointer past the last of the k neighbours of input point `i`
  const std::size_t* neighbors_end(std::size_t i) const { return neighbors.data() + (i + 1) * k; }
  /// the k neighbours of input point `i`, nearest first
  std::vector<std::size_t> neighbors_of(std::size_t i) const { return {neighbors_begin(i), neighbors_end(i)}; }
};

/*!
\ingroup PkgProximityGraphsRef
How the directed k-nearest-neighbour relation becomes an undirected graph.
*/
enum class Knn_graph_kind
{
  symmetric, ///< `pq` is an edge if either point is among the k nearest of the other
  mutual     ///< `pq` is an edge if both points are among the k nearest of the other
};

/*!
\ingroup PkgProximityGraphsRef
The spatial search structure of the sphere-of-influence, unit-disk and k-nearest-neighbour
constructions. The result does not depend on it; it exists to tune and to verify.
*/
enum class Spatial_index
{
  automatic, ///< a uniform grid in 2D and 3D unless the points are strongly clustered, else a kd-tree (default);
             ///< for the unit disk graph in 2D and 3D, a sparse grid of the occupied cells instead of the kd-tree
  grid,      ///< always the uniform grid (dimensions 2 and 3 only; falls back to the kd-tree otherwise)
  kd_tree    ///< always the kd-tree
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INFLUENCE_GRAPH_H
