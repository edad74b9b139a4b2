// The point-cloud surface and its building blocks. The closed-form smallest eigenpair of symmetric
// 3x3 matrices: residual and eigenvector accuracy on matrices of known spectrum (random rotations
// of diagonal matrices), including nearly equal eigenvalues, rank-deficient matrices and extreme
// scales, and special cases. The weight functions: shape, support and closed forms. The surface:
// projection onto a noisy sphere, two sheets closer than the bandwidth (geodesic against
// Euclidean weights), a plane with a hole (boundary detection), a fixed bandwidth, errors, and the
// orientation of the normals on two separate spheres.

#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/smallest_eigenvector.h>
#include <CGAL/Proximity_graphs/surface_kernels.h>

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <utility>
#include <vector>

namespace PG = CGAL::Proximity_graphs;

namespace {

PG::Symmetric_matrix_3 upper(const Eigen::Matrix3d& b)
{
  return {{b(0, 0), b(0, 1), b(0, 2), b(1, 1), b(1, 2), b(2, 2)}};
}

} // namespace

TEST_CASE("smallest eigenpair: residual and eigenvector on known spectra", "[eigen]")
{
  std::mt19937_64 g(7);
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  double worst_residual = 0, worst_angle_times_gap = 0;
  for(int t = 0; t < 60000; ++t) {
    const Eigen::Matrix3d r = Eigen::Quaterniond(normal(g), normal(g), normal(g), normal(g)).normalized().toRotationMatrix();
    Eigen::Vector3d l;
    switch(t % 6) {
    case 0: l = {u(g), u(g), u(g)}; break;                         // generic
    case 1: l = {1, 1 + 1e-9 * u(g), 2 + u(g)}; break;             // nearly equal smallest pair
    case 2: l = {0, 1, 1 + 1e-12 * u(g)}; break;                   // nearly equal largest pair
    case 3: l = {1e-10 * u(g), 1e-10 * u(g), 1}; break;            // nearly rank 1
    case 4: l = {0, 0, u(g) + 0.1}; break;                         // rank 1
    default: l = {-u(g), u(g), 1e-3 * u(g)}; break;                // indefinite
    }
    const double scale = std::pow(10.0, (u(g) - 0.5) * 400);       // 1e-200 to 1e200
    const Eigen::Matrix3d b = r * l.asDiagonal() * r.transpose() * scale;
    const PG::Smallest_eigenpair_3 e = PG::smallest_eigenpair(upper(b));
    const Eigen::Vector3d v(e.vector[0], e.vector[1], e.vector[2]);
    REQUIRE(std::abs(v.norm() - 1) < 1e-14);
    worst_residual = std::max(worst_residual, (b * v - e.value * v).norm() / b.norm());
    Eigen::Index smallest;
    const double lmin = l.minCoeff(&smallest);
    double gap = 1e300;
    for(Eigen::Index k = 0; k < 3; ++k)
      if(k != smallest) gap = std::min(gap, l[k] - lmin);
    CHECK(std::abs(e.value / scale - lmin) <= 1e-13 * l.cwiseAbs().maxCoeff());
    if(gap > 1e-6 * l.cwiseAbs().maxCoeff())
      worst_angle_times_gap = std::max(worst_angle_times_gap, v.cross(r.col(smallest)).norm() * gap / l.cwiseAbs().maxCoeff());
  }
  CHECK(worst_residual < 1e-13);
  CHECK(worst_angle_times_gap < 1e-13); // the eigenvector error is within rounding over the relative gap
}

TEST_CASE("smallest eigenpair: special matrices", "[eigen]")
{
  const PG::Smallest_eigenpair_3 zero = PG::smallest_eigenpair({{0, 0, 0, 0, 0, 0}});
  CHECK(zero.value == 0);
  CHECK(zero.vector[2] == 1);
  const PG::Smallest_eigenpair_3 identity = PG::smallest_eigenpair({{3, 0, 0, 3, 0, 3}});
  CHECK(identity.value == 3);
  const PG::Smallest_eigenpair_3 diagonal = PG::smallest_eigenpair({{5, 0, 0, 2, 0, 9}});
  CHECK(diagonal.value == Approx(2).epsilon(1e-15));
  CHECK(std::abs(diagonal.vector[1]) == Approx(1).epsilon(1e-15));
  CHECK(std::isnan(PG::smallest_eigenpair({{std::nan(""), 0, 0, 1, 0, 1}}).value));
  // A plane's covariance: the normal is the z axis.
  const PG::Smallest_eigenpair_3 plane = PG::smallest_eigenpair({{2, 0.5, 0, 1, 0, 0}});
  CHECK(std::abs(plane.vector[2]) == Approx(1).epsilon(1e-15));
  CHECK(std::abs(plane.value) < 1e-15);
}

