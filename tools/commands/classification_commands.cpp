// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// The training-set commands of proximity_graph: edit, clean and classify. A table (CSV or ARFF)
// becomes points of its dimension (Point_2, Point_3, or Point_d of Epick_d above 3) with string
// labels; the library decides everything exactly on the doubles read.

#include "commands/classification_commands.h"

#include "cli/arguments.h"
#include "cli/help.h"
#include "cli/option_values.h"
#include "cli_error.h"
#include "number_parsing.h"
#include "output_file.h"
#include "table_reader.h"
#include "thread_limit.h"

#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/graph_kinds.h>
#include <CGAL/Proximity_graphs/nearest_neighbor_classifier.h>
#include <CGAL/Proximity_graphs/training_set_cleaning.h>
#include <CGAL/Proximity_graphs/training_set_editing.h>

#include <CGAL/tags.h>

#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace PG = CGAL::Proximity_graphs;

namespace pg_cli {
namespace {

const char* const program_name = "proximity_graph";

enum class Command { edit, clean, classify };

const std::pair<const char*, Command> command_names[] = {
  {"edit", Command::edit}, {"clean", Command::clean}, {"classify", Command::classify}};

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
  std::size_t threads = 0;        // --threads (0: all cores)
};

Command command_of(std::string_view name)
{
  for(const auto& [n, c] : command_names)
    if(name == n) return c;
  return Command::edit;
}

std::string command_name(Command c)
{
  for(const auto& [n, command] : command_names)
    if(command == c) return n;
  return "";
}

// The graphs editing (or cleaning) takes, by their names in the library's table.
std::vector<const PG::Graph_kind_info*> training_graphs(Command c)
{
  std::vector<const PG::Graph_kind_info*> graphs;
  for(const PG::Graph_kind_info& g : PG::graph_kinds())
    if(c == Command::edit ? g.editing : g.cleaning) graphs.push_back(&g);
  return graphs;
}

// The values of --graph: the training graphs, and for edit Wilson's editing.
std::vector<std::string> graph_choices(Command c)
{
  std::vector<std::string> names;
  for(const PG::Graph_kind_info* g : training_graphs(c)) names.push_back(g->name);
  if(c == Command::edit) names.push_back("wilson");
  return names;
}

// "gabriel, rng" (`last` "or"): the training graphs of `c` that take a Graph_parameter bit (all: 0).
std::string training_graphs_taking(Command c, unsigned parameter, const char* last = " and ")
{
  std::vector<std::string> names;
  for(const PG::Graph_kind_info* g : training_graphs(c))
    if(parameter == 0 || g->takes(parameter)) names.push_back(g->name);
  std::string text;
  for(std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? last : ", ") + names[i];
  return text;
}

// The options of each command, with their help.
const std::vector<Option>& options_of(Command c)
{
  static const std::vector<Option> edit = {
    {"--graph", nullptr, "G",
     wrapped("the graph whose neighbours decide: " + training_graphs_taking(Command::edit, 0, " or ") +
               " (see 'proximity_graph GRAPH --help'); or wilson: Wilson's editing, a row goes when its k "
               "nearest rows give another label",
             52)},
    {"--k", nullptr, "K", "wilson: the number of nearest rows (3)"},
    {"--closed", nullptr, nullptr,
     "closed neighbourhoods for " + training_graphs_taking(Command::edit, PG::graph_parameter_neighborhood)},
    {"--output-csv", nullptr, "FILE", "write the kept rows as CSV instead"},
  };
  static const std::vector<Option> clean = {
    {"--graph", nullptr, "G",
     wrapped("the graph: " + training_graphs_taking(Command::clean, 0, " or ") +
               " (see 'proximity_graph GRAPH --help')",
             52)},
    {"--k", nullptr, "K", training_graphs_taking(Command::clean, PG::graph_parameter_k) + ": the number of neighbours (3)"},
    {"--r", nullptr, "K",
     training_graphs_taking(Command::clean, PG::graph_parameter_r) + ": r of the r-sphere of influence (1)"},
    {"--closed", nullptr, nullptr,
     "closed neighbourhoods for " + training_graphs_taking(Command::clean, PG::graph_parameter_neighborhood)},
    {"--fraction", nullptr, "F",
     "a row goes only when the winning label holds at least\nF of its neighbours (0.5, 2/3; exact)"},
    {"--rounds", nullptr, "N|all", "repeat on the rows left, N times at most (1)"},
    {"--output-csv", nullptr, "FILE", "write the kept rows as CSV instead"},
  };
  static const std::vector<Option> classify = {
    {"--k", nullptr, "K", "the number of nearest rows that vote (1)"},
  };
  static const std::vector<Option> table = {
    {"--label-column", nullptr, "N", "the label column, 0-based (default: the last)"},
    {"--label-name", nullptr, "NAME", "the label column by its header name"},
    {"--input-format", nullptr, "csv|arff", "instead of recognising the format"},
    threads_option(),
    {"--quiet", "-q", nullptr, "no summary on stderr"},
  };
  static const auto with_table = [](std::vector<Option> own) {
    own.insert(own.end(), table.begin(), table.end());
    return own;
  };
  static const std::vector<Option> all[] = {with_table(edit), with_table(clean), with_table(classify)};
  return all[int(c)];
}

Training_options parse_arguments(int argc, char** argv)
{
  Training_options o;
  o.command = command_of(argv[1]);
  const std::string cmd = command_name(o.command);
  o.inputs = parse_options(argc, argv, 2, options_of(o.command), Option_syntax::separate, cmd,
                           [&](const Option& option, const std::string& v) {
    const std::string a = option.name;
    if(a == "--graph") o.graph = v;
    else if(a == "--k") o.k = parse_table_count("--k", v);
    else if(a == "--r") o.r = parse_table_count("--r", v);
    else if(a == "--closed") o.neighborhood = PG::Neighborhood::closed;
    else if(a == "--fraction") o.fraction = parse_fraction("--fraction", o.fraction_text = v);
    else if(a == "--rounds") o.rounds = v == "all" ? 0 : parse_table_count("--rounds", v);
    else if(a == "--output-csv") o.output_csv = v;
    else if(a == "--label-column") o.table.label_column = parse_table_count("--label-column", v, true);
    else if(a == "--label-name") o.table.label_name = v;
    else if(a == "--input-format") {
      if(v == "csv") o.table.format = Table_format::csv;
      else if(v == "arff") o.table.format = Table_format::arff;
      else throw Cli_error("--input-format must be csv or arff, got " + internal::quoted_token(v));
    } else if(a == "--threads") o.threads = parse_thread_count(v, Option_syntax::separate);
    else if(a == "--quiet") o.quiet = true;
  });
  const std::size_t wanted = o.command == Command::classify ? 2 : 1;
  if(o.inputs.size() != wanted)
    throw Cli_error(cmd + " takes " + (wanted == 1 ? "one input, TRAIN" : "two inputs, TRAIN and QUERY") + "; got " +
                    std::to_string(o.inputs.size()));
  if(o.command == Command::classify) return o;
  if(o.graph.empty()) {
    std::string choices;
    for(const std::string& g : graph_choices(o.command)) choices += (choices.empty() ? "" : "|") + g;
    throw Cli_error(cmd + " needs --graph " + choices);
  }
  return o;
}

PG::Training_graph_options graph_options(const Training_options& o)
{
  PG::Training_graph_options g;
  g.neighborhood = o.neighborhood;
  g.r = o.r;
  g.k = o.k == 0 ? 3 : o.k;
  for(const PG::Graph_kind_info* t : training_graphs(o.command))
    if(o.graph == t->name) {
      g.graph = t->kind;
      return g;
    }
  const std::vector<std::string> choices = graph_choices(o.command);
  std::string list;
  for(std::size_t i = 0; i < choices.size(); ++i)
    list += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i];
  throw Cli_error("unknown graph " + internal::quoted_token(o.graph) + " for " + command_name(o.command) + " (choose " +
                  list + ")");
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
    for(std::size_t k = 0; k < t.dimension; ++k) values[k] = shortest_decimal(t.row(i)[k]);
    row_of(values, t.labels[i]);
  }
  write_output(path, [&](Writer& w) { w << text; });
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
  if(!o.output_csv.empty()) {
    write_csv(o.output_csv, train, s.kept);
  } else {
    std::string text;
    for(std::size_t i : s.kept) text += std::to_string(i) + '\n';
    write_output("-", [&](Writer& w) { w << text; });
  }
  // The summary follows the output, so that a failed write is not preceded by a success note.
  report(o, method + ": kept " + std::to_string(s.kept.size()) + " of " + std::to_string(train.rows) + " rows");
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
  write_output("-", [&](Writer& w) { w << text; });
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
  for(const auto& entry : command_names)
    if(name == entry.first) return true;
  return false;
}

