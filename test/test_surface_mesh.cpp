// The point-cloud surface as a geometric object: rays against a noisy sphere and a plane with a
// hole, the zero set meshed by the 3D mesh generator (closed, outward, near the true sphere, of the
// right volume), normals given by a normal map (a bundled scan with its own normals), normals
// propagated over a cloud with holes (the vertices of a bundled mesh with holes), and a graph
// built beforehand. Errors of these entry points. Faults: open clouds are refused before meshing,
// the bound on the number of vertices (estimated before, enforced during meshing), a far outlier
// that leaves the mesh as it is, and ray directions of any nonzero finite length.

#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/mesh_point_set_surface.h>
#include <CGAL/Proximity_graphs/sphere_of_influence_graph.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/property_map.h>

#include "generators/surface_samples.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace PG = CGAL::Proximity_graphs;

namespace {

typedef CGAL::Epick K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef K::Ray_3 Ray_3;

using pg_gen::noisy_unit_sphere;

Vector_3 random_direction(std::mt19937_64& g)
{
  std::normal_distribution<double> normal(0, 1);
  const Vector_3 v(normal(g), normal(g), normal(g));
  return v / std::sqrt(v.squared_length());
}

double distance_to_origin(const Point_3& p) { return std::sqrt((p - CGAL::ORIGIN).squared_length()); }

} // namespace

TEST_CASE("surface rays: the first crossing with a noisy sphere, from outside and inside", "[surface][ray]")
{
  std::mt19937_64 g(31);
  const std::vector<Point_3> cloud = noisy_unit_sphere(4000, 0.003, g);
  PG::Point_set_surface_options o;
  o.eta = 4;
  o.detect_boundary = false; // a closed cloud; a wide kernel would flag a few places of uneven sampling
  const PG::Point_set_surface_3<> surface(cloud, o);
  double worst_outside = 0, worst_inside = 0;
  std::size_t hits = 0;
  for(int i = 0; i < 100; ++i) {
    const Vector_3 u = random_direction(g);
    // From 3 units away towards the centre: the near side, at distance about 2.
    const Point_3 far = CGAL::ORIGIN + 3 * u;
    const std::optional<Point_3> near_side = surface.intersect(Ray_3(far, CGAL::ORIGIN));
    // From the centre outwards: the sphere in that direction.
    const std::optional<Point_3> from_inside = surface.intersect(Ray_3(CGAL::ORIGIN, CGAL::ORIGIN + u));
    if(!near_side || !from_inside) continue;
    ++hits;
    worst_outside = (std::max)(worst_outside, std::abs(distance_to_origin(*near_side) - 1));
    CHECK(CGAL::squared_distance(*near_side, far) < 2.1 * 2.1); // the near side, not the far one
    worst_inside = (std::max)(worst_inside, std::abs(distance_to_origin(*from_inside) - 1));
    CHECK((*from_inside - CGAL::ORIGIN) * u > 0);
  }
  CHECK(hits == 100);
  CHECK(worst_outside < 0.01);
  CHECK(worst_inside < 0.01);
  // Rays that pass beside the sphere, or point away from it, meet nothing.
  CHECK_FALSE(surface.intersect(Ray_3(Point_3(3, 3, 0), Point_3(3, 4, 0))));
  CHECK_FALSE(surface.intersect(Ray_3(Point_3(0, 0, 2), Point_3(0, 0, 3))));
  CHECK_FALSE(surface.intersect(Ray_3(Point_3(-3, 1.3, 0), Point_3(3, 1.3, 0))));
  CHECK_THROWS_AS(surface.intersect(Ray_3(Point_3(0, 0, 2), Point_3(0, 0, 2))), PG::Invalid_input);
}

