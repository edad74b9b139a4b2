// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_POINT_CLOUD_INTERSECTION_H
#define CGAL_PROXIMITY_GRAPHS_POINT_CLOUD_INTERSECTION_H

#include <CGAL/Proximity_graphs/Intersection_point.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/Surface_path_tables.h>
#include <CGAL/Proximity_graphs/internal/intersection/Cloud_intersector.h>
#include <CGAL/Proximity_graphs/parameters.h>

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/tags.h>

#include <cstddef>
#include <cstdint>

namespace CGAL {
namespace Proximity_graphs {

namespace internal {

template <class Kernel, class NP>
Intersection_settings<Kernel> intersection_settings(const NP& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  Intersection_settings<Kernel> s;
  s.samples = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_samples), s.samples);
  s.probability = choose_parameter(get_parameter(np, internal_np::coverage_probability), s.probability);
  s.precision = choose_parameter(get_parameter(np, internal_np::precision), s.precision);
  s.refinement = choose_parameter(get_parameter(np, internal_np::refinement), s.refinement);
  s.virtual_edges = choose_parameter(get_parameter(np, internal_np::use_virtual_edges), s.virtual_edges);
  s.paths = choose_parameter(get_parameter(np, internal_np::paths), s.paths);
  s.all_brackets = choose_parameter(get_parameter(np, internal_np::all_brackets), s.all_brackets);
  s.symmetric = choose_parameter(get_parameter(np, internal_np::symmetric), s.symmetric);
  s.weighted = choose_parameter(get_parameter(np, internal_np::weighted_sampling), s.weighted);
  s.seed = std::uint64_t(choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u));
  s.max_evaluations = choose_parameter(get_parameter(np, internal_np::max_evaluations_per_point), s.max_evaluations);
  s.max_points = choose_parameter(get_parameter(np, internal_np::max_points), s.max_points);
  s.exhaustive = choose_parameter(get_parameter(np, internal_np::exhaustive), s.exhaustive);
  s.transformation = choose_parameter(get_parameter(np, CGAL::internal_np::transformation), s.transformation);
  if constexpr(!is_default_parameter<NP, internal_np::path_tables_t>::value)
    s.tables = &get_parameter(np, internal_np::path_tables)->storage();
  return s;
}

template <class Kernel, class NP>
void report_intersection(const Intersection_result<Kernel>& r, const NP& np)
{
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  if constexpr(!is_default_parameter<NP, internal_np::statistics_t>::value)
    *get_parameter(np, internal_np::statistics) = r.statistics;
  if constexpr(!is_default_parameter<NP, internal_np::status_t>::value)
    *get_parameter(np, internal_np::status) = r.status;
  if constexpr(!is_default_parameter<NP, internal_np::brackets_output_t>::value) {
    auto out = get_parameter(np, internal_np::brackets_output);
    for(const Intersection_bracket& b : r.brackets) *out++ = b;
  }
  if constexpr(!is_default_parameter<NP, internal_np::polylines_output_t>::value) {
    auto out = get_parameter(np, internal_np::polylines_output);
    for(const auto& line : r.polylines) *out++ = line;
  }
}

} // namespace internal

