// The point-cloud surface and its building blocks. The closed-form smallest eigenpair of symmetric
// 3x3 matrices: residual and eigenvector accuracy on matrices of known spectrum (random rotations
// of diagonal matrices), including nearly equal eigenvalues, rank-deficient matrices and extreme
// scales, and special cases. The weight functions: shape, support and closed forms. The surface:
// projection onto a noisy sphere, two sheets closer than the bandwidth (geodesic against
// Euclidean weights), a plane with a hole (boundary detection), a fixed bandwidth, errors, and the
// orientation of the normals on two separate spheres. Against analytic surfaces: projections onto a
// noisy torus, the cavity of a folded sheet (geodesic against Euclidean weights), a plane whose
// density changes 10 times (automatic against fixed bandwidth) and the radius of a detected rim.
// Faults: a far outlier (a component of its own, no effect on the surface near the cloud), clouds
// and neighbourhoods that fit no plane (collinear, coincident, a row at the end of an arm), tiny
// and huge coplanar clouds, normals of any nonzero finite length and what names a bad one.

#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/smallest_eigenvector.h>
#include <CGAL/Proximity_graphs/surface_kernels.h>

#include "generators/surface_samples.h"

#include <Eigen/Dense>
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <string>
#include <thread>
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

using pg_gen::noisy_unit_sphere;

} // namespace

