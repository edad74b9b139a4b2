// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Labelled-table input of the proximity_graph command-line program (nearest-neighbour
// classification): a TRAIN table of feature vectors with a class label each, and QUERY tables of
// feature vectors to classify.
//
// CSV: comma-separated fields, surrounding blanks ignored; one row a line. Empty lines and lines
// whose first non-blank character is '#' are skipped. The first row is a header when one of its
// feature fields is not a number. The label column is chosen by the caller (by default the last
// column); every other column is a feature and must hold a finite number. Quoted fields are not
// supported: a '"' anywhere is an error.
//
// ARFF (Weka's attribute-relation file format, dense rows): '%' comment lines, @relation,
// @attribute NAME numeric|real|integer|{v1,v2,...}|string|date [FORMAT], @data, then one row a
// line; keywords in any case, names and values may be quoted with ' or ". The class attribute is
// the one chosen by the caller, else the last nominal attribute, else the last attribute; every
// other attribute is a feature and must be numeric. Missing values ('?') are not supported.
//
// Numbers are read with parse_double of number_parsing.h, as the point reader reads coordinates.
// Every error is a Cli_error carrying the file and, where one applies, the line (1-based; 0 for an
// error about the file as a whole). Columns are numbered from 1 in messages.

#ifndef PROXIMITY_GRAPH_TOOLS_TABLE_READER_H
#define PROXIMITY_GRAPH_TOOLS_TABLE_READER_H

#include "cli_error.h"
#include "number_parsing.h"
#include "point_reader.h"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace pg_cli {

// A table of feature vectors, row-major, with the label of each row.
struct Labelled_table
{
  std::vector<std::string> feature_names;   // "column K" (K counted from 1) when the CSV has no header
  std::vector<double> features;             // rows * dimension numbers, row after row
  std::size_t dimension = 0;
  std::vector<std::string> labels;          // one per row; empty for a QUERY table of features only
  std::size_t rows = 0;
  std::vector<std::size_t> line_of_row;     // line of each row in the input (1-based)

  // Where the labels came from: the label column's name, its 0-based index among the columns of
  // the input and the number of columns of the input. For a QUERY table without labels,
  // label_column == no_label and columns == dimension.
  static constexpr std::size_t no_label = std::size_t(-1);
  std::string label_name;
  std::size_t label_column = no_label;
  std::size_t columns = 0;
  bool has_column_names = false; // a CSV header row or the ARFF declarations named the columns

  bool has_labels() const { return label_column != no_label; }
  const double* row(std::size_t i) const { return features.data() + i * dimension; }
};

enum class Table_format { automatic, csv, arff };

struct Table_options
{
  static constexpr std::size_t default_column = std::size_t(-1);

  // The label column (CSV) or class attribute (ARFF), 0-based. By default the last CSV column and
  // the last nominal ARFF attribute (the last attribute when none is nominal).
  std::size_t label_column = default_column;
  // Chooses the label column by its name in the CSV header or ARFF declarations instead; takes
  // precedence over label_column when not empty.
  std::string label_name;
  // automatic: ARFF when the name ends in .arff or the first line that is neither blank nor a
  // comment starts with '@'; CSV otherwise.
  Table_format format = Table_format::automatic;
};

// The sorted distinct labels of a table.
inline std::vector<std::string> distinct_labels(const Labelled_table& t)
{
  std::set<std::string> s(t.labels.begin(), t.labels.end());
  return std::vector<std::string>(s.begin(), s.end());
}

