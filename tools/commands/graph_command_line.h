// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command line of the graph commands, `proximity_graph GRAPH [options] INPUT`, checked against
// the graph's entry in the library's table before any input is read.

#ifndef PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_COMMAND_LINE_H
#define PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_COMMAND_LINE_H

#include "cli/arguments.h"
#include "cli/option_values.h"
#include "cli/suggestion.h"
#include "cli_error.h"
#include "commands/graph_options.h"
#include "number_parsing.h"
#include "point_reader.h"
#include "thread_limit.h"

#include <CGAL/Proximity_graphs/graph_kinds.h>

#include <algorithm>
#include <string>
#include <vector>

namespace pg_cli {

enum class Format { edges, ply, svg, json };

struct Graph_command_line
{
  const PG::Graph_kind_info* graph = nullptr;
  std::string graph_name;                 // as given: the kind's name or its alias (sig, rsig)
  std::string input;
  std::string edges_input;                // verify: the candidate edges
  bool exact_values = false;              // verify: --exact-values
  std::vector<const Option*> given;       // the graph options given, in order
  std::string beta_text;                  // --beta and --radius are read with the coordinates' number type
  std::string radius_text;
  bool closed = false;
  std::size_t r = 1;
  bool prune = false;                     // --prune F given
  double prune_factor = 0.0;
  bool show_virtual = false;              // --virtual
  std::size_t pca_neighbors = 8;          // --k-pca (esig)
  double axis_ratio = 0.25;               // --axis-ratio (esig)
  bool strict = false;
  std::size_t k = 0;
  bool symmetric = false;
  bool mutual = false;
  bool exact_input = false;
  bool reject_duplicates = false;
  Format format = Format::edges;
  std::string output;                     // empty: standard output
  bool quiet = false;
  std::size_t threads = 0;                // --threads (0: all cores)

