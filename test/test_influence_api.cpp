// The public interface of the sphere-of-influence, unit-disk and k-nearest-neighbour graphs: the
// exact predicates on hand-checked and degenerate cases, the quartile rule, kernels of every
// dimension, point maps, errors, the parallel path, and hop-weighted shortest paths; and two internal
// helpers they rest on, the linear edge sort and the huge-page allocator. Equality with the exact
// oracle on generated inputs is in test/property; inputs with one far outlier are checked against
// it here.

#include <CGAL/Epeck_d.h>
#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/property_map.h>
#include <CGAL/proximity_graphs.h>
#include <CGAL/Proximity_graphs/internal/algorithms/Edge_sorting.h>

#include <catch2/catch.hpp>

#include "oracle/influence_oracle.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Epick K;
typedef CGAL::Epeck EK;
typedef CGAL::Epick_d<CGAL::Dynamic_dimension_tag> KD;
typedef CGAL::Epeck_d<CGAL::Dynamic_dimension_tag> EKD;
using Edges = std::vector<PG::Edge>;

namespace {

std::vector<K::Point_3> random_points_3(std::size_t n, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<K::Point_3> pts;
  for(std::size_t i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  return pts;
}

KD::Point_d point_d(std::initializer_list<double> c) { return KD::Point_d(c.begin(), c.end()); }

} // namespace

TEST_CASE("sphere-of-influence predicate: touching, overlapping, apart, exactly", "[influence][predicates]")
{
  // r_p = 1, r_q = 2, d(p,q) = 3: the spheres touch.
  const K::Point_2 p(0, 0), wp(1, 0), q(3, 0), wq(5, 0);
  CHECK(PG::compare_distance_to_radius_sum(p, wp, q, wq) == CGAL::EQUAL);
  // One ulp either way decides it, although a - b - c and 4bc agree to 16 digits.
  const double right = std::nextafter(3.0, 4.0), left = std::nextafter(3.0, 2.0);
  CHECK(PG::compare_distance_to_radius_sum(p, wp, K::Point_2(right, 0), K::Point_2(right + 2, 0)) == CGAL::LARGER);
  CHECK(PG::compare_distance_to_radius_sum(p, wp, K::Point_2(left, 0), K::Point_2(left + 2, 0)) == CGAL::SMALLER);
  // Off the axis: d = 5 (3-4-5), radii 2 and 3.
  CHECK(PG::compare_distance_to_radius_sum(K::Point_2(0, 0), K::Point_2(0, 2), K::Point_2(3, 4), K::Point_2(3, 7)) == CGAL::EQUAL);
  // Huge and tiny magnitudes: the same configuration scaled by 2^400 and 2^-400.
  for(const double s : {std::ldexp(1.0, 400), std::ldexp(1.0, -400)}) {
    const K::Point_3 a(0, 0, 0), aw(0, 0, 2 * s), b(3 * s, 4 * s, 0), bw(3 * s, 4 * s, 3 * s);
    CHECK(PG::compare_distance_to_radius_sum(a, aw, b, bw) == CGAL::EQUAL);
  }
  // dD and exact kernels.
  CHECK(PG::compare_distance_to_radius_sum(point_d({0, 0, 0, 0, 0}), point_d({1, 0, 0, 0, 0}), point_d({0, 0, 0, 0, 3}),
                                           point_d({0, 0, 0, 0, 5})) == CGAL::EQUAL);
  const EK::FT third = EK::FT(1) / 3;
  CHECK(PG::compare_distance_to_radius_sum(EK::Point_2(0, 0), EK::Point_2(third, 0), EK::Point_2(1, 0),
                                           EK::Point_2(1 + 2 * third, 0)) == CGAL::EQUAL);
}

TEST_CASE("unit-disk and nearest predicates are exact", "[influence][predicates]")
{
  // 0.1 + 0.2 style: (0.3, 0.4) is at distance 0.5 only in exact decimals.
  CHECK(PG::compare_squared_distance_to_squared_radius(EK::Point_2(0, 0), EK::Point_2(EK::FT(3) / 10, EK::FT(4) / 10),
                                                       EK::FT(1) / 2) == CGAL::EQUAL);
  CHECK(PG::compare_squared_distance_to_squared_radius(K::Point_2(0, 0), K::Point_2(3, 4), 5.0) == CGAL::EQUAL);
  CHECK(PG::compare_squared_distance_to_squared_radius(K::Point_2(0, 0), K::Point_2(3, 4), std::nextafter(5.0, 6.0)) ==
        CGAL::SMALLER);
  CHECK(PG::compare_distance_to_point(K::Point_3(0, 0, 0), K::Point_3(1, 2, 2), K::Point_3(3, 0, 0)) == CGAL::EQUAL);
  CHECK(PG::compare_distance_to_point(point_d({0, 0, 0, 0}), point_d({1, 1, 1, 1}), point_d({2, 0, 0, 0})) == CGAL::EQUAL);
}

TEST_CASE("interquartile prune threshold, type-7 quartiles", "[influence][pruning]")
{
  // 1..5: Q1 = 2, Q3 = 4 (h = 1 and 3 fall on order statistics).
  CHECK(PG::interquartile_prune_threshold({5, 1, 4, 2, 3}, 1.0) == 6.0);
  CHECK(PG::interquartile_prune_threshold({5, 1, 4, 2, 3}, 1.5) == 7.0);
  // 1..4: Q1 = 1 + 0.75 * 1 = 1.75, Q3 = 3 + 0.25 * 1 = 3.25, IQR = 1.5.
  CHECK(PG::interquartile_prune_threshold({4, 3, 2, 1}, 1.0) == Approx(4.75));
  CHECK(PG::interquartile_prune_threshold({4, 3, 2, 1}, 1.5) == Approx(5.5));
  CHECK(PG::interquartile_prune_threshold({7}, 1.0) == 7.0);
  CHECK(PG::interquartile_prune_threshold({}, 1.0) == std::numeric_limits<double>::infinity());
}

TEST_CASE("r-SIG on a hand-checked line, with pruning and virtual edges", "[influence][api]")
{
  // x = 0, 1, 3, 6, 10: nearest distances r = 1, 1, 2, 3, 4.
  // Edges with d <= r_p + r_q: 0-1 (1 <= 2), 0-2 (3 <= 3), 1-2 (2 <= 3), 2-3 (3 <= 5), 3-4 (4 <= 7),
  // 2-4 (7 > 6 no), 1-3 (5 > 4 no).
  std::vector<K::Point_2> line = {{0, 0}, {1, 0}, {3, 0}, {6, 0}, {10, 0}};
  const PG::Influence_graph g = PG::make_sphere_of_influence_graph(line);
  CHECK(g.edges == Edges{{0, 1}, {0, 2}, {1, 2}, {2, 3}, {3, 4}});
  CHECK(g.radius == std::vector<double>{1, 1, 2, 3, 4});
  CHECK(g.radius_witness == std::vector<std::size_t>{1, 0, 1, 2, 3});
  // Strict: 0-2 has d = r_0 + r_2 exactly.
  CHECK(PG::make_sphere_of_influence_graph(line, PG::parameters::strict(true)).edges == Edges{{0, 1}, {1, 2}, {2, 3}, {3, 4}});
  // Lengths 1, 3, 2, 3, 4: Q1 = 2, Q3 = 3, threshold Q3 + 1 * IQR = 4: edge 3-4 (length 4) is virtual.
  const PG::Influence_graph pruned = PG::make_sphere_of_influence_graph(line, PG::parameters::prune_factor(1.0));
  CHECK(pruned.prune_threshold == 4.0);
  CHECK(pruned.virtual_edges() == Edges{{3, 4}});
  CHECK(pruned.real_edges() == Edges{{0, 1}, {0, 2}, {1, 2}, {2, 3}});
  Edges out;
  PG::sphere_of_influence_graph(line, std::back_inserter(out), PG::parameters::prune_factor(1.0));
  CHECK(out == pruned.real_edges());
  // F = 1.5: threshold 4.5, nothing pruned.
  CHECK(PG::make_sphere_of_influence_graph(line, PG::parameters::prune_factor(1.5)).virtual_edges().empty());
  // r = 2: radii 3, 2, 3, 4, 7.
  const PG::Influence_graph g2 = PG::make_r_sphere_of_influence_graph(line, 2);
  CHECK(g2.radius == std::vector<double>{3, 2, 3, 4, 7});
}

TEST_CASE("kernels and dimensions agree", "[influence][api]")
{
  const std::vector<K::Point_3> pts = random_points_3(400, 3);
  std::vector<EK::Point_3> exact;
  std::vector<CGAL::Simple_cartesian<double>::Point_3> simple;
  std::vector<KD::Point_d> dynamic;
  std::vector<EKD::Point_d> exact_dynamic;
  for(const auto& p : pts) {
    exact.emplace_back(p.x(), p.y(), p.z());
    simple.emplace_back(p.x(), p.y(), p.z());
    dynamic.push_back(point_d({p.x(), p.y(), p.z()}));
    const std::vector<double> c = {p.x(), p.y(), p.z()};
    exact_dynamic.emplace_back(c.begin(), c.end());
  }
  const Edges sig = PG::make_r_sphere_of_influence_graph(pts, 2).edges;
  CHECK(PG::make_r_sphere_of_influence_graph(exact, 2).edges == sig);
  CHECK(PG::make_r_sphere_of_influence_graph(simple, 2).edges == sig);
  CHECK(PG::make_r_sphere_of_influence_graph(dynamic, 2).edges == sig); // kd-tree path
  CHECK(PG::make_r_sphere_of_influence_graph(exact_dynamic, 2).edges == sig);
  const Edges udg = PG::make_unit_disk_graph(pts, 0.1).edges;
  CHECK(PG::make_unit_disk_graph(dynamic, 0.1).edges == udg);
  CHECK(PG::make_unit_disk_graph(exact, EK::FT(0.1)).edges == udg);
  const PG::Nearest_neighbor_lists knn = PG::k_nearest_neighbors(pts, 5);
  CHECK(PG::k_nearest_neighbors(dynamic, 5).neighbors == knn.neighbors);
  CHECK(PG::k_nearest_neighbors(exact_dynamic, 5).neighbors == knn.neighbors);
  const PG::Nearest_neighbor_lists ncn = PG::nearest_centroid_neighbors(pts, 5);
  CHECK(PG::nearest_centroid_neighbors(exact, 5).neighbors == ncn.neighbors);
  CHECK(PG::nearest_centroid_neighbors(simple, 5).neighbors == ncn.neighbors);
  CHECK(PG::nearest_centroid_neighbors(dynamic, 5).neighbors == ncn.neighbors);
  CHECK(PG::nearest_centroid_neighbors(exact_dynamic, 5).neighbors == ncn.neighbors);
  for(std::size_t i = 0; i < pts.size(); ++i) CHECK(ncn.neighbors_of(i).front() == knn.neighbors_of(i).front());
  for(PG::Spatial_index index : {PG::Spatial_index::grid, PG::Spatial_index::kd_tree}) {
    CHECK(PG::nearest_centroid_neighbors(pts, 5, PG::parameters::spatial_index(index)).neighbors == ncn.neighbors);
    CHECK(PG::make_r_sphere_of_influence_graph(pts, 2, PG::parameters::spatial_index(index)).edges == sig);
    CHECK(PG::make_unit_disk_graph(pts, 0.1, PG::parameters::spatial_index(index)).edges == udg);
    CHECK(PG::k_nearest_neighbors(pts, 5, PG::parameters::spatial_index(index)).neighbors == knn.neighbors);
  }
}

TEST_CASE("point maps, duplicates and k-NN graph kinds", "[influence][api]")
{
  // A square with its centre, the centre given twice (indices 4 and 5).
  std::vector<std::pair<K::Point_2, int>> v = {{{0, 0}, 0}, {{2, 0}, 1}, {{2, 2}, 2}, {{0, 2}, 3}, {{1, 1}, 4}, {{1, 1}, 5}};
  const auto np = PG::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<K::Point_2, int>>());
  const PG::Nearest_neighbor_lists knn = PG::k_nearest_neighbors(v, 2, np);
  CHECK(knn.duplicate_groups == std::vector<std::vector<std::size_t>>{{4, 5}});
  // Corner 0: the centre (distance^2 2), then corners 1 and 3 tie at 4: the lower index first.
  CHECK(knn.neighbors_of(0) == std::vector<std::size_t>{4, 1});
  CHECK(knn.neighbors_of(4) == std::vector<std::size_t>{0, 1});
  CHECK(knn.neighbors_of(5) == knn.neighbors_of(4));
  const PG::Edge_list symmetric = PG::k_nearest_neighbor_graph(knn, PG::Knn_graph_kind::symmetric);
  const PG::Edge_list mutual = PG::k_nearest_neighbor_graph(knn, PG::Knn_graph_kind::mutual);
  // Directed: 0->4,1  1->4,0  2->4,1  3->4,0  4->0,1.
  CHECK(symmetric.edges == Edges{{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 4}, {3, 4}});
  CHECK(mutual.edges == Edges{{0, 1}, {0, 4}, {1, 4}});
  CHECK_THROWS_AS(PG::k_nearest_neighbors(v, 2, PG::parameters::duplicates(PG::Duplicates_policy::reject).point_map(
                                                  CGAL::First_of_pair_property_map<std::pair<K::Point_2, int>>())),
                  PG::Invalid_input);
  std::vector<std::vector<std::size_t>> groups;
  Edges udg;
  PG::unit_disk_graph(v, 1.5, std::back_inserter(udg),
                      PG::parameters::duplicate_groups_output(std::back_inserter(groups))
                        .point_map(CGAL::First_of_pair_property_map<std::pair<K::Point_2, int>>()));
  CHECK(udg == Edges{{0, 4}, {1, 4}, {2, 4}, {3, 4}});
  CHECK(groups.size() == 1);
}

