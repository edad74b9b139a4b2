// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_POINT_SET_SURFACE_3_H
#define CGAL_PROXIMITY_GRAPHS_POINT_SET_SURFACE_3_H

#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/ellipsoidal_sphere_of_influence_graph.h>
#include <CGAL/Proximity_graphs/internal/input/Point_range.h>
#include <CGAL/Proximity_graphs/internal/metric/Point_kd_tree.h>
#include <CGAL/Proximity_graphs/internal/surface/Cloud_graph.h>
#include <CGAL/Proximity_graphs/internal/surface/Geodesic_search.h>
#include <CGAL/Proximity_graphs/internal/surface/Point_fits.h>
#include <CGAL/Proximity_graphs/internal/surface/Spatial_order.h>
#include <CGAL/Proximity_graphs/internal/surface/Unit_vector.h>
#include <CGAL/Proximity_graphs/smallest_eigenvector.h>
#include <CGAL/Proximity_graphs/sphere_of_influence_graph.h>
#include <CGAL/Proximity_graphs/surface_kernels.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <iterator>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef
The graph a `Point_set_surface_3` builds on its cloud (manual, section "What the Graph Does").
*/
enum class Surface_graph
{
  r_sphere_of_influence,          ///< the r-sphere-of-influence graph (`make_r_sphere_of_influence_graph()`)
  ellipsoidal_sphere_of_influence ///< the ellipsoidal one (`make_ellipsoidal_sphere_of_influence_graph()`, default
                                  ///< PCA neighbours and axis ratio), whose flat ellipsoids join close sheets less
};

/*!
\ingroup PkgProximityGraphsRef
How the weight of a cloud point for a location x is measured.
*/
enum class Surface_distance
{
  euclidean, ///< the distance from x
  geodesic   ///< from x's foot on the tangent plane of its nearest cloud point, and at least half the length
             ///< of the path along the r-sphere-of-influence graph (manual, section "What the Graph Does")
};

/*!
\ingroup PkgProximityGraphsRef
How the cloud points weighted at a location spread, which decides whether a plane is fitted there
(`Point_set_surface_3::Evaluation::fit`). The spread is measured by the eigenvalues
\f$ \lambda_1 \le \lambda_2 \le \lambda_3 \f$ of their weighted covariance.
*/
enum class Surface_fit
{
  plane, ///< they span a plane: \f$ n(x) \f$ is the normal of the plane fitted to them
  line,  ///< they lie on one line: two distinct points, or more whose spread across the line is below
         ///< \f$ 10^{-3} \f$ of the spread along it (\f$ \lambda_2 \le 10^{-6} \lambda_3 \f$); no plane is defined
  point  ///< they are all at one place (one point, or coincident ones); no plane is defined
};

/*!
\ingroup PkgProximityGraphsRef
How `Point_set_surface_3::projection()` ended (manual, section "Projection").
*/
enum class Projection_status
{
  converged,        ///< a point of the surface was found and passed the convergence test
  outside_domain,   ///< the query is farther than 5 local spacings from its nearest cloud point
  no_support,       ///< a location on the way has no fitted plane (see `Surface_fit`), or its nearest
                    ///< cloud point is isolated
  outside_boundary, ///< the point reached is past a detected boundary
  no_convergence    ///< the steps did not settle, or the point they settled on failed the geometric check
};

/*!
\ingroup PkgProximityGraphsRef
the name of `status` as the command-line program (`project --status`) and the Python module write
it: `"converged"`, `"outside-domain"`, `"no-support"`, `"outside-boundary"` or `"no-convergence"`.
*/
inline const char* projection_status_name(Projection_status status)
{
  switch(status) {
  case Projection_status::converged: return "converged";
  case Projection_status::outside_domain: return "outside-domain";
  case Projection_status::no_support: return "no-support";
  case Projection_status::outside_boundary: return "outside-boundary";
  case Projection_status::no_convergence: return "no-convergence";
  }
  return "";
}

/*!
\ingroup PkgProximityGraphsRef
the name of `fit` as the Python module writes it: `"plane"`, `"line"` or `"point"`.
*/
inline const char* surface_fit_name(Surface_fit fit)
{
  switch(fit) {
  case Surface_fit::plane: return "plane";
  case Surface_fit::line: return "line";
  case Surface_fit::point: return "point";
  }
  return "";
}

/*!
\ingroup PkgProximityGraphsRef
Options of `Point_set_surface_3`.
*/
struct Point_set_surface_options
{
  /// the weight function
  Surface_kernel kernel = Surface_kernel::gaussian;
  /// the Gaussian cut-off \f$ \theta_\varepsilon \f$, also used by the automatic bandwidth
  double theta_epsilon = 1e-4;
  /// Euclidean or geodesic weights
  Surface_distance distance = Surface_distance::geodesic;
  /// r of the r-sphere-of-influence graph; 1 makes the sampling density noisy on noisy scans
  /// (the nearest neighbour of a point can be very close), 3 is a robust default
  std::size_t r = 3;
  /// the graph built on the cloud (a graph given to the constructor replaces it); with the ellipsoidal
  /// one the edges, and so \f$ r(x) \f$ and the automatic bandwidth, reach further along a flat cloud
  Surface_graph graph = Surface_graph::r_sphere_of_influence;
  /// the scale of the automatic bandwidth, \f$ \eta \f$: a cloud point at distance \f$ \eta\, r(x) \f$ gets
  /// the weight \f$ \theta_\varepsilon \f$. With 1 the weights reach little further than the nearest
  /// neighbours, too few for a stable plane on noisy or uneven samples (the fit follows the noise and
  /// some projections fail); 3 is the default, larger values smooth more
  double eta = 3;
  /// a fixed bandwidth h instead of the automatic one, if positive
  double bandwidth = 0;
  /// whether locations far from their average relative to the sampling density are outside the surface
  bool detect_boundary = true;
  /// whether the normals are oriented consistently over the cloud, so that f has one sign on each side
  bool orient_normals = true;
  /// if set, the graph is built pruned with this factor F (`parameters::prune_factor()`): its edges at
  /// least \f$ Q_3 + F \cdot IQR \f$ long are virtual. f uses the real edges only; the virtual ones are
  /// kept (`Point_set_surface_3::neighbors()`) for the paths of `point_cloud_intersection()`, which
  /// bridge small holes over them. Ignored when a graph is given to the constructor
  std::optional<double> prune_factor;
};

