// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// The ellipsoidal r-sphere-of-influence graph (ellipsoidal_sphere_of_influence_graph.h) against the
// r-SIG (sphere_of_influence_graph.h) on close sheets of sampled surfaces: how many edges join two
// sheets, whether each sheet stays connected, what the ellipsoids cost to build, and what they do
// to the point-cloud surface built on the graph. One line per measurement, `key=value` fields
// separated by spaces, the first word naming the part:
//
//   sheets set=main gap=2 sigma=0.1 seed=... graph=rsig|esig r=3 k=8 rho=0.25 points=100000 edges=...
//     cross=... cross_share=... components=a/b build_s=... build_cpu_s=...
//     [esig only:] ratio_to_rsig=... cross_vs_rsig=... build_cpu_vs_rsig=...
//   goal set=main gap=2 r=3 cross_vs_rsig=... components=1/1 met=yes|no
//   sweep set=main gap=2 r=3 k=8 rho=0.25 default=1 points=... edges=... cross=... cross_vs_rsig=...
//     components=a/b build_s=... build_cpu_s=...
//   sweep_best set=main gap=2 r=3 best_k=... best_rho=... best_cross_vs_rsig=... default_cross_vs_rsig=...
//     default_rank=i/m connected=m/12
//   build points=1000000 gap=2 r=3 round=1 order=... rsig_cpu_s=... esig_cpu_s=... esig_sphere_cpu_s=...
//     esig_sphere_kr_cpu_s=... rsig_s=... esig_s=... esig_sphere_s=... esig_sphere_kr_s=... rsig_edges=...
//     esig_edges=... build_ratio=... sphere_ratio=... sphere_kr_ratio=... sphere_same_edges=yes|no
//   build_median points=1000000 gap=2 r=3 rounds=5 (the same times) build_ratio=... sphere_ratio=...
//     sphere_kr_ratio=... met=yes|no
//   surface points=20000 gap=2 graph=rsig|esig distance=euclidean|geodesic r=3 edges=... queries=between|near
//     count=... converged=... on_sheet=... own_sheet=... other_sheet=... between_sheets=...
//     outside_domain=... no_support=... outside_boundary=... no_convergence=... rms_height=...
//     mean_sampling_radius=... mean_bandwidth=... build_s=... us_per_projection=...
//
// Sets (the density is 1 point per unit area everywhere, so the sample spacing is 1):
//   main          two parallel planes z = 0 and z = gap, n = 1e5 points, half on each, uniform in a
//                 square of side sqrt(n / 2), Gaussian noise of deviation sigma = 0.1 along z;
//                 gap in {1, 1.5, 2}
//   heldout_noise the same with sigma = 0.15 and another seed (not used to choose the defaults)
//   heldout_spheres two concentric spheres of radii R and R + 2, R = sqrt(5e4 / (4 pi)) (5e4 points
//                 on the inner one, ~5.3e4 on the outer), radial noise sigma = 0.1
//   heldout_curved two parallel curved sheets: the surface z = A sin(2 pi x / L) (A = 3, L = 40)
//                 and its parallel surface at distance gap = 2 along the normal, uniform by area on
//                 each, noise sigma = 0.1 along the normal
// "cross" edges join the two sheets (spheres); components=a/b are the connected components of
// each sheet's own subgraph (the edges with both ends on it, union-find), singletons included.
// cross_share = cross / edges; cross_vs_rsig = the ellipsoidal graph's cross edges over the r-SIG's
// at the same r (and same data); ratio_to_rsig = its edges over the r-SIG's. The goal (reported,
// not asserted) is cross_vs_rsig <= 0.1 at gap 2 with one component per sheet (`goal` lines).
//
// sweep: on main (gap 2 and 1.5) and, held out, on heldout_spheres, heldout_noise (gap 2) and
// heldout_curved, r = 3, every pca_neighbors k in {4, 8, 12, 16} with minimum_axis_ratio rho in
// {1/8, 1/4, 1/2}; `default=1` marks the library's defaults (8, 1/4). sweep_best is the setting of
// least cross_vs_rsig among those with one component per sheet, and the rank of the default among
// them (1 = best); sweep_summary gives per setting the worst and mean cross_vs_rsig over the main
// sets and over the held-out ones, and on how many of them each sheet is one component:
//   sweep_summary sets=... r=3 k=8 rho=0.25 default=1 worst_cross_vs_rsig=... mean_cross_vs_rsig=... connected=3/3
//
// build: n points (1e6; 2e5 with --quick) on the main sheets at gap 2; per round the r-SIG, the
// ellipsoidal graph (defaults), the ellipsoidal graph with minimum_axis_ratio(1) (every ellipsoid
// a sphere: the r-SIG's edges, which sphere_same_edges checks; its time over the r-SIG's is the cost
// of the PCA and the ellipsoid machinery alone, with its search for k = 8 neighbours) and the same
// with pca_neighbors(r) (the r-SIG's neighbour search, so what remains is the PCA and the rest), in
// an order that reverses between rounds, each timed in CPU seconds (clocks.h; single-threaded, so
// about the wall time on an idle machine; the wall times are printed too). build_ratio = esig / rsig
// CPU time of the round, sphere_ratio = esig_sphere / rsig, sphere_kr_ratio = esig_sphere_kr / rsig;
// build_median gives the median of each time and of the paired ratios. Goal: build_ratio <= 2 at 1e6.
//
// surface: Point_set_surface_3 on the main sheets at gap 2 (2e4 points, sigma = 0.1) built on the
// given graph (r-SIG or ellipsoidal, r = 3), with Euclidean and geodesic weights; projection() of
// 2000 queries uniform between the sheets (z uniform in (0, gap)) and of 1000 near each sheet
// (z = sheet height + uniform(-0.5, 0.5)), x and y uniform in the square less a margin of 5 spacings
// (so that the rim of the sheets plays no part). A converged point is on a sheet if it is within
// 0.5 of its height, else `between_sheets`: the surface crossed the gap, the failure the ellipsoids
// should reduce. For the near queries own_sheet/other_sheet say whether the sheet reached is that of
// the query. rms_height is the RMS distance of the points on a sheet to its plane;
// mean_sampling_radius and mean_bandwidth are the surface's r(x) and bandwidth at the queries
// (Evaluation), which the graph's edge lengths set.
//
// Usage: benchmark_ellipsoidal_sheets [--quick] [--rounds N] [--part sheets|heldout|sweep|build|surface]...
//   --quick: every set with 2e4 points, the surface with 5e3 points and a quarter of the queries,
//            the build with 2e5 points and 1 round (a smoke run, under a minute)
//   --rounds N: rounds of the build timing (default 5; 1 with --quick unless given)
//   --part: the parts to run (default: all)

