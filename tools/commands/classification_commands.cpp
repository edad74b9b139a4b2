// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// The training-set commands of proximity_graph: edit, clean and classify. A table (CSV or ARFF)
// becomes points of its dimension (Point_2, Point_3, or Point_d of Epick_d above 3) with string
// labels; the library decides everything exactly on the doubles read.

#include "classification_commands.h"

#include "cli_error.h"
#include "command_arguments.h"
#include "number_parsing.h"
#include "table_reader.h"

#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/nearest_neighbor_classifier.h>
#include <CGAL/Proximity_graphs/training_set_cleaning.h>
#include <CGAL/Proximity_graphs/training_set_editing.h>

#include <CGAL/tags.h>

#include <charconv>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace PG = CGAL::Proximity_graphs;

namespace pg_cli {
namespace {

const char* const program_name = "proximity_graph";

enum class Command { edit, clean, classify };

struct Training_options
{
  Command command = Command::edit;
  std::string graph;              // --graph
  PG::Neighborhood neighborhood = PG::Neighborhood::open;
  std::size_t k = 0;              // --k (0: not given)
  std::size_t r = 1;              // --r
  CGAL::Exact_rational fraction = 0;
  std::string fraction_text;
  std::size_t rounds = 1;         // 0: until a round removes nothing
  std::string output_csv;
  Table_options table;
  std::vector<std::string> inputs;
  bool quiet = false;
};

// The graphs of each command, as named on the command line.
struct Graph_name
{
  const char* name;
  PG::Training_graph graph;
};
const Graph_name graph_names[] = {{"delaunay", PG::Training_graph::delaunay},
                                  {"gabriel", PG::Training_graph::gabriel},
                                  {"rng", PG::Training_graph::relative_neighborhood},
                                  {"sig", PG::Training_graph::sphere_of_influence},
                                  {"knn", PG::Training_graph::k_nearest_neighbors},
                                  {"ncn", PG::Training_graph::nearest_centroid_neighbors}};

std::string command_name(Command c)
{
  return c == Command::edit ? "edit" : (c == Command::clean ? "clean" : "classify");
}

std::size_t parse_positive(const std::string& option, const std::string& text, bool allow_zero = false)
{
  std::size_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if(text.empty() || r.ec != std::errc() || r.ptr != text.data() + text.size() || (v == 0 && !allow_zero))
    throw Cli_error(option + " must be an integer >= " + (allow_zero ? "0" : "1") + ", got " +
                    internal::quoted_token(text));
  return v;
}

CGAL::Exact_rational parse_fraction(const std::string& text)
{
  Rational q;
  const Parse_status st = parse_rational(text, q);
  if(st != Parse_status::ok)
    throw Cli_error("--fraction " + internal::quoted_token(text) + " " + parse_status_message(st) +
                    " (it must be a number between 0 and 1, such as 0.5 or 2/3)");
  const CGAL::Exact_rational f(q.get());
  if(f < 0 || f > 1) throw Cli_error("--fraction must be between 0 and 1, got " + internal::quoted_token(text));
  return f;
}

Training_options parse_arguments(int argc, char** argv)
{
  Training_options o;
  const std::string_view c = argv[1];
  o.command = c == "edit" ? Command::edit : (c == "clean" ? Command::clean : Command::classify);
  const std::string cmd = command_name(o.command);
  o.inputs = parse_command_arguments(argc, argv, [&](const std::string& a, const auto& value) {
    const bool selecting = o.command != Command::classify;
    if(a == "--graph" && selecting) o.graph = value();
    else if(a == "--k") o.k = parse_positive("--k", value());
    else if(a == "--r" && o.command == Command::clean) o.r = parse_positive("--r", value());
    else if(a == "--closed" && selecting) o.neighborhood = PG::Neighborhood::closed;
    else if(a == "--fraction" && o.command == Command::clean) o.fraction = parse_fraction(o.fraction_text = value());
    else if(a == "--rounds" && o.command == Command::clean) {
      const std::string v = value();
      o.rounds = v == "all" ? 0 : parse_positive("--rounds", v);
    } else if(a == "--output-csv" && selecting) o.output_csv = value();
    else if(a == "--label-column") o.table.label_column = parse_positive("--label-column", value(), true);
    else if(a == "--label-name") o.table.label_name = value();
    else if(a == "--input-format") {
      const std::string v = value();
      if(v == "csv") o.table.format = Table_format::csv;
      else if(v == "arff") o.table.format = Table_format::arff;
      else throw Cli_error("--input-format must be csv or arff, got " + internal::quoted_token(v));
    } else if(a == "--quiet" || a == "-q") o.quiet = true;
    else throw Cli_error("unknown option " + internal::quoted_token(a) + " for " + cmd + " (see --help)");
  });
  const std::size_t wanted = o.command == Command::classify ? 2 : 1;
  if(o.inputs.size() != wanted)
    throw Cli_error(cmd + " takes " + (wanted == 1 ? "one input, TRAIN" : "two inputs, TRAIN and QUERY") + "; got " +
                    std::to_string(o.inputs.size()));
  if(o.command == Command::classify) return o;
  if(o.graph.empty())
    throw Cli_error(cmd + " needs --graph " +
                    (o.command == Command::edit ? "delaunay|gabriel|rng|wilson" : "delaunay|gabriel|rng|sig|knn|ncn"));
  return o;
}

PG::Training_graph_options graph_options(const Training_options& o)
{
  PG::Training_graph_options g;
  g.neighborhood = o.neighborhood;
  g.r = o.r;
  g.k = o.k == 0 ? 3 : o.k;
  const bool editing = o.command == Command::edit;
  for(const Graph_name& n : graph_names)
    if(o.graph == n.name && (!editing || n.graph <= PG::Training_graph::relative_neighborhood)) {
      g.graph = n.graph;
      return g;
    }
  throw Cli_error("unknown graph " + internal::quoted_token(o.graph) + " for " + command_name(o.command) +
                  " (choose " + (editing ? "delaunay, gabriel, rng or wilson" : "delaunay, gabriel, rng, sig, knn or ncn") +
                  ")");
}

// The shortest decimal that reads back as the same double.
std::string shortest(double x)
{
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, r.ptr);
}

// The kept rows as CSV, the label in its column of the input; a header row when the input named its
// columns.
void write_csv(const std::string& path, const Labelled_table& t, const std::vector<std::size_t>& rows)
{
  std::string text;
  const auto field = [&](const std::string& s, bool first) {
    if(s.find_first_of(",\"\n\r") != std::string::npos)
      throw Cli_error(path, 0, "the value " + internal::quoted_token(s) +
                                 " cannot be written to CSV: it contains a comma, a quote or a line break");
    if(!first) text += ',';
    text += s;
  };
  const std::size_t label = t.label_column;
  const auto row_of = [&](const std::vector<std::string>& features, const std::string& l) {
    std::size_t f = 0;
    for(std::size_t c = 0; c < t.columns; ++c) field(c == label ? l : features[f++], c == 0);
    text += '\n';
  };
  if(t.has_column_names) row_of(t.feature_names, t.label_name);
  std::vector<std::string> values(t.dimension);
  for(std::size_t i : rows) {
    for(std::size_t k = 0; k < t.dimension; ++k) values[k] = shortest(t.row(i)[k]);
    row_of(values, t.labels[i]);
  }
  std::FILE* f = path == "-" ? stdout : std::fopen(path.c_str(), "wb");
  if(f == nullptr) throw Cli_error(path, 0, "cannot be opened for writing");
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if(!(f == stdout ? std::fflush(f) == 0 && written : std::fclose(f) == 0 && written))
    throw Cli_error(path, 0, "could not be written completely");
}

template <class Point>
struct Point_maker;
template <>
struct Point_maker<CGAL::Epick::Point_2>
{
  static CGAL::Epick::Point_2 make(const double* x, std::size_t) { return {x[0], x[1]}; }
};
template <>
struct Point_maker<CGAL::Epick::Point_3>
{
  static CGAL::Epick::Point_3 make(const double* x, std::size_t) { return {x[0], x[1], x[2]}; }
};
typedef CGAL::Epick_d<CGAL::Dynamic_dimension_tag>::Point_d Point_d;
template <>
struct Point_maker<Point_d>
{
  static Point_d make(const double* x, std::size_t d) { return Point_d(int(d), x, x + d); }
};

template <class Point>
std::vector<Point> points_of(const Labelled_table& t)
{
  std::vector<Point> p;
  p.reserve(t.rows);
  for(std::size_t i = 0; i < t.rows; ++i) p.push_back(Point_maker<Point>::make(t.row(i), t.dimension));
  return p;
}

void report(const Training_options& o, const std::string& what)
{
  if(!o.quiet) std::fprintf(stderr, "%s: %s\n", program_name, what.c_str());
}

template <class Point>
int run_selection(const Training_options& o, const Labelled_table& train)
{
  const std::vector<Point> points = points_of<Point>(train);
  PG::Training_set_selection s;
  std::string method;
  if(o.command == Command::edit && o.graph == "wilson") {
    const std::size_t k = o.k == 0 ? 3 : o.k;
    if(k >= train.rows)
      throw Cli_error(o.inputs[0], 0, "--k " + std::to_string(k) + " needs more than " + std::to_string(k) +
                                        " rows; the training table has " + std::to_string(train.rows));
    s = PG::wilson_editing<CGAL::Parallel_if_available_tag>(points, train.labels, k);
    method = "Wilson editing, k = " + std::to_string(k);
  } else if(o.command == Command::edit) {
    s = PG::edit_training_set<CGAL::Parallel_if_available_tag>(points, train.labels, graph_options(o));
    method = o.graph + " editing";
  } else {
    PG::Cleaning_options c;
    c.graph = graph_options(o);
    c.fraction = o.fraction;
    c.max_rounds = o.rounds;
    s = PG::clean_training_set<CGAL::Parallel_if_available_tag>(points, train.labels, c);
    method = o.graph + " cleaning" + (o.fraction_text.empty() ? "" : ", fraction " + o.fraction_text) + ", " +
             std::to_string(s.rounds) + (s.rounds == 1 ? " round" : " rounds");
  }
  report(o, method + ": kept " + std::to_string(s.kept.size()) + " of " + std::to_string(train.rows) + " rows");
  if(!o.output_csv.empty()) {
    write_csv(o.output_csv, train, s.kept);
    return 0;
  }
  std::string text;
  for(std::size_t i : s.kept) text += std::to_string(i) + '\n';
  if(std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
    throw Cli_error("could not write the output");
  return 0;
}

template <class Point>
int run_classify(const Training_options& o, const Labelled_table& train, const Labelled_table& query)
{
  const std::size_t k = o.k == 0 ? 1 : o.k;
  if(k > train.rows)
    throw Cli_error(o.inputs[0], 0, "--k " + std::to_string(k) + " exceeds the " + std::to_string(train.rows) +
                                      " rows of the training table");
  const PG::Nearest_neighbor_classifier<Point, std::string> classifier(points_of<Point>(train), train.labels);
  std::vector<std::string> labels;
  try {
    labels = classifier.template classify_all<CGAL::Parallel_if_available_tag>(points_of<Point>(query), k);
  } catch(const PG::Invalid_input& e) { // about a query row: name its line
    if(e.index() != PG::Invalid_input::npos && e.index() < query.line_of_row.size())
      throw Cli_error(o.inputs[1], query.line_of_row[e.index()], e.what());
    throw;
  }
  std::string text;
  std::size_t correct = 0;
  for(std::size_t i = 0; i < labels.size(); ++i) {
    text += labels[i] + '\n';
    if(query.has_labels() && labels[i] == query.labels[i]) ++correct;
  }
  if(std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0)
    throw Cli_error("could not write the output");
  if(query.has_labels())
    report(o, std::to_string(k) + "-NN: " + std::to_string(correct) + " of " + std::to_string(labels.size()) +
                " query labels agree with the query table's labels");
  return 0;
}

template <class Point>
int run_with(const Training_options& o, const Labelled_table& train)
{
  if(o.command != Command::classify) return run_selection<Point>(o, train);
  const Labelled_table query = read_query_table(o.inputs[1], train, o.table);
  return run_classify<Point>(o, train, query);
}

} // namespace

bool is_classification_command(std::string_view name)
{
  return name == "edit" || name == "clean" || name == "classify";
}

int run_classification_command(int argc, char** argv)
{
  const Training_options o = parse_arguments(argc, argv);
  if(o.command != Command::classify && o.graph != "wilson") graph_options(o); // unknown graph: before reading
  const Labelled_table train = read_training_table(o.inputs[0], o.table);
  try {
    if(train.dimension == 2) return run_with<CGAL::Epick::Point_2>(o, train);
    if(train.dimension == 3) return run_with<CGAL::Epick::Point_3>(o, train);
    return run_with<Point_d>(o, train);
  } catch(const PG::Invalid_input& e) {
    // Library errors about one sample name its line of the table.
    if(e.index() != PG::Invalid_input::npos && e.index() < train.line_of_row.size())
      throw Cli_error(o.inputs[0], train.line_of_row[e.index()], e.what());
    throw Cli_error(o.inputs[0], 0, e.what());
  }
}

void print_classification_help(std::FILE* out)
{
  std::fputs("\n"
             "Training-set commands (TRAIN, QUERY: CSV or ARFF tables; see below):\n"
             "  edit --graph G TRAIN      prints the rows (0-based, ascending) kept by editing:\n"
             "                            a row goes when all its neighbours in graph G\n"
             "                            (delaunay, gabriel, rng) have its label; wilson:\n"
             "                            Wilson's editing with the k nearest rows (--k, 3)\n"
             "  clean --graph G TRAIN     prints the rows kept by cleaning: a row goes when\n"
             "                            another label wins among its neighbours in G\n"
             "                            (delaunay, gabriel, rng, sig with --r, knn with --k,\n"
             "                            ncn: the k nearest centroid neighbours; k = 3\n"
             "                            unless --k)\n"
             "      --fraction F          ... and holds at least F of them (0.5, 2/3; exact)\n"
             "      --rounds N|all        repeat on the rows left, N times at most (1)\n"
             "  classify [--k K] TRAIN QUERY\n"
             "                            prints the k-NN label (K = 1) of each QUERY row\n"
             "  --closed                  closed neighbourhoods for gabriel and rng\n"
             "  --output-csv FILE         edit, clean: write the kept rows as CSV instead\n"
             "  --label-column N          the label column, 0-based (default: the last)\n"
             "  --label-name NAME         the label column by its header name\n"
             "  --input-format csv|arff   instead of recognising the format\n"
             "Tables: comma-separated, a header row optional (recognised by a field that is\n"
             "not a number), one label column of strings, numeric features; ARFF with\n"
             "numeric attributes and a nominal class. QUERY rows have the features only or\n"
             "the columns of TRAIN. Ties: nearest rows in order of distance, then row; a\n"
             "tie of votes goes to the label of the nearest row among the tied labels.\n",
             out);
}

} // namespace pg_cli
