// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef PROXIMITY_GRAPH_TOOLS_COMMANDS_INTERSECTION_COMMAND_H
#define PROXIMITY_GRAPH_TOOLS_COMMANDS_INTERSECTION_COMMAND_H

#include <string>

namespace pg_cli {

// Runs `proximity_graph intersect-clouds A B [options]`; returns the exit status (with --test, 1
// when no intersection is found). Errors are thrown as Cli_error (or Invalid_input from the library).
int run_cloud_intersection(int argc, char** argv);

// The help of intersect-clouds.
std::string cloud_intersection_help();

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_COMMANDS_INTERSECTION_COMMAND_H