TEST_CASE("bad input and parameters throw Invalid_input", "[influence][errors]")
{
  const std::vector<K::Point_2> three = {{0, 0}, {1, 0}, {0, 1}};
  CHECK_THROWS_AS(PG::make_r_sphere_of_influence_graph(three, 0), PG::Invalid_input);
  CHECK_THROWS_AS(PG::make_r_sphere_of_influence_graph(three, 3), PG::Invalid_input); // needs 4 sites
  CHECK_NOTHROW(PG::make_r_sphere_of_influence_graph(three, 2));
  CHECK_THROWS_AS(PG::k_nearest_neighbors(three, 3), PG::Invalid_input);
  CHECK_THROWS_AS(PG::k_nearest_neighbors(three, 0), PG::Invalid_input);
  CHECK_THROWS_AS(PG::nearest_centroid_neighbors(three, 3), PG::Invalid_input);
  CHECK_THROWS_AS(PG::nearest_centroid_neighbors(three, 0), PG::Invalid_input);
  CHECK(PG::nearest_centroid_neighbors(three, 2).neighbors == std::vector<std::size_t>{1, 2, 0, 2, 0, 1});
  CHECK_THROWS_AS(PG::make_unit_disk_graph(three, 0.0), PG::Invalid_input);
  CHECK_THROWS_AS(PG::make_unit_disk_graph(three, -1.0), PG::Invalid_input);
  CHECK_THROWS_AS(PG::make_unit_disk_graph(three, std::numeric_limits<double>::quiet_NaN()), PG::Invalid_input);
  CHECK_THROWS_AS(PG::make_unit_disk_graph(three, std::numeric_limits<double>::infinity()), PG::Invalid_input);
  CHECK_THROWS_AS(PG::make_sphere_of_influence_graph(three, PG::parameters::prune_factor(-1)), PG::Invalid_input);
  CHECK_THROWS_AS(PG::make_sphere_of_influence_graph(three, PG::parameters::prune_factor(std::nan(""))), PG::Invalid_input);
  const std::vector<K::Point_2> nan = {{0, 0}, {std::nan(""), 0}, {0, 1}};
  try {
    PG::make_unit_disk_graph(nan, 1.0);
    FAIL("no exception");
  } catch(const PG::Invalid_input& e) {
    CHECK(e.index() == 1);
  }
  const std::vector<KD::Point_d> mixed = {point_d({0, 0, 0}), point_d({1, 0, 0}), point_d({0, 1, 0, 0})};
  CHECK_THROWS_AS(PG::k_nearest_neighbors(mixed, 1), PG::Invalid_input);
  CHECK_THROWS_AS(PG::nearest_centroid_neighbors(mixed, 1), PG::Invalid_input);
  CHECK_THROWS_AS(PG::nearest_centroid_neighbors(nan, 1), PG::Invalid_input);
  const std::vector<K::Point_2> twice = {{0, 0}, {1, 0}, {0, 0}};
  CHECK_THROWS_AS(PG::nearest_centroid_neighbors(twice, 1, PG::parameters::duplicates(PG::Duplicates_policy::reject)),
                  PG::Invalid_input);
  // Fewer than two sites: no edge, no error, for the unit disk graph.
  CHECK(PG::make_unit_disk_graph(std::vector<K::Point_2>{{1, 1}, {1, 1}}, 1.0).edges.empty());
}