TEST_CASE("surface kernels: 1 at 0, decreasing, 0 beyond the support, continuous there", "[kernels]")
{
  for(PG::Surface_kernel k : {PG::Surface_kernel::gaussian, PG::Surface_kernel::cubic, PG::Surface_kernel::tricube,
                              PG::Surface_kernel::wendland}) {
    const PG::Surface_weight w(k, 1e-6);
    const double h = 0.25, support = w.support(h);
    CHECK(w(0, h) == 1);
    double previous = 1;
    for(int i = 1; i <= 1000; ++i) {
      const double value = w(support * i / 1000.0, h);
      CHECK(value <= previous);
      CHECK(value >= 0);
      previous = value;
    }
    CHECK(w(support * 1.000001, h) == 0);
    CHECK(w(support * 0.999999, h) <= (k == PG::Surface_kernel::gaussian ? 1.0001e-6 : 1e-10));
    CHECK(w.bandwidth_for_support(support) == Approx(h).epsilon(1e-15));
  }
  // The closed forms at d = h / 2.
  CHECK(PG::Surface_weight(PG::Surface_kernel::gaussian)(0.5, 1) == Approx(std::exp(-0.25)));
  CHECK(PG::Surface_weight(PG::Surface_kernel::cubic)(0.5, 1) == Approx(0.5));
  CHECK(PG::Surface_weight(PG::Surface_kernel::tricube)(0.5, 1) == Approx(std::pow(0.875, 3)));
  CHECK(PG::Surface_weight(PG::Surface_kernel::wendland)(0.5, 1) == Approx(0.1875));
  CHECK_THROWS_AS(PG::Surface_weight(PG::Surface_kernel::gaussian, 0), std::invalid_argument);
  CHECK_THROWS_AS(PG::Surface_weight(PG::Surface_kernel::gaussian, 1), std::invalid_argument);
}

namespace {

typedef CGAL::Epick::Point_3 Point_3;

std::vector<Point_3> noisy_sphere(std::size_t n, double noise, std::mt19937_64& g)
{
  std::normal_distribution<double> normal(0, 1);
  std::vector<Point_3> p;
  for(std::size_t i = 0; i < n; ++i) {
    const double x = normal(g), y = normal(g), z = normal(g), l = std::sqrt(x * x + y * y + z * z);
    const double r = 1 + noise * normal(g);
    p.emplace_back(r * x / l, r * y / l, r * z / l);
  }
  return p;
}

} // namespace

TEST_CASE("surface: projections onto a noisy sphere", "[surface]")
{
  std::mt19937_64 g(11);
  const std::vector<Point_3> cloud = noisy_sphere(5000, 0.005, g);
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> u(-0.025, 0.025);
  for(auto [distance, eta] : {std::make_pair(PG::Surface_distance::euclidean, 2.0), std::make_pair(PG::Surface_distance::geodesic, 4.0)}) {
    PG::Point_set_surface_options o;
    o.distance = distance;
    o.eta = eta;
    const PG::Point_set_surface_3<> surface(cloud, o);
    std::size_t projected = 0;
    double squares = 0;
    for(int i = 0; i < 500; ++i) {
      const double x = normal(g), y = normal(g), z = normal(g), l = std::sqrt(x * x + y * y + z * z), r = 1 + u(g);
      const std::optional<Point_3> p = surface.project(Point_3(r * x / l, r * y / l, r * z / l));
      if(!p) continue;
      ++projected;
      const double d = std::sqrt(CGAL::squared_distance(*p, Point_3(0, 0, 0))) - 1;
      squares += d * d;
    }
    CHECK(projected >= 490);
    CHECK(std::sqrt(squares / double(projected)) < 0.008); // the noise is 0.005
  }
}

TEST_CASE("surface: geodesic weights leave no zero set between close sheets", "[surface]")
{
  std::mt19937_64 g(12);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point_3> sheets; // z = 0 and z = 0.05, closer than the bandwidth
  for(int i = 0; i < 8000; ++i) sheets.emplace_back(u(g), u(g), i % 2 ? 0.0 : 0.05);
  std::size_t spurious[2] = {0, 0};
  for(int k = 0; k < 2; ++k) {
    PG::Point_set_surface_options o;
    o.distance = k == 0 ? PG::Surface_distance::euclidean : PG::Surface_distance::geodesic;
    o.eta = 4;
    o.detect_boundary = false;
    const PG::Point_set_surface_3<> surface(sheets, o);
    for(int i = 0; i < 500; ++i)
      if(std::abs(surface(Point_3(0.1 + 0.8 * u(g), 0.1 + 0.8 * u(g), 0.025))) < 0.005) ++spurious[k];
    // Both sheets are found where they are.
    const std::optional<Point_3> p = surface.project(Point_3(0.5, 0.5, 0.01));
    REQUIRE(p);
    CHECK(std::min(std::abs(p->z()), std::abs(p->z() - 0.05)) < 1e-4);
  }
  CHECK(spurious[0] > 250); // Euclidean: the midplane is a false surface
  CHECK(spurious[1] < 10);  // geodesic: it is not
}

