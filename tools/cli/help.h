// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The layout of the help texts: a term ("  --k K", "  gabriel") and its text from column 26.

#ifndef PROXIMITY_GRAPH_TOOLS_CLI_HELP_H
#define PROXIMITY_GRAPH_TOOLS_CLI_HELP_H

#include "buffered_writer.h"
#include "cli/arguments.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace pg_cli {

const std::size_t help_column = 26;

// Appends `term` indented by two spaces, and the lines of `text` ('\n'-separated) from column 26;
// a term too long for that column gets a line of its own.
inline void append_help_entry(std::string& out, const std::string& term, const std::string& text)
{
  std::string line = "  " + term;
  if(line.size() + 1 > help_column) {
    out += line + "\n";
    line.clear();
  }
  std::size_t start = 0;
  do {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    line.resize(help_column, ' ');
    out += line + text.substr(start, end - start) + "\n";
    line.clear();
    start = end + 1;
  } while(start <= text.size());
}

// `text` with line breaks at its spaces, so that no line is longer than `width` (unless a word is).
inline std::string wrapped(const std::string& text, std::size_t width)
{
  std::string out;
  std::size_t line_start = 0, last_space = std::string::npos;
  for(std::size_t i = 0; i < text.size(); ++i) {
    out += text[i];
    if(text[i] == ' ') last_space = out.size() - 1;
    if(out.size() - line_start > width && last_space != std::string::npos && last_space > line_start) {
      out[last_space] = '\n';
      line_start = last_space + 1;
      last_space = std::string::npos;
    }
  }
  return out;
}

// "-o, --output FILE", "--k K", "--closed".
inline std::string option_term(const Option& o)
{
  std::string term = o.short_name != nullptr ? std::string(o.short_name) + ", " + o.name : std::string(o.name);
  if(o.value != nullptr) term += std::string(" ") + o.value;
  return term;
}

inline void append_option_help(std::string& out, const std::vector<Option>& options)
{
  for(const Option& o : options) append_help_entry(out, option_term(o), o.help);
}

// The help option itself, which every command takes before any other (see proximity_graph.cpp).
inline void append_help_option(std::string& out)
{
  append_help_entry(out, "-h, --help", "show this help and exit");
}

// Writes a help (or version) text on standard output: the exit status of the request, 0; a
// failed write (a full disk, a closed pipe) throws Cli_error, whose message says so.
inline int print_help_text(const std::string& text)
{
  Writer w(STDOUT_FILENO, "standard output");
  w << text;
  w.flush();
  return 0;
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_CLI_HELP_H