TEST_CASE("clustered input: the kd-tree fallback gives the grid's result", "[influence][api]")
{
  // Half of the points in a cube 1e-6 the size of the bounding box.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<K::Point_3> pts;
  for(int i = 0; i < 6000; ++i) {
    if(i % 2) pts.emplace_back(0.5 + 1e-6 * u(rng), 0.25 + 1e-6 * u(rng), 0.75 + 1e-6 * u(rng));
    else pts.emplace_back(u(rng), u(rng), u(rng));
  }
  const Edges automatic = PG::make_r_sphere_of_influence_graph(pts, 3).edges;
  CHECK(PG::make_r_sphere_of_influence_graph(pts, 3, PG::parameters::spatial_index(PG::Spatial_index::grid)).edges == automatic);
  CHECK(PG::make_r_sphere_of_influence_graph(pts, 3, PG::parameters::spatial_index(PG::Spatial_index::kd_tree)).edges == automatic);
  CHECK(PG::k_nearest_neighbors(pts, 4).neighbors ==
        PG::k_nearest_neighbors(pts, 4, PG::parameters::spatial_index(PG::Spatial_index::grid)).neighbors);
}

namespace {

using Coordinates = std::vector<std::vector<double>>;

template <class Point>
std::vector<Point> to_points(const Coordinates& c)
{
  std::vector<Point> out;
  for(const std::vector<double>& x : c) {
    if constexpr(std::is_same<Point, KD::Point_d>::value) out.emplace_back(x.begin(), x.end());
    else if constexpr(Point::Ambient_dimension::value == 2) out.emplace_back(x[0], x[1]);
    else out.emplace_back(x[0], x[1], x[2]);
  }
  return out;
}

// n points of [0, scale)^d, uniform or (lattice) on the integer lattice times scale / 16, which
// makes many ties (n at most 16^d); the spacing of uniform points is about scale n^(-1/d).
Coordinates spread_points(int d, std::size_t n, double scale, bool lattice, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  const int side = int(std::ceil(std::pow(double(n), 1.0 / d)));
  Coordinates c;
  for(std::size_t i = 0; i < n; ++i) {
    std::vector<double> x(static_cast<std::size_t>(d));
    std::size_t rest = i;
    for(double& v : x) {
      if(lattice) {
        v = double(rest % std::size_t(side)) * (scale / 16);
        rest /= std::size_t(side);
      } else v = u(rng) * scale;
    }
    c.push_back(x);
  }
  return c;
}

// Every graph of the influence family on `c` against the oracle; the spatial indices in 2D and 3D.
template <class Point>
void check_against_oracle(const Coordinates& c, double radius, const std::string& what)
{
  INFO(what);
  const std::vector<Point> pts = to_points<Point>(c);
  const pg_influence_oracle::Influence_oracle o(c);
  std::vector<std::size_t> knn;
  for(const auto& row : o.k_nearest_neighbors(4)) knn.insert(knn.end(), row.begin(), row.end());
  std::vector<std::size_t> ncn;
  for(const auto& row : o.nearest_centroid_neighbors(3)) ncn.insert(ncn.end(), row.begin(), row.end());
  const Edges sig = o.sphere_of_influence_graph(1, false), rsig = o.sphere_of_influence_graph(3, true);
  const Edges udg = o.unit_disk_graph(pg_influence_oracle::Q(radius) * pg_influence_oracle::Q(radius), false);
  const bool grid = c.front().size() <= 3;
  for(PG::Spatial_index index : {PG::Spatial_index::automatic, PG::Spatial_index::grid, PG::Spatial_index::kd_tree}) {
    if(!grid && index == PG::Spatial_index::grid) continue;
    const auto np = PG::parameters::spatial_index(index);
    CHECK(PG::k_nearest_neighbors(pts, 4, np).neighbors == knn);
    CHECK(PG::make_sphere_of_influence_graph(pts, np).edges == sig);
    CHECK(PG::make_r_sphere_of_influence_graph(pts, 3, np.strict(true)).edges == rsig);
    CHECK(PG::make_unit_disk_graph(pts, radius, np).edges == udg);
  }
  CHECK(PG::nearest_centroid_neighbors(pts, 3).neighbors == ncn);
}

// Spread points with one far point: on the diagonal at `far` (negative: below the others, where
// the lower corner of the bounding box is that point).
template <class Point>
void check_outliers(int d, std::size_t n, unsigned seed)
{
  for(const bool lattice : {false, true}) {
    const Coordinates base = spread_points(d, n, 1.0, lattice, seed);
    const double spacing = std::pow(double(n), -1.0 / d);
    for(const double far : {1e3 * spacing, 1e12 * spacing, 3.4e38 * spacing, 3.4e38, -1e12 * spacing, -3.4e38}) {
      Coordinates c = base;
      c.insert(c.begin() + std::ptrdiff_t(n / 2), std::vector<double>(std::size_t(d), far));
      check_against_oracle<Point>(c, 1.5 * spacing,
                                  std::to_string(d) + "D, " + (lattice ? "lattice" : "uniform") + ", outlier at " + std::to_string(far));
    }
  }
}

// The structure that the k-NN search of `c` builds (automatic choice).
template <class Point>
std::string knn_structure(const Coordinates& c)
{
  namespace I = PG::internal;
  const std::vector<Point> pts = to_points<Point>(c);
  const auto input = I::read_input_sites(pts, CGAL::parameters::default_values());
  const I::Approximate_frame frame = I::influence_frame_of(input);
  return I::make_influence_sites<CGAL::Sequential_tag>(input, frame, PG::Spatial_index::automatic, I::points_per_cell(8))
    ->structure_name();
}

} // namespace

