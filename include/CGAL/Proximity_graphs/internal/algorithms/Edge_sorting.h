// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_EDGE_SORTING_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_EDGE_SORTING_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/internal/platform/Memory_hints.h>
#include <CGAL/Proximity_graphs/internal/platform/parallel.h>

#include <algorithm>
#include <cstddef>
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

// Sorts edges given as (smaller, larger) input indices below `n`, in place, with passes that write
// to few places at a time: an in-place partition (American flag sort) into blocks of 2^12
// consecutive smaller endpoints; in each block a counting sort on the smaller endpoint through a
// buffer that stays in the L2 cache; in each run of one smaller endpoint (a few edges) an insertion
// sort on the larger one. All linear apart from the rare long runs. A one-pass bucket sort over all
// n endpoints would write each edge to a random place of a second array of all edges, fresh
// memory that costs page faults.
template <class ConcurrencyTag>
void sort_input_edges_in_place(std::vector<Edge>& edges, std::size_t n)
{
  constexpr int low_bits = 12;
  constexpr std::size_t width = std::size_t(1) << low_bits;
  const std::size_t blocks = (n >> low_bits) + 1;
  std::vector<std::size_t> begin(blocks + 1, 0);
  for(const Edge& e : edges) ++begin[(e.first >> low_bits) + 1];
  for(std::size_t b = 0; b < blocks; ++b) begin[b + 1] += begin[b];
  {
    // next[b]: the first place of block b that does not hold one of its edges yet. An edge taken
    // from there is swapped into the block it belongs to until one of block b comes back.
    std::vector<std::size_t> next(begin.begin(), begin.end() - 1);
    for(std::size_t b = 0; b < blocks; ++b)
      while(next[b] < begin[b + 1]) {
        Edge e = edges[next[b]];
        for(std::size_t c = e.first >> low_bits; c != b; c = e.first >> low_bits) std::swap(e, edges[next[c]++]);
        edges[next[b]++] = e;
      }
  }
  for_each_chunk<ConcurrencyTag>(blocks, [&](std::size_t first_block, std::size_t last_block) {
    std::vector<Edge> buffer;
    std::vector<std::size_t> end(width + 1);
    for(std::size_t b = first_block; b < last_block; ++b) {
      Edge* const block = edges.data() + begin[b];
      const std::size_t m = begin[b + 1] - begin[b];
      if(buffer.size() < m) buffer.resize(m);
      // end[c + 1]: first the size of run c, then (prefix sums) where run c + 1 begins; placing an
      // edge of run c advances end[c], so that in the end run c is [end[c - 1], end[c]).
      std::fill(end.begin(), end.end(), std::size_t(0));
      for(std::size_t k = 0; k < m; ++k) ++end[(block[k].first & (width - 1)) + 1];
      for(std::size_t c = 0; c < width; ++c) end[c + 1] += end[c];
      for(std::size_t k = 0; k < m; ++k) buffer[end[block[k].first & (width - 1)]++] = block[k];
      for(std::size_t c = 0; c < width; ++c) {
        Edge* const first = buffer.data() + (c == 0 ? 0 : end[c - 1]);
        Edge* const last = buffer.data() + end[c];
        if(last - first > 16) {
          std::sort(first, last);
          continue;
        }
        for(Edge* x = first + 1; x < last; ++x) {
          const std::size_t v = x->second;
          Edge* y = x;
          for(; y > first && (y - 1)->second > v; --y) y->second = (y - 1)->second;
          y->second = v;
        }
      }
      std::copy(buffer.begin(), buffer.begin() + std::ptrdiff_t(m), block);
    }
  }, 1);
}

inline std::size_t number_of_input_points(const std::vector<std::size_t>& input_index)
{
  std::size_t n = 0;
  for(std::size_t i : input_index) n = (std::max)(n, i + 1);
  return n;
}

// Maps edges between internal ids to input indices (`input_index[id]`), smaller first, and sorts
// them. `local` is a vector of edges or a vector of such vectors.
template <class ConcurrencyTag, class Local>
std::vector<Edge> sorted_input_edges(const Local& local, const std::vector<std::size_t>& input_index)
{
  std::vector<Edge> edges;
  reserve_on_huge_pages(edges, number_of_local_edges(local));
  for_each_local_vector(local, [&](const auto& v) {
    for(const auto& e : v) {
      const std::size_t i = input_index[e.first], j = input_index[e.second];
      edges.emplace_back((std::min)(i, j), (std::max)(i, j));
    }
  });
  sort_input_edges_in_place<ConcurrencyTag>(edges, number_of_input_points(input_index));
  return edges;
}

// The same for edges between internal ids that are already held as `Edge`s: mapped and sorted in
// their own storage, which becomes the result (no second array of edges).
template <class ConcurrencyTag>
std::vector<Edge> sorted_input_edges(std::vector<Edge>&& local, const std::vector<std::size_t>& input_index)
{
  std::vector<Edge> edges(std::move(local));
  for(Edge& e : edges) {
    const std::size_t i = input_index[e.first], j = input_index[e.second];
    e = Edge((std::min)(i, j), (std::max)(i, j));
  }
  sort_input_edges_in_place<ConcurrencyTag>(edges, number_of_input_points(input_index));
  return edges;
}

// The same for edges held in several vectors (parallel runs): joined into the first nonempty one.
template <class ConcurrencyTag>
std::vector<Edge> sorted_input_edges(std::vector<std::vector<Edge>>&& chunks, const std::vector<std::size_t>& input_index)
{
  const std::size_t m = number_of_local_edges(chunks);
  std::vector<Edge> joined;
  for(std::vector<Edge>& chunk : chunks) {
    if(joined.empty()) {
      joined.swap(chunk);
      reserve_on_huge_pages(joined, m);
    } else {
      joined.insert(joined.end(), chunk.begin(), chunk.end());
    }
    std::vector<Edge>().swap(chunk);
  }
  return sorted_input_edges<ConcurrencyTag>(std::move(joined), input_index);
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_ALGORITHMS_EDGE_SORTING_H
