// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_PROXIMITY_GRAPH_TRAITS_2_H
#define CGAL_PROXIMITY_GRAPHS_PROXIMITY_GRAPH_TRAITS_2_H

#include <CGAL/Proximity_graphs/function_objects.h>
#include <CGAL/Proximity_graphs/internal/arithmetic/Filtered_predicate_selector.h>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsTraits

The default model of `ProximityGraphTraits_2`: the kernel `K` itself, plus the β-lune predicate.

\tparam K a \cgal kernel, model of `DelaunayTriangulationTraits_2`. With a filtered kernel such as
`CGAL::Exact_predicates_inexact_constructions_kernel` every predicate is exact (a floating-point
filter, then exact arithmetic when the filter fails); with an exact kernel it is exact too; with
`CGAL::Simple_cartesian<double>` the predicates are plain floating point and the graphs are only
as good as rounding allows.

\cgalModels `ProximityGraphTraits_2`
*/
template <class K>
class Proximity_graph_traits_2 : public K
{
public:
  /// the kernel this model extends
  typedef K Kernel;

  /// model of `ProximityGraphTraits_2::Side_of_beta_lune_2`, filtered when `K` is
  typedef typename internal::Filtered_predicate_selector<K, Functors::Side_of_beta_lune_2>::type
    Side_of_beta_lune_2;

  Proximity_graph_traits_2() = default;
  /// copies the kernel object `k`
  explicit Proximity_graph_traits_2(const K& k) : K(k) {}

  /// returns the β-lune predicate
  Side_of_beta_lune_2 side_of_beta_lune_2_object() const { return Side_of_beta_lune_2(); }
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_PROXIMITY_GRAPH_TRAITS_2_H
