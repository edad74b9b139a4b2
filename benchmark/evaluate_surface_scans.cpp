// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// Accuracy of the point-cloud surface (Point_set_surface_3.h) on real scans. One line per
// measurement, `key=value` fields separated by spaces.
//
// Bunny (data/scans/fetched/bunny00.off, the Stanford bunny, fetched by scripts/fetch_scan_data.sh):
// the cloud is the mesh's vertices plus isotropic Gaussian noise of deviation sigma = s * the mean
// edge length L, s in {0, 0.1, 0.3}. A fixed subsample of the noisy points is projected onto the
// surface of the cloud; the distances of the projected points to the exact mesh (an AABB tree) give
// rms, p95 and max, and the distances of the noisy points themselves the baseline. Lengths are in
// units of L (`_over_edge`); failed counts the projections that returned nothing, mean_support the
// mean number of points with a positive weight at the queries. The best configuration of each noise
// level and distance is the one of least rms among those with at most 1% failures and a mean support
// of at least 6 points (with one or two, a cloud point is its own average and does not move).
//
//   scan=bunny vertices=... faces=... mean_edge=L
//   scan=bunny noise=0.1 method=unprojected queries=... rms_over_edge=... p95_over_edge=... max_over_edge=...
//   scan=bunny noise=0.1 distance=geodesic kernel=gaussian eta=4 points=... queries=... build_s=...
//     project_s=... mean_support=... failed=... rms_over_edge=... p95_over_edge=... max_over_edge=...
//     baseline_rms_over_edge=... gain=baseline_rms/rms
//   scan=bunny summary=best noise=0.1 distance=geodesic kernel=... eta=... rms_over_edge=... failed=...
//
// Without the mesh, one line `scan=bunny skipped=... hint=run_scripts/fetch_scan_data.sh` and the
// kitten only; the exit status stays 0.
//
// Kitten (data/scans/kitten.xyz, bundled, with normals; no exact surface): every point is projected;
// residual_* are |f| at the projected points in units of the sampling radius r(x) there,
// displacement_rms the RMS distance moved in units of the mean r(x), and normal_abs_cos the mean
// |n(x) . n| against the file's normals at the points, normal_sign_agreement the fraction of points
// where the oriented n(x) and the file's normal point to the same side (or 1 minus it, whichever is
// larger, as the orientation is only defined up to one flip per connected piece:
// normal_global_flip says whether it was flipped).
//
//   scan=kitten distance=... kernel=... eta=... points=... mean_support=... failed=... failed_fraction=...
//     residual_median=... residual_p95=... residual_max=... displacement_rms=... normal_abs_cos=...
//     normal_sign_agreement=... normal_global_flip=0|1
//
// The last line, `total_s=...`, is the run time of the whole program.
//
// With PCL (compile definition PG_HAVE_PCL), pcl::MovingLeastSquares (second-order polynomials, fitted
// at every cloud point; each query projected with the fit of its nearest cloud point) on the same
// noisy bunny clouds is the baseline, over a sweep of search radii from 2 L to 6 L, and at the best
// of them (least rms with at most 1% of the queries left without a fit):
//
//   scan=bunny method=pcl_mls noise=0.1 search_radius_over_edge=... queries=... failed=... seconds=...
//     rms_over_edge=... p95_over_edge=... max_over_edge=... baseline_rms_over_edge=... gain=...
//   scan=bunny summary=best method=pcl_mls noise=0.1 search_radius_over_edge=... failed=... ...
//
// Usage: evaluate_surface_scans [--data DIR] [--queries Q] [--eta E]... [--quick]
//   --data: the data directory (default: the source tree's data/)
//   --queries: bunny points projected per noise level (default 5000)
//   --eta: the bandwidth scales to try (default: 1 2 3 4 6; 1 is the library's default)
//   --quick: only the Gaussian kernel and eta 2 and 4

#include "clocks.h"

#include <CGAL/Proximity_graphs/Point_set_surface_3.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#ifdef PG_HAVE_PCL
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <numeric>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#ifndef PG_DATA_DIR
#define PG_DATA_DIR "data"
#endif

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Epick K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;