namespace internal {
template <class Kernel>
class Surface_intersection_access;
} // namespace internal

/*!
\ingroup PkgProximityGraphsRef

The surface defined by a point cloud in 3D as the zero set of the implicit function
\f$ f(x) = n(x) \cdot (a(x) - x) \f$: \f$ a(x) \f$ is the weighted average of the cloud points,
\f$ n(x) \f$ the direction of least weighted covariance about \f$ a(x) \f$ (the smallest eigenvector of the
centred covariance matrix), the weights a kernel of the distance from x, in double precision.

The r-sphere-of-influence graph of the cloud serves three purposes. The nearest cloud point
\f$ p_1^* \f$ of x and the closest point \f$ \hat p \f$ to x on the graph edges at \f$ p_1^* \f$ (an edge
\f$ p_1^* p_2^* \f$) locate x on the cloud. The sampling density there,
\f$ r(x) \f$, interpolates the longest edge lengths at \f$ p_1^* \f$ and \f$ p_2^* \f$ (divided by r); the
automatic bandwidth makes a point at distance \f$ \eta\, r(x) \f$ get the weight
\f$ \theta_\varepsilon \f$. With geodesic distances the weights are measured from the anchor
\f$ x_t \f$, the foot of x on the tangent plane of \f$ p_1^* \f$ (the plane of its graph neighbourhood),
and the distance to a cloud point p is the larger of \f$ \|x_t - p\| \f$ and half the length of the
shortest graph path from \f$ x_t \f$ through \f$ p_1^* \f$ or \f$ p_2^* \f$ to p within the support,
less the anchor's distance to the graph:
on one sheet that is the Euclidean distance from \f$ x_t \f$, while points close in space but far
along the cloud (the other side of a thin sheet, the far wall of a cavity) get little weight; and
since the weights depend on \f$ x_t \f$ only, f is defined as far from the cloud as the
Euclidean one of the foot, which makes projections from off the surface converge. With boundary detection, a location
with \f$ |f(x)| \le \varepsilon \f$ whose average is at least \f$ 2r(x) \f$ away is not on the surface:
\f$ \hat f(x) = \|x - a(x)\| \f$ there. A wide kernel (large \f$ \eta \f$) moves the average
away from x also where the sampling is merely uneven, so on a closed cloud the test is best turned off.

With `orient_normals` (the default) the sign of \f$ n(x) \f$ follows normals oriented consistently over the
cloud: the normal of each point (that of the plane fitted to it and its graph neighbours) is propagated along a minimum
spanning tree of the r-SIG (Hoppe's method) with edge costs \f$ 1 - |n_i \cdot n_j| + |e \cdot n_i| + |e \cdot n_j| \f$
(e the unit edge direction: edges across thin parts of the object are avoided), from the
highest point of each connected component, whose normal is made to point upwards (+z); so f has
one sign on each side of the surface, and on a closed cloud the normals point outwards. Clouds with
holes or several pieces are handled component by component. The zero set and the projection do
not depend on the orientation, except where the weighted cloud points fit no plane (fewer than
three, or all on one line or at one place, see `Surface_fit`): there the oriented normal replaces
the undetermined \f$ n(x) \f$, and where there is none either (a collinear cloud, for instance),
f is not defined: the evaluation says so (`Evaluation::fit`) and its values are NaN. Points without
a plane of their own get no oriented normal; the propagation goes around them.

An r-SIG edge longer than 16 times the smaller radius of influence of its two ends is not used: it
exists only because the sphere of influence of the other end, an isolated point such as an outlier
far from the cloud, is more than 15 times larger and reaches across the cloud. So an outlier is a
component of its own (`is_isolated()`), without a plane, and changes neither the sampling density
nor the weights anywhere else; a location whose nearest cloud point is isolated weights that point
alone.

Queries are `const` and may run in parallel from several threads: each thread keeps its own
search buffers (so a geodesic evaluation allocates no memory once they have grown).

\tparam Kernel a \cgal kernel with `double` coordinates (default `CGAL::Epick`)
*/
template <class Kernel = CGAL::Epick>
class Point_set_surface_3
{
public:
  /// the point type
  typedef typename Kernel::Point_3 Point_3;
  /// the vector type
  typedef typename Kernel::Vector_3 Vector_3;
  /// the ray type
  typedef typename Kernel::Ray_3 Ray_3;

  /// what one evaluation finds out about a location
  struct Evaluation
  {
    /// \f$ \hat f(x) \f$ (\f$ f(x) \f$ without boundary detection)
    double value = 0;
    /// \f$ f(x) \f$
    double raw_value = 0;
    /// the weighted average \f$ a(x) \f$
    Point_3 average;
    /// the unit normal \f$ n(x) \f$
    Vector_3 normal;
    /// the bandwidth used
    double bandwidth = 0;
    /// the sampling density \f$ r(x) \f$
    double sampling_radius = 0;
    /// the distance from x to the nearest cloud point
    double nearest_distance = 0;
    /// how many cloud points have a positive weight
    std::size_t support = 0;
    /// whether those points span a plane; if not, \f$ n(x) \f$ is the oriented normal at x, and where
    /// there is none, `value`, `raw_value` and `normal` are NaN
    Surface_fit fit = Surface_fit::plane;
    /// false where boundary detection puts x outside the surface
    bool inside = true;
  };

  /// an edge of the graph at a cloud point, as `neighbors()` lists them
  struct Neighbor
  {
    /// the cloud point at the other end (the lowest input index of its group of coincident points)
    std::size_t index = 0;
    /// the length of the edge
    double length = 0;
    /// whether the edge was pruned (`Point_set_surface_options::prune_factor`): f does not use it
    bool is_virtual = false;
  };

  /// what `projection()` finds
  struct Projection
  {
    /// the point on the surface, nothing if the projection failed
    std::optional<Point_3> point;
    /// how it ended: `point` is set exactly when it is `Projection_status::converged`
    Projection_status status = Projection_status::no_convergence;
    /// with `Projection_status::no_support`: how the weighted points spread where no plane was fitted
    Surface_fit fit = Surface_fit::plane;
    /// the number of evaluations of f it took
    std::size_t evaluations = 0;
  };

