// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The inputs of the graph commands and of `verify`: the points, read from a text, PLY or OFF file
// and made into Point_2, Point_3 or Point_d of the chosen kernel, the real-valued options, and the
// graph's arguments.

#ifndef PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_POINTS_H
#define PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_POINTS_H

#include "cli_error.h"
#include "commands/graph_command_line.h"
#include "commands/graph_numbers.h"
#include "input_text.h"
#include "mesh_file_reader.h"
#include "point_reader.h"
#include "progress.h"

#include <CGAL/Proximity_graphs/make_graph.h>
#include <CGAL/Proximity_graphs/parameters.h>

#include <string>
#include <utility>
#include <vector>

namespace pg_cli {

template <class K, int Dim, class Number>
std::vector<typename Point_type<K, Dim>::type> make_points(const Raw_points<Number>& raw)
{
  std::vector<typename Point_type<K, Dim>::type> points;
  const std::size_t n = raw.size(), d = std::size_t(raw.dimension);
  points.reserve(n);
  const auto& c = raw.coordinates;
  std::vector<typename K::FT> row;   // one point's coordinates, for Point_d
  for(std::size_t i = 0; i < n; ++i) {
    if constexpr(Dim == 2) {
      points.emplace_back(value_of(c[2 * i]), value_of(c[2 * i + 1]));
    } else if constexpr(Dim == 3) {
      points.emplace_back(value_of(c[3 * i]), value_of(c[3 * i + 1]), value_of(c[3 * i + 2]));
    } else {
      row.clear();
      for(std::size_t k = 0; k < d; ++k) row.push_back(value_of(c[d * i + k]));
      points.emplace_back(int(d), row.begin(), row.end());
    }
  }
  return points;
}

// The points of `input` (`name` in messages), of a dimension that `dims` accepts.
template <class Number, class Parser>
Raw_points<Number> read_graph_points(const std::string& input, const std::string& name, const Dimension_range& dims,
                                     const Parser& parser, bool exact_input, Progress& progress)
{
  progress.phase(("reading " + name).c_str());
  Raw_points<Number> raw;
  if(is_mesh_file(input)) {
    Raw_points<double> mesh = read_mesh_points(input);
    raw.dimension = mesh.dimension;
    raw.coordinates.reserve(mesh.coordinates.size());
    for(double x : mesh.coordinates) raw.coordinates.push_back(Number(x));
  } else {
    Input_text text(input);
    raw = parse_point_text<Number>(text.view(), name, dims, parser,
                                   [&](std::string_view t, Parse_status st) { return token_hint(t, st, exact_input); },
                                   &progress);
  }
  if(!dims.contains(raw.dimension))
    throw Cli_error(name, 0, std::to_string(raw.dimension) + "D points, but " + dims.graph + " needs " + dims.requirement());
  return raw;
}

// --beta and --radius in the coordinates' number type (their defaults when not given).
template <class FT, class Number, class Parser>
std::pair<Real_parameter<FT>, Real_parameter<FT>> real_parameters(const Graph_command_line& o, const Parser& parser)
{
  Real_parameter<FT> beta =
    o.has("--beta")
      ? parse_real_parameter<FT, Number>("--beta", o.beta_text, o.exact_input, parser,
                                         [](const FT& b) { return b >= FT(1) ? std::string() : std::string("must be at least 1"); })
      : Real_parameter<FT>{FT(2), 2.0, "2"};
  Real_parameter<FT> radius =
    o.has("--radius")
      ? parse_real_parameter<FT, Number>("--radius", o.radius_text, o.exact_input, parser,
                                         [](const FT& r) { return r > FT(0) ? std::string() : std::string("must be positive"); })
      : Real_parameter<FT>{FT(1), 1.0, "1"};
  return {beta, radius};
}

// The graph's arguments as the command line gives them (beta and radius already read).
template <class FT>
PG::Graph_arguments<FT> graph_arguments(const Graph_command_line& o, const FT& beta, const FT& radius)
{
  PG::Graph_arguments<FT> a;
  a.neighborhood = o.closed ? PG::Neighborhood::closed : PG::Neighborhood::open;
  a.beta = beta;
  a.r = o.r;
  if(o.prune) a.prune_factor = o.prune_factor;
  a.strict = o.strict;
  a.pca_neighbors = o.pca_neighbors;
  a.minimum_axis_ratio = o.axis_ratio;
  a.radius = radius;
  a.k = o.k;
  if(o.mutual) a.symmetry = PG::Knn_graph_kind::mutual;
  else if(o.symmetric) a.symmetry = PG::Knn_graph_kind::symmetric;
  return a;
}

// The named parameter of --duplicates.
inline auto duplicates_parameter(const Graph_command_line& o)
{
  return PG::parameters::duplicates(o.reject_duplicates ? PG::Duplicates_policy::reject : PG::Duplicates_policy::merge);
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_POINTS_H
