// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Error type of the proximity_graph command-line program.

#ifndef PROXIMITY_GRAPH_TOOLS_CLI_ERROR_H
#define PROXIMITY_GRAPH_TOOLS_CLI_ERROR_H

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace pg_cli {

// A user-facing error. It is printed as "FILE:LINE: message" when it refers to a line of an
// input file, "FILE: message" when it refers to a file as a whole, and "proximity_graph: message"
// otherwise. Every such error makes the program exit with status 2.
class Cli_error : public std::runtime_error
{
public:
  explicit Cli_error(const std::string& message) : std::runtime_error(message) {}
  Cli_error(std::string file, std::size_t line, const std::string& message)
    : std::runtime_error(message), file_(std::move(file)), line_(line) {}

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }   // 1-based; 0 when no line applies

  std::string formatted(const char* program) const
  {
    if(!file_.empty() && line_ > 0)
      return file_ + ":" + std::to_string(line_) + ": " + what();
    if(!file_.empty())
      return std::string(program) + ": " + file_ + ": " + what();
    return std::string(program) + ": " + what();
  }

private:
  std::string file_;
  std::size_t line_ = 0;
};

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_CLI_ERROR_H
