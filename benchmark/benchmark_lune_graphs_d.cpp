// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// Cost of the triangulation-free Gabriel graph, relative neighbourhood graph and EMST of Point_d
// (Lune_graphs_d.h). One line per measurement, `key=value` fields separated by spaces:
//
//   graph=gabriel dataset=uniform16_2e4 d=16 n=20000 seconds=... cpu_seconds=... edges=...
//     mean_degree=... hash=...
//
// `hash` is an order-dependent hash of the edge list, to compare outputs across versions and
// between the sequential and the parallel code paths (`check=parallel_equals_sequential`).
//
// Usage: benchmark_lune_graphs_d [--quick] [--dataset NAME]... [--graph gabriel|rng|mst|ncn5|ncn5_kd_tree]...
//                                [--threads [N]] [--data DIR]
//   datasets: uniform{4,8}_{2e4,1e5} uniform16_{2e3,2e4} subspace3in16_2e4 digits wine
//             breast_cancer (default: all)
//   --quick: uniform4_2e3 uniform8_2e3 uniform16_1e3 subspace3in16_2e3 wine (a smoke run)
//   --graph: gabriel (default), rng, mst; ncn5: the 5 nearest centroid neighbours (edges i j, as
//            listed), ncn5_kd_tree: the same through the kd-tree in every dimension
//   --threads N: also the Parallel_tag version on N threads (default: all cores)
//   --data DIR: the directory of the bundled data (default: the source tree's data/)
//
// The random sets are uniform in the unit cube; subspace3in16 is uniform in a random 3-dimensional
// subspace of R^16 (an orthonormal frame applied to [0,1]^3) plus Gaussian noise of deviation 1e-3
// in every coordinate. The real data sets (data/classification, label in the last column) are
// z-scored per feature; digits has 64 features (constant ones are left at 0), wine 13,
// breast_cancer 30.
#include <CGAL/Epick_d.h>
#include <CGAL/Proximity_graphs/euclidean_minimum_spanning_tree.h>
#include <CGAL/Proximity_graphs/gabriel_graph.h>
#include <CGAL/Proximity_graphs/nearest_centroid_neighbors.h>
#include <CGAL/Proximity_graphs/relative_neighborhood_graph.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include "clocks.h"
#include "edge_hash.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifndef PG_DATA_DIR
#define PG_DATA_DIR "data"
#endif

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Epick_d<CGAL::Dynamic_dimension_tag> K;
typedef K::Point_d Point;

