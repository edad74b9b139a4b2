// Property tests of the nearest-neighbour classifier, proximity-graph editing, cleaning and
// Wilson's editing against the exact brute-force oracle (test/oracle/classification_oracle.h) in
// 2D, 3D (Epick points) and 5D (Epick_d), Delaunay editing keeping the 1-NN decision included, on the degenerate families of test/generators
// (grids, co-circular and co-spherical points, duplicates, collinear sets, 1-ulp perturbations,
// huge and tiny coordinates) with random and spatially coherent labels.
//
// Tags: [2d], [3d], [5d]; each input prints a rerun line when it fails.

#include "property_test_support.h"

#include "generators/point_generators.h"
#include "oracle/classification_oracle.h"
#include "oracle/delaunay_oracle_dd.h"
#include "oracle/exact_oracle.h"
#include "oracle/influence_oracle.h"

#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/nearest_neighbor_classifier.h>
#include <CGAL/Proximity_graphs/training_set_cleaning.h>
#include <CGAL/Proximity_graphs/training_set_editing.h>

#include <array>
#include <cmath>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace pt = pg_property_test;
namespace CO = pg_classification_oracle;
namespace PG = CGAL::Proximity_graphs;

namespace {

template <std::size_t D> using Array = std::array<double, D>;
template <std::size_t D> using Arrays = std::vector<Array<D>>;

template <std::size_t D> struct Library_point
{
  typedef typename CGAL::Epick_d<CGAL::Dimension_tag<int(D)>>::Point_d type;
  static type make(const Array<D>& a) { return type(int(D), a.begin(), a.end()); }
};
template <> struct Library_point<2>
{
  typedef CGAL::Epick::Point_2 type;
  static type make(const Array<2>& a) { return type(a[0], a[1]); }
};
template <> struct Library_point<3>
{
  typedef CGAL::Epick::Point_3 type;
  static type make(const Array<3>& a) { return type(a[0], a[1], a[2]); }
};

template <std::size_t D>
std::vector<typename Library_point<D>::type> library_points(const Arrays<D>& a)
{
  std::vector<typename Library_point<D>::type> out;
  for (const auto& p : a) out.push_back(Library_point<D>::make(p));
  return out;
}

// 5D inputs: uniform, lattice subsets, duplicates, points on a line, scaled copies.
Arrays<5> inputs_5(std::mt19937_64& e)
{
  const std::size_t n = pg_gen::small_size(e, 2, 14);
  Arrays<5> p;
  const int family = int(pg_gen::random_int(e, 0, 4));
  for (std::size_t i = 0; i < n; ++i) {
    Array<5> x{};
    for (std::size_t k = 0; k < 5; ++k)
      x[k] = family == 0 ? pg_gen::random_real(e, -1, 1) : double(pg_gen::random_int(e, 0, 2));
    if (family == 2) for (std::size_t k = 1; k < 5; ++k) x[k] = x[0] * double(k); // collinear lattice
    p.push_back(x);
  }
  if (family == 3) p = pg_gen::with_duplicates(e, p, pg_gen::small_size(e, 1, 4));
  if (family == 4) p = pg_gen::scaled(p, pg_gen::coin(e) ? 400 : -400);
  return p;
}

template <std::size_t D>
pg_gen::Named_points<D> make_input(std::size_t index)
{
  if constexpr (D == 5) {
    std::seed_seq seq{std::uint32_t(pt::seed()), std::uint32_t(pt::seed() >> 32), std::uint32_t(index), 5u};
    std::mt19937_64 e(seq);
    return {"5d-mixed", inputs_5(e)};
  } else {
    return pg_gen::generate<D>(pt::seed(), index);
  }
}

// Labels: random among 2 or 3 classes, or by the side of a hyperplane (coherent classes, ties on
// lattice inputs).
template <std::size_t D>
std::vector<int> make_labels(const Arrays<D>& p, std::mt19937_64& e)
{
  std::vector<int> labels;
  const bool spatial = pg_gen::coin(e);
  const int classes = int(pg_gen::random_int(e, 2, 3));
  Array<D> w;
  for (auto& x : w) x = double(pg_gen::random_int(e, -2, 2));
  for (const auto& x : p) {
    if (!spatial) { labels.push_back(int(pg_gen::random_int(e, 0, classes - 1)) * 7 - 3); continue; }
    double s = 0;
    for (std::size_t k = 0; k < D; ++k) s += w[k] * x[k];
    labels.push_back(s > 0 ? 1 : (s < 0 ? -1 : 5));
  }
  return labels;
}

std::vector<std::size_t> class_indices(const std::vector<int>& labels)
{
  std::set<int> s(labels.begin(), labels.end());
  std::vector<int> sorted(s.begin(), s.end());
  std::vector<std::size_t> c;
  for (int l : labels) c.push_back(std::size_t(std::lower_bound(sorted.begin(), sorted.end(), l) - sorted.begin()));
  return c;
}

// Query points: the samples, midpoints of pairs (on bisectors: ties), random points of the box,
// and rounded ones.
template <std::size_t D>
Arrays<D> make_queries(const Arrays<D>& p, std::mt19937_64& e)
{
  Arrays<D> q(p);
  for (std::size_t t = 0; t < 12 && !p.empty(); ++t) {
    const auto& a = p[std::size_t(pg_gen::random_int(e, 0, (long long)p.size() - 1))];
    const auto& b = p[std::size_t(pg_gen::random_int(e, 0, (long long)p.size() - 1))];
    Array<D> m, r, g;
    for (std::size_t k = 0; k < D; ++k) {
      m[k] = a[k] / 2 + b[k] / 2;
      r[k] = a[k] + (b[k] - a[k]) * pg_gen::random_real(e, -0.5, 1.5);
      g[k] = std::round(r[k] * 2) / 2;
    }
    q.push_back(m);
    q.push_back(r);
    q.push_back(g);
  }
  return q;
}

// The oracle's neighbourhoods for a graph choice, on the samples `subset` of `all`.
template <std::size_t D>
CO::Neighbors oracle_neighbors(const Arrays<D>& all, const std::vector<std::size_t>& subset,
                               const PG::Training_graph_options& o)
{
  Arrays<D> pts;
  for (std::size_t i : subset) pts.push_back(all[i]);
  const CO::Points q = pg_influence_oracle::to_points(pts);
  const bool closed = o.neighborhood == PG::Neighborhood::closed;
  switch (o.graph) {
  case PG::Training_graph::delaunay:
    if constexpr (D <= 3) return CO::expand(q, pg_oracle::delaunay_graph(pts), true);
    else return CO::expand(q, pg_delaunay_oracle::delaunay_graph(pts), true); // exact LP: faster in dD
  case PG::Training_graph::gabriel: return CO::expand(q, pg_oracle::gabriel(pts, closed), true);
  case PG::Training_graph::relative_neighborhood: return CO::expand(q, pg_oracle::rng(pts, closed), true);
  case PG::Training_graph::sphere_of_influence:
    return CO::expand(q, pg_influence_oracle::Influence_oracle(pts).sphere_of_influence_graph(o.r, false), true);
  case PG::Training_graph::k_nearest_neighbors:
  case PG::Training_graph::nearest_centroid_neighbors: {
    const pg_influence_oracle::Influence_oracle io(pts);
    const auto rows = o.graph == PG::Training_graph::k_nearest_neighbors ? io.k_nearest_neighbors(o.k)
                                                                          : io.nearest_centroid_neighbors(o.k);
    CO::Edges directed;
    for (std::size_t rep : io.representatives())
      for (std::size_t j : rows[rep]) directed.emplace_back(rep, j);
    return CO::expand(q, directed, false);
  }
  }
  return {};
}

std::string graph_name(const PG::Training_graph_options& o)
{
  std::ostringstream os;
  os << PG::graph_kind_info(o.graph).name << (o.neighborhood == PG::Neighborhood::closed ? "-closed" : "") << " r=" << o.r
     << " k=" << o.k;
  return os.str();
}

std::vector<PG::Training_graph_options> graph_choices(std::size_t dimension)
{
  std::vector<PG::Training_graph_options> g;
  PG::Training_graph_options o;
  if (dimension <= 6) { o.graph = PG::Training_graph::delaunay; g.push_back(o); }
  o.graph = PG::Training_graph::gabriel; g.push_back(o);
  o.neighborhood = PG::Neighborhood::closed; g.push_back(o);
  o.neighborhood = PG::Neighborhood::open;
  o.graph = PG::Training_graph::relative_neighborhood; g.push_back(o);
  o.graph = PG::Training_graph::sphere_of_influence; o.r = 1; g.push_back(o);
  o.r = 2; g.push_back(o);
  o.graph = PG::Training_graph::k_nearest_neighbors; o.k = 1; g.push_back(o);
  o.k = 3; g.push_back(o);
  o.graph = PG::Training_graph::nearest_centroid_neighbors; g.push_back(o);
  o.k = 5; g.push_back(o);
  return g;
}

std::vector<std::size_t> removed_indices(const PG::Training_set_selection& s)
{
  std::vector<std::size_t> r;
  for (const auto& x : s.removed) r.push_back(x.index);
  return r;
}

// Everything on one input; returns the problems found.
template <std::size_t D>
std::vector<std::string> check_input(const Arrays<D>& pts, std::mt19937_64& e)
{
  typedef typename Library_point<D>::type Point;
  std::vector<std::string> problems;
  const auto fail = [&](const std::string& what) { problems.push_back(what); };
  const std::vector<Point> lib = library_points(pts);
  const std::vector<int> labels = make_labels<D>(pts, e);
  const std::vector<std::size_t> cls = class_indices(labels);
  const CO::Points q = pg_influence_oracle::to_points(pts);
  const std::size_t n = pts.size();
  const std::size_t classes = std::set<int>(labels.begin(), labels.end()).size();
  if (n == 0) {
    try { PG::Nearest_neighbor_classifier<Point, int> c(lib, labels); fail("empty training set accepted"); }
    catch (const PG::Invalid_input&) {}
    return problems;
  }

  // The k-NN rule.
  const PG::Nearest_neighbor_classifier<Point, int> classifier(lib, labels);
  const Arrays<D> queries = make_queries<D>(pts, e);
  for (std::size_t k = 1; k <= std::min<std::size_t>(n, 4); ++k)
    for (std::size_t j = 0; j < queries.size(); ++j) {
      const auto expected = CO::nearest(q, pg_influence_oracle::to_points(Arrays<D>{queries[j]})[0], k);
      const auto got = classifier.nearest_samples(Library_point<D>::make(queries[j]), k);
      if (got != expected) fail("nearest_samples k=" + std::to_string(k) + " query " + std::to_string(j));
      if (classifier.classify_index(Library_point<D>::make(queries[j]), k) != CO::vote(expected, cls))
        fail("classify k=" + std::to_string(k) + " query " + std::to_string(j));
    }
  {
    std::vector<Point> lq = library_points(queries);
    const auto all = classifier.template classify_all<CGAL::Parallel_tag>(lq, 1);
    for (std::size_t j = 0; j < queries.size(); ++j)
      if (all[j] != classifier.classify(lq[j])) fail("classify_all differs from classify at query " + std::to_string(j));
  }

  if (classes < 2) {
    try { PG::edit_training_set(lib, labels); fail("editing accepted a single class"); }
    catch (const PG::Invalid_input&) {}
    try { PG::clean_training_set(lib, labels); fail("cleaning accepted a single class"); }
    catch (const PG::Invalid_input&) {}
    return problems;
  }

  // Editing with every graph.
  std::vector<std::size_t> everything(n);
  for (std::size_t i = 0; i < n; ++i) everything[i] = i;
  for (const auto& o : graph_choices(D)) {
    CO::Neighbors nb;
    bool oracle_failed = false;
    try { nb = oracle_neighbors<D>(pts, everything, o); } catch (...) { oracle_failed = true; }
    try {
      const PG::Training_set_selection s = PG::edit_training_set<CGAL::Parallel_tag>(lib, labels, o);
      if (oracle_failed) { fail("edit " + graph_name(o) + ": built a graph the oracle cannot"); continue; }
      if (s.kept != CO::edit(nb, cls)) fail("edit " + graph_name(o) + ": kept set differs");
      std::vector<std::size_t> all(s.kept);
      for (const auto& r : s.removed) {
        all.push_back(r.index);
        if (r.reason != PG::Removal_reason::neighbors_share_class || r.winning_class != cls[r.index] ||
            r.neighbors != nb[r.index].size())
          fail("edit " + graph_name(o) + ": wrong evidence for sample " + std::to_string(r.index));
      }
      std::sort(all.begin(), all.end());
      if (all != everything) fail("edit " + graph_name(o) + ": kept and removed do not partition the samples");
      // Delaunay editing keeps the 1-NN decision everywhere.
      if (o.graph == PG::Training_graph::delaunay) {
        std::vector<Point> kept_points;
        std::vector<int> kept_labels;
        CO::Points kept_q;
        std::vector<std::size_t> kept_cls;
        for (std::size_t i : s.kept) {
          kept_points.push_back(lib[i]);
          kept_labels.push_back(labels[i]);
          kept_q.push_back(q[i]);
          kept_cls.push_back(cls[i]);
        }
        const PG::Nearest_neighbor_classifier<Point, int> edited(kept_points, kept_labels);
        for (std::size_t j = 0; j < queries.size(); ++j) {
          const Point x = Library_point<D>::make(queries[j]);
          const auto xq = pg_influence_oracle::to_points(Arrays<D>{queries[j]})[0];
          if (edited.classify(x) != classifier.classify(x))
            fail("Delaunay editing changed the 1-NN decision at query " + std::to_string(j));
          if (kept_cls[CO::nearest(kept_q, xq, 1)[0]] != CO::vote(CO::nearest(q, xq, 1), cls))
            fail("oracle: Delaunay editing changed the 1-NN decision at query " + std::to_string(j));
        }
      }
    } catch (const PG::Invalid_input& x) {
      if (!oracle_failed) fail("edit " + graph_name(o) + " threw: " + x.what());
    }
  }

  // Cleaning: four graphs, three fractions, one round or until stable.
  for (const auto& o : graph_choices(D)) {
    if (o.graph != PG::Training_graph::gabriel && o.graph != PG::Training_graph::k_nearest_neighbors &&
        o.graph != PG::Training_graph::sphere_of_influence && o.graph != PG::Training_graph::nearest_centroid_neighbors)
      continue;
    for (const CO::Q f : {CO::Q(0), CO::Q(1, 2), CO::Q(2, 3)})
      for (std::size_t rounds : {std::size_t(1), std::size_t(0)}) {
        PG::Cleaning_options co;
        co.graph = o;
        co.fraction = CGAL::Exact_rational(f.get_num().get_si(), f.get_den().get_si());
        co.max_rounds = rounds;
        const std::string what = "clean " + graph_name(o) + " f=" + f.get_str() + " rounds=" + std::to_string(rounds);
        CO::Cleaning expected;
        bool oracle_failed = false;
        try {
          expected = CO::clean(n, cls, f, rounds, [&](const std::vector<std::size_t>& subset) {
            return oracle_neighbors<D>(pts, subset, o);
          });
        } catch (...) { oracle_failed = true; }
        try {
          const PG::Training_set_selection s = PG::clean_training_set(lib, labels, co);
          if (oracle_failed) { fail(what + ": built a graph the oracle cannot"); continue; }
          if (s.kept != expected.kept) fail(what + ": kept set differs");
          if (s.rounds != expected.rounds) fail(what + ": " + std::to_string(s.rounds) + " rounds, oracle " +
                                                std::to_string(expected.rounds));
          for (const auto& r : s.removed)
            if (r.round != expected.round_of[r.index] || r.reason != PG::Removal_reason::outvoted_by_neighbors ||
                r.winning_class == cls[r.index])
              fail(what + ": wrong evidence for sample " + std::to_string(r.index));
        } catch (const PG::Invalid_input& x) {
          if (!oracle_failed) fail(what + " threw: " + x.what());
        }
      }
  }

  // Wilson's editing.
  for (std::size_t k = 1; k < std::min<std::size_t>(n, 5); k += 2) {
    const PG::Training_set_selection s = PG::wilson_editing<CGAL::Parallel_tag>(lib, labels, k);
    if (s.kept != CO::wilson(q, cls, k)) fail("Wilson k=" + std::to_string(k) + ": kept set differs");
    for (const auto& r : s.removed)
      if (r.reason != PG::Removal_reason::misclassified_by_nearest || r.winning_class == cls[r.index])
        fail("Wilson k=" + std::to_string(k) + ": wrong evidence for sample " + std::to_string(r.index));
  }
  return problems;
}

template <std::size_t D>
std::size_t sweep(std::size_t count)
{
  std::size_t failures = 0;
  for (std::size_t index = pt::first_input(); index < pt::first_input() + count; ++index) {
    const pg_gen::Named_points<D> in = make_input<D>(index);
    std::seed_seq seq{std::uint32_t(pt::seed()), std::uint32_t(index), std::uint32_t(D), 77u};
    std::mt19937_64 e(seq);
    const std::vector<std::string> problems = check_input<D>(in.points, e);
    if (problems.empty()) continue;
    ++failures;
    if (failures <= 5) {
      std::cout << pt::describe<D>(pt::seed(), index, in);
      for (std::size_t p = 0; p < problems.size() && p < 10; ++p) std::cout << "  " << problems[p] << '\n';
    }
  }
  return failures;
}

// Bad input to the classifier.
template <std::size_t D>
void check_errors()
{
  typedef typename Library_point<D>::type Point;
  Arrays<D> a(3);
  for (std::size_t i = 0; i < 3; ++i) a[i][0] = double(i);
  const std::vector<Point> p = library_points(a);
  CHECK_THROWS_AS((PG::Nearest_neighbor_classifier<Point, int>(p, std::vector<int>{1, 2})), PG::Invalid_input);
  const PG::Nearest_neighbor_classifier<Point, int> c(p, std::vector<int>{1, 2, 2});
  CHECK_THROWS_AS(c.nearest_samples(p[0], 0), PG::Invalid_input);
  CHECK_THROWS_AS(c.nearest_samples(p[0], 4), PG::Invalid_input);
  CHECK_THROWS_AS(c.nearest_other_samples(0, 3), PG::Invalid_input);
  Array<D> bad{};
  bad[0] = std::nan("");
  CHECK_THROWS_AS(c.classify(Library_point<D>::make(bad)), PG::Invalid_input);
  CHECK(c.classify(p[0], 3) == 2); // two of the three vote 2
  CHECK(c.classify(p[1], 2) == 2); // tie 1:1, the nearest (sample 1) decides
  CHECK_THROWS_AS(PG::wilson_editing(p, std::vector<int>{1, 2, 2}, 3), PG::Invalid_input);
  CHECK_THROWS_AS(PG::edit_training_set(p, std::vector<int>{1, 1, 1}), PG::Invalid_input);
  PG::Cleaning_options o;
  o.fraction = CGAL::Exact_rational(3, 2);
  CHECK_THROWS_AS(PG::clean_training_set(p, std::vector<int>{1, 2, 2}, o), PG::Invalid_input);
}

} // namespace

TEST_CASE("2D: classification, editing and cleaning equal the oracle", "[2d]")
{
  CHECK(sweep<2>(pt::inputs(700)) == 0);
  check_errors<2>();
}
TEST_CASE("3D: classification, editing and cleaning equal the oracle", "[3d]")
{
  CHECK(sweep<3>(pt::inputs(500)) == 0);
  check_errors<3>();
}
TEST_CASE("5D: classification, editing and cleaning equal the oracle", "[5d]")
{
  CHECK(sweep<5>(pt::inputs(400)) == 0);
  check_errors<5>();
}

int main(int argc, char* argv[]) { return pt::run_catch(argc, argv); }
