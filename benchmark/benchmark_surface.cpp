// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// Cost of the point-cloud surface (Point_set_surface_3.h) as the cloud grows: the construction
// (r-sphere-of-influence graph, kd-tree, oriented normals), the evaluation of f(x) and the
// projection onto the zero set, with Euclidean and geodesic weights. One line per measurement,
// `key=value` fields separated by spaces:
//
//   benchmark=surface_rsig n=100000 r=3 edges=... rsig_s=... rsig_cpu_s=...
//   benchmark=surface_eval n=100000 distance=geodesic kernel=gaussian eta=... build_s=... build_cpu_s=...
//     build_cpu_over_rsig=...
//     queries=... passes=... evals_per_s=... ns_per_eval=... cpu_ns_per_eval=... mean_support=...
//     ratio_to_first=... cpu_ratio_to_first=... log3_ratio=... checksum=...
//   benchmark=surface_project n=100000 distance=geodesic ... projections=... projections_per_s=...
//     us_per_projection=... project_cpu_s=... failed=... rms_error_over_spacing=... max_error_over_spacing=... far=...
//   benchmark=surface_ratio n=100000 rounds=8 geodesic_over_euclidean_cpu_per_eval=... checksum=...
//
// surface_rsig times the r-sphere-of-influence graph alone on the same cloud (the part of the build
// that is the graph); build_cpu_over_rsig is the surface's build over it. surface_ratio times the two
// weightings in alternating passes (8 rounds of min_seconds / 8 each), a paired ratio that the load
// of the machine changes less than the quotient of two surface_eval lines.
//
// The cloud is a uniform sample of a torus (major radius 1, minor radius 0.4) with Gaussian noise
// of deviation 1% of the sample spacing s = sqrt(area / n) along the normal; the queries are
// uniform points of the torus moved along its normal by up to 3 s either way (a few sampling radii).
// Everything is drawn from fixed seeds, and the queries do not depend on n except through s.
// ratio_to_first is ns_per_eval over that of the smallest n of the same distance (cpu_ratio_to_first
// the same in CPU time, less sensitive to other load on the machine), log3_ratio the
// ratio (log n / log n_first)^3 the O(log^3 n) bound allows (manual, section "Accuracy and
// Speed"). rms_error_over_spacing and max_error_over_spacing are the RMS and largest distance of the
// projected points to the exact torus, in units of s (over the projections that succeeded), far the
// number of them further than s / 2.
// checksum, the sum of the values of f, only keeps the evaluations from being optimised away.
//
// Usage: benchmark_surface [--max-n N] [--queries Q] [--projections P] [--distance euclidean|geodesic]...
//                          [--kernel gaussian|cubic|tricube|wendland] [--eta E] [--min-seconds S]
//   --max-n: the largest cloud (default 1000000; the sizes are 1e4, 3e4, 1e5, 3e5, 1e6)
//   --queries: distinct query points per cloud (default 10000)
//   --min-seconds: the queries are evaluated in whole passes until this much time has gone by
//                  (default 0.5), after a warm-up pass over at most 1000 of them
//   --projections: projections per cloud (default 2000)
//   --distance: the weights to measure (default: both)
//   --kernel: the weight function (default: gaussian)
//   --eta: the bandwidth scale (default: 4, where both distances reach a support of 15-20 points;
//          the library's default of 1 leaves one or two points in the support of this cloud)

#include "clocks.h"

#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/sphere_of_influence_graph.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Epick::Point_3 Point_3;

namespace {

const double major_radius = 1, minor_radius = 0.4;
const double pi = 3.14159265358979323846;

// The point of the torus at the angles (u, v), moved by `offset` along its outward normal.
Point_3 torus_point(double u, double v, double offset)
{
  const double rho = major_radius + (minor_radius + offset) * std::cos(v);
  return Point_3(rho * std::cos(u), rho * std::sin(u), (minor_radius + offset) * std::sin(v));
}

// Distance of a point to the exact torus.
double torus_distance(const Point_3& p)
{
  const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y()) - major_radius;
  return std::abs(std::sqrt(rho * rho + p.z() * p.z()) - minor_radius);
}

// Uniform angles on the torus: v is accepted with probability proportional to the local area
// element (major + minor cos v).
template <class Generator>
std::pair<double, double> uniform_angles(Generator& g)
{
  std::uniform_real_distribution<double> angle(0, 2 * pi), u01(0, 1);
  for(;;) {
    const double u = angle(g), v = angle(g);
    if(u01(g) * (major_radius + minor_radius) <= major_radius + minor_radius * std::cos(v)) return {u, v};
  }
}

