// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The numbers and counts given as option values (--k 5, --fraction 2/3, --eta 3). The command
// families have always read counts a little differently (the graph commands also take "+5", the
// surface commands' --r also "3.0"); each reader keeps its family's spellings and messages.

#ifndef PROXIMITY_GRAPH_TOOLS_CLI_OPTION_VALUES_H
#define PROXIMITY_GRAPH_TOOLS_CLI_OPTION_VALUES_H

#include "cli_error.h"
#include "number_parsing.h"
#include "point_reader.h"

#include <CGAL/Exact_rational.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

namespace pg_cli {

// The largest count an option takes (--k, --r, --rounds, --label-column): the largest number of
// points the library accepts. Bounding every count here keeps arithmetic on it (r + 1, k + 1, a
// column index as a sentinel) from wrapping around.
constexpr std::size_t largest_count = (std::size_t(1) << 30) - 2;

// A count of the graph commands (--k, --r): decimal digits, optionally after '+', at least 1 (at
// least 0 with `allow_zero`).
inline std::size_t parse_count(const char* option, const std::string& text, bool allow_zero = false)
{
  const std::string requirement = allow_zero ? "an integer >= 0" : "an integer >= 1";
  std::string_view t = text;
  if(!t.empty() && t[0] == '+') t.remove_prefix(1);
  const bool digits = !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  if(!digits) {
    double v;
    const Parse_status st = parse_double(text, v);
    if(st == Parse_status::ok || st == Parse_status::out_of_range)
      throw Cli_error(std::string(option) + " must be " + requirement + ", got " + internal::quoted_token(text));
    throw Cli_error(std::string(option) + " " + internal::quoted_token(text) + " " + parse_status_message(st) +
                    " (it must be " + requirement + ")");
  }
  std::size_t v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if(r.ec != std::errc() || r.ptr != t.data() + t.size() || v > largest_count)
    throw Cli_error(std::string(option) + " " + internal::quoted_token(text) + " is too large (at most " +
                    std::to_string(largest_count) + ")");
  if(v == 0 && !allow_zero)
    throw Cli_error(std::string(option) + " must be " + requirement + ", got " + internal::quoted_token(text));
  return v;
}

// A count of the training-set commands (--k, --rounds, --label-column): decimal digits, at least 1
// (at least 0 with `allow_zero`).
inline std::size_t parse_table_count(const std::string& option, const std::string& text, bool allow_zero = false)
{
  std::size_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  const bool digits = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  if(!digits || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range) || (v == 0 && !allow_zero))
    throw Cli_error(option + " must be an integer >= " + (allow_zero ? "0" : "1") + ", got " +
                    internal::quoted_token(text));
  if(r.ec == std::errc::result_out_of_range || v > largest_count)
    throw Cli_error(option + " " + internal::quoted_token(text) + " is too large (at most " +
                    std::to_string(largest_count) + ")");
  return v;
}

// A fraction between 0 and 1, read exactly (0.5, 2/3).
inline CGAL::Exact_rational parse_fraction(const std::string& option, const std::string& text)
{
  Rational q;
  const Parse_status st = parse_rational(text, q);
  if(st != Parse_status::ok)
    throw Cli_error(option + " " + internal::quoted_token(text) + " " + parse_status_message(st) +
                    " (it must be a number between 0 and 1, such as 0.5 or 2/3)");
  const CGAL::Exact_rational f(q.get());
  if(f < 0 || f > 1) throw Cli_error(option + " must be between 0 and 1, got " + internal::quoted_token(text));
  return f;
}

// A finite number of the surface commands, positive (or also 0 with `zero_allowed`).
inline double parse_nonnegative(const std::string& option, const std::string& text, bool zero_allowed)
{
  double v = 0;
  const Parse_status st = parse_double(text, v);
  if(st != Parse_status::ok || !std::isfinite(v) || v < 0 || (v == 0 && !zero_allowed))
    throw Cli_error(option + " must be a " + (zero_allowed ? "non-negative" : "positive") + " number, got " +
                    internal::quoted_token(text));
  return v;
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_CLI_OPTION_VALUES_H
