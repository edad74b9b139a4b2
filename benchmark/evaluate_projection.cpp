// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// Accuracy and reliability of Point_set_surface_3::projection() (Point_set_surface_3.h) for query
// points off the sampled surface, against the exact surfaces the noisy clouds were drawn from. The
// surfaces use the default options (r = 3, eta = 3, Gaussian kernel, boundary detection on) but for
// the distance, geodesic and Euclidean. Everything is drawn from fixed seeds (std::mt19937_64,
// std::normal_distribution).
//
// The data sets. s = sqrt(area / n) is the sample spacing, sigma = 0.2 s the deviation of the noise.
//   set=main surface=sphere: the unit sphere, n = 20000 uniform points, noise along the radius.
//   set=main surface=torus: major radius 1, minor radius 0.4, n = 20000 area-uniform points (rejection
//     sampling on the minor angle), noise along the normal.
//   set=main surface=bunny: the Stanford bunny mesh data/scans/fetched/bunny00.off (fetched by
//     scripts/fetch_scan_data.sh): its vertices plus isotropic 3D noise, sigma = 0.2 L with L the mean
//     edge length, which replaces s; the true distance is that to the mesh (an AABB tree).
//   set=held_out surface=ellipsoid: semi-axes 1, 0.6, 0.35, n = 15000 area-uniform points (uniform
//     directions mapped onto the ellipsoid, kept with probability proportional to the area element;
//     the area for s by a midpoint quadrature), noise along the normal. The true distance solves the
//     foot-point equation sum_i (e_i y_i / (t + e_i^2))^2 = 1 (e the semi-axes, y the query folded into
//     the positive octant) by bisection on t > -0.35^2, where its left side decreases monotonically, so
//     the root is unique and bracketed; the distance is |t| |(y_i / (t + e_i^2))_i|.
//   set=held_out surface=sphere_5k: the unit sphere with n = 5000 and other seeds.
// The held-out sets confirm the results on data the surface was not tuned on.
//
// The queries. For each t in {0, 1, 2, 4}: 2000 uniform points of the true surface (drawn
// independently of the cloud) moved along the true normal by t u s, u uniform in [-1, 1] (t = 0: on
// the true surface); for the bunny, uniformly drawn mesh vertices moved along the mesh's vertex
// normals by t u L. The row t=cloud projects the first 2000 cloud points, the noisy points
// themselves: how well the surface smooths the noise.
//
// One line per data set, distance and t, `key=value` fields separated by spaces:
//
//   benchmark=evaluate_projection set=main surface=sphere distance=geodesic t=4 queries=2000 converged=...
//     converged_fraction=... outside_domain=... no_support=... outside_boundary=... no_convergence=...
//     wrong=... wrong_fraction=... rms_over_sigma=... p99_over_sigma=... max_over_sigma=...
//     mean_evaluations=... seconds=...
//
// converged and the four failures count the queries by Projection::status. wrong counts the
// converged points farther than 4 sigma from the true surface, wrong_fraction is over the converged.
// rms_over_sigma, p99_over_sigma (nearest rank) and max_over_sigma are the distances of the converged
// points to the true surface in units of sigma (nan when none converged). mean_evaluations is the mean
// of Projection::evaluations over all queries, seconds the wall time of the projections (not of the
// construction). A field inconsistent=... is added when some results have a point without the status
// converged or the other way round (the API says they go together). Without the bunny mesh, one line
// `benchmark=evaluate_projection set=main surface=bunny skipped=... hint=run_scripts/fetch_scan_data.sh`
// and the others; the exit status stays 0. The last line, `total_s=...`, is the run time of the
// whole program.
//
// Usage: evaluate_projection [--quick] [--data DIR] [--set NAME]...
//   --quick: a smoke test: only the sphere and the torus, n = 5000, 500 queries per row
//   --data: the data directory (default: the source tree's data/)
//   --set: only this data set (sphere, torus, bunny, ellipsoid, sphere_5k) or group (main, held_out);
//          repeatable

