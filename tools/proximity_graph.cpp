// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// proximity_graph: computes a proximity graph of a point set: the triangulation-based graphs of
// 2D and 3D points, the sphere-of-influence, unit disk and k-nearest-neighbour graphs of points of
// any dimension.
//
//   proximity_graph GRAPH [options] INPUT
//
// Run `proximity_graph --help` for the graphs, the input format and the options. Errors are
// reported on standard error as "INPUT:LINE: message" (or "proximity_graph: message" when no
// line applies) with exit status 2.
//
// Adding a graph: add an entry to Graph_kind and to graph_table() (with the options that apply to
// it), and a case to build_graph().

#include "classification_commands.h"
#include "surface_commands.h"
#include "cli_error.h"
#include "number_parsing.h"
#include "output_writers.h"
#include "point_reader.h"
#include "progress.h"

#include <CGAL/Epeck_d.h>
#include <CGAL/Epick_d.h>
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
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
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

enum class Graph_kind { delaunay, delaunay_triangulation, gabriel, rng, beta, sig, rsig, udg, mst, knn, ncn };

// The graph options, as bits of Graph_info::options (those that apply) and ::required.
enum Graph_option : unsigned
{
  option_beta = 1u << 0,
  option_closed = 1u << 1,
  option_r = 1u << 2,
  option_prune = 1u << 3,
  option_virtual = 1u << 4,
  option_radius = 1u << 5,
  option_strict = 1u << 6,
  option_k = 1u << 7,
  option_symmetric = 1u << 8,
  option_mutual = 1u << 9,
  last_graph_option = option_mutual
};

inline const char* option_name(unsigned option)
{
  switch(option) {
    case option_beta: return "--beta";
    case option_closed: return "--closed";
    case option_r: return "--r";
    case option_prune: return "--prune";
    case option_virtual: return "--virtual";
    case option_radius: return "--radius";
    case option_strict: return "--strict";
    case option_k: return "--k";
    case option_symmetric: return "--symmetric";
    case option_mutual: return "--mutual";
  }
  return "?";
}

const int any_dimension = Dimension_range::unbounded;

struct Graph_info
{
  Graph_kind kind;
  const char* name;
  const char* help;          // for --help, may span lines (indented by the printer)
  unsigned options;          // the Graph_option bits that apply
  unsigned required;         // the Graph_option bits that must be given
  const char* requirement;   // for the message when a required option is missing
  int min_dimension;
  int max_dimension;         // any_dimension: no upper bound

  bool uses(unsigned option) const { return (options & option) != 0; }
  // Built on a Delaunay triangulation, hence for 2D and 3D points only.
  bool is_triangulation_based() const { return max_dimension == 3; }
};

