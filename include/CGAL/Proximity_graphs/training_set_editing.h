// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_TRAINING_SET_EDITING_H
#define CGAL_PROXIMITY_GRAPHS_TRAINING_SET_EDITING_H

#include <CGAL/Proximity_graphs/Training_set_selection.h>
#include <CGAL/Proximity_graphs/internal/training/Training_classes.h>
#include <CGAL/Proximity_graphs/training_neighborhoods.h>
#include <CGAL/Proximity_graphs/nearest_neighbor_classifier.h>
#include <CGAL/Proximity_graphs/parameters.h>

#include <CGAL/tags.h>

#include <cstddef>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

edits (condenses) a labelled training set with a proximity graph: a sample is removed when every
one of its neighbours has its class, all removals being decided on the graph of the whole set.

With `Training_graph::delaunay` the 1-NN decision (of `Nearest_neighbor_classifier`) is the same
for the edited set as for the whole set at every point of space: the decision boundary runs between
Voronoi cells of different classes, and the samples that own those cells are Delaunay neighbours
of different classes, which are kept. The Gabriel graph and the relative neighbourhood graph have
fewer edges, so they remove more samples and move the boundary a little (RNG more than Gabriel).
The other rule sometimes quoted, keep a sample iff it has a neighbour of another class, is the
same rule.

\tparam ConcurrencyTag passed to the graph construction
\tparam PointRange a range of points (through `point_map`) of any dimension; `Training_graph::delaunay`
        needs `Point_2` or `Point_3` (or a `Point_d` of at most 6 dimensions)
\tparam LabelRange a range of labels, one per point, with `operator<` and `operator==`
\param points the training samples
\param labels their labels, one per sample
\param graph the graph and its parameters
\param np the named parameters of the graph functions (`point_map`, `geom_traits`)
\throws Invalid_input on bad points (see the graph functions), a label count that differs from the
        point count, fewer than two classes, or a graph that cannot be built for the input (for example
        fewer than `r + 1` sites for the r-SIG)
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class LabelRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Training_set_selection edit_training_set(const PointRange& points, const LabelRange& labels,
                                         const Training_graph_options& graph = Training_graph_options(),
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  const std::size_t n = std::size_t(std::distance(points.begin(), points.end()));
  internal::training_classes(labels, n); // bad labels before the graph is built
  return edit_training_set(make_training_neighborhoods<ConcurrencyTag>(points, graph, np), labels);
}

/*!
\ingroup PkgProximityGraphsRef
edits a training set whose graph neighbourhoods are already known (see `make_training_neighborhoods()`);
otherwise as `edit_training_set()` above.
\throws Invalid_input if the label count differs from `neighborhoods.size()` or there are fewer than two classes
*/
template <class LabelRange>
Training_set_selection edit_training_set(const Training_neighborhoods& neighborhoods, const LabelRange& labels)
{
  const std::size_t n = neighborhoods.size();
  const internal::Training_classes classes = internal::training_classes(labels, n);
  Training_set_selection result;
  result.rounds = 1;
  for(std::size_t i = 0; i < n; ++i) {
    const std::vector<std::size_t>& neighbors = neighborhoods.neighbors[i];
    const std::size_t c = classes.class_of[i];
    bool mixed = false;
    for(std::size_t j : neighbors) mixed = mixed || classes.class_of[j] != c;
    if(mixed) result.kept.push_back(i);
    else {
      Removed_sample r;
      r.index = i;
      r.reason = Removal_reason::neighbors_share_class;
      r.neighbors = r.winning_votes = neighbors.size();
      r.winning_class = c;
      result.removed.push_back(r);
    }
  }
  return result;
}

/*!
\ingroup PkgProximityGraphsRef

Wilson's editing: removes each sample that the k-NN rule of `Nearest_neighbor_classifier`, applied to
the other samples, puts in another class (coincident samples count as neighbours at distance 0).
All removals are decided on the whole set. \f$ O(n^2 d) \f$ time (one scan per sample).

\tparam ConcurrencyTag `CGAL::Parallel_tag` shares the samples among the cores, with the same result
\tparam PointRange a range of `Point_2`, `Point_3` or `Point_d`
\tparam LabelRange a range of labels, one per point
\throws Invalid_input on bad points, a label count that differs from the point count, fewer than two
        classes, `k` = 0, or `k` not less than the number of samples
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class LabelRange>
Training_set_selection wilson_editing(const PointRange& points, const LabelRange& labels, std::size_t k = 3)
{
  typedef std::decay_t<decltype(*points.begin())> Point;
  typedef std::decay_t<decltype(*labels.begin())> Label;
  const Nearest_neighbor_classifier<Point, Label> classifier(points, labels);
  if(classifier.classes().size() < 2) throw Invalid_input("the training set must have at least two classes");
  const std::size_t n = classifier.size();
  std::vector<Removed_sample> verdict(n);
  std::vector<char> removed(n, 0);
  if(k == 0 || k >= n) throw Invalid_input("k must be at least 1 and less than the number of samples");
  std::vector<std::size_t> class_of(n);
  for(std::size_t i = 0; i < n; ++i) class_of[i] = classifier.class_of(i);
  internal::for_each_chunk<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
    internal::Class_votes votes(classifier.classes().size());
    for(std::size_t i = begin; i < end; ++i) {
      const std::vector<std::size_t> nearest = classifier.nearest_other_samples(i, k);
      const std::size_t winner = votes.winner_in_order(nearest, class_of);
      if(winner == class_of[i]) continue;
      removed[i] = 1;
      Removed_sample& r = verdict[i];
      r.index = i;
      r.reason = Removal_reason::misclassified_by_nearest;
      r.neighbors = k;
      r.winning_class = winner;
      for(std::size_t j : nearest) r.winning_votes += class_of[j] == winner ? 1 : 0;
    }
  });
  Training_set_selection result;
  result.rounds = 1;
  for(std::size_t i = 0; i < n; ++i)
    if(removed[i]) result.removed.push_back(verdict[i]);
    else result.kept.push_back(i);
  return result;
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_TRAINING_SET_EDITING_H
