// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// proximity_graph: computes a proximity graph of a 2D or 3D point set.
//
//   proximity_graph GRAPH [options] INPUT
//
// Run `proximity_graph --help` for the graphs, the input format and the options. Errors are
// reported on standard error as "INPUT:LINE: message" (or "proximity_graph: message" when no
// line applies) with exit status 2.
//
// Adding a graph: add an entry to Graph_kind and to graph_table(), and a case to build_graph().

#include "cli_error.h"
#include "number_parsing.h"
#include "output_writers.h"
#include "point_reader.h"
#include "progress.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/proximity_graphs.h>
#include <CGAL/tags.h>

#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <new>
#include <numeric>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace PG = CGAL::Proximity_graphs;

namespace pg_cli {

const char* const program = "proximity_graph";
const char* const version = "0.1.0";

// ---------------------------------------------------------------------------------------------
// The graphs

enum class Graph_kind { delaunay, delaunay_triangulation, gabriel, rng, beta, mst };

struct Graph_info
{
  Graph_kind kind;
  const char* name;
  const char* help;          // for --help, may span lines (indented by the printer)
  bool uses_beta;            // --beta B is required
  bool uses_neighborhood;    // --closed applies
  int min_dimension;
  int max_dimension;
};

inline const std::vector<Graph_info>& graph_table()
{
  static const std::vector<Graph_info> table = {
    {Graph_kind::delaunay, "delaunay",
     "Delaunay graph, by the empty-sphere definition: pq is an edge iff some\n"
     "circle (sphere in 3D) through p and q has no input point inside. Unique;\n"
     "when several points are co-circular (co-spherical) all pairs of a\n"
     "Delaunay cell are edges, e.g. both diagonals of a square.",
     false, false, 2, 3},
    {Graph_kind::delaunay_triangulation, "delaunay-triangulation",
     "edges of one Delaunay triangulation (the one CGAL builds, with its\n"
     "symbolic perturbation on co-circular / co-spherical points).",
     false, false, 2, 3},
    {Graph_kind::gabriel, "gabriel",
     "Gabriel graph: pq is an edge iff no other point lies inside the ball\n"
     "with diameter pq (with --closed: inside or on its boundary).",
     false, true, 2, 3},
    {Graph_kind::rng, "rng",
     "relative neighborhood graph: pq is an edge iff no point v has\n"
     "d(p,v) < d(p,q) and d(q,v) < d(p,q) (with --closed: <= in both).",
     false, true, 2, 3},
    {Graph_kind::beta, "beta",
     "lune-based beta-skeleton for beta >= 1 (needs --beta B): pq is an edge\n"
     "iff no point lies inside the intersection of the two balls of radius\n"
     "B*d(p,q)/2 centred at (1-B/2)p + (B/2)q and (B/2)p + (1-B/2)q (with\n"
     "--closed: inside or on its boundary). B = 1 gives the Gabriel graph,\n"
     "B = 2 the relative neighborhood graph.",
     true, true, 2, 3},
    {Graph_kind::mst, "mst",
     "Euclidean minimum spanning tree; among edges of equal length the one\n"
     "with the smaller index pair (i, j) is preferred, so the tree is unique.",
     false, false, 2, 3},
  };
  return table;
}

inline const Graph_info* find_graph(std::string_view name)
{
  for(const Graph_info& g : graph_table())
    if(name == g.name)
      return &g;
  return nullptr;
}

inline std::string graph_names(const char* separator)
{
  std::string r;
  for(const Graph_info& g : graph_table())
    r += (r.empty() ? "" : separator) + std::string(g.name);
  return r;
}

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

// ---------------------------------------------------------------------------------------------
// Command line

enum class Format { edges, ply, svg, json };

struct Options
{
  const Graph_info* graph = nullptr;
  std::string input;
  bool have_beta = false;
  std::string beta_text;
  bool closed = false;
  bool exact_input = false;
  bool reject_duplicates = false;
  bool have_format = false;
  Format format = Format::edges;
  std::string output;   // empty: standard output
  bool quiet = false;
  bool help = false;
  bool version = false;
};

inline const char* format_name(Format f)
{
  switch(f) {
    case Format::edges: return "edges";
    case Format::ply: return "ply";
    case Format::svg: return "svg";
    case Format::json: return "json";
  }
  return "edges";
}

inline void print_help(std::FILE* out)
{
  std::string h;
  h += "Usage: proximity_graph GRAPH [options] INPUT\n"
       "\n"
       "Computes a proximity graph of a set of 2D or 3D points and writes its edges.\n"
       "All decisions are exact with respect to the input coordinates.\n"
       "\n"
       "GRAPH is one of:\n";
  for(const Graph_info& g : graph_table()) {
    std::string name = std::string("  ") + g.name;
    std::string text = g.help;
    std::size_t start = 0;
    bool first = true;
    while(start <= text.size()) {
      std::size_t nl = text.find('\n', start);
      if(nl == std::string::npos) nl = text.size();
      std::string line = text.substr(start, nl - start);
      if(first) {
        if(name.size() < 26) {
          h += name + std::string(26 - name.size(), ' ') + line + "\n";
        } else {
          h += name + "\n" + std::string(26, ' ') + line + "\n";
        }
        first = false;
      } else {
        h += std::string(26, ' ') + line + "\n";
      }
      start = nl + 1;
    }
  }
  h += "\n"
       "INPUT is a text file with one point per line: 2 or 3 coordinates separated\n"
       "by white space (the first point fixes the dimension; every point must have\n"
       "as many coordinates). '#' starts a comment that runs to the end of the line;\n"
       "blank lines are ignored. Coordinates are decimal numbers such as 3, -0.25 or\n"
       "1.5e-3, each read as the nearest double (see --exact-input). '-' reads the\n"
       "points from standard input (write -- before a file name that starts with\n"
       "'-'). Files whose name ends in .ply or .off are read as 3D points with\n"
       "CGAL's readers.\n"
       "Exactly coincident points are one site (see --duplicates).\n"
       "\n"
       "Options:\n"
       "  --beta B                the beta of the beta graph, a number >= 1 (required\n"
       "                          for beta; a fraction such as 4/3 with --exact-input)\n"
       "  --closed                use closed neighborhoods: a point on the boundary of\n"
       "                          the ball or lune of pq also removes the edge pq\n"
       "                          (gabriel, rng, beta; default: open neighborhoods)\n"
       "  --exact-input           read every coordinate exactly, as a rational number:\n"
       "                          0.1 is 1/10, and fractions such as 1/3 are allowed;\n"
       "                          computes with exact rational arithmetic (slower)\n"
       "  --duplicates merge|error\n"
       "                          merge (default): coincident points are one site,\n"
       "                          represented in the edges by the lowest index, and the\n"
       "                          number of merged groups is reported on stderr;\n"
       "                          error: coincident points are an error\n"
       "  --format edges|ply|svg|json\n"
       "                          output format (default: edges, or from the extension\n"
       "                          .ply, .svg or .json of the -o file):\n"
       "                            edges  one edge 'i j' per line, 0-based input\n"
       "                                   indices, i < j, sorted ascending\n"
       "                            json   graph, dimension, number of points,\n"
       "                                   parameters, edges, duplicate groups\n"
       "                            ply    ASCII PLY with vertex and edge elements\n"
       "                                   (z = 0 for 2D input)\n"
       "                            svg    drawing of the points and edges (2D only)\n"
       "  -o, --output FILE       write to FILE instead of standard output ('-'); FILE\n"
       "                          is replaced only when the output is complete\n"
       "  -q, --quiet             no notes or progress on stderr (errors are still shown)\n"
       "  -h, --help              show this help and exit\n"
       "      --version           show the version and exit\n"
       "\n"
       "When stderr is a terminal, runs longer than a second show their progress.\n"
       "\n"
       "Exit status: 0 on success, 2 on error. Errors are reported on stderr as\n"
       "'INPUT:LINE: message', or 'proximity_graph: message' when no line applies.\n"
       "\n"
       "Examples:\n"
       "  proximity_graph gabriel points.txt\n"
       "  proximity_graph beta --beta 1.5 --closed -o skeleton.svg points.txt\n"
       "  proximity_graph mst --format json - < points.txt\n";
  std::fputs(h.c_str(), out);
}

inline bool parse_format(std::string_view s, Format& f)
{
  if(s == "edges") f = Format::edges;
  else if(s == "ply") f = Format::ply;
  else if(s == "svg") f = Format::svg;
  else if(s == "json") f = Format::json;
  else return false;
  return true;
}

inline Options parse_command_line(int argc, char** argv)
{
  Options o;
  std::vector<std::string> positional;
  bool options_done = false;
  std::string graph_name;

  // --help wins over any other problem on the command line.
  for(int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    if(a == "--")
      break;
    if(a == "--help" || a == "-h") {
      o.help = true;
      return o;
    }
    if(a == "--version") {
      o.version = true;
      return o;
    }
  }

  for(int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if(options_done || arg == "-" || arg.empty() || arg[0] != '-') {
      positional.push_back(arg);
      continue;
    }
    if(arg == "--") {
      options_done = true;
      continue;
    }

    std::string name = arg;
    std::string value;
    bool has_value = false;
    if(arg.compare(0, 2, "--") == 0) {
      const std::size_t eq = arg.find('=');
      if(eq != std::string::npos) {
        name = arg.substr(0, eq);
        value = arg.substr(eq + 1);
        has_value = true;
      }
    } else if(arg.size() > 2 && arg.compare(0, 2, "-o") == 0) {
      name = "-o";
      value = arg.substr(2);
      has_value = true;
    }
    if(name == "--output") name = "-o";
    if(name == "-q") name = "--quiet";

    const bool takes_value = (name == "--beta" || name == "--duplicates" || name == "--format" || name == "-o");
    const bool is_flag = (name == "--closed" || name == "--exact-input" || name == "--quiet");
    if(!takes_value && !is_flag) {
      // A graph option from a later version of the interface, or a typo.
      throw Cli_error("unknown option '" + arg + "' (see --help)");
    }
    const std::string shown = (name == "-o") ? std::string(arg.compare(0, 2, "--") == 0 ? "--output" : "-o") : name;
    if(is_flag && has_value)
      throw Cli_error("option '" + shown + "' takes no argument");
    if(takes_value && !has_value) {
      if(i + 1 >= argc)
        throw Cli_error("option '" + shown + "' requires an argument");
      const std::string next = argv[i + 1];
      if(next.size() > 2 && next.compare(0, 2, "--") == 0)
        throw Cli_error("option '" + shown + "' requires an argument (found option '" + next + "')");
      value = next;
      ++i;
    }
    if(takes_value && value.empty())
      throw Cli_error("option '" + shown + "' requires a non-empty argument");

    if(name == "--beta") {
      o.have_beta = true;
      o.beta_text = value;
    } else if(name == "--duplicates") {
      if(value == "merge") o.reject_duplicates = false;
      else if(value == "error") o.reject_duplicates = true;
      else throw Cli_error("invalid argument '" + value + "' for --duplicates (use merge or error)");
    } else if(name == "--format") {
      if(!parse_format(value, o.format))
        throw Cli_error("invalid argument '" + value + "' for --format (use edges, ply, svg or json)");
      o.have_format = true;
    } else if(name == "-o") {
      o.output = value;
    } else if(name == "--closed") {
      o.closed = true;
    } else if(name == "--exact-input") {
      o.exact_input = true;
    } else if(name == "--quiet") {
      o.quiet = true;
    }
  }

  if(positional.empty())
    throw Cli_error("missing GRAPH and INPUT (usage: proximity_graph GRAPH [options] INPUT; see --help)");
  graph_name = positional[0];
  o.graph = find_graph(graph_name);
  if(o.graph == nullptr) {
    std::string msg = "unknown graph '" + graph_name + "'";
    const Graph_info* best = nullptr;
    std::size_t best_d = 3;
    for(const Graph_info& g : graph_table()) {
      const std::size_t d = edit_distance(graph_name, g.name);
      if(d < best_d) { best_d = d; best = &g; }
    }
    if(best != nullptr)
      msg += "; did you mean '" + std::string(best->name) + "'?";
    else
      msg += " (available: " + graph_names(", ") + ")";
    throw Cli_error(msg);
  }
  if(positional.size() < 2)
    throw Cli_error("missing INPUT (a file name, or '-' for standard input)");
  if(positional.size() > 2)
    throw Cli_error("unexpected argument '" + positional[2] + "' (only one INPUT is read)");
  o.input = positional[1];

  if(o.output == "-")
    o.output.clear();
  if(!o.have_format && !o.output.empty()) {
    if(has_extension(o.output, ".svg")) o.format = Format::svg;
    else if(has_extension(o.output, ".json")) o.format = Format::json;
    else if(has_extension(o.output, ".ply")) o.format = Format::ply;
  }

  if(o.graph->uses_beta && !o.have_beta)
    throw Cli_error(std::string("the ") + o.graph->name + " graph needs --beta B (a number >= 1)");
  if(!o.graph->uses_beta && o.have_beta)
    throw Cli_error(std::string("option '--beta' does not apply to the ") + o.graph->name + " graph");
  if(!o.graph->uses_neighborhood && o.closed) {
    std::string users;
    for(const Graph_info& g : graph_table())
      if(g.uses_neighborhood)
        users += (users.empty() ? "" : ", ") + std::string(g.name);
    throw Cli_error(std::string("option '--closed' does not apply to the ") + o.graph->name +
                    " graph (it applies to " + users + ")");
  }
  return o;
}

// ---------------------------------------------------------------------------------------------
// Numbers

typedef CGAL::Exact_predicates_inexact_constructions_kernel Inexact_kernel;
typedef CGAL::Exact_predicates_exact_constructions_kernel Exact_kernel;
typedef Exact_kernel::FT Exact_FT;

inline std::string token_hint(std::string_view token, Parse_status st, bool exact)
{
  if(st != Parse_status::not_a_number)
    return std::string();
  if(!exact && token.find('/') != std::string_view::npos)
    return " (fractions need --exact-input)";
  if(token.find(',') != std::string_view::npos)
    return " (separate coordinates with spaces or tabs; the decimal separator is '.')";
  return std::string();
}

struct Double_parser
{
  Parse_status operator()(std::string_view t, double& v) const { return parse_double(t, v); }
};

// A coordinate read with --exact-input: its exact value, and the nearest double for the writers.
struct Exact_coordinate
{
  Exact_FT value;
  double nearest = 0.0;

