// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_DELAUNAY_GRAPH_D_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_DELAUNAY_GRAPH_D_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Edge_sorting.h>
#include <CGAL/Proximity_graphs/internal/input/Input_sites.h>
#include <CGAL/Proximity_graphs/internal/input/Point_range.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Union_find.h>
#include <CGAL/Proximity_graphs/internal/platform/parallel.h>

#include <CGAL/Delaunay_triangulation.h>
#include <CGAL/Dimension.h>
#include <CGAL/Spatial_sort_traits_adapter_d.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/Triangulation_data_structure.h>
#include <CGAL/Triangulation_full_cell.h>
#include <CGAL/Triangulation_vertex.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

/// The largest dimension for which the Delaunay graphs of `Point_d` are computed: the number of
/// cells of a d-dimensional Delaunay triangulation grows like (d/2)! per point, beyond 6 it is
/// not practical.
constexpr int max_delaunay_dimension = 6;

// The static dimension of a dD kernel, or 0 for `Dynamic_dimension_tag`.
template <class Dimension> struct Static_dimension { static constexpr int value = 0; };
template <int D> struct Static_dimension<CGAL::Dimension_tag<D>> { static constexpr int value = D; };

inline void check_delaunay_dimension(int d)
{
  if(d > max_delaunay_dimension)
    throw Invalid_input("the Delaunay graph is computed for at most 6 dimensions (the points have " +
                        std::to_string(d) + ")");
}

// The Delaunay graph (empty-sphere definition) and the triangulation edges of distinct points of
// dimension d <= 6, through CGAL's dD `Delaunay_triangulation`. Sites are numbered 0..m-1.
//
// Why it is exact. Let k be the dimension of the affine hull A of the sites; CGAL's triangulation
// then has current dimension k and is a Delaunay triangulation of the sites inside A (its
// predicates are exact with Epick_d's filters and with Epeck_d, and ties are broken by a symbolic
// perturbation). A ball of R^d cuts A in a ball of A, so the Delaunay graph of the sites in R^d is
// their Delaunay graph inside A. There, a pair pq has an empty sphere iff p and q are vertices of
// one cell of the Delaunay subdivision (the set of sites on an empty sphere spans a face of the
// subdivision, and every face lies in a full-dimensional, bounded cell: no unbounded "cell"
// is needed). Each cell of the subdivision is the union of the triangulation cells sharing its
// circumsphere, and these are connected through their common facets, across which the opposite
// vertex lies ON the sphere. So: the edges of the triangulation cells, plus all pairs of every
// group of cells joined by such facets, decided by the exact in-sphere predicate
// (`Side_of_oriented_sphere_d` for k = d, `In_flat_side_of_oriented_sphere_d` inside A for k < d).
template <class ConcurrencyTag, class Kernel>
class Delaunay_graph_d
{
public:
  typedef std::uint32_t Id;
  typedef std::pair<Id, Id> Local_edge;
  typedef typename Kernel::Point_d Point;
  typedef CGAL::Triangulation_data_structure<typename Kernel::Dimension, CGAL::Triangulation_vertex<Kernel, Id>,
                                             CGAL::Triangulation_full_cell<Kernel, Id>>
    Tds;
  typedef CGAL::Delaunay_triangulation<Kernel, Tds> Triangulation;
  typedef typename Triangulation::Full_cell_const_handle Cell;

  // `points[i]` is site i (pairwise distinct), `d` the ambient dimension (<= 6).
  Delaunay_graph_d(const std::vector<Point>& points, int d, const Kernel& kernel = Kernel())
    : kernel_(kernel), points_(points), dt_(d, kernel)
  {
    // Hilbert order, then insertion with the previous cell as the hint, as the triangulation's
    // own range insertion does; here each vertex also records its site.
    std::vector<std::size_t> order(points.size()); // the key type of the property map
    for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    typedef typename CGAL::Pointer_property_map<Point>::const_type Map;
    const Map map = CGAL::make_property_map(points_);
    CGAL::spatial_sort(order.begin(), order.end(), CGAL::Spatial_sort_traits_adapter_d<Kernel, Map>(map, kernel_));
    typename Triangulation::Full_cell_handle hint;
    for(const std::size_t i : order) {
      const auto v = dt_.insert(points_[i], hint);
      v->data() = Id(i);
      hint = v->full_cell();
    }
    k_ = dt_.current_dimension();
    // Each finite cell records its position in `cells_`, for the grouping of co-spherical cells.
    for(auto c = dt_.full_cells_begin(); c != dt_.full_cells_end(); ++c) {
      if(dt_.is_infinite(c)) continue;
      if(cells_.size() == std::size_t(Id(-1))) throw Invalid_input("too many cells in the Delaunay triangulation");
      c->data() = Id(cells_.size());
      cells_.push_back(c);
    }
  }

