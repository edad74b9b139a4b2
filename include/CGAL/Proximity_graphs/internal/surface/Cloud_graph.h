// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_CLOUD_GRAPH_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_CLOUD_GRAPH_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Exact_kruskal.h>
#include <CGAL/Proximity_graphs/internal/input/Duplicate_groups.h>

#include <CGAL/enum.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The cloud and its r-sphere-of-influence graph as the surface uses them: double coordinates,
// the groups of coincident points (every member is reached through its representative), the real
// edges as an adjacency with their lengths (without the edges of isolated points, see
// `isolation_factor`), the longest and the mean edge length at each point, the pruned (virtual)
// edges as a second adjacency that only the intersection's paths use, and the propagation of
// normals along the graph.
class Cloud_graph
{
public:
  // An r-SIG edge pq exists when |pq| <= rho_p + rho_q (rho: the radius of influence). One longer
  // than this factor times the smaller radius exists only because the other end's radius is at
  // least 15 times larger: the sphere of influence of an isolated point (an outlier) reaches across
  // the cloud and joins it to every point it covers. The surface does not use such edges: through
  // them one outlier would set the sampling density, hence the support of the weights, of all
  // those points, and it would belong to their component. On random samplings of smooth surfaces
  // the ratio stays below 7 (the largest among the edges of the tests' clouds), so those keep
  // every edge.
  static constexpr double isolation_factor = 16;

  Cloud_graph() = default;

  // `coordinates`: 3 per point; `g`: its r-SIG (only its real edges are used, and of those only
  // the ones that pass the isolation test above), whose radii are 2^radius_exponent times the
  // units of the coordinates
  Cloud_graph(std::vector<double> coordinates, const Influence_graph& g, int radius_exponent = 0)
    : coordinates_(std::move(coordinates))
  {
    const std::size_t n = size();
    representative_ = representatives(n, g.duplicate_groups);
    // the members of each site side by side, in the cloud's order (a site alone is its own member),
    // so that a search reads them from nearby memory
    member_start_.assign(n + 1, 0);
    for(const std::size_t r : representative_) ++member_start_[r + 1];
    for(std::size_t i = 0; i < n; ++i) member_start_[i + 1] += member_start_[i];
    member_.resize(n);
    std::vector<std::uint32_t> fill(member_start_.begin(), member_start_.end() - 1);
    for(std::size_t i = 0; i < n; ++i) member_[fill[representative_[i]]++] = std::uint32_t(i);
    std::vector<Edge> real = g.real_edges(), pruned = g.virtual_edges();
    if(g.radius.size() == n) {
      radius_ = g.radius;
      for(double& r : radius_) r = std::ldexp(r, -radius_exponent);
      const auto isolated = [&](const Edge& e) {
        const double smaller = (std::min)(radius_[e.first], radius_[e.second]);
        return std::sqrt(squared_distance(at(e.first), at(e.second))) > isolation_factor * smaller;
      };
      real.erase(std::remove_if(real.begin(), real.end(), isolated), real.end());
      pruned.erase(std::remove_if(pruned.begin(), pruned.end(), isolated), pruned.end());
    }
    adjacency(real, start_, neighbor_, length_);
    adjacency(pruned, virtual_start_, virtual_neighbor_, virtual_length_);
    longest_.assign(n, 0.0);
    mean_.assign(n, 0.0);
    for(std::size_t v = 0; v < n; ++v)
      for(std::size_t k = start_[v]; k < start_[v + 1]; ++k) {
        longest_[v] = (std::max)(longest_[v], length_[k]);
        mean_[v] += length_[k];
      }
    for(std::size_t i = 0; i < n; ++i)
      if(start_[i + 1] > start_[i]) mean_[i] /= double(start_[i + 1] - start_[i]);
    for(std::size_t i = 0; i < n; ++i) {
      longest_[i] = longest_[representative_[i]];
      mean_[i] = mean_[representative_[i]];
    }
  }