double spacing(std::size_t n) { return std::sqrt(4 * pi * pi * major_radius * minor_radius / double(n)); }

std::vector<Point_3> noisy_torus(std::size_t n)
{
  std::mt19937_64 g(20261214 + n);
  std::normal_distribution<double> noise(0, 0.01 * spacing(n));
  std::vector<Point_3> cloud;
  cloud.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    const auto [u, v] = uniform_angles(g);
    cloud.push_back(torus_point(u, v, noise(g)));
  }
  return cloud;
}

std::vector<Point_3> queries_near(std::size_t n, std::size_t count)
{
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> offset(-3, 3);
  std::vector<Point_3> q;
  q.reserve(count);
  for(std::size_t i = 0; i < count; ++i) {
    const auto [u, v] = uniform_angles(g);
    q.push_back(torus_point(u, v, offset(g) * spacing(n)));
  }
  return q;
}

bool parse_kernel(const std::string& name, PG::Surface_kernel& k)
{
  if(name == "gaussian") k = PG::Surface_kernel::gaussian;
  else if(name == "cubic") k = PG::Surface_kernel::cubic;
  else if(name == "tricube") k = PG::Surface_kernel::tricube;
  else if(name == "wendland") k = PG::Surface_kernel::wendland;
  else return false;
  return true;
}

} // namespace

