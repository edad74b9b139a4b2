// A hash of an edge list, to check that two runs (sequential and parallel, old and new code) gave
// the same graph without storing it.
#ifndef PROXIMITY_GRAPHS_BENCHMARK_EDGE_HASH_H
#define PROXIMITY_GRAPHS_BENCHMARK_EDGE_HASH_H

#include <CGAL/Proximity_graphs/Edge_list.h>

#include <cstdint>
#include <vector>

// splitmix64 finaliser over the running hash: order-dependent, good enough to detect a change
inline std::uint64_t mix(std::uint64_t h, std::uint64_t x)
{
  h ^= x + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ull;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebull;
  return h ^ (h >> 31);
}

inline std::uint64_t edges_hash(const std::vector<CGAL::Proximity_graphs::Edge>& edges)
{
  std::uint64_t h = edges.size();
  for(const CGAL::Proximity_graphs::Edge& e : edges) h = mix(mix(h, e.first), e.second);
  return h;
}

#endif // PROXIMITY_GRAPHS_BENCHMARK_EDGE_HASH_H
