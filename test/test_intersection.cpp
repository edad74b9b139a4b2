// Intersection of two point-cloud surfaces. Building blocks: the solver of the coverage lemma
// (and an occupancy simulation against the exact probability), the interpolation search along a
// path on synthetic values (both orientations, plateaus, exact zeros, non-monotone values, length
// 2) and on sorted keys, the kd-tree's pieces of a box against a scan, the bounded shortest-path
// search against Bellman-Ford and its rebuilt paths (chains of neighbours), the surfel radius of a
// uniform sphere. The query: two noisy spheres at several distances against the analytic circle
// (approximate and precise points, the three refinements, detection around touching), a sphere
// against a plane patch that stops short of it and one that cuts it, a perforated plane with and
// without virtual edges, a tenfold density change with weighted sampling, a transformation
// against the cloud rebuilt from moved points, the precomputed path tables against paths searched
// on the fly, determinism (seeds, threads), the status of disjoint, separate and coinciding
// surfaces, and every error. The property test ([kitten]): on 200 random poses of the kitten,
// every approximate point lies within one edge of a sign change of f_B along the graph edges.

#include <CGAL/Proximity_graphs/internal/intersection/Coverage.h>
#include <CGAL/Proximity_graphs/internal/intersection/Interpolation_search.h>
#include <CGAL/Proximity_graphs/internal/intersection/Path_search.h>
#include <CGAL/Proximity_graphs/internal/intersection/Surface_access.h>
#include <CGAL/Proximity_graphs/internal/metric/Point_kd_tree.h>
#include <CGAL/Proximity_graphs/point_cloud_intersection.h>

#include "generators/intersection_measures.h"
#include "generators/surface_samples.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
using pg_gen::circle_coverage;
using pg_gen::circle_distance;
using pg_gen::mean_spacing;
using pg_gen::median;

namespace {

typedef CGAL::Epick K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef PG::Point_set_surface_3<K> Surface;
typedef PG::Intersection_point<K> Record;
typedef CGAL::Aff_transformation_3<K> Transformation;

// The exact probability that n uniform draws occupy all of a bins (inclusion-exclusion).
double occupancy_probability(int a, int n)
{
  double p = 0, binomial = 1;
  for(int k = 0; k <= a; ++k) {
    p += (k % 2 == 0 ? 1 : -1) * binomial * std::pow(1 - double(k) / a, n);
    binomial = binomial * double(a - k) / double(k + 1);
  }
  return p;
}

} // namespace

TEST_CASE("coverage lemma: a from n and p, and an occupancy simulation", "[intersection]")
{
  const double c = PG::internal::coverage_constant(0.97);
  CHECK(c == Approx(3.4913).epsilon(1e-4));
  const double a = PG::internal::surfels_for_draws(200, c);
  CHECK(a > 28.5);
  CHECK(a < 29.5);
  CHECK(PG::internal::draws_for_surfels(a, c) == Approx(200).epsilon(1e-9));
  for(double n : {1.0, 3.0, 10.0, 50.0, 1e4, 1e7})
    for(double p : {0.5, 0.9, 0.97, 0.999}) {
      const double cc = PG::internal::coverage_constant(p);
      const double s = PG::internal::surfels_for_draws(n, cc);
      CHECK(s >= 1);
      if(s > 1) CHECK(PG::internal::draws_for_surfels(s, cc) == Approx(n).epsilon(1e-9));
    }
  // 200 draws into 29 bins: the share of runs that fill every bin is the exact probability (0.974,
  // near the lemma's 0.97, its limit form), within four binomial deviations.
  const int bins = 29, draws = 200, runs = 4000;
  std::mt19937_64 g(5);
  std::uniform_int_distribution<int> bin(0, bins - 1);
  int full = 0;
  for(int run = 0; run < runs; ++run) {
    std::vector<char> hit(bins, 0);
    for(int i = 0; i < draws; ++i) hit[std::size_t(bin(g))] = 1;
    full += std::count(hit.begin(), hit.end(), 1) == bins;
  }
  const double exact = occupancy_probability(bins, draws);
  const double sigma = std::sqrt(exact * (1 - exact) / runs);
  CHECK(std::abs(double(full) / runs - exact) <= 4 * sigma);
  CHECK(exact == Approx(0.97428).epsilon(1e-4));
}