  /*!
  builds the surface of `points`, with its r-sphere-of-influence graph (r = `options.r`) and a kd-tree.

  \tparam PointRange a model of `ConstRange`; its value type is the key type of the point map
  \param points the cloud
  \param options the options of the surface
  \param np optional named parameters among:
  \cgalNamedParamsBegin
    \cgalParamNBegin{point_map}
      \cgalParamDescription{a property map from the range's value type to the points}
      \cgalParamType{a model of `ReadablePropertyMap` whose value type is a \cgal `Point_3`}
      \cgalParamDefault{`CGAL::Identity_property_map`}
    \cgalParamNEnd
    \cgalParamNBegin{normal_map}
      \cgalParamDescription{a property map to oriented normals of the points (any finite vector but zero,
      of any length: they are normalised without overflow or underflow),
      for instance those of a scan; they decide the sign of \f$ n(x) \f$ instead of the propagation
      of `Point_set_surface_options::orient_normals`}
      \cgalParamType{a model of `ReadablePropertyMap` whose value type is a \cgal `Vector_3`}
      \cgalParamDefault{none}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \throws Invalid_input if there are fewer than `options.r + 1` distinct points, a coordinate is not
          finite, a given normal is zero or not finite (`Invalid_input::index()` is the position of its
          point), or an option is out of range (r = 0, `eta` or `theta_epsilon` not positive, ...)
  */
  template <class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
  explicit Point_set_surface_3(const PointRange& points, const Point_set_surface_options& options = {},
                               const NamedParameters& np = CGAL::parameters::default_values())
    : options_(options), weight_(options.kernel, options.theta_epsilon)
  {
    initialize(points, nullptr, np);
  }

  /*!
  builds the surface of `points` on an r-sphere-of-influence graph made before on the same points,
  for instance a pruned one (`make_r_sphere_of_influence_graph()` with `prune_factor`): its real edges
  are used and its r replaces `options.r`. The other parameters are those of the first constructor.
  \throws Invalid_input also if `graph` was not made on as many points as `points` has
  */
  template <class PointRange, class NamedParameters = CGAL::parameters::Default_named_parameters>
  Point_set_surface_3(const PointRange& points, const Influence_graph& graph,
                      const Point_set_surface_options& options = {},
                      const NamedParameters& np = CGAL::parameters::default_values())
    : options_(options), weight_(options.kernel, options.theta_epsilon)
  {
    options_.r = graph.r;
    initialize(points, &graph, np);
  }

  /// number of cloud points
  std::size_t size() const { return graph_.size(); }
  /// the options
  const Point_set_surface_options& options() const { return options_; }

  /// \f$ \hat f(x) \f$: negative, zero or positive on the two sides of the surface (up to the orientation
  /// of n); NaN where f is not defined (no plane and no oriented normal, see `Evaluation::fit`)
  double operator()(const Point_3& x) const { return evaluate(x).value; }

  /// evaluates the surface's function and its ingredients at `x`
  Evaluation evaluate(const Point_3& x) const
  {
    // All of it in the scaled coordinates (see `exponent_`), the lengths of the result scaled back.
    const std::array<double, 3> q = scaled(x);
    const Location loc = locate(q, options_.distance == Surface_distance::geodesic);
    Evaluation result;
    const double h = bandwidth_ > 0 ? bandwidth_ : weight_.bandwidth_for_support(options_.eta * loc.radius);
    result.sampling_radius = outer(loc.radius);
    result.nearest_distance = outer(loc.nearest_distance);
    result.bandwidth = options_.bandwidth > 0 ? options_.bandwidth : outer(h);
    const double unit = h > 0 ? h : 1;
    const double support = weight_.support(h);
    // The weighted average and covariance, accumulated about the nearest point for accuracy, in
    // units of the bandwidth: the offsets are then at most a few units, so that their squares
    // neither underflow on a tiny cloud nor overflow on a huge one.
    const double* o = at(loc.first);
    double total = 0, s[3] = {0, 0, 0}, m[6] = {0, 0, 0, 0, 0, 0};
    // The first distinct sites (groups of coincident points) with a weight, up to three: fewer
    // than three fit no plane, whatever the number of points.
    std::size_t sites = 0, site[2] = {0, 0};
    const auto add = [&](std::size_t i, double distance) {
      const double w = weight_(distance, h);
      if(!(w > 0)) return;
      const double* p = at(i);
      const double d[3] = {(p[0] - o[0]) / unit, (p[1] - o[1]) / unit, (p[2] - o[2]) / unit};
      total += w;
      for(int k = 0; k < 3; ++k) s[k] += w * d[k];
      m[0] += w * d[0] * d[0];
      m[1] += w * d[0] * d[1];
      m[2] += w * d[0] * d[2];
      m[3] += w * d[1] * d[1];
      m[4] += w * d[1] * d[2];
      m[5] += w * d[2] * d[2];
      ++result.support;
      const std::size_t r = graph_.representative(i);
      if(sites < 2 && (sites == 0 || r != site[0])) site[sites++] = r;
      else if(sites == 2 && r != site[0] && r != site[1]) sites = 3;
    };
    if(graph_.isolated(loc.first)) // no sampling density: the point (its group) alone
      for(std::size_t member : graph_.members(loc.first)) add(member, 0);
    else if(options_.distance == Surface_distance::euclidean)
      tree_->for_each_in_ball(q.data(), support * support * (1 + 1e-12), [&](std::size_t position, double d2) {
        add(tree_->order()[position], std::sqrt(d2));
      });
    else
      internal::geodesic_neighbors(graph_, loc, support, add);
    if(!(total > 0)) { // nothing within the support: the nearest point alone
      add(loc.first, 0);
    }
    double c[3];
    for(int k = 0; k < 3; ++k) c[k] = s[k] / total;
    // Centred covariance: sum w (d - c)(d - c)^T = M - total c c^T.
    const Symmetric_matrix_3 b{{m[0] - total * c[0] * c[0], m[1] - total * c[0] * c[1], m[2] - total * c[0] * c[2],
                                m[3] - total * c[1] * c[1], m[4] - total * c[1] * c[2], m[5] - total * c[2] * c[2]}};
    Smallest_eigenpair_3 e = smallest_eigenpair(b);
    result.fit = sites < 2                                 ? Surface_fit::point
                 : sites == 2 || internal::spread_is_a_line(b, e.value) ? Surface_fit::line
                                                       : Surface_fit::plane;
    bool defined = result.fit == Surface_fit::plane;
    if(!oriented_.empty()) { // the oriented normals at p1* and p2*, interpolated, give the sign
      double reference[3], agreement = 0;
      for(std::size_t k = 0; k < 3; ++k) {
        reference[k] = (1 - loc.along) * oriented_[3 * loc.first + k] + loc.along * oriented_[3 * loc.second + k];
        agreement += e.vector[k] * reference[k];
      }
      const std::optional<std::array<double, 3>> oriented = internal::unit_vector(reference[0], reference[1], reference[2]);
      if(!defined && oriented) {
        // No plane (one point, two, or a row of them: their spread is a point or a line): take the
        // oriented normal instead of an arbitrary direction of the degenerate covariance.
        for(std::size_t k = 0; k < 3; ++k) e.vector[k] = (*oriented)[k];
        defined = true;
      } else if(agreement < 0) {
        for(double& v : e.vector) v = -v;
      }
    }
    const double a[3] = {o[0] + c[0] * unit, o[1] + c[1] * unit, o[2] + c[2] * unit};
    result.average = Point_3(outer(a[0]), outer(a[1]), outer(a[2]));
    if(!defined) { // neither a plane nor an oriented normal: f has no value here
      const double nan = std::numeric_limits<double>::quiet_NaN();
      result.normal = Vector_3(nan, nan, nan);
      result.raw_value = result.value = nan;
      return result;
    }
    result.normal = Vector_3(e.vector[0], e.vector[1], e.vector[2]);
    const double raw = e.vector[0] * (a[0] - q[0]) + e.vector[1] * (a[1] - q[1]) + e.vector[2] * (a[2] - q[2]);
    result.raw_value = result.value = outer(raw);
    if(options_.detect_boundary) {
      const double away = std::sqrt((a[0] - q[0]) * (a[0] - q[0]) + (a[1] - q[1]) * (a[1] - q[1]) + (a[2] - q[2]) * (a[2] - q[2]));
      // |f| small while the average is far: x is beside the cloud, past its rim.
      const double epsilon = 1e-3 * loc.radius;
      if(!(std::abs(raw) > epsilon || away < 2 * loc.radius)) {
        result.value = outer(away);
        result.inside = false;
      }
    }
    return result;
  }

