// The public interface: every builder with several kernels, point ranges with property maps,
// the triangulation overloads, named parameters, duplicates, errors, the parallel path and the
// Boost.Graph views. Correctness against the exact oracle is in test/property.

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/proximity_graphs.h>

#include <boost/graph/connected_components.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Epick K;
typedef CGAL::Epeck EK;
typedef CGAL::Simple_cartesian<double> SC;
using Edges = std::vector<PG::Edge>;

namespace {

template <class Point>
std::vector<Point> random_points(std::size_t n, unsigned seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> pts;
  for(std::size_t i = 0; i < n; ++i) {
    if constexpr(CGAL::Ambient_dimension<Point>::value == 2) pts.emplace_back(u(rng), u(rng));
    else pts.emplace_back(u(rng), u(rng), u(rng));
  }
  return pts;
}

template <class Point>
Edges all_graph_sizes(const std::vector<Point>& pts)
{
  Edges sizes;
  sizes.emplace_back(0, PG::make_delaunay_graph(pts).edges.size());
  sizes.emplace_back(1, PG::make_delaunay_triangulation_edges(pts).edges.size());
  sizes.emplace_back(2, PG::make_gabriel_graph(pts).edges.size());
  sizes.emplace_back(3, PG::make_relative_neighborhood_graph(pts).edges.size());
  sizes.emplace_back(4, PG::make_beta_skeleton(pts, 1.5).edges.size());
  sizes.emplace_back(5, PG::make_euclidean_minimum_spanning_tree(pts).edges.size());
  return sizes;
}

} // namespace

TEST_CASE("square with centre: hand-checked graphs", "[api]")
{
  // Corners 0..3 of a 2x2 square and its centre 4. The centre is strictly inside the diagonals'
  // diametral balls, so no diagonal is Gabriel; each side's ball has the centre on its boundary.
  const std::vector<K::Point_2> pts = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};
  const Edges spokes_and_sides = {{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 3}, {2, 4}, {3, 4}};
  CHECK(PG::make_delaunay_graph(pts).edges == spokes_and_sides);
  CHECK(PG::make_gabriel_graph(pts).edges == spokes_and_sides);
  CHECK(PG::make_gabriel_graph(pts, PG::parameters::neighborhood(PG::Neighborhood::closed)).edges ==
        Edges({{0, 4}, {1, 4}, {2, 4}, {3, 4}}));
  // RNG: a side (length 2) has the centre at distance sqrt(2) < 2 from both ends: removed.
  CHECK(PG::make_relative_neighborhood_graph(pts).edges == Edges({{0, 4}, {1, 4}, {2, 4}, {3, 4}}));
  CHECK(PG::make_euclidean_minimum_spanning_tree(pts).edges == Edges({{0, 4}, {1, 4}, {2, 4}, {3, 4}}));
}

TEST_CASE("all builders with Epick, Epeck and Simple_cartesian agree on random input", "[api]")
{
  const auto pk = random_points<K::Point_3>(300, 1);
  std::vector<EK::Point_3> pe;
  std::vector<SC::Point_3> ps;
  for(const auto& p : pk) {
    pe.emplace_back(p.x(), p.y(), p.z());
    ps.emplace_back(p.x(), p.y(), p.z());
  }
  CHECK(PG::make_gabriel_graph(pk).edges == PG::make_gabriel_graph(pe).edges);
  CHECK(PG::make_relative_neighborhood_graph(pk).edges == PG::make_relative_neighborhood_graph(pe).edges);
  CHECK(PG::make_beta_skeleton(pk, 1.5).edges == PG::make_beta_skeleton(pe, 1.5).edges);
  CHECK(PG::make_euclidean_minimum_spanning_tree(pk).edges == PG::make_euclidean_minimum_spanning_tree(pe).edges);
  CHECK(PG::make_delaunay_graph(pk).edges == PG::make_delaunay_graph(pe).edges);
  // random doubles are in general position: the floating-point kernel gets the same answer here
  CHECK(PG::make_gabriel_graph(ps).edges == PG::make_gabriel_graph(pk).edges);
  const auto k2 = random_points<K::Point_2>(300, 2);
  CHECK(all_graph_sizes(k2).size() == 6);
}

TEST_CASE("point maps, output iterators and named parameters", "[api]")
{
  const auto pts = random_points<K::Point_2>(200, 3);
  std::vector<std::tuple<int, K::Point_2>> tagged;
  for(std::size_t i = 0; i < pts.size(); ++i) tagged.emplace_back(int(i), pts[i]);
  const CGAL::Nth_of_tuple_property_map<1, std::tuple<int, K::Point_2>> map;

  const Edges plain = PG::make_gabriel_graph(pts).edges;
  Edges via_map;
  PG::gabriel_graph(tagged, std::back_inserter(via_map), PG::parameters::point_map(map));
  CHECK(via_map == plain);

  // package options first, then CGAL's
  Edges closed_via_map;
  std::vector<std::vector<std::size_t>> groups;
  PG::gabriel_graph(tagged, std::back_inserter(closed_via_map),
                    PG::parameters::neighborhood(PG::Neighborhood::closed)
                      .duplicates(PG::Duplicates_policy::reject)
                      .duplicate_groups_output(std::back_inserter(groups))
                      .point_map(map));
  CHECK(closed_via_map == PG::make_gabriel_graph(pts, PG::parameters::neighborhood(PG::Neighborhood::closed)).edges);
  CHECK(groups.empty());

  // geom_traits given explicitly
  const PG::Proximity_graph_traits_2<K> traits;
  CHECK(PG::make_gabriel_graph(pts, PG::parameters::geom_traits(traits)).edges == plain);
}