TEST_CASE("surface rays: through the hole of a plane, onto the plane elsewhere", "[surface][ray]")
{
  std::mt19937_64 g(32);
  const std::vector<Point_3> cloud = pg_gen::holed_square(6000, 0.4, 0.002, g);
  const PG::Point_set_surface_3<> surface(cloud);
  // Straight down through the middle of the hole: nothing.
  CHECK_FALSE(surface.intersect(Ray_3(Point_3(0, 0, 1), Point_3(0, 0, 0))));
  CHECK_FALSE(surface.intersect(Ray_3(Point_3(0.1, -0.05, 1), Point_3(0.1, -0.05, 0))));
  // Down onto the sampled part, also obliquely: the plane.
  for(const auto& [x, y] : {std::make_pair(0.7, 0.0), std::make_pair(-0.5, 0.6), std::make_pair(0.1, -0.8)}) {
    const std::optional<Point_3> hit = surface.intersect(Ray_3(Point_3(x + 0.3, y, 1), Point_3(x, y, 0)));
    REQUIRE(hit);
    CHECK(std::abs(hit->z()) < 0.003);
    CHECK(std::abs(hit->x() - x) < 0.003);
  }
}

TEST_CASE("surface mesh: a closed, outward surface near the sphere, of the sphere's volume", "[surface][mesh]")
{
  std::mt19937_64 g(33);
  const std::vector<Point_3> cloud = noisy_unit_sphere(3000, 0.002, g);
  PG::Point_set_surface_options o;
  o.eta = 4;
  o.detect_boundary = false; // closed
  const PG::Point_set_surface_3<> surface(cloud, o);
  CGAL::Surface_mesh<Point_3> mesh;
  PG::mesh_point_set_surface(surface, mesh);
  INFO("vertices " << num_vertices(mesh) << ", faces " << num_faces(mesh));
  CHECK(num_faces(mesh) > 500);
  CHECK(CGAL::is_closed(mesh));
  double worst = 0, squares = 0;
  for(auto v : vertices(mesh)) {
    const double d = distance_to_origin(mesh.point(v)) - 1;
    worst = (std::max)(worst, std::abs(d));
    squares += d * d;
  }
  // The vertices are on the zero set of f, which follows the cloud (noise 0.002, spacing about 0.04).
  CHECK(std::sqrt(squares / double(num_vertices(mesh))) < 0.004);
  CHECK(worst < 0.015);
  // Positive volume: the facets face outwards; a polyhedron inscribed in the sphere is a little smaller.
  const double volume = CGAL::Polygon_mesh_processing::volume(mesh);
  CHECK(volume > 0.95 * 4.18879);
  CHECK(volume < 1.01 * 4.18879);

  PG::Surface_meshing_options bad;
  bad.facet_angle = 40;
  CHECK_THROWS_AS(PG::mesh_point_set_surface(surface, mesh, bad), PG::Invalid_input);
  PG::Point_set_surface_options unoriented = o;
  unoriented.orient_normals = false;
  CHECK_THROWS_AS(PG::mesh_point_set_surface(PG::Point_set_surface_3<>(cloud, unoriented), mesh), PG::Invalid_input);
}

TEST_CASE("surface: normals from a normal map orient the scan like the propagation does", "[surface][normals]")
{
  // The bundled kitten scan: six numbers per line, the point and its outward normal.
  std::ifstream in(std::string(PG_TEST_DATA_DIR) + "/scans/kitten.xyz");
  REQUIRE(in);
  typedef std::pair<Point_3, Vector_3> Point_with_normal;
  std::vector<Point_with_normal> scan;
  for(double x, y, z, nx, ny, nz; in >> x >> y >> z >> nx >> ny >> nz;) scan.push_back({Point_3(x, y, z), Vector_3(nx, ny, nz)});
  REQUIRE(scan.size() == 5210);
  const CGAL::First_of_pair_property_map<Point_with_normal> point_map;
  const CGAL::Second_of_pair_property_map<Point_with_normal> normal_map;
  PG::Point_set_surface_options o;
  o.eta = 4;
  const PG::Point_set_surface_3<> given(scan, o, CGAL::parameters::point_map(point_map).normal_map(normal_map));
  const PG::Point_set_surface_3<> propagated(scan, o, CGAL::parameters::point_map(point_map));
  CHECK(given.has_oriented_normals());
  std::size_t agree = 0, along_scan = 0;
  for(std::size_t i = 0; i < scan.size(); i += 5) {
    const auto a = given.evaluate(scan[i].first), b = propagated.evaluate(scan[i].first);
    CHECK(a.value == Approx(b.value * (a.normal * b.normal > 0 ? 1 : -1)).margin(1e-12));
    agree += a.normal * b.normal > 0;
    along_scan += a.normal * scan[i].second > 0;
  }
  const std::size_t tested = (scan.size() + 4) / 5;
  CHECK(along_scan == tested);           // given normals decide the sign everywhere
  CHECK(agree >= 0.99 * double(tested)); // the propagation finds the same orientation almost everywhere
  std::vector<Point_with_normal> broken = scan;
  broken[17].second = Vector_3(0, 0, 0);
  CHECK_THROWS_AS(PG::Point_set_surface_3<>(broken, o, CGAL::parameters::point_map(point_map).normal_map(normal_map)),
                  PG::Invalid_input);
}