  /// the domain of `projection()`: queries at most this many local spacings from their nearest
  /// cloud point (the spacing at a cloud point: the mean length of its r-SIG edges)
  static constexpr double projection_domain = 5;

  /*!
  projects `x` onto the surface (manual, section "Projection"). A query farther than
  `projection_domain` local spacings from its nearest cloud point \f$ p_1^* \f$ is outside the domain
  and not projected. From the foot of x on the tangent plane of \f$ p_1^* \f$ (the plane of its graph
  neighbourhood), steps \f$ y \leftarrow y + f(y)\, n(y) \f$ follow, each shortened (halved, at most six
  times) when it does not decrease \f$ |f| \f$; where f changes sign without decreasing (f jumps across
  zero between the Voronoi cells of cloud points far apart), the zero between the last two locations
  is found by bisection to `tolerance` times \f$ r(y) \f$; where f jumps away from zero instead (the
  halved steps stall), the last location is taken if \f$ |f| \le r / 10 \f$ there, and otherwise the
  steps start once more from \f$ p_1^* \f$ itself. The point y found is returned only if it passes the
  convergence test:
  - \f$ |f(y)| \le \f$ `tolerance` \f$ \cdot\, r(y) \f$ (so the next step would be shorter than that),
    or, at a jump of f (a zero found by bisection, or stalled steps), \f$ |f(y)| \le r(y) / 10 \f$;
  - a plane is fitted at every location on the way, and y is inside a detected boundary;
  - y is within 2 local spacings of its nearest cloud point (the surface passes close to the
    cloud), and no farther from x than the nearest cloud point of x plus 2 of its spacings (the
    steps did not wander off along the surface).
  Otherwise the result has no point and `Projection::status` says why (`Projection_status`).
  At most `max_iterations` evaluations of f are made (`Projection::evaluations` counts them).
  */
  Projection projection(const Point_3& x, std::size_t max_iterations = 50, double tolerance = 1e-6) const
  {
    Projection result;
    const auto fail = [&](Projection_status status) {
      result.status = status;
      result.point.reset();
      return result;
    };
    const std::array<double, 3> qx = scaled(x);
    const Nearest start = nearest(qx);
    if(graph_.isolated(start.index)) {
      result.fit = Surface_fit::point;
      return fail(Projection_status::no_support);
    }
    const double start_spacing = graph_.mean_edge(start.index);
    if(!(start.distance <= projection_domain * start_spacing)) return fail(Projection_status::outside_domain);
    // Whether y, where f was evaluated as e, passes the rest of the convergence test.
    const auto finish = [&](const Point_3& y, const Evaluation& e) {
      if(!e.inside) return fail(Projection_status::outside_boundary);
      const std::array<double, 3> qy = scaled(y);
      const Nearest near = nearest(qy);
      const double moved = std::sqrt(squared_distance(qx.data(), qy.data()));
      if(!(near.distance <= 2 * graph_.mean_edge(near.index)) || !(moved <= start.distance + 2 * start_spacing))
        return fail(Projection_status::no_convergence);
      result.status = Projection_status::converged;
      result.point = y;
      return result;
    };
    Point_3 y = x;
    if(fits_.has_plane(start.index)) {
      double foot[3];
      fits_.foot(start.index, fits_.centroid(start.index), qx.data(), foot);
      y = Point_3(outer(foot[0]), outer(foot[1]), outer(foot[2]));
    }
    // The steps from y; where they stall at a jump of f, once more from p1* itself.
    const auto descend = [&](Point_3 y) {
      std::optional<Point_3> previous; // the last location that decreased |f|, and f there
      Evaluation previous_e;
      double previous_f = 0, damping = 1;
      while(result.evaluations < max_iterations) {
        const Evaluation e = evaluate(y);
        ++result.evaluations;
        if(e.fit != Surface_fit::plane) { // the oriented normal alone says nothing of where the surface is
          result.fit = e.fit;
          return fail(Projection_status::no_support);
        }
        if(std::abs(e.raw_value) <= tolerance * e.sampling_radius) return finish(y, e);
        if(previous && !(std::abs(e.raw_value) < std::abs(previous_f))) {
          if((previous_f < 0) != (e.raw_value < 0)) { // f jumps across zero between the two
            const Bisection zero = bisect(*previous, previous_f, y, tolerance, result.evaluations, max_iterations);
            if(zero.at.fit != Surface_fit::plane) {
              result.fit = zero.at.fit;
              return fail(Projection_status::no_support);
            }
            if(!zero.narrowed || !(std::abs(zero.at.raw_value) <= 0.1 * zero.at.sampling_radius))
              return fail(Projection_status::no_convergence);
            return finish(zero.point, zero.at);
          }
          damping *= 0.5; // the same side, farther: the step was too long, or f jumps away from zero
          if(damping < 1.0 / 64) {
            // f jumps at the last location without crossing zero: taken as the zero if |f| is small there
            if(std::abs(previous_f) <= 0.1 * previous_e.sampling_radius) return finish(*previous, previous_e);
            return fail(Projection_status::no_convergence);
          }
          y = *previous + (damping * previous_f) * previous_e.normal;
          continue;
        }
        previous = y;
        previous_f = e.raw_value;
        previous_e = e;
        damping = (std::min)(1.0, 2 * damping);
        y = y + (damping * e.raw_value) * e.normal;
      }
      return fail(Projection_status::no_convergence);
    };
    descend(y);
    if(result.status == Projection_status::no_convergence && result.evaluations < max_iterations)
      descend(point_at(start.index));
    return result;
  }

