// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_DELAUNAY_CANDIDATES_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_DELAUNAY_CANDIDATES_H

#include <CGAL/Proximity_graphs/internal/arithmetic/Approximate_frame.h>
#include <CGAL/Proximity_graphs/internal/delaunay/Circumcenter_buckets.h>
#include <CGAL/Proximity_graphs/internal/delaunay/Dimension_tools.h>
#include <CGAL/Proximity_graphs/internal/delaunay/Exact_tests.h>
#include <CGAL/Proximity_graphs/internal/platform/Memory_hints.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Union_find.h>
#include <CGAL/Proximity_graphs/internal/platform/parallel.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// Bits of `Delaunay_candidates::flags`: which ring test removed the edge.
enum Ring_flag : std::uint8_t { killed_by_ball = 1, killed_by_lune = 2 };

// The edges of a Delaunay triangulation, on local ids, as adjacency lists (only neighbours with a
// larger id), with the result of the ring tests, plus the co-spherical groups of cells.
//
// Ring tests. In a full-dimensional triangulation every cell incident to edge pq has its other
// vertices tested against the diametral ball (and, if asked, the β-lune) of pq. For the ball this
// is exact: pq is a Gabriel edge iff its midpoint lies in the closed Voronoi face of p and q, and
// that face is cut out of the bisector by the ring vertices alone, for the open and the closed
// ball. For the lune it only *removes* edges (a witness is a witness); an edge that survives must
// still be confirmed by a search over all points, since the lune reaches beyond the ring.
template <class GT, int D>
struct Delaunay_candidates
{
  bool full_dimensional = false;
  std::vector<std::size_t> offsets{0}; // neighbours of i: neighbors[offsets[i] .. offsets[i+1])
  std::vector<Local_id> neighbors;
  std::vector<std::uint8_t> flags;
  // Vertex sets (sorted) of the Delaunay cells made of more than one triangulation cell, i.e. of
  // groups of adjacent cells with one common empty circumsphere.
  std::vector<std::vector<Local_id>> cospherical_groups;

  template <class F> // f(i, j, flags) for every edge, i < j
  void for_each_edge(const F& f) const
  {
    for(std::size_t i = 0; i + 1 < offsets.size(); ++i)
      for(std::size_t k = offsets[i]; k < offsets[i + 1]; ++k)
        f(Local_id(i), neighbors[k], flags[k]);
  }
};

template <class Tr, int D> struct Cell_handle_of { typedef typename Tr::Cell_handle type; };
template <class Tr> struct Cell_handle_of<Tr, 2> { typedef typename Tr::Face_handle type; };

// `Triangulation`: a Delaunay triangulation of `GT`'s points whose vertex infos are ids.
template <class ConcurrencyTag, class GT, int D,
          class Triangulation = typename Dimension_tools<GT, D>::Triangulation>
class Delaunay_candidate_builder
{
  typedef Dimension_tools<GT, D> Tools;
  typedef typename Tools::Point Point;

public:
  // `points[id]` is the point of the vertex whose info is `id`; `number_of_ids` bounds the infos.
  // `ball` / `lune`: ring tests to run (nullptr: none). `groups`: collect co-spherical groups.
  Delaunay_candidate_builder(const GT& gt, const Triangulation& dt, const std::vector<Point>& points,
                             const Exact_tests<GT, D>* ball, const Exact_tests<GT, D>* lune, bool groups)
    : gt_(gt), dt_(dt), points_(points), ball_(ball), lune_(lune), groups_(groups) {}

  Delaunay_candidates<GT, D> build() const
  {
    Delaunay_candidates<GT, D> result;
    const std::size_t m = points_.size();
    if(dt_.dimension() == D) {
      result.full_dimensional = true;
      full_dimensional_edges(result, m);
    } else if(dt_.dimension() >= 1) {
      degenerate_edges(result, m);
      if constexpr(D == 3)
        if(groups_ && dt_.dimension() == 2) cocircular_facets(result);
    } else {
      result.offsets.assign(m + 1, 0);
    }
    return result;
  }

private:
  typedef typename Cell_handle_of<Triangulation, D>::type Cell; // a face in 2D

  static std::uint32_t id_of(const Cell& c, int i) { return std::uint32_t(c->vertex(i)->info()); }

