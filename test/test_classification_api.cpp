// The public interface of nearest-neighbour classification, editing and cleaning: hand-worked
// cases with their evidence, the tie rules, exact kernels, point maps and errors. Equality with the
// exact oracle on generated inputs is in test/property/test_classification.cpp.

#include <CGAL/Epeck_d.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/property_map.h>
#include <CGAL/proximity_graphs.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace PG = CGAL::Proximity_graphs;

namespace {

typedef CGAL::Epick::Point_2 Point;
using Indices = std::vector<std::size_t>;

// Nine samples on a line, sample 2 mislabelled: a a b a a b b b b.
std::vector<Point> line_points(std::size_t n)
{
  std::vector<Point> p;
  for(std::size_t i = 0; i < n; ++i) p.emplace_back(double(i), 0.0);
  return p;
}
const std::vector<std::string> noisy_labels{"a", "a", "b", "a", "a", "b", "b", "b", "b"};

Indices removed_of(const PG::Training_set_selection& s)
{
  Indices r;
  for(const auto& x : s.removed) r.push_back(x.index);
  return r;
}

} // namespace

TEST_CASE("classifier: ties by distance, then index; votes by the first tied class", "[classification]")
{
  const std::vector<Point> p = line_points(6);
  const std::vector<std::string> labels{"a", "a", "a", "b", "b", "b"};
  const PG::Nearest_neighbor_classifier<Point> c(p, labels);
  CHECK(c.classes() == std::vector<std::string>{"a", "b"});
  CHECK(c.nearest_samples(Point(2.5, 0), 4) == Indices{2, 3, 1, 4});
  CHECK(c.classify(Point(2.5, 0)) == "a");        // samples 2 and 3 tie: the lower index
  CHECK(c.classify(Point(2.5000001, 0)) == "b");
  CHECK(c.classify(Point(2.5, 0), 2) == "a");     // one vote each: the class of the nearest
  CHECK(c.classify(Point(3.5, 0), 4) == "b");     // 3, 4, then 2 and 5 at 1.5: b has 3
  CHECK(c.nearest_other_samples(3, 3) == Indices{2, 4, 1});
  const std::vector<Point> queries{Point(0, 1), Point(5, -1), Point(2.5, 7)};
  CHECK(c.classify_all<CGAL::Parallel_tag>(queries) == std::vector<std::string>{"a", "b", "a"});
}

TEST_CASE("classifier: exact coordinates decide what doubles cannot", "[classification]")
{
  typedef CGAL::Epeck::Point_2 EPoint;
  typedef CGAL::Epeck::FT FT;
  // The query 1/3 is nearer to 0 than to 2/3 by nothing: exactly in the middle.
  const std::vector<EPoint> p{EPoint(0, 0), EPoint(FT(2) / 3, 0)};
  const PG::Nearest_neighbor_classifier<EPoint, int> c(p, std::vector<int>{7, 9});
  CHECK(c.classify(EPoint(FT(1) / 3, 0)) == 7);
  CHECK(c.classify(EPoint(FT(1) / 3 + FT(1) / FT(1e30), 0)) == 9);
  typedef CGAL::Epeck_d<CGAL::Dynamic_dimension_tag>::Point_d DPoint;
  const std::vector<FT> a{0, 0, 0, FT(1) / 3}, b{0, 0, 0, FT(2) / 3}, q{0, 0, 0, FT(1) / 2};
  const std::vector<DPoint> pd{DPoint(a.begin(), a.end()), DPoint(b.begin(), b.end())};
  const PG::Nearest_neighbor_classifier<DPoint, int> cd(pd, std::vector<int>{1, 2});
  CHECK(cd.classify(DPoint(q.begin(), q.end())) == 1);
}

TEST_CASE("editing: hand-worked line, evidence and Wilson's rule", "[classification]")
{
  const std::vector<Point> p = line_points(6);
  const std::vector<std::string> labels{"a", "a", "a", "b", "b", "b"};
  for(PG::Training_graph g : {PG::Training_graph::delaunay, PG::Training_graph::gabriel,
                              PG::Training_graph::relative_neighborhood}) {
    PG::Training_graph_options o;
    o.graph = g;
    const PG::Training_set_selection s = PG::edit_training_set(p, labels, o);
    CHECK(s.kept == Indices{2, 3});
    REQUIRE(s.removed.size() == 4);
    CHECK(s.removed[0].index == 0);
    CHECK(s.removed[0].reason == PG::Removal_reason::neighbors_share_class);
    CHECK(s.removed[0].neighbors == 1);
    CHECK(s.removed[1].neighbors == 2);
    CHECK(s.removed[3].winning_class == 1);
  }
  const PG::Training_set_selection w = PG::wilson_editing(p, labels, 3);
  CHECK(w.kept == Indices{0, 1, 2, 4, 5}); // sample 3: 2 (a), 4 (b), then 1 (a) before 5
  REQUIRE(w.removed.size() == 1);
  CHECK(w.removed[0].reason == PG::Removal_reason::misclassified_by_nearest);
  CHECK(w.removed[0].winning_class == 0);
  CHECK(w.removed[0].winning_votes == 2);
}

