// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The vertices of PLY and OFF files, read strictly: the whole header is checked, and the body must
// hold exactly what the header announces, so that no vertex is ever dropped or renumbered. Every
// malformed file is a Cli_error naming the line (ASCII), or the vertex and byte offset (binary PLY).
//
// PLY: format ascii, binary_little_endian or binary_big_endian 1.0; any elements with properties of
// the eight PLY types and lists; the element `vertex` must have the scalar properties x, y and z
// (of any type). The other elements are read only to check their size; in ASCII, each record is one
// line. Vertices of binary files are named "vertex K (counting from 1)", as the lines count.
//
// OFF: the keyword [ST][C][N][n]OFF (3D vertices only), the counts `nv nf ne` (on the keyword line or
// after it), nv vertex lines (x y z, a normal for N, a colour of 3 or 4 numbers for C, 2 texture
// coordinates for ST), nf face lines `k i1 .. ik [colour of up to 4 numbers]`, then nothing but
// comments. '#' starts a comment.
//
// Both: LF, CRLF and CR alone end a line; a UTF-8 byte order mark at the start is skipped.

#ifndef PROXIMITY_GRAPH_TOOLS_MESH_FILE_READER_H
#define PROXIMITY_GRAPH_TOOLS_MESH_FILE_READER_H

