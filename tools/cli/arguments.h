// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one argument parser of all commands. Each command lists its options in a table (`Option`),
// which both the parser and the help (cli/help.h) read, so that the help names exactly the options
// the command takes.

#ifndef PROXIMITY_GRAPH_TOOLS_CLI_ARGUMENTS_H
#define PROXIMITY_GRAPH_TOOLS_CLI_ARGUMENTS_H

#include "cli_error.h"
#include "point_reader.h"

#include <string>
#include <vector>

namespace pg_cli {

// One option of a command.
struct Option
{
  const char* name;          // "--output"
  const char* short_name;    // "-o", or nullptr
  const char* value;         // the value as the help shows it ("FILE"), or nullptr for a flag
  std::string help;          // the help text, lines separated by '\n'
  unsigned parameters = 0;   // the graph commands: the Graph_parameter bits the option sets
};

// The two ways the command families spell options; each keeps its messages as they always were.
enum class Option_syntax
{
  attached,   // graph commands: also --name=VALUE and -oVALUE; a value is not empty, not an option
  separate    // training and surface commands: a value is the next argument (not a long option)
};

inline const Option* find_option(const std::vector<Option>& options, const std::string& spelled)
{
  for(const Option& o : options)
    if(spelled == o.name || (o.short_name != nullptr && spelled == o.short_name)) return &o;
  return nullptr;
}

// Walks argv[first], ..., argv[argc - 1]: calls `on_option(option, value)` for each option in turn
// (the value empty for a flag) and returns the other arguments in order. "-" is such an argument
// (standard input), and so is everything after "--". `command` is named in the messages of the
// separate syntax.
template <class OnOption>
std::vector<std::string> parse_options(int argc, char** argv, int first, const std::vector<Option>& options,
                                       Option_syntax syntax, const std::string& command, const OnOption& on_option)
{
  const bool attached = syntax == Option_syntax::attached;
  std::vector<std::string> arguments;
  bool options_done = false;
  for(int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if(options_done || arg == "-" || arg.empty() || arg[0] != '-') {
      arguments.push_back(arg);
      continue;
    }
    if(arg == "--") {
      options_done = true;
      continue;
    }

    std::string spelled = arg, value;
    bool has_value = false;
    if(attached && arg.compare(0, 2, "--") == 0) {
      const std::size_t eq = arg.find('=');
      if(eq != std::string::npos) {
        spelled = arg.substr(0, eq);
        value = arg.substr(eq + 1);
        has_value = true;
      }
    } else if(attached && arg.size() > 2) {   // -oFILE
      const Option* o = find_option(options, arg.substr(0, 2));
      if(o != nullptr && o->value != nullptr) {
        spelled = arg.substr(0, 2);
        value = arg.substr(2);
        has_value = true;
      }
    }

    const Option* option = find_option(options, spelled);
    if(option == nullptr) {
      if(attached) throw Cli_error("unknown option '" + arg + "' (see --help)");
      throw Cli_error("unknown option " + internal::quoted_token(arg) + " for " + command + " (see --help)");
    }
    if(option->value == nullptr) {
      if(has_value) throw Cli_error("option '" + spelled + "' takes no argument");
    } else if(!has_value) {
      if(i + 1 >= argc)
        throw Cli_error(attached ? "option '" + spelled + "' requires an argument" : spelled + " needs a value");
      // "-o --quiet" is a forgotten value, not a file named "--quiet" (a file of that name is
      // written as "-o ./--quiet").
      const std::string next = argv[i + 1];
      if(next.size() > 2 && next.compare(0, 2, "--") == 0)
        throw Cli_error(attached ? "option '" + spelled + "' requires an argument (found option '" + next + "')"
                                 : spelled + " needs a value (found the option " + internal::quoted_token(next) + ")");
      value = next;
      ++i;
    }
    if(attached && option->value != nullptr && value.empty())
      throw Cli_error("option '" + spelled + "' requires a non-empty argument");
    on_option(*option, value);
  }
  return arguments;
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_CLI_ARGUMENTS_H
