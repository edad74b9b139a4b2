// Property tests in 2D: every graph of the library against the exact brute-force
// oracle on generated degenerate and random inputs, plus named cases.
//
// Options (besides Catch2's): --pg-seed N, --pg-inputs N (see property_test_support.h).

#include "property_checks.h"

#include <cmath>
#include <iostream>
#include <limits>

namespace pt = pg_property_test;
namespace PG = CGAL::Proximity_graphs;
using pg_oracle::Edge;
using pg_oracle::Edges;

namespace {

template <class T>
bool contains(const std::vector<T>& v, const T& x)
{
  return std::find(v.begin(), v.end(), x) != v.end();
}

std::vector<pt::Epick::Point_2> epick(const pg_gen::Points<2>& p) { return pt::to_kernel<pt::Epick, 2>(p); }

} // namespace

TEST_CASE("2D: library equals the oracle on generated inputs", "[property][2d]")
{
  const std::size_t n = pt::inputs(2600);
  const auto c = pt::sweep<2>(0, n, 4, 8, 5);
  std::cout << "2D sweep: " << c.inputs << " inputs (" << pg_gen::number_of_families<2>() << " families), "
            << c.parallel << " also in parallel, " << c.epeck << " also with Epeck, " << c.forms
            << " through the other call forms, " << c.predicate
            << " with the lune predicate on all triples" << std::endl;
  CHECK(c.failures == 0);
}

TEST_CASE("2D: exact rational input with Epeck", "[property][2d][exact]")
{
  const std::size_t n = pt::rational_sweep<2>(pt::inputs(400));
  std::cout << "2D exact-input sweep: " << n << " inputs" << std::endl;
}

TEST_CASE("2D: RNG counterexample (manual, section \"Algorithms\")", "[property][2d][named]")
{
  const auto p = pg_gen::rng_counterexample();
  CHECK(pt::check_named<2>("rng-counterexample", p));
  const auto pts = epick(p);
  namespace P = PG::parameters;
  // The oracle says: 6-7 is a triangulation (and Delaunay) edge, point 3 lies strictly
  // inside its lune, so 6-7 is in neither RNG.
  const Edges oracle_rng = pg_oracle::rng(p, false);
  REQUIRE_FALSE(contains(oracle_rng, Edge{6, 7}));
  REQUIRE(contains(pg_oracle::delaunay_graph(p), Edge{6, 7}));
  const auto dt = PG::make_delaunay_triangulation_edges(pts).edges;
  CHECK(contains(dt, Edge{6, 7}));
  CHECK_FALSE(contains(dt, Edge{3, 6}));
  CHECK_FALSE(contains(dt, Edge{3, 7}));
  for (auto n : {PG::Neighborhood::open, PG::Neighborhood::closed}) {
    const auto rng = PG::make_relative_neighborhood_graph(pts, P::neighborhood(n)).edges;
    CHECK_FALSE(contains(rng, Edge{6, 7}));
    const auto b2 = PG::make_beta_skeleton(pts, 2.0, P::neighborhood(n)).edges;
    CHECK_FALSE(contains(b2, Edge{6, 7}));
  }
  CHECK(PG::make_relative_neighborhood_graph(pts).edges == oracle_rng);
}

TEST_CASE("2D: co-circular square and grid", "[property][2d][named]")
{
  const pg_gen::Points<2> sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  CHECK(pt::check_named<2>("unit-square", sq));
  const auto pts = epick(sq);
  namespace P = PG::parameters;
  CHECK(PG::make_delaunay_graph(pts).edges.size() == 6);
  CHECK(PG::make_gabriel_graph(pts).edges.size() == 6);
  CHECK(PG::make_gabriel_graph(pts, P::neighborhood(PG::Neighborhood::closed)).edges.size() == 4);
  CHECK(PG::make_delaunay_triangulation_edges(pts).edges.size() == 5);
  const auto grid = pg_gen::integer_grid<2>(4);
  CHECK(pt::check_named<2>("grid-4x4", grid));
  // Both diagonals of every cell are open-Gabriel edges: not a subgraph of a triangulation.
  CHECK(PG::make_gabriel_graph(epick(grid)).edges.size() == 24 + 18);
  CHECK(pt::check_named<2>("grid-4x4-huge", pg_gen::scaled<2>(grid, 400)));
  CHECK(pt::check_named<2>("grid-4x4-tiny", pg_gen::scaled<2>(grid, -400)));
  CHECK(pt::check_named<2>("circle-r5", pg_gen::circle_lattice_points(5)));
  CHECK(pt::check_named<2>("circle-r25", pg_gen::circle_lattice_points(25)));
}

TEST_CASE("2D: collinear, duplicates, fewer than two sites", "[property][2d][named]")
{
  CHECK(pt::check_named<2>("empty", {}));
  CHECK(pt::check_named<2>("one-point", {{0.5, 0.25}}));
  CHECK(pt::check_named<2>("two-points", {{0.5, 0.25}, {-3, 1e-300}}));
  CHECK(pt::check_named<2>("two-equal-points", {{1, 2}, {1, 2}}));
  CHECK(pt::check_named<2>("collinear", {{2, 5}, {0, 1}, {3, 7}, {1, 3}, {-4, -7}}));
  CHECK(pt::check_named<2>("collinear-with-duplicates", {{2, 5}, {0, 1}, {2, 5}, {1, 3}, {0, 1}}));
  CHECK(pt::check_named<2>("three-collinear-one-off", {{0, 0}, {1, 0}, {2, 0}, {1, 1e-30}}));
  const pg_gen::Points<2> d = {{1, 1}, {0, 0}, {1, 1}, {2, 0}, {0, 0}, {1, 1}};
  CHECK(pt::check_named<2>("duplicates", d));
  const auto l = PG::make_gabriel_graph(epick(d));
  CHECK(l.duplicate_groups == std::vector<std::vector<std::size_t>>{{0, 2, 5}, {1, 4}});
  CHECK(l.edges == Edges{{0, 1}, {0, 3}, {1, 3}});
  const auto pts = epick({{0, 0}});
  CHECK(PG::make_delaunay_graph(pts).edges.empty());
  CHECK(PG::make_euclidean_minimum_spanning_tree(epick({})).edges.empty());
}

TEST_CASE("2D: invalid input", "[property][2d][named]")
{
  const auto pts = epick({{0, 0}, {1, 0}, {0, 1}});
  namespace P = PG::parameters;
  CHECK_THROWS_AS(PG::make_beta_skeleton(pts, 0.5), PG::Invalid_input);
  CHECK_THROWS_AS(PG::make_beta_skeleton(pts, std::nan("")), PG::Invalid_input);
  CHECK_NOTHROW(PG::make_beta_skeleton(pts, 1.0));
  const auto bad = epick({{0, 0}, {std::numeric_limits<double>::infinity(), 0}, {0, 1}});
  CHECK_THROWS_AS(PG::make_gabriel_graph(bad), PG::Invalid_input);
  const auto nan = epick({{0, 0}, {std::nan(""), 0}, {0, 1}});
  CHECK_THROWS_AS(PG::make_delaunay_graph(nan), PG::Invalid_input);
  const auto dup = epick({{0, 0}, {1, 0}, {0, 0}});
  CHECK_THROWS_AS(PG::make_gabriel_graph(dup, P::duplicates(PG::Duplicates_policy::reject)), PG::Invalid_input);
}

int main(int argc, char* argv[]) { return pt::run_catch(argc, argv); }
