// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The "did you mean" hint for a misspelt name.

#ifndef PROXIMITY_GRAPH_TOOLS_CLI_SUGGESTION_H
#define PROXIMITY_GRAPH_TOOLS_CLI_SUGGESTION_H

#include <algorithm>
#include <numeric>
#include <string>
#include <string_view>
#include <vector>

namespace pg_cli {

// The Levenshtein distance of `a` and `b`.
inline std::size_t edit_distance(std::string_view a, std::string_view b)
{
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t(0));
  for(std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for(std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The first of the `names` closest to `name` if it is at most two edits away, or nullptr.
inline const std::string* closest_name(std::string_view name, const std::vector<std::string>& names)
{
  const std::string* best = nullptr;
  std::size_t best_distance = 3;
  for(const std::string& n : names) {
    const std::size_t d = edit_distance(name, n);
    if(d < best_distance) {
      best_distance = d;
      best = &n;
    }
  }
  return best;
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_CLI_SUGGESTION_H
