// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The two number types of the graph commands: coordinates read as the nearest double (Epick), or
// exactly with --exact-input (Epeck), and the kernels and point types that go with each.

#ifndef PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_NUMBERS_H
#define PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_NUMBERS_H

#include "cli_error.h"
#include "number_parsing.h"
#include "point_reader.h"

#include <CGAL/Epeck_d.h>
#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <string>
#include <string_view>

namespace pg_cli {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Inexact_kernel;
typedef CGAL::Exact_predicates_exact_constructions_kernel Exact_kernel;
typedef Exact_kernel::FT Exact_FT;

// Advice added to the message about a token that is not a number.
inline std::string token_hint(std::string_view token, Parse_status st, bool exact)
{
  if(st != Parse_status::not_a_number) return std::string();
  if(!exact && token.find('/') != std::string_view::npos) return " (fractions need --exact-input)";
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
    if(st != Parse_status::ok) return st;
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

// A number option (--beta, --radius) read like the coordinates: as the nearest double, or exactly
// with --exact-input.
template <class FT>
struct Real_parameter
{
  FT value;
  double approximation;
  std::string exact_text;   // canonical p/q with --exact-input
};

// Reads `text` for `option`; `acceptable(value)` returns the problem with a readable value, or an
// empty string.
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
  if(!problem.empty()) throw Cli_error(std::string(option) + " " + problem + ", got " + internal::quoted_token(text));
  b.approximation = nearest_double(v);
  if(exact) {
    Rational r;
    parse_rational(text, r);
    b.exact_text = r.to_string();
  }
  return b;
}

// The d-dimensional kernel of each kernel, for points of a dimension fixed at run time.
template <class K> struct Kernel_d;
template <> struct Kernel_d<Inexact_kernel> { typedef CGAL::Epick_d<CGAL::Dynamic_dimension_tag> type; };
template <> struct Kernel_d<Exact_kernel> { typedef CGAL::Epeck_d<CGAL::Dynamic_dimension_tag> type; };

// The point type for dimension Dim: Point_2 and Point_3 of the kernel K, and for Dim = 0 (any
// dimension) Point_d of its d-dimensional kernel.
template <class K, int Dim> struct Point_type;
template <class K> struct Point_type<K, 0> { typedef typename Kernel_d<K>::type::Point_d type; };
template <class K> struct Point_type<K, 2> { typedef typename K::Point_2 type; };
template <class K> struct Point_type<K, 3> { typedef typename K::Point_3 type; };

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_NUMBERS_H