TEST_CASE("surface: on a graph built beforehand, pruned or not", "[surface]")
{
  std::mt19937_64 g(34);
  const std::vector<Point_3> cloud = noisy_unit_sphere(1500, 0.002, g);
  PG::Point_set_surface_options o;
  o.r = 2;
  const PG::Point_set_surface_3<> inside(cloud, o);
  o.r = 5; // replaced by the graph's r
  const PG::Influence_graph graph = PG::make_r_sphere_of_influence_graph(cloud, 2);
  const PG::Point_set_surface_3<> outside(cloud, graph, o);
  CHECK(outside.options().r == 2);
  for(int i = 0; i < 50; ++i) {
    const Point_3 q = CGAL::ORIGIN + (0.97 + 0.001 * i) * random_direction(g);
    CHECK(inside(q) == outside(q));
  }
  const PG::Influence_graph pruned = PG::make_r_sphere_of_influence_graph(cloud, 2, PG::parameters::prune_factor(1.0));
  const PG::Point_set_surface_3<> on_pruned(cloud, pruned, o);
  CHECK(on_pruned.project(Point_3(0, 0, 1.01)));
  const std::vector<Point_3> fewer(cloud.begin(), cloud.begin() + 1000);
  CHECK_THROWS_AS(PG::Point_set_surface_3<>(fewer, graph, o), PG::Invalid_input);
  CHECK_THROWS_AS(PG::Point_set_surface_3<>(std::vector<Point_3>(), PG::Influence_graph(), o), PG::Invalid_input);
}

TEST_CASE("surface: normals propagated over a cloud with holes agree with its mesh", "[surface][normals]")
{
  // The vertices of a bundled elephant mesh with several holes: the propagation must reach every
  // component without crossing the holes inconsistently, and end; the mesh's vertex normals are
  // the reference orientation.
  CGAL::Surface_mesh<Point_3> elephant;
  REQUIRE(CGAL::IO::read_OFF(std::string(PG_TEST_DATA_DIR) + "/scans/elephant-with-holes.off", elephant));
  REQUIRE(num_vertices(elephant) == 2798);
  REQUIRE_FALSE(CGAL::is_closed(elephant));
  auto normals = elephant.add_property_map<CGAL::Surface_mesh<Point_3>::Vertex_index, Vector_3>("v:n").first;
  CGAL::Polygon_mesh_processing::compute_vertex_normals(elephant, normals);
  std::vector<Point_3> cloud;
  for(auto v : vertices(elephant)) cloud.push_back(elephant.point(v));
  const PG::Point_set_surface_3<> surface(cloud);
  std::size_t agree = 0, opposed = 0;
  for(auto v : vertices(elephant)) {
    const double c = surface.evaluate(elephant.point(v)).normal * normals[v];
    agree += c > 0.5;
    opposed += c < -0.5;
  }
  INFO("agree " << agree << ", opposed " << opposed);
  // Outwards, as the mesh's, nearly everywhere (Hoppe's cost alone: 821 agree, 1967 opposed).
  CHECK(agree >= std::size_t(0.98 * 2798));
  // Points on the surface project onto it.
  std::size_t projected = 0;
  for(std::size_t i = 0; i < cloud.size(); i += 7) projected += bool(surface.project(cloud[i]));
  CHECK(projected >= std::size_t(0.97 * double((cloud.size() + 6) / 7)));
}