TEST_CASE("one far outlier: the searches keep the uniform grid, over the bulk of the points", "[influence][outliers]")
{
  for(const double far : {1e3, 1e12, 3.4e38, -3.4e38}) {
    INFO("outlier at " << far << " times the spacing");
    Coordinates c2 = spread_points(2, 4000, 1.0, false, 41);
    c2.insert(c2.begin() + 7, std::vector<double>(2, far / std::sqrt(4000.0)));
    CHECK(knn_structure<K::Point_2>(c2) == "grid");
    Coordinates c3 = spread_points(3, 4000, 1.0, false, 42);
    c3.push_back(std::vector<double>(3, far / std::cbrt(4000.0)));
    CHECK(knn_structure<K::Point_3>(c3) == "grid");
  }
  // a few far points keep the grid; more, from each of which the grid search could visit every
  // cell, or points that are clustered, take the kd-tree
  const Coordinates base = spread_points(2, 20000, 1.0, false, 45);
  for(const int far_points : {16, 18}) {
    Coordinates c2 = base;
    for(int j = 0; j < far_points; ++j) c2.push_back({1e12 * (j + 1), -1e12 * j});
    CHECK(knn_structure<K::Point_2>(c2) == (far_points <= 16 ? "grid" : "kd-tree"));
  }
  Coordinates c = spread_points(3, 2000, 1.0, false, 43);
  const Coordinates tiny = spread_points(3, 2000, 1e-9, false, 44);
  c.insert(c.end(), tiny.begin(), tiny.end());
  CHECK(knn_structure<K::Point_3>(c) == "kd-tree");
}

