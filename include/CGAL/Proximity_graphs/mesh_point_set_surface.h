// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_MESH_POINT_SET_SURFACE_H
#define CGAL_PROXIMITY_GRAPHS_MESH_POINT_SET_SURFACE_H

#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/parameters.h>

#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/Mesh_error_code.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef
Options of `mesh_point_set_surface()`. The sizes are lengths; 0 chooses them from the median
sampling density s of the cloud (the median of `Point_set_surface_3::sampling_radius()` over its
points that are not isolated).
*/
struct Surface_meshing_options
{
  /// the largest radius of a facet's surface Delaunay ball (0: 2s)
  double facet_size = 0;
  /// the largest distance between a facet's circumcentre and the surface (0: s / 2)
  double facet_distance = 0;
  /// the smallest angle of a facet, in degrees (at most 30 for the refinement to end)
  double facet_angle = 25;
  /// how precisely the intersections of segments with the zero set are found, relative to the size of the cloud
  double relative_error = 1e-5;
  /// the seed of the random rays that find the first points of the surface
  unsigned int seed = 0;
};

namespace internal_np {
enum maximum_number_of_vertices_t { maximum_number_of_vertices };
} // namespace internal_np

namespace internal {

// Numbers in the messages of the mesher: six significant digits, counts three.
inline std::string number_text(double v, int digits = 6)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

inline std::string count_text(double v) { return number_text(v, 3); }

template <class Point_3>
std::string point_text(const Point_3& p)
{
  return number_text(CGAL::to_double(p.x())) + " " + number_text(CGAL::to_double(p.y())) + " " +
         number_text(CGAL::to_double(p.z()));
}

} // namespace internal

namespace parameters {

/*!
\ingroup PkgProximityGraphsRef
The largest number of vertices that `mesh_point_set_surface()` may create: the mesher stops when it
reaches it and the function throws `Invalid_input` instead of returning a mesh that does not meet
its criteria. At least 4. Default: \f$ 10^7 \f$.
*/
inline Named_parameters<std::size_t, internal_np::maximum_number_of_vertices_t>
maximum_number_of_vertices(std::size_t n)
{
  return Named_parameters<std::size_t, internal_np::maximum_number_of_vertices_t>(n);
}

} // namespace parameters