TEST_CASE("a CGAL::Point_set_3 through its point map", "[api]")
{
  const auto pts = random_points<K::Point_3>(300, 9);
  CGAL::Point_set_3<K::Point_3> set;
  for(const auto& p : pts) set.insert(p);
  Edges via_set;
  PG::relative_neighborhood_graph(set, std::back_inserter(via_set), PG::parameters::point_map(set.point_map()));
  CHECK(via_set == PG::make_relative_neighborhood_graph(pts).edges);
  CHECK(PG::make_euclidean_minimum_spanning_tree(set, PG::parameters::point_map(set.point_map())).edges ==
        PG::make_euclidean_minimum_spanning_tree(pts).edges);
}

TEST_CASE("existing triangulations", "[api]")
{
  typedef CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K> Vb;
  typedef CGAL::Triangulation_data_structure_3<Vb> Tds;
  typedef CGAL::Delaunay_triangulation_3<K, Tds> DT3;
  const auto pts = random_points<K::Point_3>(400, 4);
  std::vector<std::pair<K::Point_3, std::size_t>> with_index;
  for(std::size_t i = 0; i < pts.size(); ++i) with_index.emplace_back(pts[i], i);
  const DT3 dt(with_index.begin(), with_index.end());

  Edges e;
  PG::gabriel_graph(dt, std::back_inserter(e));
  CHECK(e == PG::make_gabriel_graph(pts).edges);
  e.clear();
  PG::relative_neighborhood_graph(dt, std::back_inserter(e));
  CHECK(e == PG::make_relative_neighborhood_graph(pts).edges);
  e.clear();
  PG::beta_skeleton(dt, 1.5, std::back_inserter(e), PG::parameters::neighborhood(PG::Neighborhood::closed));
  CHECK(e == PG::make_beta_skeleton(pts, 1.5, PG::parameters::neighborhood(PG::Neighborhood::closed)).edges);
  e.clear();
  PG::euclidean_minimum_spanning_tree(dt, std::back_inserter(e));
  CHECK(e == PG::make_euclidean_minimum_spanning_tree(pts).edges);
  e.clear();
  PG::delaunay_triangulation_edges(dt, std::back_inserter(e));
  CHECK(e.size() == dt.number_of_finite_edges());

  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb2;
  typedef CGAL::Triangulation_data_structure_2<Vb2> Tds2;
  typedef CGAL::Delaunay_triangulation_2<K, Tds2> DT2;
  const auto p2 = random_points<K::Point_2>(400, 5);
  std::vector<std::pair<K::Point_2, std::size_t>> w2;
  for(std::size_t i = 0; i < p2.size(); ++i) w2.emplace_back(p2[i], i);
  const DT2 dt2(w2.begin(), w2.end());
  e.clear();
  PG::delaunay_graph(dt2, std::back_inserter(e));
  CHECK(e == PG::make_delaunay_graph(p2).edges);

  // an exact rational beta on an exact kernel's triangulation
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, EK> EVb;
  typedef CGAL::Delaunay_triangulation_2<EK, CGAL::Triangulation_data_structure_2<EVb>> EDT2;
  std::vector<std::pair<EK::Point_2, std::size_t>> ew;
  std::vector<EK::Point_2> ep;
  for(std::size_t i = 0; i < 200; ++i) {
    ep.emplace_back(p2[i].x(), p2[i].y());
    ew.emplace_back(ep.back(), i);
  }
  const EDT2 edt(ew.begin(), ew.end());
  e.clear();
  PG::beta_skeleton(edt, EK::FT(4) / 3, std::back_inserter(e));
  CHECK(e == PG::make_beta_skeleton(ep, EK::FT(4) / 3).edges);
}

TEST_CASE("duplicates are merged onto the lowest index, or rejected", "[api]")
{
  const std::vector<K::Point_2> pts = {{1, 1}, {0, 0}, {1, 1}, {3, 0}, {0, 0}, {1, 1}};
  const PG::Edge_list g = PG::make_delaunay_graph(pts);
  CHECK(g.number_of_points == 6);
  CHECK(g.duplicate_groups == std::vector<std::vector<std::size_t>>({{0, 2, 5}, {1, 4}}));
  CHECK(g.edges == Edges({{0, 1}, {0, 3}, {1, 3}}));
  CHECK_THROWS_AS(PG::make_gabriel_graph(pts, PG::parameters::duplicates(PG::Duplicates_policy::reject)),
                  PG::Invalid_input);
  try {
    PG::make_gabriel_graph(pts, PG::parameters::duplicates(PG::Duplicates_policy::reject));
  } catch(const PG::Invalid_input& e) {
    CHECK(e.index() == 2); // the first point that repeats an earlier one
  }
}

