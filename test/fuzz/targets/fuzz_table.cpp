// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fuzz target of the training and query table reader of tools/table_reader.h (CSV and ARFF), called
// as the classification commands call it: parse_training_table() with the default options, with a
// label column chosen by index and by name, and with the format forced; then parse_query_table()
// of the same text against each training table read. Checked on every result: rows * dimension
// finite features; one label per row, not empty (none for a query without a label column);
// increasing line numbers of the text; one name per feature; the label column one of the columns;
// the columns asked for; at least two classes in a training table; a query has the training
// table's features. Every refusal is a Cli_error naming a line of the text (or none). A training
// table read is written again as ARFF (and as CSV when its labels allow) and read back: the same
// features, labels and names.

#include "fuzz_check.h"
#include "table_reader.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

using namespace pg_cli;

namespace {

void check_table(const Labelled_table& t, std::size_t text_lines)
{
  FUZZ_CHECK(t.rows > 0 && t.dimension > 0, "at least one row and one feature");
  FUZZ_CHECK(t.features.size() == t.rows * t.dimension, "rows * dimension features");
  for(double x : t.features)
    FUZZ_CHECK(std::isfinite(x), "the features are finite");
  FUZZ_CHECK(t.line_of_row.size() == t.rows, "one line number per row");
  FUZZ_CHECK(t.line_of_row.front() >= 1 && t.line_of_row.back() <= text_lines, "line numbers of the text");
  for(std::size_t i = 1; i < t.rows; ++i)
    FUZZ_CHECK(t.line_of_row[i - 1] < t.line_of_row[i], "line numbers increase strictly");
  FUZZ_CHECK(t.feature_names.size() == t.dimension, "one name per feature");
  if(t.has_labels()) {
    FUZZ_CHECK(t.label_column < t.columns && t.columns == t.dimension + 1, "the label column is one of the columns");
    FUZZ_CHECK(t.labels.size() == t.rows, "one label per row");
    for(const std::string& l : t.labels)
      FUZZ_CHECK(!l.empty() && l != "?", "no empty or missing label");
  } else {
    FUZZ_CHECK(t.columns == t.dimension && t.labels.empty(), "a table without labels has features only");
  }
}

bool same(const std::vector<double>& a, const std::vector<double>& b)
{
  if(a.size() != b.size())
    return false;
  for(std::size_t i = 0; i < a.size(); ++i)
    if(!(a[i] == b[i] && std::signbit(a[i]) == std::signbit(b[i])))
      return false;
  return true;
}

// An ARFF quoted string that arff_token() reads back as `s`.
std::string arff_quoted(const std::string& s)
{
  std::string q = "'";
  for(char c : s) {
    if(c == '\'' || c == '\\')
      q += '\\';
    if(c == '\n')
      q += "\\n";
    else if(c == '\t')
      q += "\\t";
    else
      q += c;
  }
  return q + "'";
}

// Whether a label can start a CSV row as it is: no comma or quote, no blank at its ends, no '#'
// first (a comment line).
bool csv_safe(const std::string& s)
{
  return s.find_first_of(",\"\r\n") == std::string::npos && internal::trim_blanks(s) == s && s[0] != '#';
}

// `t` as an ARFF file: the features, then the class as a nominal attribute declaring the labels.
std::string as_arff(const Labelled_table& t, const std::vector<std::string>& classes)
{
  std::string s = "% written again\n@relation 'again'\n";
  for(const std::string& n : t.feature_names)
    s += "@attribute " + arff_quoted(n) + " numeric\n";
  s += "@attribute " + arff_quoted(t.label_name) + " {";
  for(std::size_t k = 0; k < classes.size(); ++k)
    s += (k == 0 ? "" : ",") + arff_quoted(classes[k]);
  s += "}\n@data\n";
  for(std::size_t i = 0; i < t.rows; ++i) {
    for(std::size_t k = 0; k < t.dimension; ++k)
      s += decimal(t.row(i)[k]) + ",";
    s += arff_quoted(t.labels[i]) + "\n";
  }
  return s;
}

// `t` as a CSV file without a header, the label first.
std::string as_csv(const Labelled_table& t)
{
  std::string s = "# written again\n";
  for(std::size_t i = 0; i < t.rows; ++i) {
    s += t.labels[i];
    for(std::size_t k = 0; k < t.dimension; ++k)
      s += ", " + decimal(t.row(i)[k]);
    s += "\r\n";
  }
  return s;
}

void check_rewritten(const Labelled_table& t)
{
  // Names may be anything read from a header, but an ARFF attribute needs one.
  bool named = !t.label_name.empty();
  for(const std::string& n : t.feature_names)
    named = named && !n.empty();
  if(named) {
    const std::string name = "again.arff";
    const std::string text = as_arff(t, distinct_labels(t));
    Labelled_table again;
    try {
      again = parse_training_table(text, name);
    } catch(const Cli_error& e) {
      std::fprintf(stderr, "%s\n%s\n", text.c_str(), e.formatted("proximity_graph").c_str());
      FUZZ_CHECK(false, "a training table written again as ARFF is read");
    }
    FUZZ_CHECK(again.rows == t.rows && again.dimension == t.dimension, "ARFF again: the same shape");
    FUZZ_CHECK(same(again.features, t.features), "ARFF again: the same features");
    FUZZ_CHECK(again.labels == t.labels, "ARFF again: the same labels");
    FUZZ_CHECK(again.feature_names == t.feature_names && again.label_name == t.label_name,
               "ARFF again: the same names");
  }
  bool safe = true;
  for(const std::string& l : t.labels)
    safe = safe && csv_safe(l);
  if(safe) {
    Table_options first;
    first.label_column = 0;
    first.format = Table_format::csv;   // not ARFF for a label starting with '@'

    const std::string text = as_csv(t);
    Labelled_table again;
    try {
      again = parse_training_table(text, "again.csv", first);
    } catch(const Cli_error& e) {
      std::fprintf(stderr, "%s\n%s\n", text.c_str(), e.formatted("proximity_graph").c_str());
      FUZZ_CHECK(false, "a training table written again as CSV is read");
    }
    FUZZ_CHECK(again.rows == t.rows && again.dimension == t.dimension, "CSV again: the same shape");
    FUZZ_CHECK(same(again.features, t.features), "CSV again: the same features");
    FUZZ_CHECK(again.labels == t.labels, "CSV again: the same labels");
    FUZZ_CHECK(!again.has_column_names, "CSV again: no header row");
    for(std::size_t i = 0; i < again.rows; ++i)
      FUZZ_CHECK(again.line_of_row[i] == i + 2, "CSV again: a row a line, after the comment");
  }
}

void query(std::string_view text, std::size_t text_lines, const Labelled_table& train, const Table_options& options,
           const std::string& name)
{
  try {
    const Labelled_table q = parse_query_table(text, name, train, options);
    check_table(q, text_lines);
    FUZZ_CHECK(q.dimension == train.dimension, "a query has the features of its training table");
    if(q.has_labels())
      FUZZ_CHECK(q.label_column == train.label_column, "a query has its labels where the training table has them");
  } catch(const Cli_error& e) {
    check_refusal(e, name, text_lines);
  }
}

void train_and_query(std::string_view text, std::size_t text_lines, const Table_options& options, const std::string& name)
{
  Labelled_table train;
  try {
    train = parse_training_table(text, name, options);
  } catch(const Cli_error& e) {
    check_refusal(e, name, text_lines);
    return;
  }
  check_table(train, text_lines);
  FUZZ_CHECK(train.has_labels(), "a training table has labels");
  FUZZ_CHECK(distinct_labels(train).size() >= 2, "a training table has at least two classes");
  if(options.label_column != Table_options::default_column && options.label_name.empty())
    FUZZ_CHECK(train.label_column == options.label_column, "the label column asked for");
  if(!options.label_name.empty())
    FUZZ_CHECK(train.label_name == options.label_name, "the label column named");
  check_rewritten(train);
  // A training table is a query of itself: the same rows, features and labels. (Not with a label
  // name: it makes the first CSV row a header even when it holds numbers, which a query reads as
  // data.)
  if(options.label_name.empty()) {
    try {
      const Labelled_table q = parse_query_table(text, name, train, options);
      FUZZ_CHECK(q.rows == train.rows && q.line_of_row == train.line_of_row && same(q.features, train.features) &&
                   q.labels == train.labels,
                 "a training table read as its own query: the same rows");
    } catch(const Cli_error& e) {
      std::fprintf(stderr, "%s\n", e.formatted("proximity_graph").c_str());
      FUZZ_CHECK(false, "a training table can be read as its own query");
    }
  } else {
    query(text, text_lines, train, options, name);
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::size_t text_lines = line_count(text);

  train_and_query(text, text_lines, Table_options(), "fuzz.csv");

  Table_options first;
  first.label_column = 0;
  train_and_query(text, text_lines, first, "fuzz.csv");

  Table_options named;
  named.label_name = "class";
  train_and_query(text, text_lines, named, "fuzz.data");

  Table_options arff;
  arff.format = Table_format::arff;
  train_and_query(text, text_lines, arff, "fuzz.txt");

  Table_options csv;
  csv.format = Table_format::csv;
  csv.label_column = 1;
  train_and_query(text, text_lines, csv, "fuzz.arff");
  return 0;
}
