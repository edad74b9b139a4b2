// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// The intersection of two point-cloud surfaces (point_cloud_intersection.h). One line per
// measurement, `key=value` fields separated by spaces:
//
//   benchmark=intersection_scaling n=... paths=on_the_fly|precomputed|brute_force build_s=... query_s=...
//     query_over_first=... evaluations_b=... settled=... points=... table_bytes=... table_misses=...
//   benchmark=intersection_coverage n=... samples=... coverage_mean=... coverage_min=... miss_rate=...
//     evaluations_b=... query_s=...
//   benchmark=intersection_refinement n=... method=... precision_over_s=... evaluations_per_point=...
//     median_error_over_s=... within_precision=... failures=...
//   benchmark=intersection_touching n=... gap_over_s=... detected=... of=...
//   benchmark=intersection_poses cloud=... poses=... missed=... miss_rate=... exhaustive_found=...
//     chapter_s=... exhaustive_s=... coverage_mean=...
//
// The clouds: two unit spheres of n uniform points each, moved radially by Gaussian noise of
// deviation 0.2 s (s: the mean r-SIG edge length), B shifted by d along x; their true intersection
// is the circle x = d / 2 of radius sqrt(1 - d^2 / 4). scaling averages the query time over
// d = 0.5, 1, 1.5 and 5 seeds (build excluded), for paths searched on the fly, read from tables (where
// they take at most --table-gb) and for the exhaustive reference; query_over_first is the ratio to
// the smallest n of the same paths. coverage: the share of 1000 points of the circle within 5 s of
// an approximate point, over 20 seeds at d = 1; miss_rate the mean share not covered. refinement:
// the precise points of the three methods against the circle, by precision. touching: detection
// over 20 seeds as the gap between the spheres, d - 2, goes from -4 s to 4 s. poses: the bundled
// kitten, the vertices of the bundled elephant and, when scripts/fetch_scan_data.sh has fetched it,
// of the Stanford bunny (neither used to choose any setting) against a copy moved by 1000 random
// rigid motions: a miss is a pose where the exhaustive reference finds an intersection and the
// randomized query none.
//
// Usage: benchmark_intersection [scaling|coverage|refinement|touching|poses]... [--max-n N] [--table-gb G]

#include "clocks.h"
#include "generators/intersection_measures.h"
#include "generators/surface_samples.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/Surface_path_tables.h>
#include <CGAL/Proximity_graphs/point_cloud_intersection.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
using pg_gen::circle_distance;
using pg_gen::mean_spacing;
using pg_gen::median;

