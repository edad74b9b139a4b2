// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The graph commands: `proximity_graph GRAPH [options] INPUT` reads the points, builds the graph
// with the library's make_graph() on Point_2, Point_3 or Point_d, of Epick or (--exact-input)
// Epeck, and writes its edges.

#include "commands/graph_commands.h"

#include "cli_error.h"
#include "commands/duplicate_check.h"
#include "commands/graph_command_line.h"
#include "commands/graph_help.h"
#include "commands/graph_numbers.h"
#include "commands/graph_points.h"
#include "output_writers.h"
#include "point_reader.h"
#include "progress.h"
#include "thread_limit.h"

#include <CGAL/Proximity_graphs/duplicate_points.h>
#include <CGAL/Proximity_graphs/graph_kinds.h>
#include <CGAL/Proximity_graphs/k_nearest_neighbor_graph.h>
#include <CGAL/Proximity_graphs/make_graph.h>
#include <CGAL/tags.h>

#include <unistd.h>

#include <cmath>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

namespace pg_cli {
namespace {

const char* const program = "proximity_graph";

std::string plural(std::size_t n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// What the writers need of a graph of any kind.
struct Built_graph
{
  std::vector<PG::Edge> edges;
  std::vector<std::vector<std::size_t>> duplicate_groups;
  bool has_influence = false;   // the r-sphere-of-influence graph: is_virtual, radius, prune_threshold
  std::vector<unsigned char> is_virtual;
  std::vector<double> radius;
  double prune_threshold = std::numeric_limits<double>::infinity();
  bool directed = false;        // neighbour lists without --symmetric or --mutual
  bool has_ellipsoids = false;  // the ellipsoidal graph: semi_axes, axes
  std::vector<double> semi_axes, axes;

  explicit Built_graph(PG::Edge_list&& g) : edges(std::move(g.edges)), duplicate_groups(std::move(g.duplicate_groups)) {}
  explicit Built_graph(PG::Influence_graph&& g)
    : edges(std::move(g.edges)), duplicate_groups(std::move(g.duplicate_groups)), has_influence(true),
      is_virtual(std::move(g.is_virtual)), radius(std::move(g.radius)), prune_threshold(g.prune_threshold)
  {}
  explicit Built_graph(PG::Ellipsoidal_influence_graph&& g)
    : Built_graph(static_cast<PG::Influence_graph&&>(g))
  {
    has_ellipsoids = true;
    semi_axes = std::move(g.semi_axes);
    axes = std::move(g.axes);
  }
  explicit Built_graph(PG::Nearest_neighbor_lists&& lists)
    : edges(PG::directed_neighbor_edges(lists)), duplicate_groups(std::move(lists.duplicate_groups)), directed(true)
  {}
};

// The graph's kernel is the points' own: geom_traits is left to its default.
template <class Point, class FT>
Built_graph build_graph(const std::vector<Point>& points, const FT& beta, const FT& radius, const Graph_command_line& o)
{
  const PG::Graph_arguments<FT> a = graph_arguments(o, beta, radius);
  const auto np = duplicates_parameter(o);
  PG::Any_graph g = PG::make_graph<CGAL::Parallel_if_available_tag>(o.graph->kind, points, a, np);
  return std::visit([](auto&& graph) { return Built_graph(std::move(graph)); }, std::move(g));
}

// The notes on stderr: the merged duplicates, and what pruning made virtual.
template <class Number>
void report_notes(const Graph_command_line& o, const Built_graph& result, const Raw_points<Number>& raw,
                  std::size_t n_virtual, Progress& progress)
{
  if(o.quiet) return;
  if(!result.duplicate_groups.empty()) {
    std::size_t extra = 0;
    for(const auto& g : result.duplicate_groups) extra += g.size() - 1;
    const auto& g0 = result.duplicate_groups.front();
    const std::size_t groups = result.duplicate_groups.size();
    progress.message(std::string(program) + ": note: merged " + std::to_string(groups) +
                     (groups == 1 ? " group" : " groups") + " of duplicate points (" + std::to_string(extra) +
                     (extra == 1 ? " point coincides" : " points coincide") + " with an earlier one; first: " +
                     where(raw.line_of(g0[1]), g0[1]) + " repeats " + where(raw.line_of(g0[0]), g0[0]) + ")");
  }
  if(o.prune) {
    std::string msg = std::string(program) + ": note: --prune " + shortest_decimal(o.prune_factor) + ": ";
    if(std::isfinite(result.prune_threshold))
      msg += plural(n_virtual, "edge", "edges") + " of " + std::to_string(result.edges.size()) +
             (n_virtual == 1 ? " is" : " are") + " at least " + shortest_decimal(result.prune_threshold) +
             " long and virtual";
    else
      msg += "no edges to prune";
    if(n_virtual > 0 && o.format == Format::edges && !o.show_virtual) msg += " (left out; --virtual lists them)";
    progress.message(msg);
  }
}

// The "parameters" of the JSON output: those the graph takes.
template <class FT>
std::vector<std::pair<std::string, std::string>> json_parameters(const Graph_command_line& o,
                                                                 const Real_parameter<FT>& beta,
                                                                 const Real_parameter<FT>& radius)
{
  std::vector<std::pair<std::string, std::string>> p;
  if(o.takes(PG::graph_parameter_beta)) {
    p.emplace_back("beta", shortest_decimal(beta.approximation));
    if(o.exact_input) p.emplace_back("beta_exact", json_string(beta.exact_text));
  }
  if(o.takes(PG::graph_parameter_neighborhood)) p.emplace_back("neighborhood", o.closed ? "\"closed\"" : "\"open\"");
  if(o.takes(PG::graph_parameter_r)) {
    p.emplace_back("r", std::to_string(o.r));
    p.emplace_back("prune", o.prune ? shortest_decimal(o.prune_factor) : std::string("null"));
  }
  if(o.takes(PG::graph_parameter_ellipsoid)) {
    p.emplace_back("k_pca", std::to_string(o.pca_neighbors));
    p.emplace_back("axis_ratio", shortest_decimal(o.axis_ratio));
  }
  if(o.takes(PG::graph_parameter_radius)) {
    p.emplace_back("radius", shortest_decimal(radius.approximation));
    if(o.exact_input) p.emplace_back("radius_exact", json_string(radius.exact_text));
  }
  if(o.takes(PG::graph_parameter_strict)) p.emplace_back("strict", o.strict ? "true" : "false");
  if(o.takes(PG::graph_parameter_k)) {
    p.emplace_back("k", std::to_string(o.k));
    p.emplace_back("kind", o.mutual ? "\"mutual\"" : o.symmetric ? "\"symmetric\"" : "\"directed\"");
  }
  p.emplace_back("duplicates", o.reject_duplicates ? "\"error\"" : "\"merge\"");
  p.emplace_back("exact_input", o.exact_input ? "true" : "false");
  return p;
}

template <class K, int Dim, class Number>
int run_graph(const Graph_command_line& o, Raw_points<Number>& raw, const Real_parameter<typename K::FT>& beta,
              const Real_parameter<typename K::FT>& radius, Progress& progress)
{
  const std::string name = display_name(o.input);
  const std::size_t n = raw.size();

  // Coordinates as doubles for the ply and svg writers.
  std::vector<double> approx;
  const std::vector<double>* coordinates = nullptr;
  bool raw_coordinates_needed = false;
  if(o.format == Format::ply || o.format == Format::svg) {
    if constexpr(std::is_same<Number, double>::value) {
      coordinates = &raw.coordinates;
      raw_coordinates_needed = true;
    } else {
      approx.reserve(raw.coordinates.size());
      for(const Number& x : raw.coordinates) approx.push_back(nearest_double(x));
      coordinates = &approx;
    }
  }

  const Built_graph result = [&] {
    const auto points = make_points<K, Dim>(raw);
    if(!raw_coordinates_needed) std::vector<Number>().swap(raw.coordinates);
    const std::string phase = is_triangulation_based(*o.graph)
                                ? "triangulating and filtering (" + o.graph_name + " graph)"
                                : "computing the " + o.graph_name + " graph";
    try {
      if(o.reject_duplicates) {
        progress.phase("checking for duplicate points");
        reject_duplicates(PG::find_duplicate_groups(points), raw, name);
      }
      progress.phase(phase.c_str());
      return build_graph(points, beta.value, radius.value, o);
    } catch(const PG::Invalid_input& e) {
      // Parameters that the input cannot satisfy (--r, --k larger than the input allows).
      throw Cli_error(name, 0, e.what());
    }
  }();

  std::size_t n_virtual = 0;
  for(unsigned char v : result.is_virtual) n_virtual += (v != 0);
  report_notes(o, result, raw, n_virtual, progress);

  Graph_output out;
  out.graph = o.graph_name;
  out.input = name;
  out.dimension = raw.dimension;
  out.number_of_points = n;
  out.coordinates = coordinates;
  out.edges = &result.edges;
  out.duplicate_groups = &result.duplicate_groups;
  if(result.has_influence) {
    out.is_virtual = &result.is_virtual;
    out.show_virtual = o.show_virtual;
    out.prune_threshold = result.prune_threshold;
    out.radius = &result.radius;
  }
  if(result.has_ellipsoids) {
    out.semi_axes = &result.semi_axes;
    out.axes = &result.axes;
  }
  if(o.graph->result == PG::Graph_result::nearest_neighbor_lists) {
    out.mentions_direction = true;
    out.directed = result.directed;
  }
  out.parameters = json_parameters(o, beta, radius);

  progress.phase("writing");
  write_output(o.output, [&](Writer& w) {
    switch(o.format) {
      case Format::edges: write_edges(w, out, &progress); break;
      case Format::json: write_json(w, out, &progress); break;
      case Format::ply: write_ply(w, out, &progress); break;
      case Format::svg: write_svg(w, out, &progress); break;
    }
  });
  std::string summary = std::to_string(n) + " points, " + std::to_string(result.edges.size()) +
                        (result.directed ? " directed edges" : " edges");
  if(n_virtual > 0) summary += " (" + std::to_string(n_virtual) + " virtual)";
  progress.finish(summary);
  return 0;
}

template <class K, class Number, class Parser>
int run(const Graph_command_line& o, Parser parser, Progress& progress)
{
  typedef typename K::FT FT;
  const auto [beta, radius] = real_parameters<FT, Number>(o, parser);

  const std::string name = display_name(o.input);
  const Dimension_range dims = accepted_dimensions(*o.graph, o.graph_name);

  Raw_points<Number> raw = read_graph_points<Number>(o.input, name, dims, parser, o.exact_input, progress);
  if(o.format == Format::svg && raw.dimension != 2)
    throw Cli_error("--format svg draws 2D points only, and " + name + " has " + std::to_string(raw.dimension) +
                    "D points (use " + (raw.dimension == 3 ? "ply or json)" : "edges or json)"));
  if(o.format == Format::ply && raw.dimension > 3)
    throw Cli_error("--format ply writes 2D or 3D points only, and " + name + " has " + std::to_string(raw.dimension) +
                    "D points (use edges or json)");

  if(raw.dimension == 2) return run_graph<K, 2>(o, raw, beta, radius, progress);
  if(raw.dimension == 3) return run_graph<K, 3>(o, raw, beta, radius, progress);
  if(is_triangulation_based(*o.graph))   // excluded by the reader already
    throw Cli_error("internal error: " + o.graph_name + " graph of " + std::to_string(raw.dimension) + "D points");
  return run_graph<K, 0>(o, raw, beta, radius, progress);
}

} // namespace

bool is_graph_command(std::string_view name) { return PG::find_graph_kind(name) != nullptr; }

int run_graph_command(int argc, char** argv)
{
  const Graph_command_line o = parse_graph_command_line(argc, argv);
  const Thread_limit thread_limit(o.threads);
  Progress progress(program, !o.quiet);
  if(o.exact_input) return run<Exact_kernel, Exact_coordinate>(o, Exact_parser(), progress);
  return run<Inexact_kernel, double>(o, Double_parser(), progress);
}

std::string graph_command_help(std::string_view name)
{
  return graph_help(*PG::find_graph_kind(name), std::string(name));
}

std::string graph_commands_overview() { return graph_overview(); }

} // namespace pg_cli