  Exact_coordinate() = default;
  explicit Exact_coordinate(double d) : value(d), nearest(d) {}

  friend bool operator<(const Exact_coordinate& a, const Exact_coordinate& b) { return a.value < b.value; }
  friend bool operator==(const Exact_coordinate& a, const Exact_coordinate& b) { return a.value == b.value; }
};

inline double value_of(double x) { return x; }
inline const Exact_FT& value_of(const Exact_coordinate& x) { return x.value; }
inline double nearest_double(double x) { return x; }
inline double nearest_double(const Exact_coordinate& x) { return x.nearest; }

struct Exact_parser
{
  Parse_status operator()(std::string_view t, Exact_coordinate& v) const
  {
    Rational r;
    const Parse_status st = parse_rational(t, r);
    if(st != Parse_status::ok)
      return st;
    double d;
    if(r.to_exact_double(d)) {
      v = Exact_coordinate(d);   // the common case (integers, binary fractions): cheap and exact
    } else {
      v.value = Exact_FT(Exact_FT::ET(r.get()));
      v.nearest = r.to_nearest_double();
    }
    return Parse_status::ok;
  }
};

template <class FT>
struct Beta
{
  FT value;
  double approximation;
  std::string exact_text;   // canonical p/q in exact mode
};

template <class FT, class Number, class Parser>
Beta<FT> parse_beta(const std::string& text, bool exact, Parser parse)
{
  Beta<FT> b;
  Number v;
  const Parse_status st = parse(text, v);
  b.value = value_of(v);
  if(st != Parse_status::ok)
    throw Cli_error("--beta " + internal::quoted_token(text) + " " + parse_status_message(st) +
                    token_hint(text, st, exact));
  if(!(b.value >= FT(1)))
    throw Cli_error("--beta must be at least 1, got " + internal::quoted_token(text));
  b.approximation = nearest_double(v);
  if(exact) {
    Rational r;
    parse_rational(text, r);
    b.exact_text = r.to_string();
  }
  return b;
}

// ---------------------------------------------------------------------------------------------
// Running a graph

template <class Point, class FT, class NamedParameters>
PG::Edge_list build_graph(Graph_kind kind, const std::vector<Point>& points, const FT& beta,
                          const NamedParameters& np)
{
  typedef CGAL::Parallel_if_available_tag Tag;
  switch(kind) {
    case Graph_kind::delaunay: return PG::make_delaunay_graph<Tag>(points, np);
    case Graph_kind::delaunay_triangulation: return PG::make_delaunay_triangulation_edges<Tag>(points, np);
    case Graph_kind::gabriel: return PG::make_gabriel_graph<Tag>(points, np);
    case Graph_kind::rng: return PG::make_relative_neighborhood_graph<Tag>(points, np);
    case Graph_kind::beta: return PG::make_beta_skeleton<Tag>(points, beta, np);
    case Graph_kind::mst: return PG::make_euclidean_minimum_spanning_tree<Tag>(points, np);
  }
  throw Cli_error("internal error: graph not handled");
}

inline auto named_parameters(const Options& o)
{
  return PG::parameters::neighborhood(o.closed ? PG::Neighborhood::closed : PG::Neighborhood::open)
           .duplicates(o.reject_duplicates ? PG::Duplicates_policy::reject : PG::Duplicates_policy::merge);
}

inline std::string where(std::size_t line, std::size_t index)
{
  if(line > 0)
    return "line " + std::to_string(line);
  return "point " + std::to_string(index) + " (0-based)";
}

// With --duplicates error: reports the first coincident pair with the lines involved.
template <class Number>
void check_no_duplicates(const Raw_points<Number>& raw, const std::string& name)
{
  const std::size_t n = raw.size();
  const std::size_t d = std::size_t(raw.dimension);
  const auto& c = raw.coordinates;
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  auto less = [&](std::size_t a, std::size_t b) {
    for(std::size_t k = 0; k < d; ++k) {
      if(c[a * d + k] < c[b * d + k]) return true;
      if(c[b * d + k] < c[a * d + k]) return false;
    }
    return a < b;
  };
  auto equal = [&](std::size_t a, std::size_t b) {
    for(std::size_t k = 0; k < d; ++k)
      if(!(c[a * d + k] == c[b * d + k])) return false;
    return true;
  };
  std::sort(order.begin(), order.end(), less);
  std::size_t groups = 0, extra = 0;
  std::size_t first_dup = n, first_orig = n;   // the duplicate with the lowest index, and its original
  std::size_t group_start = 0;   // position in `order` of the lowest index of the current group
  for(std::size_t i = 1; i < n; ++i) {
    if(!equal(order[i - 1], order[i])) {
      group_start = i;
      continue;
    }
    ++extra;
    if(group_start == i - 1) ++groups;
    if(first_dup == n || order[i] < first_dup) {
      first_dup = order[i];
      first_orig = order[group_start];
    }
  }
  if(extra == 0)
    return;
  std::string msg = "duplicate point: same coordinates as " + where(raw.line_of(first_orig), first_orig);
  if(extra > 1)
    msg += " (" + std::to_string(extra) + " duplicates in " + std::to_string(groups) +
           (groups == 1 ? " group" : " groups") + " in total)";
  msg += "; use --duplicates merge to merge them";
  throw Cli_error(name, raw.line_of(first_dup), raw.line_of(first_dup) > 0 ? msg
                  : "point " + std::to_string(first_dup) + " (0-based): " + msg);
}

template <class K, int Dim> struct Point_type;
template <class K> struct Point_type<K, 2> { typedef typename K::Point_2 type; };
template <class K> struct Point_type<K, 3> { typedef typename K::Point_3 type; };


template <class K, int Dim, class Number>
int run_graph(const Options& o, Raw_points<Number>& raw, const Beta<typename K::FT>& beta,
              Progress& progress)
{
  typedef typename Point_type<K, Dim>::type Point;
  const std::string name = display_name(o.input);
  const std::size_t n = raw.size();

  if(o.reject_duplicates) {
    progress.phase("checking for duplicate points");
    check_no_duplicates(raw, name);
  }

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
      for(const Number& x : raw.coordinates)
        approx.push_back(nearest_double(x));
      coordinates = &approx;
    }
  }

  PG::Edge_list result;
  {
    std::vector<Point> points;
    points.reserve(n);
    const auto& c = raw.coordinates;
    for(std::size_t i = 0; i < n; ++i) {
      if constexpr(Dim == 2)
        points.emplace_back(value_of(c[2 * i]), value_of(c[2 * i + 1]));
      else
        points.emplace_back(value_of(c[3 * i]), value_of(c[3 * i + 1]), value_of(c[3 * i + 2]));
    }
    if(!raw_coordinates_needed)
      std::vector<Number>().swap(raw.coordinates);
    const std::string phase = std::string("triangulating and filtering (") + o.graph->name + " graph)";
    progress.phase(phase.c_str());
    result = build_graph(o.graph->kind, points, beta.value, named_parameters(o));
  }

  // Notes on stderr.
  if(!result.duplicate_groups.empty() && !o.quiet) {
    std::size_t extra = 0;
    for(const auto& g : result.duplicate_groups)
      extra += g.size() - 1;
    const auto& g0 = result.duplicate_groups.front();
    std::string msg = std::string(program) + ": note: merged " + std::to_string(result.duplicate_groups.size()) +
                      (result.duplicate_groups.size() == 1 ? " group" : " groups") + " of duplicate points (" +
                      std::to_string(extra) + (extra == 1 ? " point coincides" : " points coincide") +
                      " with an earlier one; first: " +
                      where(raw.line_of(g0[1]), g0[1]) + " repeats " + where(raw.line_of(g0[0]), g0[0]) + ")";
    progress.message(msg);
  }

  Graph_output out;
  out.graph = o.graph->name;
  out.input = name;
  out.dimension = Dim;
  out.number_of_points = n;
  out.coordinates = coordinates;
  out.edges = &result.edges;
  out.duplicate_groups = &result.duplicate_groups;
  if(o.graph->uses_beta) {
    std::string v;
    {
      char buf[64];
      auto r = std::to_chars(buf, buf + sizeof(buf), beta.approximation);
      v.assign(buf, r.ptr);
    }
    out.parameters.emplace_back("beta", v);
    if(o.exact_input)
      out.parameters.emplace_back("beta_exact", json_string(beta.exact_text));
  }
  if(o.graph->uses_neighborhood)
    out.parameters.emplace_back("neighborhood", o.closed ? "\"closed\"" : "\"open\"");
  out.parameters.emplace_back("duplicates", o.reject_duplicates ? "\"error\"" : "\"merge\"");
  out.parameters.emplace_back("exact_input", o.exact_input ? "true" : "false");

  progress.phase("writing");
  {
    std::unique_ptr<Output_file> file;
    if(!o.output.empty())
      file.reset(new Output_file(o.output));
    Writer w(file ? file->fd() : STDOUT_FILENO, file ? file->name() : std::string("standard output"));
    switch(o.format) {
      case Format::edges: write_edges(w, out, &progress); break;
      case Format::json: write_json(w, out, &progress); break;
      case Format::ply: write_ply(w, out, &progress); break;
      case Format::svg: write_svg(w, out, &progress); break;
    }
    w.flush();
    if(file)
      file->commit();
  }
  progress.finish(std::to_string(n) + " points, " + std::to_string(result.edges.size()) + " edges");
  return 0;
}

