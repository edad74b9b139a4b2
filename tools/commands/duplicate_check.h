// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// --duplicates error: the message that names the first coincident point by its input line.

#ifndef PROXIMITY_GRAPH_TOOLS_COMMANDS_DUPLICATE_CHECK_H
#define PROXIMITY_GRAPH_TOOLS_COMMANDS_DUPLICATE_CHECK_H

#include "cli_error.h"
#include "point_reader.h"

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

namespace pg_cli {

// "line 7", or "point 6 (0-based)" for input without lines (PLY, OFF).
inline std::string where(std::size_t line, std::size_t index)
{
  if(line > 0) return "line " + std::to_string(line);
  return "point " + std::to_string(index) + " (0-based)";
}

// The groups of exactly coincident points, as the graphs report them: each ascending, with at
// least two members, the groups in the order of their first members.
template <class Number>
std::vector<std::vector<std::size_t>> duplicate_groups_of(const Raw_points<Number>& raw)
{
  const std::size_t n = raw.size(), d = std::size_t(raw.dimension);
  const auto& c = raw.coordinates;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  const auto less = [&](std::size_t a, std::size_t b) {
    for(std::size_t k = 0; k < d; ++k) {
      if(c[a * d + k] < c[b * d + k]) return true;
      if(c[b * d + k] < c[a * d + k]) return false;
    }
    return a < b;
  };
  const auto equal = [&](std::size_t a, std::size_t b) {
    for(std::size_t k = 0; k < d; ++k)
      if(!(c[a * d + k] == c[b * d + k])) return false;
    return true;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<std::vector<std::size_t>> groups;
  for(std::size_t i = 1; i < n; ++i) {
    if(!equal(order[i - 1], order[i])) continue;
    if(i == 1 || !equal(order[i - 2], order[i])) groups.push_back({order[i - 1]});
    groups.back().push_back(order[i]);
  }
  std::sort(groups.begin(), groups.end());
  return groups;
}

// Throws the error of --duplicates error when there are `groups` (see duplicate_groups_of()):
// the duplicate of the lowest index, the point it repeats, and the totals.
template <class Number>
void reject_duplicates(const std::vector<std::vector<std::size_t>>& groups, const Raw_points<Number>& raw,
                       const std::string& name)
{
  if(groups.empty()) return;
  std::size_t extra = 0;
  const std::vector<std::size_t>* first = &groups.front();
  for(const std::vector<std::size_t>& g : groups) {
    extra += g.size() - 1;
    if(g[1] < (*first)[1]) first = &g;
  }
  const std::size_t duplicate = (*first)[1], original = (*first)[0];
  std::string msg = "duplicate point: same coordinates as " + where(raw.line_of(original), original);
  if(extra > 1)
    msg += " (" + std::to_string(extra) + " duplicates in " + std::to_string(groups.size()) +
           (groups.size() == 1 ? " group" : " groups") + " in total)";
  msg += "; use --duplicates merge to merge them";
  const std::size_t line = raw.line_of(duplicate);
  throw Cli_error(name, line, line > 0 ? msg : "point " + std::to_string(duplicate) + " (0-based): " + msg);
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_COMMANDS_DUPLICATE_CHECK_H
