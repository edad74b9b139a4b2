// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_INTERSECTION_REFINER_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_INTERSECTION_REFINER_H

#include <CGAL/Proximity_graphs/Intersection_point.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/internal/intersection/Coverage.h>

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Random.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The value of an evaluation that may decide a sign: f (raw, as the surface defines it), NaN where
// f is not defined or boundary detection puts the location outside the surface (past a rim
// f-hat is a distance, not a signed value).
template <class Evaluation>
double signed_value(const Evaluation& e)
{
  return e.inside ? e.raw_value : std::numeric_limits<double>::quiet_NaN();
}

// A precise intersection point: where it is (in the sampled cloud's frame), both functions there,
// and the radius of the intersection sphere it was found in.
template <class Kernel>
struct Refined_point
{
  typename Kernel::Point_3 point;
  double value_s = 0, value_o = 0;
  double radius = 0;
};

// Refines the approximate intersection point of a straddling edge pl ph of cloud S (f_O = dl, dh at
// its ends) into a point where |f_S| and |f_O| are at most the precision eps (manual, section
// "Precise Points"). The intersection sphere is centred where the values interpolate to zero,
// x = (|dh| pl + |dl| ph) / (|dl| + |dh|), with the radius of its distance to the nearer end (at
// least eps / 2). Balls of radius eps / 2 cover it with s = ceil(sqrt 3 * 2 rho / eps)^3 of them;
// sphere sampling draws s ln s + c s random points in it, sphere covering takes the s-ball
// lattice's centres, Newton steps x <- x + N^T (N N^T)^-1 (f_S, f_O), N the rows n_S, n_O.
template <class Kernel>
class Intersection_refiner
{
public:
  typedef Point_set_surface_3<Kernel> Surface;
  typedef typename Kernel::Point_3 Point_3;
  typedef typename Kernel::Vector_3 Vector_3;
  typedef CGAL::Aff_transformation_3<Kernel> Transformation;

  static constexpr std::size_t newton_steps = 50;

  Intersection_refiner(const Surface& s, const Surface& o, const Transformation& to_other, const Transformation& from_other,
                       Intersection_refinement method, double precision, double c, std::size_t max_evaluations)
    : s_(s), o_(o), to_other_(to_other), from_other_(from_other), method_(method), eps_(precision), c_(c),
      max_evaluations_(max_evaluations)
  {}

  // throws Invalid_input if refining this edge would take more points than allowed
  void check_cost(const Point_3& pl, double dl, const Point_3& ph, double dh) const
  {
    const Sphere sphere = sphere_of(pl, dl, ph, dh);
    const double points = points_needed(sphere.radius);
    if(!(points <= double(max_evaluations_)))
      throw Invalid_input("refining an intersection point to the precision " + number(eps_) + " needs s = " +
                          number(covering_balls(sphere.radius)) + " covering balls and " + number(points) +
                          " points, more than the " + std::to_string(max_evaluations_) +
                          " evaluations allowed per point (max_evaluations_per_point); choose a larger precision or "
                          "the newton refinement");
  }

