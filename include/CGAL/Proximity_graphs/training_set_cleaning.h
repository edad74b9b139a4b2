// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_TRAINING_SET_CLEANING_H
#define CGAL_PROXIMITY_GRAPHS_TRAINING_SET_CLEANING_H

#include <CGAL/Proximity_graphs/Training_set_selection.h>
#include <CGAL/Proximity_graphs/internal/training/Training_classes.h>
#include <CGAL/Proximity_graphs/training_neighborhoods.h>
#include <CGAL/Proximity_graphs/parameters.h>

#include <CGAL/tags.h>

#include <algorithm>
#include <cstddef>
#include <iterator>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

namespace internal {

// One cleaning round over the samples `alive` (positions in the training range) with their
// neighbourhoods (positions in `alive`): the survivors, and the verdicts on the others.
inline std::vector<std::size_t> cleaning_round(const std::vector<std::size_t>& alive,
                                               const std::vector<std::vector<std::size_t>>& neighbors,
                                               const Training_classes& classes, const CGAL::Exact_rational& fraction,
                                               std::size_t round, std::vector<Removed_sample>& removed)
{
  std::vector<std::size_t> local_class(alive.size());
  for(std::size_t s = 0; s < alive.size(); ++s) local_class[s] = classes.class_of[alive[s]];
  Class_votes votes(classes.number_of_classes);
  std::vector<std::size_t> next;
  for(std::size_t s = 0; s < alive.size(); ++s) {
    const Class_votes::Tally t = votes.tally(neighbors[s], local_class);
    const bool own_wins = std::binary_search(t.winners.begin(), t.winners.end(), local_class[s]);
    const std::size_t m = neighbors[s].size();
    if(m == 0 || own_wins || CGAL::Exact_rational(t.votes) < fraction * CGAL::Exact_rational(m)) {
      next.push_back(alive[s]);
      continue;
    }
    Removed_sample r;
    r.index = alive[s];
    r.reason = Removal_reason::outvoted_by_neighbors;
    r.round = round;
    r.neighbors = m;
    r.winning_class = t.winners.front();
    r.winning_votes = t.votes;
    removed.push_back(r);
  }
  return next;
}

inline void check_fraction(const CGAL::Exact_rational& fraction)
{
  if(fraction < 0 || fraction > 1) throw Invalid_input("the fraction must be between 0 and 1");
}

inline Training_set_selection selection_of(std::vector<std::size_t> kept, std::vector<Removed_sample> removed,
                                           std::size_t rounds)
{
  Training_set_selection result;
  result.kept = std::move(kept);
  std::sort(removed.begin(), removed.end(),
            [](const Removed_sample& a, const Removed_sample& b) { return a.index < b.index; });
  result.removed = std::move(removed);
  result.rounds = rounds;
  return result;
}

} // namespace internal

/*!
\ingroup PkgProximityGraphsRef

cleans a labelled training set of samples that are probably mislabelled or lie among another class:
a sample is marked when the class with most members among its graph neighbours is not its own, and
that class holds at least `options.fraction` of the neighbours; all marked samples are then removed.
A tie for the most members that includes the sample's own class does not mark it; a sample without
neighbours is not marked. With `options.max_rounds` other than 1 the step is repeated on the samples
left (the graph is rebuilt each round) until a round marks nothing, or for that many rounds (0: no
limit), or until fewer samples are left than the graph needs.

\tparam ConcurrencyTag passed to the graph construction
\tparam PointRange a range of points (through `point_map`) of any dimension (see `edit_training_set()`)
\tparam LabelRange a range of labels, one per point, with `operator<` and `operator==`
\param points the training samples
\param labels their labels, one per sample
\param options the graph, the fraction and the rounds
\param np the named parameters of the graph functions (`point_map`, `geom_traits`)
\throws Invalid_input on bad points, a label count that differs from the point count, fewer than two
        classes, a fraction outside [0, 1], or a first round whose graph cannot be built
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class LabelRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Training_set_selection clean_training_set(const PointRange& points, const LabelRange& labels,
                                          const Cleaning_options& options = Cleaning_options(),
                                          const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef std::decay_t<decltype(*points.begin())> Value;
  const std::size_t n = std::size_t(std::distance(points.begin(), points.end()));
  const internal::Training_classes classes = internal::training_classes(labels, n);
  internal::check_fraction(options.fraction);
  const std::vector<Value> all(points.begin(), points.end());
  std::vector<std::size_t> alive(n); // positions in `points` of the samples left
  for(std::size_t i = 0; i < n; ++i) alive[i] = i;
  std::vector<Removed_sample> removed;
  std::size_t rounds = 0;
  for(std::size_t round = 1; options.max_rounds == 0 || round <= options.max_rounds; ++round) {
    std::vector<Value> subset;
    subset.reserve(alive.size());
    for(std::size_t i : alive) subset.push_back(all[i]);
    std::vector<std::vector<std::size_t>> neighbors;
    try {
      neighbors = internal::training_neighbors<ConcurrencyTag>(subset, options.graph, np);
    } catch(const Invalid_input&) {
      if(round == 1) throw;
      break; // too few samples left for this graph
    }
    std::vector<std::size_t> next = internal::cleaning_round(alive, neighbors, classes, options.fraction, round, removed);
    rounds = round;
    const bool changed = next.size() != alive.size();
    alive.swap(next);
    if(!changed || alive.size() < 2) break;
  }
  return internal::selection_of(std::move(alive), std::move(removed), rounds);
}

/*!
\ingroup PkgProximityGraphsRef
one round of cleaning (see `clean_training_set()` above) on neighbourhoods already known (see
`make_training_neighborhoods()`); a sample is marked when another class wins among its neighbours
and holds at least `fraction` of them.
\throws Invalid_input if the label count differs from `neighborhoods.size()`, there are fewer than two
        classes, or `fraction` is outside [0, 1]
*/
template <class LabelRange>
Training_set_selection clean_training_set(const Training_neighborhoods& neighborhoods, const LabelRange& labels,
                                          const CGAL::Exact_rational& fraction = 0)
{
  const std::size_t n = neighborhoods.size();
  const internal::Training_classes classes = internal::training_classes(labels, n);
  internal::check_fraction(fraction);
  std::vector<std::size_t> alive(n);
  for(std::size_t i = 0; i < n; ++i) alive[i] = i;
  std::vector<Removed_sample> removed;
  std::vector<std::size_t> kept = internal::cleaning_round(alive, neighborhoods.neighbors, classes, fraction, 1, removed);
  return internal::selection_of(std::move(kept), std::move(removed), 1);
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_TRAINING_SET_CLEANING_H
