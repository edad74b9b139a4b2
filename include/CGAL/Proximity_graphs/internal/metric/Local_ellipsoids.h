// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_LOCAL_ELLIPSOIDS_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_LOCAL_ELLIPSOIDS_H

#include <CGAL/Proximity_graphs/internal/platform/Memory_hints.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The ellipsoids of influence of the sites (manual, section "Ellipsoids of Influence"), by the
// sites' positions in a search structure. The ellipsoid of site p, of radius of influence r_p, is
// (x - p)^T S (x - p) <= s^2 r_p^2 with
//   S = I + sum_i (1 / t_i^2 - 1) e_i e_i^T,   s = (t_1 ... t_d)^(-1/d),
// e_i the eigenvectors of the covariance of p and its nearest sites, eigenvalues l_1 <= ... <= l_d,
// and t_i = sqrt(max(l_i / l_d, ratio^2)) in [ratio, 1]: semi-axis i is t_i s r_p, the longest
// s r_p, and the volume that of the ball of radius r_p. Equal eigenvalues give t_i = 1, so S = I
// and s = 1 exactly: the sphere of influence.
//
// The double entries of S are the definition. Each coefficient 1/t_i^2 - 1 is at least 0, so with
// exact arithmetic on the computed e_i the matrix would have no eigenvalue below 1; rounding the d
// products and sums of an entry moves it by at most (d + 2) u times the sum of their magnitudes,
// so the smallest eigenvalue of the stored S is at least mu = 1 - |E|_F for the bound |E|_F on
// the Frobenius norm of those errors. Hence the radius of E_p in any direction is at most
// s r_p / sqrt(mu), the `reach` that bounds the candidate search.
class Local_ellipsoids
{
public:
  Local_ellipsoids(int d, std::size_t sites, double ratio) : d_(d), ratio_(ratio)
  {
    const std::size_t dd = std::size_t(d) * std::size_t(d);
    shape_.resize(sites * dd);
    axes_.resize(sites * dd);
    stretch_.resize(sites * std::size_t(d));
    scale_.resize(sites);
    reach_.resize(sites);
    norm_.resize(sites);
  }

  int dimension() const { return d_; }
  const double* shape(std::size_t p) const { return shape_.data() + p * square(); }
  const double* axes(std::size_t p) const { return axes_.data() + p * square(); }
  const double* stretch(std::size_t p) const { return stretch_.data() + p * std::size_t(d_); } // t_i, ascending
  double scale(std::size_t p) const { return scale_[p]; }
  // s / sqrt(mu), rounded up: the largest radius of E_p in units of r_p
  double reach(std::size_t p) const { return reach_[p]; }
  // the largest absolute row sum of S, at least its spectral norm
  double norm(std::size_t p) const { return norm_[p]; }

  // Sets the ellipsoid of site p from the mapped coordinates `x` of p and `neighbor(j)` of its
  // `count` nearest sites.
  template <class Neighbor>
  void set(std::size_t p, const double* x, std::size_t count, const Neighbor& neighbor)
  {
    if(d_ == 2) set_fixed<2>(p, x, count, neighbor);
    else if(d_ == 3) set_fixed<3>(p, x, count, neighbor);
    else set_fixed<Eigen::Dynamic>(p, x, count, neighbor);
  }

private:
  std::size_t square() const { return std::size_t(d_) * std::size_t(d_); }

  template <class Matrix>
  static bool orthonormal(const Matrix& v)
  {
    const double tolerance = 64 * std::numeric_limits<double>::epsilon();
    const Matrix g = v.transpose() * v;
    for(Eigen::Index j = 0; j < g.rows(); ++j)
      for(Eigen::Index k = 0; k < g.cols(); ++k)
        if(!(std::abs(g(j, k) - (j == k ? 1.0 : 0.0)) <= tolerance)) return false;
    return true;
  }

