// Checks of the brute-force oracle itself, independent of the library: hand-worked
// small cases, a second exact method for the Delaunay graph (CGAL's exact LP solver),
// CGAL's Delaunay triangulations on inputs in general position, and the simplified
// lune algebra (manual, section "The β-Lune Test Without Square Roots") against the
// oracle's literal ball construction.

#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "oracle/exact_oracle.h"
#include "generators/point_generators.h"
#include "property_test_support.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/QP_models.h>
#include <CGAL/QP_functions.h>
#include <CGAL/Gmpq.h>

#include <set>

using pg_oracle::Edges;
using pg_oracle::Q;
namespace pt = pg_property_test;

namespace {

template <std::size_t D>
using Pts = pg_gen::Points<D>;

Edges all_pairs(std::size_t n)
{
  Edges e;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) e.emplace_back(i, j);
  return e;
}

// --- second exact method for the Delaunay graph: CGAL's exact LP solver ---------

template <std::size_t D>
Edges delaunay_graph_by_lp(const Pts<D>& input)
{
  const auto pts = pg_oracle::to_rational(input);
  const auto reps = pg_oracle::merge_duplicates<D>(pts).representatives;
  using NT = CGAL::Gmpq;
  auto nt = [](const Q& q) { return NT(q.get_mpq_t()); };
  Edges out;
  for (std::size_t a = 0; a < reps.size(); ++a)
    for (std::size_t b = a + 1; b < reps.size(); ++b) {
      const auto& p = pts[reps[a]];
      const auto& q = pts[reps[b]];
      // Unknown: the centre c, free in every coordinate; objective zero.
      CGAL::Quadratic_program<NT> lp(CGAL::SMALLER, false, 0, false, 0);
      int row = 0;
      for (std::size_t k = 0; k < D; ++k) lp.set_a(int(k), row, nt(2 * (q[k] - p[k])));
      lp.set_b(row, nt(pg_oracle::dot(q, q) - pg_oracle::dot(p, p)));
      lp.set_r(row, CGAL::EQUAL);
      for (std::size_t c = 0; c < reps.size(); ++c) {
        if (c == a || c == b) continue;
        const auto& v = pts[reps[c]];
        ++row;
        for (std::size_t k = 0; k < D; ++k) lp.set_a(int(k), row, nt(2 * (v[k] - p[k])));
        lp.set_b(row, nt(pg_oracle::dot(v, v) - pg_oracle::dot(p, p)));
      }
      const auto s = CGAL::solve_linear_program(lp, NT());
      if (!s.is_infeasible()) out.emplace_back(reps[a], reps[b]);
    }
  std::sort(out.begin(), out.end());
  return out;
}

// --- CGAL's Delaunay triangulation edges, as index pairs ------------------------

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

// CGAL keeps one vertex per group of equal points, with the info of whichever copy it
// met first; map every index to the lowest index of its group.
template <std::size_t D>
Edges to_representatives(const Pts<D>& input, Edges e)
{
  std::vector<std::size_t> rep(input.size());
  for (std::size_t i = 0; i < rep.size(); ++i) rep[i] = i;
  for (const auto& g : pg_oracle::duplicate_groups(input))
    for (std::size_t i : g) rep[i] = g.front();
  for (auto& x : e) x = {std::min(rep[x.first], rep[x.second]), std::max(rep[x.first], rep[x.second])};
  std::sort(e.begin(), e.end());
  return e;
}

Edges cgal_dt_edges(const Pts<2>& input)
{
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb>;
  using DT = CGAL::Delaunay_triangulation_2<K, Tds>;
  std::vector<std::pair<K::Point_2, std::size_t>> v;
  for (std::size_t i = 0; i < input.size(); ++i) v.emplace_back(K::Point_2(input[i][0], input[i][1]), i);
  DT dt(v.begin(), v.end());
  Edges out;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    std::size_t i = e->first->vertex(DT::cw(e->second))->info();
    std::size_t j = e->first->vertex(DT::ccw(e->second))->info();
    out.emplace_back(std::min(i, j), std::max(i, j));
  }
  return to_representatives<2>(input, out);
}