  std::size_t size() const { return coordinates_.size() / 3; }
  // whether the radii of influence are known (a graph put together by hand may lack them), and
  // the radius of point i: the distance to its r-th nearest other site
  bool has_radii() const { return radius_.size() == size(); }
  double radius(std::size_t i) const { return radius_[i]; }
  // whether point i (its representative) has no edge
  bool isolated(std::size_t i) const { return start_[representative_[i]] == start_[representative_[i] + 1]; }
  // the members of the group of coincident points of representative v (v alone if it has none),
  // ascending
  struct Members
  {
    const std::uint32_t *first, *last;
    const std::uint32_t* begin() const { return first; }
    const std::uint32_t* end() const { return last; }
  };
  Members members(std::size_t v) const
  {
    return Members{member_.data() + member_start_[v], member_.data() + member_start_[v + 1]};
  }
  const std::vector<double>& coordinates() const { return coordinates_; }
  const double* at(std::size_t i) const { return coordinates_.data() + 3 * i; }
  std::size_t representative(std::size_t i) const { return representative_[i]; }
  // the longest real edge at point i (that of its representative)
  double longest_edge(std::size_t i) const { return longest_[i]; }
  // the mean length of the real edges at point i (of its representative; 0 if it is isolated)
  double mean_edge(std::size_t i) const { return mean_[i]; }
  double longest_edge() const { return longest_.empty() ? 0.0 : *std::max_element(longest_.begin(), longest_.end()); }
  // the edges at v are the positions k in [edges_begin(v), edges_end(v)), to neighbor(k), of length(k)
  std::size_t edges_begin(std::size_t v) const { return start_[v]; }
  std::size_t edges_end(std::size_t v) const { return start_[v + 1]; }
  std::size_t neighbor(std::size_t k) const { return neighbor_[k]; }
  double length(std::size_t k) const { return length_[k]; }
  // the pruned edges at v, the same way (empty unless the graph was pruned)
  std::size_t virtual_begin(std::size_t v) const { return virtual_start_[v]; }
  std::size_t virtual_end(std::size_t v) const { return virtual_start_[v + 1]; }
  std::size_t virtual_neighbor(std::size_t k) const { return virtual_neighbor_[k]; }
  double virtual_length(std::size_t k) const { return virtual_length_[k]; }

  static double squared_distance(const double* a, const double* b)
  {
    return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]);
  }

  // Hoppe's propagation of the unoriented `normal`s (3 per point, those of the representatives are
  // read; a zero normal is unknown: no plane fits there): a minimum spanning forest of the graph
  // under the cost below (the package's one Kruskal), each tree rooted at its highest point with a
  // normal, turned upwards; each point's normal is flipped to agree with that of its nearest
  // ancestor with a normal. Unknown normals stay zero.
  std::vector<double> oriented_normals(std::vector<double> normal) const
  {
    const auto known = [&](std::size_t v) {
      return normal[3 * v] != 0 || normal[3 * v + 1] != 0 || normal[3 * v + 2] != 0;
    };
    const std::size_t n = size();
    // 1 - |n_v . n_w| as Hoppe's, plus how much the edge runs along the two normals: an edge
    // across a thin part (the two sides of an ear) joins nearly parallel normals too, and flipping
    // over it would orient one side inwards; the tree goes around such parts. The cost does not
    // depend on the signs of the normals, so the forest can be found before any flip.
    typedef Kruskal_item<std::uint32_t> Item;
    std::vector<Item> items;
    for(std::size_t v = 0; v < n; ++v)
      for(std::size_t k = start_[v]; k < start_[v + 1]; ++k) {
        const std::size_t w = neighbor_[k];
        if(w < v) continue;
        double c = 0, across_v = 0, across_w = 0;
        for(std::size_t j = 0; j < 3; ++j) {
          c += normal[3 * v + j] * normal[3 * w + j];
          const double e = (at(w)[j] - at(v)[j]) / length_[k];
          across_v += e * normal[3 * v + j];
          across_w += e * normal[3 * w + j];
        }
        // An unknown normal costs more than any pair of known ones (at most 3), so that the tree
        // joins the points with normals among themselves wherever the graph allows.
        const double cost = known(v) && known(w) ? 1 - std::abs(c) + std::abs(across_v) + std::abs(across_w) : 4;
        items.push_back({cost, v, w, std::uint32_t(v), std::uint32_t(w)});
      }
    // plain doubles: the orientation needs a forest of small cost, not an exact one; equal costs
    // are ordered by the index pair
    const std::vector<Edge> forest = exact_kruskal(
      std::move(items), n, [](double, double) { return false; }, [](const Item&, const Item&) { return EQUAL; });
    std::vector<std::size_t> first(n + 1, 0), next_to(2 * forest.size());
    for(const Edge& e : forest) {
      ++first[e.first + 1];
      ++first[e.second + 1];
    }
    for(std::size_t i = 0; i < n; ++i) first[i + 1] += first[i];
    std::vector<std::size_t> cursor(first.begin(), first.end() - 1);
    for(const Edge& e : forest) {
      next_to[cursor[e.first]++] = e.second;
      next_to[cursor[e.second]++] = e.first;
    }
    std::vector<char> done(n, 0);
    // guide[v]: the point whose normal v's children agree with (v itself, or v's nearest ancestor
    // with a known normal)
    std::vector<std::size_t> guide(n, 0);
    std::vector<std::size_t> by_height;
    for(std::size_t i = 0; i < n; ++i)
      if(representative_[i] == i) by_height.push_back(i);
    // the highest points with a normal first: they root the trees; trees without any known normal
    // are visited last and keep their zero normals
    std::sort(by_height.begin(), by_height.end(), [&](std::size_t a, std::size_t b) {
      if(known(a) != known(b)) return known(a);
      return at(a)[2] != at(b)[2] ? at(a)[2] > at(b)[2] : a < b;
    });
    std::vector<std::size_t> stack;
    for(std::size_t root : by_height) {
      if(done[root]) continue;
      if(normal[3 * root + 2] < 0)
        for(int k = 0; k < 3; ++k) normal[3 * root + std::size_t(k)] = -normal[3 * root + std::size_t(k)];
      done[root] = 1;
      guide[root] = root;
      stack.push_back(root);
      while(!stack.empty()) {
        const std::size_t parent = stack.back();
        stack.pop_back();
        const std::size_t reference = guide[parent];
        for(std::size_t k = first[parent]; k < first[parent + 1]; ++k) {
          const std::size_t v = next_to[k];
          if(done[v]) continue;
          done[v] = 1;
          double agreement = 0;
          for(int j = 0; j < 3; ++j) agreement += normal[3 * v + std::size_t(j)] * normal[3 * reference + std::size_t(j)];
          if(agreement < 0)
            for(int j = 0; j < 3; ++j) normal[3 * v + std::size_t(j)] = -normal[3 * v + std::size_t(j)];
          guide[v] = known(v) ? v : reference;
          stack.push_back(v);
        }
      }
    }
    return normal;
  }

