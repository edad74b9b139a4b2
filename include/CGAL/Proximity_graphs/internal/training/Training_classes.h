// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_TRAINING_TRAINING_CLASSES_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_TRAINING_TRAINING_CLASSES_H

#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/internal/training/Class_votes.h>

#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The labels of a training set as class indices, checked against the points.
struct Training_classes
{
  std::size_t number_of_classes = 0;
  std::vector<std::size_t> class_of;
};

template <class LabelRange>
Training_classes training_classes(const LabelRange& labels, std::size_t number_of_points)
{
  typedef std::decay_t<decltype(*labels.begin())> Label;
  const std::vector<Label> l(labels.begin(), labels.end());
  if(l.size() != number_of_points)
    throw Invalid_input("the training set has " + std::to_string(number_of_points) + " points but " +
                        std::to_string(l.size()) + " labels");
  const std::vector<Label> classes = sorted_classes(l);
  if(classes.size() < 2) throw Invalid_input("the training set must have at least two classes");
  return {classes.size(), class_indices(l, classes)};
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_TRAINING_TRAINING_CLASSES_H