Edges cgal_dt_edges(const Pts<3>& input)
{
  using Vb = CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K>;
  using Tds = CGAL::Triangulation_data_structure_3<Vb, CGAL::Delaunay_triangulation_cell_base_3<K>>;
  using DT = CGAL::Delaunay_triangulation_3<K, Tds>;
  std::vector<std::pair<K::Point_3, std::size_t>> v;
  for (std::size_t i = 0; i < input.size(); ++i)
    v.emplace_back(K::Point_3(input[i][0], input[i][1], input[i][2]), i);
  DT dt(v.begin(), v.end());
  Edges out;
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    std::size_t i = e->first->vertex(e->second)->info();
    std::size_t j = e->first->vertex(e->third)->info();
    out.emplace_back(std::min(i, j), std::max(i, j));
  }
  return to_representatives<3>(input, out);
}

// --- the simplified lune algebra (manual, section "The β-Lune Test Without Square Roots") ---

template <std::size_t D>
Edges beta_by_algebra(const Pts<D>& input, const Q& beta, bool closed)
{
  const auto pts = pg_oracle::to_rational(input);
  const auto reps = pg_oracle::merge_duplicates<D>(pts).representatives;
  Edges out;
  for (std::size_t a = 0; a < reps.size(); ++a)
    for (std::size_t b = a + 1; b < reps.size(); ++b) {
      const auto& p = pts[reps[a]];
      const auto& q = pts[reps[b]];
      bool alive = true;
      for (std::size_t c = 0; c < reps.size() && alive; ++c) {
        if (c == a || c == b) continue;
        const auto& v = pts[reps[c]];
        const Q lp = beta * pg_oracle::dot(pg_oracle::minus(v, p), pg_oracle::minus(q, p));
        const Q lq = beta * pg_oracle::dot(pg_oracle::minus(v, q), pg_oracle::minus(p, q));
        const Q dp = pg_oracle::squared_distance(p, v), dq = pg_oracle::squared_distance(q, v);
        const bool kill = closed ? (lp >= dp && lq >= dq) : (lp > dp && lq > dq);
        if (kill) alive = false;
      }
      if (alive) out.emplace_back(reps[a], reps[b]);
    }
  return out;
}

// Prim's algorithm on exact squared lengths, for the MST weight (not the tie-breaking).
template <std::size_t D>
std::vector<Q> prim_weights(const Pts<D>& input)
{
  const auto pts = pg_oracle::to_rational(input);
  const auto reps = pg_oracle::merge_duplicates<D>(pts).representatives;
  std::vector<Q> w;
  if (reps.size() < 2) return w;
  std::vector<bool> in(reps.size(), false);
  std::vector<Q> best(reps.size());
  std::vector<bool> has(reps.size(), false);
  std::size_t cur = 0;
  in[0] = true;
  for (std::size_t step = 1; step < reps.size(); ++step) {
    for (std::size_t k = 0; k < reps.size(); ++k) {
      if (in[k]) continue;
      const Q d = pg_oracle::squared_distance(pts[reps[cur]], pts[reps[k]]);
      if (!has[k] || d < best[k]) best[k] = d, has[k] = true;
    }
    std::size_t next = reps.size();
    for (std::size_t k = 0; k < reps.size(); ++k)
      if (!in[k] && (next == reps.size() || best[k] < best[next])) next = k;
    in[next] = true;
    w.push_back(best[next]);
    cur = next;
  }
  std::sort(w.begin(), w.end());
  return w;
}

} // namespace

TEST_CASE("oracle: unit square", "[oracle]")
{
  const Pts<2> sq = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Edges sides = {{0, 1}, {0, 3}, {1, 2}, {2, 3}};
  CHECK(pg_oracle::delaunay_graph(sq) == all_pairs(4)); // co-circular: complete
  CHECK(pg_oracle::gabriel(sq, false) == all_pairs(4)); // other corners on the diametral circle
  CHECK(pg_oracle::gabriel(sq, true) == sides);
  CHECK(pg_oracle::rng(sq, false) == sides);
  CHECK(pg_oracle::rng(sq, true) == sides);
  CHECK(pg_oracle::beta_skeleton(sq, Q(1), false) == all_pairs(4));
  CHECK(pg_oracle::beta_skeleton(sq, Q(2), true) == sides);
  CHECK(pg_oracle::mst(sq) == Edges{{0, 1}, {0, 3}, {1, 2}});
  CHECK(pg_oracle::duplicate_groups(sq).empty());
}