  // Ring tests of edge (a, b) of a cell against the cell's other vertices. `squared[a][b]` holds
  // the rounded squared edge lengths of the cell when the squared-length filter applies: every
  // test is then a few additions, and the exact test runs only when they cannot decide.
  std::uint8_t ring_flags(const std::uint32_t* ids, int a, int b, const double (*squared)[D + 1]) const
  {
    std::uint8_t f = 0;
    const Point& p = points_[ids[a]];
    const Point& q = points_[ids[b]];
    for(int k = 0; k <= D; ++k) {
      if(k == a || k == b) continue;
      const Point& v = points_[ids[k]];
      if(ball_ != nullptr && !(f & killed_by_ball)) {
        int kill = -1;
        if constexpr(Exact_tests<GT, D>::has_squared_length_filter)
          kill = ball_->gabriel_from_squared_lengths(squared[a][b], squared[a][k], squared[b][k]);
        if(kill == 1 || (kill == -1 && ball_->kills_gabriel(p, q, v))) f |= killed_by_ball;
      }
      if(lune_ != nullptr && !(f & killed_by_lune)) {
        int kill = -1;
        if constexpr(Exact_tests<GT, D>::has_squared_length_filter)
          kill = lune_->lune_from_squared_lengths(squared[a][b], squared[a][k], squared[b][k]);
        if(kill == 1 || (kill == -1 && lune_->kills_lune(p, q, v))) f |= killed_by_lune;
      }
    }
    return f;
  }

  // The ring flags of every edge of a cell, in the order (0,1), (0,2), ... For the Gabriel ball
  // alone, on squared lengths in the filter's safe range, the filter runs without branches and
  // only the edges it leaves open go to `ring_flags()`.
  void cell_ring_flags(const std::uint32_t* ids, const double (*squared)[D + 1], std::uint8_t* flags) const
  {
    typedef Exact_tests<GT, D> Tests;
    if constexpr(Tests::has_squared_length_filter) {
      bool safe = true;
      for(int a = 0; a <= D; ++a)
        for(int b = a + 1; b <= D; ++b) safe = safe && Tests::squared_length_safe(squared[a][b]);
      if(ball_ != nullptr && lune_ == nullptr && safe) {
        int edge = 0;
        for(int a = 0; a <= D; ++a)
          for(int b = a + 1; b <= D; ++b, ++edge) {
            bool kill = false, open = false;
            for(int k = 0; k <= D; ++k) {
              if(k == a || k == b) continue;
              const int r = Tests::gabriel_from_safe_squared_lengths(squared[a][b], squared[a][k], squared[b][k]);
              kill |= (r == 1);
              open |= (r == -1);
            }
            flags[edge] = std::uint8_t(kill) * killed_by_ball;
            if(open & !kill) flags[edge] = ring_flags(ids, a, b, squared);
          }
        return;
      }
    }
    int edge = 0;
    for(int a = 0; a <= D; ++a)
      for(int b = a + 1; b <= D; ++b) flags[edge++] = ring_flags(ids, a, b, squared);
  }

  // Merges the entries of one vertex that name the same neighbour (OR of their flags), in place;
  // returns how many distinct neighbours remain, sorted. A vertex has a few dozen entries, so a
  // small open-addressing table beats sorting them; large stars fall back to sorting.
  static std::size_t merge_copies(std::uint32_t* first, std::uint32_t* last)
  {
    const std::size_t count = std::size_t(last - first);
    constexpr std::uint32_t empty = 0xffffffffu; // key 2^30 - 1: never an id
    std::uint32_t* out = first;
    if(count <= 96) {
      // 2^bits > count, so a free slot always remains; an edge has about five copies (one per
      // cell around it), so the table is typically a fifth full
      int bits = 4;
      while((std::size_t(1) << bits) <= count) ++bits;
      const std::uint32_t mask = (std::uint32_t(1) << bits) - 1;
      std::uint32_t table[256];
      std::fill(table, table + mask + 1, empty);
      for(const std::uint32_t* it = first; it != last; ++it) {
        const std::uint32_t key = *it >> 2;
        std::uint32_t h = (key * 2654435761u) >> (32 - bits);
        while(table[h] != empty && (table[h] >> 2) != key) h = (h + 1) & mask;
        table[h] = (table[h] == empty) ? *it : (table[h] | *it);
      }
      for(std::uint32_t h = 0; h <= mask; ++h)
        if(table[h] != empty) *out++ = table[h];
      std::sort(first, out); // distinct keys, so this orders by neighbour
      return std::size_t(out - first);
    }
    std::sort(first, last);
    for(std::uint32_t* it = first; it != last;) {
      std::uint32_t merged = *it;
      const std::uint32_t key = *it >> 2;
      for(++it; it != last && (*it >> 2) == key; ++it) merged |= *it;
      *out++ = merged;
    }
    return std::size_t(out - first);
  }

