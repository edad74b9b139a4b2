// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_TRAINING_SET_CLEANING_H
#define CGAL_PROXIMITY_GRAPHS_TRAINING_SET_CLEANING_H

#include <CGAL/Proximity_graphs/Training_set_selection.h>
#include <CGAL/Proximity_graphs/internal/Training_graph.h>
#include <CGAL/Proximity_graphs/parameters.h>

#include <CGAL/tags.h>

#include <cstddef>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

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
  if(options.fraction < 0 || options.fraction > 1) throw Invalid_input("the fraction must be between 0 and 1");
  const std::vector<Value> all(points.begin(), points.end());
  std::vector<std::size_t> alive(n); // positions in `points` of the samples left
  for(std::size_t i = 0; i < n; ++i) alive[i] = i;
  std::vector<char> removed(n, 0);
  std::vector<Removed_sample> verdict(n);
  internal::Class_votes votes(classes.number_of_classes);
  Training_set_selection result;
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
    std::vector<std::size_t> local_class(alive.size());
    for(std::size_t s = 0; s < alive.size(); ++s) local_class[s] = classes.class_of[alive[s]];
    std::vector<std::size_t> next;
    for(std::size_t s = 0; s < alive.size(); ++s) {
      const internal::Class_votes::Tally t = votes.tally(neighbors[s], local_class);
      const bool own_wins = std::binary_search(t.winners.begin(), t.winners.end(), local_class[s]);
      const std::size_t m = neighbors[s].size();
      if(m == 0 || own_wins || CGAL::Exact_rational(t.votes) < options.fraction * CGAL::Exact_rational(m)) {
        next.push_back(alive[s]);
        continue;
      }
      Removed_sample& r = verdict[alive[s]];
      r.index = alive[s];
      r.reason = Removal_reason::outvoted_by_neighbors;
      r.round = round;
      r.neighbors = m;
      r.winning_class = t.winners.front();
      r.winning_votes = t.votes;
      removed[alive[s]] = 1;
    }
    result.rounds = round;
    const bool changed = next.size() != alive.size();
    alive.swap(next);
    if(!changed || alive.size() < 2) break;
  }
  result.kept = alive;
  for(std::size_t i = 0; i < n; ++i)
    if(removed[i]) result.removed.push_back(verdict[i]);
  return result;
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_TRAINING_SET_CLEANING_H