TEST_CASE("oracle: collinear points", "[oracle]")
{
  // x = 2, 0, 3, 1 on the line y = 2x + 1.
  const Pts<2> line = {{2, 5}, {0, 1}, {3, 7}, {1, 3}};
  const Edges consecutive = {{0, 2}, {0, 3}, {1, 3}};
  CHECK(pg_oracle::delaunay_graph(line) == consecutive);
  CHECK(delaunay_graph_by_lp<2>(line) == consecutive);
  for (bool closed : {false, true}) {
    CHECK(pg_oracle::gabriel(line, closed) == consecutive);
    CHECK(pg_oracle::rng(line, closed) == consecutive);
    CHECK(pg_oracle::beta_skeleton(line, Q(3), closed) == consecutive);
  }
  CHECK(pg_oracle::mst(line) == consecutive);
  const Pts<3> line3 = {{2, 5, -2}, {0, 1, 0}, {3, 7, -3}, {1, 3, -1}};
  CHECK(pg_oracle::delaunay_graph(line3) == consecutive);
  CHECK(pg_oracle::gabriel(line3, true) == consecutive);
}

TEST_CASE("oracle: RNG counterexample (manual, section \"Algorithms\")", "[oracle]")
{
  const Pts<2> p = pg_gen::rng_counterexample();
  const Edges dg = pg_oracle::delaunay_graph(p);
  const Edges rng = pg_oracle::rng(p, false);
  CHECK(std::binary_search(dg.begin(), dg.end(), pg_oracle::Edge{6, 7}));
  CHECK_FALSE(std::binary_search(rng.begin(), rng.end(), pg_oracle::Edge{6, 7}));
  // 3 is in the lune of 6-7 and is a Delaunay neighbour of neither endpoint.
  CHECK_FALSE(std::binary_search(dg.begin(), dg.end(), pg_oracle::Edge{3, 6}));
  CHECK_FALSE(std::binary_search(dg.begin(), dg.end(), pg_oracle::Edge{3, 7}));
  CHECK(pg_oracle::rng(Pts<2>{p[3], p[6], p[7]}, false) == Edges{{0, 1}, {0, 2}});
  // In general position, so the triangulation is the Delaunay graph.
  CHECK(cgal_dt_edges(p) == dg);
}

TEST_CASE("oracle: grids, cubes and tiny inputs", "[oracle]")
{
  // 4x4 grid: every unit square is co-circular; open Gabriel keeps both diagonals.
  const Pts<2> g = pg_gen::integer_grid<2>(4);
  CHECK(pg_oracle::gabriel(g, false).size() == 24 + 18);
  CHECK(pg_oracle::gabriel(g, true).size() == 24);
  CHECK(pg_oracle::delaunay_graph(g).size() == 24 + 18);
  CHECK(pg_oracle::rng(g, false).size() == 24);
  CHECK(pg_oracle::mst(g).size() == 15);
  // Unit cube: all 8 corners co-spherical, Delaunay graph complete.
  const Pts<3> cube = pg_gen::integer_grid<3>(2);
  CHECK(pg_oracle::delaunay_graph(cube) == all_pairs(8));
  CHECK(pg_oracle::gabriel(cube, true).size() == 12);
  // Open Gabriel: edges and face diagonals survive, the 4 space diagonals have the
  // other corners on their diametral sphere, so they survive too.
  CHECK(pg_oracle::gabriel(cube, false) == all_pairs(8));
  for (std::size_t n : {0, 1}) {
    const Pts<3> p(n, {1, 2, 3});
    CHECK(pg_oracle::delaunay_graph(p).empty());
    CHECK(pg_oracle::mst(p).empty());
  }
  const Pts<2> two = {{0.1, 0.2}, {0.3, -5}};
  CHECK(pg_oracle::delaunay_graph(two) == Edges{{0, 1}});
  CHECK(pg_oracle::rng(two, true) == Edges{{0, 1}});
  CHECK(pg_oracle::beta_skeleton(two, Q(7), true) == Edges{{0, 1}});
}

TEST_CASE("oracle: duplicates", "[oracle]")
{
  const Pts<2> p = {{1, 1}, {0, 0}, {1, 1}, {2, 0}, {0, 0}, {1, 1}};
  using G = std::vector<std::vector<std::size_t>>;
  CHECK(pg_oracle::duplicate_groups(p) == G{{0, 2, 5}, {1, 4}});
  CHECK(pg_oracle::delaunay_graph(p) == Edges{{0, 1}, {0, 3}, {1, 3}});
  CHECK(pg_oracle::gabriel(p, false) == Edges{{0, 1}, {0, 3}, {1, 3}});
  // (1,1) is on the diametral circle of (0,0)-(2,0).
  CHECK(pg_oracle::gabriel(p, true) == Edges{{0, 1}, {0, 3}});
  CHECK(pg_oracle::mst(p) == Edges{{0, 1}, {0, 3}});
  const Pts<3> same(4, {0.5, 0.5, 0.5});
  CHECK(pg_oracle::duplicate_groups(same) == G{{0, 1, 2, 3}});
  CHECK(pg_oracle::rng(same, false).empty());
}

