// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Point input of the proximity_graph command-line program.
//
// Text format: one point per line, whitespace-separated coordinates; the first point fixes the
// dimension and every other point must have the same number of coordinates (2 or 3 for the
// triangulation graphs, 2 or more for the others). '#' starts a comment that runs to the end of the
// line; blank lines are ignored. Files whose name ends in .ply or .off are read by
// mesh_file_reader.h (3D points).

#ifndef PROXIMITY_GRAPH_TOOLS_POINT_READER_H
#define PROXIMITY_GRAPH_TOOLS_POINT_READER_H

#include "cli_error.h"
#include "input_text.h"
#include "number_parsing.h"
#include "progress.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace pg_cli {

// Coordinates of the points in input order, `dimension` numbers per point.
template <class Number>
struct Raw_points
{
  int dimension = 0;
  std::vector<Number> coordinates;
  std::vector<std::size_t> lines;   // line of each point in the input; empty for binary PLY input

  std::size_t size() const { return dimension == 0 ? 0 : coordinates.size() / std::size_t(dimension); }
  std::size_t line_of(std::size_t i) const { return i < lines.size() ? lines[i] : 0; }
};

// The dimensions a graph accepts, for the message when the input has another.
struct Dimension_range
{
  static constexpr int unbounded = std::numeric_limits<int>::max();

  int min = 2;
  int max = 3;         // `unbounded`: any dimension from `min` on
  std::string graph;   // e.g. "the gabriel graph"

  bool contains(int d) const { return d >= min && d <= max; }

  // "2D or 3D points (2 or 3 coordinates per line)", "points of dimension 2 or more (...)"
  std::string requirement() const
  {
    const std::string lo = std::to_string(min);
    if(max == unbounded)
      return "points of dimension " + lo + " or more (at least " + lo + " coordinates per line)";
    const std::string hi = std::to_string(max);
    if(min == max)
      return lo + "D points (" + lo + " coordinates per line)";
    return lo + "D" + (max == min + 1 ? " or " : " to ") + hi + "D points (" + lo +
           (max == min + 1 ? " or " : " to ") + hi + " coordinates per line)";
  }
};

inline bool has_extension(const std::string& path, const char* ext)
{
  const std::size_t n = std::strlen(ext);
  if(path.size() <= n)
    return false;
  for(std::size_t i = 0; i < n; ++i) {
    char c = path[path.size() - n + i];
    if(c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    if(c != ext[i]) return false;
  }
  return true;
}

inline bool is_mesh_file(const std::string& path)
{
  return path != "-" && (has_extension(path, ".ply") || has_extension(path, ".off"));
}

namespace internal {

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

inline std::string quoted_token(std::string_view t)
{
  constexpr std::size_t max_shown = 40;
  std::string s;
  for(char c : t.substr(0, max_shown))
    s += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;   // keep the message printable
  if(t.size() > max_shown)
    s += "...";
  return "'" + s + "'";
}

} // namespace internal

// Parses the text format. `parse(token, number)` converts one coordinate and returns a
// Parse_status; `hint(token)` may return extra advice for a token that does not parse.
template <class Number, class Parser, class Hint>
Raw_points<Number> parse_point_text(std::string_view text, const std::string& name,
                                    const Dimension_range& dims, Parser parse, Hint hint,
                                    Progress* progress)
{
  Raw_points<Number> result;
  Line_cursor lines(text);
  std::size_t first_line = 0;
  std::vector<std::string_view> tokens;   // of the current line; the capacity is kept from line to line
  const char* next_report = text.data() + (1u << 22);
  std::string_view l;

  while(lines.next(l)) {
    const std::size_t line = lines.number();
    tokens.clear();
    const char* q = l.data();
    const char* const eol = q + l.size();
    for(;;) {
      while(q < eol && internal::is_blank(*q)) ++q;
      if(q == eol || *q == '#')
        break;
      const char* t = q;
      while(q < eol && !internal::is_blank(*q) && *q != '#') ++q;
      tokens.emplace_back(t, std::size_t(q - t));
    }

    const int count = tokens.size() > std::size_t(std::numeric_limits<int>::max())
                        ? std::numeric_limits<int>::max() : int(tokens.size());

    if(count > 0) {
      if(result.dimension == 0) {
        if(!dims.contains(count)) {
          throw Cli_error(name, line,
                          "the first point has " + std::to_string(count) +
                          (count == 1 ? " coordinate" : " coordinates") + ", but " + dims.graph +
                          " needs " + dims.requirement());
        }
        result.dimension = count;
        first_line = line;
        result.coordinates.reserve(std::size_t(count) * (text.size() / (std::size_t(count) * 8 + 2) + 1));
        result.lines.reserve(text.size() / (std::size_t(count) * 8 + 2) + 1);
      } else if(count != result.dimension) {
        throw Cli_error(name, line,
                        "expected " + std::to_string(result.dimension) + " coordinates, found " +
                        std::to_string(count) + " (the first point, on line " +
                        std::to_string(first_line) + ", has " + std::to_string(result.dimension) + ")");
      }
      for(int i = 0; i < count; ++i) {
        Number v;
        const Parse_status st = parse(tokens[i], v);
        if(st != Parse_status::ok) {
          std::string msg = "coordinate " + internal::quoted_token(tokens[i]) + " " + parse_status_message(st);
          msg += hint(tokens[i], st);
          throw Cli_error(name, line, msg);
        }
        result.coordinates.push_back(std::move(v));
      }
      result.lines.push_back(line);
    }

    if(progress != nullptr && lines.position() >= next_report) {
      progress->fraction(double(lines.position() - text.data()) / double(text.size()));
      next_report = lines.position() + (1u << 22);
    }
  }

  if(result.dimension == 0)
    throw Cli_error(name, 0, "no points in the input");
  return result;
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_POINT_READER_H