namespace internal {

inline std::string_view trim_blanks(std::string_view s)
{
  std::size_t b = 0, e = s.size();
  while(b < e && is_blank(s[b])) ++b;
  while(e > b && is_blank(s[e - 1])) --e;
  return s.substr(b, e - b);
}

inline bool starts_with_keyword(std::string_view s, const char* keyword)
{
  const std::size_t n = std::strlen(keyword);
  if(s.size() < n || !iequals(s.substr(0, n), keyword))
    return false;
  return s.size() == n || is_blank(s[n]) || s[n] == '{';
}

inline std::string column_label(std::size_t index, const std::vector<std::string>* names)
{
  std::string s = "column " + std::to_string(index + 1);
  if(names != nullptr && index < names->size() && (*names)[index] != s)
    s += " (" + quoted_token((*names)[index]) + ")";
  return s;
}

inline std::string plural(std::size_t n, const char* word)
{
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

// What the caller wants as the label column.
struct Label_choice
{
  enum Kind { by_default, by_index, by_name } kind = by_default;
  std::size_t index = 0;
  std::string name;

  static Label_choice from(const Table_options& o)
  {
    Label_choice c;
    if(!o.label_name.empty()) {
      c.kind = by_name;
      c.name = o.label_name;
    } else if(o.label_column != Table_options::default_column) {
      c.kind = by_index;
      c.index = o.label_column;
    }
    return c;
  }
};

// Converts rows of fields into a Labelled_table once the layout is known.
class Table_builder
{
public:
  Table_builder(const std::string& name, Labelled_table& out) : name_(name), out_(out) {}

  // `names`: one per column (may be null); `label`: the label column or no_label;
  // `nominal`: the declared values of a nominal ARFF class attribute (may be null).
  void set_layout(std::size_t columns, std::size_t label, const std::vector<std::string>* names,
                  const std::vector<std::string>* nominal, std::size_t line)
  {
    columns_ = columns;
    label_ = label;
    names_ = names;
    nominal_ = nominal;
    out_.columns = columns;
    out_.label_column = label;
    out_.has_column_names = names != nullptr;
    out_.dimension = columns - (label == Labelled_table::no_label ? 0 : 1);
    if(out_.dimension == 0)
      throw Cli_error(name_, line, "the table has no feature column: its only column, " +
                                     column_label(0, names) +
                                     ", is the label (are the fields separated by commas?)");
    out_.feature_names.clear();
    for(std::size_t c = 0; c < columns; ++c) {
      std::string n = (names != nullptr && c < names->size()) ? (*names)[c] : "column " + std::to_string(c + 1);
      if(c == label)
        out_.label_name = n;
      else
        out_.feature_names.push_back(n);
    }
  }

  template <class Fields>
  void add_row(std::size_t line, const Fields& fields)
  {
    for(std::size_t c = 0; c < columns_; ++c) {
      const std::string_view f = fields[c];
      if(c == label_) {
        if(f.empty())
          throw Cli_error(name_, line, "the label in " + column_label(c, names_) + " is empty");
        if(f == "?")
          throw Cli_error(name_, line, "the label in " + column_label(c, names_) +
                                         " is missing ('?'); missing values are not supported");
        if(nominal_ != nullptr && std::find(nominal_->begin(), nominal_->end(), f) == nominal_->end())
          throw Cli_error(name_, line, "the class value " + quoted_token(f) + " in " + column_label(c, names_) +
                                         " is not one of the values declared for the attribute");
        out_.labels.emplace_back(f);
        continue;
      }
      double v = 0;
      const Parse_status st = parse_double(f, v);
      if(st != Parse_status::ok) {
        std::string msg = column_label(c, names_) + ": ";
        if(f.empty())
          msg += "the value is empty; missing values are not supported";
        else if(f == "?")
          msg += "the value is missing ('?'); missing values are not supported";
        else
          msg += "the value " + quoted_token(f) + " " + parse_status_message(st);
        throw Cli_error(name_, line, msg);
      }
      out_.features.push_back(v);
    }
    out_.line_of_row.push_back(line);
    ++out_.rows;
  }

private:
  const std::string& name_;
  Labelled_table& out_;
  std::size_t columns_ = 0;
  std::size_t label_ = Labelled_table::no_label;
  const std::vector<std::string>* names_ = nullptr;
  const std::vector<std::string>* nominal_ = nullptr;
};

// The expected layout of a QUERY table, given its TRAIN table.
struct Query_layout
{
  const Labelled_table* training = nullptr;

  // The label column for a query with `columns` columns; throws when the count fits neither form.
  std::size_t label_for(std::size_t columns, const std::string& name, std::size_t line, const char* what) const
  {
    const std::size_t d = training->dimension;
    if(columns == d)
      return Labelled_table::no_label;
    if(columns == d + 1 && training->label_column != Labelled_table::no_label && training->label_column < columns)
      return training->label_column;
    throw Cli_error(name, line,
                    "the query has " + plural(columns, what) + ", but the training table has " +
                      plural(d, "feature") + ": a query needs " + std::to_string(d) +
                      " (the features only) or " + std::to_string(d + 1) +
                      " (the columns of the training table, the label in column " +
                      std::to_string(training->label_column + 1) + ")");
  }
};

// ----------------------------------------------------------------------------------------------
// CSV

inline void split_csv(std::string_view line, const std::string& name, std::size_t number,
                      std::vector<std::string_view>& fields)
{
  fields.clear();
  std::size_t start = 0;
  for(;;) {
    const std::size_t comma = line.find(',', start);
    const std::size_t length = (comma == std::string_view::npos) ? std::string_view::npos : comma - start;
    const std::string_view f = trim_blanks(line.substr(start, length));
    if(f.find('"') != std::string_view::npos)
      throw Cli_error(name, number, "column " + std::to_string(fields.size() + 1) +
                                      " contains a '\"': quoted CSV fields are not supported");
    fields.push_back(f);
    if(comma == std::string_view::npos)
      break;
    start = comma + 1;
  }
}

inline bool csv_skipped(std::string_view line)
{
  const std::string_view t = trim_blanks(line);
  return t.empty() || t[0] == '#';
}

inline bool is_number_like(std::string_view f)
{
  double v;
  return parse_double(f, v) != Parse_status::not_a_number;   // "nan" counts: it is data, not a name
}

inline Labelled_table parse_csv_table(std::string_view text, const std::string& name,
                                      const Label_choice& choice, const Query_layout* query)
{
  Labelled_table out;
  Table_builder builder(name, out);
  Line_cursor lines(text);
  std::vector<std::string_view> fields;
  std::vector<std::string> header;
  std::size_t columns = 0, first_line = 0;
  std::string_view line;

  while(lines.next(line)) {
    if(csv_skipped(line))
      continue;
    split_csv(line, name, lines.number(), fields);
    if(columns == 0) {
      columns = fields.size();
      first_line = lines.number();
      std::size_t label = Labelled_table::no_label;
      if(query != nullptr) {
        label = query->label_for(columns, name, first_line, "column");
      } else if(choice.kind == Label_choice::by_name) {
        auto it = std::find(fields.begin(), fields.end(), std::string_view(choice.name));
        if(it == fields.end()) {
          // With a label name, the first row is the header; show it.
          std::string msg = "there is no column named " + quoted_token(choice.name) +
                            " in the header row (the first row):";
          for(std::size_t c = 0; c < fields.size() && c < 8; ++c)
            msg += (c == 0 ? " " : ", ") + quoted_token(fields[c]);
          if(fields.size() > 8)
            msg += ", ...";
          throw Cli_error(name, first_line, msg);
        }
        label = std::size_t(it - fields.begin());
      } else if(choice.kind == Label_choice::by_index) {
        if(choice.index >= columns)
          throw Cli_error(name, first_line,
                          "the label column index " + std::to_string(choice.index) +
                            " (0-based) is out of range: the rows have " + plural(columns, "column") +
                            " (indices 0 to " + std::to_string(columns - 1) + ")");
        label = choice.index;
      } else {
        label = columns - 1;
      }
      bool is_header = (choice.kind == Label_choice::by_name && query == nullptr);
      for(std::size_t c = 0; c < columns && !is_header; ++c)
        if(c != label && !is_number_like(fields[c]))
          is_header = true;
      if(is_header) {
        header.assign(fields.begin(), fields.end());
        builder.set_layout(columns, label, &header, nullptr, first_line);
        continue;
      }
      builder.set_layout(columns, label, nullptr, nullptr, first_line);
    } else if(fields.size() != columns) {
      throw Cli_error(name, lines.number(),
                      "expected " + plural(columns, "field") + ", found " + std::to_string(fields.size()) +
                        " (the first row, on line " + std::to_string(first_line) + ", has " +
                        std::to_string(columns) + ")");
    }
    builder.add_row(lines.number(), fields);
  }
  if(out.rows == 0)
    throw Cli_error(name, 0, columns == 0 ? "no data rows in the input"
                                          : "no data rows in the input (only a header row)");
  return out;
}

// ----------------------------------------------------------------------------------------------
// ARFF

struct Arff_attribute
{
  enum Kind { numeric, nominal, string, date };
  std::string name;
  Kind kind = numeric;
  std::vector<std::string> values;   // of a nominal attribute
  std::size_t line = 0;

  const char* kind_name() const
  {
    switch(kind) {
      case numeric: return "numeric";
      case nominal: return "nominal";
      case string: return "string";
      case date: return "date";
    }
    return "?";
  }
};

// Reads one ARFF token at s[i]: a quoted string ('...' or "...", with backslash escapes) or a run of
// characters up to a blank or one of `stops`. Leading blanks are skipped.
inline bool arff_token(std::string_view s, std::size_t& i, const char* stops, std::string& token,
                       const std::string& name, std::size_t line)
{
  while(i < s.size() && is_blank(s[i])) ++i;
  token.clear();
  if(i == s.size())
    return false;
  const char q = s[i];
  if(q == '\'' || q == '"') {
    ++i;
    for(;;) {
      if(i == s.size())
        throw Cli_error(name, line, std::string("unterminated quoted string (no closing ") + q + ")");
      char c = s[i++];
      if(c == q)
        break;
      if(c == '\\' && i < s.size()) {
        c = s[i++];
        if(c == 'n') c = '\n';
        else if(c == 't') c = '\t';
      }
      token.push_back(c);
    }
    return true;
  }
  const std::size_t b = i;
  while(i < s.size() && !is_blank(s[i]) && std::strchr(stops, s[i]) == nullptr) ++i;
  token.assign(s.substr(b, i - b));
  return true;
}

// Splits a comma-separated ARFF list (a data row, or the inside of {...}) into unquoted values.
inline void split_arff_list(std::string_view s, const std::string& name, std::size_t line,
                            std::vector<std::string>& values)
{
  values.clear();
  std::size_t i = 0;
  for(;;) {
    std::string v;
    while(i < s.size() && is_blank(s[i])) ++i;
    if(i < s.size() && (s[i] == '\'' || s[i] == '"')) {
      arff_token(s, i, ",", v, name, line);
      while(i < s.size() && is_blank(s[i])) ++i;
      if(i < s.size() && s[i] != ',')
        throw Cli_error(name, line, "unexpected text after the quoted value " + quoted_token(v));
    } else {
      const std::size_t comma = s.find(',', i);
      v.assign(trim_blanks(s.substr(i, comma == std::string_view::npos ? std::string_view::npos : comma - i)));
      i = comma == std::string_view::npos ? s.size() : comma;
    }
    values.push_back(std::move(v));
    if(i >= s.size())
      break;
    ++i;   // the comma
  }
}

inline Arff_attribute parse_arff_attribute(std::string_view line, const std::string& name, std::size_t number)
{
  Arff_attribute a;
  a.line = number;
  std::size_t i = std::strlen("@attribute");
  if(!arff_token(line, i, "{", a.name, name, number) || a.name.empty())
    throw Cli_error(name, number, "@attribute without a name");
  const std::string_view type = trim_blanks(line.substr(i));
  if(type.empty())
    throw Cli_error(name, number, "@attribute " + quoted_token(a.name) + " without a type");
  if(type[0] == '{') {
    if(type.back() != '}')
      throw Cli_error(name, number, "the values of the nominal attribute " + quoted_token(a.name) +
                                      " do not end with '}'");
    a.kind = Arff_attribute::nominal;
    split_arff_list(type.substr(1, type.size() - 2), name, number, a.values);
    if(a.values.size() == 1 && a.values[0].empty())
      throw Cli_error(name, number, "the nominal attribute " + quoted_token(a.name) + " declares no values");
    return a;
  }
  std::size_t j = 0;
  std::string keyword;
  arff_token(type, j, "", keyword, name, number);
  if(iequals(keyword, "numeric") || iequals(keyword, "real") || iequals(keyword, "integer"))
    a.kind = Arff_attribute::numeric;
  else if(iequals(keyword, "string"))
    a.kind = Arff_attribute::string;
  else if(iequals(keyword, "date"))
    a.kind = Arff_attribute::date;
  else if(iequals(keyword, "relational"))
    throw Cli_error(name, number, "relational attributes (" + quoted_token(a.name) + ") are not supported");
  else
    throw Cli_error(name, number, "unknown type " + quoted_token(keyword) + " of the attribute " +
                                    quoted_token(a.name) +
                                    " (expected numeric, real, integer, {values}, string or date)");
  if(a.kind != Arff_attribute::date && !trim_blanks(type.substr(j)).empty())
    throw Cli_error(name, number, "unexpected text after the type of the attribute " + quoted_token(a.name));
  return a;
}

inline Labelled_table parse_arff_table(std::string_view text, const std::string& name,
                                       const Label_choice& choice, const Query_layout* query)
{
  Labelled_table out;
  Table_builder builder(name, out);
  Line_cursor lines(text);
  std::vector<Arff_attribute> attributes;
  std::vector<std::string> names;
  std::vector<std::string> values;
  std::vector<std::string_view> views;
  std::string_view line;
  bool in_data = false;
  std::size_t data_line = 0;

  while(lines.next(line)) {
    const std::string_view t = trim_blanks(line);
    if(t.empty() || t[0] == '%')
      continue;
    const std::size_t number = lines.number();
    if(!in_data) {
      if(starts_with_keyword(t, "@relation")) {
        continue;
      } else if(starts_with_keyword(t, "@attribute")) {
        attributes.push_back(parse_arff_attribute(t, name, number));
        continue;
      } else if(starts_with_keyword(t, "@data")) {
        if(!trim_blanks(t.substr(5)).empty())
          throw Cli_error(name, number, "unexpected text after @data");
        if(attributes.empty())
          throw Cli_error(name, number, "@data before any @attribute declaration");
        in_data = true;
        data_line = number;
        // The layout: the class attribute, and only numeric attributes as features.
        std::size_t label = Labelled_table::no_label;
        const std::size_t n = attributes.size();
        if(query != nullptr) {
          label = query->label_for(n, name, number, "attribute");
        } else if(choice.kind == Label_choice::by_name) {
          std::size_t k = 0;
          while(k < n && attributes[k].name != choice.name) ++k;
          if(k == n)
            throw Cli_error(name, number, "no @attribute is named " + quoted_token(choice.name));
          label = k;
        } else if(choice.kind == Label_choice::by_index) {
          if(choice.index >= n)
            throw Cli_error(name, number,
                            "the class attribute index " + std::to_string(choice.index) +
                              " (0-based) is out of range: the header declares " + plural(n, "attribute") +
                              " (indices 0 to " + std::to_string(n - 1) + ")");
          label = choice.index;
        } else {
          label = n - 1;
          for(std::size_t k = n; k-- > 0;)
            if(attributes[k].kind == Arff_attribute::nominal) { label = k; break; }
        }
        for(std::size_t k = 0; k < n; ++k) {
          if(k == label || attributes[k].kind == Arff_attribute::numeric)
            continue;
          std::string msg = "the attribute " + quoted_token(attributes[k].name) + " is " +
                            attributes[k].kind_name() + "; only numeric attributes can be features";
          if(label != Labelled_table::no_label)
            msg += " (the class attribute is " + quoted_token(attributes[label].name) + ")";
          throw Cli_error(name, attributes[k].line, msg);
        }
        for(const Arff_attribute& a : attributes) names.push_back(a.name);
        const std::vector<std::string>* nominal =
          (label != Labelled_table::no_label && attributes[label].kind == Arff_attribute::nominal)
            ? &attributes[label].values : nullptr;
        builder.set_layout(n, label, &names, nominal, number);
        continue;
      }
      if(t[0] == '@')
        throw Cli_error(name, number, "unknown ARFF declaration " + quoted_token(t.substr(0, t.find_first_of(" \t"))) +
                                        " (expected @relation, @attribute or @data)");
      throw Cli_error(name, number, "a data row before @data (expected @relation, @attribute or @data)");
    }
    if(t[0] == '{')
      throw Cli_error(name, number, "sparse ARFF rows ({index value, ...}) are not supported");
    split_arff_list(t, name, number, values);
    if(values.size() != attributes.size())
      throw Cli_error(name, number, "expected " + plural(attributes.size(), "value") +
                                      " (one per @attribute), found " + std::to_string(values.size()));
    views.assign(values.begin(), values.end());
    builder.add_row(number, views);
  }
  if(!in_data)
    throw Cli_error(name, 0, "no @data section in the ARFF input");
  if(out.rows == 0)
    throw Cli_error(name, 0, "no data rows in the input (nothing after @data on line " +
                               std::to_string(data_line) + ")");
  return out;
}

inline bool looks_like_arff(std::string_view text, const std::string& name)
{
  if(has_extension(name, ".arff"))
    return true;
  Line_cursor lines(text);
  std::string_view line;
  while(lines.next(line)) {
    const std::string_view t = trim_blanks(line);
    if(t.empty() || t[0] == '%' || t[0] == '#')
      continue;
    return t[0] == '@';
  }
  return false;
}

inline Labelled_table parse_table(std::string_view text, const std::string& name, const Table_options& options,
                                  const Query_layout* query)
{
  const bool arff = options.format == Table_format::arff ||
                    (options.format == Table_format::automatic && looks_like_arff(text, name));
  const Label_choice choice = Label_choice::from(options);
  return arff ? parse_arff_table(text, name, choice, query) : parse_csv_table(text, name, choice, query);
}

} // namespace internal

// Parses a TRAIN table from `text`; `name` is the file name used in messages (and, with
// Table_format::automatic, to recognise ARFF by its extension). A training table needs at least
// one data row and at least two classes.
inline Labelled_table parse_training_table(std::string_view text, const std::string& name,
                                           const Table_options& options = Table_options())
{
  Labelled_table t = internal::parse_table(text, name, options, nullptr);
  const std::vector<std::string> classes = distinct_labels(t);
  if(classes.size() < 2)
    throw Cli_error(name, 0, "all " + internal::plural(t.rows, "row") + " of the training table have the same label, " +
                               internal::quoted_token(classes.front()) +
                               ": classification needs at least two classes");
  return t;
}

// Parses a QUERY table for `training`: its rows have either the features only (as many columns as
// the training table has features) or the columns of the training table, the label in the same
// column (the labels are then kept, e.g. to measure the accuracy). The label column options are
// not used for a query; the format options are.
inline Labelled_table parse_query_table(std::string_view text, const std::string& name,
                                        const Labelled_table& training,
                                        const Table_options& options = Table_options())
{
  internal::Query_layout layout;
  layout.training = &training;
  return internal::parse_table(text, name, options, &layout);
}

// Reads a TRAIN table from a file ("-" for standard input).
inline Labelled_table read_training_table(const std::string& path, const Table_options& options = Table_options())
{
  Input_text text(path);
  return parse_training_table(text.view(), display_name(path), options);
}

// Reads a QUERY table for `training` from a file ("-" for standard input).
inline Labelled_table read_query_table(const std::string& path, const Labelled_table& training,
                                       const Table_options& options = Table_options())
{
  Input_text text(path);
  return parse_query_table(text.view(), display_name(path), training, options);
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_TABLE_READER_H