  /// the point found by `projection()`, nothing if it fails
  std::optional<Point_3> project(const Point_3& x, std::size_t max_iterations = 50, double tolerance = 1e-6) const
  {
    return projection(x, max_iterations, tolerance).point;
  }

  /*!
  the first point where the ray crosses the surface, nothing if it does not. The ray is followed through
  the cloud's bounding box, widened by the largest support of the weights, in steps of half the
  distance to the nearest cloud point or of \f$ |f| / 2 \f$ (whichever is smaller; at least a quarter
  of the local sampling density \f$ r(x) \f$, and at least the distance by which the nearest cloud
  point is farther than the largest support: stretches of the ray that far from the cloud are
  passed in one step, so that the number of steps does not grow with the size of the box, which
  one far outlier can make huge). A change of the sign of f between two steps is
  narrowed by bisection to `tolerance` times \f$ r(x) \f$, and taken as a crossing only where
  \f$ |f| \f$ is at most \f$ r(x) / 10 \f$ there (the sign of \f$ n(x) \f$ can also flip far from the cloud,
  where f jumps), a plane is fitted and the location is inside a detected boundary.
  \throws Invalid_input if the direction of the ray is zero or not finite (any other length will do)
  */
  std::optional<Point_3> intersect(const Ray_3& ray, double tolerance = 1e-6) const
  {
    return intersect(ray.source(), ray.to_vector(), tolerance);
  }

  /*!
  the same for the ray from `source` along `direction`. A `Ray_3` holds its direction as a second
  point, in which a direction much shorter than the coordinates of the source is lost (and one near
  the largest double overflows); this form takes any nonzero finite direction as it is.
  \throws Invalid_input if `direction` is zero or not finite
  */
  std::optional<Point_3> intersect(const Point_3& source, const Vector_3& direction, double tolerance = 1e-6) const
  {
    const std::optional<std::array<double, 3>> unit = internal::unit_vector(
      CGAL::to_double(direction.x()), CGAL::to_double(direction.y()), CGAL::to_double(direction.z()));
    if(!unit) throw Invalid_input("the direction of the ray is zero or not finite");
    const double o[3] = {CGAL::to_double(source.x()), CGAL::to_double(source.y()), CGAL::to_double(source.z())};
    const double* u = unit->data();
    // Clip to the widened box (slab method); t is the distance from the source.
    double enter = 0, leave = std::numeric_limits<double>::infinity();
    for(int k = 0; k < 3; ++k) {
      const double lo = box_[std::size_t(k)] - margin_, hi = box_[std::size_t(k) + 3] + margin_;
      if(u[k] == 0) {
        if(o[k] < lo || o[k] > hi) return std::nullopt;
        continue;
      }
      double t0 = (lo - o[k]) / u[k], t1 = (hi - o[k]) / u[k];
      if(t0 > t1) std::swap(t0, t1);
      enter = (std::max)(enter, t0);
      leave = (std::min)(leave, t1);
    }
    if(!(enter <= leave)) return std::nullopt;
    const auto at_distance = [&](double t) { return Point_3(o[0] + t * u[0], o[1] + t * u[1], o[2] + t * u[2]); };
    double t = enter;
    Evaluation here = evaluate(at_distance(t));
    while(t < leave) {
      const double step = (std::max)({0.25 * here.sampling_radius,
                                      0.5 * (std::min)(here.nearest_distance, std::abs(here.raw_value)),
                                      here.nearest_distance - margin_});
      const double next_t = (std::min)(leave, t + step);
      const Evaluation next = evaluate(at_distance(next_t));
      // (where f is not defined, no plane is either: no crossing there)
      if(!std::isnan(here.raw_value) && !std::isnan(next.raw_value) && (here.raw_value < 0) != (next.raw_value < 0)) {
        std::size_t evaluations = 0;
        const Bisection zero = bisect(at_distance(t), here.raw_value, at_distance(next_t), tolerance, evaluations,
                                      std::numeric_limits<std::size_t>::max());
        const Evaluation& z = zero.at;
        if(zero.narrowed && z.inside && z.fit == Surface_fit::plane && std::abs(z.raw_value) <= 0.1 * z.sampling_radius)
          return zero.point;
      }
      t = next_t;
      here = next;
    }
    return std::nullopt;
  }