namespace {

// The smallest mean number of points in the support for a configuration to count as a surface fit.
const double min_support = 6;

const std::pair<const char*, PG::Surface_kernel> kernels[] = {{"gaussian", PG::Surface_kernel::gaussian},
                                                              {"cubic", PG::Surface_kernel::cubic},
                                                              {"tricube", PG::Surface_kernel::tricube},
                                                              {"wendland", PG::Surface_kernel::wendland}};
const std::pair<const char*, PG::Surface_distance> distances[] = {{"euclidean", PG::Surface_distance::euclidean},
                                                                  {"geodesic", PG::Surface_distance::geodesic}};

// The value below which a fraction q of the sorted values lie (nearest rank).
double quantile(const std::vector<double>& sorted, double q)
{
  if(sorted.empty()) return 0;
  const std::size_t i = std::size_t(std::ceil(q * double(sorted.size())));
  return sorted[std::min(sorted.size() - 1, i == 0 ? 0 : i - 1)];
}

double rms(const std::vector<double>& v)
{
  double s = 0;
  for(double x : v) s += x * x;
  return v.empty() ? 0 : std::sqrt(s / double(v.size()));
}

struct Errors
{
  double rms = 0, p95 = 0, max = 0;
};

// Distances to the mesh of the given points, in units of `unit`.
Errors errors_to_mesh(const Tree& tree, const std::vector<Point_3>& points, double unit)
{
  std::vector<double> d;
  d.reserve(points.size());
  for(const Point_3& p : points) d.push_back(std::sqrt(tree.squared_distance(p)) / unit);
  std::sort(d.begin(), d.end());
  Errors e;
  e.rms = rms(d);
  e.p95 = quantile(d, 0.95);
  e.max = d.empty() ? 0 : d.back();
  return e;
}

#ifdef PG_HAVE_PCL
// pcl::MovingLeastSquares (second-order polynomial, projection of the queries onto the fit) of the
// cloud, evaluated at the queries.
std::vector<Point_3> pcl_mls(const std::vector<Point_3>& cloud, const std::vector<Point_3>& queries, double radius)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr input(new pcl::PointCloud<pcl::PointXYZ>);
  for(const Point_3& p : cloud) input->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  pcl::PointCloud<pcl::PointXYZ>::Ptr at(new pcl::PointCloud<pcl::PointXYZ>);
  for(const Point_3& p : queries) at->push_back(pcl::PointXYZ(float(p.x()), float(p.y()), float(p.z())));
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
  mls.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  mls.setSearchRadius(radius);
  mls.setPolynomialOrder(2);
  mls.setComputeNormals(false);
  // The fit uses the whole cloud, the queries are only where the result is wanted.
  mls.setDistinctCloud(at);
  mls.setUpsamplingMethod(pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ>::DISTINCT_CLOUD);
  mls.setInputCloud(input);
  pcl::PointCloud<pcl::PointXYZ> out;
  mls.process(out);
  std::vector<Point_3> result;
  for(const auto& p : out) result.emplace_back(p.x, p.y, p.z);
  return result;
}
#endif

