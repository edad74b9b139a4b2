// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_EXACT_KRUSKAL_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_EXACT_KRUSKAL_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Union_find.h>

#include <CGAL/enum.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// A candidate edge of the minimum spanning tree: its approximate squared length `w`, its input
// indices i < j, and its ends a, b as numbered by the engine that proposes it.
template <class Id>
struct Kruskal_item
{
  double w;
  std::size_t i, j;
  Id a, b;
};

// The edges of `items`, in their order, that join two components: Kruskal's last step.
template <class Id>
std::vector<Edge> spanning_forest(const std::vector<Kruskal_item<Id>>& items, std::size_t number_of_sites)
{
  Union_find components(number_of_sites);
  std::vector<Edge> tree;
  for(const Kruskal_item<Id>& it : items)
    if(components.unite(it.a, it.b)) tree.emplace_back(it.i, it.j);
  return tree;
}

// Kruskal's algorithm over `items` (candidates that contain a minimum spanning tree of the
// `number_of_sites` sites), with edges ordered by exact length, ties broken by the pair of input
// indices: the order is total, so the tree is unique (manual, section "Euclidean Minimum Spanning
// Tree"). The items are first sorted by their rounded lengths; runs of neighbours that
// `may_be_reordered(w1, w2)` says rounding could have swapped are then sorted again with
// `exact_compare(x, y)` (a `Comparison_result` of the exact lengths). Without `rounded_first` (an
// exact number type, whose rounded lengths may even be undefined) the whole order is exact and `w`
// is not read. Returns the tree edges as input-index pairs in the order found.
template <class Id, class MayBeReordered, class ExactCompare>
std::vector<Edge> exact_kruskal(std::vector<Kruskal_item<Id>> items, std::size_t number_of_sites,
                                const MayBeReordered& may_be_reordered, const ExactCompare& exact_compare,
                                bool rounded_first = true)
{
  typedef Kruskal_item<Id> Item;
  const auto exact_less = [&](const Item& x, const Item& y) {
    const Comparison_result c = exact_compare(x, y);
    return c != EQUAL ? c == SMALLER : std::make_pair(x.i, x.j) < std::make_pair(y.i, y.j);
  };
  if(!rounded_first) {
    std::sort(items.begin(), items.end(), exact_less);
    return spanning_forest(items, number_of_sites);
  }
  std::sort(items.begin(), items.end(), [](const Item& x, const Item& y) {
    return x.w != y.w ? x.w < y.w : std::make_pair(x.i, x.j) < std::make_pair(y.i, y.j);
  });
  for(std::size_t k = 0; k < items.size();) {
    std::size_t end = k + 1;
    while(end < items.size() && may_be_reordered(items[end - 1].w, items[end].w)) ++end;
    if(end - k > 1) std::sort(items.begin() + std::ptrdiff_t(k), items.begin() + std::ptrdiff_t(end), exact_less);
    k = end;
  }
  return spanning_forest(items, number_of_sites);
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_EXACT_KRUSKAL_H
