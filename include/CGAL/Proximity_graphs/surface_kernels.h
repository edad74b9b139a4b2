// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_SURFACE_KERNELS_H
#define CGAL_PROXIMITY_GRAPHS_SURFACE_KERNELS_H

#include <cmath>
#include <stdexcept>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef
The weight functions of the weighted least-squares surface of a point cloud: how much a point at
distance `d` counts, for the bandwidth `h`.
*/
enum class Surface_kernel
{
  gaussian, ///< \f$ e^{-d^2/h^2} \f$, cut to 0 where it falls below the threshold \f$ \theta_\varepsilon \f$
  cubic,    ///< \f$ 2(d/h)^3 - 3(d/h)^2 + 1 \f$ for \f$ d \le h \f$, else 0
  tricube,  ///< \f$ (1 - (d/h)^3)^3 \f$ for \f$ d \le h \f$, else 0
  wendland  ///< \f$ (1 - d/h)^4 (4d/h + 1) \f$ for \f$ d \le h \f$, else 0
};

/*!
\ingroup PkgProximityGraphsRef

A kernel with its cut-off: all kernels have compact support, the Gaussian one because its weights
below \f$ \theta_\varepsilon \f$ are set to 0 (the support radius is then
\f$ h\sqrt{-\ln\theta_\varepsilon} \f$; for the others it is `h`). Every weight is 1 at distance 0,
decreases with the distance and is 0 beyond the support.
*/
class Surface_weight
{
public:
  /*!
  \param kernel the weight function
  \param theta_epsilon the Gaussian cut-off, in (0, 1)
  \throws std::invalid_argument if `theta_epsilon` is not in (0, 1)
  */
  explicit Surface_weight(Surface_kernel kernel = Surface_kernel::gaussian, double theta_epsilon = 1e-4)
    : kernel_(kernel), theta_epsilon_(theta_epsilon)
  {
    if(!(theta_epsilon > 0 && theta_epsilon < 1)) throw std::invalid_argument("theta_epsilon must be in (0, 1)");
    cut_ = std::sqrt(-std::log(theta_epsilon));
  }

  /// the weight function
  Surface_kernel kernel() const { return kernel_; }
  /// the Gaussian cut-off
  double theta_epsilon() const { return theta_epsilon_; }

  /// the weight of a point at distance `d` >= 0 for the bandwidth `h` > 0
  double operator()(double d, double h) const
  {
    const double t = d / h;
    switch(kernel_) {
    case Surface_kernel::gaussian: return t > cut_ ? 0.0 : std::exp(-t * t);
    case Surface_kernel::cubic: return t >= 1 ? 0.0 : (2 * t - 3) * t * t + 1;
    case Surface_kernel::tricube: {
      if(t >= 1) return 0.0;
      const double s = 1 - t * t * t;
      return s * s * s;
    }
    case Surface_kernel::wendland: {
      if(t >= 1) return 0.0;
      const double s = (1 - t) * (1 - t);
      return s * s * (4 * t + 1);
    }
    }
    return 0.0;
  }

  /// the distance beyond which every weight is 0, for the bandwidth `h`
  double support(double h) const { return kernel_ == Surface_kernel::gaussian ? h * cut_ : h; }

  /// the bandwidth whose support is `radius`: the automatic bandwidth \f$ h = \eta\, r(x) / \sqrt{-\ln\theta_\varepsilon} \f$
  /// of the Gaussian kernel is `bandwidth_for_support(eta * r)`; the other kernels reach 0 at that radius
  double bandwidth_for_support(double radius) const
  {
    return kernel_ == Surface_kernel::gaussian ? radius / cut_ : radius;
  }

private:
  Surface_kernel kernel_;
  double theta_epsilon_;
  double cut_; // sqrt(-ln theta_epsilon): the Gaussian support in units of h
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_SURFACE_KERNELS_H