TEST_CASE("one far outlier: the graphs equal the exact oracle", "[influence][outliers]")
{
  check_outliers<K::Point_2>(2, 144, 21);
  check_outliers<K::Point_3>(3, 125, 22);
  check_outliers<KD::Point_d>(5, 100, 23);
}

TEST_CASE("a cluster of tiny coordinates near 0 and one huge point: the graphs equal the exact oracle", "[influence][outliers]")
{
  for(const double tiny : {1e-30, 1e-150, 1e-300}) {
    for(const double huge : {1e30, 3.4e38, 1e300}) {
      Coordinates c = spread_points(2, 100, tiny, false, 31);
      c.push_back({huge, huge});
      check_against_oracle<K::Point_2>(c, 0.15 * tiny, "2D cluster of size " + std::to_string(tiny) + ", outlier at " + std::to_string(huge));
      // the radius is the lattice step: lattice neighbours are at R or within a rounding of it
      Coordinates c3 = spread_points(3, 64, tiny, true, 32);
      c3.push_back({-huge, huge, 0});
      check_against_oracle<K::Point_3>(c3, tiny / 16, "3D lattice of size " + std::to_string(tiny) + ", outlier at " + std::to_string(huge));
    }
  }
  // an exact kernel: the conversion error of the far point's coordinates is part of the bounds
  Coordinates c = spread_points(2, 60, 1.0, true, 33);
  c.push_back({3.4e38, 1});
  const pg_influence_oracle::Influence_oracle o(c);
  std::vector<EK::Point_2> exact;
  for(const auto& x : c) exact.emplace_back(x[0], x[1]);
  std::vector<std::size_t> knn;
  for(const auto& row : o.k_nearest_neighbors(4)) knn.insert(knn.end(), row.begin(), row.end());
  CHECK(PG::k_nearest_neighbors(exact, 4).neighbors == knn);
  CHECK(PG::make_r_sphere_of_influence_graph(exact, 2).edges == o.sphere_of_influence_graph(2, false));
}

