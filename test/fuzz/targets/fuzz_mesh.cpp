// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fuzz target of the PLY and OFF vertex reader of tools/mesh_file_reader.h: parse_ply_points() and
// parse_off_points() on every input (each refuses the other's keyword on the first line, so that
// one input costs little more than one read). Checked on every result: 3D points, as many as the
// header announces (read from the header here, apart from the reader), all coordinates finite; the
// line numbers of an ASCII file (one per vertex, increasing, lines of the text) or none for a
// binary PLY file; every refusal is a Cli_error naming the file and a line of it (or none). The
// vertices read, written again as ASCII OFF, ASCII PLY and binary PLY in both byte orders, read
// back as the same vertices, on the lines where they were written.

#include "fuzz_check.h"
#include "mesh_file_reader.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

using namespace pg_cli;

namespace {

typedef Raw_points<double> (*Reader)(std::string_view, const std::string&);

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// The tokens of the lines of `text` (after a byte order mark), without what follows '#' when
// `comments`; each line's tokens in one vector, lines without any left out.
std::vector<std::vector<std::string>> header_tokens(std::string_view text, bool comments)
{
  if(text.substr(0, 3) == "\xEF\xBB\xBF")
    text.remove_prefix(3);
  std::vector<std::vector<std::string>> lines;
  std::size_t i = 0;
  while(i < text.size()) {
    std::size_t end = i;
    while(end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
    std::string_view line = text.substr(i, end - i);
    if(comments)
      line = line.substr(0, line.find('#'));
    std::vector<std::string> tokens;
    for(std::size_t k = 0; k < line.size();) {
      while(k < line.size() && blank(line[k])) ++k;
      const std::size_t b = k;
      while(k < line.size() && !blank(line[k])) ++k;
      if(k > b)
        tokens.emplace_back(line.substr(b, k - b));
    }
    if(!tokens.empty())
      lines.push_back(tokens);
    i = end + (end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n' ? 2 : 1);
  }
  return lines;
}

// The vertex count of the header of an accepted PLY file: its line 'element vertex N'.
std::uint64_t ply_vertex_count(std::string_view bytes)
{
  for(const std::vector<std::string>& t : header_tokens(bytes, false)) {
    if(t[0] == "end_header")
      break;
    if(t.size() == 3 && t[0] == "element" && t[1] == "vertex")
      return std::strtoull(t[2].c_str(), nullptr, 10);
  }
  FUZZ_CHECK(false, "an accepted PLY file declares its vertices");
  return 0;
}

// The vertex count of the header of an accepted OFF file: the keyword, then for nOFF the dimension,
// then the counts, on one line or several.
std::uint64_t off_vertex_count(std::string_view bytes)
{
  std::vector<std::string> tokens;
  for(const std::vector<std::string>& t : header_tokens(bytes, true)) {
    tokens.insert(tokens.end(), t.begin(), t.end());
    if(tokens.size() >= 5)
      break;
  }
  const std::string& keyword = tokens.at(0);
  const bool with_dimension = keyword.size() >= 4 && keyword.compare(keyword.size() - 4, 4, "nOFF") == 0;
  return std::strtoull(tokens.at(with_dimension ? 2 : 1).c_str(), nullptr, 10);
}

// Reads `bytes`; false when the reader refused them, as it may.
bool read(std::string_view bytes, const std::string& name, Reader reader, Raw_points<double>& raw)
{
  const std::size_t lines = line_count(bytes);
  try {
    raw = reader(bytes, name);
  } catch(const Cli_error& e) {
    check_refusal(e, name, lines);
    return false;
  }
  FUZZ_CHECK(raw.dimension == 3, "3D points");
  FUZZ_CHECK(raw.coordinates.size() % 3 == 0 && raw.size() > 0, "whole points, at least one");
  for(double x : raw.coordinates)
    FUZZ_CHECK(std::isfinite(x), "finite coordinates");
  FUZZ_CHECK(raw.lines.empty() || raw.lines.size() == raw.size(), "one line number per vertex, or none");
  if(!raw.lines.empty()) {
    FUZZ_CHECK(raw.lines.front() >= 1 && raw.lines.back() <= lines, "line numbers of the text");
    for(std::size_t i = 1; i < raw.lines.size(); ++i)
      FUZZ_CHECK(raw.lines[i - 1] < raw.lines[i], "line numbers increase strictly");
  }
  return true;
}

bool same_points(const Raw_points<double>& a, const Raw_points<double>& b)
{
  if(a.dimension != b.dimension || a.coordinates.size() != b.coordinates.size())
    return false;
  for(std::size_t i = 0; i < a.coordinates.size(); ++i)
    if(!(a.coordinates[i] == b.coordinates[i] && std::signbit(a.coordinates[i]) == std::signbit(b.coordinates[i])))
      return false;
  return true;
}

// Reads `text`, written from `raw`: the same vertices, the i-th on line first_line + i (none for
// binary files).
void check_again(const std::string& text, const std::string& name, Reader reader, const Raw_points<double>& raw,
                 std::size_t first_line, bool binary)
{
  Raw_points<double> again;
  if(!read(text, name, reader, again)) {
    std::fprintf(stderr, "%s: the vertices read, written again, are refused\n", name.c_str());
    FUZZ_CHECK(false, "the vertices read, written again, are read");
  }
  FUZZ_CHECK(same_points(again, raw), "written again: the same vertices");
  if(binary) {
    FUZZ_CHECK(again.lines.empty(), "binary PLY: no line numbers");
  } else {
    FUZZ_CHECK(again.lines.size() == raw.size(), "ASCII: a line number per vertex");
    for(std::size_t i = 0; i < again.lines.size(); ++i)
      FUZZ_CHECK(again.lines[i] == first_line + i, "written again: each vertex on its line");
  }
}

void append_double(std::string& out, double x, bool big_endian)
{
  unsigned char b[8];
  std::memcpy(b, &x, 8);
  std::uint64_t probe = 1;
  const bool host_little = *reinterpret_cast<unsigned char*>(&probe) == 1;
  for(int i = 0; i < 8; ++i)
    out += char(b[host_little == big_endian ? 7 - i : i]);
}

void check_rewritten(const Raw_points<double>& raw)
{
  const std::size_t n = raw.size();
  const std::string count = std::to_string(n);
  std::string body;
  for(std::size_t i = 0; i < n; ++i)
    body += decimal(raw.coordinates[3 * i]) + " " + decimal(raw.coordinates[3 * i + 1]) + " " +
            decimal(raw.coordinates[3 * i + 2]) + "\n";

  check_again("OFF\n# written again\n" + count + " 0 0\n" + body, "again.off", parse_off_points, raw, 4, false);
  const std::string properties = "property double x\nproperty double y\nproperty double z\n";
  check_again("ply\nformat ascii 1.0\ncomment written again\nelement vertex " + count + "\n" + properties +
                "element face 0\nproperty list uchar int vertex_indices\nend_header\n" + body,
              "again.ply", parse_ply_points, raw, 11, false);
  for(const bool big_endian : {false, true}) {
    std::string file = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                       " 1.0\nelement vertex " + count + "\n" + properties + "end_header\n";
    for(double x : raw.coordinates)
      append_double(file, x, big_endian);
    check_again(file, "again.ply", parse_ply_points, raw, 0, true);
  }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  Raw_points<double> raw;
  if(read(bytes, "fuzz.ply", parse_ply_points, raw)) {
    FUZZ_CHECK(raw.size() == ply_vertex_count(bytes), "as many vertices as the PLY header announces");
    check_rewritten(raw);
  }
  if(read(bytes, "fuzz.off", parse_off_points, raw)) {
    FUZZ_CHECK(raw.size() == off_vertex_count(bytes), "as many vertices as the OFF header announces");
    FUZZ_CHECK(raw.lines.size() == raw.size(), "OFF: a line number per vertex");
    check_rewritten(raw);
  }
  return 0;
}