  /// the `i`-th cloud point (in input order)
  Point_3 point(std::size_t i) const { return point_at(rank_[i]); }

  /// whether the sign of \f$ n(x) \f$ follows oriented normals (propagated or given)
  bool has_oriented_normals() const { return !oriented_.empty(); }

  /// the bounding box of the cloud
  CGAL::Bbox_3 bbox() const { return CGAL::Bbox_3(box_[0], box_[1], box_[2], box_[3], box_[4], box_[5]); }

  /// the sampling density \f$ r \f$ at the `i`-th cloud point: its longest r-SIG edge divided by r (0 if it is isolated)
  double sampling_radius(std::size_t i) const { return outer(graph_.longest_edge(rank_[i]) / double(options_.r)); }

  /// the local spacing at the `i`-th cloud point: the mean length of its r-SIG edges (0 if it is isolated);
  /// `projection()` takes queries within `projection_domain` spacings of their nearest cloud point
  double spacing(std::size_t i) const { return outer(graph_.mean_edge(rank_[i])); }

  /*!
  an estimate of the area of the sampled surface: the sum over the distinct cloud points that are
  not isolated of \f$ \pi \rho^2 / r \f$, \f$ \rho \f$ their radius of influence (the distance to the r-th
  nearest other point; a disc of that radius holds about r points of a uniform sampling). NaN if
  the graph the surface was built on has no radii (`Influence_graph::radius`).
  */
  double sampled_area() const
  {
    if(!graph_.has_radii()) return std::numeric_limits<double>::quiet_NaN();
    double area = 0;
    for(std::size_t i = 0; i < size(); ++i)
      if(graph_.representative(i) == i && !graph_.isolated(i)) area += graph_.radius(i) * graph_.radius(i);
    return std::ldexp(3.141592653589793 * area / double(options_.r), 2 * exponent_);
  }

  /*!
  the edges of the graph at the `i`-th cloud point (at its group of coincident points): first the
  real ones, which f uses, then the virtual ones of a pruned graph, each group by increasing position
  of the other end in the surface's internal order. Edges of isolated points (see the class
  description) are not listed.
  */
  std::vector<Neighbor> neighbors(std::size_t i) const
  {
    const std::size_t v = graph_.representative(rank_[i]);
    std::vector<Neighbor> out;
    for(std::size_t k = graph_.edges_begin(v); k < graph_.edges_end(v); ++k)
      out.push_back(Neighbor{input_index(graph_.neighbor(k)), outer(graph_.length(k)), false});
    for(std::size_t k = graph_.virtual_begin(v); k < graph_.virtual_end(v); ++k)
      out.push_back(Neighbor{input_index(graph_.virtual_neighbor(k)), outer(graph_.virtual_length(k)), true});
    return out;
  }

  /*!
  the surfel radius \f$ r(A) \f$: the radius of a disc that holds one cloud point on average,
  \f$ \sqrt{\overline{\rho^2} / r} \f$ with \f$ \rho \f$ the radii of influence of the distinct cloud points
  that are not isolated (a disc of radius \f$ \rho \f$ holds about r points). On a uniform sampling of
  a surface of area F by N points, \f$ N \pi r(A)^2 \approx F \f$. NaN if the graph has no radii or
  every point is isolated.
  */
  double surfel_radius() const { return surfel_radius_; }

  /// whether the `i`-th cloud point has no r-SIG edge that the surface uses (see the class description):
  /// a component of its own, without a plane, that influences no other location
  bool is_isolated(std::size_t i) const { return graph_.isolated(rank_[i]); }

private:
  template <class PointRange, class NP>
  void initialize(const PointRange& points, const Influence_graph* given, const NP& np)
  {
    typedef internal::Point_range<PointRange, NP> Range;
    typedef typename Range::Value_type Value_type;
    const auto point_map = Range::point_map(np);
    if(!(options_.eta > 0) || !std::isfinite(options_.eta)) throw Invalid_input("eta must be a positive number");
    if(!(options_.bandwidth >= 0) || !std::isfinite(options_.bandwidth))
      throw Invalid_input("the bandwidth must be 0 (automatic) or a positive number");
    std::vector<double> coordinates;
    std::size_t n = 0;
    for(const Value_type& value : points) {
      const auto& p = get(point_map, value);
      for(int k = 0; k < 3; ++k) internal::check_double_range(p.cartesian(k), n);
      for(int k = 0; k < 3; ++k) coordinates.push_back(CGAL::to_double(p.cartesian(k)));
      ++n;
    }
    if(n == 0) throw Invalid_input("the cloud has no points");
    if(given != nullptr && given->number_of_points != n)
      throw Invalid_input("the graph was made on " + std::to_string(given->number_of_points) + " points, the cloud has " +
                          std::to_string(n));
    // The power of two that brings the cloud's extent into [1, 2): the surface works on the
    // coordinates divided by it. The division is exact, and so is every comparison of
    // distances (the graph is the same), but the squares of the offsets that the kd-tree, the
    // edge lengths and the covariance take neither underflow on a tiny cloud (1e-200) nor overflow
    // on a huge one (1e160).
    double extent = 0;
    for(std::size_t k = 0; k < 3; ++k) {
      double lo = coordinates[k], hi = coordinates[k];
      for(std::size_t i = 1; i < n; ++i) {
        lo = (std::min)(lo, coordinates[3 * i + k]);
        hi = (std::max)(hi, coordinates[3 * i + k]);
      }
      extent = (std::max)(extent, hi - lo);
    }
    exponent_ = extent > 0 && std::isfinite(extent) ? std::ilogb(extent) : 0;
    for(double& c : coordinates) c = inner(c);
    bandwidth_ = inner(options_.bandwidth);
    if(options_.bandwidth > 0 && !(bandwidth_ > 0)) bandwidth_ = std::numeric_limits<double>::denorm_min();
    // The cloud in Hilbert order (manual, section "Accuracy and Speed"); rank_ maps the input indices to it.
    const std::vector<std::size_t> order = internal::hilbert_order(coordinates);
    rank_.assign(n, 0);
    std::vector<double> sorted(3 * n);
    for(std::size_t k = 0; k < n; ++k) {
      rank_[order[k]] = k;
      for(std::size_t j = 0; j < 3; ++j) sorted[3 * k + j] = coordinates[3 * order[k] + j];
    }
    std::vector<double>().swap(coordinates);
    Influence_graph graph;
    if(given == nullptr) {
      std::vector<Point_3> cloud;
      cloud.reserve(n);
      for(std::size_t i = 0; i < n; ++i) cloud.emplace_back(sorted[3 * i], sorted[3 * i + 1], sorted[3 * i + 2]);
      if(options_.prune_factor && !(*options_.prune_factor >= 0 && std::isfinite(*options_.prune_factor)))
        throw Invalid_input("the prune factor must be a finite number >= 0");
      const bool ellipsoidal = options_.graph == Surface_graph::ellipsoidal_sphere_of_influence;
      if(ellipsoidal && options_.prune_factor)
        graph = static_cast<Influence_graph&&>(
          make_ellipsoidal_sphere_of_influence_graph(cloud, options_.r, parameters::prune_factor(*options_.prune_factor)));
      else if(ellipsoidal)
        graph = static_cast<Influence_graph&&>(make_ellipsoidal_sphere_of_influence_graph(cloud, options_.r));
      else if(options_.prune_factor)
        graph = make_r_sphere_of_influence_graph(cloud, options_.r, parameters::prune_factor(*options_.prune_factor));
      else
        graph = make_r_sphere_of_influence_graph(cloud, options_.r);
    } else {
      graph = internal::relabeled(*given, rank_);
    }
    // a graph made on the given points has its radii in their units
    graph_ = internal::Cloud_graph(std::move(sorted), graph, given != nullptr ? exponent_ : 0);
    fits_ = internal::Point_fits(graph_);
    std::vector<internal::Point_kd_tree::Id> ids(n);
    for(std::size_t i = 0; i < n; ++i) ids[i] = internal::Point_kd_tree::Id(i);
    tree_ = std::make_unique<internal::Point_kd_tree>(3, graph_.coordinates(), ids);
    order_ = order;
    prepare_sampling();
    box_ = {{at(0)[0], at(0)[1], at(0)[2], at(0)[0], at(0)[1], at(0)[2]}};
    for(std::size_t i = 0; i < n; ++i)
      for(std::size_t k = 0; k < 3; ++k) {
        box_[k] = (std::min)(box_[k], at(i)[k]);
        box_[k + 3] = (std::max)(box_[k + 3], at(i)[k]);
      }
    for(double& b : box_) b = outer(b);
    const double widest = graph_.longest_edge() / double(options_.r);
    margin_ =
      outer(weight_.support(bandwidth_ > 0 ? bandwidth_ : weight_.bandwidth_for_support(options_.eta * widest)));
    if constexpr(!parameters::is_default_parameter<NP, CGAL::internal_np::normal_t>::value)
      take_normals(points, parameters::get_parameter(np, CGAL::internal_np::normal_map));
    else if(options_.orient_normals)
      orient_normals();
  }

