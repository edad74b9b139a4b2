// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_PLATFORM_MEMORY_HINTS_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_PLATFORM_MEMORY_HINTS_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <limits>
#include <memory>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The first write to a fresh 4 KiB page costs a page fault; for the large arrays of a graph with
// millions of edges these faults can cost more than computing the edges, notably on virtual
// machines (manual, section "Search Structures and Algorithms"). Where the kernel backs memory
// with transparent huge pages only on request (the default `madvise` mode of many distributions),
// asking for them turns 512 faults into one, but only for the 2 MiB pages that lie wholly inside
// one mapping and that nothing has been written to yet. The advice is only a hint: without it, or
// on other systems, nothing changes but the speed.
constexpr std::size_t huge_page_bytes = std::size_t(2) << 20;
// Smaller blocks keep 4 KiB pages: 32 faults or fewer, cheaper than zeroing a whole huge page.
constexpr std::size_t huge_page_threshold_bytes = huge_page_bytes / 16;

// The allocator of the package's large internal arrays: a block of at least 128 KiB is mapped on
// its own, at a huge-page boundary and in whole huge pages, and advised before anything is written
// to it. Smaller blocks, and systems without `madvise`, go to `std::allocator`. Stateless.
template <class T>
class Huge_page_allocator
{
public:
  typedef T value_type;

  Huge_page_allocator() = default;
  template <class U>
  Huge_page_allocator(const Huge_page_allocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t n)
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    if(n > ((std::numeric_limits<std::size_t>::max)() - 2 * huge_page_bytes) / sizeof(T)) throw std::bad_alloc();
    const std::size_t bytes = mapped_bytes(n);
    if(bytes != 0) {
      // one huge page more than needed, then what lies before the first boundary and after the
      // block is unmapped again
      void* const p = mmap(nullptr, bytes + huge_page_bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if(p == MAP_FAILED) throw std::bad_alloc();
      const std::uintptr_t first = reinterpret_cast<std::uintptr_t>(p);
      const std::uintptr_t aligned = (first + huge_page_bytes - 1) & ~std::uintptr_t(huge_page_bytes - 1);
      if(aligned > first) (void)munmap(p, aligned - first);
      (void)munmap(reinterpret_cast<void*>(aligned + bytes), huge_page_bytes - (aligned - first));
      (void)madvise(reinterpret_cast<void*>(aligned), bytes, MADV_HUGEPAGE);
      return reinterpret_cast<T*>(aligned);
    }
#endif
    return std::allocator<T>().allocate(n);
  }

  void deallocate(T* p, std::size_t n) noexcept
  {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const std::size_t bytes = mapped_bytes(n);
    if(bytes != 0) {
      (void)munmap(p, bytes);
      return;
    }
#endif
    std::allocator<T>().deallocate(p, n);
  }

  friend bool operator==(const Huge_page_allocator&, const Huge_page_allocator&) { return true; }
  friend bool operator!=(const Huge_page_allocator&, const Huge_page_allocator&) { return false; }

private:
  // the size of the mapping of a block of n elements, 0 for a block left to `std::allocator`
  static std::size_t mapped_bytes(std::size_t n)
  {
    const std::size_t bytes = n * sizeof(T);
    if(bytes < huge_page_threshold_bytes) return 0;
    return (bytes + huge_page_bytes - 1) & ~(huge_page_bytes - 1);
  }
};

template <class T>
using Huge_page_vector = std::vector<T, Huge_page_allocator<T>>;

// Advises the huge pages that [data, data + bytes) meets. When `data` is just past a boundary, the
// block is probably the start of a mapping whose allocator header has already been written to the
// first page (which keeps that huge page from being used on a fault): that page is then collapsed
// into a huge page at once, a copy of a few bytes.
inline void advise_huge_pages(const void* data, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if(bytes < huge_page_threshold_bytes) return;
  const std::uintptr_t mask = ~std::uintptr_t(huge_page_bytes - 1);
  const std::uintptr_t first = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t begin = first & mask, end = (first + bytes + huge_page_bytes - 1) & mask;
  // parts of the range outside the mapping make this fail (ENOMEM) after advising the rest
  (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#if defined(MADV_COLLAPSE)
  constexpr int collapse = MADV_COLLAPSE;
#else
  constexpr int collapse = 25; // Linux 6.1 and later; older kernels refuse it (EINVAL), harmlessly
#endif
  if(first - begin <= 64) (void)madvise(reinterpret_cast<void*>(begin), huge_page_bytes, collapse);
#else
  (void)data;
  (void)bytes;
#endif
}

// A capacity of at least n elements whose `std::allocator` block, with glibc's header, fills whole
// huge pages: Linux places such a mapping at a huge-page boundary, so that all of it can have huge
// pages. Elsewhere only this rounding is lost, in virtual memory that is never written.
template <class T>
std::size_t huge_page_capacity(std::size_t n)
{
  constexpr std::size_t header = 32; // glibc's chunk header and size rounding
  const std::size_t bytes = n * sizeof(T);
  if(bytes < huge_page_threshold_bytes) return n;
  const std::size_t pages = (bytes + header + huge_page_bytes - 1) / huge_page_bytes;
  return (std::max)(n, (pages * huge_page_bytes - header) / sizeof(T));
}

// `v.reserve(n)`, on huge pages as far as possible before it is first written; callers then fill it
// (`resize`, `assign`, `push_back`) as usual. For the `std::allocator` vectors the package returns;
// its internal arrays are `Huge_page_vector`s, which need none of this.
template <class T>
void reserve_on_huge_pages(std::vector<T>& v, std::size_t n)
{
  if(n <= v.capacity()) return;
  std::vector<T> fresh;
  fresh.reserve(huge_page_capacity<T>(n));
  advise_huge_pages(fresh.data(), fresh.capacity() * sizeof(T));
  fresh.insert(fresh.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
  v.swap(fresh);
}

// `v.resize(n)` (value-initialised elements) after `reserve_on_huge_pages(v, n)`.
template <class T>
void resize_on_huge_pages(std::vector<T>& v, std::size_t n)
{
  reserve_on_huge_pages(v, n);
  v.resize(n);
}

// Asks for the cache line at `p` ahead of a read: for passes that read at random places.
inline void prefetch_for_read(const void* p)
{
#if defined(__GNUC__)
  __builtin_prefetch(p, 0);
#else
  (void)p;
#endif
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

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_PLATFORM_MEMORY_HINTS_H