#include "clocks.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/ellipsoidal_sphere_of_influence_graph.h>
#include <CGAL/Proximity_graphs/sphere_of_influence_graph.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Epick Kernel;
typedef Kernel::Point_3 Point_3;

namespace {

const double pi = 3.14159265358979323846;

// A cloud of two sheets: the points and the sheet (0 or 1) of each.
struct Cloud
{
  std::vector<Point_3> points;
  std::vector<unsigned char> sheet;
};

// Two parallel planes z = 0 and z = gap, n / 2 points on each, uniform in a square of side
// sqrt(n / 2), Gaussian noise of deviation sigma along z.
Cloud planes(std::size_t n, double gap, double sigma, std::uint64_t seed)
{
  std::mt19937_64 g(seed);
  const double side = std::sqrt(double(n) / 2);
  std::uniform_real_distribution<double> u(0, side);
  std::normal_distribution<double> noise(0, sigma);
  Cloud c;
  c.points.reserve(n);
  c.sheet.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    const int s = i < n / 2 ? 0 : 1;
    const double x = u(g), y = u(g);
    c.points.emplace_back(x, y, s * gap + noise(g));
    c.sheet.push_back((unsigned char)s);
  }
  return c;
}

// Two concentric spheres of radii R and R + gap, uniform at density 1 (inner_points on the inner),
// radial Gaussian noise of deviation sigma.
Cloud spheres(std::size_t inner_points, double gap, double sigma, std::uint64_t seed)
{
  std::mt19937_64 g(seed);
  std::normal_distribution<double> normal(0, 1), noise(0, sigma);
  const double R = std::sqrt(double(inner_points) / (4 * pi));
  Cloud c;
  for(int s = 0; s < 2; ++s) {
    const double radius = R + s * gap;
    const std::size_t m = std::size_t(std::llround(4 * pi * radius * radius));
    for(std::size_t i = 0; i < m; ++i) {
      double v[3], l2 = 0;
      do {
        l2 = 0;
        for(double& x : v) {
          x = normal(g);
          l2 += x * x;
        }
      } while(l2 < 1e-12);
      const double f = (radius + noise(g)) / std::sqrt(l2);
      c.points.emplace_back(v[0] * f, v[1] * f, v[2] * f);
      c.sheet.push_back((unsigned char)s);
    }
  }
  return c;
}