TEST_CASE("surface: a plane, its hole, a fixed bandwidth and bad input", "[surface]")
{
  std::mt19937_64 g(13);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Point_3> plane;
  while(plane.size() < 4000) {
    const double x = u(g), y = u(g);
    if(x * x + y * y >= 0.16) plane.emplace_back(x, y, 0.0);
  }
  PG::Point_set_surface_options o;
  o.eta = 2;
  const PG::Point_set_surface_3<> surface(plane, o);
  const auto over_hole = surface.evaluate(Point_3(0, 0, 0));
  CHECK(!over_hole.inside);
  CHECK(!surface.project(Point_3(0, 0, 0.01)));
  const auto over_plane = surface.evaluate(Point_3(0.7, 0.1, 0.01));
  CHECK(over_plane.inside);
  CHECK(std::abs(over_plane.normal.z()) == Approx(1).epsilon(1e-12));
  CHECK(std::abs(over_plane.value) == Approx(0.01).epsilon(1e-9));
  o.bandwidth = 0.1;
  o.distance = PG::Surface_distance::euclidean;
  const PG::Point_set_surface_3<> fixed(plane, o);
  CHECK(fixed.evaluate(Point_3(0.6, -0.5, 0.2)).bandwidth == 0.1);
  CHECK(std::abs(fixed(Point_3(0.6, -0.5, 0.2))) == Approx(0.2).epsilon(1e-9));
  o.eta = 0;
  CHECK_THROWS_AS(PG::Point_set_surface_3<>(plane, o), PG::Invalid_input);
  o.eta = 1;
  o.bandwidth = -1;
  CHECK_THROWS_AS(PG::Point_set_surface_3<>(plane, o), PG::Invalid_input);
  CHECK_THROWS_AS(PG::Point_set_surface_3<>(std::vector<Point_3>(3, Point_3(0, 0, 0))), PG::Invalid_input);
  CHECK_THROWS_AS(PG::Point_set_surface_3<>(std::vector<Point_3>{Point_3(0, 0, std::nan("")), Point_3(1, 0, 0),
                                                                   Point_3(0, 1, 0), Point_3(1, 1, 0), Point_3(2, 2, 0)}),
                  PG::Invalid_input);
}

TEST_CASE("surface: oriented normals give f one sign on each side", "[surface]")
{
  std::mt19937_64 g(14);
  std::vector<Point_3> cloud = noisy_sphere(4000, 0.002, g);
  // A second, separate sphere: the orientation runs per connected component.
  for(const Point_3& p : noisy_sphere(2000, 0.002, g)) cloud.emplace_back(p.x() * 0.5 + 3, p.y() * 0.5, p.z() * 0.5);
  std::normal_distribution<double> normal(0, 1);
  for(PG::Surface_distance distance : {PG::Surface_distance::euclidean, PG::Surface_distance::geodesic}) {
    PG::Point_set_surface_options o;
    o.distance = distance;
    o.eta = 3;
    o.detect_boundary = false;
    const PG::Point_set_surface_3<> surface(cloud, o);
    std::size_t outside_negative = 0, inside_positive = 0;
    for(int i = 0; i < 300; ++i) {
      const double x = normal(g), y = normal(g), z = normal(g), l = std::sqrt(x * x + y * y + z * z);
      const double cx = i % 2 ? 0 : 3, s = i % 2 ? 1 : 0.5;
      outside_negative += surface(Point_3(cx + 1.03 * s * x / l, 1.03 * s * y / l, 1.03 * s * z / l)) < 0 ? 1 : 0;
      inside_positive += surface(Point_3(cx + 0.97 * s * x / l, 0.97 * s * y / l, 0.97 * s * z / l)) > 0 ? 1 : 0;
    }
    // Outward normals: a(x) - x points inwards outside the sphere (f < 0), outwards inside (f > 0).
    CHECK(outside_negative == 300);
    CHECK(inside_positive == 300);
  }
  PG::Point_set_surface_options o;
  o.orient_normals = false;
  const PG::Point_set_surface_3<> unoriented(cloud, o);
  CHECK(std::abs(unoriented(Point_3(1.03, 0, 0))) > 0);
}