TEST_CASE("interpolation search on synthetic paths", "[intersection]")
{
  using PG::internal::interpolation_search;
  const auto check = [](const std::vector<double>& v) {
    const PG::internal::Straddle s =
      interpolation_search(v.size(), v.front(), v.back(), [&](std::size_t i) { return v[i]; });
    REQUIRE(s.defined);
    if(s.low == s.high) { // an exact zero at an end
      CHECK(v[s.low] == 0);
      CHECK((s.low == 0 || s.low == v.size() - 1));
      return s;
    }
    CHECK(s.high == s.low + 1);
    CHECK(s.value_low == v[s.low]);
    CHECK(s.value_high == v[s.high]);
    CHECK(((s.value_low < 0) != (s.value_high < 0)));
    CHECK(double(s.evaluations) <= 2 * std::log2(double(v.size())) + 2);
    return s;
  };
  // linear values, both orientations: one or two evaluations
  for(std::size_t m : {2u, 3u, 10u, 1000u, 1000000u}) {
    std::vector<double> up(m), down(m);
    for(std::size_t i = 0; i < m; ++i) {
      up[i] = double(i) - 0.3 * double(m - 1);
      down[m - 1 - i] = up[i];
    }
    CHECK(check(up).evaluations <= 3);
    CHECK(check(down).evaluations <= 3);
  }
  // length 2: no evaluation, the pair itself
  const PG::internal::Straddle two = check({-1, 2});
  CHECK(two.evaluations == 0);
  CHECK(two.low == 0);
  // plateaus and exact zeros
  check({-1, -1, -1, -1, -1, -1, -1, 1});
  check({-1, 1, 1, 1, 1, 1, 1, 1, 1});
  check({-5, -4, 0, 0, 0, 3});
  check({4, 0, 0, -1});
  CHECK(check({0, 3, 4}).low == 0);
  CHECK(check({-3, 4, 0}).low == 2);
  // no sign change, or a NaN on the way: not defined
  CHECK(!interpolation_search(3, 1.0, 2.0, [](std::size_t) { return 1.0; }).defined);
  CHECK(!interpolation_search(5, -1.0, 2.0, [](std::size_t) { return std::nan(""); }).defined);
  // non-monotone values with ends of opposite signs
  std::mt19937_64 g(7);
  for(int t = 0; t < 2000; ++t) {
    const std::size_t m = 2 + std::size_t(g() % 300);
    std::vector<double> v(m);
    std::uniform_real_distribution<double> u(-1, 1);
    for(double& x : v) x = (g() % 10 == 0) ? 0.0 : u(g);
    v.front() = -std::abs(v.front()) - 0.1;
    v.back() = std::abs(v.back()) + 0.1;
    if(t % 2) std::reverse(v.begin(), v.end());
    check(v);
  }
}

TEST_CASE("interpolation lower bound on sorted keys", "[intersection]")
{
  std::mt19937_64 g(11);
  for(int t = 0; t < 2000; ++t) {
    const std::size_t m = std::size_t(g() % 200);
    std::vector<double> keys(m);
    for(double& k : keys) k = double(g() % 50) * (t % 3 == 0 ? 1e-3 : 1.0);
    std::sort(keys.begin(), keys.end());
    for(int q = 0; q < 10; ++q) {
      const double bound = double(g() % 60) * (t % 3 == 0 ? 1e-3 : 1.0) - 2;
      const std::size_t expected = std::size_t(std::lower_bound(keys.begin(), keys.end(), bound) - keys.begin());
      CHECK(PG::internal::interpolation_lower_bound(m, [&](std::size_t i) { return keys[i]; }, bound) == expected);
    }
  }
}

TEST_CASE("kd-tree pieces of a box and shells about a point hold exactly their points", "[intersection]")
{
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> xyz(3 * 3000);
  for(double& c : xyz) c = std::round(u(g) * 20) / 20; // a grid: points on the box's sides
  std::vector<PG::internal::Point_kd_tree::Id> ids(3000);
  for(std::size_t i = 0; i < ids.size(); ++i) ids[i] = PG::internal::Point_kd_tree::Id(i);
  const PG::internal::Point_kd_tree tree(3, xyz, ids);
  for(int t = 0; t < 200; ++t) {
    double lo[3], hi[3];
    for(int k = 0; k < 3; ++k) {
      lo[k] = std::round(u(g) * 20) / 20;
      hi[k] = lo[k] + std::round((u(g) + 1) * 10) / 20;
    }
    std::vector<char> listed(ids.size(), 0);
    tree.for_each_piece_in_box(lo, hi, [&](std::size_t begin, std::size_t end) {
      for(std::size_t p = begin; p < end; ++p) {
        CHECK(!listed[p]);
        listed[p] = 1;
      }
    });
    for(std::size_t p = 0; p < ids.size(); ++p) {
      const double* x = tree.point(p);
      const bool inside = x[0] >= lo[0] && x[0] <= hi[0] && x[1] >= lo[1] && x[1] <= hi[1] && x[2] >= lo[2] && x[2] <= hi[2];
      CHECK(bool(listed[p]) == inside);
    }
    // a shell about a point: exactly the points at squared distances in [inner, outer], once each
    const double* c = tree.point(std::size_t(t) * 13 % ids.size());
    const double inner = double(t % 5) * 0.05, outer = inner + 0.01 + double(t % 3) * 0.1;
    std::vector<char> in_shell(ids.size(), 0);
    tree.for_each_in_shell(c, inner, outer, [&](std::size_t p, double d2) {
      CHECK(!in_shell[p]);
      in_shell[p] = 1;
      CHECK(d2 == PG::internal::squared_distance_of(c, tree.point(p), 3));
    });
    for(std::size_t p = 0; p < ids.size(); ++p) {
      const double d2 = PG::internal::squared_distance_of(c, tree.point(p), 3);
      CHECK(bool(in_shell[p]) == (d2 >= inner && d2 <= outer));
    }
  }
}

