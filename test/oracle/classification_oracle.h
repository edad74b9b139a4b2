// Exact brute-force reference for nearest-neighbour classification, editing and cleaning.
//
// Written from the definitions in the library's documentation, with GMP rationals on the input
// coordinates (finite doubles convert exactly) and no code shared with the library:
//  * k-NN rule: the samples ordered by (exact squared distance to the query, index); the first k
//    vote; a tie between classes goes to the tied class whose member comes first in that order;
//  * neighbours in a graph: the other samples at the same place, and every sample at a site adjacent
//    to the sample's site (sites are the distinct points; graphs are given on representatives);
//  * editing: a sample goes when all its neighbours have its class;
//  * cleaning: a sample with m > 0 neighbours goes when its own class is not among the classes with
//    most neighbours and the winning count v satisfies v >= f m; repeated on what is left;
//  * Wilson: a sample goes when the k-NN rule over the other samples gives another class.
#ifndef PG_ORACLE_CLASSIFICATION_ORACLE_H
#define PG_ORACLE_CLASSIFICATION_ORACLE_H

#include "oracle/influence_oracle.h"

#include <gmpxx.h>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace pg_classification_oracle {

using Q = mpq_class;
using Point = pg_influence_oracle::Point;
using Points = pg_influence_oracle::Points;
using Edges = std::vector<std::pair<std::size_t, std::size_t>>;
using Neighbors = std::vector<std::vector<std::size_t>>;
constexpr std::size_t none = std::size_t(-1);

inline Q squared_distance(const Point& a, const Point& b)
{
  Q s = 0;
  for (std::size_t k = 0; k < a.size(); ++k) s += (a[k] - b[k]) * (a[k] - b[k]);
  return s;
}

// All samples except `skip`, by (squared distance to q, index); the first k.
inline std::vector<std::size_t> nearest(const Points& train, const Point& q, std::size_t k, std::size_t skip = none)
{
  std::vector<std::pair<Q, std::size_t>> order;
  for (std::size_t i = 0; i < train.size(); ++i)
    if (i != skip) order.emplace_back(squared_distance(train[i], q), i);
  std::sort(order.begin(), order.end());
  std::vector<std::size_t> out;
  for (std::size_t j = 0; j < k && j < order.size(); ++j) out.push_back(order[j].second);
  return out;
}

inline std::size_t vote(const std::vector<std::size_t>& order, const std::vector<std::size_t>& class_of)
{
  std::map<std::size_t, std::size_t> count;
  std::size_t best = 0;
  for (std::size_t s : order) best = std::max(best, ++count[class_of[s]]);
  for (std::size_t s : order)
    if (count[class_of[s]] == best) return class_of[s];
  return none;
}

// Sample neighbourhoods from site edges between representatives (both directions are added when
// `undirected`), with coincident samples found exactly.
inline Neighbors expand(const Points& pts, const Edges& site_edges, bool undirected)
{
  const std::size_t n = pts.size();
  std::vector<std::size_t> site(n);
  for (std::size_t i = 0; i < n; ++i) {
    site[i] = i;
    for (std::size_t j = 0; j < i; ++j)
      if (pts[j] == pts[i]) { site[i] = site[j]; break; }
  }
  Neighbors nb(n);
  const auto link = [&](std::size_t a, std::size_t b) {
    for (std::size_t i = 0; i < n; ++i)
      if (site[i] == a)
        for (std::size_t j = 0; j < n; ++j)
          if (site[j] == b) nb[i].push_back(j);
  };
  for (const auto& e : site_edges) {
    link(e.first, e.second);
    if (undirected) link(e.second, e.first);
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j && site[i] == site[j]) nb[i].push_back(j);
  for (auto& l : nb) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  return nb;
}

inline std::vector<std::size_t> edit(const Neighbors& nb, const std::vector<std::size_t>& class_of)
{
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < nb.size(); ++i) {
    bool mixed = false;
    for (std::size_t j : nb[i]) mixed = mixed || class_of[j] != class_of[i];
    if (mixed) kept.push_back(i);
  }
  return kept;
}

struct Cleaning
{
  std::vector<std::size_t> kept;
  std::vector<std::size_t> round_of; // per sample: the round that removed it, 0 if kept
  std::size_t rounds = 0;
};

// `graph(subset)` gives the neighbourhoods of the samples `subset` (positions in the subset), or
// throws when the graph cannot be built.
inline Cleaning clean(std::size_t n, const std::vector<std::size_t>& class_of, const Q& fraction, std::size_t max_rounds,
                      const std::function<Neighbors(const std::vector<std::size_t>&)>& graph)
{
  Cleaning c;
  c.round_of.assign(n, 0);
  std::vector<std::size_t> alive(n);
  for (std::size_t i = 0; i < n; ++i) alive[i] = i;
  for (std::size_t round = 1; max_rounds == 0 || round <= max_rounds; ++round) {
    Neighbors nb;
    try {
      nb = graph(alive);
    } catch (...) {
      if (round == 1) throw;
      break;
    }
    std::vector<std::size_t> next;
    for (std::size_t s = 0; s < alive.size(); ++s) {
      std::map<std::size_t, std::size_t> count;
      std::size_t best = 0;
      for (std::size_t j : nb[s]) best = std::max(best, ++count[class_of[alive[j]]]);
      const std::size_t m = nb[s].size();
      const bool marked = m > 0 && count[class_of[alive[s]]] != best && Q(best) >= fraction * Q(m);
      if (marked) c.round_of[alive[s]] = round;
      else next.push_back(alive[s]);
    }
    c.rounds = round;
    const bool changed = next.size() != alive.size();
    alive = next;
    if (!changed || alive.size() < 2) break;
  }
  c.kept = alive;
  return c;
}

inline std::vector<std::size_t> wilson(const Points& pts, const std::vector<std::size_t>& class_of, std::size_t k)
{
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (vote(nearest(pts, pts[i], k, i), class_of) == class_of[i]) kept.push_back(i);
  return kept;
}

} // namespace pg_classification_oracle

#endif // PG_ORACLE_CLASSIFICATION_ORACLE_H