  // The input index of cloud position v's group: its lowest.
  std::size_t input_index(std::size_t v) const
  {
    std::size_t lowest = order_[v];
    for(std::size_t member : graph_.members(graph_.representative(v))) lowest = (std::min)(lowest, order_[member]);
    return lowest;
  }

  // The surfel radius and, along the kd-tree's order of positions, the prefix sums that draw cloud
  // points at random from a box without enumerating it (manual, section "Intersection of Two
  // Clouds"): each distinct point that is not isolated counts once, or by its area pi rho^2 / r.
  void prepare_sampling()
  {
    const std::size_t n = size();
    site_prefix_.assign(n + 1, 0);
    area_prefix_.assign(n + 1, 0.0);
    double sum = 0;
    std::size_t sites = 0;
    for(std::size_t position = 0; position < n; ++position) {
      const std::size_t v = tree_->order()[position];
      const bool counted = graph_.representative(v) == v && !graph_.isolated(v);
      const double area = counted && graph_.has_radii() ? graph_.radius(v) * graph_.radius(v) : 0.0;
      site_prefix_[position + 1] = site_prefix_[position] + (counted ? 1 : 0);
      area_prefix_[position + 1] = area_prefix_[position] + area;
      if(counted && graph_.has_radii()) {
        sum += area;
        ++sites;
      }
    }
    surfel_radius_ = sites > 0 ? outer(std::sqrt(sum / double(sites) / double(options_.r)))
                               : std::numeric_limits<double>::quiet_NaN();
  }

  template <class K>
  friend class internal::Surface_intersection_access;

  // The unoriented normals of the points' planes (a point without a plane has none, zero, and gets
  // none), propagated along the graph.
  void orient_normals() { oriented_ = graph_.oriented_normals(fits_.normals()); }

  struct Location : internal::Geodesic_source
  {
    double radius = 0;           // r(x)
    double nearest_distance = 0; // |x - p1*|
  };

  // the point at position v of the cloud's order, in the input's units
  Point_3 point_at(std::size_t v) const { return Point_3(outer(at(v)[0]), outer(at(v)[1]), outer(at(v)[2])); }
  // the i-th point in the scaled coordinates
  const double* at(std::size_t i) const { return graph_.at(i); }
  // a coordinate or length in the scaled units, and back
  double inner(double v) const { return std::ldexp(v, -exponent_); }
  double outer(double v) const { return std::ldexp(v, exponent_); }

  static double squared_distance(const double* a, const double* b) { return internal::Cloud_graph::squared_distance(a, b); }

  // What a bisection found: the point, the evaluation there, and whether the bracket was narrowed
  // to the tolerance.
  struct Bisection
  {
    Point_3 point;
    Evaluation at;
    bool narrowed = false;
  };