#include "clocks.h"

#include <CGAL/Proximity_graphs/Point_set_surface_3.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#ifndef PG_DATA_DIR
#define PG_DATA_DIR "data"
#endif

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Epick K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef PG::Point_set_surface_3<K> Surface;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;

namespace {

const double pi = 3.141592653589793;
const double offsets[] = {0, 1, 2, 4}; // the t of the query rows, in spacings

struct Row
{
  std::string t;
  std::vector<Point_3> queries;
};

struct Data_set
{
  std::string set, name;
  std::vector<Point_3> cloud;
  double sigma = 0;
  std::function<double(const Point_3&)> distance; // to the true surface
  std::vector<Row> rows;
};

// A point of the true surface and its unit normal.
struct Sample
{
  Point_3 point;
  Vector_3 normal;
};

Vector_3 uniform_direction(std::mt19937_64& g)
{
  std::normal_distribution<double> n(0, 1);
  for(;;) {
    const Vector_3 v(n(g), n(g), n(g));
    const double l = std::sqrt(v.squared_length());
    if(l > 1e-12) return v / l;
  }
}

// The rows t = 0, 1, 2, 4 (`count` samples of `sample` moved by t u unit along their normals) and
// t = cloud (the first `count` cloud points).
template <class Sampler>
void add_rows(Data_set& d, Sampler sample, double unit, std::size_t count, std::uint64_t seed)
{
  for(std::size_t k = 0; k < std::size(offsets); ++k) {
    std::mt19937_64 g(seed + k);
    std::uniform_real_distribution<double> u(-1, 1);
    Row row;
    char t[16];
    std::snprintf(t, sizeof t, "%g", offsets[k]);
    row.t = t;
    for(std::size_t i = 0; i < count; ++i) {
      const Sample s = sample(g);
      row.queries.push_back(s.point + (offsets[k] * u(g) * unit) * s.normal);
    }
    d.rows.push_back(std::move(row));
  }
  d.rows.push_back(
    Row{"cloud", std::vector<Point_3>(d.cloud.begin(), d.cloud.begin() + std::ptrdiff_t(std::min(count, d.cloud.size())))});
}

Data_set make_sphere(const std::string& set, const std::string& name, std::size_t n, std::size_t queries,
                     std::uint64_t seed)
{
  Data_set d{set, name, {}, 0, {}, {}};
  const double s = std::sqrt(4 * pi / double(n));
  d.sigma = 0.2 * s;
  std::mt19937_64 g(seed);
  std::normal_distribution<double> noise(0, d.sigma);
  for(std::size_t i = 0; i < n; ++i) {
    const Vector_3 v = uniform_direction(g);
    d.cloud.push_back(CGAL::ORIGIN + (1 + noise(g)) * v);
  }
  d.distance = [](const Point_3& p) { return std::abs(std::sqrt((p - CGAL::ORIGIN).squared_length()) - 1); };
  add_rows(d, [](std::mt19937_64& q) {
    const Vector_3 v = uniform_direction(q);
    return Sample{CGAL::ORIGIN + v, v};
  }, s, queries, seed + 1000);
  return d;
}

Data_set make_torus(std::size_t n, std::size_t queries)
{
  const double R = 1, r = 0.4;
  Data_set d{"main", "torus", {}, 0, {}, {}};
  const double s = std::sqrt(4 * pi * pi * R * r / double(n));
  d.sigma = 0.2 * s;
  // Area-uniform: the area element is proportional to R + r cos(v), v the minor angle.
  const auto sample = [R, r](std::mt19937_64& g) {
    std::uniform_real_distribution<double> angle(0, 2 * pi), unit(0, 1);
    double v = 0;
    do v = angle(g);
    while(unit(g) * (R + r) > R + r * std::cos(v));
    const double u = angle(g);
    const Vector_3 normal(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
    return Sample{Point_3(R * std::cos(u), R * std::sin(u), 0) + r * normal, normal};
  };
  std::mt19937_64 g(2);
  std::normal_distribution<double> noise(0, d.sigma);
  for(std::size_t i = 0; i < n; ++i) {
    const Sample p = sample(g);
    d.cloud.push_back(p.point + noise(g) * p.normal);
  }
  d.distance = [R, r](const Point_3& p) { return std::abs(std::hypot(std::hypot(p.x(), p.y()) - R, p.z()) - r); };
  add_rows(d, sample, s, queries, 2000);
  return d;
}

// The distance to the ellipsoid with semi-axes e[0] >= e[1] >= e[2] (see the header comment).
double ellipsoid_distance(const double e[3], const Point_3& x)
{
  double y[3] = {std::abs(x.x()), std::abs(x.y()), std::abs(x.z())};
  // y[2] = 0 (a set of measure zero) only loses the pole of the equation at -e[2]^2 that brackets
  // the root; a tiny positive value keeps it, with a negligible change of the distance.
  y[2] = (std::max)(y[2], 1e-12);
  const auto F = [&](double t) {
    double f = -1;
    for(int i = 0; i < 3; ++i) {
      const double q = e[i] * y[i] / (t + e[i] * e[i]);
      f += q * q;
    }
    return f;
  };
  // F(lo) >= 0: its last term is at least 1; F(hi) <= 0: every term is at most y_i^2 / |y|^2.
  double lo = -e[2] * e[2] + e[2] * y[2], hi = e[0] * std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  for(int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    if(!(mid > lo && mid < hi)) break;
    (F(mid) > 0 ? lo : hi) = mid;
  }
  const double t = 0.5 * (lo + hi);
  double sum = 0; // x_i - y_i = -t y_i / (t + e_i^2), x the foot point
  for(int i = 0; i < 3; ++i) {
    const double q = y[i] / (t + e[i] * e[i]);
    sum += q * q;
  }
  return std::abs(t) * std::sqrt(sum);
}

Data_set make_ellipsoid(std::size_t n, std::size_t queries)
{
  const double a = 1, b = 0.6, c = 0.35;
  Data_set d{"held_out", "ellipsoid", {}, 0, {}, {}};
  // The area element of the map d -> (a dx, b dy, c dz) of the unit sphere: a b c |(dx/a, dy/b, dz/c)|,
  // at most a b (at d = +-z).
  const auto element = [=](double x, double y, double z) {
    return a * b * c * std::sqrt(x * x / (a * a) + y * y / (b * b) + z * z / (c * c));
  };
  double area = 0;
  const int steps = 1000;
  for(int i = 0; i < steps; ++i) {
    const double theta = pi * (i + 0.5) / steps;
    for(int j = 0; j < 2 * steps; ++j) {
      const double phi = pi * (j + 0.5) / steps;
      area += element(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)) *
              std::sin(theta);
    }
  }
  area *= (pi / steps) * (pi / steps);
  const double s = std::sqrt(area / double(n));
  d.sigma = 0.2 * s;
  const auto sample = [=](std::mt19937_64& g) {
    std::uniform_real_distribution<double> unit(0, 1);
    Vector_3 v;
    do v = uniform_direction(g);
    while(unit(g) * a * b > element(v.x(), v.y(), v.z()));
    const Vector_3 normal(v.x() / a, v.y() / b, v.z() / c);
    return Sample{Point_3(a * v.x(), b * v.y(), c * v.z()), normal / std::sqrt(normal.squared_length())};
  };
  std::mt19937_64 g(4);
  std::normal_distribution<double> noise(0, d.sigma);
  for(std::size_t i = 0; i < n; ++i) {
    const Sample p = sample(g);
    d.cloud.push_back(p.point + noise(g) * p.normal);
  }
  d.distance = [a, b, c](const Point_3& p) {
    const double e[3] = {a, b, c};
    return ellipsoid_distance(e, p);
  };
  add_rows(d, sample, s, queries, 4000);
  return d;
}

// The bunny, or nothing (and a `skipped` line) without its mesh.
std::optional<Data_set> make_bunny(const std::string& data, std::size_t queries)
{
  const std::string path = data + "/scans/fetched/bunny00.off";
  struct Reference
  {
    Mesh mesh;
    std::unique_ptr<Tree> tree;
  };
  const auto reference = std::make_shared<Reference>();
  Mesh& mesh = reference->mesh;
  if(!std::ifstream(path) || !CGAL::IO::read_polygon_mesh(path, mesh) || mesh.number_of_faces() == 0) {
    std::printf("benchmark=evaluate_projection set=main surface=bunny skipped=missing_%s "
                "hint=run_scripts/fetch_scan_data.sh\n", path.c_str());
    std::fflush(stdout);
    return std::nullopt;
  }
  double edge_sum = 0;
  for(auto e : mesh.edges()) edge_sum += std::sqrt(CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1))));
  const double L = edge_sum / double(mesh.number_of_edges());
  reference->tree = std::make_unique<Tree>(faces(mesh).first, faces(mesh).second, mesh);
  reference->tree->accelerate_distance_queries();
  auto normals = mesh.add_property_map<Mesh::Vertex_index, Vector_3>("v:normal", CGAL::NULL_VECTOR).first;
  CGAL::Polygon_mesh_processing::compute_vertex_normals(mesh, normals);

  Data_set d{"main", "bunny", {}, 0.2 * L, {}, {}};
  std::vector<Sample> vertices; // those with a normal: the query candidates
  std::mt19937_64 g(3);
  std::normal_distribution<double> noise(0, d.sigma);
  for(auto v : mesh.vertices()) {
    const Point_3& p = mesh.point(v);
    const double dx = noise(g), dy = noise(g), dz = noise(g);
    d.cloud.emplace_back(p.x() + dx, p.y() + dy, p.z() + dz);
    const Vector_3 n = normals[v];
    const double l = std::sqrt(n.squared_length());
    if(l > 0 && std::isfinite(l)) vertices.push_back(Sample{p, n / l});
  }
  d.distance = [reference](const Point_3& p) { return std::sqrt(reference->tree->squared_distance(p)); };
  add_rows(d, [&vertices](std::mt19937_64& q) {
    return vertices[std::uniform_int_distribution<std::size_t>(0, vertices.size() - 1)(q)];
  }, L, queries, 3000);
  return d;
}

