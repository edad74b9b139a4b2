// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The Python module's calls into the library, in plain C++ types: the binding unit (module.cpp)
// converts numpy arrays to these and back, and each call is compiled in a unit of its own
// (graphs_*.cpp, verify_*.cpp, training.cpp, surface.cpp) so that the CGAL templates build in
// parallel and pybind11 stays out of them.

#ifndef PROXIMITY_GRAPHS_PYTHON_CORE_H
#define PROXIMITY_GRAPHS_PYTHON_CORE_H

#include <CGAL/Proximity_graphs/Edge_list.h>
#include <CGAL/Proximity_graphs/Graph_verification.h>
#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/Neighborhood.h>
#include <CGAL/Proximity_graphs/Training_set_selection.h>
#include <CGAL/Proximity_graphs/graph_kinds.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pg_python {

namespace PG = CGAL::Proximity_graphs;

// n points of d coordinates, row-major: doubles, or exact rationals as "p/q" texts.
struct Points
{
  std::size_t n = 0;
  std::size_t d = 0;
  const double* values = nullptr;      // n*d doubles, or null with exact input
  std::vector<std::string> exact;      // n*d rationals when `values` is null
  bool is_exact() const { return values == nullptr; }
};

// The graph and its parameters, as make_graph()'s Graph_arguments with the two real parameters
// both as a double (inexact points) and as a rational text (exact points).
struct Graph_request
{
  PG::Graph_kind kind = PG::Graph_kind::gabriel;
  PG::Neighborhood neighborhood = PG::Neighborhood::open;
  double beta = 1;
  std::string beta_exact = "1";
  std::size_t r = 1;
  std::optional<double> prune_factor;
  bool strict = false;
  double radius = 0;
  std::string radius_exact = "0";
  std::size_t k = 0;
  std::optional<PG::Knn_graph_kind> symmetry;
  std::size_t pca_neighbors = 8;
  double minimum_axis_ratio = 0.25;
  bool reject_duplicates = false;
  bool parallel = true;
};

// Any graph: the fields that its kind fills (see Graph_result).
struct Graph_data
{
  PG::Graph_result result = PG::Graph_result::edge_list;
  std::size_t number_of_points = 0;
  std::vector<PG::Edge> edges;                          // undirected graphs
  std::vector<std::vector<std::size_t>> duplicate_groups;
  std::vector<unsigned char> is_virtual;                // influence graphs
  std::vector<double> radius;
  std::vector<std::size_t> radius_witness;
  double prune_threshold = std::numeric_limits<double>::infinity();
  std::size_t k = 0;                                    // neighbour lists: n rows of k
  std::vector<std::size_t> lists;
  int dimension = 0;                                    // ellipsoids: d semi-axes and d*d axes per point
  std::vector<double> semi_axes, axes, scale;
  double library_seconds = 0;                           // the make_graph() call alone
};

Graph_data build_graph_inexact(const Points& points, const Graph_request& request);
Graph_data build_graph_exact(const Points& points, const Graph_request& request);

struct Verification
{
  PG::Verification_summary summary;
  std::vector<PG::Edge_report> reports;
};

Verification verify_inexact(const Points& points, const Graph_request& request, const std::vector<PG::Edge>& candidate);
Verification verify_exact(const Points& points, const Graph_request& request, const std::vector<PG::Edge>& candidate);

// Training sets: labels are class numbers (the module maps any labels to them).
struct Training_request
{
  enum class Rule { edit, wilson, clean } rule = Rule::edit;
  PG::Training_graph_options graph;
  std::size_t wilson_k = 3;
  std::string fraction = "0";     // cleaning: an exact rational text
  std::size_t max_rounds = 1;
  bool parallel = true;
};

PG::Training_set_selection select_training_set(const Points& points, const std::vector<std::int64_t>& labels,
                                               const Training_request& request);
// The class number the k-NN rule gives each query.
std::vector<std::int64_t> classify(const Points& train, const std::vector<std::int64_t>& labels, const Points& queries,
                                   std::size_t k, bool parallel);

// The point-cloud surface (Point_set_surface_3 with Epick), behind a pointer so that this header
// stays light.
struct Surface_settings
{
  std::string kernel = "gaussian";
  double theta_epsilon = 1e-4;
  std::string distance = "geodesic";
  std::size_t r = 3;
  std::string graph = "rsig";
  double eta = 3;
  double bandwidth = 0;
  bool detect_boundary = true;
  bool orient_normals = true;
};

struct Evaluations
{
  std::vector<double> value, raw_value, average, normal, bandwidth, sampling_radius, nearest_distance;
  std::vector<std::int64_t> support;
  std::vector<std::string> fit;
  std::vector<unsigned char> inside;
};

struct Projections
{
  std::vector<double> points;            // 3 per query, NaN where the projection failed
  std::vector<std::string> status;
  std::vector<std::int64_t> evaluations;
};

class Surface
{
public:
  // `normals` is null or 3 per point.
  Surface(const Points& points, const double* normals, const Surface_settings& settings);
  ~Surface();
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;

  std::size_t size() const;
  bool has_oriented_normals() const;
  std::array<double, 6> bbox() const;
  double sampled_area() const;
  std::vector<double> sampling_radius() const;
  std::vector<double> spacing() const;
  std::vector<unsigned char> isolated() const;

  Evaluations evaluate(const double* x, std::size_t m, bool parallel) const;
  Projections project(const double* x, std::size_t m, std::size_t max_iterations, double tolerance, bool parallel) const;
  // The first crossing of each ray (source, direction), NaN where there is none.
  std::vector<double> intersect(const double* sources, const double* directions, std::size_t m, double tolerance,
                                bool parallel) const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace pg_python

#endif // PROXIMITY_GRAPHS_PYTHON_CORE_H