void evaluate_bunny(const std::string& data, std::size_t query_count, const std::vector<double>& etas, bool quick)
{
  const std::string path = data + "/scans/fetched/bunny00.off";
  Mesh mesh;
  if(!std::ifstream(path) || !CGAL::IO::read_polygon_mesh(path, mesh) || mesh.number_of_faces() == 0) {
    std::printf("scan=bunny skipped=missing_%s hint=run_scripts/fetch_scan_data.sh\n", path.c_str());
    return;
  }
  double edge_sum = 0;
  for(auto e : mesh.edges())
    edge_sum += std::sqrt(CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1))));
  const double edge = edge_sum / double(mesh.number_of_edges());
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.accelerate_distance_queries();
  std::vector<Point_3> vertices;
  for(auto v : mesh.vertices()) vertices.push_back(mesh.point(v));
  std::printf("scan=bunny vertices=%zu faces=%zu mean_edge=%.6g\n", vertices.size(), std::size_t(mesh.number_of_faces()),
              edge);
  std::fflush(stdout);

  // The same subsample of point indices for every noise level and configuration.
  std::vector<std::size_t> order(vertices.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::mt19937_64 pick(5);
  std::shuffle(order.begin(), order.end(), pick);
  order.resize(std::min(query_count, order.size()));

  for(double s : {0.0, 0.1, 0.3}) {
    std::mt19937_64 g(20261214);
    std::normal_distribution<double> noise(0, s * edge);
    std::vector<Point_3> cloud;
    cloud.reserve(vertices.size());
    for(const Point_3& p : vertices) {
      const double dx = noise(g), dy = noise(g), dz = noise(g);
      cloud.emplace_back(p.x() + dx, p.y() + dy, p.z() + dz);
    }
    std::vector<Point_3> queries;
    for(std::size_t i : order) queries.push_back(cloud[i]);
    const Errors baseline = errors_to_mesh(tree, queries, edge);
    std::printf("scan=bunny noise=%g method=unprojected queries=%zu rms_over_edge=%.4f p95_over_edge=%.4f "
                "max_over_edge=%.4f\n", s, queries.size(), baseline.rms, baseline.p95, baseline.max);
    std::fflush(stdout);
    for(const auto& [dname, distance] : distances) {
      double best_rms = std::numeric_limits<double>::infinity();
      std::string best;
      for(const auto& [kname, kernel] : kernels) {
        if(quick && kernel != PG::Surface_kernel::gaussian) continue;
        for(double eta : etas) {
          PG::Point_set_surface_options o;
          o.distance = distance;
          o.kernel = kernel;
          o.eta = eta;
          const double t0 = now();
          const PG::Point_set_surface_3<> surface(cloud, o);
          const double build = now() - t0;
          std::size_t support = 0;
          for(const Point_3& x : queries) support += surface.evaluate(x).support;
          const double mean_support = double(support) / double(queries.size());
          std::vector<Point_3> projected;
          projected.reserve(queries.size());
          const double t1 = now();
          for(const Point_3& x : queries)
            if(const std::optional<Point_3> y = surface.project(x)) projected.push_back(*y);
          const double project = now() - t1;
          const std::size_t failed = queries.size() - projected.size();
          const Errors e = errors_to_mesh(tree, projected, edge);
          std::printf("scan=bunny noise=%g distance=%s kernel=%s eta=%g points=%zu queries=%zu build_s=%.3f "
                      "project_s=%.3f mean_support=%.1f failed=%zu rms_over_edge=%.4f p95_over_edge=%.4f "
                      "max_over_edge=%.4f baseline_rms_over_edge=%.4f gain=%.3f\n",
                      s, dname, kname, eta, cloud.size(), queries.size(), build, project, mean_support, failed, e.rms,
                      e.p95, e.max, baseline.rms, e.rms > 0 ? baseline.rms / e.rms : 0.0);
          std::fflush(stdout);
          // The best configuration among those that project almost every query and fit a plane to
          // enough points: with a support of one or two points the query is its own average, so it
          // does not move, which is exact on noise-free data but no surface estimate.
          if(failed <= queries.size() / 100 && mean_support >= min_support && e.rms < best_rms) {
            best_rms = e.rms;
            char text[160];
            std::snprintf(text, sizeof text, "kernel=%s eta=%g mean_support=%.1f rms_over_edge=%.4f failed=%zu", kname, eta,
                          mean_support, e.rms, failed);
            best = text;
          }
        }
      }
      std::printf("scan=bunny summary=best noise=%g distance=%s %s\n", s, dname,
                  best.empty() ? "none=no_configuration_qualifies" : best.c_str());
      std::fflush(stdout);
    }
#ifdef PG_HAVE_PCL
    double best_rms = std::numeric_limits<double>::infinity(), best_radius = 0, best_time = 0;
    std::size_t best_size = 0;
    for(double radius : {2.0, 2.5, 3.0, 3.5, 4.0, 5.0, 6.0}) {
      const double t = now();
      const std::vector<Point_3> smoothed = pcl_mls(cloud, queries, radius * edge);
      const double seconds = now() - t;
      const Errors e = errors_to_mesh(tree, smoothed, edge);
      std::printf("scan=bunny method=pcl_mls noise=%g search_radius_over_edge=%g queries=%zu failed=%zu seconds=%.3f "
                  "rms_over_edge=%.4f p95_over_edge=%.4f max_over_edge=%.4f baseline_rms_over_edge=%.4f gain=%.3f\n",
                  s, radius, queries.size(), queries.size() - smoothed.size(), seconds, e.rms, e.p95, e.max, baseline.rms,
                  e.rms > 0 ? baseline.rms / e.rms : 0.0);
      std::fflush(stdout);
      if(smoothed.size() >= queries.size() * 99 / 100 && e.rms < best_rms) {
        best_rms = e.rms;
        best_radius = radius;
        best_time = seconds;
        best_size = smoothed.size();
      }
    }
    std::printf("scan=bunny summary=best method=pcl_mls noise=%g search_radius_over_edge=%g failed=%zu seconds=%.3f "
                "rms_over_edge=%.4f\n", s, best_radius, queries.size() - best_size, best_time, best_rms);
    std::fflush(stdout);
#endif
  }
}

