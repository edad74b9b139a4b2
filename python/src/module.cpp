// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The binding unit of the Python module's extension `_core`: numpy arrays to the plain C++ types of
// core.h and back, the interpreter lock released around every library call, the library's
// Invalid_input as `_core.LibraryError(message, row)`. The arguments are checked and documented by
// the pure-Python layer (proximity_graphs/__init__.py); this unit trusts their types and shapes.

#include "core.h"

#include <CGAL/Proximity_graphs/Invalid_input.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace py = pybind11;

namespace pg_python {
namespace {

typedef py::array_t<double, py::array::c_style> Double_array;
typedef py::array_t<std::int64_t, py::array::c_style> Index_array;

// Caps the worker threads of the library's parallel loops for one call (0: all cores). A cap
// above the number of cores changes nothing but TBB's memory, which grows with it: the cores bound it.
class Thread_limit
{
public:
  explicit Thread_limit(std::size_t threads)
  {
#ifdef CGAL_LINKED_WITH_TBB
    const std::size_t cores = std::size_t((std::max)(1, tbb::this_task_arena::max_concurrency()));
    if(threads > 0) control_.emplace(tbb::global_control::max_allowed_parallelism, (std::min)(threads, cores));
#else
    (void)threads;
#endif
  }

private:
#ifdef CGAL_LINKED_WITH_TBB
  std::optional<tbb::global_control> control_;
#endif
};

// Runs `f` without the interpreter lock and with at most `threads` threads.
template <class F>
auto released(std::size_t threads, const F& f)
{
  py::gil_scoped_release unlocked;
  const Thread_limit limit(threads);
  return f();
}

// An array that owns `values` (moved to the heap, freed with the array): no copy of the result.
template <class Out, class In>
py::array_t<Out> owning_array(std::vector<In>&& values, std::vector<py::ssize_t> shape)
{
  static_assert(sizeof(Out) == sizeof(In) || sizeof(In) % sizeof(Out) == 0, "element sizes");
  auto* owned = new std::vector<In>(std::move(values));
  py::capsule free_when_done(owned, [](void* p) { delete static_cast<std::vector<In>*>(p); });
  return py::array_t<Out>(shape, reinterpret_cast<const Out*>(owned->data()), free_when_done);
}

py::array_t<std::int64_t> edge_array(std::vector<PG::Edge>&& edges)
{
  static_assert(sizeof(PG::Edge) == 2 * sizeof(std::int64_t), "an edge is two 64-bit indices");
  const py::ssize_t m = py::ssize_t(edges.size());
  return owning_array<std::int64_t>(std::move(edges), {m, 2});
}

template <class T>
py::array_t<T> vector_array(std::vector<T>&& v)
{
  const py::ssize_t n = py::ssize_t(v.size());
  return owning_array<T>(std::move(v), {n});
}

// The points: a C-contiguous float64 array (n, d) (kept alive by `held`), or n*d rational texts.
Points points_of(const py::object& coordinates, const py::object& exact, std::size_t n, std::size_t d,
                 Double_array& held)
{
  Points p;
  p.n = n;
  p.d = d;
  if(!coordinates.is_none()) {
    held = coordinates.cast<Double_array>();
    p.values = held.data();
  } else {
    p.exact = exact.cast<std::vector<std::string>>();
  }
  return p;
}

Graph_request request_of(const py::dict& o)
{
  Graph_request q;
  const std::string kind = o["kind"].cast<std::string>();
  const PG::Graph_kind_info* info = PG::find_graph_kind(kind);
  if(info == nullptr) throw PG::Invalid_input("unknown graph '" + kind + "'");
  q.kind = info->kind;
  q.neighborhood = o["neighborhood"].cast<std::string>() == "closed" ? PG::Neighborhood::closed : PG::Neighborhood::open;
  q.beta = o["beta"].cast<double>();
  q.beta_exact = o["beta_exact"].cast<std::string>();
  q.r = o["r"].cast<std::size_t>();
  if(!o["prune"].is_none()) q.prune_factor = o["prune"].cast<double>();
  q.strict = o["strict"].cast<bool>();
  q.radius = o["radius"].cast<double>();
  q.radius_exact = o["radius_exact"].cast<std::string>();
  q.k = o["k"].cast<std::size_t>();
  const std::string symmetry = o["symmetry"].cast<std::string>();
  if(symmetry == "symmetric") q.symmetry = PG::Knn_graph_kind::symmetric;
  else if(symmetry == "mutual") q.symmetry = PG::Knn_graph_kind::mutual;
  q.pca_neighbors = o["k_pca"].cast<std::size_t>();
  q.minimum_axis_ratio = o["axis_ratio"].cast<double>();
  q.reject_duplicates = o["duplicates"].cast<std::string>() == "error";
  q.parallel = o["parallel"].cast<bool>();
  return q;
}

py::dict graph_result(Graph_data&& g)
{
  py::dict r;
  r["number_of_points"] = g.number_of_points;
  r["duplicate_groups"] = py::cast(g.duplicate_groups);
  r["library_seconds"] = g.library_seconds;
  if(g.result == PG::Graph_result::nearest_neighbor_lists) {
    const py::ssize_t n = py::ssize_t(g.number_of_points), k = py::ssize_t(g.k);
    r["lists"] = owning_array<std::int64_t>(std::move(g.lists), {n, k});
    return r;
  }
  r["edges"] = edge_array(std::move(g.edges));
  if(g.result == PG::Graph_result::edge_list) return r;
  py::array_t<bool> flags(static_cast<py::ssize_t>(g.is_virtual.size()));
  for(std::size_t e = 0; e < g.is_virtual.size(); ++e) flags.mutable_data()[e] = g.is_virtual[e] != 0;
  r["virtual"] = flags;
  r["radii"] = vector_array(std::move(g.radius));
  r["radius_witness"] = owning_array<std::int64_t>(std::move(g.radius_witness), {py::ssize_t(g.number_of_points)});
  r["prune_threshold"] = g.prune_threshold;
  if(g.result == PG::Graph_result::ellipsoidal_influence_graph) {
    const py::ssize_t n = py::ssize_t(g.number_of_points), d = g.dimension;
    r["semi_axes"] = owning_array<double>(std::move(g.semi_axes), {n, d});
    r["axes"] = owning_array<double>(std::move(g.axes), {n, d, d});
    r["scale"] = vector_array(std::move(g.scale));
  }
  return r;
}

py::dict report_dict(const PG::Edge_report& e)
{
  py::dict d;
  d["verdict"] = PG::edge_verdict_name(e.verdict);
  d["reason"] = PG::edge_reason_name(e.reason);
  d["i"] = e.i;
  d["j"] = e.j;
  d["witnesses"] = py::cast(e.witnesses);
  d["weights"] = py::cast(e.weights);
  d["segment_parameter"] = e.segment_parameter;
  d["values"] = py::cast(e.values);
  d["length"] = e.length;
  d["radius_i"] = e.radius_i;
  d["radius_j"] = e.radius_j;
  d["rank"] = e.rank;
  d["true_rank"] = e.true_rank;
  d["reverse_rank"] = e.reverse_rank;
  return d;
}

py::dict verification_result(Verification&& v)
{
  py::dict s;
  s["candidate_edges"] = v.summary.candidate_edges;
  s["true_edges"] = v.summary.true_edges;
  s["missing"] = v.summary.missing;
  s["extra"] = v.summary.extra;
  s["repeated"] = v.summary.repeated;
  s["misranked"] = v.summary.misranked;
  s["equal"] = v.summary.equal;
  s["components"] = v.summary.components;
  py::list reports;
  for(const PG::Edge_report& e : v.reports) reports.append(report_dict(e));
  py::dict r;
  r["summary"] = s;
  r["reports"] = reports;
  return r;
}

std::vector<PG::Edge> edges_of(const Index_array& a)
{
  std::vector<PG::Edge> edges(std::size_t(a.shape(0)));
  const std::int64_t* e = a.data();
  for(std::size_t k = 0; k < edges.size(); ++k) edges[k] = {std::size_t(e[2 * k]), std::size_t(e[2 * k + 1])};
  return edges;
}

std::vector<std::int64_t> labels_of(const Index_array& a) { return std::vector<std::int64_t>(a.data(), a.data() + a.size()); }

py::dict training_result(PG::Training_set_selection&& s)
{
  std::vector<std::int64_t> index, reason, round, neighbors, winning_class, winning_votes;
  for(const PG::Removed_sample& r : s.removed) {
    index.push_back(std::int64_t(r.index));
    reason.push_back(std::int64_t(r.reason));
    round.push_back(std::int64_t(r.round));
    neighbors.push_back(std::int64_t(r.neighbors));
    winning_class.push_back(std::int64_t(r.winning_class));
    winning_votes.push_back(std::int64_t(r.winning_votes));
  }
  py::dict d;
  d["kept"] = owning_array<std::int64_t>(std::move(s.kept), {py::ssize_t(s.kept.size())});
  d["removed"] = vector_array(std::move(index));
  d["reason"] = vector_array(std::move(reason));
  d["round"] = vector_array(std::move(round));
  d["neighbors"] = vector_array(std::move(neighbors));
  d["winning_class"] = vector_array(std::move(winning_class));
  d["winning_votes"] = vector_array(std::move(winning_votes));
  d["rounds"] = s.rounds;
  return d;
}

template <class T>
py::array_t<T> rows_of_three(std::vector<T>&& v)
{
  const py::ssize_t m = py::ssize_t(v.size() / 3);
  return owning_array<T>(std::move(v), {m, 3});
}

} // namespace
} // namespace pg_python

