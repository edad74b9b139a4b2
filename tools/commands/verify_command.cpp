// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// `proximity_graph verify GRAPH [options] POINTS EDGES`: compares an edge list computed elsewhere
// with the true graph through the library's verify_graph(), and prints each difference with its
// certificate.

#include "commands/verify_command.h"

#include "cli/help.h"
#include "cli_error.h"
#include "commands/graph_command_line.h"
#include "commands/graph_help.h"
#include "commands/graph_numbers.h"
#include "commands/graph_points.h"
#include "input_text.h"
#include "output_file.h"
#include "output_writers.h"
#include "progress.h"
#include "thread_limit.h"

#include <CGAL/Proximity_graphs/graph_kinds.h>
#include <CGAL/Proximity_graphs/verify_graph.h>
#include <CGAL/tags.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace pg_cli {
namespace {

const char* const program = "proximity_graph";

// The candidate: one edge "i j" per line (white space or a comma between the indices); '#' starts
// a comment; blank lines are ignored. Every index must name a point.
std::vector<PG::Edge> read_edges(const std::string& path, std::size_t n)
{
  const std::string name = display_name(path);
  Input_text text(path);
  Line_cursor lines(text.view());
  std::vector<PG::Edge> edges;
  std::string_view s;
  while(lines.next(s)) {
    const std::size_t line = lines.number();
    const std::size_t hash = s.find('#');
    if(hash != std::string_view::npos) s = s.substr(0, hash);
    std::string_view tokens[2];
    std::size_t count = 0, k = 0;
    const auto separator = [](char c) { return c == ' ' || c == '\t' || c == ','; };
    while(k < s.size()) {
      while(k < s.size() && separator(s[k])) ++k;
      const std::size_t b = k;
      while(k < s.size() && !separator(s[k])) ++k;
      if(k > b) {
        if(count < 2) tokens[count] = s.substr(b, k - b);
        ++count;
      }
    }
    if(count == 0) continue;
    if(count != 2)
      throw Cli_error(name, line, "expected an edge 'i j' (two point indices), got " + std::to_string(count) +
                                    (count == 1 ? " value" : " values"));
    std::size_t v[2];
    for(int t = 0; t < 2; ++t) {
      const std::string_view x = tokens[t];
      const auto r = std::from_chars(x.data(), x.data() + x.size(), v[t]);
      if(r.ec != std::errc() || r.ptr != x.data() + x.size())
        throw Cli_error(name, line, internal::quoted_token(std::string(x)) + " is not a point index (an integer >= 0)");
      if(v[t] >= n)
        throw Cli_error(name, line, "point index " + std::string(x) + " out of range (the points are 0 to " +
                                      std::to_string(n - 1) + ")");
    }
    if(v[0] == v[1]) throw Cli_error(name, line, "a self-loop " + std::to_string(v[0]) + " " + std::to_string(v[1]));
    edges.emplace_back(v[0], v[1]);
  }
  return edges;
}

std::string list_text(const std::vector<std::size_t>& v)
{
  std::string s;
  for(std::size_t x : v) s += (s.empty() ? "" : " ") + std::to_string(x);
  return s;
}

// With --exact-values, the exact values of a lune witness's test.
std::string values_text(const PG::Edge_report& r, const Graph_command_line& o)
{
  if(!o.exact_values || r.values.empty()) return "";
  std::string s = r.values.size() == 1 ? " ((v-i).(v-j) = " : " (beta (v-i).(j-i) - |v-i|^2 = ";
  s += r.values[0];
  if(r.values.size() == 2) s += ", beta (v-j).(i-j) - |v-j|^2 = " + r.values[1];
  return s + ")";
}

// The reason of one report, in words and numbers (what `--help` documents).
std::string reason_text(const PG::Edge_report& r, const Graph_command_line& o)
{
  const PG::Graph_kind kind = o.graph->kind;
  const bool lists = o.graph->result == PG::Graph_result::nearest_neighbor_lists && !o.symmetric && !o.mutual;
  const char* region = kind == PG::Graph_kind::gabriel ? "ball" : "lune";
  const char* closed = o.closed ? "closed " : "open ";
  const std::string cmp = o.strict ? " >= " : " > ";
  switch(r.verdict) {
  case PG::Edge_verdict::repeated: return lists ? "at rank " + std::to_string(r.rank) + " again" : "listed again";
  case PG::Edge_verdict::misranked:
    return "rank " + std::to_string(r.rank) + ", true rank " + std::to_string(r.true_rank);
  case PG::Edge_verdict::missing:
    if(lists) return "true rank " + std::to_string(r.true_rank);
    if(kind == PG::Graph_kind::gabriel || kind == PG::Graph_kind::relative_neighborhood ||
       kind == PG::Graph_kind::beta_skeleton)
      return std::string("an edge: no site in its ") + closed + region;
    if(kind == PG::Graph_kind::delaunay_triangulation) return "in every Delaunay triangulation";
    return "an edge";
  case PG::Edge_verdict::extra: break;
  }
  switch(r.reason) {
  case PG::Edge_reason::site_inside:
    return "site " + std::to_string(r.witnesses[0]) + " inside its " + closed + region + values_text(r, o);
  case PG::Edge_reason::site_on_boundary:
    return "site " + std::to_string(r.witnesses[0]) + " on the boundary of its closed " + region + values_text(r, o);
  case PG::Edge_reason::not_delaunay: {
    std::string s = "no empty sphere: sites " + list_text(r.witnesses) + " weights";
    for(const std::string& w : r.weights) s += " " + w;
    return s + " lift below the segment at t = " + r.segment_parameter;
  }
  case PG::Edge_reason::beyond_radii:
    return "length " + shortest_decimal(r.length) + cmp + shortest_decimal(r.radius_i) + " + " + shortest_decimal(r.radius_j) +
           (kind == PG::Graph_kind::ellipsoidal_sphere_of_influence ? " (radii of the ellipsoids toward each other)"
                                                                     : " (radii of influence)");
  case PG::Edge_reason::beyond_radius: return "length " + shortest_decimal(r.length) + cmp + shortest_decimal(r.radius_i) + " (R)";
  case PG::Edge_reason::virtual_edge:
    return "virtual: length " + shortest_decimal(r.length) + " >= " + shortest_decimal(r.radius_i) + " (prune threshold)";
  case PG::Edge_reason::not_nearest:
    if(lists && kind == PG::Graph_kind::k_nearest_neighbors)
      return "rank " + std::to_string(r.rank) + ", true rank " + std::to_string(r.true_rank) + " (nearer: " +
             list_text(r.witnesses) + ")";
    if(lists) return "rank " + std::to_string(r.rank) + ", not chosen (chosen: " + list_text(r.witnesses) + ")";
    if(kind == PG::Graph_kind::k_nearest_neighbors)
      return "rank " + std::to_string(r.true_rank) + " from " + std::to_string(r.i) + ", rank " +
             std::to_string(r.reverse_rank) + " from " + std::to_string(r.j) + " (K = " + std::to_string(o.k) + ")";
    return "not among the chosen neighbours of either";
  case PG::Edge_reason::duplicate_point: {
    std::string s;
    for(std::size_t w : r.witnesses) s += (s.empty() ? "" : "; ") + std::string("stands for ") + std::to_string(w);
    return "duplicate point: the graph uses the lowest index of coincident points (" + s + ")";
  }
  case PG::Edge_reason::in_no_minimum_tree:
    return "length " + shortest_decimal(r.length) + " > " + shortest_decimal(r.radius_i) + " of " + list_text(r.witnesses) +
           ", the longest edge of the minimum tree's path between its ends: in no minimum tree";
  case PG::Edge_reason::heavier_edge:
    return "length " + shortest_decimal(r.length) + " > " + shortest_decimal(r.radius_i) + " of " + list_text(r.witnesses) +
           ", an edge of the minimum tree that replaces it";
  case PG::Edge_reason::closes_cycle: return "closes a cycle of the edges before it";
  case PG::Edge_reason::in_graph: break;
  }
  return "";
}

void write_text(Writer& w, const std::vector<PG::Edge_report>& reports, const Graph_command_line& o)
{
  for(const PG::Edge_report& r : reports)
    w << PG::edge_verdict_name(r.verdict) << ' ' << r.i << ' ' << r.j << ' ' << reason_text(r, o) << '\n';
}

void write_json_report(Writer& w, const PG::Edge_report& r)
{
  w << "    {\"verdict\": \"" << PG::edge_verdict_name(r.verdict) << "\", \"i\": " << r.i << ", \"j\": " << r.j;
  if(r.verdict == PG::Edge_verdict::extra) w << ", \"reason\": \"" << PG::edge_reason_name(r.reason) << '"';
  if(!r.witnesses.empty()) {
    w << ", \"witnesses\": [";
    for(std::size_t k = 0; k < r.witnesses.size(); ++k) w << (k == 0 ? "" : ", ") << r.witnesses[k];
    w << ']';
  }
  if(!r.values.empty()) {
    w << ", \"values\": [";
    for(std::size_t k = 0; k < r.values.size(); ++k) w << (k == 0 ? "" : ", ") << json_string(r.values[k]);
    w << ']';
  }
  if(!r.weights.empty()) {
    w << ", \"weights\": [";
    for(std::size_t k = 0; k < r.weights.size(); ++k) w << (k == 0 ? "" : ", ") << json_string(r.weights[k]);
    w << "], \"t\": " << json_string(r.segment_parameter);
  }
  const auto number = [&](const char* key, double v) {
    if(std::isfinite(v)) w << ", \"" << key << "\": " << v;
  };
  number("length", r.length);
  number("radius_i", r.radius_i);
  number("radius_j", r.radius_j);
  if(r.rank != 0) w << ", \"rank\": " << r.rank;
  if(r.true_rank != 0) w << ", \"true_rank\": " << r.true_rank;
  if(r.reverse_rank != 0) w << ", \"reverse_rank\": " << r.reverse_rank;
  w << '}';
}

void write_json(Writer& w, const std::vector<PG::Edge_report>& reports, const PG::Verification_summary& s,
                const Graph_command_line& o, std::size_t n)
{
  w << "{\n  \"graph\": " << json_string(o.graph_name) << ",\n  \"points\": " << json_string(display_name(o.input))
    << ",\n  \"edges\": " << json_string(display_name(o.edges_input)) << ",\n  \"number_of_points\": " << n
    << ",\n  \"equal\": " << (s.equal ? "true" : "false") << ",\n  \"candidate_edges\": " << s.candidate_edges
    << ",\n  \"true_edges\": " << s.true_edges << ",\n  \"missing\": " << s.missing << ",\n  \"extra\": " << s.extra
    << ",\n  \"repeated\": " << s.repeated << ",\n  \"misranked\": " << s.misranked;
  if(o.graph->kind == PG::Graph_kind::minimum_spanning_tree) w << ",\n  \"components\": " << s.components;
  w << ",\n  \"differences\": [";
  for(std::size_t k = 0; k < reports.size(); ++k) {
    w << (k == 0 ? "\n" : ",\n");
    write_json_report(w, reports[k]);
  }
  w << (reports.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

template <class K, int Dim, class Number>
int run_verify(const Graph_command_line& o, const Raw_points<Number>& raw, const Real_parameter<typename K::FT>& beta,
               const Real_parameter<typename K::FT>& radius, Progress& progress)
{
  const std::size_t n = raw.size();
  const std::vector<PG::Edge> candidate = read_edges(o.edges_input, n);
  const auto points = make_points<K, Dim>(raw);
  const PG::Graph_arguments<typename K::FT> a = graph_arguments(o, beta.value, radius.value);
  const auto np = duplicates_parameter(o);
  progress.phase(("verifying the " + o.graph_name + " graph").c_str());
  std::vector<PG::Edge_report> reports;
  PG::Verification_summary s;
  try {
    s = PG::verify_graph<CGAL::Parallel_if_available_tag>(o.graph->kind, points, a, candidate,
                                                          std::back_inserter(reports), np);
  } catch(const PG::Invalid_input& e) {
    throw Cli_error(display_name(o.input), 0, e.what());
  }
  progress.phase("writing");
  write_output(o.output, [&](Writer& w) {
    if(o.format == Format::json) write_json(w, reports, s, o, n);
    else write_text(w, reports, o);
  });
  progress.stop();
  std::string summary = "candidate " + std::to_string(s.candidate_edges) + " edges, true graph " +
                        std::to_string(s.true_edges) + ": " + std::to_string(s.missing) + " missing, " +
                        std::to_string(s.extra) + " extra, " + std::to_string(s.repeated) + " repeated";
  if(s.misranked != 0) summary += ", " + std::to_string(s.misranked) + " misranked";
  if(o.graph->kind == PG::Graph_kind::minimum_spanning_tree && s.components > 1)
    summary += "; " + std::to_string(s.components) + " components";
  summary += s.equal ? ": equal" : ": differs";
  if(!o.quiet) std::fprintf(stderr, "%s: verify %s: %s\n", program, o.graph_name.c_str(), summary.c_str());
  return s.equal ? 0 : 1;
}

template <class K, class Number, class Parser>
int run(const Graph_command_line& o, Parser parser, Progress& progress)
{
  typedef typename K::FT FT;
  const std::pair<Real_parameter<FT>, Real_parameter<FT>> reals = real_parameters<FT, Number>(o, parser);
  const std::string name = display_name(o.input);
  const Dimension_range dims = accepted_dimensions(*o.graph, o.graph_name);
  const Raw_points<Number> raw = read_graph_points<Number>(o.input, name, dims, parser, o.exact_input, progress);
  if(raw.dimension == 2) return run_verify<K, 2>(o, raw, reals.first, reals.second, progress);
  if(raw.dimension == 3) return run_verify<K, 3>(o, raw, reals.first, reals.second, progress);
  return run_verify<K, 0>(o, raw, reals.first, reals.second, progress);
}

} // namespace

bool is_verify_command(std::string_view name) { return name == "verify"; }

int run_verify_command(int argc, char** argv)
{
  const Graph_command_line o = parse_graph_command_line(argc, argv, true);
  const Thread_limit thread_limit(o.threads);
  Progress progress(program, !o.quiet);
  if(o.exact_input) return run<Exact_kernel, Exact_coordinate>(o, Exact_parser(), progress);
  return run<Inexact_kernel, double>(o, Double_parser(), progress);
}

std::string verify_command_overview()
{
  std::string h = "Checking: proximity_graph verify GRAPH [options] POINTS EDGES\n";
  append_help_entry(h, "verify", "the differences between an edge list and the true\ngraph, each with a certificate");
  return h;
}

std::string verify_command_help()
{
  std::string h =
    "Usage: proximity_graph verify GRAPH [options] POINTS EDGES\n"
    "\n"
    "Compares EDGES, the edges of GRAPH on POINTS computed by another program, with\n"
    "the true graph (built exactly by this one), and prints one line per difference\n"
    "with the reason, 'VERDICT i j REASON', i < j, ascending:\n";
  append_help_entry(h, "missing i j", "in the true graph, not in EDGES");
  append_help_entry(h, "extra i j REASON",
                    "in EDGES, not in the true graph, with a certificate:\n"
                    "gabriel, rng, beta: the site of lowest index inside\n"
                    "(--closed: or on) the ball or lune; delaunay: at\n"
                    "most d+1 sites whose lifted convex combination, with\n"
                    "the exact weights shown, lies below the lifted\n"
                    "segment at t; sig, rsig, esig, udg: the length and\n"
                    "the radii (or R) it exceeds, or that the edge is\n"
                    "virtual (--prune); knn: its rank and true rank and\n"
                    "the nearer sites; mst: the shorter edge of the\n"
                    "minimum tree that shows it is in no minimum tree or\n"
                    "can replace it, or that it closes a cycle; any\n"
                    "graph: a duplicate point where the graph uses the\n"
                    "lowest index of coincident points");
  append_help_entry(h, "repeated i j", "listed more than once");
  append_help_entry(h, "misranked i j", "knn, ncn lists: j at another place in the list of i");
  h += "\n"
       "GRAPH is any graph of the program, with its options. delaunay-triangulation\n"
       "compares EDGES with the Delaunay graph: an edge outside it is extra, and an\n"
       "edge is missing only if every Delaunay triangulation has it. mst accepts any\n"
       "minimum spanning tree (ties allow several). knn and ncn without --symmetric\n"
       "or --mutual compare the directed lists: the lines 'i j' of each i in the\n"
       "order of its list, as 'proximity_graph knn' writes them.\n"
       "\n"
       "EDGES: one edge 'i j' per line (0-based indices of POINTS, any order and\n"
       "orientation; white space or a comma between them); '#' starts a comment.\n"
       "POINTS: as for the graph commands.\n"
       "\nOptions:\n";
  append_option_help(h, verify_command_options());
  append_help_option(h);
  h += "\nA summary goes to stderr. Exit status: 0 when EDGES is the true graph, 1 when\n"
       "it differs, 2 on error ('FILE:LINE: message' on stderr, nothing written).\n"
       "\nExample:\n  proximity_graph verify gabriel points.txt their_edges.txt\n";
  return h;
}

} // namespace pg_cli