namespace {

struct Dataset
{
  std::string name;
  int d;             // 0 for a file: its number of features
  std::size_t n;     // 0 for a file
  std::string file;  // relative to the data directory; empty for random sets
  int intrinsic = 0; // random sets near a subspace of this dimension; 0 for uniform
};

std::vector<Point> to_points(const std::vector<std::vector<double>>& rows)
{
  std::vector<Point> pts;
  pts.reserve(rows.size());
  for(const std::vector<double>& r : rows) pts.emplace_back(int(r.size()), r.begin(), r.end());
  return pts;
}

std::vector<std::vector<double>> random_rows(const Dataset& s)
{
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<std::vector<double>> rows(s.n, std::vector<double>(std::size_t(s.d)));
  if(s.intrinsic == 0) {
    for(auto& r : rows)
      for(double& x : r) x = u(rng);
    return rows;
  }
  // An orthonormal frame of the subspace: Gram-Schmidt on Gaussian vectors.
  std::normal_distribution<double> g(0, 1);
  std::vector<std::vector<double>> frame(std::size_t(s.intrinsic), std::vector<double>(std::size_t(s.d)));
  for(std::size_t a = 0; a < frame.size(); ++a) {
    for(double& x : frame[a]) x = g(rng);
    for(std::size_t b = 0; b < a; ++b) {
      double dot = 0;
      for(int k = 0; k < s.d; ++k) dot += frame[a][std::size_t(k)] * frame[b][std::size_t(k)];
      for(int k = 0; k < s.d; ++k) frame[a][std::size_t(k)] -= dot * frame[b][std::size_t(k)];
    }
    double norm = 0;
    for(double x : frame[a]) norm += x * x;
    for(double& x : frame[a]) x /= std::sqrt(norm);
  }
  std::normal_distribution<double> noise(0, 1e-3);
  for(auto& r : rows) {
    for(double& x : r) x = noise(rng);
    for(const auto& f : frame) {
      const double t = u(rng);
      for(int k = 0; k < s.d; ++k) r[std::size_t(k)] += t * f[std::size_t(k)];
    }
  }
  return rows;
}

// The numeric columns but the last of a CSV file with a header line, z-scored.
std::vector<std::vector<double>> csv_rows(const std::string& path)
{
  std::ifstream in(path);
  if(!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line); // header
  std::vector<std::vector<double>> rows;
  while(std::getline(in, line)) {
    if(line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while(std::getline(ss, cell, ',')) cells.push_back(cell);
    cells.pop_back(); // the label
    std::vector<double> r;
    for(const std::string& c : cells) r.push_back(std::strtod(c.c_str(), nullptr));
    rows.push_back(r);
  }
  const std::size_t d = rows.empty() ? 0 : rows[0].size();
  for(std::size_t k = 0; k < d; ++k) {
    double mean = 0, var = 0;
    for(const auto& r : rows) mean += r[k];
    mean /= double(rows.size());
    for(const auto& r : rows) var += (r[k] - mean) * (r[k] - mean);
    const double sd = std::sqrt(var / double(rows.size()));
    for(auto& r : rows) r[k] = sd > 0 ? (r[k] - mean) / sd : 0.0;
  }
  return rows;
}

struct Measure
{
  double wall = 0, cpu = 0;
  std::size_t edges = 0;
  std::uint64_t hash = 0;
};

template <class Tag>
Measure run(const std::string& graph, const std::vector<Point>& pts)
{
  Measure m;
  const double w = now(), c = cpu_now();
  PG::Edge_list g;
  if(graph == "ncn5" || graph == "ncn5_kd_tree") { // the lists as directed edges, i ascending, in the order chosen
    const PG::Nearest_neighbor_lists l =
      graph == "ncn5" ? PG::nearest_centroid_neighbors<Tag>(pts, 5)
                      : PG::nearest_centroid_neighbors<Tag>(pts, 5, PG::parameters::spatial_index(PG::Spatial_index::kd_tree));
    for(std::size_t i = 0; i < l.number_of_points; ++i)
      for(const std::size_t* j = l.neighbors_begin(i); j != l.neighbors_end(i); ++j) g.edges.emplace_back(i, *j);
  } else if(graph == "gabriel") g = PG::make_gabriel_graph<Tag>(pts);
  else if(graph == "rng") g = PG::make_relative_neighborhood_graph<Tag>(pts);
  else g = PG::make_euclidean_minimum_spanning_tree<Tag>(pts);
  m.wall = now() - w;
  m.cpu = cpu_now() - c;
  m.edges = g.edges.size();
  m.hash = edges_hash(g.edges);
  return m;
}

void print(const std::string& graph, const Dataset& s, int d, std::size_t n, const Measure& m, int threads)
{
  std::printf("graph=%s%s dataset=%s d=%d n=%zu", graph.c_str(), threads > 0 ? "_parallel" : "", s.name.c_str(), d, n);
  if(threads > 0) std::printf(" threads=%d", threads);
  std::printf(" seconds=%.4f cpu_seconds=%.4f edges=%zu mean_degree=%.3f hash=%016llx\n", m.wall, m.cpu, m.edges,
              2.0 * double(m.edges) / double(n), static_cast<unsigned long long>(m.hash));
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  const std::vector<Dataset> all = {{"uniform4_2e4", 4, 20000, ""},
                                    {"uniform4_1e5", 4, 100000, ""},
                                    {"uniform8_2e4", 8, 20000, ""},
                                    {"uniform8_1e5", 8, 100000, ""},
                                    {"uniform16_2e3", 16, 2000, ""},
                                    {"uniform16_2e4", 16, 20000, ""},
                                    {"subspace3in16_2e4", 16, 20000, "", 3},
                                    {"digits", 0, 0, "classification/digits_8x8.csv"},
                                    {"wine", 0, 0, "classification/wine.csv"},
                                    {"breast_cancer", 0, 0, "classification/breast_cancer_wisconsin.csv"}};
  const std::vector<Dataset> quick_sets = {{"uniform4_2e3", 4, 2000, ""},
                                           {"uniform8_2e3", 8, 2000, ""},
                                           {"uniform16_1e3", 16, 1000, ""},
                                           {"subspace3in16_2e3", 16, 2000, "", 3},
                                           {"wine", 0, 0, "classification/wine.csv"}};
  std::vector<std::string> names, graphs;
  std::string data = PG_DATA_DIR;
  bool quick = false;
  int threads = 0;
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--quick")) quick = true;
    else if(!std::strcmp(argv[i], "--dataset") && i + 1 < argc) names.push_back(argv[++i]);
    else if(!std::strcmp(argv[i], "--graph") && i + 1 < argc) graphs.push_back(argv[++i]);
    else if(!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
    else if(!std::strcmp(argv[i], "--threads")) {
      threads = int(std::max(1u, std::thread::hardware_concurrency()));
      if(i + 1 < argc && std::atoi(argv[i + 1]) > 0) threads = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--quick] [--dataset NAME]... [--graph gabriel|rng|mst|ncn5|ncn5_kd_tree]... [--threads [N]] "
                           "[--data DIR]\n", argv[0]);
      return 2;
    }
  }
  for(const std::string& g : graphs)
    if(g != "gabriel" && g != "rng" && g != "mst" && g != "ncn5" && g != "ncn5_kd_tree") {
      std::fprintf(stderr, "unknown graph %s\n", g.c_str());
      return 2;
    }
  if(graphs.empty()) graphs.push_back("gabriel");
  const std::vector<Dataset>& available = quick ? quick_sets : all;
  std::vector<Dataset> chosen;
  for(const std::string& name : names) {
    bool known = false;
    for(const Dataset& s : available)
      if(s.name == name) { chosen.push_back(s); known = true; }
    if(!known) { std::fprintf(stderr, "unknown dataset %s\n", name.c_str()); return 2; }
  }
  if(chosen.empty()) chosen = available;
#ifndef CGAL_LINKED_WITH_TBB
  if(threads > 0) {
    std::printf("threads=%d skipped=parallel_runs_need_tbb\n", threads);
    threads = 0;
  }
#endif

  for(const Dataset& s : chosen) {
    std::vector<Point> pts;
    try {
      pts = to_points(s.file.empty() ? random_rows(s) : csv_rows(data + "/" + s.file));
    } catch(const std::exception& e) {
      std::printf("dataset=%s skipped=%s\n", s.name.c_str(), e.what());
      continue;
    }
    const int d = pts.empty() ? 0 : pts[0].dimension();
    for(const std::string& g : graphs) {
      const Measure seq = run<CGAL::Sequential_tag>(g, pts);
      print(g, s, d, pts.size(), seq, 0);
#ifdef CGAL_LINKED_WITH_TBB
      if(threads > 0) {
        const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        const Measure par = run<CGAL::Parallel_tag>(g, pts);
        print(g, s, d, pts.size(), par, threads);
        std::printf("graph=%s dataset=%s check=parallel_equals_sequential result=%s speedup=%.3f\n", g.c_str(),
                    s.name.c_str(), par.hash == seq.hash && par.edges == seq.edges ? "identical" : "DIFFERENT",
                    seq.wall / par.wall);
      }
#endif
    }
  }
  return 0;
}