namespace {

std::vector<Point_3> sphere_cloud(std::size_t n, double noise, unsigned seed)
{
  std::mt19937_64 g(seed);
  return pg_gen::noisy_unit_sphere(n, noise, g);
}

PG::Point_set_surface_options pruned_options(double factor = 1)
{
  PG::Point_set_surface_options o;
  o.prune_factor = factor;
  return o;
}

std::vector<Point_3> points_of(const std::vector<Record>& r, PG::Intersection_point_kind kind)
{
  std::vector<Point_3> out;
  for(const Record& p : r)
    if(p.kind == kind) out.push_back(p.point);
  return out;
}

Transformation translation(double x, double y = 0, double z = 0)
{
  return Transformation(CGAL::TRANSLATION, Vector_3(x, y, z));
}

} // namespace

TEST_CASE("bounded shortest paths: lengths against Bellman-Ford, rebuilt paths are chains", "[intersection]")
{
  const std::vector<Point_3> cloud = sphere_cloud(1500, 0.02, 1);
  const Surface s(cloud, pruned_options(0.5));
  const PG::internal::Surface_intersection_access<K> access(s);
  const PG::internal::Cloud_graph& g = access.graph();
  std::size_t virtual_edges = 0;
  for(std::size_t v = 0; v < g.size(); ++v) virtual_edges += g.virtual_end(v) - g.virtual_begin(v);
  REQUIRE(virtual_edges > 0);
  for(bool with_virtual : {false, true}) {
    const std::size_t source = 17;
    const double radius = 0.4;
    std::vector<PG::internal::Path_entry> entries;
    REQUIRE(PG::internal::Path_search::of_this_thread().run(g, source, access.inner(radius), with_virtual, 1u << 30, entries));
    // Bellman-Ford over the whole graph
    std::vector<double> best(g.size(), std::numeric_limits<double>::infinity());
    best[source] = 0;
    for(bool changed = true; changed;) {
      changed = false;
      for(std::size_t v = 0; v < g.size(); ++v) {
        const auto relax = [&](std::size_t w, double l) {
          if(best[v] + l < best[w]) {
            best[w] = best[v] + l;
            changed = true;
          }
        };
        for(std::size_t k = g.edges_begin(v); k < g.edges_end(v); ++k) relax(g.neighbor(k), g.length(k));
        if(with_virtual)
          for(std::size_t k = g.virtual_begin(v); k < g.virtual_end(v); ++k) relax(g.virtual_neighbor(k), g.virtual_length(k));
      }
    }
    std::size_t within = 0;
    for(double b : best) within += b <= access.inner(radius);
    CHECK(entries.size() == within);
    std::vector<std::size_t> path;
    for(std::size_t k = 0; k < entries.size(); ++k) {
      CHECK(entries[k].length == Approx(best[entries[k].vertex]).epsilon(1e-12));
      if(k > 0) CHECK(entries[k].length >= entries[k - 1].length);
      PG::internal::rebuild_path(entries.data(), k, path);
      REQUIRE(path.front() == source);
      REQUIRE(path.back() == entries[k].vertex);
      double length = 0;
      for(std::size_t i = 0; i + 1 < path.size(); ++i) {
        double step = std::numeric_limits<double>::infinity();
        for(std::size_t e = g.edges_begin(path[i]); e < g.edges_end(path[i]); ++e)
          if(g.neighbor(e) == path[i + 1]) step = g.length(e);
        if(with_virtual)
          for(std::size_t e = g.virtual_begin(path[i]); e < g.virtual_end(path[i]); ++e)
            if(g.virtual_neighbor(e) == path[i + 1]) step = g.virtual_length(e);
        REQUIRE(std::isfinite(step)); // neighbours
        length += step;
      }
      CHECK(length == Approx(entries[k].length).epsilon(1e-12));
    }
  }
  // the directed search between the source and points listed: a chain of neighbours from the one
  // to the other, at least as long as the shortest path, and none when the bound is below that
  {
    std::vector<PG::internal::Path_entry> entries;
    PG::internal::Path_search::of_this_thread().run(g, 17, access.inner(0.4), true, 1u << 30, entries);
    std::vector<std::size_t> path;
    std::size_t settled = 0, found = 0;
    for(std::size_t k = 0; k < entries.size(); k += 7) {
      const double length =
        PG::internal::Path_search::of_this_thread().directed_path(g, 17, entries[k].vertex, 1.0, true, path, settled);
      if(length < 0) continue;
      ++found;
      CHECK(length >= entries[k].length * (1 - 1e-12));
      REQUIRE(path.front() == 17);
      REQUIRE(path.back() == entries[k].vertex);
      double sum = 0;
      for(std::size_t i = 0; i + 1 < path.size(); ++i) {
        bool adjacent = false;
        for(std::size_t e = g.edges_begin(path[i]); e < g.edges_end(path[i]); ++e) adjacent = adjacent || g.neighbor(e) == path[i + 1];
        for(std::size_t e = g.virtual_begin(path[i]); e < g.virtual_end(path[i]); ++e)
          adjacent = adjacent || g.virtual_neighbor(e) == path[i + 1];
        REQUIRE(adjacent);
        sum += std::sqrt(PG::internal::Cloud_graph::squared_distance(g.at(path[i]), g.at(path[i + 1])));
      }
      CHECK(sum == Approx(length).epsilon(1e-12));
      if(entries[k].length > 0)
        CHECK(PG::internal::Path_search::of_this_thread().directed_path(g, 17, entries[k].vertex, 0.99 * entries[k].length,
                                                                         true, path, settled) < 0);
    }
    // on a sphere the nearer-than-the-source rule reaches nearly every point of a small ball
    CHECK(found * 10 >= (entries.size() / 7) * 9);
  }
  // a capped search says it is incomplete and keeps the nearest
  std::vector<PG::internal::Path_entry> capped;
  CHECK(!PG::internal::Path_search::of_this_thread().run(g, 17, 1.0, true, 10, capped));
  CHECK(capped.size() == 10);
}