TEST_CASE("cleaning: rounds, fraction and ties", "[classification]")
{
  const std::vector<Point> p = line_points(9);
  PG::Cleaning_options o;
  const PG::Training_set_selection one = PG::clean_training_set(p, noisy_labels, o);
  CHECK(removed_of(one) == Indices{2});
  CHECK(one.removed[0].reason == PG::Removal_reason::outvoted_by_neighbors);
  CHECK(one.removed[0].neighbors == 2);
  CHECK(one.removed[0].winning_votes == 2);
  CHECK(one.rounds == 1);
  o.max_rounds = 0;
  o.fraction = CGAL::Exact_rational(2, 3);
  const PG::Training_set_selection all = PG::clean_training_set(p, noisy_labels, o);
  CHECK(removed_of(all) == Indices{2});
  CHECK(all.rounds == 2); // the second round marks nothing
  // Three of five neighbours of another class: marked at f = 3/5, not above.
  const std::vector<Point> star{Point(0, 0), Point(1, 0), Point(-1, 0), Point(0, 1), Point(0, -1), Point(0.1, 0.1)};
  const std::vector<int> star_labels{0, 1, 1, 1, 0, 0};
  PG::Cleaning_options k5;
  k5.graph.graph = PG::Training_graph::k_nearest_neighbors;
  k5.graph.k = 5;
  k5.fraction = CGAL::Exact_rational(3, 5);
  const PG::Training_set_selection at = PG::clean_training_set(star, star_labels, k5);
  CHECK(std::find(at.kept.begin(), at.kept.end(), 0) == at.kept.end());
  k5.fraction = CGAL::Exact_rational(3, 5) + CGAL::Exact_rational(1, 1000000);
  const PG::Training_set_selection above = PG::clean_training_set(star, star_labels, k5);
  CHECK(std::find(above.kept.begin(), above.kept.end(), 0) != above.kept.end());
}

TEST_CASE("editing and cleaning: point maps, duplicates and errors", "[classification]")
{
  typedef std::pair<Point, int> Item;
  std::vector<Item> items;
  for(std::size_t i = 0; i < 6; ++i) items.emplace_back(Point(double(i), 0), 0);
  items.emplace_back(Point(2, 0), 0); // a duplicate of sample 2 with another label
  const std::vector<int> labels{0, 0, 0, 1, 1, 1, 1};
  PG::Training_graph_options o;
  o.graph = PG::Training_graph::gabriel;
  const auto np = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Item>());
  const PG::Training_set_selection s = PG::edit_training_set(items, labels, o, np);
  // 2 and 6 coincide with different labels: both stay, and so does 1 (a neighbour of 6), and 3.
  CHECK(s.kept == Indices{1, 2, 3, 6});
  CHECK_THROWS_AS(PG::edit_training_set(items, std::vector<int>(7, 4), o, np), PG::Invalid_input);
  CHECK_THROWS_AS(PG::edit_training_set(items, std::vector<int>(6, 4), o, np), PG::Invalid_input);
  PG::Cleaning_options c;
  c.graph.graph = PG::Training_graph::sphere_of_influence;
  c.graph.r = 6; // six sites: too few for r = 6
  CHECK_THROWS_AS(PG::clean_training_set(items, labels, c, np), PG::Invalid_input);
  c.fraction = -1;
  CHECK_THROWS_AS(PG::clean_training_set(items, labels, c, np), PG::Invalid_input);
  const std::vector<Point> p = line_points(3);
  CHECK_THROWS_AS(PG::wilson_editing(p, std::vector<int>{0, 1, 1}, 0), PG::Invalid_input);
  CHECK_THROWS_AS(PG::Nearest_neighbor_classifier<Point>(std::vector<Point>(), std::vector<std::string>()),
                  PG::Invalid_input);
}

TEST_CASE("neighbourhoods built once serve editing and cleaning", "[classification]")
{
  const std::vector<Point> p = line_points(9);
  for(PG::Training_graph g : {PG::Training_graph::gabriel, PG::Training_graph::k_nearest_neighbors,
                              PG::Training_graph::sphere_of_influence}) {
    PG::Training_graph_options o;
    o.graph = g;
    const PG::Training_neighborhoods nb = PG::make_training_neighborhoods<CGAL::Parallel_tag>(p, o);
    REQUIRE(nb.size() == 9);
    CHECK(PG::edit_training_set(nb, noisy_labels).kept == PG::edit_training_set(p, noisy_labels, o).kept);
    PG::Cleaning_options c;
    c.graph = o;
    c.fraction = CGAL::Exact_rational(1, 2);
    const PG::Training_set_selection from_points = PG::clean_training_set(p, noisy_labels, c);
    const PG::Training_set_selection from_graph = PG::clean_training_set(nb, noisy_labels, c.fraction);
    CHECK(from_graph.kept == from_points.kept);
    CHECK(removed_of(from_graph) == removed_of(from_points));
  }
  const PG::Training_neighborhoods nb = PG::make_training_neighborhoods(p);
  CHECK(nb.neighbors[4] == Indices{3, 5});
  CHECK_THROWS_AS(PG::edit_training_set(nb, std::vector<int>{1, 2}), PG::Invalid_input);
  CHECK_THROWS_AS(PG::clean_training_set(nb, noisy_labels, CGAL::Exact_rational(2)), PG::Invalid_input);
}