  // the precise point, nothing if none within the precision was found; counts the evaluations (of each function)
  std::optional<Refined_point<Kernel>> refine(const Point_3& pl, double dl, const Point_3& ph, double dh,
                                              CGAL::Random& random, std::size_t& evaluations) const
  {
    const Sphere sphere = sphere_of(pl, dl, ph, dh);
    Best best;
    const auto consider = [&](const Point_3& x) {
      const double fs = s_value(x), fo = o_value(x);
      ++evaluations;
      const double worst = (std::max)(std::abs(fs), std::abs(fo));
      if(!std::isnan(worst) && worst < best.worst) best = Best{x, fs, fo, worst};
    };
    const double rho = sphere.radius;
    const double cx = CGAL::to_double(sphere.centre.x()), cy = CGAL::to_double(sphere.centre.y()),
                 cz = CGAL::to_double(sphere.centre.z());
    if(method_ == Intersection_refinement::sphere_sampling) {
      const std::size_t count = std::size_t(points_needed(rho));
      for(std::size_t i = 0; i < count && !(best.worst <= 0); ++i) {
        double u[3];
        do {
          for(double& t : u) t = random.get_double(-1, 1);
        } while(u[0] * u[0] + u[1] * u[1] + u[2] * u[2] > 1);
        consider(Point_3(cx + rho * u[0], cy + rho * u[1], cz + rho * u[2]));
      }
    } else if(method_ == Intersection_refinement::sphere_covering) {
      const double h = lattice_step();
      const int m = int(std::ceil((rho + 0.5 * eps_) / h));
      const double reach2 = (rho + 0.5 * eps_) * (rho + 0.5 * eps_);
      for(int i = -m; i <= m; ++i)
        for(int j = -m; j <= m; ++j)
          for(int k = -m; k <= m; ++k)
            if(h * h * double(i * i + j * j + k * k) <= reach2) consider(Point_3(cx + h * i, cy + h * j, cz + h * k));
    } else {
      Point_3 x = sphere.centre;
      for(std::size_t step = 0; step < (std::min)(newton_steps, max_evaluations_); ++step) {
        const typename Surface::Evaluation es = s_.evaluate(x);
        const typename Surface::Evaluation eo = o_.evaluate(to_other_.transform(x));
        ++evaluations;
        const double fs = signed_value(es), fo = signed_value(eo);
        const double worst = (std::max)(std::abs(fs), std::abs(fo));
        if(std::isnan(worst)) break;
        if(worst < best.worst) best = Best{x, fs, fo, worst};
        if(worst <= eps_) break;
        // f = n . (a - x) falls by n . d when x moves by d: solve N d = (f_S, f_O), the shortest d
        const Vector_3 ns = es.normal, no = from_other_.transform(eo.normal);
        const double g = CGAL::to_double(ns * no);
        const double det = 1 - g * g;
        if(!(det > 1e-12)) break; // the tangent planes are parallel: no single crossing to step to
        const double ls = (fs - g * fo) / det, lo = (fo - g * fs) / det;
        Vector_3 d = ls * ns + lo * no;
        const double length = std::sqrt(CGAL::to_double(d.squared_length()));
        if(length > 2 * rho) d = d * (2 * rho / length); // stay near the sphere
        x = x + d;
      }
    }
    if(!(best.worst <= eps_)) return std::nullopt;
    return Refined_point<Kernel>{best.x, best.fs, best.fo, rho};
  }

private:
  struct Sphere
  {
    Point_3 centre;
    double radius;
  };
  struct Best
  {
    Point_3 x{0, 0, 0};
    double fs = 0, fo = 0;
    double worst = std::numeric_limits<double>::infinity();
  };

  Sphere sphere_of(const Point_3& pl, double dl, const Point_3& ph, double dh) const
  {
    const double wl = std::abs(dh), wh = std::abs(dl);
    const double t = wl + wh > 0 ? wh / (wl + wh) : 0.0;
    const Point_3 x = pl + t * (ph - pl);
    const double rho = std::sqrt(CGAL::to_double((std::min)(CGAL::squared_distance(x, pl), CGAL::squared_distance(x, ph))));
    return Sphere{x, (std::max)(rho, 0.5 * eps_)};
  }

  double covering_balls(double rho) const { return std::pow(std::ceil(std::sqrt(3.0) * 2 * rho / eps_), 3); }
  double lattice_step() const { return eps_ / std::sqrt(3.0); } // a cube of this side lies in a ball of radius eps / 2

  double points_needed(double rho) const
  {
    if(method_ == Intersection_refinement::newton) return double((std::min)(newton_steps, max_evaluations_));
    if(method_ == Intersection_refinement::sphere_covering) {
      const double reach = rho + 0.5 * eps_, h = lattice_step();
      return std::pow(2 * std::ceil(reach / h) + 1, 3); // the lattice's box, a bound on its points in the ball
    }
    const double s = covering_balls(rho);
    return std::ceil((std::max)(1.0, draws_for_surfels(s, c_)));
  }

  double s_value(const Point_3& x) const { return signed_value(s_.evaluate(x)); }
  double o_value(const Point_3& x) const { return signed_value(o_.evaluate(to_other_.transform(x))); }

  static std::string number(double v)
  {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return buffer;
  }

  const Surface& s_;
  const Surface& o_;
  const Transformation& to_other_;
  const Transformation& from_other_;
  Intersection_refinement method_;
  double eps_, c_;
  std::size_t max_evaluations_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_INTERSECTION_REFINER_H