#include "cli_error.h"
#include "input_text.h"
#include "number_parsing.h"
#include "point_reader.h"
#include "progress.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace pg_cli {
namespace internal {
namespace mesh_io {

// ---------------------------------------------------------------------------------------------
// Lines and tokens


// Splits `line` at blanks; with `comments`, '#' ends it.
inline void split_tokens(std::string_view line, bool comments, std::vector<std::string_view>& tokens)
{
  tokens.clear();
  std::size_t i = 0;
  for(;;) {
    while(i < line.size() && is_blank(line[i])) ++i;
    if(i == line.size() || (comments && line[i] == '#'))
      return;
    const std::size_t start = i;
    while(i < line.size() && !is_blank(line[i]) && !(comments && line[i] == '#')) ++i;
    tokens.push_back(line.substr(start, i - start));
  }
}

// The next line with tokens; false at the end of the text.
inline bool next_content_line(Line_cursor& cursor, bool comments, std::vector<std::string_view>& tokens,
                              Progress* progress)
{
  std::string_view line;
  while(cursor.next(line)) {
    split_tokens(line, comments, tokens);
    if(!tokens.empty()) {
      cursor.report(progress);
      return true;
    }
  }
  return false;
}

// The whole of `t` as an integer, with an optional '+' or '-'.
inline bool parse_integer(std::string_view t, long long& value)
{
  const char* first = t.data();
  const char* const last = first + t.size();
  if(first != last && *first == '+') {
    ++first;
    if(first != last && *first == '-')
      return false;
  }
  const auto r = std::from_chars(first, last, value);
  return first != last && r.ec == std::errc() && r.ptr == last;
}

// The whole of `t` as a count: decimal digits only.
inline bool parse_count(std::string_view t, std::uint64_t& value)
{
  const auto r = std::from_chars(t.data(), t.data() + t.size(), value);
  return !t.empty() && t[0] != '-' && r.ec == std::errc() && r.ptr == t.data() + t.size();
}

inline std::string counted(std::uint64_t n, const std::string& one, const std::string& many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// Room for at most `count` items of at least `min_bytes` each in `remaining` bytes: what may be
// reserved before the data is seen.
inline std::size_t reservable(std::uint64_t count, std::size_t remaining, std::size_t min_bytes)
{
  const std::uint64_t room = remaining / std::max<std::size_t>(min_bytes, 1) + 1;
  return std::size_t(std::min(count, room));
}

// ---------------------------------------------------------------------------------------------
// PLY header

enum class Ply_type : unsigned char { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct Ply_type_info
{
  const char* name;
  const char* alias;
  std::size_t size;
  bool is_integer;
  long long min, max;   // of the integer types
};

inline const Ply_type_info& type_info(Ply_type t)
{
  static const Ply_type_info table[] = {
    {"char", "int8", 1, true, -128, 127},
    {"uchar", "uint8", 1, true, 0, 255},
    {"short", "int16", 2, true, -32768, 32767},
    {"ushort", "uint16", 2, true, 0, 65535},
    {"int", "int32", 4, true, -2147483648LL, 2147483647LL},
    {"uint", "uint32", 4, true, 0, 4294967295LL},
    {"float", "float32", 4, false, 0, 0},
    {"double", "float64", 8, false, 0, 0}};
  return table[int(t)];
}

inline bool parse_type(std::string_view t, Ply_type& type)
{
  for(int i = 0; i <= int(Ply_type::float64); ++i) {
    const Ply_type_info& info = type_info(Ply_type(i));
    if(t == info.name || t == info.alias) {
      type = Ply_type(i);
      return true;
    }
  }
  return false;
}

struct Ply_property
{
  std::string name;
  bool is_list = false;
  Ply_type count_type = Ply_type::uint8;   // of a list
  Ply_type type = Ply_type::float32;       // of the value, or of the items of a list
  int coordinate = -1;                     // 0, 1, 2 for x, y, z of the vertex element
};

struct Ply_element
{
  std::string name;
  std::uint64_t count = 0;
  std::size_t line = 0;
  std::vector<Ply_property> properties;

  bool has_lists() const
  {
    return std::any_of(properties.begin(), properties.end(), [](const Ply_property& p) { return p.is_list; });
  }
  // Bytes of one binary record, lists counted by their length only.
  std::size_t min_record_bytes() const
  {
    std::size_t n = 0;
    for(const Ply_property& p : properties)
      n += type_info(p.is_list ? p.count_type : p.type).size;
    return n;
  }
};

enum class Ply_format { ascii, binary_little_endian, binary_big_endian };

struct Ply_header
{
  Ply_format format = Ply_format::ascii;
  std::vector<Ply_element> elements;
  std::size_t vertex_element = 0;   // index in `elements`
  std::size_t body_offset = 0;      // of the first byte after the header
};

inline std::string element_list(const Ply_header& h)
{
  std::string s;
  for(const Ply_element& e : h.elements)
    s += (s.empty() ? "" : ", ") + std::string("element ") + e.name + " " + std::to_string(e.count) +
         " on line " + std::to_string(e.line);
  return s;
}

// The names of elements and properties appear in messages as they are: a control character (a NUL
// would cut the message short, an escape would reach the terminal) is refused here.
inline void check_name(std::string_view n, const char* what, const std::string& name, std::size_t line)
{
  for(char c : n)
    if(static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      throw Cli_error(name, line, std::string("the ") + what + " name " + quoted_token(n) +
                                    " contains a control character");
}

// Reads a `property` line (tokens[0] is "property") into `element`.
inline void read_property_line(const std::vector<std::string_view>& tokens, Ply_element& element,
                               const std::string& name, std::size_t line)
{
  Ply_property p;
  std::size_t name_at = 2;
  if(tokens.size() >= 2 && tokens[1] == "list") {
    if(tokens.size() != 5)
      throw Cli_error(name, line, "a list property line is 'property list COUNT_TYPE ITEM_TYPE NAME'");
    p.is_list = true;
    if(!parse_type(tokens[2], p.count_type))
      throw Cli_error(name, line, "unknown PLY type " + quoted_token(tokens[2]));
    if(!type_info(p.count_type).is_integer)
      throw Cli_error(name, line, "the length of a list must have an integer type, not " + quoted_token(tokens[2]));
    if(!parse_type(tokens[3], p.type))
      throw Cli_error(name, line, "unknown PLY type " + quoted_token(tokens[3]));
    name_at = 4;
  } else {
    if(tokens.size() != 3)
      throw Cli_error(name, line, "a property line is 'property TYPE NAME' or 'property list COUNT_TYPE ITEM_TYPE NAME'");
    if(!parse_type(tokens[1], p.type))
      throw Cli_error(name, line, "unknown PLY type " + quoted_token(tokens[1]));
  }
  check_name(tokens[name_at], "property", name, line);
  p.name = std::string(tokens[name_at]);
  for(const Ply_property& q : element.properties)
    if(q.name == p.name)
      throw Cli_error(name, line, "element '" + element.name + "' has two properties named " + quoted_token(p.name));
  if(element.name == "vertex" && p.name.size() == 1 && p.name[0] >= 'x' && p.name[0] <= 'z') {
    if(p.is_list)
      throw Cli_error(name, line, "vertex property " + quoted_token(p.name) + " is a list; a coordinate must be one number");
    p.coordinate = p.name[0] - 'x';
  }
  element.properties.push_back(std::move(p));
}

// Reads an `element` line (tokens[0] is "element").
inline Ply_element read_element_line(const std::vector<std::string_view>& tokens, const Ply_header& header,
                                     const std::string& name, std::size_t line)
{
  if(tokens.size() != 3)
    throw Cli_error(name, line, "an element line is 'element NAME COUNT'");
  check_name(tokens[1], "element", name, line);
  Ply_element e;
  e.name = std::string(tokens[1]);
  e.line = line;
  for(const Ply_element& f : header.elements)
    if(f.name == e.name)
      throw Cli_error(name, line, "element " + quoted_token(e.name) + " is declared twice (first on line " +
                                    std::to_string(f.line) + ")");
  if(!parse_count(tokens[2], e.count))
    throw Cli_error(name, line, "the count of element " + quoted_token(e.name) + ", " + quoted_token(tokens[2]) +
                                  ", is not a non-negative integer");
  return e;
}

// Checks what a finished element needs: properties when it has records, x, y, z for the vertices.
inline void check_element(const Ply_element& e, const std::string& name)
{
  if(e.properties.empty() && e.count > 0)
    throw Cli_error(name, e.line, "element " + quoted_token(e.name) + " has records but no properties");
  if(e.name != "vertex")
    return;
  for(const char* c : {"x", "y", "z"})
    if(std::none_of(e.properties.begin(), e.properties.end(), [&](const Ply_property& p) { return p.name == c; }))
      throw Cli_error(name, e.line, std::string("the vertex element has no property '") + c + "'");
}

inline void read_format_line(const std::vector<std::string_view>& tokens, Ply_header& header, bool& seen,
                             const std::string& name, std::size_t line)
{
  if(seen)
    throw Cli_error(name, line, "a second format line");
  if(tokens.size() != 3)
    throw Cli_error(name, line, "a format line is 'format ascii 1.0' (or binary_little_endian, binary_big_endian)");
  if(tokens[1] == "ascii")
    header.format = Ply_format::ascii;
  else if(tokens[1] == "binary_little_endian")
    header.format = Ply_format::binary_little_endian;
  else if(tokens[1] == "binary_big_endian")
    header.format = Ply_format::binary_big_endian;
  else
    throw Cli_error(name, line, "unknown PLY format " + quoted_token(tokens[1]) +
                                  " (ascii, binary_little_endian or binary_big_endian)");
  if(tokens[2] != "1.0")
    throw Cli_error(name, line, "unsupported PLY version " + quoted_token(tokens[2]) + " (1.0 only)");
  seen = true;
}

// Reads the header up to and including its end_header line; `cursor` is then at the body.
inline Ply_header read_ply_header(Line_cursor& cursor, const std::string& name)
{
  std::string_view line;
  std::vector<std::string_view> tokens;
  if(!cursor.next(line))
    throw Cli_error(name, 0, "the file is empty");
  split_tokens(line, false, tokens);
  if(tokens.empty() || tokens[0] != "ply")
    throw Cli_error(name, 0, "not a PLY file: it does not start with a line 'ply'");
  if(tokens.size() != 1)
    throw Cli_error(name, cursor.number(), "unexpected text after 'ply'");
  const Line_end magic_end = cursor.line_end();

  Ply_header header;
  bool format_seen = false;
  while(cursor.next(line)) {
    const std::size_t at = cursor.number();
    split_tokens(line, false, tokens);
    if(tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info")
      continue;
    const std::string_view key = tokens[0];
    if(key == "format") {
      read_format_line(tokens, header, format_seen, name, at);
    } else if(key == "element" || key == "property" || key == "end_header") {
      if(!format_seen)
        throw Cli_error(name, at, "'" + std::string(key) + "' before the format line");
      if(key == "element") {
        if(!header.elements.empty())
          check_element(header.elements.back(), name);
        header.elements.push_back(read_element_line(tokens, header, name, at));
      } else if(key == "property") {
        if(header.elements.empty())
          throw Cli_error(name, at, "a property line before any element line");
        read_property_line(tokens, header.elements.back(), name, at);
      } else {
        if(tokens.size() != 1)
          throw Cli_error(name, at, "unexpected text after 'end_header'");
        if(!header.elements.empty())
          check_element(header.elements.back(), name);
        const auto v = std::find_if(header.elements.begin(), header.elements.end(),
                                    [](const Ply_element& e) { return e.name == "vertex"; });
        if(v == header.elements.end())
          throw Cli_error(name, at, "the header declares no vertex element");
        if(v->count == 0)
          throw Cli_error(name, v->line, "no points in the input: the header announces 0 vertices");
        header.vertex_element = std::size_t(v - header.elements.begin());
        // A header of lines ended by CR alone ends so too: an LF after the last CR is the first byte
        // of a binary body, not the end of a CRLF.
        header.body_offset = cursor.offset();
        if(magic_end == Line_end::cr && cursor.line_end() == Line_end::crlf)
          --header.body_offset;
        return header;
      }
    } else {
      throw Cli_error(name, at, "unknown PLY header keyword " + quoted_token(key) +
                                  " (format, comment, obj_info, element, property or end_header)");
    }
  }
  throw Cli_error(name, cursor.number(), "the file ends in the header: no end_header line");
}

// ---------------------------------------------------------------------------------------------
// PLY body, ASCII

inline std::string record_name(const Ply_element& e, std::uint64_t index)
{
  return e.name + " " + std::to_string(index + 1) + " of " + std::to_string(e.count);
}

// Checks one value token of `p`'s type; the value of a coordinate goes to `xyz`.
inline void read_ascii_value(std::string_view token, Ply_type type, const Ply_property& p, double* xyz,
                             const std::string& what, const std::string& name, std::size_t line)
{
  const Ply_type_info& info = type_info(type);
  const std::string shown = quoted_token(token) + " (property " + p.name + ", " + info.name + ")";
  if(info.is_integer) {
    long long v = 0;
    if(!parse_integer(token, v))
      throw Cli_error(name, line, what + ": " + shown + " is not an integer");
    if(v < info.min || v > info.max)
      throw Cli_error(name, line, what + ": " + shown + " is out of the range of its type");
    if(p.coordinate >= 0 && xyz != nullptr)
      xyz[p.coordinate] = double(v);
    return;
  }
  double v = 0;
  const Parse_status st = parse_double(token, v);
  if(p.coordinate >= 0 && xyz != nullptr) {
    if(st != Parse_status::ok)
      throw Cli_error(name, line, what + ": coordinate " + shown + " " + parse_status_message(st));
    xyz[p.coordinate] = v;
  } else if(st != Parse_status::ok && st != Parse_status::not_finite) {
    throw Cli_error(name, line, what + ": " + shown + " " + parse_status_message(st));
  }
}

// Checks that `tokens` are exactly one record of `e`; x, y, z go to `xyz` when it is not null.
inline void read_ascii_record(const Ply_element& e, std::uint64_t index, const std::vector<std::string_view>& tokens,
                              double* xyz, const std::string& name, std::size_t line)
{
  const std::string what = record_name(e, index);
  std::size_t t = 0;
  auto too_few = [&](const Ply_property& p) {
    return Cli_error(name, line, what + ": the line ends before property " + quoted_token(p.name) + " (" +
                                   counted(tokens.size(), "value", "values") + " on the line)");
  };
  for(const Ply_property& p : e.properties) {
    if(t == tokens.size())
      throw too_few(p);
    if(!p.is_list) {
      read_ascii_value(tokens[t++], p.type, p, xyz, what, name, line);
      continue;
    }
    long long n = 0;
    const Ply_type_info& ci = type_info(p.count_type);
    if(!parse_integer(tokens[t], n) || n < 0 || n > ci.max)
      throw Cli_error(name, line, what + ": the length of list " + quoted_token(p.name) + ", " +
                                    quoted_token(tokens[t]) + ", is not a valid " + ci.name);
    ++t;
    if(std::uint64_t(n) > tokens.size() - t)
      throw Cli_error(name, line, what + ": list " + quoted_token(p.name) + " announces " +
                                    counted(std::uint64_t(n), "value", "values") + ", but the line holds " +
                                    std::to_string(tokens.size() - t) + " more");
    for(long long i = 0; i < n; ++i)
      read_ascii_value(tokens[t++], p.type, p, nullptr, what, name, line);
  }
  if(t != tokens.size())
    throw Cli_error(name, line, what + ": " + counted(tokens.size() - t, "value", "values") +
                                  " more than the properties of element '" + e.name + "' (line " +
                                  std::to_string(e.line) + ")");
}

inline Raw_points<double> read_ply_ascii_body(const Ply_header& h, Line_cursor& cursor, const std::string& name,
                                              Progress* progress)
{
  Raw_points<double> result;
  result.dimension = 3;
  const Ply_element& v = h.elements[h.vertex_element];
  const std::size_t n = reservable(v.count, cursor.remaining(), 2 * v.properties.size());
  result.coordinates.reserve(3 * n);
  result.lines.reserve(n);

  std::vector<std::string_view> tokens;
  for(const Ply_element& e : h.elements) {
    const bool is_vertex = (&e == &v);
    for(std::uint64_t i = 0; i < e.count; ++i) {
      if(!next_content_line(cursor, false, tokens, progress)) {
        const std::string many = e.name == "vertex" ? std::string("vertices") : e.name + "s";
        throw Cli_error(name, 0, "the file ends after " + std::to_string(i) + " of the " +
                                   counted(e.count, e.name, many) + " that the header (line " +
                                   std::to_string(e.line) + ") announces");
      }
      double xyz[3] = {0, 0, 0};
      read_ascii_record(e, i, tokens, is_vertex ? xyz : nullptr, name, cursor.number());
      if(is_vertex) {
        result.coordinates.insert(result.coordinates.end(), xyz, xyz + 3);
        result.lines.push_back(cursor.number());
      }
    }
  }
  if(next_content_line(cursor, false, tokens, progress))
    throw Cli_error(name, cursor.number(), "more data than the header announces (" + element_list(h) + ")");
  return result;
}

// ---------------------------------------------------------------------------------------------
// PLY body, binary

// A number of the given type and byte order at `p`, read the same way on any host.
inline double binary_value(const unsigned char* p, Ply_type type, bool big_endian)
{
  const std::size_t size = type_info(type).size;
  std::uint64_t u = 0;
  for(std::size_t i = 0; i < size; ++i)
    u |= std::uint64_t(p[big_endian ? i : size - 1 - i]) << (8 * (size - 1 - i));
  switch(type) {
    case Ply_type::int8: return double(std::int8_t(std::uint8_t(u)));
    case Ply_type::uint8: return double(std::uint8_t(u));
    case Ply_type::int16: return double(std::int16_t(std::uint16_t(u)));
    case Ply_type::uint16: return double(std::uint16_t(u));
    case Ply_type::int32: return double(std::int32_t(std::uint32_t(u)));
    case Ply_type::uint32: return double(std::uint32_t(u));
    case Ply_type::float32: {
      const std::uint32_t bits = std::uint32_t(u);
      float f;
      std::memcpy(&f, &bits, sizeof f);
      return double(f);
    }
    case Ply_type::float64: {
      double d;
      std::memcpy(&d, &u, sizeof d);
      return d;
    }
  }
  return 0;
}

class Binary_body
{
public:
  Binary_body(std::string_view bytes, std::size_t start, bool big_endian, const std::string& name)
    : data_(reinterpret_cast<const unsigned char*>(bytes.data())), size_(bytes.size()), pos_(start),
      big_endian_(big_endian), name_(name) {}

  // Reads the records of `e`; the vertices' coordinates go to `out` when it is not null.
  void read_element(const Ply_element& e, std::size_t header_line, Raw_points<double>* out, Progress* progress)
  {
    if(e.count == 0)   // perhaps without properties: no record size to divide by
      return;
    if(out == nullptr && !e.has_lists()) {   // fixed-size records: skipped at once
      const std::size_t record = e.min_record_bytes();
      if(e.count > (size_ - pos_) / record)
        throw truncated(e, (size_ - pos_) / record, header_line);
      pos_ += std::size_t(e.count) * record;
      return;
    }
    for(std::uint64_t i = 0; i < e.count; ++i) {
      double xyz[3] = {0, 0, 0};
      for(const Ply_property& p : e.properties)
        read_property(e, i, p, xyz, header_line);
      if(out != nullptr) {
        for(int k = 0; k < 3; ++k)
          if(!std::isfinite(xyz[k]))
            throw Cli_error(name_, 0, "vertex " + std::to_string(i + 1) + " (counting from 1) has a coordinate that "
                                      "is not a finite number (property " + std::string(1, char('x' + k)) + ")");
        out->coordinates.insert(out->coordinates.end(), xyz, xyz + 3);
      }
      if(progress != nullptr && (i & 0xffff) == 0)
        progress->fraction(double(pos_) / double(size_));
    }
  }

  void check_end(const Ply_header& h) const
  {
    if(pos_ != size_)
      throw Cli_error(name_, 0, counted(size_ - pos_, "byte", "bytes") + " after the data the header announces (" +
                                element_list(h) + "), which ends at byte offset " + std::to_string(pos_));
  }

private:
  void read_property(const Ply_element& e, std::uint64_t i, const Ply_property& p, double* xyz, std::size_t header_line)
  {
    if(!p.is_list) {
      const std::size_t size = type_info(p.type).size;
      if(size_ - pos_ < size)
        throw truncated(e, i, header_line);
      if(p.coordinate >= 0)
        xyz[p.coordinate] = binary_value(data_ + pos_, p.type, big_endian_);
      pos_ += size;
      return;
    }
    const std::size_t count_size = type_info(p.count_type).size;
    if(size_ - pos_ < count_size)
      throw truncated(e, i, header_line);
    const double n = binary_value(data_ + pos_, p.count_type, big_endian_);
    if(n < 0)
      throw Cli_error(name_, 0, e.name + " " + std::to_string(i + 1) + " (counting from 1): list " + quoted_token(p.name) +
                                  " has the negative length " + std::to_string((long long)n) + " at byte offset " +
                                  std::to_string(pos_));
    pos_ += count_size;
    const std::size_t item = type_info(p.type).size;
    if(n > double((size_ - pos_) / item))
      throw truncated(e, i, header_line);
    pos_ += std::size_t(n) * item;
  }

  Cli_error truncated(const Ply_element& e, std::uint64_t i, std::size_t header_line) const
  {
    return Cli_error(name_, 0, "the file ends at byte offset " + std::to_string(size_) + ", in " + e.name + " " +
                               std::to_string(i + 1) + " (counting from 1) of the " + std::to_string(e.count) +
                               " that the header (line " + std::to_string(header_line) + ") announces");
  }

  const unsigned char* data_;
  std::size_t size_;
  std::size_t pos_;
  bool big_endian_;
  const std::string& name_;
};

inline Raw_points<double> read_ply_binary_body(const Ply_header& h, std::string_view bytes, std::size_t start,
                                               const std::string& name, Progress* progress)
{
  Raw_points<double> result;
  result.dimension = 3;
  const Ply_element& v = h.elements[h.vertex_element];
  result.coordinates.reserve(3 * reservable(v.count, bytes.size() - start, v.min_record_bytes()));
  Binary_body body(bytes, start, h.format == Ply_format::binary_big_endian, name);
  for(const Ply_element& e : h.elements)
    body.read_element(e, e.line, &e == &v ? &result : nullptr, progress);
  body.check_end(h);
  return result;
}

inline Raw_points<double> parse_ply(std::string_view bytes, const std::string& name, Progress* progress)
{
  Line_cursor cursor(bytes);
  const Ply_header header = read_ply_header(cursor, name);
  if(header.format == Ply_format::ascii)
    return read_ply_ascii_body(header, cursor, name, progress);
  return read_ply_binary_body(header, bytes, header.body_offset, name, progress);
}

// ---------------------------------------------------------------------------------------------
// OFF

// What the keyword [ST][C][N][4][n]OFF announces of each vertex line.
struct Off_layout
{
  bool texture = false;   // ST: 2 texture coordinates
  bool colour = false;    // C: a colour of 3 or 4 numbers
  bool normal = false;    // N: a normal
  bool homogeneous = false;   // 4
  bool dimension = false;     // n: the dimension comes before the counts

  std::size_t min_numbers() const { return 3 + (normal ? 3 : 0) + (colour ? 3 : 0) + (texture ? 2 : 0); }
  std::size_t max_numbers() const { return min_numbers() + (colour ? 1 : 0); }

  std::string description() const
  {
    std::string n = std::to_string(min_numbers());
    if(colour)
      n += " or " + std::to_string(max_numbers());
    std::string parts = "x y z";
    if(normal) parts += ", a normal";
    if(colour) parts += ", a colour of 3 or 4 numbers";
    if(texture) parts += ", 2 texture coordinates";
    return n + " numbers (" + parts + ")";
  }
};

inline bool parse_off_keyword(std::string_view k, Off_layout& layout)
{
  if(k.size() < 3 || k.substr(k.size() - 3) != "OFF")
    return false;
  k.remove_suffix(3);
  auto take = [&](const char* prefix, bool& flag) {
    const std::size_t n = std::strlen(prefix);
    if(k.substr(0, n) == prefix) {
      flag = true;
      k.remove_prefix(n);
    }
  };
  take("ST", layout.texture);
  take("C", layout.colour);
  take("N", layout.normal);
  take("4", layout.homogeneous);
  take("n", layout.dimension);
  return k.empty();
}

struct Off_header
{
  Off_layout layout;
  std::uint64_t vertices = 0, faces = 0;
  std::size_t line = 0;   // of the counts
};

// Reads the keyword, the dimension of nOFF and the counts, which may share the keyword's line.
inline Off_header read_off_header(Line_cursor& cursor, const std::string& name, Progress* progress)
{
  std::vector<std::string_view> tokens;
  if(!next_content_line(cursor, true, tokens, progress))
    throw Cli_error(name, 0, "the file is empty");
  Off_header h;
  if(!parse_off_keyword(tokens[0], h.layout))
    throw Cli_error(name, 0, "not an OFF file: it does not start with OFF (or COFF, NOFF, CNOFF, STOFF, nOFF)");
  if(h.layout.homogeneous)
    throw Cli_error(name, cursor.number(), "4OFF files hold homogeneous 4D vertices; only 3D vertices are read");
  if(tokens.size() >= 2 && tokens[1] == "BINARY")
    throw Cli_error(name, cursor.number(), "binary OFF files are not read; convert the file to ASCII OFF or to PLY");

  const std::size_t needed = h.layout.dimension ? 4 : 3;   // [dimension] nv nf ne
  std::vector<std::string_view> numbers(tokens.begin() + 1, tokens.end());
  std::vector<std::size_t> lines(numbers.size(), cursor.number());
  while(numbers.size() < needed) {
    if(!next_content_line(cursor, true, tokens, progress))
      throw Cli_error(name, 0, "the file ends in the header, before the vertex and face counts");
    numbers.insert(numbers.end(), tokens.begin(), tokens.end());
    lines.resize(numbers.size(), cursor.number());
  }
  if(numbers.size() > needed)
    throw Cli_error(name, lines.back(), "the header has " + std::to_string(numbers.size() - needed) +
                                          " numbers too many: expected " + (h.layout.dimension ? "the dimension, " : "") +
                                          "the numbers of vertices, faces and edges");
  std::size_t i = 0;
  if(h.layout.dimension) {
    std::uint64_t d = 0;
    if(!parse_count(numbers[0], d))
      throw Cli_error(name, lines[0], "the dimension " + quoted_token(numbers[0]) + " is not a non-negative integer");
    if(d != 3)
      throw Cli_error(name, lines[0], "the vertices have dimension " + std::to_string(d) + "; only 3D vertices are read");
    i = 1;
  }
  std::uint64_t counts[3];
  const char* const what[3] = {"vertices", "faces", "edges"};
  for(int k = 0; k < 3; ++k, ++i)
    if(!parse_count(numbers[i], counts[k]))
      throw Cli_error(name, lines[i], std::string("the number of ") + what[k] + ", " + quoted_token(numbers[i]) +
                                        ", is not a non-negative integer");
  h.vertices = counts[0];
  h.faces = counts[1];
  h.line = lines[needed - 3];
  if(h.vertices == 0)
    throw Cli_error(name, h.line, "no points in the input: the header announces 0 vertices");
  return h;
}

inline void read_off_vertex(const Off_header& h, std::uint64_t i, const std::vector<std::string_view>& tokens,
                            Raw_points<double>& out, const std::string& name, std::size_t line)
{
  const std::string what = "vertex " + std::to_string(i + 1) + " of " + std::to_string(h.vertices);
  if(tokens.size() < h.layout.min_numbers() || tokens.size() > h.layout.max_numbers())
    throw Cli_error(name, line, what + " (header on line " + std::to_string(h.line) + "): " +
                                  counted(tokens.size(), "number", "numbers") + ", expected " + h.layout.description());
  for(std::size_t k = 0; k < tokens.size(); ++k) {
    double v = 0;
    const Parse_status st = parse_double(tokens[k], v);
    if(st != Parse_status::ok)
      throw Cli_error(name, line, what + ": " + (k < 3 ? "coordinate " : "") + quoted_token(tokens[k]) + " " +
                                    parse_status_message(st));
    if(k < 3)
      out.coordinates.push_back(v);
  }
  out.lines.push_back(line);
}

inline void read_off_face(const Off_header& h, std::uint64_t i, const std::vector<std::string_view>& tokens,
                          const std::string& name, std::size_t line)
{
  const std::string what = "face " + std::to_string(i + 1) + " of " + std::to_string(h.faces);
  std::uint64_t k = 0;
  if(!parse_count(tokens[0], k) || k == 0)
    throw Cli_error(name, line, what + ": the number of its vertices, " + quoted_token(tokens[0]) +
                                  ", is not a positive integer (does the header, line " + std::to_string(h.line) +
                                  ", announce the right number of vertices?)");
  if(k > tokens.size() - 1)
    throw Cli_error(name, line, what + " announces " + counted(k, "vertex", "vertices") + ", but the line holds " +
                                  counted(tokens.size() - 1, "more number", "more numbers"));
  for(std::size_t j = 1; j <= k; ++j) {
    std::uint64_t index = 0;
    if(!parse_count(tokens[j], index))
      throw Cli_error(name, line, what + ": vertex index " + quoted_token(tokens[j]) + " is not a non-negative integer");
    if(index >= h.vertices)
      throw Cli_error(name, line, what + ": vertex index " + std::to_string(index) + " is out of range (the header, line " +
                                    std::to_string(h.line) + ", announces " + counted(h.vertices, "vertex", "vertices") +
                                    ", numbered from 0)");
  }
  const std::size_t extra = tokens.size() - 1 - std::size_t(k);
  if(extra > 4)
    throw Cli_error(name, line, what + ": " + std::to_string(extra) + " numbers after the vertex indices; a face "
                                  "colour has at most 4");
  for(std::size_t j = 1 + std::size_t(k); j < tokens.size(); ++j) {
    double v = 0;
    const Parse_status st = parse_double(tokens[j], v);
    if(st != Parse_status::ok)
      throw Cli_error(name, line, what + ": colour component " + quoted_token(tokens[j]) + " " + parse_status_message(st));
  }
}

inline Raw_points<double> parse_off(std::string_view bytes, const std::string& name, Progress* progress)
{
  Line_cursor cursor(bytes);
  const Off_header h = read_off_header(cursor, name, progress);
  Raw_points<double> result;
  result.dimension = 3;
  const std::size_t n = reservable(h.vertices, cursor.remaining(), 2 * h.layout.min_numbers());
  result.coordinates.reserve(3 * n);
  result.lines.reserve(n);

  auto ended = [&](std::uint64_t done, std::uint64_t count, const char* one, const char* many) {
    return Cli_error(name, 0, "the file ends after " + std::to_string(done) + " of the " + counted(count, one, many) +
                                " that the header (line " + std::to_string(h.line) + ") announces");
  };
  std::vector<std::string_view> tokens;
  for(std::uint64_t i = 0; i < h.vertices; ++i) {
    if(!next_content_line(cursor, true, tokens, progress))
      throw ended(i, h.vertices, "vertex", "vertices");
    read_off_vertex(h, i, tokens, result, name, cursor.number());
  }
  for(std::uint64_t i = 0; i < h.faces; ++i) {
    if(!next_content_line(cursor, true, tokens, progress))
      throw ended(i, h.faces, "face", "faces");
    read_off_face(h, i, tokens, name, cursor.number());
  }
  if(next_content_line(cursor, true, tokens, progress))
    throw Cli_error(name, cursor.number(), "the header (line " + std::to_string(h.line) + ") announces " +
                                           counted(h.vertices, "vertex", "vertices") + " and " +
                                           counted(h.faces, "face", "faces") + ", but line " +
                                           std::to_string(cursor.number()) + " holds more data");
  return result;
}

} // namespace mesh_io
} // namespace internal

// The vertices of a PLY file. bytes: the whole file; name: as shown in messages.
inline Raw_points<double> parse_ply_points(std::string_view bytes, const std::string& name)
{
  return internal::mesh_io::parse_ply(bytes, name, nullptr);
}

// The vertices of an OFF file. bytes: the whole file; name: as shown in messages.
inline Raw_points<double> parse_off_points(std::string_view bytes, const std::string& name)
{
  return internal::mesh_io::parse_off(bytes, name, nullptr);
}

// The vertices of a .ply or .off file, chosen by the extension of `path`.
inline Raw_points<double> read_mesh_points(const std::string& path, Progress* progress = nullptr)
{
  const std::string name = display_name(path);
  const bool ply = has_extension(path, ".ply");
  if(!ply && !has_extension(path, ".off"))
    throw Cli_error(name, 0, "not a .ply or .off file");
  Input_text text(path);
  return ply ? internal::mesh_io::parse_ply(text.view(), name, progress)
             : internal::mesh_io::parse_off(text.view(), name, progress);
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_MESH_FILE_READER_H
