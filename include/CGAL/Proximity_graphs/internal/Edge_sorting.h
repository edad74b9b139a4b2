// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_EDGE_SORTING_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_EDGE_SORTING_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/internal/Memory_hints.h>
#include <CGAL/Proximity_graphs/internal/parallel.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// `f(v)` for a vector of local edges, or for each vector of a vector of them.
template <class Id, class F>
void for_each_local_vector(const std::vector<std::pair<Id, Id>>& edges, const F& f)
{
  f(edges);
}
template <class Id, class F>
void for_each_local_vector(const std::vector<std::vector<std::pair<Id, Id>>>& chunks, const F& f)
{
  for(const auto& chunk : chunks) f(chunk);
}

template <class Local>
std::size_t number_of_local_edges(const Local& local)
{
  std::size_t m = 0;
  for_each_local_vector(local, [&](const auto& v) { m += v.size(); });
  return m;
}

// Maps edges between internal ids to input indices (`input_index[id]`) and sorts them: a bucket
// pass on the smaller endpoint, then a sort of each short bucket. Linear apart from the buckets.
// `local` is a vector of edges or a vector of such vectors. `Count` holds bucket offsets.
template <class ConcurrencyTag, class Count, class Local>
std::vector<Edge> sorted_input_edges_with(const Local& local, const std::vector<std::size_t>& input_index, std::size_t n)
{
  // end[i]: first the size of bucket i - 1, then (prefix sums) where bucket i begins; each placed
  // edge advances it, so that at the end bucket i is [end[i - 1], end[i]) with end[-1] = 0.
  std::vector<Count> end;
  reserve_on_huge_pages(end, n + 1);
  end.assign(n + 1, 0);
  Count* const bucket = end.data() + 1;
  // The counts and the edges go to random places of large arrays: what an edge 32 (or 16) places
  // later will touch is fetched ahead.
  const auto smaller = [&](const auto& e) { return (std::min)(input_index[e.first], input_index[e.second]); };
  for_each_local_vector(local, [&](const auto& v) {
    for(std::size_t k = 0; k < v.size(); ++k) {
      if(k + 32 < v.size()) prefetch_for_write(bucket + smaller(v[k + 32]));
      ++bucket[smaller(v[k])];
    }
  });
  for(std::size_t i = 0; i < n; ++i) end[i + 1] += end[i];
  std::vector<Edge> edges;
  reserve_on_huge_pages(edges, end[n]);
  edges.resize(end[n]);
  for_each_local_vector(local, [&](const auto& v) {
    for(std::size_t k = 0; k < v.size(); ++k) {
      if(k + 32 < v.size()) prefetch_for_write(end.data() + smaller(v[k + 32]));
      if(k + 16 < v.size()) prefetch_for_write(edges.data() + end[smaller(v[k + 16])]);
      const std::size_t i = input_index[v[k].first], j = input_index[v[k].second];
      edges[end[(std::min)(i, j)]++] = Edge((std::min)(i, j), (std::max)(i, j));
    }
  });
  for_each_chunk<ConcurrencyTag>(n, [&](std::size_t first, std::size_t last) {
    for(std::size_t i = first; i < last; ++i) {
      Edge* const b = edges.data() + (i == 0 ? 0 : end[i - 1]);
      Edge* const e = edges.data() + end[i];
      if(e - b > 16) {
        std::sort(b, e);
        continue;
      }
      // a bucket holds a few edges of the same smaller endpoint: insertion sort on the other one
      for(Edge* x = b + 1; x < e; ++x) {
        const std::size_t v = x->second;
        Edge* y = x;
        for(; y > b && (y - 1)->second > v; --y) y->second = (y - 1)->second;
        y->second = v;
      }
    }
  });
  return edges;
}

template <class ConcurrencyTag, class Local>
std::vector<Edge> sorted_input_edges(const Local& local, const std::vector<std::size_t>& input_index)
{
  std::size_t n = 0;
  for(std::size_t i : input_index) n = (std::max)(n, i + 1);
  // 32-bit offsets when they fit: half the memory of the offset array
  if(number_of_local_edges(local) <= std::size_t((std::numeric_limits<std::uint32_t>::max)()))
    return sorted_input_edges_with<ConcurrencyTag, std::uint32_t>(local, input_index, n);
  return sorted_input_edges_with<ConcurrencyTag, std::size_t>(local, input_index, n);
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_EDGE_SORTING_H
