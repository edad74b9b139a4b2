// Speed and accuracy of the smallest eigenpair of symmetric 3x3 matrices (the normal of the
// point-cloud surface): the closed form of <CGAL/Proximity_graphs/smallest_eigenvector.h> against
// Eigen's SelfAdjointEigenSolver, iterative (compute) and closed form (computeDirect). One line per
// solver and family of matrices, `key=value` fields:
//
//   family=generic solver=closed_form matrices=1000000 ns_per_matrix=... max_residual=... max_angle=...
//
// max_residual is max |Bv - lv| / |B|; max_angle the largest sine of the angle between the
// computed and the true smallest eigenvector, over the matrices whose smallest eigenvalue is
// separated from the next by at least 1e-3 of the largest (elsewhere the eigenvector is not
// determined to that accuracy by any method). Then one ratio line per family:
// `ratio=eigen_iterative_vs_closed_form family=... time_ratio=...`.
//
// Usage: benchmark_eigen_solver [--quick]

#include "clocks.h"

#include <CGAL/Proximity_graphs/smallest_eigenvector.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace PG = CGAL::Proximity_graphs;

namespace {

struct Case
{
  Eigen::Matrix3d matrix;
  Eigen::Vector3d smallest_vector;
  bool separated;
};

// Random rotations of diagonal matrices whose spectrum depends on the family.
std::vector<Case> make_cases(const std::string& family, std::size_t n)
{
  std::mt19937_64 g(20261214);
  std::normal_distribution<double> normal(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Case> cases;
  cases.reserve(n);
  for(std::size_t i = 0; i < n; ++i) {
    const Eigen::Matrix3d r = Eigen::Quaterniond(normal(g), normal(g), normal(g), normal(g)).normalized().toRotationMatrix();
    Eigen::Vector3d l;
    if(family == "generic") l = {u(g), u(g), u(g)};
    else if(family == "flat") l = {1e-4 * u(g), 0.5 + u(g), 0.5 + u(g)};       // a noisy plane: the normal is clear
    else if(family == "near_double_small") l = {1, 1 + 1e-9 * u(g), 2};        // an ill-defined normal
    else l = {0.2 * u(g), 1, 1 + 1e-12 * u(g)};                                // near_double_large: a line of points
    Eigen::Index k;
    const double lmin = l.minCoeff(&k);
    double gap = 1e300;
    for(Eigen::Index j = 0; j < 3; ++j)
      if(j != k) gap = std::min(gap, l[j] - lmin);
    cases.push_back({r * l.asDiagonal() * r.transpose(), r.col(k), gap >= 1e-3 * l.cwiseAbs().maxCoeff()});
  }
  return cases;
}

struct Result
{
  double seconds = 0, max_residual = 0, max_angle = 0;
};

template <class Solve>
Result run(const std::vector<Case>& cases, const Solve& solve)
{
  std::vector<Eigen::Vector4d> out(cases.size());
  const double t = now();
  for(std::size_t i = 0; i < cases.size(); ++i) out[i] = solve(cases[i].matrix);
  Result r;
  r.seconds = now() - t;
  for(std::size_t i = 0; i < cases.size(); ++i) {
    const Eigen::Vector3d v = out[i].head<3>();
    const Eigen::Matrix3d& b = cases[i].matrix;
    r.max_residual = std::max(r.max_residual, (b * v - out[i][3] * v).norm() / b.norm());
    if(cases[i].separated) r.max_angle = std::max(r.max_angle, v.normalized().cross(cases[i].smallest_vector).norm());
  }
  return r;
}

} // namespace

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && !std::strcmp(argv[1], "--quick");
  const std::size_t n = quick ? 20000 : 1000000;
  for(const std::string family : {"generic", "flat", "near_double_small", "near_double_large"}) {
    const std::vector<Case> cases = make_cases(family, n);
    const Result closed = run(cases, [](const Eigen::Matrix3d& b) {
      const PG::Smallest_eigenpair_3 e =
        PG::smallest_eigenpair({{b(0, 0), b(0, 1), b(0, 2), b(1, 1), b(1, 2), b(2, 2)}});
      return Eigen::Vector4d(e.vector[0], e.vector[1], e.vector[2], e.value);
    });
    const Result iterative = run(cases, [](const Eigen::Matrix3d& b) {
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> s(b);
      const Eigen::Vector3d v = s.eigenvectors().col(0);
      return Eigen::Vector4d(v[0], v[1], v[2], s.eigenvalues()[0]);
    });
    const Result direct = run(cases, [](const Eigen::Matrix3d& b) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> s;
      s.computeDirect(b);
      const Eigen::Vector3d v = s.eigenvectors().col(0);
      return Eigen::Vector4d(v[0], v[1], v[2], s.eigenvalues()[0]);
    });
    const std::pair<const char*, Result> rows[] = {{"closed_form", closed}, {"eigen_iterative", iterative},
                                                   {"eigen_direct", direct}};
    for(const auto& row : rows)
      std::printf("family=%s solver=%s matrices=%zu ns_per_matrix=%.1f max_residual=%.3g max_angle=%.3g\n",
                  family.c_str(), row.first, n, 1e9 * row.second.seconds / double(n), row.second.max_residual,
                  row.second.max_angle);
    std::printf("ratio=eigen_iterative_vs_closed_form family=%s time_ratio=%.2f\n", family.c_str(),
                iterative.seconds / closed.seconds);
    std::printf("ratio=eigen_direct_vs_closed_form family=%s time_ratio=%.2f\n", family.c_str(),
                direct.seconds / closed.seconds);
  }
}