/*!
\ingroup PkgProximityGraphsRef

meshes the zero set of `surface` with \cgal's 3D mesh generator (an implicit domain, surface facets
only) and writes it into `mesh`, which is cleared first. The inside of the domain is where
\f$ f > 0 \f$ (the side away from the oriented normals) and no boundary detection puts the location
outside the surface; a closed, well-sampled cloud gives a closed surface. The bounding sphere
encloses the bounding box of the cloud points that are not isolated (`Point_set_surface_3::is_isolated()`:
far outliers do not enlarge the domain), widened by four times the sampling density.

Two checks come before the mesher runs, because it would not end otherwise:
- **Closed surface.** The inside must not reach the bounding sphere. It does when the cloud is open
  (a patch, a hemisphere): the zero set continues past the rim, the inside on one side of it runs out
  of the domain, and the mesher refines the cut without end; it does too when given normals point
  inwards. f is evaluated at 4096 points spread evenly over the bounding sphere; one inside
  location refuses the cloud. (An opening so narrow that none of them falls in its continuation is
  caught by the next bound.)
- **Size.** A facet's surface Delaunay ball has a radius of at most `facet_size`, so a facet covers
  at most \f$ (3\sqrt{3}/4)\, s_f^2 \f$ of the surface and a closed mesh of area A has at least about
  \f$ A / (2.6\, s_f^2) \f$ vertices; with A estimated by `Point_set_surface_3::sampled_area()`, a
  bound already exceeded by that estimate is refused at once. Any other growth (a tiny
  `facet_distance`, an uneven zero set) is stopped by the mesher itself when it reaches the bound, so
  that memory stays bounded whatever the criteria.

\tparam Kernel the kernel of the surface, an exact-predicates kernel with `double` coordinates
\tparam TriangleMesh a model of `MutableFaceGraph`, for instance `CGAL::Surface_mesh<Kernel::Point_3>`
\param surface the surface to mesh
\param mesh receives the mesh
\param options the mesh criteria
\param np optional named parameters among:
\cgalNamedParamsBegin
  \cgalParamNBegin{maximum_number_of_vertices}
    \cgalParamDescription{the largest number of vertices of the mesh (see `parameters::maximum_number_of_vertices()`)}
    \cgalParamType{`std::size_t`}
    \cgalParamDefault{\f$ 10^7 \f$}
  \cgalParamNEnd
\cgalNamedParamsEnd

\throws Invalid_input if the normals of `surface` are not oriented (`orient_normals` off and no normal
        map), every cloud point is isolated, an option is out of range, the surface is not closed,
        or the mesh would exceed the largest number of vertices
*/
template <class Kernel, class TriangleMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
void mesh_point_set_surface(const Point_set_surface_3<Kernel>& surface, TriangleMesh& mesh,
                            const Surface_meshing_options& options = {},
                            const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename Kernel::FT FT;
  typedef typename Kernel::Point_3 Point_3;
  typedef CGAL::Labeled_mesh_domain_3<Kernel> Mesh_domain;
  typedef typename CGAL::Mesh_triangulation_3<Mesh_domain, CGAL::Default, CGAL::Sequential_tag>::type Triangulation;
  typedef CGAL::Mesh_complex_3_in_triangulation_3<Triangulation> Complex;
  typedef CGAL::Mesh_criteria_3<Triangulation> Criteria;

  const std::size_t max_vertices = CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, internal_np::maximum_number_of_vertices), std::size_t(10000000));
  if(!surface.has_oriented_normals())
    throw Invalid_input("meshing needs oriented normals: keep orient_normals on or give a normal map");
  for(double v : {options.facet_size, options.facet_distance})
    if(!(v >= 0) || !std::isfinite(v)) throw Invalid_input("facet sizes must be 0 (automatic) or positive numbers");
  if(!(options.facet_angle > 0 && options.facet_angle <= 30))
    throw Invalid_input("the facet angle must be in (0, 30] degrees");
  if(!(options.relative_error > 0 && options.relative_error < 1))
    throw Invalid_input("the relative error must be in (0, 1)");
  // (0 would mean no bound to the mesher)
  if(max_vertices < 4) throw Invalid_input("the largest number of vertices must be at least 4");

  // The sampling density and the box of the points that carry the surface: isolated points have
  // neither.
  std::vector<double> spacing;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for(std::size_t i = 0; i < surface.size(); ++i) {
    if(surface.is_isolated(i)) continue;
    const Point_3 p = surface.point(i);
    for(int k = 0; k < 3; ++k) {
      const double c = CGAL::to_double(p[k]);
      lo[k] = spacing.empty() ? c : (std::min)(lo[k], c);
      hi[k] = spacing.empty() ? c : (std::max)(hi[k], c);
    }
    spacing.push_back(surface.sampling_radius(i));
  }
  if(spacing.empty()) throw Invalid_input("every cloud point is isolated: there is no surface to mesh");
  std::nth_element(spacing.begin(), spacing.begin() + std::ptrdiff_t(spacing.size() / 2), spacing.end());
  const double s = spacing[spacing.size() / 2];
  const double facet_size = options.facet_size > 0 ? options.facet_size : 2 * s;
  const double facet_distance = options.facet_distance > 0 ? options.facet_distance : 0.5 * s;

  const double centre[3] = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  const double half_diagonal =
    0.5 * std::sqrt(CGAL::square(hi[0] - lo[0]) + CGAL::square(hi[1] - lo[1]) + CGAL::square(hi[2] - lo[2]));
  const double radius = half_diagonal + 4 * s;

  // The mesher wants a function negative inside; outside a detected boundary counts as outside,
  // and so do locations where f is not defined (no plane and no oriented normal).
  const auto inside_negative = [&surface](const Point_3& x) -> FT {
    const auto e = surface.evaluate(x);
    return e.inside && !std::isnan(e.raw_value) ? FT(-e.raw_value) : FT(1);
  };

  // Closed: no inside location on the bounding sphere (a Fibonacci spiral of points over it).
  const std::size_t probes = 4096;
  for(std::size_t i = 0; i < probes; ++i) {
    const double z = 1 - (2 * double(i) + 1) / double(probes), rho = std::sqrt(1 - z * z);
    const double angle = 2.399963229728653 * double(i); // the golden angle
    const Point_3 x(centre[0] + radius * rho * std::cos(angle), centre[1] + radius * rho * std::sin(angle),
                    centre[2] + radius * z);
    if(inside_negative(x) < 0)
      throw Invalid_input("the cloud is not closed (or its normals point inwards): the inside of its surface reaches "
                          "the bounding sphere of the mesh domain (at " + internal::point_text(x) + "); only a closed "
                          "cloud with outward normals bounds a volume to mesh (an open one, such as a patch or a "
                          "hemisphere, does not)");
  }

  // The size: a lower estimate of the number of vertices from the facet size and the area.
  const double area = surface.sampled_area();
  const double estimate = area / (2 * 1.299038105676658 * facet_size * facet_size);
  if(estimate > double(max_vertices))
    throw Invalid_input("the mesh would have about " + internal::count_text(estimate) + " vertices or more (facet size " +
                        internal::number_text(facet_size) + " over an area of about " + internal::number_text(area) +
                        "), more than the largest number of vertices allowed, " + std::to_string(max_vertices));

  CGAL::Random random(options.seed);
  const Mesh_domain domain = Mesh_domain::create_implicit_mesh_domain(
    inside_negative, typename Kernel::Sphere_3(Point_3(centre[0], centre[1], centre[2]), FT(radius * radius)),
    CGAL::parameters::relative_error_bound = FT(options.relative_error), CGAL::parameters::p_rng = &random);
  const Criteria criteria(CGAL::parameters::facet_angle = FT(options.facet_angle),
                          CGAL::parameters::facet_size = FT(facet_size),
                          CGAL::parameters::facet_distance = FT(facet_distance));
  // Cells are not refined, perturbed or exuded: only the surface facets are wanted. The mesher
  // stops at the bound and reports it in `code`.
  CGAL::Mesh_error_code code = CGAL::CGAL_MESH_3_NO_ERROR;
  const Complex complex = CGAL::make_mesh_3<Complex>(
    domain, criteria, CGAL::parameters::no_perturb(), CGAL::parameters::no_exude(), CGAL::parameters::manifold(),
    CGAL::parameters::mesh_3_options(CGAL::parameters::maximal_number_of_vertices = max_vertices,
                                     CGAL::parameters::pointer_to_error_code = &code));
  if(code == CGAL::CGAL_MESH_3_MAXIMAL_NUMBER_OF_VERTICES_REACHED)
    throw Invalid_input("the mesher reached the largest number of vertices allowed, " + std::to_string(max_vertices) +
                        ", before the facets met the criteria (facet size " + internal::number_text(facet_size) +
                        ", facet distance " + internal::number_text(facet_distance) + ")");
  clear(mesh);
  CGAL::facets_in_complex_3_to_triangle_mesh(complex, mesh);
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_MESH_POINT_SET_SURFACE_H