PYBIND11_MODULE(_core, m)
{
  using namespace pg_python;
  m.doc() = "The compiled part of proximity_graphs; use the functions of the proximity_graphs package.";

  static py::exception<PG::Invalid_input> library_error(m, "LibraryError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if(p) std::rethrow_exception(p);
    } catch(const PG::Invalid_input& e) {
      const py::object row = e.index() == PG::Invalid_input::npos ? py::object(py::none()) : py::object(py::int_(e.index()));
      PyErr_SetObject(library_error.ptr(), py::make_tuple(e.what(), row).ptr());
    }
  });

  m.def("tbb", [] {
#ifdef CGAL_LINKED_WITH_TBB
    return true;
#else
    return false;
#endif
  });

  m.def("graph_kinds", [] {
    py::list kinds;
    for(const PG::Graph_kind_info& g : PG::graph_kinds()) {
      py::dict d;
      d["name"] = g.name;
      d["alias"] = g.alias != nullptr ? py::object(py::str(g.alias)) : py::object(py::none());
      d["title"] = g.title;
      d["description"] = g.description;
      d["min_dimension"] = g.min_dimension;
      d["max_dimension"] = g.max_dimension;
      kinds.append(d);
    }
    return kinds;
  });

  m.def("graph", [](const py::object& coordinates, const py::object& exact, std::size_t n, std::size_t d,
                    const py::dict& options, std::size_t threads) {
    Double_array held;
    const Points p = points_of(coordinates, exact, n, d, held);
    const Graph_request q = request_of(options);
    Graph_data g = released(threads, [&] { return p.is_exact() ? build_graph_exact(p, q) : build_graph_inexact(p, q); });
    return graph_result(std::move(g));
  });

  m.def("verify", [](const py::object& coordinates, const py::object& exact, std::size_t n, std::size_t d,
                     const py::dict& options, const Index_array& candidate, std::size_t threads) {
    Double_array held;
    const Points p = points_of(coordinates, exact, n, d, held);
    const Graph_request q = request_of(options);
    const std::vector<PG::Edge> edges = edges_of(candidate);
    Verification v = released(threads, [&] { return p.is_exact() ? verify_exact(p, q, edges) : verify_inexact(p, q, edges); });
    return verification_result(std::move(v));
  });

  m.def("select_training_set", [](const Double_array& coordinates, const Index_array& labels, const std::string& rule,
                                  const py::dict& o, bool parallel, std::size_t threads) {
    Double_array held;
    const Points p = points_of(coordinates, py::none(), std::size_t(coordinates.shape(0)),
                               std::size_t(coordinates.shape(1)), held);
    Training_request q;
    q.rule = rule == "wilson" ? Training_request::Rule::wilson
             : rule == "clean" ? Training_request::Rule::clean : Training_request::Rule::edit;
    const std::string graph = o["graph"].cast<std::string>();
    const PG::Graph_kind_info* info = PG::find_graph_kind(graph);
    if(info != nullptr) q.graph.graph = info->kind;
    q.graph.neighborhood = o["neighborhood"].cast<std::string>() == "closed" ? PG::Neighborhood::closed : PG::Neighborhood::open;
    q.graph.r = o["r"].cast<std::size_t>();
    q.graph.k = o["k"].cast<std::size_t>();
    q.wilson_k = q.graph.k;
    q.fraction = o["fraction"].cast<std::string>();
    q.max_rounds = o["rounds"].cast<std::size_t>();
    q.parallel = parallel;
    const std::vector<std::int64_t> l = labels_of(labels);
    PG::Training_set_selection s = released(threads, [&] { return select_training_set(p, l, q); });
    return training_result(std::move(s));
  });

  m.def("classify", [](const Double_array& train, const Index_array& labels, const Double_array& queries, std::size_t k,
                       bool parallel, std::size_t threads) {
    Double_array held_train, held_queries;
    const Points t = points_of(train, py::none(), std::size_t(train.shape(0)), std::size_t(train.shape(1)), held_train);
    const Points q =
      points_of(queries, py::none(), std::size_t(queries.shape(0)), std::size_t(queries.shape(1)), held_queries);
    const std::vector<std::int64_t> l = labels_of(labels);
    std::vector<std::int64_t> c = released(threads, [&] { return classify(t, l, q, k, parallel); });
    return vector_array(std::move(c));
  });

  py::class_<Surface>(m, "Surface")
    .def(py::init([](const Double_array& points, const py::object& normals, const py::dict& o, std::size_t threads) {
      Double_array held;
      const Points p = points_of(points, py::none(), std::size_t(points.shape(0)), 3, held);
      Surface_settings s;
      s.kernel = o["kernel"].cast<std::string>();
      s.theta_epsilon = o["theta_epsilon"].cast<double>();
      s.distance = o["distance"].cast<std::string>();
      s.r = o["r"].cast<std::size_t>();
      s.graph = o["graph"].cast<std::string>();
      s.eta = o["eta"].cast<double>();
      s.bandwidth = o["bandwidth"].cast<double>();
      s.detect_boundary = o["detect_boundary"].cast<bool>();
      s.orient_normals = o["orient_normals"].cast<bool>();
      Double_array held_normals;
      if(!normals.is_none()) held_normals = normals.cast<Double_array>();
      const double* n = normals.is_none() ? nullptr : held_normals.data();
      return released(threads, [&] { return std::make_unique<Surface>(p, n, s); });
    }))
    .def("size", &Surface::size)
    .def("has_oriented_normals", &Surface::has_oriented_normals)
    .def("bbox", &Surface::bbox)
    .def("sampled_area", &Surface::sampled_area)
    .def("sampling_radius", [](const Surface& s) { return vector_array(s.sampling_radius()); })
    .def("spacing", [](const Surface& s) { return vector_array(s.spacing()); })
    .def("isolated", [](const Surface& s) {
      const std::vector<unsigned char> v = s.isolated();
      py::array_t<bool> a(static_cast<py::ssize_t>(v.size()));
      for(std::size_t i = 0; i < v.size(); ++i) a.mutable_data()[i] = v[i] != 0;
      return a;
    })
    .def("evaluate", [](const Surface& s, const Double_array& x, bool parallel, std::size_t threads) {
      const std::size_t m = std::size_t(x.shape(0));
      Evaluations e = released(threads, [&] { return s.evaluate(x.data(), m, parallel); });
      py::dict d;
      d["value"] = vector_array(std::move(e.value));
      d["raw_value"] = vector_array(std::move(e.raw_value));
      d["average"] = rows_of_three(std::move(e.average));
      d["normal"] = rows_of_three(std::move(e.normal));
      d["bandwidth"] = vector_array(std::move(e.bandwidth));
      d["sampling_radius"] = vector_array(std::move(e.sampling_radius));
      d["nearest_distance"] = vector_array(std::move(e.nearest_distance));
      d["support"] = vector_array(std::move(e.support));
      d["fit"] = py::cast(e.fit);
      py::array_t<bool> inside(static_cast<py::ssize_t>(m));
      for(std::size_t i = 0; i < m; ++i) inside.mutable_data()[i] = e.inside[i] != 0;
      d["inside"] = inside;
      return d;
    })
    .def("project", [](const Surface& s, const Double_array& x, std::size_t max_iterations, double tolerance,
                       bool parallel, std::size_t threads) {
      const std::size_t m = std::size_t(x.shape(0));
      Projections p = released(threads, [&] { return s.project(x.data(), m, max_iterations, tolerance, parallel); });
      py::dict d;
      d["points"] = rows_of_three(std::move(p.points));
      d["status"] = py::cast(p.status);
      d["evaluations"] = vector_array(std::move(p.evaluations));
      return d;
    })
    .def("intersect", [](const Surface& s, const Double_array& sources, const Double_array& directions,
                         double tolerance, bool parallel, std::size_t threads) {
      const std::size_t m = std::size_t(sources.shape(0));
      std::vector<double> hits =
        released(threads, [&] { return s.intersect(sources.data(), directions.data(), m, tolerance, parallel); });
      return rows_of_three(std::move(hits));
    });
}