  template <int D, class Neighbor>
  void set_fixed(std::size_t p, const double* x, std::size_t count, const Neighbor& neighbor)
  {
    typedef Eigen::Matrix<double, D, D> Matrix;
    typedef Eigen::Matrix<double, D, 1> Vector;
    const int d = d_;
    // The offsets from p, scaled by a power of two that brings the largest to [1/2, 1), so that
    // their squares neither underflow nor overflow.
    double largest = 0;
    for(std::size_t j = 0; j < count; ++j)
      for(int k = 0; k < d; ++k) largest = (std::max)(largest, std::abs(neighbor(j)[k] - x[k]));
    int e = 0;
    std::frexp(largest, &e);
    const bool in_range = e > -1000 && e < 1000;
    const double factor = in_range ? std::ldexp(1.0, -e) : 1.0;
    const auto offset = [&](std::size_t j) {
      Vector y(d);
      for(int k = 0; k < d; ++k) y[k] = in_range ? (neighbor(j)[k] - x[k]) * factor : std::ldexp(neighbor(j)[k] - x[k], -e);
      return y;
    };
    Vector centroid = Vector::Zero(d);
    for(std::size_t j = 0; j < count; ++j) centroid += offset(j);
    const double m = double(count + 1); // p itself is the offset 0
    centroid /= m;
    Matrix c = centroid * centroid.transpose(); // the term of p
    for(std::size_t j = 0; j < count; ++j) {
      const Vector y = offset(j) - centroid;
      c += y * y.transpose();
    }
    c /= m;
    // A covariance that is a multiple of the identity is isotropic: every t_i is 1 (the sphere).
    // Otherwise the eigenvectors in closed form in 2D and 3D (they need not be accurate to the
    // last bits: the ellipsoid is defined by the S computed from them). The closed form loses the
    // orthogonality of the eigenvectors of a nearly repeated eigenvalue (a collinear
    // neighbourhood in 3D); then the iterative solver decides, so that the reported axes are
    // orthonormal and S is the quadric of the reported semi-axes.
    Vector l = Vector::Ones(d);
    Matrix v = Matrix::Identity(d, d);
    bool isotropic = true;
    for(int j = 0; j < d && isotropic; ++j)
      for(int k = 0; k < d && isotropic; ++k) isotropic = j == k ? c(j, j) == c(0, 0) : c(j, k) == 0;
    if(!isotropic) {
      Eigen::SelfAdjointEigenSolver<Matrix> solver;
      bool solved = false;
      if constexpr(D == 2 || D == 3) {
        solver.computeDirect(c);
        solved = solver.info() == Eigen::Success && orthonormal(solver.eigenvectors());
      }
      if(!solved) solver.compute(c);
      const Vector values = solver.eigenvalues(); // ascending
      if(solver.info() == Eigen::Success && values[d - 1] > 0 && std::isfinite(values[d - 1]) && values.allFinite()) {
        l = values;
        v = solver.eigenvectors(); // columns
      }
    }
    double* t = stretch_.data() + p * std::size_t(d);
    double* a = axes_.data() + p * square();
    double log_sum = 0;
    for(int i = 0; i < d; ++i) {
      t[i] = i == d - 1 ? 1.0 : std::sqrt((std::max)(l[i] / l[d - 1], ratio_ * ratio_));
      t[i] = (std::min)(t[i], 1.0);
      log_sum += std::log(t[i]);
      for(int k = 0; k < d; ++k) a[std::size_t(i) * std::size_t(d) + std::size_t(k)] = v(k, i);
    }
    scale_[p] = std::exp(-log_sum / double(d));
    double* s = shape_.data() + p * square();
    const double u = std::numeric_limits<double>::epsilon() / 2;
    double error2 = 0, norm = 0;
    for(int j = 0; j < d; ++j) {
      for(int k = j; k < d; ++k) {
        double entry = j == k ? 1.0 : 0.0, magnitude = entry;
        for(int i = 0; i < d - 1; ++i) {
          const double coefficient = 1 / (t[i] * t[i]) - 1;
          const double term = coefficient * v(j, i) * v(k, i);
          entry += term;
          magnitude += std::abs(term);
        }
        s[std::size_t(j) * std::size_t(d) + std::size_t(k)] = entry;
        s[std::size_t(k) * std::size_t(d) + std::size_t(j)] = entry;
        const double error = (double(d) + 2) * u * 1.01 * magnitude + std::numeric_limits<double>::denorm_min();
        error2 += (j == k ? 1.0 : 2.0) * error * error;
      }
    }
    for(int j = 0; j < d; ++j) {
      double row = 0;
      for(int k = 0; k < d; ++k) row += std::abs(s[std::size_t(j) * std::size_t(d) + std::size_t(k)]);
      norm = (std::max)(norm, row);
    }
    norm_[p] = norm * (1 + 4 * double(d) * u);
    const double mu = (1 - std::sqrt(error2) * (1 + 4 * u)) * (1 - 4 * u);
    reach_[p] = scale_[p] / std::sqrt(mu) * (1 + 8 * u);
  }

  int d_;
  double ratio_;
  Huge_page_vector<double> shape_, axes_, stretch_, scale_, reach_, norm_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_LOCAL_ELLIPSOIDS_H
