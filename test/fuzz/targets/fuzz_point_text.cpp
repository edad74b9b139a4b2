// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fuzz target of the point text reader, parse_point_text() of tools/point_reader.h, with the two
// number types of the graph commands: doubles (Double_parser) and exact coordinates (Exact_parser,
// --exact-input), with the dimension range of the graphs of any dimension; the doubles also with
// the range of the triangulation graphs (2 or 3) and of the surface command's clouds (3 to 6).
// Checked on every result: the dimension is in the range, every point has that many coordinates,
// the line numbers increase strictly and name lines of the text, the doubles are finite; every
// refusal is a Cli_error naming a line of the text (or none). When both number types read the
// text they find the same points, and the nearest double of each exact coordinate is the double
// read. What was read, written again (with comments, blank lines and the three line ends), reads
// back as the same points on the lines where they were written.

#include "fuzz_check.h"
#include "point_reader.h"
#include "commands/graph_numbers.h"

#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

using namespace pg_cli;

namespace {

Dimension_range range(int min, int max)
{
  Dimension_range d;
  d.min = min;
  d.max = max;
  d.graph = "the fuzzed graph";
  return d;
}

const std::string file_name = "fuzz.txt";

template <class Number>
void check_points(const Raw_points<Number>& raw, const Dimension_range& dims, std::size_t text_lines)
{
  FUZZ_CHECK(dims.contains(raw.dimension), "the dimension is in the accepted range");
  FUZZ_CHECK(raw.coordinates.size() == std::size_t(raw.dimension) * raw.lines.size(),
             "every point has the dimension's number of coordinates, and a line number");
  FUZZ_CHECK(raw.size() == raw.lines.size() && raw.size() > 0, "at least one point");
  FUZZ_CHECK(raw.lines.front() >= 1 && raw.lines.back() <= text_lines, "line numbers of the text");
  for(std::size_t i = 1; i < raw.lines.size(); ++i)
    FUZZ_CHECK(raw.lines[i - 1] < raw.lines[i], "line numbers increase strictly");
}

// Reads `text`; false when the reader refused it, as it may.
template <class Number, class Parser>
bool read(std::string_view text, const Dimension_range& dims, Parser parser, bool exact, Raw_points<Number>& raw)
{
  const std::size_t lines = line_count(text);
  try {
    raw = parse_point_text<Number>(text, file_name, dims, parser,
                                   [exact](std::string_view t, Parse_status st) { return token_hint(t, st, exact); },
                                   nullptr);
  } catch(const Cli_error& e) {
    check_refusal(e, file_name, lines);
    return false;
  }
  check_points(raw, dims, lines);
  return true;
}

std::string text_of(double x) { return decimal(x); }

// The exact value as the fraction p/q that parse_rational() reads.
std::string text_of(const Exact_coordinate& x)
{
  std::ostringstream s;
  s << x.value.exact();
  return s.str();
}

bool same(double a, double b) { return a == b && std::signbit(a) == std::signbit(b); }
bool same(const Exact_coordinate& a, const Exact_coordinate& b) { return a.value == b.value && a.nearest == b.nearest; }

// Writes the points of `raw` as a point text, after a comment line, each point on its own line
// with one of LF, CRLF and CR after it and a blank line after every third, then reads that text:
// the same points, on the lines where they were written.
template <class Number, class Parser>
void check_rewritten(const Raw_points<Number>& raw, Parser parser, bool exact)
{
  static const char* const ends[] = {"\n", "\r\n", "\r"};
  std::string text = "# written again\n";
  std::vector<std::size_t> lines;
  std::size_t line = 2;
  const std::size_t d = std::size_t(raw.dimension);
  for(std::size_t i = 0; i < raw.size(); ++i) {
    for(std::size_t k = 0; k < d; ++k)
      text += (k == 0 ? "" : (k % 2 ? " " : "\t")) + text_of(raw.coordinates[i * d + k]);
    text += i % 4 == 1 ? "  # a comment" : "";
    text += ends[i % 3];
    lines.push_back(line++);
    if(i % 3 == 0) {   // after an LF: after a CR, an LF would make one CRLF line end
      text += "\n";
      ++line;
    }
  }
  Raw_points<Number> again;
  const bool read_again = read<Number>(text, range(2, Dimension_range::unbounded), parser, exact, again);
  FUZZ_CHECK(read_again, "the points read, written again, are read");
  FUZZ_CHECK(again.dimension == raw.dimension && again.lines == lines, "written again: the same lines");
  for(std::size_t i = 0; i < raw.coordinates.size(); ++i)
    FUZZ_CHECK(same(again.coordinates[i], raw.coordinates[i]), "written again: the same coordinates");
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const Dimension_range any = range(2, Dimension_range::unbounded);

  Raw_points<double> doubles;
  const bool doubles_read = read<double>(text, any, Double_parser(), false, doubles);
  if(doubles_read) {
    for(double x : doubles.coordinates)
      FUZZ_CHECK(std::isfinite(x), "the doubles read are finite");
    check_rewritten(doubles, Double_parser(), false);
  }

  // The exact read keeps why it refused a token, for the comparison with the doubles below.
  Parse_status exact_refusal = Parse_status::ok;
  const auto exact_parser = [&exact_refusal](std::string_view t, Exact_coordinate& v) {
    const Parse_status st = Exact_parser()(t, v);
    if(st != Parse_status::ok)
      exact_refusal = st;
    return st;
  };
  Raw_points<Exact_coordinate> exact;
  const bool exact_read = read<Exact_coordinate>(text, any, exact_parser, true, exact);
  if(exact_read) {
    // --exact-input reads numbers beyond the doubles too ("1e400"); only those, from halfway
    // between DBL_MAX and 2^1024 on, have no finite nearest double.
    const Exact_FT overflow = Exact_FT(DBL_MAX) + Exact_FT(std::ldexp(1.0, 970));
    for(const Exact_coordinate& x : exact.coordinates)
      FUZZ_CHECK(std::isfinite(x.nearest) == (CGAL::abs(x.value) < overflow),
                 "the nearest double of an exact coordinate is finite unless it is beyond the doubles");
    check_rewritten(exact, Exact_parser(), true);
  }

  if(doubles_read && exact_read) {
    FUZZ_CHECK(doubles.dimension == exact.dimension && doubles.lines == exact.lines,
               "both number types find the same points");
    for(std::size_t i = 0; i < doubles.coordinates.size(); ++i)
      FUZZ_CHECK(exact.coordinates[i].nearest == doubles.coordinates[i],
                 "the nearest double of an exact coordinate is the double read");
  }
  // What the doubles read, the exact coordinates read, unless an exponent is over the cap of the
  // exact arithmetic ("0e999999999").
  if(doubles_read && !exact_read)
    FUZZ_CHECK(exact_refusal == Parse_status::exponent_too_large,
               "the exact coordinates read what the doubles read, but for exponents over the cap");

  for(const Dimension_range& dims : {range(2, 3), range(3, 6)}) {
    Raw_points<double> other;
    const bool other_read = read<double>(text, dims, Double_parser(), false, other);
    FUZZ_CHECK(other_read == (doubles_read && dims.contains(doubles.dimension)),
               "a narrower dimension range refuses the other dimensions, and only those");
    if(other_read)
      FUZZ_CHECK(other.lines == doubles.lines && other.coordinates == doubles.coordinates,
                 "the dimension range changes only which dimensions are accepted");
  }
  return 0;
}
