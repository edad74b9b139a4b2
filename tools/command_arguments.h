// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef PROXIMITY_GRAPH_TOOLS_COMMAND_ARGUMENTS_H
#define PROXIMITY_GRAPH_TOOLS_COMMAND_ARGUMENTS_H

#include "cli_error.h"

#include <string>
#include <vector>

namespace pg_cli {

// Walks the arguments after a command (argv[2] on) and returns the inputs, in order. Each option
// goes to `option(name, value)`, where `value()` takes the next argument as the option's value (an
// error when there is none). "-" is an input (standard input); "--" ends the options.
template <class OnOption>
std::vector<std::string> parse_command_arguments(int argc, char** argv, const OnOption& option)
{
  std::vector<std::string> inputs;
  bool options_done = false;
  for(int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if(options_done || a == "-" || a.empty() || a[0] != '-') {
      inputs.push_back(a);
      continue;
    }
    if(a == "--") {
      options_done = true;
      continue;
    }
    const auto value = [&]() -> std::string {
      if(i + 1 >= argc) throw Cli_error(a + " needs a value");
      return argv[++i];
    };
    option(a, value);
  }
  return inputs;
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_COMMAND_ARGUMENTS_H