// The curved sheets: the surface z = A sin(2 pi x / L) and its parallel surface at distance gap
// along the unit normal (-f', 0, 1) / sqrt(1 + f'^2). On each sheet the x of the base point is
// drawn by rejection so that the points are uniform by the sheet's own area (the length of the
// sheet's profile curve per unit x, times dy), n / 2 per sheet over the parameter square of side
// sqrt(n / 2); the noise is along the normal.
struct Curved
{
  double amplitude, wavelength;
  double f(double x) const { return amplitude * std::sin(2 * pi * x / wavelength); }
  double slope(double x) const { return amplitude * 2 * pi / wavelength * std::cos(2 * pi * x / wavelength); }
  // the profile (x, z) of the sheet at offset d along the normal
  void profile(double x, double d, double& px, double& pz) const
  {
    const double fp = slope(x), l = std::sqrt(1 + fp * fp);
    px = x - d * fp / l;
    pz = f(x) + d / l;
  }
  // the length of the profile per unit parameter x
  double speed(double x, double d) const
  {
    const double h = 1e-5;
    double x0, z0, x1, z1;
    profile(x - h, d, x0, z0);
    profile(x + h, d, x1, z1);
    return std::hypot(x1 - x0, z1 - z0) / (2 * h);
  }
};

Cloud curved_sheets(std::size_t n, double gap, double sigma, std::uint64_t seed, const Curved& shape)
{
  std::mt19937_64 g(seed);
  const double side = std::sqrt(double(n) / 2);
  std::uniform_real_distribution<double> u(0, side), u01(0, 1);
  std::normal_distribution<double> noise(0, sigma);
  double top = 0; // the largest speed of either sheet, for the rejection
  for(int s = 0; s < 2; ++s)
    for(int i = 0; i <= 10000; ++i) top = std::max(top, shape.speed(shape.wavelength * i / 10000.0, s * gap));
  top *= 1.001;
  Cloud c;
  c.points.reserve(n);
  c.sheet.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    const int s = i < n / 2 ? 0 : 1;
    double x;
    do x = u(g);
    while(u01(g) * top > shape.speed(x, s * gap));
    double px, pz;
    shape.profile(x, s * gap + noise(g), px, pz);
    c.points.emplace_back(px, u(g), pz);
    c.sheet.push_back((unsigned char)s);
  }
  return c;
}

