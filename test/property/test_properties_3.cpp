// Property tests in 3D: every graph of the library against the exact brute-force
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

std::vector<pt::Epick::Point_3> epick(const pg_gen::Points<3>& p) { return pt::to_kernel<pt::Epick, 3>(p); }

pg_gen::Points<3> flat(const pg_gen::Points<2>& p)
{
  pg_gen::Points<3> out;
  for (const auto& q : p) out.push_back({q[0], q[1], 0.0});
  return out;
}

} // namespace

TEST_CASE("3D: library equals the oracle on generated inputs", "[property][3d]")
{
  const std::size_t n = pt::inputs(2400);
  const auto c = pt::sweep<3>(0, n, 4, 8, 5);
  std::cout << "3D sweep: " << c.inputs << " inputs (" << pg_gen::number_of_families<3>() << " families), "
            << c.parallel << " also in parallel, " << c.epeck << " also with Epeck, " << c.forms
            << " through the other call forms, " << c.predicate
            << " with the lune predicate on all triples" << std::endl;
  CHECK(c.failures == 0);
}

TEST_CASE("3D: exact rational input with Epeck", "[property][3d][exact]")
{
  const std::size_t n = pt::rational_sweep<3>(pt::inputs(300));
  std::cout << "3D exact-input sweep: " << n << " inputs" << std::endl;
}

TEST_CASE("3D: RNG counterexample (manual, section \"Algorithms\") in a plane", "[property][3d][named]")
{
  const auto p = flat(pg_gen::rng_counterexample());
  CHECK(pt::check_named<3>("rng-counterexample-flat", p));
  const Edges oracle_rng = pg_oracle::rng(p, false);
  REQUIRE_FALSE(contains(oracle_rng, Edge{6, 7}));
  const auto pts = epick(p);
  CHECK_FALSE(contains(PG::make_relative_neighborhood_graph(pts).edges, Edge{6, 7}));
  CHECK(contains(PG::make_delaunay_triangulation_edges(pts).edges, Edge{6, 7}));
  // Lifted off the plane by a small amount the triangulation is full-dimensional and
  // point 3 is still in the lune.
  auto lifted = p;
  lifted[0][2] = 1;
  lifted[4][2] = -1;
  CHECK(pt::check_named<3>("rng-counterexample-lifted", lifted));
  CHECK_FALSE(contains(PG::make_relative_neighborhood_graph(epick(lifted)).edges, Edge{6, 7}));
}

TEST_CASE("3D: co-spherical cube, lattice spheres, grids", "[property][3d][named]")
{
  const auto cube = pg_gen::integer_grid<3>(2);
  CHECK(pt::check_named<3>("unit-cube", cube));
  CHECK(PG::make_delaunay_graph(epick(cube)).edges.size() == 28);
  pg_gen::Engine engine(7);
  CHECK(pt::check_named<3>("grid-3x3x3-subset", pg_gen::random_subset(engine, pg_gen::integer_grid<3>(3), 14)));
  CHECK(pt::check_named<3>("grid-2x2x3", pg_gen::integer_box<3>({2, 2, 3})));
  CHECK(pt::check_named<3>("octahedron", pg_gen::sphere_lattice_points(1)));
  CHECK(pt::check_named<3>("cube-huge", pg_gen::scaled<3>(cube, 400)));
  CHECK(pt::check_named<3>("cube-tiny", pg_gen::scaled<3>(cube, -400)));
  CHECK(pt::check_named<3>("square-in-space", flat({{0, 0}, {1, 0}, {1, 1}, {0, 1}})));
}

TEST_CASE("3D: collinear, coplanar, duplicates, fewer than two sites", "[property][3d][named]")
{
  CHECK(pt::check_named<3>("empty", {}));
  CHECK(pt::check_named<3>("one-point", {{0.5, 0.25, 1}}));
  CHECK(pt::check_named<3>("two-points", {{0.5, 0.25, 1}, {-3, 1e-300, 2}}));
  CHECK(pt::check_named<3>("two-equal-points", {{1, 2, 3}, {1, 2, 3}}));
  CHECK(pt::check_named<3>("collinear", {{2, 5, -2}, {0, 1, 0}, {3, 7, -3}, {1, 3, -1}, {-4, -7, 4}}));
  CHECK(pt::check_named<3>("coplanar-tilted", {{0, 0, 0}, {1, 2, 2}, {2, 1, -2}, {3, 3, 0}, {2, 4, 4}, {4, 2, -4}}));
  const pg_gen::Points<3> d = {{1, 1, 1}, {0, 0, 0}, {1, 1, 1}, {2, 0, 0}, {0, 0, 0}, {0, 2, 0}, {1, 1, 1}};
  CHECK(pt::check_named<3>("duplicates", d));
  const auto l = PG::make_relative_neighborhood_graph(epick(d));
  CHECK(l.duplicate_groups == std::vector<std::vector<std::size_t>>{{0, 2, 6}, {1, 4}});
}

TEST_CASE("3D: invalid input", "[property][3d][named]")
{
  const auto pts = epick({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  namespace P = PG::parameters;
  CHECK_THROWS_AS(PG::make_beta_skeleton(pts, 0.999), PG::Invalid_input);
  CHECK_THROWS_AS(PG::make_beta_skeleton(pts, std::nan("")), PG::Invalid_input);
  const auto bad = epick({{0, 0, 0}, {1, 0, -std::numeric_limits<double>::infinity()}});
  CHECK_THROWS_AS(PG::make_relative_neighborhood_graph(bad), PG::Invalid_input);
  const auto dup = epick({{0, 0, 0}, {1, 0, 0}, {1, 0, 0}});
  CHECK_THROWS_AS(PG::make_euclidean_minimum_spanning_tree(dup, P::duplicates(PG::Duplicates_policy::reject)),
                  PG::Invalid_input);
}

int main(int argc, char* argv[]) { return pt::run_catch(argc, argv); }