  int current_dimension() const { return k_; }

  // The edges of the triangulation, i < j, sorted, each once.
  std::vector<Local_edge> triangulation_edges() const
  {
    const std::size_t m = points_.size();
    if(k_ < 1) return {};
    const std::size_t per_cell = std::size_t(k_) + 1;
    // Vertex ids of every cell, then the cells of every vertex (CSR): no pointer chasing later.
    std::vector<Id> cell_ids(cells_.size() * per_cell);
    for(std::size_t c = 0; c < cells_.size(); ++c)
      for(int i = 0; i <= k_; ++i) cell_ids[c * per_cell + std::size_t(i)] = cells_[c]->vertex(i)->data();
    std::vector<std::size_t> start(m + 1, 0);
    for(const Id v : cell_ids) ++start[v + 1];
    for(std::size_t v = 0; v < m; ++v) start[v + 1] += start[v];
    std::vector<Id> incident(cell_ids.size());
    {
      std::vector<std::size_t> cursor(start.begin(), start.end() - 1);
      for(std::size_t c = 0; c < cells_.size(); ++c)
        for(std::size_t i = 0; i < per_cell; ++i) incident[cursor[cell_ids[c * per_cell + i]]++] = Id(c);
    }
    // Each vertex collects its larger neighbours once (a stamp per neighbour), chunk by chunk so
    // that the parallel run gives the same list.
    constexpr std::size_t chunk = 256;
    std::vector<std::vector<Local_edge>> parts((m + chunk - 1) / chunk);
    for_each_chunk<ConcurrencyTag>(parts.size(), [&](std::size_t begin, std::size_t end) {
      std::vector<Id> stamp(m, Id(-1));
      std::vector<Id> neighbours;
      for(std::size_t part = begin; part < end; ++part)
        for(std::size_t v = part * chunk; v < (std::min)(m, (part + 1) * chunk); ++v) {
          neighbours.clear();
          for(std::size_t s = start[v]; s < start[v + 1]; ++s) {
            const Id* ids = cell_ids.data() + std::size_t(incident[s]) * per_cell;
            for(std::size_t i = 0; i < per_cell; ++i)
              if(ids[i] > v && stamp[ids[i]] != Id(v)) {
                stamp[ids[i]] = Id(v);
                neighbours.push_back(ids[i]);
              }
          }
          std::sort(neighbours.begin(), neighbours.end());
          for(const Id w : neighbours) parts[part].emplace_back(Id(v), w);
        }
    });
    std::vector<Local_edge> edges;
    for(const auto& part : parts) edges.insert(edges.end(), part.begin(), part.end());
    return edges;
  }

  // The empty-sphere Delaunay graph: the triangulation edges and all pairs of each co-spherical
  // group of cells; i < j, sorted, each once.
  std::vector<Local_edge> delaunay_graph() const
  {
    std::vector<Local_edge> edges = triangulation_edges();
    const std::size_t before = edges.size();
    for(const std::vector<Id>& g : cospherical_groups())
      for(std::size_t a = 0; a < g.size(); ++a)
        for(std::size_t b = a + 1; b < g.size(); ++b) edges.emplace_back(g[a], g[b]);
    if(edges.size() > before) {
      std::sort(edges.begin(), edges.end());
      edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    }
    return edges;
  }

private:
  // Whether the vertex of `n` opposite to `c` lies on the circumsphere of `c` (inside A).
  template <class Flat>
  bool on_sphere(const Cell& c, const Point& s, const Flat& flat) const
  {
    const auto first = dt_.points_begin(c), last = first + (k_ + 1);
    if(k_ == dt_.maximal_dimension())
      return kernel_.side_of_oriented_sphere_d_object()(first, last, s) == CGAL::ON_ORIENTED_BOUNDARY;
    return kernel_.in_flat_side_of_oriented_sphere_d_object()(*flat, first, last, s) == CGAL::ON_ORIENTED_BOUNDARY;
  }