struct Union_find
{
  std::vector<std::size_t> parent;
  explicit Union_find(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), std::size_t(0)); }
  std::size_t find(std::size_t i)
  {
    while(parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b)
  {
    a = find(a);
    b = find(b);
    if(a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

// What a graph does on a cloud of two sheets.
struct Sheet_stats
{
  std::size_t edges = 0, cross = 0, components[2] = {0, 0};
  bool connected() const { return components[0] == 1 && components[1] == 1; }
};

Sheet_stats sheet_stats(const Cloud& c, const PG::Influence_graph& g)
{
  Sheet_stats s;
  s.edges = g.edges.size();
  Union_find uf(c.points.size());
  for(const auto& e : g.edges) {
    if(c.sheet[e.first] != c.sheet[e.second]) ++s.cross;
    else uf.join(e.first, e.second);
  }
  for(std::size_t i = 0; i < c.points.size(); ++i)
    if(uf.find(i) == i) ++s.components[c.sheet[i]];
  return s;
}

struct Timed_graph
{
  PG::Influence_graph graph; // the ellipsoidal graph sliced to its base: all that is measured here
  double wall = 0, cpu = 0;
};

Timed_graph timed_rsig(const Cloud& c, std::size_t r)
{
  Timed_graph t;
  const double w = now(), cp = cpu_now();
  t.graph = PG::make_r_sphere_of_influence_graph(c.points, r);
  t.wall = now() - w;
  t.cpu = cpu_now() - cp;
  return t;
}

Timed_graph timed_esig(const Cloud& c, std::size_t r, std::size_t k, double rho)
{
  Timed_graph t;
  const double w = now(), cp = cpu_now();
  PG::Ellipsoidal_influence_graph g = PG::make_ellipsoidal_sphere_of_influence_graph(
    c.points, r, PG::parameters::pca_neighbors(k).minimum_axis_ratio(rho));
  t.wall = now() - w;
  t.cpu = cpu_now() - cp;
  t.graph = std::move(static_cast<PG::Influence_graph&>(g));
  return t;
}

std::string ratio_text(std::size_t a, std::size_t b)
{
  char buf[64];
  if(b == 0) return a == 0 ? "nan" : "inf";
  std::snprintf(buf, sizeof buf, "%.4f", double(a) / double(b));
  return buf;
}

std::string components_text(const Sheet_stats& s)
{
  return std::to_string(s.components[0]) + "/" + std::to_string(s.components[1]);
}

double median(std::vector<double> v)
{
  if(v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : (v[m - 1] + v[m]) / 2;
}

const std::size_t default_k = 8;
const double default_rho = 0.25;

// Part 1 and 2: the r-SIG at r in {1, 3, 5} and the ellipsoidal graph (defaults) at r in {3, 5}.
void compare_graphs(const std::string& set, const std::string& header, const Cloud& c, bool goal)
{
  Sheet_stats rsig[6];
  for(std::size_t r : {1, 3, 5}) {
    const Timed_graph t = timed_rsig(c, r);
    rsig[r] = sheet_stats(c, t.graph);
    const Sheet_stats& s = rsig[r];
    std::printf("sheets set=%s %s graph=rsig r=%zu points=%zu edges=%zu cross=%zu cross_share=%.5f components=%s "
                "build_s=%.3f build_cpu_s=%.3f\n",
                set.c_str(), header.c_str(), r, c.points.size(), s.edges, s.cross, double(s.cross) / double(s.edges),
                components_text(s).c_str(), t.wall, t.cpu);
    std::fflush(stdout);
    if(r == 1) continue;
    const Timed_graph e = timed_esig(c, r, default_k, default_rho);
    const Sheet_stats es = sheet_stats(c, e.graph);
    std::printf("sheets set=%s %s graph=esig r=%zu k=%zu rho=%g points=%zu edges=%zu cross=%zu cross_share=%.5f "
                "components=%s build_s=%.3f build_cpu_s=%.3f ratio_to_rsig=%s cross_vs_rsig=%s build_cpu_vs_rsig=%.3f\n",
                set.c_str(), header.c_str(), r, default_k, default_rho, c.points.size(), es.edges, es.cross,
                double(es.cross) / double(es.edges), components_text(es).c_str(), e.wall, e.cpu,
                ratio_text(es.edges, s.edges).c_str(), ratio_text(es.cross, s.cross).c_str(), e.cpu / t.cpu);
    if(goal) {
      const bool met = s.cross > 0 && double(es.cross) <= 0.1 * double(s.cross) && es.connected();
      std::printf("goal set=%s %s r=%zu cross_vs_rsig=%s components=%s met=%s\n", set.c_str(), header.c_str(), r,
                  ratio_text(es.cross, s.cross).c_str(), components_text(es).c_str(), met ? "yes" : "no");
    }
    std::fflush(stdout);
  }
}

// One setting of the sweep on one set.
struct Sweep_row
{
  std::size_t k;
  double rho, share;
  bool connected;
};

// Part 3: the grid of pca_neighbors and minimum_axis_ratio at r = 3; returns its rows.
std::vector<Sweep_row> sweep(const std::string& set, const std::string& header, const Cloud& c)
{
  const std::size_t r = 3;
  const Timed_graph t = timed_rsig(c, r);
  const Sheet_stats rs = sheet_stats(c, t.graph);
  std::printf("sweep set=%s %s graph=rsig r=%zu points=%zu edges=%zu cross=%zu components=%s build_s=%.3f "
              "build_cpu_s=%.3f\n",
              set.c_str(), header.c_str(), r, c.points.size(), rs.edges, rs.cross, components_text(rs).c_str(), t.wall,
              t.cpu);
  std::fflush(stdout);
  typedef Sweep_row Row;
  std::vector<Row> rows;
  const char* rho_names[] = {"1/8", "1/4", "1/2"};
  const double rhos[] = {0.125, 0.25, 0.5};
  for(std::size_t k : {4, 8, 12, 16})
    for(int j = 0; j < 3; ++j) {
      const double rho = rhos[j];
      const Timed_graph e = timed_esig(c, r, k, rho);
      const Sheet_stats s = sheet_stats(c, e.graph);
      const bool is_default = k == default_k && rho == default_rho;
      std::printf("sweep set=%s %s graph=esig r=%zu k=%zu rho=%s default=%d points=%zu edges=%zu cross=%zu "
                  "cross_vs_rsig=%s ratio_to_rsig=%s components=%s build_s=%.3f build_cpu_s=%.3f build_cpu_vs_rsig=%.3f\n",
                  set.c_str(), header.c_str(), r, k, rho_names[j], is_default ? 1 : 0, c.points.size(), s.edges, s.cross,
                  ratio_text(s.cross, rs.cross).c_str(), ratio_text(s.edges, rs.edges).c_str(),
                  components_text(s).c_str(), e.wall, e.cpu, e.cpu / t.cpu);
      std::fflush(stdout);
      rows.push_back({k, rho, rs.cross ? double(s.cross) / double(rs.cross) : 0.0, s.connected()});
    }
  // The best connected setting, and where the default ranks among the connected ones.
  std::vector<Row> connected;
  for(const Row& row : rows)
    if(row.connected) connected.push_back(row);
  std::stable_sort(connected.begin(), connected.end(), [](const Row& a, const Row& b) { return a.share < b.share; });
  std::string rank = "none";
  double default_share = -1;
  for(const Row& row : rows)
    if(row.k == default_k && row.rho == default_rho) default_share = row.share;
  for(std::size_t i = 0; i < connected.size(); ++i)
    if(connected[i].k == default_k && connected[i].rho == default_rho)
      rank = std::to_string(i + 1) + "/" + std::to_string(connected.size());
  if(connected.empty())
    std::printf("sweep_best set=%s %s r=%zu best=none connected=0/%zu default_cross_vs_rsig=%.4f\n", set.c_str(),
                header.c_str(), r, rows.size(), default_share);
  else
    std::printf("sweep_best set=%s %s r=%zu best_k=%zu best_rho=%g best_cross_vs_rsig=%.4f default_cross_vs_rsig=%.4f "
                "default_rank=%s connected=%zu/%zu\n",
                set.c_str(), header.c_str(), r, connected[0].k, connected[0].rho, connected[0].share, default_share,
                rank.c_str(), connected.size(), rows.size());
  std::fflush(stdout);
  return rows;
}

// Per setting, over several sets of the sweep: the largest and the mean cross_vs_rsig, and on how
// many of the sets each sheet is one component.
void sweep_summary(const std::string& group, const std::vector<std::vector<Sweep_row>>& sets)
{
  if(sets.empty()) return;
  for(std::size_t i = 0; i < sets[0].size(); ++i) {
    double worst = 0, sum = 0;
    std::size_t connected = 0;
    for(const auto& rows : sets) {
      worst = std::max(worst, rows[i].share);
      sum += rows[i].share;
      connected += rows[i].connected ? 1 : 0;
    }
    const Sweep_row& row = sets[0][i];
    std::printf("sweep_summary sets=%s r=3 k=%zu rho=%g default=%d worst_cross_vs_rsig=%.4f mean_cross_vs_rsig=%.4f "
                "connected=%zu/%zu\n",
                group.c_str(), row.k, row.rho, row.k == default_k && row.rho == default_rho ? 1 : 0, worst,
                sum / double(sets.size()), connected, sets.size());
  }
  std::fflush(stdout);
}

// Part 4: build times at n points, paired by round.
void build_times(std::size_t n, int rounds)
{
  const double gap = 2;
  const Cloud c = planes(n, gap, 0.1, 20260101);
  // 0: the r-SIG, 1: the ellipsoidal graph (defaults), 2: with spheres (rho = 1, k = 8),
  // 3: with spheres and k = r (the r-SIG's neighbour search: what is left is the PCA and the rest)
  const char* names[4] = {"rsig", "esig", "esig_sphere", "esig_sphere_kr"};
  for(std::size_t r : {3, 5}) {
    std::vector<double> cpu[4], wall[4], ratio[4];
    for(int round = 0; round < rounds; ++round) {
      Timed_graph t[4];
      const int order[2][4] = {{0, 1, 2, 3}, {3, 2, 1, 0}};
      for(int j : order[round % 2]) {
        if(j == 0) t[0] = timed_rsig(c, r);
        else if(j == 1) t[1] = timed_esig(c, r, default_k, default_rho);
        else if(j == 2) t[2] = timed_esig(c, r, default_k, 1.0);
        else t[3] = timed_esig(c, r, r, 1.0);
      }
      const bool same = t[2].graph.edges == t[0].graph.edges && t[3].graph.edges == t[0].graph.edges;
      std::printf("build points=%zu gap=%g r=%zu round=%d order=%s", n, gap, r, round + 1,
                  round % 2 ? "kr,sphere,esig,rsig" : "rsig,esig,sphere,kr");
      for(int j = 0; j < 4; ++j) {
        cpu[j].push_back(t[j].cpu);
        wall[j].push_back(t[j].wall);
        ratio[j].push_back(t[j].cpu / t[0].cpu);
        std::printf(" %s_cpu_s=%.3f", names[j], t[j].cpu);
      }
      for(int j = 0; j < 4; ++j) std::printf(" %s_s=%.3f", names[j], t[j].wall);
      std::printf(" rsig_edges=%zu esig_edges=%zu build_ratio=%.3f sphere_ratio=%.3f sphere_kr_ratio=%.3f "
                  "sphere_same_edges=%s\n",
                  t[0].graph.edges.size(), t[1].graph.edges.size(), ratio[1].back(), ratio[2].back(), ratio[3].back(),
                  same ? "yes" : "no");
      std::fflush(stdout);
    }
    const double m = median(ratio[1]);
    std::printf("build_median points=%zu gap=%g r=%zu rounds=%d", n, gap, r, rounds);
    for(int j = 0; j < 4; ++j) std::printf(" %s_cpu_s=%.3f", names[j], median(cpu[j]));
    for(int j = 0; j < 4; ++j) std::printf(" %s_s=%.3f", names[j], median(wall[j]));
    std::printf(" build_ratio=%.3f sphere_ratio=%.3f sphere_kr_ratio=%.3f met=%s\n", m, median(ratio[2]),
                median(ratio[3]), m <= 2 ? "yes" : "no");
    std::fflush(stdout);
  }
}

// Part 5: projections onto the surface built on either graph.
void surface(std::size_t n, std::size_t between_queries, std::size_t near_queries)
{
  const double gap = 2, margin = 5;
  const std::size_t r = 3;
  const Cloud c = planes(n, gap, 0.1, 20260505);
  const double side = std::sqrt(double(n) / 2);
  // The queries: between the sheets, then near sheet 0, then near sheet 1.
  std::vector<Point_3> q;
  std::vector<int> near_sheet; // -1 for the queries between the sheets
  {
    std::mt19937_64 g(99);
    std::uniform_real_distribution<double> u(margin, side - margin), z(0, gap), off(-0.5, 0.5);
    for(std::size_t i = 0; i < between_queries; ++i) {
      const double x = u(g), y = u(g);
      q.emplace_back(x, y, z(g));
      near_sheet.push_back(-1);
    }
    for(int s = 0; s < 2; ++s)
      for(std::size_t i = 0; i < near_queries; ++i) {
        const double x = u(g), y = u(g);
        q.emplace_back(x, y, s * gap + off(g));
        near_sheet.push_back(s);
      }
  }
  const PG::Influence_graph rsig = PG::make_r_sphere_of_influence_graph(c.points, r);
  const PG::Ellipsoidal_influence_graph esig = PG::make_ellipsoidal_sphere_of_influence_graph(c.points, r);
  for(int which = 0; which < 2; ++which) {
    const PG::Influence_graph& graph = which == 0 ? rsig : static_cast<const PG::Influence_graph&>(esig);
    const Sheet_stats gs = sheet_stats(c, graph);
    for(PG::Surface_distance distance : {PG::Surface_distance::euclidean, PG::Surface_distance::geodesic}) {
      PG::Point_set_surface_options o;
      o.r = r;
      o.distance = distance;
      const double w0 = now();
      const PG::Point_set_surface_3<Kernel> surf(c.points, graph, o);
      const double build = now() - w0;
      for(int kind = 0; kind < 2; ++kind) { // 0: between, 1: near
        std::size_t count = 0, converged = 0, on_sheet = 0, own = 0, other = 0, between = 0;
        std::size_t status[5] = {0, 0, 0, 0, 0};
        double squares = 0, sampling = 0, bandwidth = 0;
        for(std::size_t i = 0; i < q.size(); ++i) {
          if((near_sheet[i] < 0) != (kind == 0)) continue;
          const auto e = surf.evaluate(q[i]);
          sampling += e.sampling_radius;
          bandwidth += e.bandwidth;
        }
        const double w1 = now();
        for(std::size_t i = 0; i < q.size(); ++i) {
          if((near_sheet[i] < 0) != (kind == 0)) continue;
          ++count;
          const auto p = surf.projection(q[i]);
          ++status[int(p.status)];
          if(p.status != PG::Projection_status::converged || !p.point) continue;
          ++converged;
          const double z = p.point->z();
          const double d0 = std::abs(z), d1 = std::abs(z - gap);
          if(d0 > 0.5 && d1 > 0.5) {
            ++between;
            continue;
          }
          ++on_sheet;
          const int s = d0 <= d1 ? 0 : 1;
          const double d = s == 0 ? d0 : d1;
          squares += d * d;
          if(near_sheet[i] >= 0) (s == near_sheet[i] ? own : other) += 1;
        }
        const double proj = now() - w1;
        std::printf("surface points=%zu gap=%g graph=%s distance=%s r=%zu edges=%zu cross=%zu queries=%s count=%zu "
                    "converged=%zu on_sheet=%zu own_sheet=%zu other_sheet=%zu between_sheets=%zu outside_domain=%zu "
                    "no_support=%zu outside_boundary=%zu no_convergence=%zu rms_height=%.4f mean_sampling_radius=%.3f "
                    "mean_bandwidth=%.3f build_s=%.3f us_per_projection=%.1f\n",
                    n, gap, which == 0 ? "rsig" : "esig",
                    distance == PG::Surface_distance::euclidean ? "euclidean" : "geodesic", r, gs.edges, gs.cross,
                    kind == 0 ? "between" : "near", count, converged, on_sheet, own, other, between,
                    status[int(PG::Projection_status::outside_domain)], status[int(PG::Projection_status::no_support)],
                    status[int(PG::Projection_status::outside_boundary)],
                    status[int(PG::Projection_status::no_convergence)],
                    on_sheet ? std::sqrt(squares / double(on_sheet)) : 0.0, sampling / double(count ? count : 1),
                    bandwidth / double(count ? count : 1), build, 1e6 * proj / double(count ? count : 1));
        std::fflush(stdout);
      }
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  bool quick = false;
  int rounds = -1;
  std::set<std::string> parts;
  const std::set<std::string> all_parts = {"sheets", "heldout", "sweep", "build", "surface"};
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--quick")) quick = true;
    else if(!std::strcmp(argv[i], "--rounds") && i + 1 < argc) rounds = std::atoi(argv[++i]);
    else if(!std::strcmp(argv[i], "--part") && i + 1 < argc && all_parts.count(argv[i + 1])) parts.insert(argv[++i]);
    else {
      std::fprintf(stderr, "usage: %s [--quick] [--rounds N] [--part sheets|heldout|sweep|build|surface]...\n", argv[0]);
      return 2;
    }
  }
  if(parts.empty()) parts = all_parts;
  if(rounds < 1) rounds = quick ? 1 : 5;
  const std::size_t n = quick ? 20000 : 100000;
  const std::uint64_t main_seed = 20260315, heldout_seed = 777001;
  const Curved bump{3, 40};
  const double t0 = now();

  char header[128];
  if(parts.count("sheets"))
    for(double gap : {1.0, 1.5, 2.0}) {
      std::snprintf(header, sizeof header, "gap=%g sigma=0.1 seed=%llu", gap, (unsigned long long)main_seed);
      compare_graphs("main", header, planes(n, gap, 0.1, main_seed), gap == 2.0);
    }
  if(parts.count("heldout")) {
    for(double gap : {1.0, 1.5, 2.0}) {
      std::snprintf(header, sizeof header, "gap=%g sigma=0.15 seed=%llu", gap, (unsigned long long)heldout_seed);
      compare_graphs("heldout_noise", header, planes(n, gap, 0.15, heldout_seed), gap == 2.0);
    }
    std::snprintf(header, sizeof header, "gap=2 sigma=0.1 seed=%llu", (unsigned long long)heldout_seed);
    compare_graphs("heldout_spheres", header, spheres(n / 2, 2, 0.1, heldout_seed), true);
    std::snprintf(header, sizeof header, "gap=2 sigma=0.1 seed=%llu amplitude=%g wavelength=%g",
                  (unsigned long long)heldout_seed, bump.amplitude, bump.wavelength);
    compare_graphs("heldout_curved", header, curved_sheets(n, 2, 0.1, heldout_seed, bump), true);
  }
  if(parts.count("sweep")) {
    std::vector<std::vector<Sweep_row>> tuned, held;
    for(double gap : {2.0, 1.5}) {
      std::snprintf(header, sizeof header, "gap=%g sigma=0.1 seed=%llu", gap, (unsigned long long)main_seed);
      tuned.push_back(sweep("main", header, planes(n, gap, 0.1, main_seed)));
    }
    std::snprintf(header, sizeof header, "gap=2 sigma=0.1 seed=%llu", (unsigned long long)heldout_seed);
    held.push_back(sweep("heldout_spheres", header, spheres(n / 2, 2, 0.1, heldout_seed)));
    std::snprintf(header, sizeof header, "gap=2 sigma=0.15 seed=%llu", (unsigned long long)heldout_seed);
    held.push_back(sweep("heldout_noise", header, planes(n, 2, 0.15, heldout_seed)));
    std::snprintf(header, sizeof header, "gap=2 sigma=0.1 seed=%llu amplitude=%g wavelength=%g",
                  (unsigned long long)heldout_seed, bump.amplitude, bump.wavelength);
    held.push_back(sweep("heldout_curved", header, curved_sheets(n, 2, 0.1, heldout_seed, bump)));
    sweep_summary("main_gap2+main_gap1.5", tuned);
    sweep_summary("heldout_spheres+heldout_noise+heldout_curved", held);
  }
  if(parts.count("build")) build_times(quick ? 200000 : 1000000, rounds);
  if(parts.count("surface")) {
    if(quick) surface(5000, 500, 250);
    else surface(20000, 2000, 1000);
  }
  std::printf("total seconds=%.1f\n", now() - t0);
  return 0;
}