/*!
\ingroup PkgProximityGraphsRef

Finds where the surfaces of two point clouds intersect (manual, section "Intersection of Two
Clouds"): points of the first cloud near the curves where \f$ f_A = f_B = 0 \f$, found by bracketing
the second surface between random samples of the first and partners along its graph, narrowed by
interpolation search along the shortest path between them, and, with a precision, refined into
points where both functions are within it of zero.

Writes one `Intersection_point<Kernel>` per approximate intersection point (a cloud point, repeated
ones once, in the order of the samples that found them), each followed by its precise point when
`precision` is set and one was found, at most `max_points` in all. The result depends on the random
seed, not on the number of threads.

\tparam ConcurrencyTag `CGAL::Parallel_tag` treats the samples and the refinements in parallel
\param a the first surface; the samples and the approximate points are its cloud points
\param b the second surface
\param out receives the `Intersection_point<Kernel>` records
\param np optional named parameters among:
\cgalNamedParamsBegin
  \cgalParamNBegin{number_of_samples}
    \cgalParamDescription{the number n of samples drawn from the first cloud inside the common box
    (every point of it if it holds no more)}
    \cgalParamType{`std::size_t`} \cgalParamDefault{200}
  \cgalParamNEnd
  \cgalParamNBegin{coverage_probability}
    \cgalParamDescription{the probability p that the samples occupy every surfel; the number of surfels
    a solves \f$ a \ln a + c\,a = n \f$, \f$ c = -\ln(-\ln p) \f$}
    \cgalParamType{`double` in (0, 1)} \cgalParamDefault{0.97}
  \cgalParamNEnd
  \cgalParamNBegin{precision}
    \cgalParamDescription{the precision \f$ \varepsilon_2 \f$ of the precise points, 0 for none}
    \cgalParamType{`double`} \cgalParamDefault{0}
  \cgalParamNEnd
  \cgalParamNBegin{refinement}
    \cgalParamDescription{how the precise points are found} \cgalParamType{`Intersection_refinement`}
    \cgalParamDefault{`Intersection_refinement::sphere_sampling`}
  \cgalParamNEnd
  \cgalParamNBegin{use_virtual_edges}
    \cgalParamDescription{whether the paths may cross the virtual edges of the first surface's graph
    (`Point_set_surface_options::prune_factor`)} \cgalParamType{`bool`} \cgalParamDefault{`true`}
  \cgalParamNEnd
  \cgalParamNBegin{paths}
    \cgalParamDescription{where the shortest paths come from} \cgalParamType{`Intersection_paths`}
    \cgalParamDefault{`Intersection_paths::on_the_fly`}
  \cgalParamNEnd
  \cgalParamNBegin{path_tables}
    \cgalParamDescription{the `Surface_path_tables` of `a` read with `Intersection_paths::precomputed`}
    \cgalParamType{`Surface_path_tables<Kernel>`} \cgalParamDefault{none: every path is searched}
  \cgalParamNEnd
  \cgalParamNBegin{all_brackets}
    \cgalParamDescription{whether every partner of opposite sign of a sample makes a bracket, not the first confirmed one}
    \cgalParamType{`bool`} \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{symmetric}
    \cgalParamDescription{whether the second cloud is sampled as well and bracketed against the first surface}
    \cgalParamType{`bool`} \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{weighted_sampling}
    \cgalParamDescription{whether the samples are drawn in proportion to the area each point stands for}
    \cgalParamType{`bool`} \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{random_seed}
    \cgalParamDescription{the seed of the random streams} \cgalParamType{`unsigned int`} \cgalParamDefault{0}
  \cgalParamNEnd
  \cgalParamNBegin{transformation}
    \cgalParamDescription{a rigid motion that places the second cloud in the frame of the first; \f$ f_B \f$
    is evaluated at \f$ T^{-1} x \f$, nothing is rebuilt}
    \cgalParamType{`CGAL::Aff_transformation_3<Kernel>`} \cgalParamDefault{the identity}
  \cgalParamNEnd
  \cgalParamNBegin{max_evaluations_per_point}
    \cgalParamDescription{the most points the refinement of one approximate point may evaluate}
    \cgalParamType{`std::size_t`} \cgalParamDefault{\f$ 10^5 \f$}
  \cgalParamNEnd
  \cgalParamNBegin{exhaustive}
    \cgalParamDescription{whether every graph edge of the first cloud in the common box is tested instead of
    the samples (the reference; `number_of_samples`, `coverage_probability`, `paths` and `all_brackets` then play no part)}
    \cgalParamType{`bool`} \cgalParamDefault{`false`}
  \cgalParamNEnd
  \cgalParamNBegin{max_points}
    \cgalParamDescription{the most points written} \cgalParamType{`std::size_t`} \cgalParamDefault{\f$ 10^5 \f$}
  \cgalParamNEnd
  \cgalParamNBegin{brackets_output}
    \cgalParamDescription{receives each confirmed bracket} \cgalParamType{an output iterator of `Intersection_bracket`}
    \cgalParamDefault{none}
  \cgalParamNEnd
  \cgalParamNBegin{polylines_output}
    \cgalParamDescription{receives the points written (the precise ones if there are any) chained into
    polylines: consecutive points at most \f$ 3 r(A') \f$ apart, one and a half times the spacing of the
    brackets}
    \cgalParamType{an output iterator of `std::vector<Kernel::Point_3>`} \cgalParamDefault{none}
  \cgalParamNEnd
  \cgalParamNBegin{statistics}
    \cgalParamDescription{receives what the query did} \cgalParamType{`Intersection_statistics`} \cgalParamDefault{none}
  \cgalParamNEnd
  \cgalParamNBegin{status}
    \cgalParamDescription{receives the outcome} \cgalParamType{`Point_cloud_intersection_status`} \cgalParamDefault{none}
  \cgalParamNEnd
\cgalNamedParamsEnd
\returns `out` past the points written

\throws Invalid_input if a surface has no oriented normals, `number_of_samples` is 0, the probability
        is not in (0, 1), the precision is negative or not finite, the transformation is not a rigid
        motion, the path tables belong to another surface or another choice of virtual edges, or a
        refinement would need more than `max_evaluations_per_point` points (then nothing is written)
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class Kernel, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator point_cloud_intersection(const Point_set_surface_3<Kernel>& a, const Point_set_surface_3<Kernel>& b,
                                        OutputIterator out, const NamedParameters& np = CGAL::parameters::default_values())
{
  const internal::Intersection_settings<Kernel> settings = internal::intersection_settings<Kernel>(np);
  const internal::Intersection_result<Kernel> r = internal::intersect_point_clouds<ConcurrencyTag>(a, b, settings);
  internal::report_intersection(r, np);
  for(const Intersection_point<Kernel>& p : r.points) *out++ = p;
  return out;
}

/*!
\ingroup PkgProximityGraphsRef
whether the surfaces of the two clouds intersect: `point_cloud_intersection()` without refinement,
stopped at the first confirmed bracket (the samples in their order). Takes the same named
parameters; `statistics` and `status` report the query as far as it went.
\throws Invalid_input as `point_cloud_intersection()`
*/
template <class Kernel, class NamedParameters = CGAL::parameters::Default_named_parameters>
bool do_point_clouds_intersect(const Point_set_surface_3<Kernel>& a, const Point_set_surface_3<Kernel>& b,
                               const NamedParameters& np = CGAL::parameters::default_values())
{
  internal::Intersection_settings<Kernel> settings = internal::intersection_settings<Kernel>(np);
  settings.first_only = true;
  settings.precision = 0;
  const internal::Intersection_result<Kernel> r = internal::intersect_point_clouds<CGAL::Sequential_tag>(a, b, settings);
  internal::report_intersection(r, np);
  return !r.points.empty();
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_POINT_CLOUD_INTERSECTION_H