TEST_CASE("bad input throws Invalid_input", "[api]")
{
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  std::vector<K::Point_3> pts = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  CHECK_THROWS_AS(PG::make_beta_skeleton(pts, 0.99), PG::Invalid_input);
  CHECK_THROWS_AS(PG::make_beta_skeleton(pts, nan), PG::Invalid_input);
  CHECK_THROWS_AS(PG::make_beta_skeleton(pts, inf), PG::Invalid_input);
  pts.emplace_back(nan, 0, 0);
  CHECK_THROWS_AS(PG::make_gabriel_graph(pts), PG::Invalid_input);
  pts.back() = K::Point_3(0, inf, 0);
  try {
    PG::make_delaunay_graph(pts);
    FAIL("no exception");
  } catch(const PG::Invalid_input& e) {
    CHECK(e.index() == 4);
  }
}

TEST_CASE("fewer than two sites, collinear and coplanar input", "[api]")
{
  const std::vector<K::Point_3> none, one = {{1, 2, 3}}, same = {{1, 2, 3}, {1, 2, 3}};
  CHECK(PG::make_gabriel_graph(none).edges.empty());
  CHECK(PG::make_relative_neighborhood_graph(one).edges.empty());
  CHECK(PG::make_euclidean_minimum_spanning_tree(same).edges.empty());
  CHECK(PG::make_delaunay_graph(same).duplicate_groups.size() == 1);

  const std::vector<K::Point_3> line = {{3, 3, 3}, {0, 0, 0}, {2, 2, 2}, {1, 1, 1}};
  const Edges path = {{0, 2}, {1, 3}, {2, 3}};
  CHECK(PG::make_delaunay_graph(line).edges == path);
  CHECK(PG::make_gabriel_graph(line, PG::parameters::neighborhood(PG::Neighborhood::closed)).edges == path);
  CHECK(PG::make_relative_neighborhood_graph(line).edges == path);
  CHECK(PG::make_euclidean_minimum_spanning_tree(line).edges == path);

  // a co-circular square in a tilted plane of 3D space
  const std::vector<K::Point_3> square = {{0, 0, 0}, {1, 0, 1}, {1, 1, 1}, {0, 1, 0}};
  CHECK(PG::make_delaunay_graph(square).edges.size() == 6);
  CHECK(PG::make_gabriel_graph(square).edges.size() == 6);
  CHECK(PG::make_delaunay_triangulation_edges(square).edges.size() == 5);
  CHECK(PG::make_gabriel_graph(square, PG::parameters::neighborhood(PG::Neighborhood::closed)).edges.size() == 4);
}

TEST_CASE("parallel runs give the same edges as sequential runs", "[api][parallel]")
{
  const auto p3 = random_points<K::Point_3>(20000, 6);
  CHECK(PG::make_gabriel_graph<CGAL::Parallel_if_available_tag>(p3).edges == PG::make_gabriel_graph(p3).edges);
  CHECK(PG::make_relative_neighborhood_graph<CGAL::Parallel_if_available_tag>(p3).edges ==
        PG::make_relative_neighborhood_graph(p3).edges);
  CHECK(PG::make_euclidean_minimum_spanning_tree<CGAL::Parallel_if_available_tag>(p3).edges ==
        PG::make_euclidean_minimum_spanning_tree(p3).edges);
  const auto p2 = random_points<K::Point_2>(20000, 7);
  CHECK(PG::make_delaunay_graph<CGAL::Parallel_if_available_tag>(p2).edges == PG::make_delaunay_graph(p2).edges);
  CHECK(PG::make_beta_skeleton<CGAL::Parallel_if_available_tag>(p2, 2.5).edges == PG::make_beta_skeleton(p2, 2.5).edges);
}

TEST_CASE("Boost.Graph views", "[api][bgl]")
{
  const auto pts = random_points<K::Point_2>(500, 8);
  const PG::Edge_list rng = PG::make_relative_neighborhood_graph(pts);
  const PG::Boost_graph g = PG::to_boost_graph(rng);
  CHECK(boost::num_vertices(g) == pts.size());
  CHECK(boost::num_edges(g) == rng.edges.size());
  std::vector<int> component(pts.size());
  CHECK(boost::connected_components(g, component.data()) == 1); // the RNG is connected

  const PG::Weighted_boost_graph w = PG::to_weighted_boost_graph(pts, rng);
  std::vector<double> dist(pts.size());
  boost::dijkstra_shortest_paths(w, 0, boost::distance_map(dist.data()));
  for(std::size_t i = 1; i < pts.size(); ++i) // a path is never shorter than the straight line
    CHECK(dist[i] >= std::sqrt(CGAL::squared_distance(pts[0], pts[i])) * (1 - 1e-12));
}
