// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// --threads N, which every command takes: its help, its value, and the cap on TBB's worker
// threads that it sets for the whole command. The parallel loops write each item's result to a
// place of its own, so that the output does not depend on the number of threads.

#ifndef PROXIMITY_GRAPH_TOOLS_THREAD_LIMIT_H
#define PROXIMITY_GRAPH_TOOLS_THREAD_LIMIT_H

#include "cli/arguments.h"
#include "cli/option_values.h"

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <cstddef>
#include <memory>
#include <string>

namespace pg_cli {

inline Option threads_option()
{
  return {"--threads", nullptr, "N", "worker threads: 0 = all cores (default), 1 = sequential"};
}

// The value of --threads, 0 for all cores, read and reported like the other counts of the command
// family that spells its options with `syntax`. Without TBB it is checked all the same, so that a
// command line valid on one build is valid on every build.
inline std::size_t parse_thread_count(const std::string& text, Option_syntax syntax)
{
  return syntax == Option_syntax::attached ? parse_count("--threads", text, true)
                                           : parse_table_count("--threads", text, true);
}

// Caps TBB's parallelism at `threads` (0: no cap) while it lives; a command holds one from its
// command line on. Without TBB everything runs on the calling thread anyway.
class Thread_limit
{
public:
  explicit Thread_limit(std::size_t threads)
  {
#ifdef CGAL_LINKED_WITH_TBB
    // A cap above the number of cores changes nothing, but TBB's memory grows with the cap (one
    // of 10^8 takes gigabytes): the cores bound it.
    if(threads > 0) {
      const std::size_t cores = std::size_t((std::max)(1, tbb::this_task_arena::max_concurrency()));
      control_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                       (std::min)(threads, cores));
    }
#else
    (void)threads;
#endif
  }

  Thread_limit(const Thread_limit&) = delete;
  Thread_limit& operator=(const Thread_limit&) = delete;

private:
#ifdef CGAL_LINKED_WITH_TBB
  std::unique_ptr<tbb::global_control> control_;
#endif
};

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_THREAD_LIMIT_H