TEST_CASE("parallel runs give the sequential result", "[influence][parallel]")
{
  const std::vector<K::Point_3> pts = random_points_3(30000, 11);
  CHECK(PG::make_r_sphere_of_influence_graph<CGAL::Parallel_if_available_tag>(pts, 3, PG::parameters::prune_factor(1.0)).edges ==
        PG::make_r_sphere_of_influence_graph(pts, 3, PG::parameters::prune_factor(1.0)).edges);
  CHECK(PG::make_unit_disk_graph<CGAL::Parallel_if_available_tag>(pts, 0.03).edges == PG::make_unit_disk_graph(pts, 0.03).edges);
  CHECK(PG::k_nearest_neighbors<CGAL::Parallel_if_available_tag>(pts, 8).neighbors == PG::k_nearest_neighbors(pts, 8).neighbors);
  CHECK(PG::nearest_centroid_neighbors<CGAL::Parallel_if_available_tag>(pts, 8).neighbors ==
        PG::nearest_centroid_neighbors(pts, 8).neighbors);
}

TEST_CASE("hop-weighted shortest paths", "[influence][paths]")
{
  // A unit square 0-1-2-3 with the diagonal 0-2 of length 2 (longer than the detour... equal to it).
  PG::Weighted_boost_graph g(5);
  boost::add_edge(0, 1, 1.0, g);
  boost::add_edge(1, 2, 1.0, g);
  boost::add_edge(2, 3, 1.0, g);
  boost::add_edge(3, 0, 1.0, g);
  boost::add_edge(0, 2, 2.0, g);
  const PG::Hop_weighted_paths paths = PG::hop_weighted_shortest_paths(g, 0);
  CHECK(paths.length[2] == 2.0);
  CHECK(paths.hops[2] == 1); // equal lengths: the path with fewer hops
  CHECK(paths.predecessor[2] == 0);
  CHECK(paths.distance(2) == 2.0);
  CHECK(paths.distance(1) == 1.0);
  CHECK(paths.hops[4] == PG::Hop_weighted_paths::unreachable);
  CHECK(paths.distance(4) == std::numeric_limits<double>::infinity());
  const PG::Hop_weighted_paths bounded = PG::hop_weighted_shortest_paths(g, 1, 1.5);
  CHECK(bounded.hops[3] == PG::Hop_weighted_paths::unreachable); // 2 away from vertex 1
  CHECK(bounded.hops[0] == 1);

  // On an r-SIG: with virtual edges the far side of a gap is reached.
  std::vector<K::Point_2> line = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {10, 0}, {11, 0}, {12, 0}, {13, 0}};
  const PG::Influence_graph sig = PG::make_r_sphere_of_influence_graph(line, 4, PG::parameters::prune_factor(0.0));
  REQUIRE(!sig.virtual_edges().empty());
  const auto real = PG::hop_weighted_shortest_paths(PG::to_weighted_boost_graph(line, sig, false), 0);
  const auto all = PG::hop_weighted_shortest_paths(PG::to_weighted_boost_graph(line, sig, true), 0);
  std::size_t reached_real = 0, reached_all = 0;
  for(std::size_t v = 0; v < line.size(); ++v) {
    reached_real += real.hops[v] != PG::Hop_weighted_paths::unreachable;
    reached_all += all.hops[v] != PG::Hop_weighted_paths::unreachable;
  }
  CHECK(reached_all == line.size());
  CHECK(reached_real <= reached_all);
}

