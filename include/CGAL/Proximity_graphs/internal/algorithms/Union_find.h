// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_UNION_FIND_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_UNION_FIND_H

#include <cstddef>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// Disjoint sets over 0..n-1 with union by size and path halving.
class Union_find
{
public:
  explicit Union_find(std::size_t n) : parent_(n), size_(n, 1)
  {
    std::iota(parent_.begin(), parent_.end(), std::size_t(0));
  }

  std::size_t find(std::size_t x)
  {
    while(parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }

  // Merges the sets of a and b; returns false if they were already one set.
  bool unite(std::size_t a, std::size_t b)
  {
    a = find(a); b = find(b);
    if(a == b) return false;
    if(size_[a] < size_[b]) std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
    return true;
  }

private:
  std::vector<std::size_t> parent_, size_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_UNION_FIND_H
