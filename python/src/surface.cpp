// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The point-cloud surface (Point_set_surface_3 with Epick). Its queries are const and thread-safe,
// so a batch of them is split among the cores, each query writing its own slots: the result does
// not depend on the number of threads.

#include "core.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/internal/platform/parallel.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <cmath>
#include <limits>
#include <utility>

namespace pg_python {
namespace {

typedef CGAL::Epick K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef PG::Point_set_surface_3<K> Point_set_surface;

const double nan = std::numeric_limits<double>::quiet_NaN();

template <class F>
void for_each_query(std::size_t m, bool parallel, const F& f)
{
  const auto chunk = [&](std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i) f(i);
  };
  if(parallel) PG::internal::for_each_chunk<CGAL::Parallel_if_available_tag>(m, chunk, 64);
  else PG::internal::for_each_chunk<CGAL::Sequential_tag>(m, chunk);
}

template <class Enum>
Enum choose(const std::string& value, const char* what, std::initializer_list<std::pair<const char*, Enum>> choices)
{
  std::string names;
  for(const auto& c : choices) {
    if(value == c.first) return c.second;
    names += std::string(names.empty() ? "" : ", ") + "'" + c.first + "'";
  }
  throw PG::Invalid_input(std::string(what) + " must be one of " + names + ", got '" + value + "'");
}

PG::Point_set_surface_options options_of(const Surface_settings& s)
{
  PG::Point_set_surface_options o;
  o.kernel = choose<PG::Surface_kernel>(s.kernel, "kernel",
                                        {{"gaussian", PG::Surface_kernel::gaussian},
                                         {"cubic", PG::Surface_kernel::cubic},
                                         {"tricube", PG::Surface_kernel::tricube},
                                         {"wendland", PG::Surface_kernel::wendland}});
  o.theta_epsilon = s.theta_epsilon;
  o.distance = choose<PG::Surface_distance>(s.distance, "distance",
                                            {{"euclidean", PG::Surface_distance::euclidean},
                                             {"geodesic", PG::Surface_distance::geodesic}});
  o.r = s.r;
  o.graph = choose<PG::Surface_graph>(s.graph, "graph",
                                      {{"rsig", PG::Surface_graph::r_sphere_of_influence},
                                       {"esig", PG::Surface_graph::ellipsoidal_sphere_of_influence}});
  o.eta = s.eta;
  o.bandwidth = s.bandwidth;
  o.detect_boundary = s.detect_boundary;
  o.orient_normals = s.orient_normals;
  return o;
}

} // namespace

struct Surface::Impl
{
  std::unique_ptr<Point_set_surface> surface;
};

Surface::Surface(const Points& p, const double* normals, const Surface_settings& settings) : impl_(new Impl)
{
  const PG::Point_set_surface_options options = options_of(settings);
  std::vector<std::pair<Point_3, Vector_3>> cloud;
  cloud.reserve(p.n);
  for(std::size_t i = 0; i < p.n; ++i) {
    const double* c = p.values + 3 * i;
    const double* v = normals != nullptr ? normals + 3 * i : c;
    cloud.emplace_back(Point_3(c[0], c[1], c[2]), Vector_3(v[0], v[1], v[2]));
  }
  const CGAL::First_of_pair_property_map<std::pair<Point_3, Vector_3>> point_map;
  const CGAL::Second_of_pair_property_map<std::pair<Point_3, Vector_3>> normal_map;
  if(normals != nullptr)
    impl_->surface = std::make_unique<Point_set_surface>(cloud, options,
                                                         CGAL::parameters::point_map(point_map).normal_map(normal_map));
  else
    impl_->surface = std::make_unique<Point_set_surface>(cloud, options, CGAL::parameters::point_map(point_map));
}

Surface::~Surface() = default;

std::size_t Surface::size() const { return impl_->surface->size(); }
bool Surface::has_oriented_normals() const { return impl_->surface->has_oriented_normals(); }
double Surface::sampled_area() const { return impl_->surface->sampled_area(); }

