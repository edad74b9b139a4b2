// The table of graph kinds and what is built from it: graph_kinds() against the enum, make_graph()
// against each graph's own function, the training graphs (and the precedence of an explicit named
// parameter over Training_graph_options), Delaunay_graph_builder against the functions, and the
// input layer's duplicate groups and directed neighbour edges.

#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/proximity_graphs.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <variant>
#include <vector>

namespace PG = CGAL::Proximity_graphs;

namespace {

typedef CGAL::Epick K;
using Edges = std::vector<PG::Edge>;

// A 6 x 5 integer grid (co-circular squares) with two duplicated points and a few random ones.
std::vector<K::Point_2> grid_with_duplicates()
{
  std::vector<K::Point_2> p;
  for(int x = 0; x < 6; ++x)
    for(int y = 0; y < 5; ++y) p.emplace_back(x, y);
  p.emplace_back(2, 3);
  p.emplace_back(4, 1);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1, 7);
  for(int i = 0; i < 12; ++i) p.emplace_back(u(random), u(random));
  return p;
}

Edges edges_of(const PG::Any_graph& g)
{
  if(const auto* e = std::get_if<PG::Edge_list>(&g)) return e->edges;
  if(const auto* s = std::get_if<PG::Influence_graph>(&g)) return s->edges;
  return PG::directed_neighbor_edges(std::get<PG::Nearest_neighbor_lists>(g));
}

} // namespace

TEST_CASE("graph_kinds() lists every kind once, in the order of the enum", "[api][graph_kinds]")
{
  const auto& table = PG::graph_kinds();
  REQUIRE(table.size() == std::size_t(PG::Graph_kind::nearest_centroid_neighbors) + 1);
  std::set<std::string> names;
  for(std::size_t i = 0; i < table.size(); ++i) {
    const PG::Graph_kind_info& g = table[i];
    CHECK(std::size_t(g.kind) == i);
    CHECK(&PG::graph_kind_info(g.kind) == &g);
    CHECK(names.insert(g.name).second);
    if(g.alias != nullptr) CHECK(names.insert(g.alias).second);
    CHECK(PG::find_graph_kind(g.name) == &g);
    CHECK((g.required & ~g.parameters) == 0u); // a required parameter is one it takes
    CHECK(g.accepts_dimension(2));
    CHECK_FALSE(g.accepts_dimension(1));
    CHECK((g.editing ? g.cleaning : true)); // what edits also cleans
  }
  CHECK(PG::find_graph_kind("rsig")->kind == PG::Graph_kind::sphere_of_influence);
  CHECK(PG::find_graph_kind("no such graph") == nullptr);
  CHECK(PG::graph_kind_info(PG::Graph_kind::delaunay).accepts_dimension(6));
  CHECK_FALSE(PG::graph_kind_info(PG::Graph_kind::delaunay).accepts_dimension(7));
  CHECK(PG::graph_kind_info(PG::Graph_kind::gabriel).accepts_dimension(40));
}

