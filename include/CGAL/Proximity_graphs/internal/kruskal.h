// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_KRUSKAL_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_KRUSKAL_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/internal/Dimension_tools.h>
#include <CGAL/Proximity_graphs/internal/Filtered_predicate_selector.h>
#include <CGAL/Proximity_graphs/internal/Union_find.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// Kruskal's algorithm over `candidates` (pairs of local ids that contain a minimum spanning tree),
// with edges ordered by exact length, ties broken by the pair of input indices: the order is
// total, so the tree is unique. Returns the tree edges as input-index pairs, unsorted.
//
// With doubles and a filtered kernel the lengths are first sorted as rounded doubles; runs of
// values that rounding could have reordered are then sorted again with the exact comparison.
// Squared lengths of D terms carry a relative error below (D+2)·2^-53; neighbours further apart
// than 1e-14 relatively are in the right order for sure.
template <class GT, int D>
std::vector<Edge> exact_kruskal(const GT& gt, const std::vector<typename Dimension_tools<GT, D>::Point>& points,
                                const std::vector<std::size_t>& input_index,
                                std::vector<std::pair<Local_id, Local_id>> candidates)
{
  typedef Dimension_tools<GT, D> Tools;
  typedef typename GT::FT FT;

  struct Item { double w; std::size_t i, j; Local_id a, b; };
  std::vector<Item> items;
  items.reserve(candidates.size());
  for(const auto& c : candidates) {
    std::size_t i = input_index[c.first], j = input_index[c.second];
    Local_id a = c.first, b = c.second;
    if(j < i) { std::swap(i, j); std::swap(a, b); }
    double w = 0;
    for(int k = 0; k < D; ++k) {
      const double d = CGAL::to_double(points[a].cartesian(k)) - CGAL::to_double(points[b].cartesian(k));
      w += d * d;
    }
    items.push_back({w, i, j, a, b});
  }
  candidates.clear();
  candidates.shrink_to_fit();

  auto exact_less = [&](const Item& x, const Item& y) {
    const Comparison_result c = Tools::compare_distance(gt, points[x.a], points[x.b], points[y.a], points[y.b]);
    if(c != EQUAL) return c == SMALLER;
    return std::make_pair(x.i, x.j) < std::make_pair(y.i, y.j);
  };

  constexpr bool rounded_first = std::is_same<FT, double>::value && Is_filtered_kernel<GT>::value;
  if constexpr(rounded_first) {
    std::sort(items.begin(), items.end(), [](const Item& x, const Item& y) {
      if(x.w != y.w) return x.w < y.w;
      return std::make_pair(x.i, x.j) < std::make_pair(y.i, y.j);
    });
    auto surely_ordered = [](double a, double b) { // a <= b as doubles
      return std::isfinite(b) && b > 1e-290 && a * (1 + 1e-14) < b * (1 - 1e-14);
    };
    for(std::size_t k = 0; k < items.size();) {
      std::size_t end = k + 1;
      while(end < items.size() && !surely_ordered(items[end - 1].w, items[end].w)) ++end;
      if(end - k > 1) std::sort(items.begin() + k, items.begin() + end, exact_less);
      k = end;
    }
  } else {
    std::sort(items.begin(), items.end(), exact_less);
  }

  Union_find components(points.size());
  std::vector<Edge> tree;
  for(const Item& it : items)
    if(components.unite(it.a, it.b)) tree.emplace_back(it.i, it.j);
  return tree;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_KRUSKAL_H