  // The vertex sets (sorted) of the cells of the Delaunay subdivision made of more than one
  // triangulation cell.
  std::vector<std::vector<Id>> cospherical_groups() const
  {
    std::vector<std::vector<Id>> groups;
    if(k_ < 2) return groups; // in a line, a segment's circumsphere holds no third site
    typedef typename Kernel::Flat_orientation_d Flat_orientation;
    std::vector<Flat_orientation> flat; // the orientation of A when k < d (one, shared)
    if(k_ < dt_.maximal_dimension())
      flat.push_back(kernel_.construct_flat_orientation_d_object()(dt_.points_begin(cells_[0]),
                                                                    dt_.points_begin(cells_[0]) + (k_ + 1)));
    const Flat_orientation* fo = flat.empty() ? nullptr : &flat[0];

    std::vector<std::vector<std::pair<Id, Id>>> parts((cells_.size() + 1023) / 1024);
    const auto test = [&](std::size_t begin, std::size_t end) {
      for(std::size_t part = begin; part < end; ++part)
        for(std::size_t c = part * 1024; c < (std::min)(cells_.size(), (part + 1) * 1024); ++c) {
          const Cell& ch = cells_[c];
          for(int i = 0; i <= k_; ++i) {
            const Cell n = ch->neighbor(i);
            // each interior facet once: from its cell of smaller position
            if(dt_.is_infinite(n) || n->data() < Id(c)) continue;
            const Point& s = n->vertex(ch->mirror_index(i))->point();
            if(on_sphere(ch, s, fo)) parts[part].emplace_back(Id(c), n->data());
          }
        }
    };
    // The lazy numbers of Epeck_d are not safe to evaluate from several threads.
    if constexpr(std::is_same<typename Kernel::FT, double>::value) for_each_chunk<ConcurrencyTag>(parts.size(), test);
    else test(0, parts.size());

    Union_find uf(cells_.size());
    std::vector<Id> involved;
    for(const auto& part : parts)
      for(const auto& link : part) {
        uf.unite(link.first, link.second);
        involved.push_back(link.first);
        involved.push_back(link.second);
      }
    if(involved.empty()) return groups;
    std::sort(involved.begin(), involved.end());
    involved.erase(std::unique(involved.begin(), involved.end()), involved.end());
    std::map<std::size_t, std::vector<Id>> by_root;
    for(const Id c : involved) {
      std::vector<Id>& g = by_root[uf.find(c)];
      for(int i = 0; i <= k_; ++i) g.push_back(cells_[c]->vertex(i)->data());
    }
    for(auto& entry : by_root) {
      std::vector<Id>& g = entry.second;
      std::sort(g.begin(), g.end());
      g.erase(std::unique(g.begin(), g.end()), g.end());
      groups.push_back(std::move(g));
    }
    return groups;
  }

  Kernel kernel_;
  const std::vector<Point>& points_;
  Triangulation dt_;
  int k_ = -1;
  std::vector<Cell> cells_;
};

// The Delaunay graph (`triangulation_only`: the triangulation edges) of a range of `Point_d`:
// the sites are read, checked and merged as for the other graphs, then triangulated; the edges
// are written to `out` on input indices, sorted.
template <class ConcurrencyTag, class PointRange, class OutputIterator, class NP>
OutputIterator delaunay_graph_of_points_d(const PointRange& range, bool triangulation_only, OutputIterator out,
                                          const NP& np)
{
  typedef Metric_range_helper<PointRange, NP> Helper;
  typedef typename Helper::Kernel Kernel;
  constexpr int static_d = Static_dimension<typename Kernel::Dimension>::value;
  const auto input = read_input_sites(range, np, false); // the kernel decides; no double bounds
  if constexpr(static_d > max_delaunay_dimension) {
    // not even instantiated: the triangulation of 7 or more dimensions is refused
    check_delaunay_dimension(static_d);
    return out;
  } else {
    check_delaunay_dimension(input.d);
    report_duplicate_groups(input.duplicate_groups, np);
    if(input.size() < 2) return out;
    // The point of each site (the lowest index of its group), in input order.
    typedef typename Kernel::Point_d Point;
    const auto point_map = Helper::point_map(np);
    std::vector<Point> points;
    points.reserve(input.size());
    std::size_t i = 0;
    for(const auto& value : range) {
      if(points.size() < input.size() && input.input_index[points.size()] == i) points.push_back(get(point_map, value));
      ++i;
    }
    const Kernel kernel = Helper::geom_traits(np);
    const Delaunay_graph_d<ConcurrencyTag, Kernel> graph(points, input.d, kernel);
    const auto local = triangulation_only ? graph.triangulation_edges() : graph.delaunay_graph();
    for(const Edge& e : sorted_input_edges<ConcurrencyTag>(local, input.input_index)) *out++ = e;
    return out;
  }
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_DELAUNAY_GRAPH_D_H
