// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// How much editing and cleaning a training set with proximity graphs helps the 1-NN rule, on the
// bundled data sets of data/classification, with and without label noise. One line per (set, noise,
// method), `key=value` fields separated by spaces:
//
//   set=iris noise=0.10 method=clean-gabriel-f2/3 accuracy=0.953 kept=0.871 seconds=0.12
//
// accuracy is the mean over the folds of the share of the test fold that 1-NN
// (Nearest_neighbor_classifier, k = 1) trained on the selected samples classifies right; kept is
// the mean share of the training fold that the method keeps; seconds is the wall time of the method
// over all folds, selection and classification of the test folds (a graph is built once per fold
// and shared by the methods and noise levels that use it: the first of them pays for it). A method
// that cannot run on a set (the Delaunay graph in a dimension it does not support) prints
// accuracy=n/a. Then `goal` lines (per set, at 10 % noise: does the best graph method beat plain
// 1-NN by 5 points and match Wilson's editing? with the standard error of the per-fold difference
// to Wilson), `total_seconds=...`, and a Markdown table of accuracy (kept share) per method and
// set.
//
// Protocol: stratified 10-fold cross-validation (each class dealt round-robin to the folds after a
// shuffle with the printed seed); the features are z-scored with the mean and standard deviation of
// the training fold, applied to the test fold too (constant features become 0); at noise 0.10 the
// labels of 10 % of the training fold, chosen at random, are each changed to another class chosen
// uniformly; the flips are drawn once per fold and shared by every method. The test folds keep their
// true labels.
//
// Methods: 1nn (the whole training fold), wilson-k3 (Wilson's editing, k = 3), edit-delaunay,
// edit-gabriel, edit-rng (graph editing: a sample goes when all its neighbours share its class),
// clean-GRAPH-fF (graph cleaning: a sample goes when another class wins among its neighbours with at
// least the share F of them; one round, or `-stable`: repeated until a round removes nothing).
// The k-NN graph is used with k = 5: with k = 3 and F = 1/2 its cleaning would repeat wilson-k3.
// ncnK: the K nearest centroid neighbours (nearest_centroid_neighbors()) as the graph, cleaned until
// stable: K = 3 with F = 0 (another class winning marks the sample whatever its share), K = 5 with
// F = 1/2.
//
// Usage: evaluate_editing [--quick] [--set NAME]... [--max-folds K] [--data DIR] [--threads N] [--seed S]
//   --quick: 2 folds, iris and two_moons only (a smoke run)
//   --set NAME: only these sets: iris wine breast_cancer digits two_moons (default: all)
//   --max-folds K: evaluate the first K folds only (same folds and training sizes, fewer of them)
//   --data DIR: the directory of the bundled data (default: the source tree's data/)
//   --threads N: the number of threads of the parallel graph builds (default: all cores)
//   --seed S: the seed of the folds and of the label noise (default 20261214)
//
// The 2D set runs on Point_2 (so Delaunay editing uses CGAL's triangulation); the others on Point_d of
// CGAL::Epick_d, all graph builds with CGAL::Parallel_tag when TBB is available.
#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/nearest_neighbor_classifier.h>
#include <CGAL/Proximity_graphs/training_set_cleaning.h>
#include <CGAL/Proximity_graphs/training_set_editing.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include "clocks.h"
#include "table_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <thread>
#include <vector>

#ifndef PG_DATA_DIR
#define PG_DATA_DIR "data"
#endif

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Epick::Point_2 Point_2;
typedef CGAL::Epick_d<CGAL::Dynamic_dimension_tag>::Point_d Point_d;

#ifdef CGAL_LINKED_WITH_TBB
typedef CGAL::Parallel_tag Concurrency;
#else
typedef CGAL::Sequential_tag Concurrency;
#endif

