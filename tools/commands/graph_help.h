// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The help of the graph commands, written from the library's table of graph kinds and the
// options table (graph_options.h): a graph's help names exactly the options it takes.

#ifndef PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_HELP_H
#define PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_HELP_H

#include "cli/help.h"
#include "commands/graph_options.h"

#include <CGAL/Proximity_graphs/graph_kinds.h>

#include <string>
#include <vector>

namespace pg_cli {

// "sig, rsig"
inline std::string graph_names_of(const PG::Graph_kind_info& g)
{
  return g.alias != nullptr ? std::string(g.name) + ", " + g.alias : std::string(g.name);
}

inline std::string indented(const std::string& text, const char* indent)
{
  std::string out;
  std::size_t start = 0;
  while(start < text.size()) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    out += indent + text.substr(start, end - start) + "\n";
    start = end + 1;
  }
  return out;
}

const char* const graph_input_help =
  "INPUT is a text file with one point per line, its coordinates separated by\n"
  "white space (the first point fixes the dimension; every point must have as\n"
  "many coordinates). '#' starts a comment that runs to the end of the line;\n"
  "blank lines are ignored. Coordinates are decimal numbers such as 3, -0.25 or\n"
  "1.5e-3, each read as the nearest double (see --exact-input). '-' reads the\n"
  "points from standard input (write -- before a file name that starts with\n"
  "'-'). Files whose name ends in .ply or .off are read as 3D points with\n"
  "CGAL's readers. Exactly coincident points are one site (see --duplicates).\n";

const char* const graph_status_help =
  "When stderr is a terminal, runs longer than a second show their progress.\n"
  "Exit status: 0 on success, 2 on error. Errors are reported on stderr as\n"
  "'INPUT:LINE: message', or 'proximity_graph: message' when no line applies.\n";

// The output formats, as they are for graph `g`.
inline std::string graph_format_help(const PG::Graph_kind_info& g)
{
  const bool lists = g.result == PG::Graph_result::nearest_neighbor_lists;
  const bool ellipsoids = g.result == PG::Graph_result::ellipsoidal_influence_graph;
  const bool influence = g.result == PG::Graph_result::influence_graph || ellipsoids;
  std::string h = "Output formats (--format, or the extension of the -o file):\n";
  append_help_entry(h, "edges",
                    std::string("one edge 'i j' per line, 0-based input indices,\ni < j, sorted ascending (the default)") +
                      (lists ? ";\nwithout --symmetric or --mutual the directed edges\n'i j': j is one of the K of i, i ascending,\n"
                               "then j in the order of the list"
                             : "") +
                      (influence ? ";\nvirtual edges only with --virtual" : ""));
  append_help_entry(h, "json",
                    std::string("graph, dimension, number of points, parameters,\nedges, duplicate groups") +
                      (lists ? ", whether directed" : "") +
                      (influence ? ";\nthe positions of the virtual edges in \"edges\", the\n"
                                   "pruning threshold and the radius of every point"
                                 : "") +
                      (ellipsoids ? ";\nthe semi-axes of every point's ellipsoid, ascending,\nand their unit directions" : ""));
  append_help_entry(h, "ply",
                    std::string("ASCII PLY with vertex and edge elements (2D and 3D\ninput; z = 0 for 2D)") +
                      (influence ? ";\na vertex property radius, an edge property virtual" : "") +
                      (ellipsoids ? ";\nvertex properties semi_axis_j and axis_j_k (component\nk of the direction of semi-axis j)" : ""));
  append_help_entry(h, "svg",
                    std::string("drawing of the points and edges (2D only)") +
                      (influence ? ";\nvirtual edges dashed" : "") + (ellipsoids ? ";\nthe ellipses of influence" : "") +
                      (lists ? ";\ndirected edges as arrows" : ""));
  return h;
}

// `proximity_graph GRAPH --help`, for the graph named `name` (a name or alias of `g`).
inline std::string graph_help(const PG::Graph_kind_info& g, const std::string& name)
{
  std::string h = "Usage: proximity_graph GRAPH [options] INPUT\n\n";
  h += graph_names_of(g) + ": " + g.title + "\n" + indented(g.description, "  ");
  const Dimension_range dims = accepted_dimensions(g, name);
  h += "  INPUT: " + dims.requirement() + ".\n";
  if(g.max_dimension != dims.max && dims.max != Dimension_range::unbounded)
    h += "  (The library takes up to " + std::to_string(g.max_dimension) + "D points; this program, " +
         std::to_string(dims.max) + "D at most.)\n";
  std::string example = "proximity_graph " + name;
  for(const Required_value& v : required_values())
    if((g.required & v.parameter) != 0) {
      h += std::string("  Needs ") + v.requirement + ".\n";
      example += std::string(" ") + v.example;
    }

  std::vector<Option> own, common;
  for(const Option& o : graph_command_options()) {
    if(o.parameters == 0) common.push_back(o);
    else if(g.takes(o.parameters)) own.push_back(o);
  }
  if(!own.empty()) {
    h += "\nOptions of " + graph_names_of(g) + ":\n";
    append_option_help(h, own);
  }
  h += "\nOptions of every graph:\n";
  append_option_help(h, common);
  append_help_option(h);
  h += "\n" + graph_format_help(g) + "\n" + graph_input_help + "\n" + graph_status_help;
  h += "\nExample:\n  " + example + " points.txt\n";
  return h;
}

// The graphs in the overview of `proximity_graph --help`: each with its title, then the options
// with the graphs they apply to.
inline std::string graph_overview()
{
  std::string h = "Graphs: proximity_graph GRAPH [options] INPUT (INPUT: a file of points, one per\n"
                  "line, or '-' for standard input; all decisions exact on the input coordinates)\n";
  for(const PG::Graph_kind_info& g : PG::graph_kinds()) {
    const Dimension_range dims = accepted_dimensions(g, g.name);
    const std::string where = dims.max == Dimension_range::unbounded
                                ? ""
                                : " (" + std::to_string(dims.min) + "D" + (dims.max == dims.min + 1 ? " and " : " to ") +
                                    std::to_string(dims.max) + "D)";
    append_help_entry(h, graph_names_of(g), std::string(g.title) + where);
  }
  h += "Options of the graphs, with the graphs they apply to:\n";
  for(const Option& o : graph_command_options())
    if(o.parameters != 0) append_help_entry(h, option_term(o), graphs_taking(o.parameters));
  std::string common;
  for(const Option& o : graph_command_options())
    if(o.parameters == 0)
      common += (common.empty() ? "" : ", ") + std::string(o.short_name != nullptr ? o.short_name : o.name) +
                (o.value != nullptr ? std::string(" ") + o.value : "");
  append_help_entry(h, "every graph", wrapped(common, 80 - help_column));
  return h;
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_HELP_H