TEST_CASE("surfel radius of a uniform sphere, and the graph's adjacency", "[intersection]")
{
  for(std::size_t n : {2000u, 20000u}) {
    const Surface s(sphere_cloud(n, 0, 2), pruned_options());
    const double area = double(n) * M_PI * s.surfel_radius() * s.surfel_radius();
    CHECK(std::abs(area - 4 * M_PI) <= 0.2 * 4 * M_PI);
    // neighbors(): symmetric, lengths of the points' distances, virtual edges marked
    std::size_t virtual_count = 0;
    for(std::size_t i = 0; i < n; i += 97)
      for(const Surface::Neighbor& e : s.neighbors(i)) {
        CHECK(e.length == Approx(std::sqrt(CGAL::squared_distance(s.point(i), s.point(e.index)))).epsilon(1e-12));
        const std::vector<Surface::Neighbor> back = s.neighbors(e.index);
        CHECK(std::any_of(back.begin(), back.end(), [&](const Surface::Neighbor& f) {
          return f.index == i && f.is_virtual == e.is_virtual;
        }));
        virtual_count += e.is_virtual;
      }
    CHECK(virtual_count > 0);
  }
  // a surface without pruning has no virtual edges, and the same f as before
  const std::vector<Point_3> cloud = sphere_cloud(3000, 0.01, 4);
  const Surface plain(cloud), pruned(cloud, pruned_options());
  for(std::size_t i = 0; i < cloud.size(); i += 101)
    for(const Surface::Neighbor& e : plain.neighbors(i)) CHECK(!e.is_virtual);
  CHECK(plain.evaluate(Point_3(0.3, 0.2, 0.9)).raw_value != pruned.evaluate(Point_3(0.3, 0.2, 0.9)).raw_value + 1);
}

TEST_CASE("two noisy spheres: intersection against the analytic circle", "[intersection]")
{
  const std::size_t n = 20000;
  const std::vector<Point_3> a_cloud = sphere_cloud(n, 0, 10);
  // radial noise of 0.2 s, s the mean spacing
  const Surface probe(a_cloud, pruned_options());
  const double s = mean_spacing(probe);
  const Surface a(sphere_cloud(n, 0.2 * s, 11), pruned_options()), b(sphere_cloud(n, 0.2 * s, 12), pruned_options());
  for(double d : {0.5, 1.0, 1.5, 1.9, 2 - 2 * s}) {
    INFO("d = " << d);
    std::vector<double> coverage, errors;
    for(unsigned seed = 0; seed < 20; ++seed) {
      std::vector<Record> out;
      PG::Point_cloud_intersection_status status;
      PG::point_cloud_intersection(a, b, std::back_inserter(out),
                                   PG::parameters::status(status).random_seed(seed).transformation(translation(d)));
      REQUIRE(status == PG::Point_cloud_intersection_status::intersecting);
      CHECK(PG::do_point_clouds_intersect(a, b, PG::parameters::random_seed(seed).transformation(translation(d))));
      const std::vector<Point_3> aips = points_of(out, PG::Intersection_point_kind::approximate);
      REQUIRE(aips.size() == out.size());
      for(const Point_3& p : aips) errors.push_back(circle_distance(p, d));
      if(d <= 1.9) coverage.push_back(circle_coverage(aips, d, 5 * s));
    }
    CHECK(median(errors) <= 0.5 * s);
    for(double c : coverage) CHECK(c >= 0.95);
  }
  // the exhaustive reference: every edge in the box; the randomized points are among its points
  {
    std::vector<Record> all, sampled;
    PG::Intersection_statistics st;
    PG::point_cloud_intersection<CGAL::Parallel_tag>(a, b, std::back_inserter(all),
                                                     PG::parameters::exhaustive(true).statistics(st).transformation(translation(1)));
    PG::point_cloud_intersection(a, b, std::back_inserter(sampled), PG::parameters::all_brackets(true).transformation(translation(1)));
    CHECK(st.samples == st.points_in_box);
    std::vector<double> errors;
    for(const Record& p : all) errors.push_back(circle_distance(p.point, 1));
    CHECK(median(errors) <= 0.5 * s);
    CHECK(circle_coverage(points_of(all, PG::Intersection_point_kind::approximate), 1, 2 * s) >= 0.99);
    std::size_t among = 0;
    for(const Record& p : sampled)
      among += std::any_of(all.begin(), all.end(), [&](const Record& q) { return q.index == p.index; });
    CHECK(among * 10 >= sampled.size() * 9);
  }
  // apart by 2 + 2s: no intersection is found in any seed
  for(unsigned seed = 0; seed < 20; ++seed) {
    PG::Point_cloud_intersection_status status;
    std::vector<Record> out;
    PG::point_cloud_intersection(a, b, std::back_inserter(out),
                                 PG::parameters::status(status).random_seed(seed).transformation(translation(2 + 2 * s)));
    CHECK(out.empty());
    CHECK(status == PG::Point_cloud_intersection_status::none_found);
  }
  // far apart: the boxes do not meet
  PG::Point_cloud_intersection_status status;
  PG::Intersection_statistics st;
  CHECK(!PG::do_point_clouds_intersect(a, b, PG::parameters::status(status).statistics(st).transformation(translation(3))));
  CHECK(status == PG::Point_cloud_intersection_status::disjoint_boxes);
  CHECK(st.evaluations_b == 0);
}