int run_classification_command(int argc, char** argv)
{
  const Training_options o = parse_arguments(argc, argv);
  const Thread_limit thread_limit(o.threads);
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

const char* const table_help =
  "Tables: comma-separated, a header row optional (recognised by a field that is\n"
  "not a number), one label column of strings, numeric features; ARFF with\n"
  "numeric attributes and a nominal class. QUERY rows have the features only or\n"
  "the columns of TRAIN. Ties: nearest rows in order of distance, then row; a\n"
  "tie of votes goes to the label of the nearest row among the tied labels.\n";

std::string classification_command_help(std::string_view name)
{
  const Command c = command_of(name);
  std::string h;
  if(c == Command::edit)
    h = "Usage: proximity_graph edit --graph G [options] TRAIN\n\n"
        "Prints the rows of TRAIN (0-based, ascending) that editing keeps: a row goes\n"
        "when all its neighbours in the graph G have its label.\n";
  else if(c == Command::clean)
    h = "Usage: proximity_graph clean --graph G [options] TRAIN\n\n"
        "Prints the rows of TRAIN (0-based, ascending) that cleaning keeps: a row goes\n"
        "when another label wins among its neighbours in the graph G.\n";
  else
    h = "Usage: proximity_graph classify [options] TRAIN QUERY\n\n"
        "Prints the label that the k nearest rows of TRAIN give each row of QUERY.\n";
  h += "\nOptions:\n";
  append_option_help(h, options_of(c));
  append_help_option(h);
  return h + "\n" + table_help;
}

std::string classification_commands_overview()
{
  std::string h = "Training-set commands (TRAIN, QUERY: CSV or ARFF tables):\n";
  append_help_entry(h, "edit --graph G TRAIN", "the rows kept by editing with the graph G");
  append_help_entry(h, "clean --graph G TRAIN", "the rows kept by cleaning with the graph G");
  append_help_entry(h, "classify TRAIN QUERY", "the k-NN label of each QUERY row");
  return h;
}

} // namespace pg_cli
