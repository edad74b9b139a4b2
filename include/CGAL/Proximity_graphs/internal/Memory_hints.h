// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_MEMORY_HINTS_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_MEMORY_HINTS_H

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The first write to a fresh 4 KiB page costs a page fault; for the large arrays of a graph with
// millions of edges these faults can cost more than computing the edges (on virtual machines about
// 3 ms per MiB, measured). Where the kernel backs memory with transparent huge pages only on request
// (the default `madvise` mode of many distributions), asking for them turns 512 faults into one.
// The advice is only a hint: without it, or on other systems, nothing changes but the speed.
inline void advise_huge_pages(const void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t huge = std::size_t(2) << 20;
  if(bytes < 2 * huge) return; // too small to cover one aligned huge page for sure
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + huge - 1) & ~std::uintptr_t(huge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~std::uintptr_t(huge - 1);
  if(end > begin) (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

// `v.reserve(n)`, with the new storage advised before it is first written; callers then fill it
// (`resize`, `assign`, `push_back`) as usual.
template <class T>
void reserve_on_huge_pages(std::vector<T>& v, std::size_t n)
{
  if(n <= v.capacity()) return;
  std::vector<T> fresh;
  fresh.reserve(n);
  advise_huge_pages(fresh.data(), n * sizeof(T));
  fresh.insert(fresh.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
  v.swap(fresh);
}

// Asks for the cache line at `p` ahead of a write to it: for passes that write to random places of
// large arrays, where waiting for each line in turn would dominate.
inline void prefetch_for_write(const void* p)
{
#if defined(__GNUC__)
  __builtin_prefetch(p, 1);
#else
  (void)p;
#endif
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_MEMORY_HINTS_H