void evaluate_kitten(const std::string& data, const std::vector<double>& etas, bool quick)
{
  const std::string path = data + "/scans/kitten.xyz";
  std::ifstream in(path);
  if(!in) {
    std::printf("scan=kitten skipped=missing_%s\n", path.c_str());
    return;
  }
  std::vector<Point_3> cloud;
  std::vector<Vector_3> normals;
  std::string line;
  while(std::getline(in, line)) {
    std::istringstream ss(line);
    double x, y, z, nx, ny, nz;
    if(ss >> x >> y >> z >> nx >> ny >> nz) {
      cloud.emplace_back(x, y, z);
      normals.push_back(Vector_3(nx, ny, nz) / std::sqrt(nx * nx + ny * ny + nz * nz));
    }
  }
  for(const auto& [dname, distance] : distances)
    for(const auto& [kname, kernel] : kernels) {
      if(quick && kernel != PG::Surface_kernel::gaussian) continue;
      for(double eta : etas) {
        PG::Point_set_surface_options o;
        o.distance = distance;
        o.kernel = kernel;
        o.eta = eta;
        const PG::Point_set_surface_3<> surface(cloud, o);
        std::vector<double> residual, displacement;
        double radius_sum = 0, abs_cos = 0;
        std::size_t failed = 0, same_side = 0, support = 0;
        for(std::size_t i = 0; i < cloud.size(); ++i) {
          const auto at_point = surface.evaluate(cloud[i]);
          support += at_point.support;
          const double c = at_point.normal * normals[i];
          abs_cos += std::abs(c);
          same_side += c > 0 ? 1 : 0;
          const std::optional<Point_3> y = surface.project(cloud[i]);
          if(!y) { ++failed; continue; }
          const auto e = surface.evaluate(*y);
          residual.push_back(std::abs(e.value) / e.sampling_radius);
          displacement.push_back(std::sqrt(CGAL::squared_distance(*y, cloud[i])));
          radius_sum += e.sampling_radius;
        }
        std::sort(residual.begin(), residual.end());
        const std::size_t ok = residual.size();
        const double agreement = double(same_side) / double(cloud.size());
        std::printf("scan=kitten distance=%s kernel=%s eta=%g points=%zu mean_support=%.1f failed=%zu failed_fraction=%.4f "
                    "residual_median=%.3g residual_p95=%.3g residual_max=%.3g displacement_rms=%.4f normal_abs_cos=%.4f "
                    "normal_sign_agreement=%.4f normal_global_flip=%d\n",
                    dname, kname, eta, cloud.size(), double(support) / double(cloud.size()), failed,
                    double(failed) / double(cloud.size()),
                    quantile(residual, 0.5), quantile(residual, 0.95), ok ? residual.back() : 0.0,
                    ok ? rms(displacement) / (radius_sum / double(ok)) : 0.0, abs_cos / double(cloud.size()),
                    std::max(agreement, 1 - agreement), agreement < 0.5 ? 1 : 0);
        std::fflush(stdout);
      }
    }
}

} // namespace

int main(int argc, char** argv)
{
  std::string data = PG_DATA_DIR;
  std::size_t queries = 5000;
  std::vector<double> etas;
  bool quick = false;
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
    else if(!std::strcmp(argv[i], "--queries") && i + 1 < argc) queries = std::strtoull(argv[++i], nullptr, 10);
    else if(!std::strcmp(argv[i], "--eta") && i + 1 < argc) etas.push_back(std::strtod(argv[++i], nullptr));
    else if(!std::strcmp(argv[i], "--quick")) quick = true;
    else {
      std::fprintf(stderr, "usage: %s [--data DIR] [--queries Q] [--eta E]... [--quick]\n", argv[0]);
      return 2;
    }
  }
  if(etas.empty()) etas = quick ? std::vector<double>{2, 4} : std::vector<double>{1, 2, 3, 4, 6};
  const double t = now();
  evaluate_bunny(data, queries, etas, quick);
  evaluate_kitten(data, etas, quick);
  std::printf("total_s=%.1f\n", now() - t);
  return 0;
}
