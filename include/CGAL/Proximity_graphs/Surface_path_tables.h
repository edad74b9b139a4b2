// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_SURFACE_PATH_TABLES_H
#define CGAL_PROXIMITY_GRAPHS_SURFACE_PATH_TABLES_H

#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/internal/intersection/Coverage.h>
#include <CGAL/Proximity_graphs/internal/intersection/Path_search.h>
#include <CGAL/Proximity_graphs/internal/intersection/Surface_access.h>
#include <CGAL/Proximity_graphs/internal/platform/parallel.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef

Precomputed shortest paths along the graph of a `Point_set_surface_3` (manual, section "Brackets
and Paths"): for every distinct cloud point that is not isolated, the cloud points whose shortest
path from it is at most `radius` long, sorted by that length, each with its predecessor on the
path, at most `max_entries` of them. `point_cloud_intersection()` with
`paths(Intersection_paths::precomputed)` and `path_tables(tables)` reads the annulus of a sample in
them by interpolation search instead of searching the graph; where a list does not reach the
bracket radius of the query (a smaller `radius`, or a list capped by `max_entries`) it searches as on
the fly, and the statistics count both.

The tables hold about \f$ N \pi (R / r(A))^2 \f$ entries for a radius R, 16 bytes each: their memory
grows with the square of the radius, and the radius a query needs grows with the number of points
in the common box (\f$ r(A') = r(A) \sqrt{|\bar A| / a} \f$), so they suit small clouds and many queries.

\tparam Kernel the kernel of the surface
*/
template <class Kernel = CGAL::Epick>
class Surface_path_tables
{
public:
  /*!
  builds the tables of `surface` (which must outlive them) with paths up to `radius` long (in the
  surface's units), at most `max_entries` per point, over its real edges and, with
  `use_virtual_edges`, its virtual ones.
  \tparam ConcurrencyTag `CGAL::Parallel_tag` builds the lists of the points in parallel
  \throws Invalid_input if `radius` is not a finite positive number or `max_entries` is 0
  */
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  static Surface_path_tables build(const Point_set_surface_3<Kernel>& surface, double radius,
                                   std::size_t max_entries = std::numeric_limits<std::size_t>::max(),
                                   bool use_virtual_edges = true)
  {
    if(!(radius > 0) || !std::isfinite(radius)) throw Invalid_input("the radius of the path tables must be a positive number");
    if(max_entries == 0) throw Invalid_input("the path tables need at least one entry per point");
    const internal::Surface_intersection_access<Kernel> access(surface);
    const internal::Cloud_graph& graph = access.graph();
    const std::size_t n = graph.size();
    Surface_path_tables t;
    internal::Path_table_storage& s = t.storage_;
    s.virtual_edges = use_virtual_edges;
    s.radius = access.inner(radius);
    std::vector<std::vector<internal::Path_entry>> lists(n);
    s.covered.assign(n, 0.0);
    internal::for_each_chunk<ConcurrencyTag>(n, [&](std::size_t begin, std::size_t end) {
      internal::Path_search& search = internal::Path_search::of_this_thread();
      for(std::size_t v = begin; v < end; ++v) {
        if(graph.representative(v) != v || graph.isolated(v)) continue;
        const bool complete = search.run(graph, v, s.radius, use_virtual_edges, max_entries, lists[v]);
        s.covered[v] = complete ? s.radius : lists[v].back().length;
        // a capped list is complete only below its last length
        if(!complete) s.covered[v] = std::nextafter(s.covered[v], 0.0);
      }
    }, 256);
    s.start.assign(n + 1, 0);
    for(std::size_t v = 0; v < n; ++v) s.start[v + 1] = s.start[v] + lists[v].size();
    s.entries.reserve(s.start[n]);
    for(std::vector<internal::Path_entry>& list : lists) {
      s.entries.insert(s.entries.end(), list.begin(), list.end());
      std::vector<internal::Path_entry>().swap(list);
    }
    return t;
  }

  /*!
  the largest bracket radius \f$ 2 r(A') \f$ a query of `point_cloud_intersection()` on `surface` with
  `number_of_samples` samples and the coverage probability `probability` can ask: the one of a
  common box holding the whole cloud, \f$ 2 r(A) \sqrt{N / a} \f$. Tables built with it never fall
  back to a search (unless their lists are capped).
  \throws Invalid_input if `number_of_samples` is 0 or `probability` is not in (0, 1)
  */
  static double largest_bracket_radius(const Point_set_surface_3<Kernel>& surface, std::size_t number_of_samples = 200,
                                       double probability = 0.97)
  {
    if(number_of_samples == 0) throw Invalid_input("the number of samples must be at least 1");
    if(!(probability > 0 && probability < 1)) throw Invalid_input("the coverage probability must lie strictly between 0 and 1");
    const double a = internal::surfels_for_draws(double(number_of_samples), internal::coverage_constant(probability));
    return 2 * surface.surfel_radius() * std::sqrt((std::max)(1.0, double(surface.size()) / a));
  }

  /// the number of entries of all lists
  std::size_t size() const { return storage_.entries.size(); }
  /// the memory the lists take, in bytes
  std::size_t bytes() const
  {
    return storage_.entries.size() * sizeof(internal::Path_entry) + storage_.start.size() * sizeof(std::size_t) +
           storage_.covered.size() * sizeof(double);
  }
  /// whether the paths may cross virtual edges
  bool use_virtual_edges() const { return storage_.virtual_edges; }

  /// \cond SKIP_IN_MANUAL
  const internal::Path_table_storage& storage() const { return storage_; }
  /// \endcond

private:
  internal::Path_table_storage storage_;
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_SURFACE_PATH_TABLES_H