namespace {

// ---------------------------------------------------------------------------------------------
// Methods

struct Method
{
  enum Kind { whole_set, wilson, edit, clean };
  std::string name;
  Kind kind = whole_set;
  PG::Training_graph graph = PG::Training_graph::gabriel;
  std::size_t k = 3;                  // of Wilson's editing and of the k-NN graph
  CGAL::Exact_rational fraction = 0;  // of cleaning
  std::size_t max_rounds = 1;         // of cleaning; 0: until stable
};

Method make_edit(const std::string& name, PG::Training_graph graph)
{
  Method m;
  m.name = name;
  m.kind = Method::edit;
  m.graph = graph;
  return m;
}

Method make_clean(const std::string& graph_name, PG::Training_graph graph, int num, int den, bool stable,
                  std::size_t k = 3)
{
  Method m;
  const std::string share = num == 0 ? "0" : std::to_string(num) + "/" + std::to_string(den);
  m.name = "clean-" + graph_name + "-f" + share + (stable ? "-stable" : "");
  m.kind = Method::clean;
  m.graph = graph;
  m.k = k;
  m.fraction = CGAL::Exact_rational(num) / CGAL::Exact_rational(den);
  m.max_rounds = stable ? 0 : 1;
  return m;
}

std::vector<Method> all_methods()
{
  typedef PG::Training_graph G;
  std::vector<Method> m(2);
  m[0].name = "1nn";
  m[1].name = "wilson-k3";
  m[1].kind = Method::wilson;
  m.push_back(make_edit("edit-delaunay", G::delaunay));
  m.push_back(make_edit("edit-gabriel", G::gabriel));
  m.push_back(make_edit("edit-rng", G::relative_neighborhood));
  for(bool stable : {false, true}) {
    m.push_back(make_clean("gabriel", G::gabriel, 1, 2, stable));
    m.push_back(make_clean("gabriel", G::gabriel, 2, 3, stable));
  }
  for(bool stable : {false, true}) m.push_back(make_clean("rng", G::relative_neighborhood, 1, 2, stable));
  m.push_back(make_clean("knn5", G::k_nearest_neighbors, 1, 2, false, 5));
  m.push_back(make_clean("ncn3", G::nearest_centroid_neighbors, 0, 1, true, 3));
  m.push_back(make_clean("ncn5", G::nearest_centroid_neighbors, 1, 2, true, 5));
  return m;
}

bool is_graph_method(const Method& m) { return m.kind == Method::edit || m.kind == Method::clean; }

template <class Point> struct Fold;

// The samples that `m` keeps of the training set of `fold` (positions, ascending).
template <class Point>
std::vector<std::size_t> select_samples(const Method& m, const Fold<Point>& fold, const std::vector<std::size_t>& labels)
{
  const std::vector<Point>& points = fold.train;
  if(m.kind == Method::whole_set) {
    std::vector<std::size_t> all(points.size());
    std::iota(all.begin(), all.end(), std::size_t(0));
    return all;
  }
  if(m.kind == Method::wilson) return PG::wilson_editing<Concurrency>(points, labels, m.k).kept;
  PG::Training_graph_options graph;
  graph.graph = m.graph;
  graph.k = m.k;
  if(m.kind == Method::edit || m.max_rounds == 1) {
    auto cached = fold.graphs.find({int(m.graph), m.k});
    if(cached == fold.graphs.end())
      cached = fold.graphs.emplace(std::make_pair(int(m.graph), m.k), PG::make_training_neighborhoods<Concurrency>(points, graph)).first;
    if(m.kind == Method::edit) return PG::edit_training_set(cached->second, labels).kept;
    return PG::clean_training_set(cached->second, labels, m.fraction).kept;
  }
  PG::Cleaning_options options;
  options.graph = graph;
  options.fraction = m.fraction;
  options.max_rounds = m.max_rounds;
  return PG::clean_training_set<Concurrency>(points, labels, options).kept;
}

// ---------------------------------------------------------------------------------------------
// Data, folds and noise

struct Data_set
{
  std::string name;
  std::size_t dimension = 0;
  std::size_t rows = 0;
  std::vector<double> features;      // row-major
  std::vector<std::size_t> classes;  // class index of each row
  std::size_t number_of_classes = 0;
};

Data_set read_data_set(const std::string& name, const std::string& path)
{
  const pg_cli::Labelled_table t = pg_cli::read_training_table(path);
  Data_set s;
  s.name = name;
  s.dimension = t.dimension;
  s.rows = t.rows;
  s.features = t.features;
  const std::vector<std::string> labels = pg_cli::distinct_labels(t);
  s.number_of_classes = labels.size();
  for(const std::string& l : t.labels)
    s.classes.push_back(std::size_t(std::lower_bound(labels.begin(), labels.end(), l) - labels.begin()));
  return s;
}

// The fold of each row: every class shuffled, then dealt round-robin, so that each fold holds its
// share of each class; the deal continues across classes so that the folds differ by one row at most.
std::vector<std::size_t> stratified_folds(const Data_set& s, std::size_t folds, std::mt19937_64& rng)
{
  std::vector<std::size_t> fold_of(s.rows);
  std::size_t next = 0;
  for(std::size_t c = 0; c < s.number_of_classes; ++c) {
    std::vector<std::size_t> members;
    for(std::size_t i = 0; i < s.rows; ++i)
      if(s.classes[i] == c) members.push_back(i);
    std::shuffle(members.begin(), members.end(), rng);
    for(std::size_t i : members) fold_of[i] = next++ % folds;
  }
  return fold_of;
}

// z-scores: the mean and standard deviation of each feature over `rows`; 0 deviation for constant ones.
struct Standardization
{
  std::vector<double> mean, deviation;