namespace {

std::vector<Point_3> fibonacci_points(std::size_t n, bool upper_half_only = false)
{
  std::vector<Point_3> p;
  for(std::size_t i = 0; i < n; ++i) {
    const double z = 1 - 2 * (double(i) + 0.5) / double(n), r = std::sqrt(1 - z * z), a = 2.399963229728653 * double(i);
    if(!upper_half_only || z > 0) p.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return p;
}

// The message of the Invalid_input that `f` throws, empty if it throws none.
template <class F>
std::string invalid_input_message(const F& f)
{
  try {
    f();
  } catch(const PG::Invalid_input& e) {
    return e.what();
  }
  return "";
}

} // namespace

TEST_CASE("surface mesh: open clouds are refused before meshing", "[surface][mesh][faults]")
{
  const std::vector<Point_3> hemisphere = fibonacci_points(800, true);
  REQUIRE(hemisphere.size() == 400);
  std::vector<Point_3> patch;
  for(int i = 0; i < 20; ++i)
    for(int j = 0; j < 20; ++j) patch.emplace_back(i / 20.0 + 0.01 * ((i * 7 + j) % 3), j / 20.0, 0.0);
  const std::vector<Point_3>* const clouds[] = {&hemisphere, &patch};
  for(const std::vector<Point_3>* cloud : clouds)
    for(bool detect : {true, false}) {
      PG::Point_set_surface_options o;
      o.detect_boundary = detect;
      const PG::Point_set_surface_3<> surface(*cloud, o);
      CGAL::Surface_mesh<Point_3> mesh;
      const std::string what = invalid_input_message([&] { PG::mesh_point_set_surface(surface, mesh); });
      INFO(what);
      CHECK(what.rfind("the cloud is not closed (or its normals point inwards): the inside of its surface reaches the "
                       "bounding sphere of the mesh domain (at ", 0) == 0);
    }
}

TEST_CASE("surface mesh: the largest number of vertices", "[surface][mesh][faults]")
{
  std::mt19937_64 g(35);
  const std::vector<Point_3> cloud = noisy_unit_sphere(2000, 0.002, g);
  PG::Point_set_surface_options o;
  o.detect_boundary = false;
  const PG::Point_set_surface_3<> surface(cloud, o);
  // The area estimate is about the sphere's.
  CHECK(surface.sampled_area() > 0.7 * 4 * 3.14159);
  CHECK(surface.sampled_area() < 1.3 * 4 * 3.14159);
  CGAL::Surface_mesh<Point_3> mesh;
  // Facets of radius 1e-6 need some 10^12 vertices: refused at once, before the mesher runs.
  PG::Surface_meshing_options tiny;
  tiny.facet_size = 1e-6;
  const std::string estimated = invalid_input_message([&] { PG::mesh_point_set_surface(surface, mesh, tiny); });
  INFO(estimated);
  CHECK(estimated.rfind("the mesh would have about ", 0) == 0);
  CHECK(estimated.find("more than the largest number of vertices allowed, 10000000") != std::string::npos);
  // Within the bound, the mesh as without one.
  CGAL::Surface_mesh<Point_3> bounded, free;
  PG::mesh_point_set_surface(surface, bounded, {}, PG::parameters::maximum_number_of_vertices(100000));
  PG::mesh_point_set_surface(surface, free);
  const std::size_t needed = num_vertices(free);
  INFO("the mesh has " << needed << " vertices");
  CHECK(num_vertices(bounded) == needed);
  CHECK(CGAL::is_closed(bounded));
  // One vertex fewer: the estimate, a lower one, does not exceed it, but the mesher reaches it and stops.
  const std::string reached = invalid_input_message(
    [&] { PG::mesh_point_set_surface(surface, mesh, {}, PG::parameters::maximum_number_of_vertices(needed - 1)); });
  INFO(reached);
  CHECK(reached.rfind("the mesher reached the largest number of vertices allowed, " + std::to_string(needed - 1) +
                        ", before the facets met the criteria", 0) == 0);
  // The default criteria make about 1.7 times the estimate (731 vertices here, 421 estimated): a
  // quarter of the vertices made is refused before meshing.
  const std::string estimate = invalid_input_message(
    [&] { PG::mesh_point_set_surface(surface, mesh, {}, PG::parameters::maximum_number_of_vertices(needed / 4)); });
  CHECK(estimate.rfind("the mesh would have about ", 0) == 0);
  CHECK_THROWS_AS(PG::mesh_point_set_surface(surface, mesh, {}, PG::parameters::maximum_number_of_vertices(3)), PG::Invalid_input);
}

TEST_CASE("surface mesh: a far outlier leaves the mesh of the sphere as it is", "[surface][mesh][faults]")
{
  const std::vector<Point_3> sphere = fibonacci_points(1500);
  std::vector<Point_3> with_outlier = sphere;
  with_outlier.emplace_back(3e10, 0.0, 0.0);
  PG::Point_set_surface_options o;
  o.detect_boundary = false;
  const PG::Point_set_surface_3<> alone(sphere, o), surface(with_outlier, o);
  REQUIRE(surface.is_isolated(1500));
  CHECK(surface.sampled_area() == Approx(alone.sampled_area()).epsilon(1e-12));
  CGAL::Surface_mesh<Point_3> a, b;
  PG::mesh_point_set_surface(alone, a);
  PG::mesh_point_set_surface(surface, b);
  CHECK(num_vertices(a) == num_vertices(b));
  CHECK(num_faces(a) == num_faces(b));
  CHECK(CGAL::is_closed(b));
  double worst = 0;
  for(auto v : vertices(b)) worst = (std::max)(worst, std::abs(distance_to_origin(b.point(v)) - 1));
  CHECK(worst < 0.02);
}

TEST_CASE("surface rays: directions of any nonzero finite length", "[surface][ray][faults]")
{
  std::mt19937_64 g(36);
  const std::vector<Point_3> cloud = noisy_unit_sphere(3000, 0.002, g);
  PG::Point_set_surface_options o;
  o.detect_boundary = false;
  const PG::Point_set_surface_3<> surface(cloud, o);
  for(int i = 0; i < 20; ++i) {
    const Vector_3 u = random_direction(g);
    const Point_3 source = CGAL::ORIGIN + 3 * u;
    const std::optional<Point_3> unit = surface.intersect(Ray_3(source, -u));
    REQUIRE(unit);
    for(double length : {1e308, 1e-320, 4.9e-324 * 7}) {
      INFO("length " << length);
      // Subnormal components are rounded to few bits: the reference is the ray along the direction
      // they hold, scaled exactly into the normal range.
      const Vector_3 d(-u.x() * length, -u.y() * length, -u.z() * length);
      const int e = length < 1 ? 1070 : 0;
      const std::optional<Point_3> along = surface.intersect(source, Vector_3(std::ldexp(d.x(), e), std::ldexp(d.y(), e),
                                                                             std::ldexp(d.z(), e)));
      REQUIRE(along);
      const std::optional<Point_3> hit = surface.intersect(source, d);
      REQUIRE(hit);
      CHECK(std::sqrt(CGAL::squared_distance(*hit, *along)) < 1e-9);
      CHECK(std::sqrt(CGAL::squared_distance(*hit, *unit)) < (length < 1e-300 ? 0.3 : 1e-6));
      if(length > 1) { // a Ray_3 keeps a long direction too
        const std::optional<Point_3> ray_hit = surface.intersect(Ray_3(source, d));
        REQUIRE(ray_hit);
        CHECK(std::sqrt(CGAL::squared_distance(*ray_hit, *unit)) < 1e-6);
      }
    }
  }
  const double nan = std::nan("");
  for(const Vector_3& bad : {Vector_3(0, 0, 0), Vector_3(nan, 0, 1), Vector_3(0, HUGE_VAL, 0)}) {
    const std::string what = invalid_input_message([&] { surface.intersect(Point_3(0, 0, 3), bad); });
    CHECK(what == "the direction of the ray is zero or not finite");
  }
}