int main(int argc, char** argv)
{
  std::size_t max_n = 1000000, queries = 10000, projections = 2000;
  double min_seconds = 0.5;
  std::vector<std::string> distances;
  std::string kernel_name = "gaussian";
  PG::Point_set_surface_options options;
  options.eta = 4;
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--max-n") && i + 1 < argc) max_n = std::strtoull(argv[++i], nullptr, 10);
    else if(!std::strcmp(argv[i], "--queries") && i + 1 < argc) queries = std::strtoull(argv[++i], nullptr, 10);
    else if(!std::strcmp(argv[i], "--projections") && i + 1 < argc) projections = std::strtoull(argv[++i], nullptr, 10);
    else if(!std::strcmp(argv[i], "--distance") && i + 1 < argc) distances.push_back(argv[++i]);
    else if(!std::strcmp(argv[i], "--kernel") && i + 1 < argc) kernel_name = argv[++i];
    else if(!std::strcmp(argv[i], "--min-seconds") && i + 1 < argc) min_seconds = std::strtod(argv[++i], nullptr);
    else if(!std::strcmp(argv[i], "--eta") && i + 1 < argc) options.eta = std::strtod(argv[++i], nullptr);
    else {
      std::fprintf(stderr, "usage: %s [--max-n N] [--queries Q] [--projections P] [--distance euclidean|geodesic]... "
                           "[--kernel gaussian|cubic|tricube|wendland] [--eta E] [--min-seconds S]\n", argv[0]);
      return 2;
    }
  }
  if(!parse_kernel(kernel_name, options.kernel)) { std::fprintf(stderr, "unknown kernel %s\n", kernel_name.c_str()); return 2; }
  for(const std::string& d : distances)
    if(d != "euclidean" && d != "geodesic") { std::fprintf(stderr, "unknown distance %s\n", d.c_str()); return 2; }
  if(distances.empty()) distances = {"euclidean", "geodesic"};
  if(queries == 0) queries = 1;

  const std::size_t sizes[] = {10000, 30000, 100000, 300000, 1000000};
  std::vector<double> first_ns(distances.size(), 0), first_cpu_ns(distances.size(), 0);
  std::size_t first_n = 0;
  for(std::size_t n : sizes) {
    if(n > max_n) break;
    if(first_n == 0) first_n = n;
    const std::vector<Point_3> cloud = noisy_torus(n);
    const std::vector<Point_3> q = queries_near(n, queries);
    const double s = spacing(n);
    // The r-SIG alone (r of the surface), in the same run: the yardstick of the build.
    const double r0 = now(), rc0 = cpu_now();
    const std::size_t rsig_edges = PG::make_r_sphere_of_influence_graph(cloud, options.r).edges.size();
    const double rsig = now() - r0, rsig_cpu = cpu_now() - rc0;
    std::printf("benchmark=surface_rsig n=%zu r=%zu edges=%zu rsig_s=%.3f rsig_cpu_s=%.3f\n", n, options.r, rsig_edges, rsig,
                rsig_cpu);
    std::vector<std::unique_ptr<PG::Point_set_surface_3<>>> built; // kept for the paired ratio below
    for(std::size_t k = 0; k < distances.size(); ++k) {
      PG::Point_set_surface_options o = options;
      o.distance = distances[k] == "euclidean" ? PG::Surface_distance::euclidean : PG::Surface_distance::geodesic;
      const double w0 = now(), c0 = cpu_now();
      built.push_back(std::make_unique<PG::Point_set_surface_3<>>(cloud, o));
      const PG::Point_set_surface_3<>& surface = *built.back();
      const double build = now() - w0, build_cpu = cpu_now() - c0;

      // A warm-up pass, then whole passes over the queries until `min_seconds` have gone by, so
      // that small clouds are timed over enough work; the sum of the values keeps the
      // evaluations from being optimised away.
      double checksum = 0;
      for(std::size_t i = 0; i < std::min<std::size_t>(q.size(), 1000); ++i) checksum += surface(q[i]);
      std::size_t support = 0, evaluations = 0, passes = 0;
      const double w1 = now(), c1 = cpu_now();
      do {
        for(const Point_3& x : q) {
          const auto e = surface.evaluate(x);
          support += e.support;
          checksum += e.value;
        }
        evaluations += q.size();
        ++passes;
      } while(now() - w1 < min_seconds);
      const double eval = now() - w1, eval_cpu = cpu_now() - c1;
      const double ns = 1e9 * eval / double(evaluations), cpu_ns = 1e9 * eval_cpu / double(evaluations);
      if(first_ns[k] == 0) {
        first_ns[k] = ns;
        first_cpu_ns[k] = cpu_ns;
      }
      const double log_ratio = std::log(double(n)) / std::log(double(first_n));
      std::printf("benchmark=surface_eval n=%zu distance=%s kernel=%s eta=%g build_s=%.3f build_cpu_s=%.3f "
                  "build_cpu_over_rsig=%.2f queries=%zu "
                  "passes=%zu evals_per_s=%.0f ns_per_eval=%.0f cpu_ns_per_eval=%.0f mean_support=%.1f "
                  "ratio_to_first=%.3f cpu_ratio_to_first=%.3f log3_ratio=%.3f checksum=%.6g\n",
                  n, distances[k].c_str(), kernel_name.c_str(), o.eta, build, build_cpu, build_cpu / rsig_cpu, q.size(), passes,
                  double(evaluations) / eval, ns, cpu_ns, double(support) / double(evaluations), ns / first_ns[k],
                  cpu_ns / first_cpu_ns[k], log_ratio * log_ratio * log_ratio, checksum);
      std::fflush(stdout);

      const std::size_t p = std::min(projections, q.size());
      if(p == 0) continue;
      std::size_t failed = 0, far = 0;
      double squares = 0, worst = 0;
      const double w2 = now(), c2 = cpu_now();
      for(std::size_t i = 0; i < p; ++i) {
        const std::optional<Point_3> y = surface.project(q[i]);
        if(!y) { ++failed; continue; }
        const double d = torus_distance(*y) / s;
        squares += d * d;
        worst = std::max(worst, d);
        far += d > 0.5 ? 1 : 0;
      }
      const double proj = now() - w2, proj_cpu = cpu_now() - c2;
      std::printf("benchmark=surface_project n=%zu distance=%s kernel=%s eta=%g projections=%zu projections_per_s=%.0f "
                  "us_per_projection=%.2f project_cpu_s=%.3f failed=%zu rms_error_over_spacing=%.4f "
                  "max_error_over_spacing=%.4f far=%zu\n",
                  n, distances[k].c_str(), kernel_name.c_str(), o.eta, p, double(p) / proj, 1e6 * proj / double(p),
                  proj_cpu, failed, failed < p ? std::sqrt(squares / double(p - failed)) : 0.0, worst, far);
      std::fflush(stdout);
    }
    if(built.size() == 2) {
      // The two weightings timed in alternating passes over the same queries, so that both see the
      // same state of the machine: the ratio of their CPU times is paired.
      double cpu[2] = {0, 0}, checksum = 0;
      const int rounds = 8;
      for(int round = 0; round < rounds; ++round)
        for(std::size_t k = 0; k < 2; ++k) {
          const double c = cpu_now(), w = now();
          std::size_t passes = 0;
          do {
            for(const Point_3& x : q) checksum += (*built[k])(x);
            ++passes;
          } while(now() - w < min_seconds / rounds);
          cpu[k] += (cpu_now() - c) / double(passes);
        }
      std::printf("benchmark=surface_ratio n=%zu rounds=%d %s_over_%s_cpu_per_eval=%.3f checksum=%.6g\n", n, rounds,
                  distances[1].c_str(), distances[0].c_str(), cpu[1] / cpu[0], checksum);
      std::fflush(stdout);
    }
  }
  return 0;
}
