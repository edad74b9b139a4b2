// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_TRAINING_SET_SELECTION_H
#define CGAL_PROXIMITY_GRAPHS_TRAINING_SET_SELECTION_H

#include <CGAL/Proximity_graphs/Neighborhood.h>
#include <CGAL/Proximity_graphs/graph_kinds.h>

#include <CGAL/Exact_rational.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef
The proximity graph that defines the neighbours of a training sample for editing and cleaning: a
`Graph_kind` whose `Graph_kind_info::cleaning` is set (`delaunay`, `gabriel`,
`relative_neighborhood`, `sphere_of_influence`, `k_nearest_neighbors`, `nearest_centroid_neighbors`).
With `Graph_kind::delaunay` editing keeps the 1-NN decision unchanged; the k-NN and centroid
neighbours are directed. The other kinds compile but are refused with `Invalid_input`.
*/
typedef Graph_kind Training_graph;

/*!
\ingroup PkgProximityGraphsRef
Which graph, and its parameters, editing and cleaning use.

Coincident samples form one site of the graph. The neighbours of a sample are the other samples at
the same place and every sample at a site adjacent to its site.
*/
struct Training_graph_options
{
  /// the graph
  Training_graph graph = Training_graph::gabriel;
  /// the neighbourhood policy of the Gabriel graph and the relative neighbourhood graph; an explicit
  /// `neighborhood` named parameter takes precedence
  Neighborhood neighborhood = Neighborhood::open;
  /// r of the r-sphere-of-influence graph, at least 1
  std::size_t r = 1;
  /// k of the nearest-neighbour and nearest-centroid-neighbour graphs, at least 1
  std::size_t k = 3;
};

/*!
\ingroup PkgProximityGraphsRef
The neighbours of every sample of a training set in one graph (see `make_training_neighborhoods()`),
so that several editing and cleaning rules, or several labellings of the same points, can share
one graph construction.
*/
struct Training_neighborhoods
{
  /// `neighbors[i]`: the neighbours of sample `i`, ascending
  std::vector<std::vector<std::size_t>> neighbors;
  /// the number of samples
  std::size_t size() const { return neighbors.size(); }
};

/*!
\ingroup PkgProximityGraphsRef
Why a training sample was removed.
*/
enum class Removal_reason
{
  neighbors_share_class,   ///< editing: every neighbour has the sample's class
  outvoted_by_neighbors,   ///< cleaning: the class winning among its neighbours is another one
  misclassified_by_nearest ///< Wilson's editing: the k-NN rule over the other samples gives another class
};

/*!
\ingroup PkgProximityGraphsRef
A removed training sample and the evidence against it. Classes are indices into the sorted
distinct labels (`Nearest_neighbor_classifier::classes()`).
*/
struct Removed_sample
{
  /// position of the sample in the training range
  std::size_t index = 0;
  /// the rule that removed it
  Removal_reason reason = Removal_reason::neighbors_share_class;
  /// the round that removed it, from 1 (always 1 except for repeated cleaning)
  std::size_t round = 1;
  /// number of neighbours it had in that round (k for Wilson's editing)
  std::size_t neighbors = 0;
  /// the class that won among them (the sample's own class for editing); the lowest one on a tie
  std::size_t winning_class = 0;
  /// how many neighbours are of the winning class
  std::size_t winning_votes = 0;
};

/*!
\ingroup PkgProximityGraphsRef
The result of editing or cleaning a training set: which samples stay and which go, and why.
*/
struct Training_set_selection
{
  /// positions of the kept samples in the training range, ascending
  std::vector<std::size_t> kept;
  /// the removed samples, by ascending position
  std::vector<Removed_sample> removed;
  /// number of rounds that ran (the last one may have removed nothing)
  std::size_t rounds = 0;
};

/*!
\ingroup PkgProximityGraphsRef
Options of `clean_training_set()`.
*/
struct Cleaning_options
{
  /// the graph that defines the neighbours
  Training_graph_options graph;
  /// a sample is marked only if its winning class holds at least this share of its neighbours (0 to 1; exact)
  CGAL::Exact_rational fraction = 0;
  /// the most rounds to run; each round rebuilds the graph on the samples left. 0: until a round removes nothing
  std::size_t max_rounds = 1;
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_TRAINING_SET_SELECTION_H