TEST_CASE("make_graph() builds what each graph's own function builds", "[api][graph_kinds]")
{
  const std::vector<K::Point_2> p = grid_with_duplicates();
  PG::Graph_arguments<double> a;
  a.beta = 1.5;
  a.r = 2;
  a.radius = 1.5;
  a.k = 3;
  for(const PG::Neighborhood policy : {PG::Neighborhood::open, PG::Neighborhood::closed}) {
    a.neighborhood = policy;
    const auto np = PG::parameters::neighborhood(policy);
    CHECK(edges_of(PG::make_graph(PG::Graph_kind::delaunay, p, a)) == PG::make_delaunay_graph(p).edges);
    CHECK(edges_of(PG::make_graph(PG::Graph_kind::delaunay_triangulation, p, a)) ==
          PG::make_delaunay_triangulation_edges(p).edges);
    CHECK(edges_of(PG::make_graph(PG::Graph_kind::gabriel, p, a)) == PG::make_gabriel_graph(p, np).edges);
    CHECK(edges_of(PG::make_graph(PG::Graph_kind::relative_neighborhood, p, a)) ==
          PG::make_relative_neighborhood_graph(p, np).edges);
    CHECK(edges_of(PG::make_graph(PG::Graph_kind::beta_skeleton, p, a)) == PG::make_beta_skeleton(p, 1.5, np).edges);
  }
  CHECK(edges_of(PG::make_graph(PG::Graph_kind::minimum_spanning_tree, p, a)) ==
        PG::make_euclidean_minimum_spanning_tree(p).edges);
  CHECK(edges_of(PG::make_graph(PG::Graph_kind::sphere_of_influence, p, a)) ==
        PG::make_r_sphere_of_influence_graph(p, 2).edges);
  CHECK(edges_of(PG::make_graph(PG::Graph_kind::unit_disk, p, a)) == PG::make_unit_disk_graph(p, 1.5).edges);
  CHECK(edges_of(PG::make_graph(PG::Graph_kind::k_nearest_neighbors, p, a)) ==
        PG::directed_neighbor_edges(PG::k_nearest_neighbors(p, 3)));
  a.symmetry = PG::Knn_graph_kind::mutual;
  CHECK(edges_of(PG::make_graph(PG::Graph_kind::nearest_centroid_neighbors, p, a)) ==
        PG::k_nearest_neighbor_graph(PG::nearest_centroid_neighbors(p, 3), PG::Knn_graph_kind::mutual).edges);

  // pruning and strictness through the arguments, and an explicit named parameter over them
  a.prune_factor = 0.5;
  a.strict = true;
  const auto pruned = std::get<PG::Influence_graph>(PG::make_graph(PG::Graph_kind::sphere_of_influence, p, a));
  const auto direct = PG::make_r_sphere_of_influence_graph(p, 2, PG::parameters::prune_factor(0.5).strict(true));
  CHECK(pruned.edges == direct.edges);
  CHECK(pruned.is_virtual == direct.is_virtual);
  const auto named = std::get<PG::Influence_graph>(
    PG::make_graph(PG::Graph_kind::sphere_of_influence, p, a, PG::parameters::strict(false).prune_factor(3.0)));
  const auto named_direct = PG::make_r_sphere_of_influence_graph(p, 2, PG::parameters::prune_factor(3.0));
  CHECK(named.edges == named_direct.edges);
  CHECK(named.is_virtual == named_direct.is_virtual);
  CHECK(named.prune_threshold == named_direct.prune_threshold);
  CHECK(named.prune_threshold != pruned.prune_threshold);
  // the neighbourhood too: the closed Gabriel graph of the grid has fewer edges than the open one
  a.neighborhood = PG::Neighborhood::open;
  const Edges by_name = edges_of(
    PG::make_graph(PG::Graph_kind::gabriel, p, a, PG::parameters::neighborhood(PG::Neighborhood::closed)));
  CHECK(by_name == PG::make_gabriel_graph(p, PG::parameters::neighborhood(PG::Neighborhood::closed)).edges);
  CHECK(by_name != PG::make_gabriel_graph(p).edges);
  CHECK(named.edges != pruned.edges); // the grid's ties: closed and strict tests differ here

  CHECK_THROWS_AS(PG::make_graph(PG::Graph_kind::unit_disk, p, PG::Graph_arguments<double>()), PG::Invalid_input);
  CHECK_THROWS_AS(PG::make_graph(PG::Graph_kind::k_nearest_neighbors, p, PG::Graph_arguments<double>()),
                  PG::Invalid_input);
}

TEST_CASE("training graphs: every cleaning kind, the others refused, named parameters first", "[api][graph_kinds]")
{
  const std::vector<K::Point_2> p = grid_with_duplicates();
  for(const PG::Graph_kind_info& g : PG::graph_kinds()) {
    PG::Training_graph_options o;
    o.graph = g.kind;
    if(!g.cleaning) {
      CHECK_THROWS_AS(PG::make_training_neighborhoods(p, o), PG::Invalid_input);
      continue;
    }
    const PG::Training_neighborhoods nb = PG::make_training_neighborhoods(p, o);
    REQUIRE(nb.size() == p.size());
    // coincident samples are each other's neighbours and have the same other neighbours
    const std::size_t a = 2 * 5 + 3, b = 30; // (2, 3) and its copy
    CHECK(std::count(nb.neighbors[a].begin(), nb.neighbors[a].end(), b) == 1);
    CHECK(std::count(nb.neighbors[b].begin(), nb.neighbors[b].end(), a) == 1);
    std::vector<std::size_t> others_a, others_b;
    for(std::size_t j : nb.neighbors[a]) if(j != b) others_a.push_back(j);
    for(std::size_t j : nb.neighbors[b]) if(j != a) others_b.push_back(j);
    CHECK(others_a == others_b);
    CHECK(others_a.size() >= 2);
    // the sites' neighbours are those of the graph: j is a neighbour of a site i iff (i, j) is
    // an edge of the graph (in either direction for the undirected ones), with every point at j
    PG::Graph_arguments<double> args;
    args.k = o.k;
    args.r = o.r;
    const Edges e = edges_of(PG::make_graph(g.kind, p, args));
    const bool directed = g.result == PG::Graph_result::nearest_neighbor_lists;
    // points 30 and 31 repeat points 13 and 21, the representatives of their sites
    const auto members = [](std::size_t site) {
      if(site == 13) return std::vector<std::size_t>{13, 30};
      if(site == 21) return std::vector<std::size_t>{21, 31};
      return std::vector<std::size_t>{site};
    };
    for(std::size_t i : {std::size_t(0), std::size_t(7), std::size_t(29), std::size_t(32)}) {
      std::vector<std::size_t> expected;
      for(const PG::Edge& x : e) {
        std::size_t other = p.size();
        if(x.first == i) other = x.second;
        else if(!directed && x.second == i) other = x.first;
        if(other == p.size()) continue;
        for(std::size_t m : members(other)) expected.push_back(m);
      }
      std::sort(expected.begin(), expected.end());
      expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
      CHECK(nb.neighbors[i] == expected);
    }
  }
  // The Gabriel graph of a grid differs under the two policies; an explicit named parameter wins
  // over the option struct.
  PG::Training_graph_options o;
  o.graph = PG::Graph_kind::gabriel;
  o.neighborhood = PG::Neighborhood::open;
  PG::Training_graph_options closed = o;
  closed.neighborhood = PG::Neighborhood::closed;
  const auto by_struct = PG::make_training_neighborhoods(p, closed).neighbors;
  const auto by_open_struct = PG::make_training_neighborhoods(p, o).neighbors;
  REQUIRE(by_struct != by_open_struct);
  CHECK(PG::make_training_neighborhoods(p, o, PG::parameters::neighborhood(PG::Neighborhood::closed)).neighbors ==
        by_struct);
  CHECK(PG::make_training_neighborhoods(p, closed, PG::parameters::neighborhood(PG::Neighborhood::open)).neighbors ==
        by_open_struct);
}