namespace {

typedef CGAL::Epick K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef PG::Point_set_surface_3<K> Surface;
typedef PG::Intersection_point<K> Record;
typedef CGAL::Aff_transformation_3<K> Transformation;

std::vector<Point_3> noisy_sphere(std::size_t n, double noise, unsigned seed)
{
  std::mt19937_64 g(seed);
  return pg_gen::noisy_unit_sphere(n, noise, g);
}

PG::Point_set_surface_options options()
{
  PG::Point_set_surface_options o;
  o.prune_factor = 1;
  return o;
}

// The mean spacing of a uniform sphere of n points (measured once per n on a noise-free one).
double sphere_spacing(std::size_t n) { return mean_spacing(Surface(noisy_sphere(n, 0, 1), options())); }

struct Sphere_pair
{
  Surface a, b;
  double s;
  double build_s;
};

Sphere_pair make_pair_of_spheres(std::size_t n)
{
  const double s = sphere_spacing(n);
  const double t0 = now();
  Surface a(noisy_sphere(n, 0.2 * s, 11), options());
  Surface b(noisy_sphere(n, 0.2 * s, 12), options());
  return Sphere_pair{std::move(a), std::move(b), s, now() - t0};
}

Transformation shift(double d) { return Transformation(CGAL::TRANSLATION, Vector_3(d, 0, 0)); }

void scaling(std::size_t max_n, double table_gb)
{
  double first[3] = {0, 0, 0};
  for(std::size_t n : {10000u, 30000u, 100000u, 300000u, 1000000u}) {
    if(n > max_n) break;
    Sphere_pair p = make_pair_of_spheres(n);
    // tables reaching the largest bracket radius of the three distances, if their entries fit
    double radius = 0;
    for(double d : {0.5, 1.0, 1.5}) {
      PG::Intersection_statistics st;
      std::vector<Record> out;
      PG::point_cloud_intersection(p.a, p.b, std::back_inserter(out), PG::parameters::statistics(st).transformation(shift(d)));
      radius = std::max(radius, 2.0001 * st.sampling_radius);
    }
    const double entries_per_point = M_PI * radius * radius / (M_PI * p.a.surfel_radius() * p.a.surfel_radius());
    const bool tables_fit = double(n) * entries_per_point * 16 <= table_gb * 1e9;
    double table_build = 0;
    PG::Surface_path_tables<K> tables;
    if(tables_fit) {
      const double t0 = now();
      tables = PG::Surface_path_tables<K>::build<CGAL::Parallel_tag>(p.a, radius);
      table_build = now() - t0;
    }
    for(int mode = 0; mode < 3; ++mode) {
      if(mode == 1 && !tables_fit) {
        std::printf("benchmark=intersection_scaling n=%zu paths=precomputed skipped=1 estimated_table_bytes=%.3g\n", n,
                    double(n) * entries_per_point * 16);
        continue;
      }
      if(mode == 2 && n > 300000) continue; // the exhaustive reference grows with the box
      double query = 0, evaluations = 0, settled = 0, points = 0, misses = 0;
      int count = 0;
      for(double d : {0.5, 1.0, 1.5})
        for(unsigned seed = 0; seed < 5; ++seed) {
          PG::Intersection_statistics st;
          std::vector<Record> out;
          const auto np = PG::parameters::statistics(st)
                            .paths(mode == 1 ? PG::Intersection_paths::precomputed : PG::Intersection_paths::on_the_fly)
                            .path_tables(tables)
                            .exhaustive(mode == 2)
                            .random_seed(seed)
                            .transformation(shift(d));
          const double t0 = now();
          if(mode == 1)
            PG::point_cloud_intersection(p.a, p.b, std::back_inserter(out), np);
          else
            PG::point_cloud_intersection(p.a, p.b, std::back_inserter(out),
                                         PG::parameters::statistics(st).exhaustive(mode == 2).random_seed(seed).transformation(shift(d)));
          query += now() - t0;
          evaluations += double(st.evaluations_b);
          settled += double(st.settled_vertices);
          points += double(out.size());
          misses += double(st.table_misses);
          ++count;
        }
      query /= count;
      if(first[mode] == 0) first[mode] = query;
      static const char* const names[] = {"on_the_fly", "precomputed", "brute_force"};
      std::printf("benchmark=intersection_scaling n=%zu paths=%s build_s=%.4f table_build_s=%.4f query_s=%.6f "
                  "query_over_first=%.3f evaluations_b=%.1f settled=%.1f points=%.1f table_bytes=%zu table_misses=%.1f\n",
                  n, names[mode], p.build_s, mode == 1 ? table_build : 0.0, query, query / first[mode], evaluations / count,
                  settled / count, points / count, mode == 1 ? tables.bytes() : std::size_t(0), misses / count);
      std::fflush(stdout);
    }
  }
}

void coverage(std::size_t max_n)
{
  const std::size_t n = std::min<std::size_t>(100000, max_n);
  Sphere_pair p = make_pair_of_spheres(n);
  for(std::size_t samples : {50u, 100u, 200u, 400u, 800u}) {
    std::vector<double> cov;
    double evaluations = 0, query = 0;
    for(unsigned seed = 0; seed < 20; ++seed) {
      PG::Intersection_statistics st;
      std::vector<Record> out;
      const double t0 = now();
      PG::point_cloud_intersection(p.a, p.b, std::back_inserter(out),
                                   PG::parameters::statistics(st).number_of_samples(samples).random_seed(seed).transformation(shift(1)));
      query += now() - t0;
      evaluations += double(st.evaluations_b);
      std::vector<Point_3> found;
      for(const Record& r : out) found.push_back(r.point);
      cov.push_back(pg_gen::circle_coverage(found, 1, 5 * p.s));
    }
    double mean = 0;
    for(double c : cov) mean += c / double(cov.size());
    std::printf("benchmark=intersection_coverage n=%zu samples=%zu coverage_mean=%.4f coverage_min=%.4f miss_rate=%.4f "
                "evaluations_b=%.1f query_s=%.5f\n",
                n, samples, mean, *std::min_element(cov.begin(), cov.end()), 1 - mean, evaluations / 20, query / 20);
    std::fflush(stdout);
  }
}

void refinement(std::size_t max_n)
{
  const std::size_t n = std::min<std::size_t>(100000, max_n);
  Sphere_pair p = make_pair_of_spheres(n);
  const struct
  {
    PG::Intersection_refinement method;
    const char* name;
    std::vector<double> precisions; // in units of s
  } runs[] = {{PG::Intersection_refinement::sphere_sampling, "sampling", {2, 1, 0.5}},
              {PG::Intersection_refinement::sphere_covering, "covering", {2, 1, 0.5, 0.25, 0.125}},
              {PG::Intersection_refinement::newton, "newton", {0.1, 0.01, 0.001}}};
  for(const auto& run : runs)
    for(double e : run.precisions) {
      PG::Intersection_statistics st;
      std::vector<Record> out;
      const double eps = e * p.s;
      PG::point_cloud_intersection<CGAL::Parallel_tag>(
        p.a, p.b, std::back_inserter(out),
        PG::parameters::precision(eps).refinement(run.method).max_evaluations_per_point(10000000).statistics(st).number_of_samples(100).transformation(shift(1)));
      std::vector<double> errors;
      std::size_t within = 0;
      for(const Record& r : out)
        if(r.kind == PG::Intersection_point_kind::precise) {
          errors.push_back(circle_distance(r.point, 1) / p.s);
          within += std::abs(r.value_a) <= eps && std::abs(r.value_b) <= eps;
        }
      std::printf("benchmark=intersection_refinement n=%zu method=%s precision_over_s=%g evaluations_per_point=%.1f "
                  "median_error_over_s=%.4f precise=%zu within_precision=%zu failures=%zu\n",
                  n, run.name, e, double(st.refinement_evaluations) / double(std::max<std::size_t>(1, st.approximate_points)),
                  median(errors), st.precise_points, within, st.refinement_failures);
      std::fflush(stdout);
    }
}

void touching(std::size_t max_n)
{
  const std::size_t n = std::min<std::size_t>(100000, max_n);
  Sphere_pair p = make_pair_of_spheres(n);
  for(double k : {-4.0, -3.0, -2.0, -1.0, -0.5, 0.0, 0.5, 1.0, 2.0, 3.0, 4.0}) {
    int detected = 0;
    for(unsigned seed = 0; seed < 20; ++seed)
      detected += PG::do_point_clouds_intersect(p.a, p.b, PG::parameters::random_seed(seed).transformation(shift(2 + k * p.s)));
    std::printf("benchmark=intersection_touching n=%zu gap_over_s=%g detected=%d of=20\n", n, k, detected);
    std::fflush(stdout);
  }
}

std::vector<Point_3> read_cloud(const std::string& path)
{
  std::vector<Point_3> points;
  std::ifstream in(path);
  std::string line;
  if(path.size() > 4 && path.compare(path.size() - 4, 4, ".off") == 0) {
    std::getline(in, line);
    std::size_t nv = 0, nf = 0, ne = 0;
    in >> nv >> nf >> ne;
    for(std::size_t i = 0; i < nv; ++i) {
      double x, y, z;
      in >> x >> y >> z;
      points.emplace_back(x, y, z);
    }
    return points;
  }
  while(std::getline(in, line)) {
    std::istringstream row(line);
    double x, y, z;
    if(row >> x >> y >> z) points.emplace_back(x, y, z);
  }
  return points;
}

void poses(const std::string& data)
{
  for(const char* name : {"kitten.xyz", "elephant-with-holes.off", "fetched/bunny00.off"}) {
    const std::vector<Point_3> cloud = read_cloud(data + "/scans/" + name);
    if(cloud.empty()) continue;
    const Surface a(cloud, options());
    const CGAL::Bbox_3 box = a.bbox();
    const double size = std::sqrt(CGAL::squared_distance(Point_3(box.xmin(), box.ymin(), box.zmin()),
                                                         Point_3(box.xmax(), box.ymax(), box.zmax())));
    const double s = mean_spacing(a);
    std::mt19937_64 g(1000);
    std::normal_distribution<double> normal(0, 1);
    int missed = 0, found = 0, false_alarms = 0;
    double chapter_s = 0, exhaustive_s = 0, coverage = 0;
    const int count = 1000;
    for(int pose = 0; pose < count; ++pose) {
      const Transformation t = pg_gen::random_rigid_motion(g, normal, size / 3);
      std::vector<Record> chapter, all;
      double t0 = now();
      PG::point_cloud_intersection(a, a, std::back_inserter(chapter), PG::parameters::random_seed(unsigned(pose)).transformation(t));
      chapter_s += now() - t0;
      t0 = now();
      PG::point_cloud_intersection<CGAL::Parallel_tag>(a, a, std::back_inserter(all),
                                                       PG::parameters::exhaustive(true).transformation(t));
      exhaustive_s += now() - t0;
      if(!all.empty()) {
        ++found;
        missed += chapter.empty();
        // the share of the reference's points within 5 s of a point of the query
        std::size_t near = 0;
        for(const Record& r : all)
          near += std::any_of(chapter.begin(), chapter.end(), [&](const Record& c) {
            return CGAL::squared_distance(c.point, r.point) <= 25 * s * s;
          });
        coverage += double(near) / double(all.size());
      } else {
        false_alarms += !chapter.empty();
      }
    }
    std::printf("benchmark=intersection_poses cloud=%s points=%zu poses=%d exhaustive_found=%d missed=%d miss_rate=%.4f "
                "false_alarms=%d coverage_mean=%.4f chapter_s=%.6f exhaustive_s=%.6f\n",
                name, cloud.size(), count, found, missed, found > 0 ? double(missed) / found : 0.0, false_alarms,
                found > 0 ? coverage / found : 0.0, chapter_s / count, exhaustive_s / count);
    std::fflush(stdout);
  }
}

} // namespace

int main(int argc, char** argv)
{
  std::size_t max_n = 1000000;
  double table_gb = 4;
  std::vector<std::string> parts;
  for(int i = 1; i < argc; ++i) {
    if(std::strcmp(argv[i], "--max-n") == 0 && i + 1 < argc)
      max_n = std::size_t(std::atof(argv[++i]));
    else if(std::strcmp(argv[i], "--table-gb") == 0 && i + 1 < argc)
      table_gb = std::atof(argv[++i]);
    else
      parts.push_back(argv[i]);
  }
  if(parts.empty()) parts = {"scaling", "coverage", "refinement", "touching", "poses"};
  for(const std::string& part : parts) {
    if(part == "scaling") scaling(max_n, table_gb);
    else if(part == "coverage") coverage(max_n);
    else if(part == "refinement") refinement(max_n);
    else if(part == "touching") touching(max_n);
    else if(part == "poses") poses(PG_DATA_DIR);
    else {
      std::fprintf(stderr, "benchmark_intersection: unknown part %s\n", part.c_str());
      return 2;
    }
  }
  return 0;
}