private:
  // `edges` as an adjacency: the neighbours of v at positions [start[v], start[v + 1]), with the lengths
  void adjacency(const std::vector<Edge>& edges, std::vector<std::size_t>& start, std::vector<std::uint32_t>& neighbor,
                 std::vector<double>& length) const
  {
    const std::size_t n = size();
    start.assign(n + 1, 0);
    for(const Edge& e : edges) {
      ++start[e.first + 1];
      ++start[e.second + 1];
    }
    for(std::size_t i = 0; i < n; ++i) start[i + 1] += start[i];
    neighbor.resize(start[n]);
    length.resize(start[n]);
    std::vector<std::size_t> cursor(start.begin(), start.end() - 1);
    for(const Edge& e : edges) {
      const double l = std::sqrt(squared_distance(at(e.first), at(e.second)));
      for(const auto& [a, b] : {std::make_pair(e.first, e.second), std::make_pair(e.second, e.first)}) {
        neighbor[cursor[a]] = std::uint32_t(b);
        length[cursor[a]++] = l;
      }
    }
  }

  std::vector<double> coordinates_;               // 3 per point
  std::vector<std::size_t> representative_;       // the lowest index of each point's group of coincident points
  std::vector<std::uint32_t> member_start_;       // the members of representative v: member_[member_start_[v] ..
  std::vector<std::uint32_t> member_;             //   member_start_[v + 1]), empty for the others
  std::vector<std::size_t> start_;                // adjacency (CSR) of the real edges
  std::vector<std::uint32_t> neighbor_;
  std::vector<double> length_;
  std::vector<std::size_t> virtual_start_;        // adjacency (CSR) of the pruned edges
  std::vector<std::uint32_t> virtual_neighbor_;
  std::vector<double> virtual_length_;
  std::vector<double> longest_;                   // the longest edge at each point
  std::vector<double> mean_;                      // the mean edge length at each point
  std::vector<double> radius_;                    // the radius of influence of each point, if known
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_SURFACE_CLOUD_GRAPH_H
