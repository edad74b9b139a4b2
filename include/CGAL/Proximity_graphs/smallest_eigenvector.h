// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_SMALLEST_EIGENVECTOR_H
#define CGAL_PROXIMITY_GRAPHS_SMALLEST_EIGENVECTOR_H

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef
A symmetric 3x3 matrix by its upper triangle: `{b00, b01, b02, b11, b12, b22}`.
*/
typedef std::array<double, 6> Symmetric_matrix_3;

/*!
\ingroup PkgProximityGraphsRef
The smallest eigenvalue of a symmetric 3x3 matrix and a unit eigenvector of it.
*/
struct Smallest_eigenpair_3
{
  /// the smallest eigenvalue
  double value = 0;
  /// a unit eigenvector of `value`
  std::array<double, 3> vector{{0, 0, 1}};
};

namespace internal {

inline std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}
inline double dot(const std::array<double, 3>& a, const std::array<double, 3>& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The longest of the cross products of the rows of m - l I, which spans its null space when l is a
// simple eigenvalue; its squared length is returned in `length2`.
inline std::array<double, 3> null_vector(const Symmetric_matrix_3& m, double l, double& length2)
{
  const std::array<double, 3> r0{{m[0] - l, m[1], m[2]}}, r1{{m[1], m[3] - l, m[4]}}, r2{{m[2], m[4], m[5] - l}};
  const std::array<std::array<double, 3>, 3> c{{cross(r0, r1), cross(r0, r2), cross(r1, r2)}};
  std::size_t best = 0;
  double n[3];
  for(std::size_t k = 0; k < 3; ++k) {
    n[k] = dot(c[k], c[k]);
    if(n[k] > n[best]) best = k;
  }
  length2 = n[best];
  return c[best];
}

inline std::array<double, 3> times(const Symmetric_matrix_3& m, const std::array<double, 3>& x)
{
  return {{m[0] * x[0] + m[1] * x[1] + m[2] * x[2], m[1] * x[0] + m[3] * x[1] + m[4] * x[2],
           m[2] * x[0] + m[4] * x[1] + m[5] * x[2]}};
}

// A unit eigenvector of the simple eigenvalue near l, and that eigenvalue: the trigonometric
// roots are only accurate to about the square root of the rounding unit when two eigenvalues
// (nearly) coincide, so the null vector of m - l I is refined once with the eigenvalue of its
// Rayleigh quotient, which is accurate to the square of the vector's error.
inline std::array<double, 3> eigenvector_near(const Symmetric_matrix_3& m, double& l)
{
  std::array<double, 3> v{{0, 0, 1}};
  for(int step = 0; step < 2; ++step) {
    double length2 = 0;
    const std::array<double, 3> c = null_vector(m, l, length2);
    if(!(length2 > 0)) break;
    const double length = std::sqrt(length2);
    v = {{c[0] / length, c[1] / length, c[2] / length}};
    if(step == 0) l = dot(v, times(m, v));
  }
  return v;
}

} // namespace internal