  // Every edge appears once per incident cell: copy the cells' ids into a flat array (the only
  // pass that follows the triangulation's pointers, which also registers the cells' circumcentres
  // when co-spherical groups are asked for), count, fill, then sort and merge per vertex.
  void full_dimensional_edges(Delaunay_candidates<GT, D>& result, std::size_t m) const
  {
    // The triangulation data structure's cell count (infinite cells included) bounds the finite
    // cells without the pass that counting them would take.
    std::size_t cell_bound;
    if constexpr(D == 2) cell_bound = dt_.tds().number_of_faces();
    else cell_bound = dt_.tds().number_of_cells();
    std::vector<std::uint32_t> cell_ids;
    reserve_on_huge_pages(cell_ids, (D + 1) * cell_bound);
    std::optional<Circumcenter_buckets<D>> buckets;
    if constexpr(Exact_tests<GT, D>::has_squared_length_filter)
      if(groups_) {
        const auto box = bounding_box();
        buckets.emplace(box.first, box.second, cell_bound);
      }
    std::vector<Cell> refused; // cells the buckets refused: tested against their neighbours
    // The circumcentres are computed in batches, apart from the pointer chasing, which then
    // overlaps its memory waits better.
    constexpr int batch = 128;
    std::array<double, D> batch_points[batch][D + 1];
    Cell batch_cells[batch];
    int in_batch = 0;
    std::uint32_t batch_first = 0;
    auto flush = [&]() {
      if constexpr(Exact_tests<GT, D>::has_squared_length_filter)
        for(int b = 0; b < in_batch; ++b)
          if(!buckets->add(batch_first + b, batch_points[b])) refused.push_back(batch_cells[b]);
      batch_first += in_batch;
      in_batch = 0;
    };
    for(auto c = finite_cells_begin(); c != finite_cells_end(); ++c) {
      for(int i = 0; i <= D; ++i) cell_ids.push_back(std::uint32_t(c->vertex(i)->info()));
      if constexpr(Exact_tests<GT, D>::has_squared_length_filter)
        if(buckets) {
          for(int i = 0; i <= D; ++i)
            for(int j = 0; j < D; ++j) batch_points[in_batch][i][j] = c->vertex(i)->point().cartesian(j);
          batch_cells[in_batch] = c;
          if(++in_batch == batch) flush();
        }
    }
    if(buckets) flush();
    const std::size_t number_of_cells = cell_ids.size() / (D + 1);
    if(groups_) cospherical_cells(result, cell_ids, buckets ? &*buckets : nullptr, refused);
    buckets.reset();

    std::vector<std::size_t> start(m + 1, 0);
    for(std::size_t k = 0; k < number_of_cells; ++k) {
      const std::uint32_t* ids = cell_ids.data() + k * (D + 1);
      for(int a = 0; a <= D; ++a)
        for(int b = a + 1; b <= D; ++b)
          ++start[(std::min)(ids[a], ids[b]) + 1];
    }
    for(std::size_t i = 0; i < m; ++i) start[i + 1] += start[i];

    // entry = (larger id << 2) | ring flags
    std::vector<std::uint32_t> entries;
    reserve_on_huge_pages(entries, start[m]);
    entries.resize(start[m]);
    auto fill_cells = [&](std::size_t begin, std::size_t end, auto&& next_slot) {
      const bool ring_tests = (ball_ != nullptr || lune_ != nullptr);
      double squared[D + 1][D + 1];
      for(std::size_t k = begin; k < end; ++k) {
        const std::uint32_t* ids = cell_ids.data() + k * (D + 1);
        if constexpr(Exact_tests<GT, D>::has_squared_length_filter)
          if(ring_tests)
            for(int a = 0; a <= D; ++a)
              for(int b = a + 1; b <= D; ++b)
                squared[a][b] = squared[b][a] =
                  Exact_tests<GT, D>::squared_length(points_[ids[a]], points_[ids[b]]);
        std::uint8_t flags[(D + 1) * D / 2] = {};
        if(ring_tests) cell_ring_flags(ids, squared, flags);
        int edge = 0;
        for(int a = 0; a <= D; ++a)
          for(int b = a + 1; b <= D; ++b) {
            const std::uint8_t f = flags[edge++];
            const std::uint32_t lo = (std::min)(ids[a], ids[b]), hi = (std::max)(ids[a], ids[b]);
            entries[next_slot(lo)] = (hi << 2) | f;
          }
      }
    };
    if constexpr(is_parallel<ConcurrencyTag>()) {
      std::unique_ptr<std::atomic<std::size_t>[]> cursor(new std::atomic<std::size_t>[m]);
      for(std::size_t i = 0; i < m; ++i) cursor[i].store(start[i], std::memory_order_relaxed);
      for_each_chunk<ConcurrencyTag>(number_of_cells, [&](std::size_t begin, std::size_t end) {
        fill_cells(begin, end, [&](std::uint32_t lo) { return cursor[lo].fetch_add(1, std::memory_order_relaxed); });
      });
    } else {
      std::vector<std::size_t> cursor(start.begin(), start.end() - 1);
      fill_cells(0, number_of_cells, [&](std::uint32_t lo) { return cursor[lo]++; });
    }
    cell_ids.clear();
    cell_ids.shrink_to_fit();

    // Merge the copies of each edge: an edge is removed if any of its cells removed it.
    std::vector<std::size_t> kept(m, 0);
    for_each_chunk<ConcurrencyTag>(m, [&](std::size_t begin, std::size_t end) {
      for(std::size_t i = begin; i < end; ++i)
        kept[i] = merge_copies(entries.data() + start[i], entries.data() + start[i + 1]);
    });

    result.offsets.assign(m + 1, 0);
    for(std::size_t i = 0; i < m; ++i) result.offsets[i + 1] = result.offsets[i] + kept[i];
    reserve_on_huge_pages(result.neighbors, result.offsets[m]);
    result.neighbors.resize(result.offsets[m]);
    reserve_on_huge_pages(result.flags, result.offsets[m]);
    result.flags.resize(result.offsets[m]);
    for_each_chunk<ConcurrencyTag>(m, [&](std::size_t begin, std::size_t end) {
      for(std::size_t i = begin; i < end; ++i)
        for(std::size_t k = 0; k < kept[i]; ++k) {
          const std::uint32_t e = entries[start[i] + k];
          result.neighbors[result.offsets[i] + k] = e >> 2;
          result.flags[result.offsets[i] + k] = std::uint8_t(e & 3);
        }
    });
  }