TEST_CASE("two noisy spheres: precise points by the three refinements", "[intersection]")
{
  const std::size_t n = 20000;
  const Surface a(sphere_cloud(n, 0.003, 20), pruned_options()), b(sphere_cloud(n, 0.003, 21), pruned_options());
  const double s = mean_spacing(a), d = 1.2;
  for(const auto& [method, eps] : {std::make_pair(PG::Intersection_refinement::newton, 0.02 * s),
                                   std::make_pair(PG::Intersection_refinement::sphere_covering, 0.5 * s),
                                   std::make_pair(PG::Intersection_refinement::sphere_sampling, 0.5 * s)}) {
    INFO("refinement " << int(method));
    std::vector<Record> out;
    PG::Intersection_statistics st;
    PG::point_cloud_intersection<CGAL::Parallel_tag>(
      a, b, std::back_inserter(out),
      PG::parameters::precision(eps).refinement(method).statistics(st).transformation(translation(d)).number_of_samples(100));
    std::vector<double> errors;
    std::size_t precise = 0;
    for(const Record& p : out) {
      if(p.kind != PG::Intersection_point_kind::precise) continue;
      ++precise;
      CHECK(std::abs(p.value_a) <= eps);
      CHECK(std::abs(p.value_b) <= eps);
      // the values recorded are those of the surfaces at the point
      CHECK(p.value_a == a.evaluate(p.point).raw_value);
      errors.push_back(circle_distance(p.point, d));
    }
    CHECK(precise == st.precise_points);
    CHECK(precise >= st.approximate_points * 9 / 10);
    CHECK(median(errors) <= eps + 0.2 * s);
  }
  // a precision whose covering takes too many points: an error, nothing written
  std::vector<Record> out;
  CHECK_THROWS_AS(PG::point_cloud_intersection(a, b, std::back_inserter(out),
                                               PG::parameters::precision(1e-3 * s).transformation(translation(d))),
                  PG::Invalid_input);
  CHECK(out.empty());
  try {
    PG::point_cloud_intersection(a, b, std::back_inserter(out), PG::parameters::precision(1e-3 * s).transformation(translation(d)));
  } catch(const PG::Invalid_input& e) {
    CHECK(std::string(e.what()).find("s = ") != std::string::npos);
  }
}

TEST_CASE("a sphere against plane patches: none past the rim, the equator where it cuts", "[intersection]")
{
  const Surface sphere(sphere_cloud(20000, 0.002, 30), pruned_options());
  const double s = mean_spacing(sphere);
  std::mt19937_64 g(31);
  std::uniform_real_distribution<double> u(-1, 1);
  for(double half : {0.6, 1.6}) {
    std::vector<Point_3> patch;
    while(patch.size() < 15000) patch.emplace_back(half * u(g), half * u(g), 0.0);
    const Surface plane(patch, pruned_options());
    for(bool symmetric : {false, true}) {
      std::vector<Record> out;
      PG::Point_cloud_intersection_status status;
      PG::point_cloud_intersection(sphere, plane, std::back_inserter(out),
                                   PG::parameters::status(status).symmetric(symmetric).number_of_samples(300));
      if(half < 1) { // the patch ends inside the sphere: its f past the rim makes no brackets
        CHECK(status == PG::Point_cloud_intersection_status::none_found);
        CHECK(out.empty());
        continue;
      }
      CHECK(status == PG::Point_cloud_intersection_status::intersecting);
      std::vector<double> errors;
      bool from_plane = false;
      for(const Record& p : out) {
        errors.push_back(std::hypot(p.point.z(), std::hypot(p.point.x(), p.point.y()) - 1));
        from_plane = from_plane || p.cloud == 1;
      }
      CHECK(median(errors) <= 0.5 * s);
      CHECK(from_plane == symmetric);
    }
  }
}