std::size_t status_index(PG::Projection_status s)
{
  switch(s) {
  case PG::Projection_status::converged: return 0;
  case PG::Projection_status::outside_domain: return 1;
  case PG::Projection_status::no_support: return 2;
  case PG::Projection_status::outside_boundary: return 3;
  case PG::Projection_status::no_convergence: return 4;
  }
  return 5;
}

// The value below which a fraction q of the sorted values lie (nearest rank).
double quantile(const std::vector<double>& sorted, double q)
{
  const std::size_t i = std::size_t(std::ceil(q * double(sorted.size())));
  return sorted[std::min(sorted.size() - 1, i == 0 ? 0 : i - 1)];
}

void evaluate(const Data_set& d)
{
  const std::pair<const char*, PG::Surface_distance> distances[] = {{"geodesic", PG::Surface_distance::geodesic},
                                                                    {"euclidean", PG::Surface_distance::euclidean}};
  for(const auto& [dname, distance] : distances) {
    PG::Point_set_surface_options o;
    o.distance = distance;
    const Surface surface(d.cloud, o);
    for(const Row& row : d.rows) {
      std::vector<Surface::Projection> results;
      results.reserve(row.queries.size());
      const double t0 = now();
      for(const Point_3& q : row.queries) results.push_back(surface.projection(q));
      const double seconds = now() - t0;
      std::size_t count[6] = {0, 0, 0, 0, 0, 0}, inconsistent = 0, wrong = 0;
      double evaluations = 0, squares = 0;
      std::vector<double> errors;
      for(const Surface::Projection& p : results) {
        ++count[status_index(p.status)];
        evaluations += double(p.evaluations);
        if(bool(p.point) != (p.status == PG::Projection_status::converged)) ++inconsistent;
        if(!p.point || p.status != PG::Projection_status::converged) continue;
        const double e = d.distance(*p.point) / d.sigma;
        errors.push_back(e);
        squares += e * e;
        if(e > 4) ++wrong;
      }
      inconsistent += count[5];
      std::sort(errors.begin(), errors.end());
      const std::size_t n = row.queries.size(), converged = count[0];
      const double nan = std::numeric_limits<double>::quiet_NaN();
      const bool any = !errors.empty();
      std::printf("benchmark=evaluate_projection set=%s surface=%s distance=%s t=%s queries=%zu converged=%zu "
                  "converged_fraction=%.4f outside_domain=%zu no_support=%zu outside_boundary=%zu no_convergence=%zu "
                  "wrong=%zu wrong_fraction=%.4f rms_over_sigma=%.3f p99_over_sigma=%.3f max_over_sigma=%.3f "
                  "mean_evaluations=%.2f seconds=%.3f",
                  d.set.c_str(), d.name.c_str(), dname, row.t.c_str(), n, converged,
                  n ? double(converged) / double(n) : nan, count[1], count[2], count[3], count[4], wrong,
                  converged ? double(wrong) / double(converged) : nan,
                  any ? std::sqrt(squares / double(errors.size())) : nan, any ? quantile(errors, 0.99) : nan,
                  any ? errors.back() : nan, n ? evaluations / double(n) : nan, seconds);
      if(inconsistent > 0) std::printf(" inconsistent=%zu", inconsistent);
      std::printf("\n");
      std::fflush(stdout);
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  std::string data = PG_DATA_DIR;
  bool quick = false;
  std::vector<std::string> only;
  const char* names[] = {"sphere", "torus", "bunny", "ellipsoid", "sphere_5k", "main", "held_out"};
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--quick")) quick = true;
    else if(!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
    else if(!std::strcmp(argv[i], "--set") && i + 1 < argc &&
            std::any_of(std::begin(names), std::end(names), [&](const char* s) { return !std::strcmp(s, argv[i + 1]); }))
      only.push_back(argv[++i]);
    else {
      std::fprintf(stderr, "usage: %s [--quick] [--data DIR] [--set sphere|torus|bunny|ellipsoid|sphere_5k|main|held_out]...\n",
                   argv[0]);
      return 2;
    }
  }
  const auto selected = [&](const char* set, const char* name) {
    if(quick && std::strcmp(name, "sphere") && std::strcmp(name, "torus")) return false;
    return only.empty() || std::find(only.begin(), only.end(), set) != only.end() ||
           std::find(only.begin(), only.end(), name) != only.end();
  };
  const std::size_t n = quick ? 5000 : 20000, queries = quick ? 500 : 2000;
  const double t = now();
  if(selected("main", "sphere")) evaluate(make_sphere("main", "sphere", n, queries, 1));
  if(selected("main", "torus")) evaluate(make_torus(n, queries));
  if(selected("main", "bunny"))
    if(const std::optional<Data_set> bunny = make_bunny(data, queries)) evaluate(*bunny);
  if(selected("held_out", "ellipsoid")) evaluate(make_ellipsoid(15000, queries));
  if(selected("held_out", "sphere_5k")) evaluate(make_sphere("held_out", "sphere_5k", 5000, queries, 5));
  std::printf("total_s=%.1f\n", now() - t);
  return 0;
}
