// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef PROXIMITY_GRAPH_TOOLS_COMMANDS_CLASSIFICATION_COMMANDS_H
#define PROXIMITY_GRAPH_TOOLS_COMMANDS_CLASSIFICATION_COMMANDS_H

#include <string>
#include <string_view>

namespace pg_cli {

// Whether `name` is one of the training-set commands: edit, clean, classify.
bool is_classification_command(std::string_view name);

// Runs `proximity_graph edit|clean|classify ...` (argv[1] is the command); returns the exit status.
// Errors are thrown as Cli_error (or Invalid_input from the library).
int run_classification_command(int argc, char** argv);

// The help of the command `name`, and the training-set commands' part of the program's overview.
std::string classification_command_help(std::string_view name);
std::string classification_commands_overview();

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_COMMANDS_CLASSIFICATION_COMMANDS_H