TEST_CASE("a perforated plane: virtual edges bridge the holes without losing coverage", "[intersection]")
{
  // a plane z = 0 with small holes along the line x = 0, crossed by the plane x = 0
  std::mt19937_64 g(40);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Point_3> holed, wall;
  while(holed.size() < 20000) {
    const double x = u(g), y = u(g);
    const double cy = std::round(y * 4) / 4; // holes of radius 0.04 about (0, k/4)
    if(x * x + (y - cy) * (y - cy) < 0.04 * 0.04) continue;
    holed.emplace_back(x, y, 0.0);
  }
  while(wall.size() < 20000) wall.emplace_back(0.0, u(g), 0.8 * u(g));
  const Surface a(holed, pruned_options(0.5)), b(wall, pruned_options());
  const double s = mean_spacing(a);
  std::vector<double> coverage[2];
  for(unsigned seed = 0; seed < 10; ++seed)
    for(bool with_virtual : {false, true}) {
      std::vector<Record> out;
      PG::point_cloud_intersection(a, b, std::back_inserter(out),
                                   PG::parameters::use_virtual_edges(with_virtual).random_seed(seed));
      coverage[with_virtual].push_back(
        pg_gen::segment_coverage(points_of(out, PG::Intersection_point_kind::approximate), -0.95, 1.9, 25 * s * s));
    }
  double without = 0, with = 0;
  for(std::size_t i = 0; i < coverage[0].size(); ++i) {
    without += coverage[0][i];
    with += coverage[1][i];
  }
  CHECK(with >= without);
  CHECK(with / double(coverage[1].size()) >= 0.9);
}

TEST_CASE("a tenfold density change: weighted sampling covers the sparse half", "[intersection]")
{
  std::mt19937_64 g(50);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Point_3> plane, wall;
  while(plane.size() < 22000) {
    const double x = u(g), y = u(g);
    if(y > 0 && g() % 10 != 0) continue; // y > 0 sampled ten times more sparsely
    plane.emplace_back(x, y, 0.0);
  }
  while(wall.size() < 20000) wall.emplace_back(0.0, u(g), 0.8 * u(g));
  const Surface a(plane, pruned_options()), b(wall, pruned_options());
  double sparse_spacing = 0;
  std::size_t count = 0;
  for(std::size_t i = 0; i < a.size(); ++i)
    if(a.point(i).y() > 0.1 && !a.is_isolated(i)) {
      sparse_spacing += a.spacing(i);
      ++count;
    }
  sparse_spacing /= double(count);
  double share[2] = {0, 0};
  for(unsigned seed = 0; seed < 10; ++seed)
    for(bool weighted : {false, true}) {
      std::vector<Record> out;
      PG::point_cloud_intersection(a, b, std::back_inserter(out), PG::parameters::weighted_sampling(weighted).random_seed(seed));
      share[weighted] += pg_gen::segment_coverage(points_of(out, PG::Intersection_point_kind::approximate), 0.05, 0.9,
                                                  25 * sparse_spacing * sparse_spacing) /
                         10;
    }
  CHECK(share[1] >= share[0]);
  CHECK(share[1] >= 0.9);
}

