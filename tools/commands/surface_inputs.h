// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef PROXIMITY_GRAPH_TOOLS_COMMANDS_SURFACE_INPUTS_H
#define PROXIMITY_GRAPH_TOOLS_COMMANDS_SURFACE_INPUTS_H

// What the surface commands share (commands/surface_commands.cpp): the options of the surface, the
// reading of a cloud into a surface, and of a file of rows of numbers.

#include "cli/arguments.h"
#include "point_reader.h"
#include "progress.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>

#include <memory>
#include <string>
#include <vector>

namespace pg_cli {

// The options of the surface (--distance, --kernel, --graph, --r, --eta, --bandwidth,
// --no-boundary, --prune), with their help.
const std::vector<Option>& surface_options();

// Sets the surface option `name` from `value` in `surface`; false if `name` is not one of them.
// Throws Cli_error on a bad value.
bool apply_surface_option(const std::string& name, const std::string& value,
                          CGAL::Proximity_graphs::Point_set_surface_options& surface);

// The surface of the cloud in `path` (x y z, or x y z nx ny nz per line, or a PLY/OFF file's
// vertices). Throws Cli_error naming the line of a bad point or normal.
std::unique_ptr<CGAL::Proximity_graphs::Point_set_surface_3<CGAL::Epick>>
read_surface(const std::string& path, const CGAL::Proximity_graphs::Point_set_surface_options& options, Progress& progress);

// A text file of rows with one of the `allowed` counts of numbers (the first and last are the range
// accepted while reading), or, where 3 is allowed first, the vertices of a PLY/OFF file; `what` names
// a row in the messages.
Raw_points<double> read_points(const std::string& path, const std::vector<int>& allowed, const std::string& what,
                               Progress& progress);

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_COMMANDS_SURFACE_INPUTS_H