TEST_CASE("the linear edge sort equals std::sort", "[influence][internal]")
{
  namespace PGI = PG::internal;
  std::mt19937_64 rng(5);
  for(const std::size_t n : {std::size_t(2), std::size_t(5000), std::size_t(70000)}) {
    // many short runs, some long ones (more than 16 edges of one smaller endpoint), repeated edges,
    // several blocks of 4096 smaller endpoints
    std::uniform_int_distribution<std::size_t> any(0, n - 1);
    Edges edges;
    for(std::size_t k = 0; k < 3 * n; ++k) {
      const std::size_t i = any(rng), j = any(rng);
      if(i != j) edges.emplace_back((std::min)(i, j), (std::max)(i, j));
    }
    for(std::size_t k = 0; k < 40 && n > 2; ++k) edges.emplace_back(1, 2 + any(rng) % (n - 2));
    Edges expected = edges;
    std::sort(expected.begin(), expected.end());
    Edges sorted = edges;
    PGI::sort_input_edges_in_place<CGAL::Sequential_tag>(sorted, n);
    CHECK(sorted == expected);
    sorted = edges;
    PGI::sort_input_edges_in_place<CGAL::Parallel_if_available_tag>(sorted, n);
    CHECK(sorted == expected);

    // through internal ids: id t stands for input index index[t]; edges in three vectors, one empty
    std::vector<std::size_t> index(n);
    for(std::size_t t = 0; t < n; ++t) index[t] = n - 1 - t;
    std::vector<Edges> chunks(3);
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> narrow(3);
    for(std::size_t k = 0; k < edges.size(); ++k) {
      const PG::Edge local(n - 1 - edges[k].second, n - 1 - edges[k].first); // larger id first
      chunks[k % 2 == 0 ? 0 : 2].push_back(local);
      narrow[k % 2 == 0 ? 0 : 2].emplace_back(std::uint32_t(local.first), std::uint32_t(local.second));
    }
    CHECK(PGI::sorted_input_edges<CGAL::Sequential_tag>(std::move(chunks), index) == expected);
    CHECK(PGI::sorted_input_edges<CGAL::Sequential_tag>(narrow, index) == expected);
  }
  Edges none;
  PG::internal::sort_input_edges_in_place<CGAL::Sequential_tag>(none, 0);
  CHECK(none.empty());
}