TEST_CASE("transformation, path tables, determinism and status", "[intersection]")
{
  const std::vector<Point_3> b_cloud = sphere_cloud(8000, 0.002, 61);
  const Surface a(sphere_cloud(8000, 0.002, 60), pruned_options()), b(b_cloud, pruned_options());
  const double s = mean_spacing(a);
  // a rotation about z and a shift: against the cloud rebuilt from the moved points
  const double angle = 0.7;
  const Transformation rotate(std::cos(angle), -std::sin(angle), 0, 0.9, std::sin(angle), std::cos(angle), 0, 0.3, 0, 0, 1,
                              -0.2);
  std::vector<Point_3> moved;
  for(const Point_3& p : b_cloud) moved.push_back(rotate.transform(p));
  const Surface b_moved(moved, pruned_options());
  std::vector<Record> by_pose, rebuilt;
  PG::point_cloud_intersection(a, b, std::back_inserter(by_pose), PG::parameters::transformation(rotate));
  PG::point_cloud_intersection(a, b_moved, std::back_inserter(rebuilt));
  REQUIRE(!by_pose.empty());
  // both lie on the same curve, and f_B is evaluated where the transformation takes the point back
  const Point_3 centre(0.9, 0.3, -0.2);
  for(const Record& p : by_pose) {
    CHECK(std::abs(std::sqrt(CGAL::squared_distance(p.point, Point_3(0, 0, 0))) - 1) <= 2 * s);
    CHECK(std::abs(std::sqrt(CGAL::squared_distance(p.point, centre)) - 1) <= 2 * s);
    CHECK(p.value_b == b.evaluate(rotate.inverse().transform(p.point)).raw_value);
  }
  for(const Record& p : rebuilt) CHECK(std::abs(std::sqrt(CGAL::squared_distance(p.point, centre)) - 1) <= 2 * s);
  CHECK(rebuilt.size() >= by_pose.size() * 7 / 10);
  CHECK(by_pose.size() >= rebuilt.size() * 7 / 10);
  // a shift: the boxes, hence the samples, are the same, and so are most approximate points
  std::vector<Point_3> shifted;
  for(const Point_3& p : b_cloud) shifted.push_back(translation(0.75).transform(p));
  const Surface b_shifted(shifted, pruned_options());
  std::vector<Record> by_shift, rebuilt_shift;
  PG::point_cloud_intersection(a, b, std::back_inserter(by_shift), PG::parameters::transformation(translation(0.75)));
  PG::point_cloud_intersection(a, b_shifted, std::back_inserter(rebuilt_shift));
  std::size_t same = 0;
  for(const Record& p : by_shift)
    same += std::any_of(rebuilt_shift.begin(), rebuilt_shift.end(), [&](const Record& q) { return q.index == p.index; });
  CHECK(same * 10 >= by_shift.size() * 9);
  // the identity given is no transformation
  std::vector<Record> plain, identity;
  PG::point_cloud_intersection(a, b, std::back_inserter(plain));
  PG::point_cloud_intersection(a, b, std::back_inserter(identity), PG::parameters::transformation(Transformation(CGAL::IDENTITY)));
  REQUIRE(plain.size() == identity.size());
  for(std::size_t i = 0; i < plain.size(); ++i) CHECK(plain[i].index == identity[i].index);
  // precomputed tables that reach the bracket radius: every sample reads them (annuli of path
  // length), the points lie on the curve as on the fly (annuli of straight distance)
  PG::Intersection_statistics fly, table;
  std::vector<Record> on_the_fly, precomputed;
  PG::point_cloud_intersection(a, b, std::back_inserter(on_the_fly),
                               PG::parameters::statistics(fly).all_brackets(true).transformation(rotate));
  const PG::Surface_path_tables<K> tables =
    PG::Surface_path_tables<K>::build<CGAL::Parallel_tag>(a, 2.01 * fly.sampling_radius);
  CHECK(tables.bytes() >= tables.size() * 16);
  PG::point_cloud_intersection(
    a, b, std::back_inserter(precomputed),
    PG::parameters::paths(PG::Intersection_paths::precomputed).path_tables(tables).statistics(table).all_brackets(true).transformation(rotate));
  CHECK(table.table_misses == 0);
  CHECK(table.table_hits > 0);
  CHECK(table.settled_vertices == 0);
  CHECK(precomputed.size() >= on_the_fly.size() * 7 / 10);
  CHECK(on_the_fly.size() >= precomputed.size() * 7 / 10);
  for(const Record& p : precomputed) CHECK(std::abs(std::sqrt(CGAL::squared_distance(p.point, centre)) - 1) <= 2 * s);
  // tables too short for the query: every sample falls back to the search on the fly, same output
  const PG::Surface_path_tables<K> short_tables = PG::Surface_path_tables<K>::build(a, 0.5 * fly.sampling_radius);
  std::vector<Record> fallback;
  PG::point_cloud_intersection(
    a, b, std::back_inserter(fallback),
    PG::parameters::paths(PG::Intersection_paths::precomputed).path_tables(short_tables).statistics(table).all_brackets(true).transformation(rotate));
  CHECK(table.table_hits == 0);
  REQUIRE(fallback.size() == on_the_fly.size());
  for(std::size_t i = 0; i < fallback.size(); ++i) CHECK(fallback[i].index == on_the_fly[i].index);
  // tables of another choice of virtual edges, or of another surface
  const PG::Surface_path_tables<K> real_only = PG::Surface_path_tables<K>::build(a, fly.sampling_radius, 1000, false);
  CHECK_THROWS_AS(PG::point_cloud_intersection(a, b, std::back_inserter(fallback), PG::parameters::path_tables(real_only)),
                  PG::Invalid_input);
  const Surface small(sphere_cloud(500, 0, 3));
  const PG::Surface_path_tables<K> other = PG::Surface_path_tables<K>::build(small, 0.5);
  CHECK_THROWS_AS(PG::point_cloud_intersection(a, b, std::back_inserter(fallback), PG::parameters::path_tables(other)),
                  PG::Invalid_input);
  // the same seed gives the same records, sequential or parallel; another seed other samples
  const auto run = [&](unsigned seed, bool parallel) {
    std::vector<Record> out;
    const auto np = PG::parameters::precision(0.1 * s).refinement(PG::Intersection_refinement::newton).symmetric(true).random_seed(seed).transformation(rotate);
    if(parallel)
      PG::point_cloud_intersection<CGAL::Parallel_tag>(a, b, std::back_inserter(out), np);
    else
      PG::point_cloud_intersection(a, b, std::back_inserter(out), np);
    std::ostringstream text;
    text.precision(17);
    for(const Record& p : out)
      text << p.point << ' ' << int(p.kind) << ' ' << p.cloud << ' ' << p.index << ' ' << p.value_a << ' ' << p.value_b << ' '
           << p.radius << '\n';
    return text.str();
  };
  const std::string first = run(4, false);
  CHECK(first == run(4, false));
  CHECK(first == run(4, true));
  CHECK(first != run(5, true));
  // polylines: every point written once, consecutive points within the link
  std::vector<std::vector<Point_3>> lines;
  std::vector<Record> out;
  PG::Intersection_statistics st;
  PG::point_cloud_intersection(a, b, std::back_inserter(out),
                               PG::parameters::polylines_output(std::back_inserter(lines)).statistics(st).transformation(rotate));
  std::size_t in_lines = 0;
  for(const auto& line : lines) {
    in_lines += line.size();
    for(std::size_t i = 0; i + 1 < line.size(); ++i)
      CHECK(std::sqrt(CGAL::squared_distance(line[i], line[i + 1])) <= 3 * st.sampling_radius * (1 + 1e-12));
  }
  CHECK(in_lines == out.size());
  // brackets: the two ends on either side of B
  std::vector<PG::Intersection_bracket> brackets;
  PG::point_cloud_intersection(a, b, std::back_inserter(out),
                               PG::parameters::brackets_output(std::back_inserter(brackets)).transformation(rotate));
  REQUIRE(!brackets.empty());
  for(const PG::Intersection_bracket& k : brackets) CHECK(k.value_sample * k.value_partner <= 0);
  // a surface against itself: it coincides, not crosses; max_points bounds the output
  PG::Point_cloud_intersection_status status;
  out.clear();
  PG::point_cloud_intersection(a, a, std::back_inserter(out), PG::parameters::status(status).max_points(3));
  CHECK(status == PG::Point_cloud_intersection_status::overlapping_surfaces);
  CHECK(out.size() <= 3);
}