/*!
\ingroup PkgProximityGraphsRef

the smallest eigenvalue of the symmetric matrix `b` and a unit eigenvector, in closed form: the
eigenvalues are the roots of the characteristic cubic, computed by the trigonometric method on the
matrix shifted by its mean eigenvalue and scaled (so that no intermediate overflows); the
eigenvector is the longest cross product of two rows of \f$ B - \lambda_{min} I \f$. That cross product loses
accuracy when the two smallest eigenvalues nearly coincide, so then the eigenvector of the largest
eigenvalue, which is well separated, is taken instead and the smallest eigenvector is found in the
plane orthogonal to it by an exact-formula 2x2 eigenproblem. When all three eigenvalues coincide,
every vector is an eigenvector and `(0, 0, 1)` is returned.

The residual \f$ \|Bv - \lambda v\| \f$ is a small multiple of the rounding unit times \f$ \|B\| \f$
in every case; `benchmark/benchmark_eigen_solver` compares accuracy and speed with Eigen's solvers.
*/
inline Smallest_eigenpair_3 smallest_eigenpair(const Symmetric_matrix_3& b)
{
  Smallest_eigenpair_3 result;
  double scale = 0;
  for(double x : b) scale = (std::max)(scale, std::abs(x));
  if(!(scale > 0) || !std::isfinite(scale)) {
    result.value = scale == 0 ? 0 : std::nan("");
    return result;
  }
  Symmetric_matrix_3 m;
  for(std::size_t k = 0; k < 6; ++k) m[k] = b[k] / scale;
  // Eigenvalues of m = q I + p C with C of trace 0 and unit Frobenius norm / sqrt(6).
  const double q = (m[0] + m[3] + m[5]) / 3;
  const double off = m[1] * m[1] + m[2] * m[2] + m[4] * m[4];
  const double d0 = m[0] - q, d1 = m[3] - q, d2 = m[5] - q;
  const double p = std::sqrt((d0 * d0 + d1 * d1 + d2 * d2 + 2 * off) / 6);
  constexpr double eps = 2.220446049250313e-16;
  if(p <= 4 * eps * (std::abs(q) + eps)) { // a multiple of the identity
    result.value = q * scale;
    return result;
  }
  const double c0 = d0 / p, c1 = d1 / p, c2 = d2 / p, c01 = m[1] / p, c02 = m[2] / p, c12 = m[4] / p;
  const double det = c0 * (c1 * c2 - c12 * c12) - c01 * (c01 * c2 - c12 * c02) + c02 * (c01 * c12 - c1 * c02);
  const double phi = std::acos((std::max)(-1.0, (std::min)(1.0, det / 2))) / 3;
  constexpr double third_turn = 2.0943951023931954923; // 2 pi / 3
  const double largest = q + 2 * p * std::cos(phi);
  const double smallest = q + 2 * p * std::cos(phi + third_turn);
  const double middle = 3 * q - largest - smallest;
  result.value = smallest * scale;

  // The cross products of B - l I degrade when the two smallest eigenvalues nearly coincide.
  const double spread = largest - smallest;
  if(middle - smallest > 1e-3 * spread) {
    double l = smallest;
    result.vector = internal::eigenvector_near(m, l);
    result.value = internal::dot(result.vector, internal::times(m, result.vector)) * scale;
    return result;
  }
  // Nearly equal smallest pair: the eigenvector of the largest eigenvalue, then a 2x2 problem in
  // the plane orthogonal to it.
  double l = largest;
  const std::array<double, 3> w = internal::eigenvector_near(m, l);
  // An orthonormal basis (u, t) of the plane orthogonal to w.
  const std::array<double, 3> axis =
    std::abs(w[0]) < 0.6 ? std::array<double, 3>{{1, 0, 0}} : std::array<double, 3>{{0, 1, 0}};
  std::array<double, 3> u = internal::cross(w, axis);
  const double lu = std::sqrt(internal::dot(u, u));
  for(double& x : u) x /= lu;
  const std::array<double, 3> t = internal::cross(w, u);
  const double a = internal::dot(u, internal::times(m, u)), bb = internal::dot(u, internal::times(m, t)),
               c = internal::dot(t, internal::times(m, t));
  // The 2x2 matrix [[a, bb], [bb, c]]: its Jacobi rotation angle gives (cos, sin) for the larger
  // eigenvalue and (-sin, cos) for the smaller one.
  const double theta = 0.5 * std::atan2(2 * bb, a - c);
  const double cs = std::cos(theta), sn = std::sin(theta);
  for(std::size_t k = 0; k < 3; ++k) result.vector[k] = -sn * u[k] + cs * t[k];
  result.value = internal::dot(result.vector, internal::times(m, result.vector)) * scale;
  return result;
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_SMALLEST_EIGENVECTOR_H