TEST_CASE("huge-page vectors behave as vectors", "[influence][internal]")
{
  namespace PGI = PG::internal;
  // below and above the size from which blocks are mapped on their own (128 KiB)
  for(const std::size_t n : {std::size_t(0), std::size_t(1000), std::size_t(20000), std::size_t(100000), std::size_t(3000000)}) {
    PGI::Huge_page_vector<std::uint32_t> v(n);
    for(std::size_t i = 0; i < n; ++i) v[i] = std::uint32_t(i * 7);
    PGI::Huge_page_vector<std::uint32_t> copy = v;
    copy.push_back(1); // regrows into a new block
    REQUIRE(copy.size() == n + 1);
    bool same = true;
    for(std::size_t i = 0; i < n; ++i) same = same && copy[i] == std::uint32_t(i * 7) && v[i] == copy[i];
    CHECK(same);
#if defined(__linux__)
    if(n * sizeof(std::uint32_t) >= PGI::huge_page_threshold_bytes)
      CHECK(reinterpret_cast<std::uintptr_t>(v.data()) % PGI::huge_page_bytes == 0);
#endif
    std::vector<std::uint32_t> plain(v.begin(), v.end());
    PGI::reserve_on_huge_pages(plain, 2 * n + 1);
    CHECK(plain.capacity() >= 2 * n + 1);
    CHECK(std::equal(plain.begin(), plain.end(), v.begin(), v.end()));
  }
}
