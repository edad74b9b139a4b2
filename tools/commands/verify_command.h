// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef PROXIMITY_GRAPH_TOOLS_COMMANDS_VERIFY_COMMAND_H
#define PROXIMITY_GRAPH_TOOLS_COMMANDS_VERIFY_COMMAND_H

#include <string>
#include <string_view>

namespace pg_cli {

bool is_verify_command(std::string_view name);

// Runs `proximity_graph verify GRAPH [options] POINTS EDGES`: 0 when EDGES is the true graph, 1 when
// it differs; errors are thrown as Cli_error (or Invalid_input from the library).
int run_verify_command(int argc, char** argv);

std::string verify_command_help();
std::string verify_command_overview();

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_COMMANDS_VERIFY_COMMAND_H
