// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// proximity_graph: the proximity graphs of a point set, and the commands built on them.
//
//   proximity_graph GRAPH [options] INPUT                 (commands/graph_commands.cpp)
//   proximity_graph verify GRAPH [options] POINTS EDGES   (commands/verify_command.cpp)
//   proximity_graph edit|clean|classify [options] TRAIN [QUERY]   (commands/classification_commands.cpp)
//   proximity_graph evaluate|project|intersect|mesh [options] CLOUD [QUERIES]   (commands/surface_commands.cpp)
//
// `proximity_graph --help` lists the commands, `proximity_graph COMMAND --help` shows the options
// of one. Errors are reported on standard error as "INPUT:LINE: message" (or "proximity_graph:
// message" when no line applies) with exit status 2.

#include "cli/help.h"
#include "cli_error.h"
#include "commands/classification_commands.h"
#include "commands/graph_commands.h"
#include "commands/surface_commands.h"
#include "commands/verify_command.h"
#include "output_file.h"

#include <CGAL/Proximity_graphs/Invalid_input.h>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <cstdio>
#include <new>
#include <string>
#include <string_view>

namespace pg_cli {
namespace {

const char* const program = "proximity_graph";
const char* const version = "0.1.0";

std::string overview()
{
  return "Usage: proximity_graph COMMAND [options] INPUT...\n"
         "       proximity_graph COMMAND --help     the options of COMMAND\n"
         "       proximity_graph --version\n"
         "\n"
         "The proximity graphs of a set of points, and what they are used for: editing and\n"
         "cleaning training sets, and the surface of a point cloud. COMMAND is a graph or\n"
         "one of the other commands below.\n"
         "\n" +
         graph_commands_overview() + "\n" + verify_command_overview() + "\n" + classification_commands_overview() + "\n" +
         surface_commands_overview() +
         "\n"
         "Every command takes -q, --quiet (no notes or progress on stderr), --threads N\n"
         "(worker threads: 0 = all cores, the default; 1 = sequential; the output is the\n"
         "same for any N) and -h, --help.\n"
         "Exit status: 0 on success (verify: 1 when the edges differ), 2 on error.\n"
         "Errors are reported on stderr as 'INPUT:LINE: message', or 'proximity_graph:\n"
         "message' when no line applies.\n"
         "\n"
         "Examples:\n"
         "  proximity_graph gabriel points.txt\n"
         "  proximity_graph beta --beta 1.5 --closed -o skeleton.svg points.txt\n"
         "  proximity_graph rsig --r 2 --prune 1 -o influence.json points.txt\n"
         "  proximity_graph knn --k 5 --mutual points_5d.txt\n"
         "  proximity_graph verify gabriel points.txt their_edges.txt\n"
         "  proximity_graph clean --graph gabriel --rounds all train.csv\n"
         "  proximity_graph mesh cloud.xyz -o surface.off\n";
}

// The help of `command`, or the overview when it names no command.
std::string help_of(std::string_view command)
{
  if(is_graph_command(command)) return graph_command_help(command);
  if(is_verify_command(command)) return verify_command_help();
  if(is_classification_command(command)) return classification_command_help(command);
  if(is_surface_command(command)) return surface_command_help(command);
  return overview();
}

int main_impl(int argc, char** argv)
{
  const std::string_view command = argc >= 2 ? argv[1] : "";
  const auto is_help = [](std::string_view a) { return a == "--help" || a == "-h"; };
  // A help request keeps the training and surface commands from running even after "--"; such a
  // command line then goes on as a graph command line, as it always has.
  if(std::none_of(argv + 1, argv + argc, is_help)) {
    if(is_classification_command(command)) return run_classification_command(argc, argv);
    if(is_surface_command(command)) return run_surface_command(argc, argv);
    if(is_verify_command(command)) return run_verify_command(argc, argv);
  }
  // The first --help, -h or --version before "--" wins over any other problem on the command line.
  for(int i = 1; i < argc && std::string_view(argv[i]) != "--"; ++i) {
    if(is_help(argv[i])) return print_help_text(help_of(command));
    if(std::string_view(argv[i]) == "--version") return print_help_text(std::string(program) + " " + version + "\n");
  }
  return run_graph_command(argc, argv);
}

} // namespace
} // namespace pg_cli

int main(int argc, char** argv)
{
  using namespace pg_cli;
#ifdef __GLIBC__
  // One large computation per process: keep freed memory in the heap for the next phase instead
  // of returning it to the system and faulting it in again (measured: 20% of the filter time on
  // 10^6 3D points goes to page faults otherwise).
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, -1);
#endif
  // Before any thread starts: the signal thread must be the only one to receive these signals.
  start_output_cleanup_on_signals();
  try {
    return main_impl(argc, argv);
  } catch(const Cli_error& e) {
    std::fprintf(stderr, "%s\n", e.formatted(program).c_str());
  } catch(const CGAL::Proximity_graphs::Invalid_input& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
  } catch(const std::bad_alloc&) {
    std::fprintf(stderr, "%s: out of memory\n", program);
  } catch(const std::exception& e) {
    std::fprintf(stderr, "%s: error: %s\n", program, e.what());
  }
  return 2;
}
