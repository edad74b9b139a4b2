// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_TRAINING_CLASS_VOTES_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_TRAINING_CLASS_VOTES_H

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The distinct labels, sorted ascending.
template <class Label>
std::vector<Label> sorted_classes(const std::vector<Label>& labels)
{
  std::vector<Label> classes(labels);
  std::sort(classes.begin(), classes.end());
  classes.erase(std::unique(classes.begin(), classes.end()), classes.end());
  return classes;
}

// The index in `classes` (sorted) of each label.
template <class Label>
std::vector<std::size_t> class_indices(const std::vector<Label>& labels, const std::vector<Label>& classes)
{
  std::vector<std::size_t> index(labels.size());
  for(std::size_t i = 0; i < labels.size(); ++i)
    index[i] = std::size_t(std::lower_bound(classes.begin(), classes.end(), labels[i]) - classes.begin());
  return index;
}

// Counts of class votes, reused from one sample to the next (only the touched counts are reset).
class Class_votes
{
public:
  explicit Class_votes(std::size_t classes) : count_(classes, 0) {}

  // The class with most members among `samples`, ordered nearest first; a tie goes to the tied
  // class whose member comes first (the k-NN rule of Nearest_neighbor_classifier).
  std::size_t winner_in_order(const std::vector<std::size_t>& samples, const std::vector<std::size_t>& class_of)
  {
    std::size_t best = 0;
    for(std::size_t s : samples) best = (std::max)(best, ++count_[class_of[s]]);
    std::size_t winner = 0;
    for(std::size_t s : samples)
      if(count_[class_of[s]] == best) {
        winner = class_of[s];
        break;
      }
    for(std::size_t s : samples) count_[class_of[s]] = 0;
    return winner;
  }

  // The largest count among `samples` and the classes that reach it, ascending.
  struct Tally
  {
    std::size_t votes = 0;            // members of each winning class
    std::vector<std::size_t> winners; // the classes with that many members, ascending
  };
  Tally tally(const std::vector<std::size_t>& samples, const std::vector<std::size_t>& class_of)
  {
    Tally t;
    for(std::size_t s : samples) t.votes = (std::max)(t.votes, ++count_[class_of[s]]);
    for(std::size_t s : samples)
      if(count_[class_of[s]] == t.votes) {
        t.winners.push_back(class_of[s]);
        count_[class_of[s]] = 0; // each winning class once
      }
    for(std::size_t s : samples) count_[class_of[s]] = 0;
    std::sort(t.winners.begin(), t.winners.end());
    return t;
  }

private:
  std::vector<std::size_t> count_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_TRAINING_CLASS_VOTES_H