std::array<double, 6> Surface::bbox() const
{
  const CGAL::Bbox_3 b = impl_->surface->bbox();
  return {b.xmin(), b.ymin(), b.zmin(), b.xmax(), b.ymax(), b.zmax()};
}

std::vector<double> Surface::sampling_radius() const
{
  std::vector<double> r(size());
  for(std::size_t i = 0; i < r.size(); ++i) r[i] = impl_->surface->sampling_radius(i);
  return r;
}

std::vector<double> Surface::spacing() const
{
  std::vector<double> s(size());
  for(std::size_t i = 0; i < s.size(); ++i) s[i] = impl_->surface->spacing(i);
  return s;
}

std::vector<unsigned char> Surface::isolated() const
{
  std::vector<unsigned char> s(size());
  for(std::size_t i = 0; i < s.size(); ++i) s[i] = impl_->surface->is_isolated(i);
  return s;
}

Evaluations Surface::evaluate(const double* x, std::size_t m, bool parallel) const
{
  Evaluations e;
  e.value.resize(m);
  e.raw_value.resize(m);
  e.average.resize(3 * m);
  e.normal.resize(3 * m);
  e.bandwidth.resize(m);
  e.sampling_radius.resize(m);
  e.nearest_distance.resize(m);
  e.support.resize(m);
  e.fit.resize(m);
  e.inside.resize(m);
  for_each_query(m, parallel, [&](std::size_t i) {
    const double* c = x + 3 * i;
    const Point_set_surface::Evaluation v = impl_->surface->evaluate(Point_3(c[0], c[1], c[2]));
    e.value[i] = v.value;
    e.raw_value[i] = v.raw_value;
    for(int k = 0; k < 3; ++k) {
      e.average[3 * i + k] = v.average[k];
      e.normal[3 * i + k] = v.normal[k];
    }
    e.bandwidth[i] = v.bandwidth;
    e.sampling_radius[i] = v.sampling_radius;
    e.nearest_distance[i] = v.nearest_distance;
    e.support[i] = std::int64_t(v.support);
    e.fit[i] = PG::surface_fit_name(v.fit);
    e.inside[i] = v.inside;
  });
  return e;
}

Projections Surface::project(const double* x, std::size_t m, std::size_t max_iterations, double tolerance,
                             bool parallel) const
{
  Projections r;
  r.points.assign(3 * m, nan);
  r.status.resize(m);
  r.evaluations.resize(m);
  for_each_query(m, parallel, [&](std::size_t i) {
    const double* c = x + 3 * i;
    const Point_set_surface::Projection p =
      impl_->surface->projection(Point_3(c[0], c[1], c[2]), max_iterations, tolerance);
    if(p.point)
      for(int k = 0; k < 3; ++k) r.points[3 * i + k] = (*p.point)[k];
    r.status[i] = PG::projection_status_name(p.status);
    r.evaluations[i] = std::int64_t(p.evaluations);
  });
  return r;
}

std::vector<double> Surface::intersect(const double* sources, const double* directions, std::size_t m,
                                       double tolerance, bool parallel) const
{
  // Every direction is checked first, so that a bad one is named by its row.
  for(std::size_t i = 0; i < m; ++i) {
    const double* v = directions + 3 * i;
    if(!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])))
      throw PG::Invalid_input("the ray's direction is not finite", i);
    if(v[0] == 0 && v[1] == 0 && v[2] == 0) throw PG::Invalid_input("the ray's direction is zero", i);
  }
  std::vector<double> hits(3 * m, nan);
  for_each_query(m, parallel, [&](std::size_t i) {
    const double* s = sources + 3 * i;
    const double* v = directions + 3 * i;
    const std::optional<Point_3> p =
      impl_->surface->intersect(Point_3(s[0], s[1], s[2]), Vector_3(v[0], v[1], v[2]), tolerance);
    if(p)
      for(int k = 0; k < 3; ++k) hits[3 * i + k] = (*p)[k];
  });
  return hits;
}

} // namespace pg_python