  double apply(std::size_t k, double x) const { return deviation[k] > 0 ? (x - mean[k]) / deviation[k] : 0.0; }
};

Standardization standardization_of(const Data_set& s, const std::vector<std::size_t>& rows)
{
  const std::size_t d = s.dimension;
  Standardization z;
  z.mean.assign(d, 0.0);
  z.deviation.assign(d, 0.0);
  for(std::size_t i : rows)
    for(std::size_t k = 0; k < d; ++k) z.mean[k] += s.features[i * d + k];
  for(double& m : z.mean) m /= double(rows.size());
  for(std::size_t i : rows)
    for(std::size_t k = 0; k < d; ++k) {
      const double t = s.features[i * d + k] - z.mean[k];
      z.deviation[k] += t * t;
    }
  for(double& v : z.deviation) v = std::sqrt(v / double(rows.size()));
  return z;
}

template <class Point> Point make_point(const std::vector<double>& x);
template <> Point_2 make_point<Point_2>(const std::vector<double>& x) { return Point_2(x[0], x[1]); }
template <> Point_d make_point<Point_d>(const std::vector<double>& x) { return Point_d(int(x.size()), x.begin(), x.end()); }

template <class Point>
std::vector<Point> standardized_points(const Data_set& s, const std::vector<std::size_t>& rows, const Standardization& z)
{
  std::vector<Point> points;
  points.reserve(rows.size());
  std::vector<double> x(s.dimension);
  for(std::size_t i : rows) {
    for(std::size_t k = 0; k < s.dimension; ++k) x[k] = z.apply(k, s.features[i * s.dimension + k]);
    points.push_back(make_point<Point>(x));
  }
  return points;
}

// `labels` with the share `noise` of them (rounded) changed, each to another class chosen uniformly.
std::vector<std::size_t> with_label_noise(std::vector<std::size_t> labels, double noise, std::size_t classes,
                                          std::mt19937_64& rng)
{
  std::vector<std::size_t> order(labels.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::shuffle(order.begin(), order.end(), rng);
  const std::size_t flips = std::size_t(std::lround(noise * double(labels.size())));
  std::uniform_int_distribution<std::size_t> shift(1, classes - 1);
  for(std::size_t j = 0; j < flips; ++j) labels[order[j]] = (labels[order[j]] + shift(rng)) % classes;
  return labels;
}

std::uint64_t name_hash(const std::string& s)
{
  std::uint64_t h = 1469598103934665603ull; // FNV-1a: a stable seed offset per set
  for(unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// ---------------------------------------------------------------------------------------------
// Evaluation

struct Score
{
  bool available = true;
  double accuracy = 0, kept = 0, seconds = 0;
  std::vector<double> fold_accuracy; // per fold, for paired comparisons
};

// One fold, prepared for every method: the standardized training and test points and the labels.
template <class Point>
struct Fold
{
  std::vector<Point> train, test;
  std::vector<std::size_t> train_labels, test_labels;
  // The training graphs, built once per fold for every method and noise level that uses them.
  mutable std::map<std::pair<int, std::size_t>, PG::Training_neighborhoods> graphs;
};

template <class Point>
Fold<Point> make_fold(const Data_set& s, const std::vector<std::size_t>& fold_of, std::size_t f)
{
  std::vector<std::size_t> train_rows, test_rows;
  for(std::size_t i = 0; i < s.rows; ++i) (fold_of[i] == f ? test_rows : train_rows).push_back(i);
  const Standardization z = standardization_of(s, train_rows);
  Fold<Point> fold;
  fold.train = standardized_points<Point>(s, train_rows, z);
  fold.test = standardized_points<Point>(s, test_rows, z);
  for(std::size_t i : train_rows) fold.train_labels.push_back(s.classes[i]);
  for(std::size_t i : test_rows) fold.test_labels.push_back(s.classes[i]);
  return fold;
}

// Selection by `m`, then 1-NN of the test points; adds the accuracy and kept share to `score`.
template <class Point>
void run_fold(const Method& m, const Fold<Point>& fold, const std::vector<std::size_t>& labels, Score& score)
{
  const double start = now();
  const std::vector<std::size_t> kept = select_samples(m, fold, labels);
  std::size_t right = 0;
  if(!kept.empty()) {
    std::vector<Point> points;
    std::vector<std::size_t> kept_labels;
    for(std::size_t i : kept) {
      points.push_back(fold.train[i]);
      kept_labels.push_back(labels[i]);
    }
    const PG::Nearest_neighbor_classifier<Point, std::size_t> classifier(points, kept_labels);
    const std::vector<std::size_t> decision = classifier.template classify_all<Concurrency>(fold.test, 1);
    for(std::size_t i = 0; i < decision.size(); ++i) right += decision[i] == fold.test_labels[i] ? 1 : 0;
  } // an empty selection classifies nothing right
  score.seconds += now() - start;
  score.accuracy += double(right) / double(fold.test.size());
  score.fold_accuracy.push_back(double(right) / double(fold.test.size()));
  score.kept += double(kept.size()) / double(fold.train.size());
}

struct Run_options
{
  std::size_t folds = 10;
  std::size_t folds_run = 10; // the first ones only, when the whole run is too slow
  std::uint64_t seed = 20261214;
  std::vector<double> noises = {0.0, 0.10};
};

// scores[noise][method] of one set.
typedef std::vector<std::vector<Score>> Set_scores;

template <class Point>
Set_scores evaluate_set(const Data_set& s, const std::vector<Method>& methods, const Run_options& options)
{
  std::mt19937_64 fold_rng(options.seed ^ name_hash(s.name));
  const std::vector<std::size_t> fold_of = stratified_folds(s, options.folds, fold_rng);
  Set_scores scores(options.noises.size(), std::vector<Score>(methods.size()));
  const double start = now();
  for(std::size_t f = 0; f < options.folds_run; ++f) {
    const Fold<Point> fold = make_fold<Point>(s, fold_of, f);
    for(std::size_t n = 0; n < options.noises.size(); ++n) {
      std::mt19937_64 noise_rng(options.seed ^ name_hash(s.name) ^ (0x9e3779b97f4a7c15ull * (f + 1)) ^ (n << 56));
      const std::vector<std::size_t> labels =
        with_label_noise(fold.train_labels, options.noises[n], s.number_of_classes, noise_rng);
      for(std::size_t m = 0; m < methods.size(); ++m) {
        Score& score = scores[n][m];
        if(!score.available) continue;
        try {
          run_fold(methods[m], fold, labels, score);
        } catch(const PG::Invalid_input& e) { // e.g. the Delaunay graph beyond the dimensions it supports
          score.available = false;
          std::fprintf(stderr, "set=%s method=%s not available: %s\n", s.name.c_str(), methods[m].name.c_str(), e.what());
        }
      }
    }
    std::fprintf(stderr, "progress set=%s fold=%zu/%zu seconds=%.1f\n", s.name.c_str(), f + 1, options.folds_run, now() - start);
  }
  for(auto& row : scores)
    for(Score& score : row) {
      score.accuracy /= double(options.folds_run);
      score.kept /= double(options.folds_run);
    }
  return scores;
}

void print_scores(const std::string& set, const std::vector<Method>& methods, const Run_options& options,
                  const Set_scores& scores)
{
  for(std::size_t n = 0; n < options.noises.size(); ++n)
    for(std::size_t m = 0; m < methods.size(); ++m) {
      const Score& s = scores[n][m];
      std::printf("set=%s noise=%.2f method=%s ", set.c_str(), options.noises[n], methods[m].name.c_str());
      if(s.available) std::printf("accuracy=%.3f kept=%.3f seconds=%.3f\n", s.accuracy, s.kept, s.seconds);
      else std::printf("accuracy=n/a kept=n/a seconds=n/a\n");
    }
  std::fflush(stdout);
}

std::size_t method_index(const std::vector<Method>& methods, const std::string& name)
{
  for(std::size_t m = 0; m < methods.size(); ++m)
    if(methods[m].name == name) return m;
  return methods.size();
}

bool uses_neighbor_lists(const Method& m)
{
  return m.graph == PG::Training_graph::k_nearest_neighbors || m.graph == PG::Training_graph::nearest_centroid_neighbors;
}

// The goal at the highest noise level: the best graph method beats 1-NN by at least 5
// accuracy points and matches or beats Wilson's editing. Checked twice: over the geometric graphs
// (Delaunay, Gabriel, RNG) and over all graph methods, the neighbour lists included (the k nearest
// neighbours, whose cleaning is close to Wilson's editing with that k, and the k nearest centroid
// neighbours).
void print_goal(const std::string& set, const std::vector<Method>& methods, const Run_options& options,
                const Set_scores& scores)
{
  const std::vector<Score>& at = scores.back();
  const Score& wilson_score = at[method_index(methods, "wilson-k3")];
  const double plain = at[method_index(methods, "1nn")].accuracy, wilson = wilson_score.accuracy;
  for(bool with_lists : {false, true}) {
    std::size_t best = methods.size();
    for(std::size_t m = 0; m < methods.size(); ++m)
      if(is_graph_method(methods[m]) && (with_lists || !uses_neighbor_lists(methods[m])) && at[m].available &&
         (best == methods.size() || at[m].accuracy > at[best].accuracy))
        best = m;
    const double gain = at[best].accuracy - plain, margin = 1e-9; // the accuracies are means of exact fractions
    const bool holds = gain >= 0.05 - margin && at[best].accuracy >= wilson - margin;
    // The standard error of the mean per-fold difference to Wilson's editing (same folds, same flips).
    const std::vector<double>& a = at[best].fold_accuracy;
    const std::vector<double>& w = wilson_score.fold_accuracy;
    double sum = 0, squares = 0;
    for(std::size_t f = 0; f < a.size(); ++f) sum += a[f] - w[f];
    const double mean = sum / double(a.size());
    for(std::size_t f = 0; f < a.size(); ++f) squares += (a[f] - w[f] - mean) * (a[f] - w[f] - mean);
    const double error = a.size() > 1 ? std::sqrt(squares / double(a.size() - 1) / double(a.size())) : 0.0;
    std::printf("goal set=%s noise=%.2f graphs=%s best=%s accuracy=%.3f plain=%.3f wilson=%.3f gain=%+.3f "
                "vs_wilson=%+.3f vs_wilson_standard_error=%.3f holds=%s\n",
                set.c_str(), options.noises.back(), with_lists ? "all" : "geometric", methods[best].name.c_str(),
                at[best].accuracy, plain, wilson, gain, at[best].accuracy - wilson, error, holds ? "yes" : "no");
  }
}

// Delaunay editing leaves the 1-NN decision unchanged everywhere, so its accuracy must be 1-NN's.
void print_delaunay_check(const std::string& set, const std::vector<Method>& methods, const Run_options& options,
                          const Set_scores& scores)
{
  const std::size_t plain = method_index(methods, "1nn"), delaunay = method_index(methods, "edit-delaunay");
  for(std::size_t n = 0; n < options.noises.size(); ++n) {
    const Score &a = scores[n][plain], &b = scores[n][delaunay];
    std::printf("check=delaunay_editing_keeps_1nn_accuracy set=%s noise=%.2f result=%s\n", set.c_str(),
                options.noises[n], !b.available ? "n/a" : a.accuracy == b.accuracy ? "ok" : "DIFFERENT");
  }
}

// Accuracy in % and the kept share in % per method (rows) and set x noise (columns); the best
// accuracy of each column in bold.
void print_markdown(const std::vector<std::string>& sets, const std::vector<Method>& methods, const Run_options& options,
                    const std::vector<Set_scores>& scores)
{
  std::printf("\n| method |");
  for(const std::string& s : sets)
    for(double noise : options.noises) std::printf(" %s %.0f %% |", s.c_str(), 100 * noise);
  std::printf("\n|---|");
  for(std::size_t c = 0; c < sets.size() * options.noises.size(); ++c) std::printf("---|");
  std::printf("\n");
  for(std::size_t m = 0; m < methods.size(); ++m) {
    std::printf("| %s |", methods[m].name.c_str());
    for(std::size_t s = 0; s < sets.size(); ++s)
      for(std::size_t n = 0; n < options.noises.size(); ++n) {
        const Score& x = scores[s][n][m];
        if(!x.available) { std::printf(" n/a |"); continue; }
        double best = 0;
        for(const Score& y : scores[s][n]) best = y.available ? (std::max)(best, y.accuracy) : best;
        const char* bold = x.accuracy >= best - 1e-12 ? "**" : "";
        std::printf(" %s%.1f%s (%.0f %%) |", bold, 100 * x.accuracy, bold, 100 * x.kept);
      }
    std::printf("\n");
  }
  std::printf("\nCells: mean test accuracy in %% (mean share of the training fold kept); %zu-fold stratified "
              "cross-validation, seed %llu",
              options.folds, static_cast<unsigned long long>(options.seed));
  if(options.folds_run < options.folds) std::printf(", the first %zu folds only", options.folds_run);
  std::printf("; the best accuracy of each column in bold.\n");
}

struct Set_file
{
  const char* name;
  const char* file; // relative to the data directory
};

int usage(const char* program)
{
  std::fprintf(stderr, "usage: %s [--quick] [--set NAME]... [--max-folds K] [--data DIR] [--threads N] [--seed S]\n",
               program);
  return 2;
}

} // namespace

int main(int argc, char** argv)
{
  std::string data = PG_DATA_DIR;
  bool quick = false;
  int threads = int(std::max(1u, std::thread::hardware_concurrency()));
  Run_options options;
  std::vector<std::string> chosen;
  std::size_t max_folds = 0;
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--quick")) quick = true;
    else if(!std::strcmp(argv[i], "--set") && i + 1 < argc) chosen.push_back(argv[++i]);
    else if(!std::strcmp(argv[i], "--max-folds") && i + 1 < argc && std::atoi(argv[i + 1]) > 0)
      max_folds = std::size_t(std::atoi(argv[++i]));
    else if(!std::strcmp(argv[i], "--data") && i + 1 < argc) data = argv[++i];
    else if(!std::strcmp(argv[i], "--threads") && i + 1 < argc && std::atoi(argv[i + 1]) > 0) threads = std::atoi(argv[++i]);
    else if(!std::strcmp(argv[i], "--seed") && i + 1 < argc) options.seed = std::strtoull(argv[++i], nullptr, 10);
    else return usage(argv[0]);
  }
  const std::vector<Set_file> all_sets = {{"iris", "classification/iris.csv"},
                                          {"wine", "classification/wine.csv"},
                                          {"breast_cancer", "classification/breast_cancer_wisconsin.csv"},
                                          {"digits", "classification/digits_8x8.csv"},
                                          {"two_moons", "classification/two_moons_2d.csv"}};
  if(quick && chosen.empty()) chosen = {"iris", "two_moons"};
  std::vector<Set_file> sets;
  for(const Set_file& s : all_sets)
    if(chosen.empty() || std::find(chosen.begin(), chosen.end(), s.name) != chosen.end()) sets.push_back(s);
  if(sets.size() < std::max<std::size_t>(chosen.size(), 1)) return usage(argv[0]);
  if(quick) options.folds = 2;
  options.folds_run = max_folds > 0 ? (std::min)(max_folds, options.folds) : options.folds;
#ifdef CGAL_LINKED_WITH_TBB
  const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
#else
  threads = 1;
#endif
  std::printf("seed=%llu folds=%zu folds_run=%zu threads=%d data=%s\n", static_cast<unsigned long long>(options.seed),
              options.folds, options.folds_run, threads, data.c_str());
  const std::vector<Method> methods = all_methods();
  const double start = now(), cpu_start = cpu_now();
  std::vector<std::string> names;
  std::vector<Set_scores> scores;
  for(const Set_file& f : sets) {
    Data_set s;
    try {
      s = read_data_set(f.name, data + "/" + f.file);
    } catch(const std::exception& e) {
      std::fprintf(stderr, "cannot read %s: %s\n", f.file, e.what());
      return 1;
    }
    const double set_start = now();
    Set_scores result = s.dimension == 2 ? evaluate_set<Point_2>(s, methods, options)
                                         : evaluate_set<Point_d>(s, methods, options);
    print_scores(s.name, methods, options, result);
    std::printf("set=%s n=%zu d=%zu classes=%zu folds_run=%zu seconds=%.2f\n", s.name.c_str(), s.rows, s.dimension,
                s.number_of_classes, options.folds_run, now() - set_start);
    names.push_back(s.name);
    scores.push_back(std::move(result));
  }
  for(std::size_t s = 0; s < names.size(); ++s) print_delaunay_check(names[s], methods, options, scores[s]);
  for(std::size_t s = 0; s < names.size(); ++s) print_goal(names[s], methods, options, scores[s]);
  std::printf("total_seconds=%.2f cpu_seconds=%.2f\n", now() - start, cpu_now() - cpu_start);
  print_markdown(names, methods, options, scores);
  return 0;
}