  // Lower-dimensional triangulations (collinear input, coplanar input in 3D): the edges only;
  // no ring shortcut applies, the callers confirm every candidate.
  void degenerate_edges(Delaunay_candidates<GT, D>& result, std::size_t m) const
  {
    std::vector<std::vector<Local_id>> adjacency(m);
    for(auto e = dt_.finite_edges_begin(); e != dt_.finite_edges_end(); ++e) {
      Local_id a, b;
      if constexpr(D == 2) {
        a = Local_id(e->first->vertex(Triangulation::cw(e->second))->info());
        b = Local_id(e->first->vertex(Triangulation::ccw(e->second))->info());
      } else {
        a = Local_id(e->first->vertex(e->second)->info());
        b = Local_id(e->first->vertex(e->third)->info());
      }
      adjacency[(std::min)(a, b)].push_back((std::max)(a, b));
    }
    result.offsets.assign(m + 1, 0);
    for(std::size_t i = 0; i < m; ++i) {
      std::sort(adjacency[i].begin(), adjacency[i].end());
      result.offsets[i + 1] = result.offsets[i] + adjacency[i].size();
      result.neighbors.insert(result.neighbors.end(), adjacency[i].begin(), adjacency[i].end());
    }
    result.flags.assign(result.neighbors.size(), 0);
  }

  // Does `s` lie on the circumsphere of the cell with vertex ids `ids`?
  bool on_sphere(const std::uint32_t* ids, const Point& s) const
  {
    if constexpr(D == 2)
      return Tools::cocircular(gt_, points_[ids[0]], points_[ids[1]], points_[ids[2]], s);
    else
      return Tools::cospherical(gt_, points_[ids[0]], points_[ids[1]], points_[ids[2]], points_[ids[3]], s);
  }

  // Cells are numbered in the order of the finite cell (or facet) iterator.
  typedef std::pair<std::uint32_t, std::uint32_t> Cell_link;

  struct Cell_hash
  {
    std::size_t operator()(const Cell& c) const { return std::hash<const void*>()(static_cast<const void*>(&*c)); }
  };

