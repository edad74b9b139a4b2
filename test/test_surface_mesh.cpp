// The point-cloud surface as a geometric object: rays against a noisy sphere and a plane with a
// hole, the zero set meshed by the 3D mesh generator (closed, outward, near the true sphere, of the
// right volume), normals given by a normal map (a bundled scan with its own normals), normals
// propagated over a cloud with holes (the vertices of a bundled mesh with holes), and a graph
// built beforehand. Errors of these entry points.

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
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Point_3> cloud;
  while(cloud.size() < 6000) {
    const double x = u(g), y = u(g);
    if(x * x + y * y > 0.4 * 0.4) cloud.emplace_back(x, y, 0.002 * u(g));
  }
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
