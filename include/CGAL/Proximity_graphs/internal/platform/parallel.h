// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_PLATFORM_PARALLEL_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_PLATFORM_PARALLEL_H

#include <CGAL/tags.h>
#include <CGAL/assertions.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#endif

#include <cstddef>
#include <type_traits>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

template <class ConcurrencyTag>
constexpr bool is_parallel()
{
#ifdef CGAL_LINKED_WITH_TBB
  return std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
#else
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "Parallel_tag needs TBB: link with CGAL::TBB_support");
  return false;
#endif
}

// The number of threads the parallel loops may use now: TBB's limit (all cores unless a
// tbb::global_control lowers it), 1 without TBB.
inline std::size_t allowed_threads()
{
#ifdef CGAL_LINKED_WITH_TBB
  return tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism);
#else
  return 1;
#endif
}

// Calls `f(begin, end)` on chunks covering [0, n): one call when sequential, TBB's chunks when
// parallel, of at least `grain` items unless n is smaller. Callers write results to disjoint places,
// so the output does not depend on the split.
template <class ConcurrencyTag, class F>
void for_each_chunk(std::size_t n, const F& f, std::size_t grain = 1024)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(is_parallel<ConcurrencyTag>()) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                      [&](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end()); });
    return;
  }
#endif
  (void)grain;
  if(n > 0) f(std::size_t(0), n);
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_PLATFORM_PARALLEL_H
