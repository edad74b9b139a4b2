// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Editing, cleaning and classifying training sets of double points (Epick), as the command-line
// program's edit, clean and classify do.

#include "library_calls.h"

#include <CGAL/Proximity_graphs/nearest_neighbor_classifier.h>
#include <CGAL/Proximity_graphs/training_set_cleaning.h>
#include <CGAL/Proximity_graphs/training_set_editing.h>

namespace pg_python {
namespace {

template <class Tag, class PointRange>
PG::Training_set_selection select(const PointRange& points, const std::vector<std::int64_t>& labels,
                                  const Training_request& q)
{
  switch(q.rule) {
  case Training_request::Rule::wilson: return PG::wilson_editing<Tag>(points, labels, q.wilson_k);
  case Training_request::Rule::edit: return PG::edit_training_set<Tag>(points, labels, q.graph);
  case Training_request::Rule::clean: break;
  }
  PG::Cleaning_options c;
  c.graph = q.graph;
  c.fraction = exact_number<CGAL::Exact_rational>(q.fraction, PG::Invalid_input::npos);
  c.max_rounds = q.max_rounds;
  return PG::clean_training_set<Tag>(points, labels, c);
}

} // namespace

PG::Training_set_selection select_training_set(const Points& p, const std::vector<std::int64_t>& labels,
                                               const Training_request& q)
{
  return with_points<Inexact_kernel>(p, [&](const auto& points) {
    if(q.parallel) return select<CGAL::Parallel_if_available_tag>(points, labels, q);
    return select<CGAL::Sequential_tag>(points, labels, q);
  });
}

namespace {

template <int Dim>
std::vector<std::int64_t> classify_in(const Points& train, const std::vector<std::int64_t>& labels,
                                      const Points& queries, std::size_t k, bool parallel)
{
  typedef typename Point_type<Inexact_kernel, Dim>::type Point;
  const PG::Nearest_neighbor_classifier<Point, std::int64_t> classifier(make_points<Inexact_kernel, Dim>(train), labels);
  const std::vector<Point> asked = make_points<Inexact_kernel, Dim>(queries);
  if(parallel) return classifier.template classify_all<CGAL::Parallel_if_available_tag>(asked, k);
  return classifier.template classify_all<CGAL::Sequential_tag>(asked, k);
}

} // namespace

std::vector<std::int64_t> classify(const Points& train, const std::vector<std::int64_t>& labels, const Points& queries,
                                   std::size_t k, bool parallel)
{
  if(train.d == 2) return classify_in<2>(train, labels, queries, k, parallel);
  if(train.d == 3) return classify_in<3>(train, labels, queries, k, parallel);
  return classify_in<0>(train, labels, queries, k, parallel);
}

} // namespace pg_python