template <class K, class Number, class Parser>
int run(const Options& o, Parser parser, Progress& progress)
{
  const Beta<typename K::FT> beta =
    o.have_beta ? parse_beta<typename K::FT, Number>(o.beta_text, o.exact_input, parser)
                : Beta<typename K::FT>{typename K::FT(2), 2.0, "2"};

  const std::string name = display_name(o.input);
  Dimension_range dims;
  dims.min = o.graph->min_dimension;
  dims.max = o.graph->max_dimension;
  dims.graph = std::string("the ") + o.graph->name + " graph";

  progress.phase(("reading " + name).c_str());
  Raw_points<Number> raw;
  if(is_mesh_file(o.input)) {
    Raw_points<double> mesh = read_mesh_points(o.input);
    raw.dimension = mesh.dimension;
    raw.coordinates.reserve(mesh.coordinates.size());
    for(double x : mesh.coordinates)
      raw.coordinates.push_back(Number(x));
  } else {
    Input_text text(o.input, &progress);
    raw = parse_point_text<Number>(text.view(), name, dims, parser,
                                   [&](std::string_view t, Parse_status st) { return token_hint(t, st, o.exact_input); },
                                   &progress);
  }
  if(raw.dimension < dims.min || raw.dimension > dims.max)
    throw Cli_error(name, 0, std::to_string(raw.dimension) + "D points, but " + dims.graph +
                               " needs 2D or 3D points");
  if(o.format == Format::svg && raw.dimension != 2)
    throw Cli_error("--format svg draws 2D points only, and " + name + " has " +
                    std::to_string(raw.dimension) + "D points (use ply or json)");

  if(raw.dimension == 2)
    return run_graph<K, 2>(o, raw, beta, progress);
  return run_graph<K, 3>(o, raw, beta, progress);
}

inline int main_impl(int argc, char** argv)
{
  Options o = parse_command_line(argc, argv);
  if(o.help) {
    print_help(stdout);
    return std::fflush(stdout) == 0 ? 0 : 2;
  }
  if(o.version) {
    std::printf("%s %s\n", program, version);
    return 0;
  }
  Progress progress(program, !o.quiet);
  if(o.exact_input)
    return run<Exact_kernel, Exact_coordinate>(o, Exact_parser(), progress);
  return run<Inexact_kernel, double>(o, Double_parser(), progress);
}

} // namespace pg_cli

int main(int argc, char** argv)
{
  using namespace pg_cli;
#ifdef __GLIBC__
  // One large computation per process: keep freed memory in the heap for the next phase instead
  // of returning it to the system and faulting it in again (measured: 20% of the filter time on
  // 10^6 3D points goes to page faults otherwise).
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, -1);
#endif
  try {
    return main_impl(argc, argv);
  } catch(const Cli_error& e) {
    std::fprintf(stderr, "%s\n", e.formatted(program).c_str());
  } catch(const PG::Invalid_input& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
  } catch(const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory\n", program);
  } catch(const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
  }
  return 2;
}
