// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_GRAPH_VERIFICATION_H
#define CGAL_PROXIMITY_GRAPHS_GRAPH_VERIFICATION_H

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef
How a candidate edge list differs from the true graph, for one edge (`verify_graph()`).
*/
enum class Edge_verdict
{
  missing,   ///< in the true graph, not in the candidate
  extra,     ///< in the candidate, not in the true graph
  repeated,  ///< listed more than once by the candidate (reported once, after its first occurrence)
  misranked  ///< neighbour lists: in the candidate's list at another position than in the true list
};

/*!
\ingroup PkgProximityGraphsRef
Why an edge is missing or extra: the certificate that `Edge_report` carries (manual, section
"Verifying Other Implementations").
*/
enum class Edge_reason
{
  in_graph,          ///< missing: the edge is in the true graph (lune graphs: no site lies in its neighbourhood)
  site_inside,       ///< Gabriel, β, RNG: `witnesses[0]` lies strictly inside the ball or lune
  site_on_boundary,  ///< the same with the closed policy: `witnesses[0]` lies on its boundary (and no site inside)
  not_delaunay,      ///< Delaunay: the convex combination `weights` of the lifted `witnesses` lies below the
                     ///< lifted segment at the point `segment_parameter` of the segment from `i` to `j`
  beyond_radii,      ///< (ellipsoidal) r-SIG: `length` exceeds (strict: is not below) `radius_i + radius_j`
  beyond_radius,     ///< unit disk graph: `length` exceeds (strict: is not below) `radius_i`, the radius R
  virtual_edge,      ///< pruned r-SIG: the edge is a virtual edge (`length` at least `radius_i`, the threshold)
  not_nearest,       ///< neighbour lists: `j` is not among the k sites of `i` (its rank is `true_rank`; `witnesses`
                     ///< are the sites of the true list ranked before it)
  duplicate_point,   ///< `i` or `j` is a point coincident with the lower index `witnesses[0]`, which stands for it
  in_no_minimum_tree, ///< spanning tree: `i j` is longer than every edge of the true tree's path between its ends,
                      ///< the longest of which is `witnesses` (its length in `radius_i`)
  heavier_edge,      ///< spanning tree: the candidate is a spanning tree but not minimal; `witnesses` is the lighter
                     ///< edge of the true tree whose cycle in the candidate contains `i j` (its length in `radius_i`)
  closes_cycle       ///< spanning tree: `i j` closes a cycle of the candidate's earlier edges (in the order given)
};

/*!
\ingroup PkgProximityGraphsRef
One difference between a candidate edge list and the true graph, with its certificate. Indices
are input indices; for undirected graphs `i < j`.
*/
struct Edge_report
{
  /// missing, extra, repeated or misranked
  Edge_verdict verdict = Edge_verdict::missing;
  /// the certificate's kind
  Edge_reason reason = Edge_reason::in_graph;
  /// the edge's first point (for neighbour lists: the point whose list it is)
  std::size_t i = 0;
  /// the edge's second point (for neighbour lists: the entry of the list of `i`)
  std::size_t j = 0;
  /// the sites of the certificate (see `Edge_reason`)
  std::vector<std::size_t> witnesses;
  /// `not_delaunay`: the exact weights of `witnesses`, as fractions `"p/q"` (or integers), summing to 1
  std::vector<std::string> weights;
  /// `not_delaunay`: the parameter t of the point (1 - t) i + t j of the segment, a fraction `"p/q"` in (0, 1)
  std::string segment_parameter;
  /// `site_inside`, `site_on_boundary`: the exact values of the test, fractions `"p/q"`: for the Gabriel
  /// graph (v - i).(v - j), negative inside the ball and zero on it; for a lune (β > 1, the RNG with β = 2)
  /// β (v - i).(j - i) - |v - i|^2 and β (v - j).(i - j) - |v - j|^2, both positive inside, both at least 0
  /// and one 0 on the boundary (v = `witnesses[0]`)
  std::vector<std::string> values;
  /// the length of the edge (a double next to the exact value; NaN where it is not reported)
  double length = std::numeric_limits<double>::quiet_NaN();
  /// what the length is compared with: the radius of `i` (r-SIG, ellipsoidal r-SIG), the radius R
  /// (unit disk graph), the prune threshold (`virtual_edge`) or the length of the witness edge
  /// (spanning tree); NaN where none applies
  double radius_i = std::numeric_limits<double>::quiet_NaN();
  /// the radius of `j` (r-SIG, ellipsoidal r-SIG); NaN where none applies
  double radius_j = std::numeric_limits<double>::quiet_NaN();
  /// neighbour lists: the position (1-based) of `j` in the candidate's list of `i` (0: not in it)
  std::size_t rank = 0;
  /// neighbour lists: the position of `j` in the true list of `i` (misranked, missing), or for an extra
  /// entry of the k-nearest-neighbour lists its rank in the order of all sites by distance from `i`
  /// (0: not computed)
  std::size_t true_rank = 0;
  /// undirected k-nearest-neighbour graphs: the rank of `i` in the order of all sites by distance from `j`
  /// (`true_rank` is that of `j` from `i`)
  std::size_t reverse_rank = 0;
};

