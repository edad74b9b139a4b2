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

#include <string>
#include <vector>

namespace pg_cli {

// "line 7", or "point 6 (0-based)" for input without lines (PLY, OFF).
inline std::string where(std::size_t line, std::size_t index)
{
  if(line > 0) return "line " + std::to_string(line);
  return "point " + std::to_string(index) + " (0-based)";
}

// Throws the error of --duplicates error when there are `groups` (as find_duplicate_groups()
// returns them): the duplicate of the lowest index, the point it repeats, and the totals.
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
