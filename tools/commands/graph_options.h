// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The options of the graph commands, and what the library's table of graph kinds
// (graph_kinds.h) says about them: which graphs take an option, which need it, and the points
// each graph accepts here. Adding a graph kind to the library's table adds it to the program.

#ifndef PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_OPTIONS_H
#define PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_OPTIONS_H

#include "cli/arguments.h"
#include "point_reader.h"
#include "thread_limit.h"

#include <CGAL/Proximity_graphs/graph_kinds.h>

#include <algorithm>
#include <string>
#include <vector>

namespace PG = CGAL::Proximity_graphs;

namespace pg_cli {

// The options of the graph commands. Those of some graphs only carry the Graph_parameter bits
// they set, and come first, in the order in which a misplaced one is reported.
inline const std::vector<Option>& graph_command_options()
{
  static const std::vector<Option> options = {
    {"--beta", nullptr, "B", "the beta, a number >= 1 (a fraction such as 4/3\nwith --exact-input)",
     PG::graph_parameter_beta},
    {"--closed", nullptr, nullptr,
     "closed neighbourhoods: a point on the boundary of\nthe ball or lune of pq also removes the edge pq\n"
     "(default: open neighbourhoods)",
     PG::graph_parameter_neighborhood},
    {"--r", nullptr, "K",
     "the rank of the neighbour that defines the radii of\ninfluence, an integer >= 1 (default 1, esig: 3;\n"
     "sig accepts only 1); needs more than K distinct points",
     PG::graph_parameter_r},
    {"--k-pca", nullptr, "K",
     "the number of nearest other points whose spread\norients each ellipsoid, an integer >= 1 (default\n8); needs more than K distinct points",
     PG::graph_parameter_ellipsoid},
    {"--axis-ratio", nullptr, "A",
     "the smallest ratio of an ellipsoid's semi-axis to\nits longest, a number in (0, 1] (default 0.25; 1\ngives the spheres of the r-SIG)",
     PG::graph_parameter_ellipsoid},
    {"--prune", nullptr, "F",
     "mark the edges at least Q3 + F*IQR long as virtual\n(Q3 and IQR: upper quartile and interquartile\n"
     "range of all edge lengths; F a number >= 0, 1 is\nusual, 1.5 the classical outlier rule); the edges\n"
     "format leaves virtual edges out, json, ply and svg\nmark them",
     PG::graph_parameter_prune},
    {"--virtual", nullptr, nullptr, "with --prune, the edges format lists the virtual\nedges too, as 'i j virtual'",
     PG::graph_parameter_prune},
    {"--radius", nullptr, "R", "the radius, a number > 0 (a fraction such as 1/3\nwith --exact-input)",
     PG::graph_parameter_radius},
    {"--strict", nullptr, nullptr,
     "an edge needs a distance strictly below the bound\n(default: equal distances give edges)",
     PG::graph_parameter_strict},
    {"--k", nullptr, "K", "the number of neighbours, an integer >= 1; needs\nmore than K distinct points",
     PG::graph_parameter_k},
    {"--symmetric", nullptr, nullptr,
     "the undirected graph where pq is an edge if either\npoint is among the K neighbours of the other",
     PG::graph_parameter_symmetry},
    {"--mutual", nullptr, nullptr,
     "the undirected graph where pq is an edge if each\npoint is among the K neighbours of the other",
     PG::graph_parameter_symmetry},
    {"--exact-input", nullptr, nullptr,
     "read every coordinate exactly, as a rational number:\n0.1 is 1/10, and fractions such as 1/3 are allowed;\n"
     "computes with exact rational arithmetic (slower)"},
    {"--duplicates", nullptr, "merge|error",
     "merge (default): coincident points are one site,\nrepresented in the edges by the lowest index, and the\n"
     "number of merged groups is reported on stderr;\nerror: coincident points are an error"},
    {"--format", nullptr, "edges|ply|svg|json",
     "output format (default: edges, or from the extension\n.ply, .svg or .json of the -o file)"},
    {"--output", "-o", "FILE",
     "write to FILE instead of standard output ('-'); FILE\nis replaced only when the output is complete"},
    threads_option(),
    {"--quiet", "-q", nullptr, "no notes or progress on stderr (errors are still shown)"},
  };
  return options;
}

// A value some graphs need: the Graph_parameter bit, what the message asks for when it is
// missing, and how the help's example gives it.
struct Required_value
{
  unsigned parameter;
  const char* requirement;
  const char* example;
};

inline const std::vector<Required_value>& required_values()
{
  static const std::vector<Required_value> values = {
    {PG::graph_parameter_beta, "--beta B (a number >= 1)", "--beta 1.5"},
    {PG::graph_parameter_radius, "--radius R (a positive number)", "--radius 0.25"},
    {PG::graph_parameter_k, "--k K (an integer >= 1)", "--k 5"},
  };
  return values;
}

// "--symmetric or --mutual": the options that set a Graph_parameter bit.
inline std::string options_setting(unsigned parameter)
{
  std::string names;
  for(const Option& o : graph_command_options())
    if((o.parameters & parameter) != 0) names += (names.empty() ? "" : " or ") + std::string(o.name);
  return names;
}

inline const Required_value* find_required_value(unsigned parameter)
{
  for(const Required_value& v : required_values())
    if(v.parameter == parameter) return &v;
  return nullptr;
}

// The names of all graphs as the messages list them: the table's order, aliases after their
// name, except that mst comes after udg, where the program has always listed it (the first of
// equally close names is the one suggested for a misspelt graph).
inline std::vector<std::string> graph_names_in_message_order()
{
  std::vector<std::string> names;
  const PG::Graph_kind_info& mst = PG::graph_kind_info(PG::Graph_kind::minimum_spanning_tree);
  for(const PG::Graph_kind_info& g : PG::graph_kinds()) {
    if(g.kind == mst.kind) continue;
    names.push_back(g.name);
    if(g.alias != nullptr) names.push_back(g.alias);
    if(g.kind == PG::Graph_kind::unit_disk) names.push_back(mst.name);
  }
  return names;
}

// "gabriel, rng, beta": the graphs (names and aliases) that take one of the `parameters` bits.
inline std::string graphs_taking(unsigned parameters)
{
  std::string names;
  for(const PG::Graph_kind_info& g : PG::graph_kinds()) {
    if(!g.takes(parameters)) continue;
    names += (names.empty() ? "" : ", ") + std::string(g.name);
    if(g.alias != nullptr) names += std::string(", ") + g.alias;
  }
  return names;
}

// The points a graph takes here. The library builds the Delaunay graphs of Point_d up to 6D, but
// the program builds the graphs of a bounded dimension on Point_2 and Point_3 only.
inline Dimension_range accepted_dimensions(const PG::Graph_kind_info& g, const std::string& name)
{
  Dimension_range dims;
  dims.min = g.min_dimension;
  dims.max = g.max_dimension == PG::Graph_kind_info::any_dimension ? Dimension_range::unbounded
                                                                   : std::min(g.max_dimension, 3);
  dims.graph = "the " + name + " graph";
  return dims;
}

// Whether the graph is built on a Delaunay triangulation (2D and 3D points only, see above).
inline bool is_triangulation_based(const PG::Graph_kind_info& g)
{
  return g.max_dimension != PG::Graph_kind_info::any_dimension;
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_OPTIONS_H