  // Numbers of the cells of `links` (pairs of handles): one pass over the cells.
  // `for_each_cell(f)` calls `f(cell)` for every cell in the numbering order.
  template <class For_each_cell>
  static std::vector<Cell_link> numbered(const std::vector<std::pair<Cell, Cell>>& links, const For_each_cell& for_each_cell)
  {
    std::vector<Cell_link> result;
    if(links.empty()) return result;
    std::unordered_map<Cell, std::uint32_t, Cell_hash> number;
    for(const auto& l : links) {
      number.emplace(l.first, 0);
      number.emplace(l.second, 0);
    }
    std::uint32_t k = 0;
    for_each_cell([&](const Cell& c) {
      const auto it = number.find(c);
      if(it != number.end()) it->second = k;
      ++k;
    });
    for(const auto& l : links) result.emplace_back(number[l.first], number[l.second]);
    return result;
  }

  // Groups the cells whose circumspheres coincide: each group is one cell of the Delaunay
  // subdivision. The cells of a group are connected through their shared facets, and two
  // adjacent cells share their sphere iff the far vertex of one lies on the sphere of the other.
  // With `buckets`, only adjacent cells of a common circumcentre bucket are tested, plus every
  // neighbour of the cells the buckets refused: every facet inside a group is tested that way,
  // since the cells of a group that the buckets accept all share a bucket. Without (kernels
  // other than filtered doubles), every interior facet is tested.
  void cospherical_cells(Delaunay_candidates<GT, D>& result, const std::vector<std::uint32_t>& cell_ids,
                         Circumcenter_buckets<D>* buckets, const std::vector<Cell>& refused) const
  {
    std::vector<Cell_link> links;
    if(buckets != nullptr) {
      // adjacent cells of a bucket: equal facets, i.e. equal ids once one vertex is left out
      std::vector<std::pair<std::array<Local_id, D>, std::uint32_t>> facets;
      buckets->for_each_shared_bucket([&](const std::uint32_t* cells, std::size_t size) {
        facets.clear();
        for(std::size_t c = 0; c < size; ++c) {
          std::array<Local_id, D + 1> ids;
          std::copy(cell_ids.begin() + std::size_t(cells[c]) * (D + 1), cell_ids.begin() + std::size_t(cells[c] + 1) * (D + 1), ids.begin());
          std::sort(ids.begin(), ids.end());
          for(int skip = 0; skip <= D; ++skip) {
            std::array<Local_id, D> f;
            for(int i = 0, j = 0; i <= D; ++i)
              if(i != skip) f[j++] = ids[i];
            facets.emplace_back(f, cells[c]);
          }
        }
        std::sort(facets.begin(), facets.end());
        for(std::size_t f = 0; f + 1 < facets.size(); ++f) {
          if(facets[f].first != facets[f + 1].first) continue;
          const std::uint32_t* a = cell_ids.data() + std::size_t(facets[f].second) * (D + 1);
          const std::uint32_t* b = cell_ids.data() + std::size_t(facets[f + 1].second) * (D + 1);
          Local_id far = b[0]; // the vertex of b that a lacks
          for(int i = 0; i <= D; ++i)
            if(std::find(a, a + D + 1, b[i]) == a + D + 1) far = b[i];
          if(on_sphere(a, points_[far])) links.emplace_back(facets[f].second, facets[f + 1].second);
        }
      });
    }
    std::vector<std::pair<Cell, Cell>> handle_links;
    auto test_neighbors = [&](const Cell& ch, bool once) {
      std::uint32_t ids[D + 1];
      for(int i = 0; i <= D; ++i) ids[i] = id_of(ch, i);
      for(int i = 0; i <= D; ++i) {
        const Cell n = ch->neighbor(i);
        if(dt_.is_infinite(n) || (once && !(ch < n))) continue;
        if(on_sphere(ids, points_[id_of(n, n->index(ch))])) handle_links.emplace_back(ch, n);
      }
    };
    if(buckets != nullptr) {
      for(const Cell& ch : refused) test_neighbors(ch, false);
    } else {
      for(auto c = finite_cells_begin(); c != finite_cells_end(); ++c) test_neighbors(c, true);
    }
    const auto cells = [&](const auto& f) {
      for(auto c = finite_cells_begin(); c != finite_cells_end(); ++c) f(Cell(c));
    };
    for(const Cell_link& l : numbered(handle_links, cells)) links.push_back(l);
    groups_from_links(links, cell_ids, D + 1, result);
  }

