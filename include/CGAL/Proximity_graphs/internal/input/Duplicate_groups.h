// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_INPUT_DUPLICATE_GROUPS_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_INPUT_DUPLICATE_GROUPS_H

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The expansion of groups of coincident points, each sorted with its representative (the lowest
// index) first (manual, section "Duplicate Points"). Every engine works on sites; these helpers
// carry a per-site result back to all the points.

// Calls `f(member, representative)` for every point of a group but its representative.
template <class Groups, class F>
void for_each_duplicate(const Groups& groups, F&& f)
{
  for(const auto& g : groups)
    for(std::size_t m = 1; m < g.size(); ++m) f(std::size_t(g[m]), std::size_t(g[0]));
}

// `representative[i]`: the lowest index of the group of point i (i itself when it has no group).
template <class Groups>
std::vector<std::size_t> representatives(std::size_t number_of_points, const Groups& groups)
{
  std::vector<std::size_t> r(number_of_points);
  for(std::size_t i = 0; i < number_of_points; ++i) r[i] = i;
  for_each_duplicate(groups, [&](std::size_t m, std::size_t rep) { r[m] = rep; });
  return r;
}

// `is_site[i]`: whether point i represents its site (it has no group or is the group's first).
template <class Groups>
std::vector<char> site_flags(std::size_t number_of_points, const Groups& groups)
{
  std::vector<char> is_site(number_of_points, 1);
  for_each_duplicate(groups, [&](std::size_t m, std::size_t) { is_site[m] = 0; });
  return is_site;
}

// `members[r]`: the points of the site represented by r, ascending (empty for non-representatives).
template <class Groups>
std::vector<std::vector<std::size_t>> site_members(std::size_t number_of_points, const Groups& groups)
{
  const std::vector<std::size_t> r = representatives(number_of_points, groups);
  std::vector<std::vector<std::size_t>> members(number_of_points);
  for(std::size_t i = 0; i < number_of_points; ++i) members[r[i]].push_back(i);
  return members;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_INPUT_DUPLICATE_GROUPS_H
