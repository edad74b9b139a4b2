// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_COMMANDS_H
#define PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_COMMANDS_H

#include <string>
#include <string_view>

namespace pg_cli {

// Whether `name` names a graph: a name or alias of the library's table of graph kinds.
bool is_graph_command(std::string_view name);

// Runs `proximity_graph GRAPH [options] INPUT` (GRAPH: the first argument that is not an option);
// returns the exit status. Errors are thrown as Cli_error (or Invalid_input from the library).
int run_graph_command(int argc, char** argv);

// The help of the graph `name`, and the graphs' part of the program's overview.
std::string graph_command_help(std::string_view name);
std::string graph_commands_overview();

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_COMMANDS_GRAPH_COMMANDS_H