TEST_CASE("Delaunay_graph_builder: one triangulation, the graphs of the functions", "[api][graph_kinds]")
{
  const std::vector<K::Point_2> p = grid_with_duplicates();
  const PG::Delaunay_graph_builder<PG::Proximity_graph_traits_2<K>, 2> b(p);
  CHECK(b.number_of_points() == p.size());
  CHECK(b.number_of_sites() == p.size() - 2);
  CHECK(b.duplicate_groups() == PG::make_gabriel_graph(p).duplicate_groups);
  CHECK(b.triangulation_edges() == PG::make_delaunay_triangulation_edges(p).edges);
  CHECK(b.delaunay_graph() == PG::make_delaunay_graph(p).edges);
  for(const PG::Neighborhood policy : {PG::Neighborhood::open, PG::Neighborhood::closed}) {
    const auto np = PG::parameters::neighborhood(policy);
    CHECK(b.gabriel_graph(policy) == PG::make_gabriel_graph(p, np).edges);
    CHECK(b.relative_neighborhood_graph(policy) == PG::make_relative_neighborhood_graph(p, np).edges);
    CHECK(b.beta_skeleton(1.0, policy) == PG::make_gabriel_graph(p, np).edges);
    CHECK(b.beta_skeleton(1.7, policy) == PG::make_beta_skeleton(p, 1.7, np).edges);
  }
  CHECK(b.euclidean_minimum_spanning_tree() == PG::make_euclidean_minimum_spanning_tree(p).edges);
  CHECK_THROWS_AS(b.beta_skeleton(0.5), PG::Invalid_input);
  CHECK_THROWS_AS((PG::Delaunay_graph_builder<PG::Proximity_graph_traits_2<K>, 2>(
                    p, PG::parameters::duplicates(PG::Duplicates_policy::reject))),
                  PG::Invalid_input);
}

TEST_CASE("input layer: duplicate groups and directed neighbour edges", "[api][graph_kinds]")
{
  typedef CGAL::Epick_d<CGAL::Dynamic_dimension_tag> Kd;
  std::vector<Kd::Point_d> p;
  const double c[][3] = {{0, 0, 0}, {1, 0, 0}, {0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 0}, {5, 5, 5}};
  for(const auto& x : c) p.emplace_back(3, x, x + 3);
  const std::vector<std::vector<std::size_t>> groups{{0, 2, 5}, {1, 4}};
  CHECK(PG::find_duplicate_groups(p) == groups);
  const PG::Nearest_neighbor_lists lists = PG::k_nearest_neighbors(p, 2);
  CHECK(lists.duplicate_groups == groups);
  // only sites have edges, i ascending, each list nearest first (ties by index)
  const Edges expected{{0, 1}, {0, 3}, {1, 0}, {1, 3}, {3, 0}, {3, 1}, {6, 1}, {6, 3}};
  CHECK(PG::directed_neighbor_edges(lists) == expected);
  std::vector<Kd::Point_d> mixed = p;
  const double d2[] = {1, 2};
  mixed.emplace_back(2, d2, d2 + 2);
  CHECK_THROWS_AS(PG::find_duplicate_groups(mixed), PG::Invalid_input);
  const double bad[] = {0, std::numeric_limits<double>::quiet_NaN(), 0};
  mixed.back() = Kd::Point_d(3, bad, bad + 3);
  CHECK_THROWS_WITH(PG::find_duplicate_groups(mixed), "point 7 has a coordinate that is not a finite number");
}
