// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_VERIFY_GRAPH_H
#define CGAL_PROXIMITY_GRAPHS_VERIFY_GRAPH_H

#include <CGAL/Proximity_graphs/Graph_verification.h>
#include <CGAL/Proximity_graphs/graph_kinds.h>
#include <CGAL/Proximity_graphs/make_graph.h>
#include <CGAL/Proximity_graphs/internal/verification/Graph_verifier.h>

#include <CGAL/Named_function_parameters.h>

#include <algorithm>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

compares `candidate`, an edge list of the graph of kind `kind` on `points` computed elsewhere, with
the true graph, and writes one `Edge_report` per difference to `out`, sorted by `(i, j)`, each with a
certificate that can be checked by hand (manual, section "Verifying Other Implementations"):

- an extra edge of the Gabriel graph, the RNG or a β-skeleton: the site of lowest index inside the
  open (closed policy: inside or on the closed) ball or lune;
- an extra edge of the Delaunay graph: at most d + 1 sites and exact weights whose lifted convex
  combination lies below the lifted segment (so that no sphere through its ends is empty); for
  `Graph_kind::delaunay_triangulation` the candidate is compared with the Delaunay graph, and an
  edge it leaves out is reported only if it is in every Delaunay triangulation;
- an extra edge of a radius graph: its length and the radii (or the radius) it exceeds; of a pruned
  r-SIG: that it is virtual;
- the neighbour lists (`Graph_kind::k_nearest_neighbors` and `Graph_kind::nearest_centroid_neighbors`
  without `Graph_arguments::symmetry`): `candidate` holds the directed pairs `(i, j)` of each list in
  its order, and each entry at the wrong place or not in the list is reported with its ranks;
- the spanning tree: ties allow several minimal trees, so the candidate must be a spanning tree
  whose sorted lengths are the true tree's; otherwise the edges that close cycles, the true tree's
  edges between its components, or an edge heavier than a true tree edge that could replace it.

Edges may come in any order and orientation; an edge given twice is reported as repeated, one
with a point that is a duplicate of a lower index as extra.

\tparam ConcurrencyTag passed to the construction of the true graph
\tparam EdgeRange a range of pairs of integers (input indices)
\tparam OutputIterator an output iterator of `Edge_report`
\param kind the graph
\param points the input points, as for the graph's own function
\param arguments the graph's parameters, as for `make_graph()`
\param candidate the edge list to check
\param out receives the differences
\param np the named parameters of the graph's own function, as for `make_graph()`
\returns the counts, and whether the candidate equals the true graph
\throws Invalid_input as the graph's own function, and when a candidate edge has an index out of range
        or joins a point to itself (the message names the edge by its position)
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class FT, class EdgeRange, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Verification_summary verify_graph(Graph_kind kind, const PointRange& points, const Graph_arguments<FT>& arguments,
                                  const EdgeRange& candidate, OutputIterator out,
                                  const NamedParameters& np = CGAL::parameters::default_values())
{
  Verification_summary summary;
  const std::vector<Edge_report> reports =
    internal::verify_graph<ConcurrencyTag>(kind, points, arguments, candidate, np, summary);
  std::copy(reports.begin(), reports.end(), out);
  return summary;
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_VERIFY_GRAPH_H