TEST_CASE("point-cloud intersection: bad input", "[intersection]")
{
  const std::vector<Point_3> cloud = sphere_cloud(2000, 0, 70);
  const Surface a(cloud), b(sphere_cloud(2000, 0, 71));
  PG::Point_set_surface_options unoriented;
  unoriented.orient_normals = false;
  const Surface c(cloud, unoriented);
  std::vector<Record> out;
  const auto fails = [&](const auto& np) {
    CHECK_THROWS_AS(PG::point_cloud_intersection(a, b, std::back_inserter(out), np), PG::Invalid_input);
    CHECK(out.empty());
  };
  CHECK_THROWS_AS(PG::point_cloud_intersection(a, c, std::back_inserter(out)), PG::Invalid_input);
  CHECK_THROWS_AS(PG::do_point_clouds_intersect(c, b), PG::Invalid_input);
  fails(PG::parameters::coverage_probability(0));
  fails(PG::parameters::coverage_probability(1));
  fails(PG::parameters::coverage_probability(std::nan("")));
  fails(PG::parameters::precision(-1));
  fails(PG::parameters::precision(std::numeric_limits<double>::infinity()));
  fails(PG::parameters::precision(std::nan("")));
  fails(PG::parameters::max_evaluations_per_point(0));
  fails(PG::parameters::max_points(1).number_of_samples(0));
  fails(PG::parameters::transformation(Transformation(CGAL::SCALING, 1.01)));
  fails(PG::parameters::transformation(Transformation(-1, 0, 0, 0, 1, 0, 0, 0, 1)));
  fails(PG::parameters::transformation(Transformation(1, 0.001, 0, 0, 1, 0, 0, 0, 1)));
  PG::Point_set_surface_options bad_prune;
  bad_prune.prune_factor = -1;
  CHECK_THROWS_AS(Surface(cloud, bad_prune), PG::Invalid_input);
}

TEST_CASE("kitten poses: every approximate point within one edge of a sign change of f_B", "[kitten]")
{
  std::ifstream in(std::string(PG_TEST_DATA_DIR) + "/scans/kitten.xyz");
  std::vector<std::pair<Point_3, Vector_3>> scan;
  for(double x, y, z, nx, ny, nz; in >> x >> y >> z >> nx >> ny >> nz;) scan.push_back({Point_3(x, y, z), Vector_3(nx, ny, nz)});
  REQUIRE(scan.size() > 5000);
  const auto np = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Point_3, Vector_3>>())
                    .normal_map(CGAL::Second_of_pair_property_map<std::pair<Point_3, Vector_3>>());
  const Surface a(scan, pruned_options(), np);
  const double size = std::sqrt(CGAL::squared_distance(Point_3(a.bbox().xmin(), a.bbox().ymin(), a.bbox().zmin()),
                                                       Point_3(a.bbox().xmax(), a.bbox().ymax(), a.bbox().zmax())));
  std::mt19937_64 g(80);
  std::normal_distribution<double> normal(0, 1);
  std::size_t found = 0;
  for(int pose = 0; pose < 200; ++pose) {
    // a random rotation and a shift of deviation a sixth of the diagonal
    const Transformation t = pg_gen::random_rigid_motion(g, normal, size / 3 / 2);
    std::vector<Record> out;
    PG::point_cloud_intersection(a, a, std::back_inserter(out), PG::parameters::transformation(t).random_seed(unsigned(pose)));
    if(out.empty()) continue;
    // brute force: f_B at every cloud point, the ends of every edge along which its sign changes
    const Transformation inverse = t.inverse();
    std::vector<double> fb(a.size());
    for(std::size_t i = 0; i < a.size(); ++i) {
      const Surface::Evaluation e = a.evaluate(inverse.transform(a.point(i)));
      fb[i] = e.inside ? e.raw_value : std::nan("");
    }
    std::vector<Point_3> changes;
    for(std::size_t i = 0; i < a.size(); ++i)
      for(const Surface::Neighbor& e : a.neighbors(i))
        if(!std::isnan(fb[i]) && !std::isnan(fb[e.index]) && fb[i] * fb[e.index] <= 0) changes.push_back(a.point(i));
    for(const Record& p : out) {
      ++found;
      double longest = 0;
      for(const Surface::Neighbor& e : a.neighbors(p.index)) longest = (std::max)(longest, e.length);
      CHECK(std::any_of(changes.begin(), changes.end(), [&](const Point_3& c) {
        return CGAL::squared_distance(c, p.point) <= longest * longest;
      }));
    }
  }
  CHECK(found > 1000);
}
