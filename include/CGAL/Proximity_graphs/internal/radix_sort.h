// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_RADIX_SORT_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_RADIX_SORT_H

#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// Sorts 64-bit keys by least-significant-digit radix sort with 11-bit digits, skipping the digits
// in which all keys agree (edge keys `i << 32 | j` of a million points use 40 bits: 4 passes).
// Stable, so it can also order records by a secondary key after a first sort.
template <class Record, class Key>
void radix_sort(std::vector<Record>& records, const Key& key)
{
  const std::size_t n = records.size();
  if(n < 2) return;
  std::uint64_t all_or = 0, all_and = ~std::uint64_t(0);
  for(const Record& r : records) {
    all_or |= key(r);
    all_and &= key(r);
  }
  const std::uint64_t varying = all_or ^ all_and;
  std::vector<Record> buffer(n);
  constexpr int bits = 11;
  constexpr std::size_t buckets = std::size_t(1) << bits;
  for(int shift = 0; shift < 64; shift += bits) {
    if(((varying >> shift) & (buckets - 1)) == 0) continue;
    std::size_t count[buckets + 1] = {};
    for(const Record& r : records) ++count[((key(r) >> shift) & (buckets - 1)) + 1];
    for(std::size_t b = 0; b < buckets; ++b) count[b + 1] += count[b];
    for(const Record& r : records) buffer[count[(key(r) >> shift) & (buckets - 1)]++] = r;
    records.swap(buffer);
  }
}

inline void radix_sort(std::vector<std::uint64_t>& keys)
{
  radix_sort(keys, [](std::uint64_t k) { return k; });
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_RADIX_SORT_H