inline const std::vector<Graph_info>& graph_table()
{
  const unsigned influence_options = option_r | option_prune | option_virtual | option_strict;
  static const std::vector<Graph_info> table = {
    {Graph_kind::delaunay, "delaunay",
     "Delaunay graph, by the empty-sphere definition: pq is an edge iff some\n"
     "circle (sphere in 3D) through p and q has no input point inside. Unique;\n"
     "when several points are co-circular (co-spherical) all pairs of a\n"
     "Delaunay cell are edges, e.g. both diagonals of a square.",
     0, 0, nullptr, 2, 3},
    {Graph_kind::delaunay_triangulation, "delaunay-triangulation",
     "edges of one Delaunay triangulation (the one CGAL builds, with its\n"
     "symbolic perturbation on co-circular / co-spherical points).",
     0, 0, nullptr, 2, 3},
    {Graph_kind::gabriel, "gabriel",
     "Gabriel graph, in any dimension: pq is an edge iff no other point lies\n"
     "inside the ball with diameter pq (with --closed: inside or on its boundary).",
     option_closed, 0, nullptr, 2, any_dimension},
    {Graph_kind::rng, "rng",
     "relative neighborhood graph, in any dimension: pq is an edge iff no point\n"
     "v has d(p,v) < d(p,q) and d(q,v) < d(p,q) (with --closed: <= in both).",
     option_closed, 0, nullptr, 2, any_dimension},
    {Graph_kind::beta, "beta",
     "lune-based beta-skeleton for beta >= 1 (needs --beta B): pq is an edge\n"
     "iff no point lies inside the intersection of the two balls of radius\n"
     "B*d(p,q)/2 centred at (1-B/2)p + (B/2)q and (B/2)p + (1-B/2)q (with\n"
     "--closed: inside or on its boundary). B = 1 gives the Gabriel graph,\n"
     "B = 2 the relative neighborhood graph. In any dimension.",
     option_beta | option_closed, option_beta, "--beta B (a number >= 1)", 2, any_dimension},
    {Graph_kind::sig, "sig",
     "sphere-of-influence graph, in any dimension: pq is an edge iff\n"
     "d(p,q) <= r_p + r_q (with --strict: <), where the radius of influence\n"
     "r_p is the distance from p to its nearest other point. With --prune F\n"
     "the edges at least Q3 + F*IQR long (quartiles of all edge lengths)\n"
     "become virtual edges.",
     influence_options, 0, nullptr, 2, any_dimension},
    {Graph_kind::rsig, "rsig",
     "r-sphere-of-influence graph (--r K, default 1), in any dimension: as\n"
     "sig, with r_p the distance from p to its K-th nearest other point\n"
     "(equal distances counted with multiplicity).",
     influence_options, 0, nullptr, 2, any_dimension},
    {Graph_kind::udg, "udg",
     "unit disk graph (needs --radius R), in any dimension: pq is an edge iff\n"
     "d(p,q) <= R (with --strict: <).",
     option_radius | option_strict, option_radius, "--radius R (a positive number)", 2, any_dimension},
    {Graph_kind::mst, "mst",
     "Euclidean minimum spanning tree, in any dimension; among edges of equal\n"
     "length the one with the smaller index pair (i, j) is preferred, so the\n"
     "tree is unique.",
     0, 0, nullptr, 2, any_dimension},
    {Graph_kind::knn, "knn",
     "k-nearest-neighbour graph (needs --k K), in any dimension: the K\n"
     "nearest other points of every point, nearest first, equal distances\n"
     "ordered by index. Written as directed edges 'i j' (j is one of the K\n"
     "nearest of i; i ascending, then j nearest first), or as an undirected\n"
     "graph with --symmetric (pq iff q is among the K nearest of p or p among\n"
     "those of q) or --mutual (iff both).",
     option_k | option_symmetric | option_mutual, option_k, "--k K (an integer >= 1)", 2, any_dimension},
    {Graph_kind::ncn, "ncn",
     "k nearest centroid neighbours (needs --k K), in any dimension: for\n"
     "every point i the nearest other point, then each time the point whose\n"
     "centroid with those chosen is nearest to i (equal distances: the lower\n"
     "index), in the order chosen. Written as directed edges 'i j' like knn,\n"
     "or undirected with --symmetric or --mutual.",
     option_k | option_symmetric | option_mutual, option_k, "--k K (an integer >= 1)", 2, any_dimension},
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
  unsigned given = 0;         // the Graph_option bits on the command line
  std::string beta_text;
  bool closed = false;
  std::size_t r = 1;          // --r K
  bool prune = false;         // --prune F given
  double prune_factor = 0.0;
  bool show_virtual = false;  // --virtual
  std::string radius_text;    // --radius R, parsed with the coordinates' number type
  bool strict = false;
  std::size_t k = 0;          // --k K
  bool symmetric = false;
  bool mutual = false;
  bool exact_input = false;
  bool reject_duplicates = false;
  bool have_format = false;
  Format format = Format::edges;
  std::string output;   // empty: standard output
  bool quiet = false;
  bool help = false;
  bool version = false;

  bool has(unsigned option) const { return (given & option) != 0; }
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
       "       proximity_graph edit|clean|classify [options] TRAIN [QUERY]\n"
       "\n"
       "Computes a proximity graph of a set of points and writes its edges: 2D or 3D\n"
       "points for the graphs built on a Delaunay triangulation, points of any\n"
       "dimension for sig, rsig, udg, knn and ncn. All decisions are exact with\n"
       "respect to the input coordinates.\n"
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
       "INPUT is a text file with one point per line: 2 or more coordinates (2 or 3\n"
       "for delaunay, delaunay-triangulation, gabriel, rng, beta and mst) separated\n"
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
       "  --r K                   the rank of the neighbour that defines the radii of\n"
       "                          influence, an integer >= 1 (rsig; default 1; sig\n"
       "                          accepts only 1); needs more than K distinct points\n"
       "  --prune F               mark the sig / rsig edges at least Q3 + F*IQR long as\n"
       "                          virtual (Q3 and IQR: upper quartile and interquartile\n"
       "                          range of all edge lengths; F a number >= 0, 1 is\n"
       "                          usual, 1.5 the classical outlier rule); the edges\n"
       "                          format leaves virtual edges out, json, ply and svg\n"
       "                          mark them\n"
       "  --virtual               with --prune, the edges format lists the virtual\n"
       "                          edges too, as 'i j virtual'\n"
       "  --radius R              the radius of the udg graph, a number > 0 (required;\n"
       "                          a fraction such as 1/3 with --exact-input)\n"
       "  --strict                sig, rsig, udg: an edge needs a distance strictly\n"
       "                          below the bound (default: equal distances give edges)\n"
       "  --k K                   the number of neighbours of knn and ncn, an integer\n"
       "                          >= 1 (required); needs more than K distinct points\n"
       "  --symmetric             knn, ncn: the undirected graph where pq is an edge if\n"
       "                          either point is among the K neighbours of the other\n"
       "  --mutual                knn, ncn: the undirected graph where pq is an edge if\n"
       "                          each point is among the K neighbours of the other\n"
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
       "                                   indices, i < j, sorted ascending (knn\n"
       "                                   and ncn without --symmetric or --mutual:\n"
       "                                   the directed edges, see above)\n"
       "                            json   graph, dimension, number of points,\n"
       "                                   parameters, edges, duplicate groups; for\n"
       "                                   sig and rsig also the positions of the\n"
       "                                   virtual edges in \"edges\", the pruning\n"
       "                                   threshold and the radius of every point\n"
       "                            ply    ASCII PLY with vertex and edge elements\n"
       "                                   (2D and 3D input; z = 0 for 2D; sig and\n"
       "                                   rsig add a vertex property radius and an\n"
       "                                   edge property virtual)\n"
       "                            svg    drawing of the points and edges (2D only;\n"
       "                                   virtual edges dashed, knn and ncn arrows)\n"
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
       "  proximity_graph mst --format json - < points.txt\n"
       "  proximity_graph rsig --r 2 --prune 1 -o influence.json points.txt\n"
       "  proximity_graph udg --radius 0.25 --exact-input points.txt\n"
       "  proximity_graph knn --k 5 --mutual points_5d.txt\n";
  std::fputs(h.c_str(), out);
  print_classification_help(out);
  print_surface_help(out);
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

// An integer option value such as --k 5: decimal digits, at least 1.
inline std::size_t parse_count(const char* option, const std::string& text)
{
  std::string_view t = text;
  if(!t.empty() && t[0] == '+')
    t.remove_prefix(1);
  const bool digits = !t.empty() && std::all_of(t.begin(), t.end(), [](char c) { return c >= '0' && c <= '9'; });
  if(!digits) {
    double v;
    const Parse_status st = parse_double(text, v);
    if(st == Parse_status::ok || st == Parse_status::out_of_range)
      throw Cli_error(std::string(option) + " must be an integer >= 1, got " + internal::quoted_token(text));
    throw Cli_error(std::string(option) + " " + internal::quoted_token(text) + " " + parse_status_message(st) +
                    " (it must be an integer >= 1)");
  }
  std::size_t v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if(r.ec != std::errc() || r.ptr != t.data() + t.size())
    throw Cli_error(std::string(option) + " " + internal::quoted_token(text) + " is too large");
  if(v == 0)
    throw Cli_error(std::string(option) + " must be an integer >= 1, got " + internal::quoted_token(text));
  return v;
}

inline std::string graphs_using(unsigned option)
{
  std::string users;
  for(const Graph_info& g : graph_table())
    if(g.uses(option))
      users += (users.empty() ? "" : ", ") + std::string(g.name);
  return users;
}

inline Options parse_command_line(int argc, char** argv)
{
  Options o;
  std::vector<std::string> positional;
  bool options_done = false;
  std::string graph_name;
  std::string r_text, k_text, prune_text;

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

    const bool takes_value = (name == "--beta" || name == "--r" || name == "--prune" || name == "--radius" ||
                              name == "--k" || name == "--duplicates" || name == "--format" || name == "-o");
    const bool is_flag = (name == "--closed" || name == "--virtual" || name == "--strict" ||
                          name == "--symmetric" || name == "--mutual" || name == "--exact-input" ||
                          name == "--quiet");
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
      o.given |= option_beta;
      o.beta_text = value;
    } else if(name == "--r") {
      o.given |= option_r;
      r_text = value;
    } else if(name == "--prune") {
      o.given |= option_prune;
      prune_text = value;
    } else if(name == "--radius") {
      o.given |= option_radius;
      o.radius_text = value;
    } else if(name == "--k") {
      o.given |= option_k;
      k_text = value;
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
      o.given |= option_closed;
      o.closed = true;
    } else if(name == "--virtual") {
      o.given |= option_virtual;
      o.show_virtual = true;
    } else if(name == "--strict") {
      o.given |= option_strict;
      o.strict = true;
    } else if(name == "--symmetric") {
      o.given |= option_symmetric;
      o.symmetric = true;
    } else if(name == "--mutual") {
      o.given |= option_mutual;
      o.mutual = true;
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

  // Options of other graphs, then missing required ones, then the values.
  const Graph_info& g = *o.graph;
  for(unsigned option = 1; option <= last_graph_option; option <<= 1) {
    if(o.has(option) && !g.uses(option))
      throw Cli_error(std::string("option '") + option_name(option) + "' does not apply to the " + g.name +
                      " graph (it applies to " + graphs_using(option) + ")");
  }
  for(unsigned option = 1; option <= last_graph_option; option <<= 1) {
    if((g.required & option) != 0 && !o.has(option))
      throw Cli_error(std::string("the ") + g.name + " graph needs " + g.requirement);
  }
  if(o.symmetric && o.mutual)
    throw Cli_error("options '--symmetric' and '--mutual' exclude each other (choose one)");
  if(o.has(option_r)) {
    o.r = parse_count("--r", r_text);
    if(g.kind == Graph_kind::sig && o.r != 1)
      throw Cli_error("the sig graph is the r-sphere-of-influence graph with r = 1, got --r " + r_text +
                      "; use 'rsig --r " + r_text + "'");
  }
  if(o.has(option_k))
    o.k = parse_count("--k", k_text);
  if(o.has(option_prune)) {
    double f;
    const Parse_status st = parse_double(prune_text, f);
    if(st != Parse_status::ok)
      throw Cli_error("--prune " + internal::quoted_token(prune_text) + " " + parse_status_message(st) +
                      " (it must be a number >= 0)");
    if(!(f >= 0.0))
      throw Cli_error("--prune must be at least 0, got " + internal::quoted_token(prune_text));
    o.prune = true;
    o.prune_factor = f + 0.0;   // -0 is 0
  }
  if(o.show_virtual && !o.prune)
    throw Cli_error("option '--virtual' needs --prune F (only pruning makes virtual edges)");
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

// A number parameter (--beta, --radius) read like the coordinates: as the nearest double, or
// exactly with --exact-input.
template <class FT>
struct Real_parameter
{
  FT value;
  double approximation;
  std::string exact_text;   // canonical p/q in exact mode
};

// Reads `text` for `option`; `acceptable(value)` returns the problem with a readable value, or
// an empty string.
template <class FT, class Number, class Parser, class Check>
Real_parameter<FT> parse_real_parameter(const char* option, const std::string& text, bool exact, Parser parse,
                                        Check acceptable)
{
  Real_parameter<FT> b;
  Number v;
  const Parse_status st = parse(text, v);
  if(st != Parse_status::ok)
    throw Cli_error(std::string(option) + " " + internal::quoted_token(text) + " " + parse_status_message(st) +
                    token_hint(text, st, exact));
  b.value = value_of(v);
  const std::string problem = acceptable(b.value);
  if(!problem.empty())
    throw Cli_error(std::string(option) + " " + problem + ", got " + internal::quoted_token(text));
  b.approximation = nearest_double(v);
  if(exact) {
    Rational r;
    parse_rational(text, r);
    b.exact_text = r.to_string();
  }
  return b;
}

inline std::string json_number(double v)
{
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof(buf), v);
  return std::string(buf, r.ptr);
}

// ---------------------------------------------------------------------------------------------
// Running a graph

// The d-dimensional kernels, for points of a dimension fixed at run time: `type` makes the
// points, `traits` is passed as geom_traits to the graph functions.

template <class K> struct Kernel_d;
template <> struct Kernel_d<Inexact_kernel>
{
  typedef CGAL::Epick_d<CGAL::Dynamic_dimension_tag> type;
  typedef type traits;
};
template <> struct Kernel_d<Exact_kernel>
{
  typedef CGAL::Epeck_d<CGAL::Dynamic_dimension_tag> type;
  typedef type traits;
};

// What a graph run produces, for the writers. The triangulation graphs and udg fill edges and
// duplicate_groups only.
struct Graph_result
{
  std::vector<PG::Edge> edges;
  std::vector<std::vector<std::size_t>> duplicate_groups;
  bool has_influence = false;                  // sig, rsig: is_virtual, radius, prune_threshold
  std::vector<unsigned char> is_virtual;
  std::vector<double> radius;
  double prune_threshold = std::numeric_limits<double>::infinity();
  bool directed = false;                       // knn without --symmetric / --mutual

  void take(PG::Edge_list&& g)
  {
    edges = std::move(g.edges);
    duplicate_groups = std::move(g.duplicate_groups);
  }
};

inline PG::Duplicates_policy duplicates_policy(const Options& o)
{
  return o.reject_duplicates ? PG::Duplicates_policy::reject : PG::Duplicates_policy::merge;
}

// The graphs of the first family: on a Delaunay triangulation for 2D and 3D points, with the
// kd-tree elimination of the library for Point_d (all but the Delaunay graphs).
template <class Point, class FT>
PG::Edge_list build_triangulation_graph(Graph_kind kind, const std::vector<Point>& points, const FT& beta,
                                        const Options& o)
{
  typedef CGAL::Parallel_if_available_tag Tag;
  const auto np = PG::parameters::neighborhood(o.closed ? PG::Neighborhood::closed : PG::Neighborhood::open)
                    .duplicates(duplicates_policy(o));
  switch(kind) {
    case Graph_kind::delaunay: return PG::make_delaunay_graph<Tag>(points, np);
    case Graph_kind::delaunay_triangulation: return PG::make_delaunay_triangulation_edges<Tag>(points, np);
    case Graph_kind::gabriel: return PG::make_gabriel_graph<Tag>(points, np);
    case Graph_kind::rng: return PG::make_relative_neighborhood_graph<Tag>(points, np);
    case Graph_kind::beta: return PG::make_beta_skeleton<Tag>(points, beta, np);
    case Graph_kind::mst: return PG::make_euclidean_minimum_spanning_tree<Tag>(points, np);
    default: break;
  }
  throw Cli_error("internal error: graph not handled");
}

// The directed k-nearest-neighbour graph: (i, j) for every site i in ascending order and its
// neighbours j nearest first. Coincident points are one site, as in the other graphs: only the
// lowest index of a group has out-edges.
inline std::vector<PG::Edge> directed_knn_edges(const PG::Nearest_neighbor_lists& lists)
{
  std::vector<unsigned char> merged(lists.number_of_points, 0);
  std::size_t n_merged = 0;
  for(const auto& group : lists.duplicate_groups)
    for(std::size_t m = 1; m < group.size(); ++m) {
      merged[group[m]] = 1;
      ++n_merged;
    }
  std::vector<PG::Edge> edges;
  edges.reserve((lists.number_of_points - n_merged) * lists.k);
  for(std::size_t i = 0; i < lists.number_of_points; ++i) {
    if(merged[i])
      continue;
    for(const std::size_t* j = lists.neighbors_begin(i); j != lists.neighbors_end(i); ++j)
      edges.emplace_back(i, *j);
  }
  return edges;
}

// Dim: 2 or 3, or 0 for Point_d; GT the kernel of the points (see Kernel_d).
template <int Dim, class GT, class Point, class FT>
Graph_result build_graph(const std::vector<Point>& points, const FT& beta, const FT& radius, const Options& o)
{
  typedef CGAL::Parallel_if_available_tag Tag;
  const GT gt;
  Graph_result result;
  switch(o.graph->kind) {
    case Graph_kind::sig:
    case Graph_kind::rsig: {
      const auto np = PG::parameters::strict(o.strict);
      PG::Influence_graph g =
        o.prune ? PG::make_r_sphere_of_influence_graph<Tag>(
                    points, o.r, np.prune_factor(o.prune_factor).duplicates(duplicates_policy(o)).geom_traits(gt))
                : PG::make_r_sphere_of_influence_graph<Tag>(points, o.r, np.duplicates(duplicates_policy(o)).geom_traits(gt));
      result.edges = std::move(g.edges);
      result.duplicate_groups = std::move(g.duplicate_groups);
      result.has_influence = true;
      result.is_virtual = std::move(g.is_virtual);
      result.radius = std::move(g.radius);
      result.prune_threshold = g.prune_threshold;
      return result;
    }
    case Graph_kind::udg:
      result.take(PG::make_unit_disk_graph<Tag>(
        points, radius, PG::parameters::strict(o.strict).duplicates(duplicates_policy(o)).geom_traits(gt)));
      return result;
    case Graph_kind::knn:
    case Graph_kind::ncn: {
      const auto np = PG::parameters::duplicates(duplicates_policy(o)).geom_traits(gt);
      const PG::Nearest_neighbor_lists lists = o.graph->kind == Graph_kind::knn
                                                 ? PG::k_nearest_neighbors<Tag>(points, o.k, np)
                                                 : PG::nearest_centroid_neighbors<Tag>(points, o.k, np);
      if(o.symmetric || o.mutual) {
        result.take(PG::k_nearest_neighbor_graph(lists, o.mutual ? PG::Knn_graph_kind::mutual
                                                                 : PG::Knn_graph_kind::symmetric));
      } else {
        result.edges = directed_knn_edges(lists);
        result.duplicate_groups = lists.duplicate_groups;
        result.directed = true;
      }
      return result;
    }
    default:
      break;
  }
  // Point_d (Dim 0): the lune graphs and the spanning tree without a triangulation; the table
  // keeps the Delaunay graphs to 2D and 3D.
  result.take(build_triangulation_graph(o.graph->kind, points, beta, o));
  return result;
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

// The point type for dimension Dim: Point_2 and Point_3 of the kernel K, and for Dim = 0 (any
// dimension, fixed at run time) Point_d of the corresponding d-dimensional kernel (Kernel_d).
template <class K, int Dim> struct Point_type;
template <class K> struct Point_type<K, 0>
{
  typedef typename Kernel_d<K>::type::Point_d type;
  typedef typename Kernel_d<K>::traits traits;
};
template <class K> struct Point_type<K, 2> { typedef typename K::Point_2 type; typedef K traits; };
template <class K> struct Point_type<K, 3> { typedef typename K::Point_3 type; typedef K traits; };

inline std::string plural(std::size_t n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

template <class K, int Dim, class Number>
int run_graph(const Options& o, Raw_points<Number>& raw, const Real_parameter<typename K::FT>& beta,
              const Real_parameter<typename K::FT>& radius, Progress& progress)
{
  typedef typename Point_type<K, Dim>::type Point;
  const std::string name = display_name(o.input);
  const std::size_t n = raw.size();
  const std::size_t d = std::size_t(raw.dimension);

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

  Graph_result result;
  {
    std::vector<Point> points;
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
        for(std::size_t k = 0; k < d; ++k)
          row.push_back(value_of(c[d * i + k]));
        points.emplace_back(int(d), row.begin(), row.end());
      }
    }
    if(!raw_coordinates_needed)
      std::vector<Number>().swap(raw.coordinates);
    const std::string phase = o.graph->is_triangulation_based()
                                ? std::string("triangulating and filtering (") + o.graph->name + " graph)"
                                : std::string("computing the ") + o.graph->name + " graph";
    progress.phase(phase.c_str());
    try {
      result = build_graph<Dim, typename Point_type<K, Dim>::traits>(points, beta.value, radius.value, o);
    } catch(const PG::Invalid_input& e) {
      // Parameters that the input cannot satisfy (--r, --k larger than the input allows).
      throw Cli_error(name, 0, e.what());
    }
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
  std::size_t n_virtual = 0;
  for(unsigned char v : result.is_virtual)
    n_virtual += (v != 0);
  if(o.prune && !o.quiet) {
    std::string msg = std::string(program) + ": note: --prune " + json_number(o.prune_factor) + ": ";
    if(std::isfinite(result.prune_threshold))
      msg += plural(n_virtual, "edge", "edges") + " of " + std::to_string(result.edges.size()) +
             (n_virtual == 1 ? " is" : " are") + " at least " + json_number(result.prune_threshold) +
             " long and virtual";
    else
      msg += "no edges to prune";
    if(n_virtual > 0 && o.format == Format::edges && !o.show_virtual)
      msg += " (left out; --virtual lists them)";
    progress.message(msg);
  }

  Graph_output out;
  out.graph = o.graph->name;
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
  if(o.graph->kind == Graph_kind::knn || o.graph->kind == Graph_kind::ncn) {
    out.mentions_direction = true;
    out.directed = result.directed;
  }
  if(o.graph->uses(option_beta)) {
    out.parameters.emplace_back("beta", json_number(beta.approximation));
    if(o.exact_input)
      out.parameters.emplace_back("beta_exact", json_string(beta.exact_text));
  }
  if(o.graph->uses(option_closed))
    out.parameters.emplace_back("neighborhood", o.closed ? "\"closed\"" : "\"open\"");
  if(o.graph->uses(option_r)) {
    out.parameters.emplace_back("r", std::to_string(o.r));
    out.parameters.emplace_back("prune", o.prune ? json_number(o.prune_factor) : std::string("null"));
  }
  if(o.graph->uses(option_radius)) {
    out.parameters.emplace_back("radius", json_number(radius.approximation));
    if(o.exact_input)
      out.parameters.emplace_back("radius_exact", json_string(radius.exact_text));
  }
  if(o.graph->uses(option_strict))
    out.parameters.emplace_back("strict", o.strict ? "true" : "false");
  if(o.graph->uses(option_k)) {
    out.parameters.emplace_back("k", std::to_string(o.k));
    out.parameters.emplace_back("kind", o.mutual ? "\"mutual\"" : o.symmetric ? "\"symmetric\"" : "\"directed\"");
  }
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
  std::string summary = std::to_string(n) + " points, " + std::to_string(result.edges.size()) +
                        (result.directed ? " directed edges" : " edges");
  if(n_virtual > 0)
    summary += " (" + std::to_string(n_virtual) + " virtual)";
  progress.finish(summary);
  return 0;
}

template <class K, class Number, class Parser>
int run(const Options& o, Parser parser, Progress& progress)
{
  typedef typename K::FT FT;
  const Real_parameter<FT> beta =
    o.has(option_beta)
      ? parse_real_parameter<FT, Number>("--beta", o.beta_text, o.exact_input, parser,
                                         [](const FT& b) { return b >= FT(1) ? std::string() : std::string("must be at least 1"); })
      : Real_parameter<FT>{FT(2), 2.0, "2"};
  const Real_parameter<FT> radius =
    o.has(option_radius)
      ? parse_real_parameter<FT, Number>("--radius", o.radius_text, o.exact_input, parser,
                                         [](const FT& r) { return r > FT(0) ? std::string() : std::string("must be positive"); })
      : Real_parameter<FT>{FT(1), 1.0, "1"};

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
  if(!dims.contains(raw.dimension))
    throw Cli_error(name, 0, std::to_string(raw.dimension) + "D points, but " + dims.graph +
                               " needs " + dims.requirement());
  if(o.format == Format::svg && raw.dimension != 2)
    throw Cli_error("--format svg draws 2D points only, and " + name + " has " +
                    std::to_string(raw.dimension) + "D points (use " + (raw.dimension == 3 ? "ply or json)" : "edges or json)"));
  if(o.format == Format::ply && raw.dimension > 3)
    throw Cli_error("--format ply writes 2D or 3D points only, and " + name + " has " +
                    std::to_string(raw.dimension) + "D points (use edges or json)");

  if(raw.dimension == 2)
    return run_graph<K, 2>(o, raw, beta, radius, progress);
  if(raw.dimension == 3)
    return run_graph<K, 3>(o, raw, beta, radius, progress);
  if(o.graph->is_triangulation_based())   // excluded by the reader already
    throw Cli_error("internal error: " + std::string(o.graph->name) + " graph of " + std::to_string(raw.dimension) + "D points");
  return run_graph<K, 0>(o, raw, beta, radius, progress);
}

inline int main_impl(int argc, char** argv)
{
  const bool wants_help = std::any_of(argv + 1, argv + argc, [](const char* a) {
    return std::string_view(a) == "--help" || std::string_view(a) == "-h";
  });
  if(argc >= 2 && is_classification_command(argv[1]) && !wants_help) return run_classification_command(argc, argv);
  if(argc >= 2 && is_surface_command(argv[1]) && !wants_help) return run_surface_command(argc, argv);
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
  // of returning it to the system and faulting it in again, page by page.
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