TEST_CASE("surface: projections onto a noisy sphere", "[surface]")
{
  std::mt19937_64 g(11);
  const std::vector<Point_3> cloud = noisy_unit_sphere(5000, 0.005, g);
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
  const std::vector<Point_3> plane = pg_gen::holed_square(4000, 0.4, 0, g);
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
  std::vector<Point_3> cloud = noisy_unit_sphere(4000, 0.002, g);
  // A second, separate sphere: the orientation runs per connected component.
  for(const Point_3& p : noisy_unit_sphere(2000, 0.002, g)) cloud.emplace_back(p.x() * 0.5 + 3, p.y() * 0.5, p.z() * 0.5);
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

namespace {

const double pi = 3.141592653589793;

double square(double x) { return x * x; }

// The distance from p to the torus of axis z with major radius R and tube radius r (negative inside the tube).
double torus_distance(const Point_3& p, double R, double r)
{
  return std::sqrt(square(std::sqrt(p.x() * p.x() + p.y() * p.y()) - R) + p.z() * p.z()) - r;
}

// A point uniform over the area of that torus, moved by `offset` along the tube's normal. The area
// element is proportional to R + r cos(v) for the angle v around the tube, hence the rejection.
Point_3 torus_point(double R, double r, double offset, std::mt19937_64& g)
{
  std::uniform_real_distribution<double> u(0, 1);
  while(true) {
    const double a = 2 * pi * u(g), v = 2 * pi * u(g);
    if(u(g) * (R + r) > R + r * std::cos(v)) continue;
    const double t = r + offset, rho = R + t * std::cos(v);
    return Point_3(rho * std::cos(a), rho * std::sin(a), t * std::sin(v));
  }
}

// A sheet folded into a "C" around a thin cavity: the walls z = 0 and z = gap over the unit
// square, joined along x = 1 by a half cylinder of diameter gap; uniform over the area.
std::vector<Point_3> folded_sheet(std::size_t n, double gap, std::mt19937_64& g)
{
  std::uniform_real_distribution<double> u(0, 1);
  const double radius = gap / 2, total = 2 + pi * radius; // lengths of the walls and of the fold
  std::vector<Point_3> p;
  for(std::size_t i = 0; i < n; ++i) {
    const double t = total * u(g), y = u(g);
    if(t < 1)
      p.emplace_back(t, y, 0.0);
    else if(t < 2)
      p.emplace_back(t - 1, y, gap);
    else {
      const double a = (t - 2) / radius;
      p.emplace_back(1 + radius * std::sin(a), y, radius - radius * std::cos(a));
    }
  }
  return p;
}

} // namespace

TEST_CASE("surface: projections onto a noisy torus", "[surface]")
{
  const double R = 2, r = 0.5, sigma = 0.02;
  const std::size_t n = 8000; // mean spacing sqrt(4 pi^2 R r / n) = 0.07
  std::mt19937_64 g(21);
  std::normal_distribution<double> normal(0, 1);
  std::vector<Point_3> cloud;
  double cloud_squares = 0;
  for(std::size_t i = 0; i < n; ++i) {
    const double offset = sigma * normal(g);
    cloud.push_back(torus_point(R, r, offset, g));
    cloud_squares += square(torus_distance(cloud.back(), R, r));
  }
  const double cloud_rms = std::sqrt(cloud_squares / double(n)); // the noise as sampled, about sigma
  std::uniform_real_distribution<double> offset(-0.05, 0.05);
  // The fit averages the noise of its support (about 30 points Euclidean, 15 geodesic) and adds
  // the bias of fitting the tube (about 0.003 without noise): the projections must be clearly
  // closer to the torus than the samples are (0.48 and 0.58 of the noise measured, spacing / 6).
  const struct { PG::Surface_distance distance; double eta, bound; } cases[] = {
    {PG::Surface_distance::euclidean, 4, 0.6}, {PG::Surface_distance::geodesic, 6, 0.7}};
  for(const auto& c : cases) {
    PG::Point_set_surface_options o;
    o.distance = c.distance;
    o.eta = c.eta;
    const PG::Point_set_surface_3<> surface(cloud, o);
    std::size_t projected = 0;
    double squares = 0;
    for(int i = 0; i < 500; ++i) {
      const double d = offset(g);
      const std::optional<Point_3> p = surface.project(torus_point(R, r, d, g));
      if(!p) continue;
      ++projected;
      squares += square(torus_distance(*p, R, r));
    }
    const double rms = std::sqrt(squares / double(projected));
    INFO("eta " << c.eta << ": " << projected << " projected, rms " << rms << ", noise " << cloud_rms);
    CHECK(projected >= 490);
    CHECK(rms < c.bound * cloud_rms);
  }
}

TEST_CASE("surface: geodesic weights leave the cavity of a folded sheet empty", "[surface]")
{
  const double gap = 0.08;
  std::mt19937_64 g(22);
  const std::vector<Point_3> cloud = folded_sheet(8000, gap, g); // spacing about 0.016
  std::uniform_real_distribution<double> u(0, 1);
  // Far from the fold, whose geodesic path between the walls is longer than the support.
  std::vector<Point_3> columns, middle;
  for(int i = 0; i < 400; ++i) {
    columns.emplace_back(0.1 + 0.6 * u(g), 0.1 + 0.8 * u(g), 0.0);
    middle.emplace_back(0.1 + 0.6 * u(g), 0.1 + 0.8 * u(g), gap * (0.3 + 0.4 * u(g)));
  }
  struct Defects { std::size_t sign_changes = 0, near_zero = 0, on_wall = 0, between = 0; double smallest = 1e300; };
  Defects found[2];
  for(int k = 0; k < 2; ++k) {
    PG::Point_set_surface_options o;
    o.distance = k == 0 ? PG::Surface_distance::euclidean : PG::Surface_distance::geodesic;
    o.eta = 6;
    const PG::Point_set_surface_3<> surface(cloud, o);
    Defects& d = found[k];
    for(const Point_3& c : columns) {
      // The support reaches both walls from the middle: only the distance tells them apart.
      const PG::Point_set_surface_3<>::Evaluation centre = surface.evaluate(Point_3(c.x(), c.y(), gap / 2));
      REQUIRE(PG::Surface_weight(o.kernel, o.theta_epsilon).support(centre.bandwidth) > gap / 2);
      // A vertical segment across the inner 60% of the cavity.
      bool changed = false;
      double previous = 0;
      for(int j = 0; j <= 40; ++j) {
        const double f = surface(Point_3(c.x(), c.y(), gap * (0.2 + 0.6 * j / 40.0)));
        changed = changed || (j > 0 && (f > 0) != (previous > 0));
        d.smallest = std::min(d.smallest, std::abs(f));
        previous = f;
      }
      d.sign_changes += changed ? 1 : 0;
    }
    for(const Point_3& m : middle) {
      d.near_zero += std::abs(surface(m)) < 0.1 * gap ? 1 : 0;
      const std::optional<Point_3> p = surface.project(m);
      if(!p) continue;
      const double to_wall = std::min(std::abs(p->z()), std::abs(p->z() - gap));
      d.on_wall += to_wall < 1e-4 ? 1 : 0;
      d.between += to_wall > 0.25 * gap ? 1 : 0;
    }
    if(k == 1) { // the normals turn around the fold: they point out of the cavity on both walls
      std::size_t outward = 0;
      for(const Point_3& c : columns)
        outward += surface(Point_3(c.x(), c.y(), -0.25 * gap)) < 0 && surface(Point_3(c.x(), c.y(), 1.25 * gap)) < 0 &&
                       surface(Point_3(c.x(), c.y(), 0.5 * gap)) > 0 ? 1 : 0;
      CHECK(outward == columns.size());
    }
  }
  INFO("Euclidean: " << found[0].sign_changes << " columns with sign changes, " << found[0].near_zero << " near 0, "
                     << found[0].on_wall << " on a wall, " << found[0].between << " between");
  INFO("geodesic: " << found[1].sign_changes << " columns with sign changes, min |f| " << found[1].smallest << ", "
                    << found[1].on_wall << " on a wall, " << found[1].between << " between");
  // Euclidean weights average both walls: a false surface runs through the cavity. The projections
  // start on the tangent plane of the nearest wall, whose fit holds: they reach the walls (none lands
  // between them, 390 of 400 on a wall).
  CHECK(found[0].sign_changes >= 300);
  CHECK(found[0].near_zero >= 150);
  CHECK(found[0].between == 0);
  // Geodesic weights: f keeps its sign and stays at least the distance to the nearer wall, about.
  CHECK(found[1].sign_changes == 0);
  CHECK(found[1].smallest > 0.15 * gap);
  CHECK(found[1].on_wall >= 388);
  CHECK(found[1].between == 0);
}

TEST_CASE("surface: the automatic bandwidth follows a 10x change of density", "[surface]")
{
  const double sigma = 0.001;
  std::mt19937_64 g(23);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> normal(0, 1);
  std::vector<Point_3> cloud; // a noisy plane, 10 times denser for x < 0 (spacings 0.014 and 0.045)
  for(int i = 0; i < 5500; ++i) {
    const double x = i < 5000 ? -u(g) : u(g), y = u(g);
    cloud.emplace_back(x, y, sigma * normal(g));
  }
  std::vector<Point_3> queries[2]; // within 0.02 of the plane, dense and sparse halves
  for(int side = 0; side < 2; ++side)
    for(int i = 0; i < 300; ++i) {
      const double x = (side == 0 ? -1 : 1) * (0.1 + 0.8 * u(g)), y = 0.1 + 0.8 * u(g);
      queries[side].emplace_back(x, y, 0.02 * (2 * u(g) - 1));
    }
  struct Result { std::size_t inside = 0, projected = 0, underdetermined = 0; double rms = 0, bandwidth = 0; };
  const auto measure = [&](const PG::Point_set_surface_3<>& surface, int side) {
    Result r;
    for(const Point_3& q : queries[side]) {
      const PG::Point_set_surface_3<>::Evaluation e = surface.evaluate(q);
      r.inside += e.inside ? 1 : 0;
      r.underdetermined += e.support < 3 ? 1 : 0; // fewer than 3 points define no plane
      r.bandwidth += e.bandwidth / double(queries[side].size());
      if(const std::optional<Point_3> p = surface.project(q)) {
        ++r.projected;
        r.rms += square(p->z());
      }
    }
    r.rms = std::sqrt(r.rms / double(r.projected));
    return r;
  };
  PG::Point_set_surface_options o;
  o.distance = PG::Surface_distance::euclidean;
  o.eta = 4;
  const PG::Point_set_surface_3<> automatic(cloud, o);
  const Result dense = measure(automatic, 0), sparse = measure(automatic, 1);
  // The fixed bandwidth that the automatic one chooses on the dense half.
  o.bandwidth = dense.bandwidth;
  const PG::Point_set_surface_3<> fixed(cloud, o);
  const Result fixed_dense = measure(fixed, 0), fixed_sparse = measure(fixed, 1);
  INFO("automatic: h " << dense.bandwidth << " / " << sparse.bandwidth << ", rms " << dense.rms << " / " << sparse.rms
                       << ", projected " << dense.projected << " / " << sparse.projected);
  INFO("fixed: rms " << fixed_dense.rms << " / " << fixed_sparse.rms << ", underdetermined "
                     << fixed_dense.underdetermined << " / " << fixed_sparse.underdetermined);
  // The bandwidth scales with the spacing (sqrt(10) = 3.2 times larger on the sparse half) ...
  CHECK(sparse.bandwidth / dense.bandwidth > 2.5);
  CHECK(sparse.bandwidth / dense.bandwidth < 4);
  // ... so that both halves are fitted as well and have no holes.
  for(const Result& r : {dense, sparse}) {
    CHECK(r.inside == 300);
    CHECK(r.underdetermined == 0);
    CHECK(r.projected >= 297);
    CHECK(r.rms < 0.7 * sigma); // 0.50 and 0.44 sigma measured
  }
  // A bandwidth fixed for the dense half fits it as well, but much of the sparse half has too few
  // points in the support to define a plane, and its projections are worse than the noise itself.
  CHECK(fixed_dense.underdetermined == 0);
  CHECK(fixed_dense.rms < 0.7 * sigma);
  CHECK(fixed_sparse.underdetermined >= 120); // 171 of 300 measured
  CHECK(fixed_sparse.rms > sigma);            // 2.3 sigma measured
  CHECK(fixed_sparse.rms > 3 * sparse.rms);
}

TEST_CASE("surface: the rim detected around a circular hole", "[surface]")
{
  const double hole = 0.4;
  const std::size_t n = 4000;
  std::mt19937_64 g(13);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Point_3> plane; // [-1, 1]^2 without the disc of radius 0.4
  while(plane.size() < n) {
    const double x = u(g), y = u(g);
    if(x * x + y * y >= hole * hole) plane.emplace_back(x, y, 0.0);
  }
  const double spacing = std::sqrt((4 - pi * hole * hole) / double(n)); // 0.03
  const struct { PG::Surface_distance distance; double eta; } cases[] = {{PG::Surface_distance::euclidean, 2},
                                                                         {PG::Surface_distance::geodesic, 3}};
  for(const auto& c : cases) {
    PG::Point_set_surface_options o;
    o.distance = c.distance;
    o.eta = c.eta;
    const PG::Point_set_surface_3<> surface(plane, o);
    // Along rays from the centre in the plane: the first location flagged inside is the detected
    // rim. Beyond 3 spacings past the true rim, locations flagged outside are false holes: in the
    // plane of a noise-free cloud |f| = 0 and the flag rests on the distance to the average alone,
    // which exceeds 2 r(x) at a few gaps of the random sampling; they must stay rare.
    const int rays = 64;
    double worst = 0, mean = 0;
    std::size_t holes = 0, interior = 0, projected_in_hole = 0, unprojected_on_plane = 0;
    for(int k = 0; k < rays; ++k) {
      const double a = 2 * pi * (k + 0.5) / rays, dx = std::cos(a), dy = std::sin(a);
      double first = -1;
      for(int j = 0; j <= 450; ++j) {
        const double t = 0.002 * j;
        const bool inside = surface.evaluate(Point_3(t * dx, t * dy, 0)).inside;
        if(inside && first < 0) first = t;
        if(t > hole + 3 * spacing) {
          ++interior;
          holes += inside ? 0 : 1;
        }
      }
      worst = std::max(worst, std::abs(first - hole));
      mean += first / rays;
      // Projections from just above the plane fail over the hole and succeed over the cloud.
      const double inner = hole - 3 * spacing, outer = hole + 3 * spacing;
      projected_in_hole += surface.project(Point_3(inner * dx, inner * dy, 0.01)) ? 1 : 0;
      unprojected_on_plane += surface.project(Point_3(outer * dx, outer * dy, 0.01)) ? 0 : 1;
    }
    INFO("eta " << c.eta << ": detected rim radius mean " << mean << ", worst error " << worst / spacing
                << " spacings (spacing " << spacing << "), false holes " << holes << " of " << interior);
    CHECK(worst < 2.5 * spacing); // 1.9 (Euclidean) and 1.6 (geodesic) measured
    CHECK(std::abs(mean - hole) < 1.5 * spacing); // 1.1 and 1.0 measured, the rim flagged slightly inside the hole
    CHECK(holes * 200 < interior); // below 0.5%: 35 and 32 of 13120 measured
    CHECK(projected_in_hole == 0);
    CHECK(unprojected_on_plane == 0);
  }
  // The outer rim: the square's side x = 1, crossed along lines at several heights y.
  PG::Point_set_surface_options o;
  o.eta = 3;
  const PG::Point_set_surface_3<> surface(plane, o);
  double worst = 0;
  for(int k = 0; k < 16; ++k) {
    const double y = -0.9 + 1.8 * k / 15.0;
    double last = -1;
    for(int j = 0; j <= 200; ++j) {
      const double x = 0.8 + 0.002 * j; // to 1.2
      if(surface.evaluate(Point_3(x, y, 0)).inside) last = x;
    }
    worst = std::max(worst, std::abs(last - 1));
  }
  INFO("outer rim: worst error " << worst / spacing << " spacings");
  CHECK(worst < 3 * spacing); // 2.2 measured
}

namespace {

// n points of a Fibonacci spiral on the unit sphere (spacing about sqrt(4 pi / n)).
std::vector<Point_3> fibonacci_sphere(std::size_t n)
{
  std::vector<Point_3> p;
  for(std::size_t i = 0; i < n; ++i) {
    const double z = 1 - 2 * (double(i) + 0.5) / double(n), r = std::sqrt(1 - z * z), a = 2.399963229728653 * double(i);
    p.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return p;
}

} // namespace

TEST_CASE("surface: a far outlier is a component of its own and changes nothing near the cloud", "[surface][faults]")
{
  // The outlier's sphere of influence reaches a cap of the sphere: its r-SIG edges to the cap
  // would make the cap's sampling density, and so the support of every evaluation there, as
  // large as the distance to the outlier.
  const std::vector<Point_3> sphere = fibonacci_sphere(2000);
  const double spacing = std::sqrt(4 * pi / 2000);
  std::mt19937_64 g(41);
  std::normal_distribution<double> normal(0, 1);
  std::vector<Point_3> queries;
  for(int i = 0; i < 100; ++i) {
    const double x = normal(g), y = normal(g), z = normal(g), l = std::sqrt(x * x + y * y + z * z), r = 0.95 + 0.001 * i;
    queries.emplace_back(r * x / l, r * y / l, r * z / l);
  }
  for(PG::Surface_distance distance : {PG::Surface_distance::geodesic, PG::Surface_distance::euclidean}) {
    PG::Point_set_surface_options o;
    o.distance = distance;
    const PG::Point_set_surface_3<> alone(sphere, o);
    for(double far : {1e3, 1e12}) {
      INFO("outlier at " << far << " spacings, " << (distance == PG::Surface_distance::geodesic ? "geodesic" : "Euclidean"));
      std::vector<Point_3> cloud = sphere;
      cloud.emplace_back(1 + far * spacing, 0.0, 0.0);
      const PG::Point_set_surface_3<> surface(cloud, o);
      CHECK(surface.is_isolated(2000));
      CHECK(surface.sampling_radius(2000) == 0);
      std::size_t same_density = 0;
      for(std::size_t i = 0; i < 2000; ++i) {
        CHECK_FALSE(surface.is_isolated(i));
        same_density += surface.sampling_radius(i) == alone.sampling_radius(i);
      }
      CHECK(same_density == 2000);
      for(const Point_3& q : queries) {
        const auto a = alone.evaluate(q), b = surface.evaluate(q);
        CHECK(b.support == a.support);
        CHECK(b.value == Approx(a.value).margin(1e-14));
        CHECK(b.normal * a.normal == Approx(1).epsilon(1e-12));
      }
      // At the outlier: its point alone, no plane, no oriented normal; no projection from there.
      const auto at_outlier = surface.evaluate(cloud.back());
      CHECK(at_outlier.support == 1);
      CHECK(at_outlier.fit == PG::Surface_fit::point);
      CHECK(std::isnan(at_outlier.value));
      const auto from_outlier = surface.projection(Point_3(cloud.back().x() + 0.5 * far * spacing, 0, 0));
      CHECK_FALSE(from_outlier.point);
      CHECK(from_outlier.status == PG::Projection_status::no_support);
      // Rays near the sphere hit it where they did, and a ray that misses ends although the box now
      // reaches the outlier.
      const std::optional<Point_3> hit = surface.intersect(PG::Point_set_surface_3<>::Ray_3(Point_3(0, 0, 3), Point_3(0, 0, 0)));
      REQUIRE(hit);
      CHECK(hit->z() == Approx(1).margin(0.01));
      CHECK_FALSE(surface.intersect(PG::Point_set_surface_3<>::Ray_3(Point_3(-3, 0.4, 1.5), Point_3(0, 0.4, 1.5))));
    }
  }
}

TEST_CASE("surface: a collinear cloud fits no plane anywhere", "[surface][faults]")
{
  std::vector<Point_3> line;
  for(int i = 0; i < 60; ++i) line.emplace_back(0.1 * i, 0.05 * i, -0.02 * i);
  // Near the line and away from it; away from it, the Euclidean weights reach the nearest point
  // alone (the geodesic ones, whose reach grows with the distance to the graph, its neighbours along
  // the line), and the last query is outside the domain of the projection.
  const Point_3 queries[] = {Point_3(1, 0.5, 0), Point_3(2.5, 1.25, -0.49), Point_3(0.3, 0.2, 0.5), Point_3(9, 9, 9)};
  for(PG::Surface_distance distance : {PG::Surface_distance::geodesic, PG::Surface_distance::euclidean}) {
    PG::Point_set_surface_options o;
    o.distance = distance;
    const PG::Point_set_surface_3<> surface(line, o);
    for(const Point_3& q : queries) {
      const bool near = &q < queries + 2 || distance == PG::Surface_distance::geodesic;
      const PG::Surface_fit expected = near ? PG::Surface_fit::line : PG::Surface_fit::point;
      const auto e = surface.evaluate(q);
      CHECK(e.support >= (near ? 2 : 1));
      CHECK(e.fit == expected);
      CHECK(std::isnan(e.value));
      CHECK(std::isnan(e.raw_value));
      CHECK(std::isnan(surface(q)));
      const auto p = surface.projection(q);
      CHECK_FALSE(p.point);
      if(&q == queries + 3) {
        CHECK(p.status == PG::Projection_status::outside_domain);
      } else {
        CHECK(p.status == PG::Projection_status::no_support);
        CHECK(p.fit == expected);
      }
      CHECK_FALSE(surface.project(q));
    }
    CHECK_FALSE(surface.intersect(PG::Point_set_surface_3<>::Ray_3(Point_3(1, 0.5, 3), Point_3(1, 0.5, -3))));
  }
  // Written with six digits, the row is off its line by rounding errors: still a line.
  std::vector<Point_3> rounded;
  for(const Point_3& p : line) {
    const auto six = [](double v) { return std::stod(std::to_string(v * 1.2345678)); };
    rounded.emplace_back(six(p.x()), six(p.y()), six(p.z()));
  }
  CHECK(PG::Point_set_surface_3<>(rounded).evaluate(Point_3(1, 0.5, 0)).fit == PG::Surface_fit::line);
  // Given normals orient a value but do not make a plane: no projection.
  typedef std::pair<Point_3, CGAL::Epick::Vector_3> Point_with_normal;
  std::vector<Point_with_normal> with_normals;
  for(const Point_3& p : line) with_normals.push_back({p, CGAL::Epick::Vector_3(0, 0.4, 1)});
  const PG::Point_set_surface_3<> oriented(with_normals, {},
                                           CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                                             .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));
  const auto e = oriented.evaluate(Point_3(1, 0.5, 0));
  CHECK(e.fit == PG::Surface_fit::line);
  CHECK(std::isfinite(e.value));
  CHECK(oriented.projection(Point_3(1, 0.5, 0)).status == PG::Projection_status::no_support);
}

TEST_CASE("surface: neighbourhoods that fit no plane in a coplanar cloud", "[surface][faults]")
{
  // A plus sign in the plane x = 0: long arms of single rows, crossing at the origin.
  std::vector<Point_3> plus;
  for(int i = -40; i <= 40; ++i) {
    plus.emplace_back(0.0, 0.05 * i, 0.0);
    if(i != 0) plus.emplace_back(0.0, 0.0, 0.05 * i);
  }
  PG::Point_set_surface_options o;
  o.detect_boundary = false;
  const PG::Point_set_surface_3<> surface(plus, o);
  const auto centre = surface.evaluate(Point_3(0.01, 0.02, 0.02));
  CHECK(centre.fit == PG::Surface_fit::plane);
  CHECK(std::abs(centre.normal.x()) == Approx(1).epsilon(1e-9));
  CHECK(std::abs(centre.value) == Approx(0.01).epsilon(1e-9));
  const auto arm = surface.evaluate(Point_3(0.01, 1.7, 0.001));
  CHECK(arm.fit == PG::Surface_fit::line);
  CHECK(surface.projection(Point_3(0.01, 1.7, 0.001)).status == PG::Projection_status::no_support);
  // Coincident points count as one: many points at one place fit no plane either. Their graph
  // neighbourhood spans the plane x = 0, so they have an oriented normal, which gives f its value.
  std::vector<Point_3> heap(12, Point_3(0, 0, 0));
  for(const Point_3& p : {Point_3(0, 1, 0), Point_3(0, 0, 1), Point_3(0, 1, 1), Point_3(0, 2, 1)}) heap.push_back(p);
  o.bandwidth = 0.01;
  const PG::Point_set_surface_3<> coincident(heap, o);
  const auto e = coincident.evaluate(Point_3(0.001, 0, 0));
  CHECK(e.support == 12);
  CHECK(e.fit == PG::Surface_fit::point);
  CHECK(std::abs(e.value) == Approx(0.001).epsilon(1e-9));
  CHECK(std::abs(e.normal.x()) == Approx(1).epsilon(1e-9));
  CHECK(coincident.projection(Point_3(0.001, 0, 0)).status == PG::Projection_status::no_support);
}

TEST_CASE("surface: tiny and huge coplanar clouds are fitted as a unit one", "[surface][faults]")
{
  // A jittered grid in the plane x = 0; the same queries, scaled. The squares of the offsets of
  // the cloud at 1e-200 underflow and those at 1e160 overflow, unless the surface scales them.
  std::mt19937_64 g(42);
  std::uniform_real_distribution<double> u(0, 0.3);
  std::vector<Point_3> unit;
  for(int i = 0; i < 20; ++i)
    for(int j = 0; j < 20; ++j) unit.emplace_back(0.0, (i + u(g)) / 20, (j + u(g)) / 20);
  const Point_3 queries[] = {Point_3(0.001, 0.5, 0.5), Point_3(-0.002, 0.25, 0.6), Point_3(0.01, 0.7, 0.3)};
  const PG::Point_set_surface_3<> reference(unit);
  for(double scale : {0x1p-665, 0x1p-300, 0x1p300, 0x1p532}) { // about 1e-200, 5e-91, 2e90, 1e160
    INFO("scale " << scale);
    std::vector<Point_3> scaled;
    for(const Point_3& p : unit) scaled.emplace_back(p.x() * scale, p.y() * scale, p.z() * scale);
    const PG::Point_set_surface_3<> surface(scaled);
    for(const Point_3& q : queries) {
      const Point_3 x(q.x() * scale, q.y() * scale, q.z() * scale);
      const auto a = reference.evaluate(q), b = surface.evaluate(x);
      CHECK(b.fit == PG::Surface_fit::plane);
      CHECK(b.value == Approx(a.value * scale).epsilon(1e-12));
      CHECK(b.sampling_radius == Approx(a.sampling_radius * scale).epsilon(1e-12));
      CHECK(std::abs(b.normal.x()) == Approx(1).epsilon(1e-12));
      const std::optional<Point_3> p = surface.project(x);
      REQUIRE(p);
      CHECK(std::abs(p->x()) <= 1e-9 * scale);
    }
  }
}

TEST_CASE("surface: normals of any nonzero finite length, and the point a bad one names", "[surface][faults]")
{
  typedef CGAL::Epick::Vector_3 Vector_3;
  typedef std::pair<Point_3, Vector_3> Point_with_normal;
  std::mt19937_64 g(43);
  const std::vector<Point_3> sphere = noisy_unit_sphere(1500, 0.002, g);
  const CGAL::First_of_pair_property_map<Point_with_normal> point_map;
  const CGAL::Second_of_pair_property_map<Point_with_normal> normal_map;
  const auto with_length = [&](double length) {
    std::vector<Point_with_normal> cloud;
    for(const Point_3& p : sphere) cloud.push_back({p, (p - CGAL::ORIGIN) * length});
    return cloud;
  };
  const PG::Point_set_surface_3<> unit(with_length(1), {}, CGAL::parameters::point_map(point_map).normal_map(normal_map));
  for(double length : {1e308, 1.5e-320, 0x1p-1074 * 3}) {
    INFO("normals of length " << length);
    const PG::Point_set_surface_3<> scaled(with_length(length), {}, CGAL::parameters::point_map(point_map).normal_map(normal_map));
    for(const Point_3& q : {Point_3(0, 0, 1.05), Point_3(0.5, -0.5, 0.4), Point_3(0, 0.99, 0)})
      CHECK(scaled(q) == Approx(unit(q)).epsilon(1e-12));
  }
  // Huge normals with components of different sizes, also subnormal ones.
  std::vector<Point_with_normal> mixed = with_length(1);
  mixed[5].second = Vector_3(1e308, -1e308, 1e-300);
  mixed[6].second = Vector_3(4e-324, 0, 0);
  CHECK_NOTHROW(PG::Point_set_surface_3<>(mixed, {}, CGAL::parameters::point_map(point_map).normal_map(normal_map)));
  for(const Vector_3& bad : {Vector_3(0, 0, 0), Vector_3(std::nan(""), 0, 1), Vector_3(0, HUGE_VAL, 0)}) {
    std::vector<Point_with_normal> cloud = with_length(1);
    cloud[17].second = bad;
    try {
      PG::Point_set_surface_3<> surface(cloud, {}, CGAL::parameters::point_map(point_map).normal_map(normal_map));
      FAIL("a bad normal was taken");
    } catch(const PG::Invalid_input& e) {
      CHECK(e.index() == 17);
      CHECK(std::string(e.what()) == "the normal of the 18th point is zero or not finite");
    }
  }
}

TEST_CASE("surface: projections from off the surface converge or say why", "[surface][projection]")
{
  // Noisy unit sphere, noise 0.2 spacings; queries up to 4 spacings off, both weightings: every
  // projection either converges close to the sphere or fails with a status (manual, section
  // "Projection").
  typedef CGAL::Epick::Vector_3 Vector_3;
  std::mt19937_64 g(41);
  const std::size_t n = 6000;
  const double spacing = std::sqrt(4 * 3.141592653589793 / double(n)), sigma = 0.2 * spacing;
  const std::vector<Point_3> cloud = noisy_unit_sphere(n, sigma, g);
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> u(-1, 1);
  for(PG::Surface_distance distance : {PG::Surface_distance::geodesic, PG::Surface_distance::euclidean}) {
    PG::Point_set_surface_options o;
    o.distance = distance;
    const PG::Point_set_surface_3<> surface(cloud, o);
    std::size_t converged = 0, wrong = 0;
    for(int i = 0; i < 400; ++i) {
      const double x = normal(g), y = normal(g), z = normal(g), l = std::sqrt(x * x + y * y + z * z);
      const double r = 1 + 4 * spacing * u(g);
      const auto p = surface.projection(Point_3(r * x / l, r * y / l, r * z / l));
      REQUIRE(bool(p.point) == (p.status == PG::Projection_status::converged));
      CHECK(p.evaluations <= 50);
      if(!p.point) continue;
      ++converged;
      wrong += std::abs(std::sqrt(CGAL::squared_distance(*p.point, Point_3(0, 0, 0))) - 1) > 4 * sigma;
      // the convergence test: |f| small there
      CHECK(std::abs(surface.evaluate(*p.point).raw_value) <= 0.1 * surface.evaluate(*p.point).sampling_radius);
    }
    CHECK(converged >= 396);
    CHECK(wrong <= 1);
    // A query exactly on a cloud point converges next to it.
    for(std::size_t i = 0; i < 50; ++i) {
      const auto p = surface.projection(cloud[i]);
      REQUIRE(p.point);
      CHECK(std::sqrt(CGAL::squared_distance(*p.point, cloud[i])) < 4 * sigma);
    }
    // The centre of the sphere, and points far outside, are outside the domain: they fail at once
    // instead of wandering to some part of the sphere.
    for(const Point_3& far : {Point_3(0, 0, 0), Point_3(0.2, -0.1, 0.3), Point_3(3, 0, 0), Point_3(0, 1.8, 0)}) {
      const auto p = surface.projection(far);
      CHECK_FALSE(p.point);
      CHECK(p.status == PG::Projection_status::outside_domain);
      CHECK(p.evaluations == 0);
    }
    // Just inside the domain, and just outside it, measured by the nearest point's spacing.
    const Point_3 c = surface.point(7);
    const Vector_3 out = (c - CGAL::ORIGIN) / std::sqrt((c - CGAL::ORIGIN).squared_length());
    std::size_t nearest = 0;
    for(std::size_t i = 0; i < n; ++i)
      if(CGAL::squared_distance(cloud[i], c + 5.5 * surface.spacing(7) * out) <
         CGAL::squared_distance(cloud[nearest], c + 5.5 * surface.spacing(7) * out))
        nearest = i;
    const double reach = std::sqrt(CGAL::squared_distance(cloud[nearest], c + 5.5 * surface.spacing(7) * out));
    CHECK((surface.projection(c + 5.5 * surface.spacing(7) * out).status == PG::Projection_status::outside_domain) ==
          (reach > 5 * surface.spacing(nearest)));
    CHECK(surface.projection(c + 2 * surface.spacing(7) * out).status == PG::Projection_status::converged);
  }
}

TEST_CASE("surface: projections from up to 4 spacings off a noisy torus", "[surface][projection]")
{
  // At the defaults: noise 0.2 spacings, queries moved up to 4 spacings along the tube's normal.
  const double R = 1, r = 0.4, spacing = std::sqrt(4 * pi * pi * R * r / 8000.0), sigma = 0.2 * spacing;
  std::mt19937_64 g(43);
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Point_3> cloud;
  for(int i = 0; i < 8000; ++i) cloud.push_back(torus_point(R, r, sigma * normal(g), g));
  for(PG::Surface_distance distance : {PG::Surface_distance::geodesic, PG::Surface_distance::euclidean}) {
    PG::Point_set_surface_options o;
    o.distance = distance;
    const PG::Point_set_surface_3<> surface(cloud, o);
    std::size_t converged = 0, wrong = 0, statuses[5] = {0, 0, 0, 0, 0};
    for(int i = 0; i < 400; ++i) {
      const auto p = surface.projection(torus_point(R, r, 4 * spacing * u(g), g));
      ++statuses[std::size_t(p.status)];
      REQUIRE(bool(p.point) == (p.status == PG::Projection_status::converged));
      if(!p.point) continue;
      ++converged;
      wrong += std::abs(torus_distance(*p.point, R, r)) > 4 * sigma;
    }
    INFO("statuses " << statuses[0] << " " << statuses[1] << " " << statuses[2] << " " << statuses[3] << " "
                     << statuses[4]);
    CHECK(converged >= 396);
    CHECK(wrong <= 1);
    CHECK(statuses[std::size_t(PG::Projection_status::outside_domain)] == 0);
    // the centre of the tube is farther than 5 spacings from the cloud: outside the domain
    CHECK(surface.projection(Point_3(R, 0, 0)).status == PG::Projection_status::outside_domain);
  }
}

TEST_CASE("surface: projections near a hole, between two sheets and inside a thin slab", "[surface][projection]")
{
  std::mt19937_64 g(42);
  std::uniform_real_distribution<double> u(-1, 1);
  // A plane with a hole of radius 0.4: queries above the sampled part converge onto it, queries
  // over the middle of the hole end outside the boundary (or outside the domain), never on a
  // point in the hole.
  const std::vector<Point_3> holed = pg_gen::holed_square(6000, 0.4, 0.002, g);
  const PG::Point_set_surface_3<> plane(holed);
  std::size_t on_plane = 0, in_hole = 0;
  for(int i = 0; i < 200; ++i) {
    const double x = 0.9 * u(g), y = 0.9 * u(g), z = 0.05 * u(g);
    const double radius = std::sqrt(x * x + y * y);
    const auto p = plane.projection(Point_3(x, y, z));
    if(radius > 0.5) {
      REQUIRE(p.point);
      on_plane += std::abs(p.point->z()) < 0.004;
    } else if(radius < 0.25) {
      CHECK_FALSE(p.point);
      CHECK((p.status == PG::Projection_status::outside_boundary || p.status == PG::Projection_status::outside_domain));
    }
    if(p.point) in_hole += std::hypot(p.point->x(), p.point->y()) < 0.3;
  }
  CHECK(on_plane >= 1);
  CHECK(in_hole == 0);
  // Two parallel sheets 0.05 apart and a query on the medial plane: it converges to one of the
  // sheets (the side of its nearest cloud point), not to the midplane.
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<Point_3> sheets;
  for(int i = 0; i < 8000; ++i) sheets.emplace_back(unit(g), unit(g), i % 2 ? 0.0 : 0.05);
  PG::Point_set_surface_options o;
  o.detect_boundary = false;
  const PG::Point_set_surface_3<> two(sheets, o);
  for(int i = 0; i < 100; ++i) {
    const Point_3 q(0.2 + 0.6 * unit(g), 0.2 + 0.6 * unit(g), 0.025 + 0.004 * u(g));
    const auto p = two.projection(q);
    REQUIRE(p.point);
    CHECK(std::min(std::abs(p.point->z()), std::abs(p.point->z() - 0.05)) < 1e-3);
  }
}

TEST_CASE("surface: queries from several threads at once give the sequential results", "[surface][threads]")
{
  // Each thread keeps its own search buffers (manual, section "What the Graph Does"): the same
  // queries evaluated and projected concurrently, in different orders, give the same values to
  // the bit.
  std::mt19937_64 g(44);
  const std::vector<Point_3> cloud = noisy_unit_sphere(4000, 0.004, g);
  std::normal_distribution<double> normal(0, 1);
  std::vector<Point_3> queries;
  for(int i = 0; i < 600; ++i) {
    const double x = normal(g), y = normal(g), z = normal(g), l = std::sqrt(x * x + y * y + z * z);
    const double r = 1 + 0.1 * normal(g);
    queries.emplace_back(r * x / l, r * y / l, r * z / l);
  }
  const PG::Point_set_surface_3<> surface(cloud);
  std::vector<double> expected;
  std::vector<std::optional<Point_3>> projected;
  for(const Point_3& q : queries) {
    expected.push_back(surface.evaluate(q).raw_value);
    projected.push_back(surface.project(q));
  }
  const std::size_t threads = 4;
  std::vector<std::size_t> mismatches(threads, 0);
  std::vector<std::thread> pool;
  for(std::size_t t = 0; t < threads; ++t)
    pool.emplace_back([&, t] {
      for(std::size_t k = 0; k < queries.size(); ++k) {
        const std::size_t i = (k * (2 * t + 1) + t) % queries.size(); // a different order per thread
        const double f = surface.evaluate(queries[i]).raw_value;
        const std::optional<Point_3> p = surface.project(queries[i]);
        const bool same_f = f == expected[i] || (std::isnan(f) && std::isnan(expected[i]));
        const bool same_p = bool(p) == bool(projected[i]) && (!p || *p == *projected[i]);
        mismatches[t] += !(same_f && same_p);
      }
    });
  for(std::thread& t : pool) t.join();
  for(std::size_t t = 0; t < threads; ++t) CHECK(mismatches[t] == 0);
}

TEST_CASE("surface: a given r-SIG with duplicate groups gives the surface built inside", "[surface][projection]")
{
  // The surface keeps its cloud in its own order and renames a given graph into it; with
  // coincident points among the input, both ways must give the same surface to the bit.
  std::mt19937_64 g(45);
  std::vector<Point_3> cloud = noisy_unit_sphere(2500, 0.004, g);
  std::uniform_int_distribution<std::size_t> pick(0, cloud.size() - 1);
  for(int i = 0; i < 60; ++i) cloud.push_back(cloud[pick(g)]);
  std::shuffle(cloud.begin(), cloud.end(), g);
  const PG::Influence_graph graph = PG::make_r_sphere_of_influence_graph(cloud, 3);
  REQUIRE_FALSE(graph.duplicate_groups.empty());
  const PG::Point_set_surface_3<> built(cloud), given(cloud, graph);
  for(std::size_t i = 0; i < cloud.size(); ++i) {
    CHECK(built.point(i) == cloud[i]);
    CHECK(given.point(i) == cloud[i]);
    CHECK(built.spacing(i) == given.spacing(i));
    CHECK(built.sampling_radius(i) == given.sampling_radius(i));
  }
  std::normal_distribution<double> normal(0, 1);
  for(int i = 0; i < 300; ++i) {
    const double x = normal(g), y = normal(g), z = normal(g), l = std::sqrt(x * x + y * y + z * z);
    const Point_3 q((1 + 0.05 * normal(g)) * x / l, (1 + 0.05 * normal(g)) * y / l, (1 + 0.05 * normal(g)) * z / l);
    const auto a = built.evaluate(q), b = given.evaluate(q);
    CHECK(a.raw_value == b.raw_value);
    CHECK(a.support == b.support);
    const auto pa = built.projection(q), pb = given.projection(q);
    CHECK(pa.status == pb.status);
    CHECK(pa.point == pb.point);
  }
}

TEST_CASE("surface: the evaluation budget of a projection, and given normals of coincident points", "[surface][projection]")
{
  typedef CGAL::Epick::Vector_3 Vector_3;
  std::mt19937_64 g(46);
  std::normal_distribution<double> normal(0, 1);
  // No projection makes more than max_iterations evaluations, bisections included.
  const std::vector<Point_3> cloud = noisy_unit_sphere(3000, 0.004, g);
  const PG::Point_set_surface_3<> surface(cloud);
  for(std::size_t budget : {std::size_t(2), std::size_t(4), std::size_t(10)}) {
    std::size_t over = 0;
    for(int i = 0; i < 3000; ++i) {
      const double x = normal(g), y = normal(g), z = normal(g), l = std::sqrt(x * x + y * y + z * z);
      const double r = 1 + 0.1 * normal(g);
      const auto p = surface.projection(Point_3(r * x / l, r * y / l, r * z / l), budget);
      over += p.evaluations > budget;
      CHECK(bool(p.point) == (p.status == PG::Projection_status::converged));
    }
    CHECK(over == 0);
  }
  // A point given twice with opposite normals: the first one in the input orients the site,
  // wherever the surface's own order puts the copies.
  std::vector<std::pair<Point_3, Vector_3>> sphere;
  for(int i = 0; i < 500; ++i) {
    const double x = normal(g), y = normal(g), z = normal(g), l = std::sqrt(x * x + y * y + z * z);
    const Point_3 p(x / l, y / l, z / l);
    sphere.push_back({p, p - CGAL::ORIGIN});
  }
  for(std::size_t d = 0; d < 500; d += 25) {
    auto twice = sphere;
    twice.push_back({sphere[d].first, -sphere[d].second});
    const PG::Point_set_surface_3<> oriented(
      twice, {},
      CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Point_3, Vector_3>>())
        .normal_map(CGAL::Second_of_pair_property_map<std::pair<Point_3, Vector_3>>()));
    CHECK(oriented.evaluate(sphere[d].first + 0.001 * sphere[d].second).normal * sphere[d].second > 0);
  }
}