/*!
\ingroup PkgProximityGraphsRef
What `verify_graph()` found, in numbers.
*/
struct Verification_summary
{
  /// the edges of the candidate as given (repetitions included)
  std::size_t candidate_edges = 0;
  /// the edges of the true graph (for the Delaunay triangulation: of the Delaunay graph)
  std::size_t true_edges = 0;
  /// the reports of verdict `Edge_verdict::missing`
  std::size_t missing = 0;
  /// the reports of verdict `Edge_verdict::extra`
  std::size_t extra = 0;
  /// the reports of verdict `Edge_verdict::repeated`
  std::size_t repeated = 0;
  /// the reports of verdict `Edge_verdict::misranked`
  std::size_t misranked = 0;
  /// whether the candidate is the true graph; for the Delaunay triangulation: no edge outside the
  /// Delaunay graph and none missing of those in every Delaunay triangulation; for the spanning tree:
  /// a spanning tree of minimum length
  bool equal = true;
  /// the spanning tree: the number of connected components of the candidate on the sites (1 when it spans)
  std::size_t components = 0;
};

/*!
\ingroup PkgProximityGraphsRef
the name of `verdict` as the command-line program and the Python module write it: `"missing"`,
`"extra"`, `"repeated"` or `"misranked"`.
*/
inline const char* edge_verdict_name(Edge_verdict verdict)
{
  switch(verdict) {
  case Edge_verdict::missing: return "missing";
  case Edge_verdict::extra: return "extra";
  case Edge_verdict::repeated: return "repeated";
  case Edge_verdict::misranked: return "misranked";
  }
  return "";
}

/*!
\ingroup PkgProximityGraphsRef
the name of `reason` as the command-line program and the Python module write it: the enumerator's
name, e.g. `"site_inside"`.
*/
inline const char* edge_reason_name(Edge_reason reason)
{
  switch(reason) {
  case Edge_reason::in_graph: return "in_graph";
  case Edge_reason::site_inside: return "site_inside";
  case Edge_reason::site_on_boundary: return "site_on_boundary";
  case Edge_reason::not_delaunay: return "not_delaunay";
  case Edge_reason::beyond_radii: return "beyond_radii";
  case Edge_reason::beyond_radius: return "beyond_radius";
  case Edge_reason::virtual_edge: return "virtual_edge";
  case Edge_reason::not_nearest: return "not_nearest";
  case Edge_reason::duplicate_point: return "duplicate_point";
  case Edge_reason::in_no_minimum_tree: return "in_no_minimum_tree";
  case Edge_reason::heavier_edge: return "heavier_edge";
  case Edge_reason::closes_cycle: return "closes_cycle";
  }
  return "";
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_GRAPH_VERIFICATION_H