  // The same for a 3D triangulation of coplanar points, whose cells are triangles.
  void cocircular_facets(Delaunay_candidates<GT, D>& result) const
  {
    std::vector<std::pair<Cell, Cell>> same_circle;
    std::vector<std::uint32_t> facet_ids;
    for(auto f = dt_.finite_facets_begin(); f != dt_.finite_facets_end(); ++f) {
      const Cell ch = f->first;
      for(int i = 0; i < 3; ++i) facet_ids.push_back(id_of(ch, i));
      for(int i = 0; i < 3; ++i) {
        const Cell n = ch->neighbor(i);
        // (is_infinite() of a cell requires dimension 3; the triangle's own test is the same)
        if(n->has_vertex(dt_.infinite_vertex()) || !(ch < n)) continue;
        const Point& s = n->vertex(n->index(ch))->point();
        if(Tools::coplanar_cocircular(gt_, ch->vertex(0)->point(), ch->vertex(1)->point(),
                                      ch->vertex(2)->point(), s))
          same_circle.emplace_back(ch, n);
      }
    }
    // the facet iterator of a flat 3D triangulation visits each triangle once, as (cell, 3)
    const auto triangles = [&](const auto& f) {
      for(auto t = dt_.finite_facets_begin(); t != dt_.finite_facets_end(); ++t) f(t->first);
    };
    groups_from_links(numbered(same_circle, triangles), facet_ids, 3, result);
  }

  // The vertex sets of the connected components of `links`; cell k has the vertex ids
  // `ids[k * size .. (k + 1) * size)`.
  static void groups_from_links(const std::vector<Cell_link>& links, const std::vector<std::uint32_t>& ids, int size,
                                Delaunay_candidates<GT, D>& result)
  {
    if(links.empty()) return;
    // the cells involved, numbered 0..count-1
    std::vector<std::uint32_t> cells;
    cells.reserve(2 * links.size());
    for(const Cell_link& l : links) {
      cells.push_back(l.first);
      cells.push_back(l.second);
    }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    auto index = [&](std::uint32_t k) { return std::size_t(std::lower_bound(cells.begin(), cells.end(), k) - cells.begin()); };
    Union_find uf(cells.size());
    for(const Cell_link& l : links) uf.unite(index(l.first), index(l.second));
    // cells by component (a counting sort on the root), then each component's vertices
    std::vector<std::size_t> root(cells.size()), start(cells.size() + 1, 0);
    for(std::size_t c = 0; c < cells.size(); ++c) ++start[(root[c] = uf.find(c)) + 1];
    for(std::size_t c = 0; c < cells.size(); ++c) start[c + 1] += start[c];
    std::vector<std::uint32_t> by_component(cells.size());
    {
      std::vector<std::size_t> next(start.begin(), start.end() - 1);
      for(std::size_t c = 0; c < cells.size(); ++c) by_component[next[root[c]]++] = cells[c];
    }
    for(std::size_t r = 0; r < cells.size(); ++r) {
      if(start[r + 1] == start[r]) continue;
      std::vector<Local_id> group;
      for(std::size_t c = start[r]; c < start[r + 1]; ++c)
        group.insert(group.end(), ids.begin() + std::size_t(by_component[c]) * size, ids.begin() + std::size_t(by_component[c] + 1) * size);
      std::sort(group.begin(), group.end());
      group.erase(std::unique(group.begin(), group.end()), group.end());
      result.cospherical_groups.push_back(std::move(group));
    }
  }

  // The lower corner and the largest side of the points' bounding box.
  std::pair<std::array<double, D>, double> bounding_box() const
  {
    std::array<double, D> lo, hi;
    approximate_bounding_box(D, points_.size(),
                             [this](std::size_t i, int k) { return CGAL::to_double(points_[i].cartesian(k)); },
                             lo.data(), hi.data());
    double extent = 0;
    for(int i = 0; i < D; ++i) extent = (std::max)(extent, hi[i] - lo[i]);
    return {lo, extent};
  }

  auto finite_cells_begin() const
  {
    if constexpr(D == 2) return dt_.finite_faces_begin(); else return dt_.finite_cells_begin();
  }
  auto finite_cells_end() const
  {
    if constexpr(D == 2) return dt_.finite_faces_end(); else return dt_.finite_cells_end();
  }

  const GT& gt_;
  const Triangulation& dt_;
  const std::vector<Point>& points_;
  const Exact_tests<GT, D>* ball_;
  const Exact_tests<GT, D>* lune_;
  bool groups_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_DELAUNAY_CANDIDATES_H