  // Bisection of the segment [a, b], with f(a) of sign opposite to f(b), down to `tolerance` times the
  // sampling density (or to adjacent doubles), while `evaluations` (counted here) stays below
  // `budget`; it stops at a location that fits no plane and returns that one.
  Bisection bisect(const Point_3& a, double fa, const Point_3& b, double tolerance, std::size_t& evaluations,
                   std::size_t budget) const
  {
    Point_3 lo = a, hi = b;
    const bool lo_negative = fa < 0;
    const auto length = [](const Point_3& p, const Point_3& q) { // without overflow on huge clouds
      return std::hypot(CGAL::to_double(q.x() - p.x()), CGAL::to_double(q.y() - p.y()), CGAL::to_double(q.z() - p.z()));
    };
    Bisection result{CGAL::midpoint(lo, hi), Evaluation(), false};
    for(int i = 0; i < 200 && evaluations < budget; ++i) {
      result.point = CGAL::midpoint(lo, hi);
      result.at = evaluate(result.point);
      ++evaluations;
      if(result.at.fit != Surface_fit::plane) return result;
      // narrow enough, or as narrow as doubles allow
      if(length(lo, hi) <= tolerance * result.at.sampling_radius || result.point == lo || result.point == hi) {
        result.narrowed = true;
        return result;
      }
      ((result.at.raw_value < 0) == lo_negative ? lo : hi) = result.point;
    }
    return result;
  }

  template <class PointRange, class NormalMap>
  void take_normals(const PointRange& points, const NormalMap& normal_map)
  {
    // A group of coincident points is read through its representative, which takes the normal of
    // the group's first point in the input (the surface's own order would pick an arbitrary one).
    oriented_.assign(3 * size(), 0.0);
    std::vector<char> given(size(), 0);
    std::size_t i = 0;
    for(const auto& value : points) {
      const auto& v = get(normal_map, value);
      const std::optional<std::array<double, 3>> unit =
        internal::unit_vector(CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z()));
      if(!unit)
        throw Invalid_input("the normal of the " + internal::ordinal(i + 1) + " point is zero or not finite", i);
      const std::size_t r = graph_.representative(rank_[i]);
      if(!given[r]) {
        given[r] = 1;
        for(std::size_t k = 0; k < 3; ++k) oriented_[3 * r + k] = (*unit)[k];
      }
      ++i;
    }
  }

  struct Nearest
  {
    std::size_t index = 0; // the representative of the nearest cloud point
    double distance = 0;   // how far it is, in the scaled units
  };

  // x in the scaled units
  std::array<double, 3> scaled(const Point_3& x) const
  {
    return {{inner(CGAL::to_double(x.x())), inner(CGAL::to_double(x.y())), inner(CGAL::to_double(x.z()))}};
  }

  Nearest nearest(const std::array<double, 3>& q) const
  {
    double best = std::numeric_limits<double>::infinity();
    std::size_t nearest = 0;
    tree_->nearest_first(
      q.data(),
      [&](const double* lo, const double* hi) {
        double d2 = 0;
        for(int k = 0; k < 3; ++k) {
          const double t = q[std::size_t(k)] < lo[k] ? lo[k] - q[std::size_t(k)]
                                                      : (q[std::size_t(k)] > hi[k] ? q[std::size_t(k)] - hi[k] : 0.0);
          d2 += t * t;
        }
        return d2 > best;
      },
      [&](std::size_t begin, std::size_t end) {
        for(std::size_t i = begin; i < end; ++i) {
          const double d2 = squared_distance(q.data(), tree_->point(i));
          if(d2 < best) {
            best = d2;
            nearest = tree_->order()[i];
          }
        }
      });
    return Nearest{graph_.representative(nearest), std::sqrt(best)};
  }

  // p1*, the anchor (the foot of q on p1*'s plane if `anchored`, else q), the closest point p^ to
  // the anchor on the edges at p1*, p2* and r(x) (manual, section "What the Graph Does").
  Location locate(const std::array<double, 3>& q, bool anchored) const
  {
    const Nearest near = nearest(q);
    Location loc;
    loc.first = loc.second = near.index;
    loc.nearest_distance = near.distance;
    if(anchored)
      fits_.foot(loc.first, at(loc.first), q.data(), loc.anchor);
    else
      for(std::size_t k = 0; k < 3; ++k) loc.anchor[k] = q[k];
    const double* x = loc.anchor;
    const double* p = at(loc.first);
    double best_on_edge = std::numeric_limits<double>::infinity();
    for(std::size_t k = graph_.edges_begin(loc.first); k < graph_.edges_end(loc.first); ++k) {
      const double* r = at(graph_.neighbor(k));
      const double e[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
      const double len2 = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
      double t = ((x[0] - p[0]) * e[0] + (x[1] - p[1]) * e[1] + (x[2] - p[2]) * e[2]) / len2;
      t = (std::max)(0.0, (std::min)(1.0, t));
      const double h[3] = {p[0] + t * e[0], p[1] + t * e[1], p[2] + t * e[2]};
      const double d2 = squared_distance(x, h);
      if(d2 < best_on_edge) {
        best_on_edge = d2;
        loc.second = graph_.neighbor(k);
        loc.along = t;
      }
    }
    const double r = double(options_.r);
    loc.radius = loc.second == loc.first
                   ? graph_.longest_edge(loc.first) / r
                   : ((1 - loc.along) * graph_.longest_edge(loc.first) + loc.along * graph_.longest_edge(loc.second)) / r;
    if(!(loc.radius > 0)) loc.radius = near.distance + std::numeric_limits<double>::min(); // isolated point
    return loc;
  }

  Point_set_surface_options options_;
  Surface_weight weight_;
  internal::Cloud_graph graph_;  // the cloud in Hilbert order (see initialize()) and its r-SIG
  internal::Point_fits fits_;    // the plane of each point's graph neighbourhood
  std::vector<std::size_t> rank_; // rank_[i]: the position of input point i in that order
  std::vector<std::size_t> order_; // its inverse: the input index of the point at each position
  std::unique_ptr<internal::Point_kd_tree> tree_;
  int exponent_ = 0;             // the cloud's coordinates are divided by 2^exponent_ (see initialize())
  double bandwidth_ = 0;         // the fixed bandwidth in those units, 0 if automatic
  std::array<double, 6> box_{};  // the cloud's bounding box: minima, then maxima
  double margin_ = 0;            // how far beyond the box f is followed: the largest support
  std::vector<double> oriented_; // 3 per point: the oriented normals (of representatives), empty if not oriented
  double surfel_radius_ = 0;     // see surfel_radius()
  std::vector<std::uint32_t> site_prefix_; // by kd-tree position: distinct points not isolated before it
  std::vector<double> area_prefix_;        // by kd-tree position: the sum of their rho^2 (scaled units)
};

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_POINT_SET_SURFACE_3_H