TEST_CASE("oracle: beta skeleton against the simplified algebra, beta 1 and 2", "[oracle]")
{
  const std::uint64_t seed = pt::seed();
  const Q betas[] = {Q(1), Q(3, 2), Q(2), Q(3), Q(5, 4), Q(1000)};
  auto run = [&](auto dim) {
    constexpr std::size_t D = decltype(dim)::value;
    for (std::size_t i = 0; i < 400; ++i) {
      const auto in = pg_gen::generate<D>(seed, i);
      INFO(pt::describe(seed, i, in));
      for (bool closed : {false, true}) {
        for (const Q& b : betas)
          REQUIRE(pg_oracle::beta_skeleton(in.points, b, closed) == beta_by_algebra<D>(in.points, b, closed));
        REQUIRE(pg_oracle::beta_skeleton(in.points, Q(1), closed) == pg_oracle::gabriel(in.points, closed));
        REQUIRE(pg_oracle::beta_skeleton(in.points, Q(2), closed) == pg_oracle::rng(in.points, closed));
      }
    }
  };
  run(std::integral_constant<std::size_t, 2>());
  run(std::integral_constant<std::size_t, 3>());
}

TEST_CASE("oracle: Delaunay graph by Fourier-Motzkin equals the exact LP answer", "[oracle]")
{
  const std::uint64_t seed = pt::seed();
  auto run = [&](auto dim, std::size_t count) {
    constexpr std::size_t D = decltype(dim)::value;
    for (std::size_t i = 0; i < count; ++i) {
      const auto in = pg_gen::generate<D>(seed, 100000 + i);
      INFO(pt::describe(seed, 100000 + i, in));
      REQUIRE(pg_oracle::delaunay_graph(in.points) == delaunay_graph_by_lp<D>(in.points));
    }
  };
  run(std::integral_constant<std::size_t, 2>(), 150);
  run(std::integral_constant<std::size_t, 3>(), 150);
}

TEST_CASE("oracle: Delaunay graph against CGAL triangulations, inclusion chain, MST weight", "[oracle]")
{
  const std::uint64_t seed = pt::seed();
  auto run = [&](auto dim) {
    constexpr std::size_t D = decltype(dim)::value;
    for (std::size_t i = 0; i < 600; ++i) {
      const auto in = pg_gen::generate<D>(seed, 200000 + i);
      INFO(pt::describe(seed, 200000 + i, in));
      const Edges dg = pg_oracle::delaunay_graph(in.points);
      const Edges dt = cgal_dt_edges(in.points);
      const Edges gg_open = pg_oracle::gabriel(in.points, false);
      const Edges gg_closed = pg_oracle::gabriel(in.points, true);
      const Edges rng_open = pg_oracle::rng(in.points, false);
      const Edges mst = pg_oracle::mst(in.points);
      // Every triangulation edge is Delaunay; in general position they coincide.
      REQUIRE(pg_oracle::is_subset(dt, dg));
      if (in.family == "uniform" || in.family == "uniform-large") REQUIRE(dt == dg);
      REQUIRE(pg_oracle::is_subset(gg_closed, dt));
      REQUIRE(pg_oracle::is_subset(mst, rng_open));
      REQUIRE(pg_oracle::is_subset(rng_open, gg_closed));
      REQUIRE(pg_oracle::is_subset(gg_closed, gg_open));
      REQUIRE(pg_oracle::is_subset(gg_open, dg));
      const std::size_t sites = pg_oracle::number_of_sites(in.points);
      REQUIRE(mst.size() == (sites == 0 ? 0 : sites - 1));
      REQUIRE(pg_oracle::squared_lengths(in.points, mst) == prim_weights<D>(in.points));
    }
  };
  run(std::integral_constant<std::size_t, 2>());
  run(std::integral_constant<std::size_t, 3>());
}

int main(int argc, char* argv[]) { return pt::run_catch(argc, argv); }