  bool has(const char* option) const
  {
    return std::any_of(given.begin(), given.end(), [&](const Option* o) { return std::string(o->name) == option; });
  }
  bool takes(unsigned parameter) const { return graph->takes(parameter); }
};

inline bool parse_format(const std::string& s, Format& f)
{
  if(s == "edges") f = Format::edges;
  else if(s == "ply") f = Format::ply;
  else if(s == "svg") f = Format::svg;
  else if(s == "json") f = Format::json;
  else return false;
  return true;
}

inline const PG::Graph_kind_info& find_graph_or_throw(const std::string& name)
{
  const PG::Graph_kind_info* g = PG::find_graph_kind(name);
  if(g != nullptr) return *g;
  const std::vector<std::string> names = graph_names_in_message_order();
  std::string msg = "unknown graph '" + name + "'";
  const std::string* best = closest_name(name, names);
  if(best != nullptr) throw Cli_error(msg + "; did you mean '" + *best + "'?");
  std::string all;
  for(const std::string& n : names) all += (all.empty() ? "" : ", ") + n;
  throw Cli_error(msg + " (available: " + all + ")");
}

// The value of a real-valued option: a decimal number that `valid` accepts, or an error saying it
// must be `requirement` (unparsable) or `range` (out of range).
template <class Valid>
double parse_real_option(const char* option, const std::string& text, const char* requirement, const char* range,
                         const Valid& valid)
{
  double x;
  const Parse_status st = parse_double(text, x);
  if(st != Parse_status::ok)
    throw Cli_error(std::string(option) + " " + internal::quoted_token(text) + " " + parse_status_message(st) +
                    " (it must be " + requirement + ")");
  if(!valid(x)) throw Cli_error(std::string(option) + " must be " + range + ", got " + internal::quoted_token(text));
  return x;
}

// `verify`: the options of `proximity_graph verify GRAPH [options] POINTS EDGES`: those of the
// graphs except the output format's, which are its own.
inline const std::vector<Option>& verify_command_options()
{
  static const std::vector<Option> options = [] {
    std::vector<Option> v;
    for(const Option& o : graph_command_options()) {
      const std::string name = o.name;
      if(name == "--virtual" || name == "--format" || name == "--output") continue;
      v.push_back(o);
      if(name == "--duplicates") {
        v.push_back({"--exact-values", nullptr, nullptr,
                     "gabriel, rng, beta: print the exact values of the\nwitness's test as fractions (json has them always)"});
        v.push_back({"--format", nullptr, "text|json",
                     "text (default): one line per difference; json: one\nobject with the counts and the differences"});
        v.push_back({"--output", "-o", "FILE",
                     "write to FILE instead of standard output ('-'); FILE\nis replaced only when the output is complete"});
      }
    }
    return v;
  }();
  return options;
}

// The command line of a graph command, or with `verify` set, of `proximity_graph verify GRAPH
// [options] POINTS EDGES` (its arguments after `verify`).
inline Graph_command_line parse_graph_command_line(int argc, char** argv, bool verify = false)
{
  Graph_command_line o;
  std::string r_text, k_text, prune_text, k_pca_text, axis_ratio_text, threads_text;
  bool have_format = false;
  const std::vector<std::string> positional = parse_options(
    argc, argv, verify ? 2 : 1, verify ? verify_command_options() : graph_command_options(), Option_syntax::attached,
    verify ? std::string("verify") : std::string(),
    [&](const Option& option, const std::string& value) {
      const std::string name = option.name;
      if(option.parameters != 0) o.given.push_back(&option);
      if(name == "--beta") o.beta_text = value;
      else if(name == "--r") r_text = value;
      else if(name == "--prune") prune_text = value;
      else if(name == "--radius") o.radius_text = value;
      else if(name == "--k") k_text = value;
      else if(name == "--k-pca") k_pca_text = value;
      else if(name == "--axis-ratio") axis_ratio_text = value;
      else if(name == "--closed") o.closed = true;
      else if(name == "--virtual") o.show_virtual = true;
      else if(name == "--strict") o.strict = true;
      else if(name == "--symmetric") o.symmetric = true;
      else if(name == "--mutual") o.mutual = true;
      else if(name == "--exact-input") o.exact_input = true;
      else if(name == "--exact-values") o.exact_values = true;
      else if(name == "--quiet") o.quiet = true;
      else if(name == "--threads") threads_text = value;
      else if(name == "--output") o.output = value;
      else if(name == "--duplicates") {
        if(value == "merge") o.reject_duplicates = false;
        else if(value == "error") o.reject_duplicates = true;
        else throw Cli_error("invalid argument '" + value + "' for --duplicates (use merge or error)");
      } else if(name == "--format" && verify) {
        if(value == "text") o.format = Format::edges;
        else if(value == "json") o.format = Format::json;
        else throw Cli_error("invalid argument '" + value + "' for --format (use text or json)");
        have_format = true;
      } else if(name == "--format") {
        if(!parse_format(value, o.format))
          throw Cli_error("invalid argument '" + value + "' for --format (use edges, ply, svg or json)");
        have_format = true;
      }
    });

  if(verify) {
    if(positional.empty())
      throw Cli_error("missing GRAPH, POINTS and EDGES (usage: proximity_graph verify GRAPH [options] POINTS EDGES; "
                      "see --help)");
    o.graph_name = positional[0];
    o.graph = &find_graph_or_throw(o.graph_name);
    if(positional.size() < 3)
      throw Cli_error(positional.size() < 2 ? "missing POINTS and EDGES (two file names; '-' for standard input)"
                                            : "missing EDGES (a file name, or '-' for standard input)");
    if(positional.size() > 3) throw Cli_error("unexpected argument '" + positional[3] + "' (verify reads POINTS and EDGES)");
    o.input = positional[1];
    o.edges_input = positional[2];
    if(o.input == "-" && o.edges_input == "-") throw Cli_error("POINTS and EDGES cannot both be standard input ('-')");
  } else {
    if(positional.empty())
      throw Cli_error("missing GRAPH and INPUT (usage: proximity_graph GRAPH [options] INPUT; see --help)");
    o.graph_name = positional[0];
    o.graph = &find_graph_or_throw(o.graph_name);
    if(positional.size() < 2) throw Cli_error("missing INPUT (a file name, or '-' for standard input)");
    if(positional.size() > 2) throw Cli_error("unexpected argument '" + positional[2] + "' (only one INPUT is read)");
    o.input = positional[1];
  }

  if(o.output == "-") o.output.clear();
  if(!have_format && !o.output.empty() && verify) {
    if(has_extension(o.output, ".json")) o.format = Format::json;
  } else if(!have_format && !o.output.empty()) {
    if(has_extension(o.output, ".svg")) o.format = Format::svg;
    else if(has_extension(o.output, ".json")) o.format = Format::json;
    else if(has_extension(o.output, ".ply")) o.format = Format::ply;
  }

  // Options of other graphs, then missing required ones, then the values.
  const PG::Graph_kind_info& g = *o.graph;
  for(const Option& option : graph_command_options())
    if(o.has(option.name) && !g.takes(option.parameters))
      throw Cli_error(std::string("option '") + option.name + "' does not apply to the " + o.graph_name +
                      " graph (it applies to " + graphs_taking(option.parameters) + ")");
  for(unsigned bit = 1; bit != 0 && bit <= g.required; bit <<= 1) {
    if((g.required & bit) == 0) continue;
    const bool given = std::any_of(o.given.begin(), o.given.end(), [&](const Option* x) { return (x->parameters & bit) != 0; });
    const Required_value* v = find_required_value(bit);
    if(!given) throw Cli_error("the " + o.graph_name + " graph needs " + (v != nullptr ? v->requirement : options_setting(bit)));
  }
  if(o.symmetric && o.mutual) throw Cli_error("options '--symmetric' and '--mutual' exclude each other (choose one)");
  if(o.has("--r")) {
    o.r = parse_count("--r", r_text);
    // The name of the kind is the graph with r = 1; its alias takes any r.
    if(g.kind == PG::Graph_kind::sphere_of_influence && g.alias != nullptr && o.graph_name == g.name && o.r != 1)
      throw Cli_error("the " + o.graph_name + " graph is the r-sphere-of-influence graph with r = 1, got --r " + r_text +
                      "; use '" + g.alias + " --r " + r_text + "'");
  }
  // The ellipsoidal graph's default r is the surface's, 3: its ellipsoids need a few neighbours.
  else if(g.kind == PG::Graph_kind::ellipsoidal_sphere_of_influence) o.r = 3;
  if(o.has("--k")) o.k = parse_count("--k", k_text);
  if(o.has("--k-pca")) o.pca_neighbors = parse_count("--k-pca", k_pca_text);
  if(o.has("--axis-ratio"))
    o.axis_ratio = parse_real_option("--axis-ratio", axis_ratio_text, "a number in (0, 1]", "in (0, 1]",
                                     [](double a) { return a > 0.0 && a <= 1.0; });
  if(o.has("--prune")) {
    const double f = parse_real_option("--prune", prune_text, "a number >= 0", "at least 0",
                                       [](double x) { return x >= 0.0; });
    o.prune = true;
    o.prune_factor = f + 0.0;   // -0 is 0
  }
  if(o.show_virtual && !o.prune) throw Cli_error("option '--virtual' needs --prune F (only pruning makes virtual edges)");
  if(!threads_text.empty()) o.threads = parse_thread_count(threads_text, Option_syntax::attached);
  return o;
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_COMMAND_LINE_H
