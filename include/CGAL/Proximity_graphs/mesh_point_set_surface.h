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

#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/facets_in_complex_3_to_triangle_mesh.h>
#include <CGAL/make_mesh_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {

/*!
\ingroup PkgProximityGraphsRef
Options of `mesh_point_set_surface()`. The sizes are lengths; 0 chooses them from the median
sampling density s of the cloud (the median over its points of `Point_set_surface_3::sampling_radius()`).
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

/*!
\ingroup PkgProximityGraphsRef

meshes the zero set of `surface` with \cgal's 3D mesh generator (an implicit domain, surface facets
only) and writes it into `mesh`, which is cleared first. The inside of the domain is where
\f$ f > 0 \f$ (the side away from the oriented normals) and no boundary detection puts the location
outside the surface; a closed, well-sampled cloud gives a closed surface. The bounding sphere
encloses the cloud's bounding box widened by its sampling density.

\tparam Kernel the kernel of the surface, an exact-predicates kernel with `double` coordinates
\tparam TriangleMesh a model of `MutableFaceGraph`, for instance `CGAL::Surface_mesh<Kernel::Point_3>`

\throws Invalid_input if the normals of `surface` are not oriented (`orient_normals` off and no normal
        map) or an option is out of range
*/
template <class Kernel, class TriangleMesh>
void mesh_point_set_surface(const Point_set_surface_3<Kernel>& surface, TriangleMesh& mesh,
                            const Surface_meshing_options& options = {})
{
  typedef typename Kernel::FT FT;
  typedef typename Kernel::Point_3 Point_3;
  typedef CGAL::Labeled_mesh_domain_3<Kernel> Mesh_domain;
  typedef typename CGAL::Mesh_triangulation_3<Mesh_domain, CGAL::Default, CGAL::Sequential_tag>::type Triangulation;
  typedef CGAL::Mesh_complex_3_in_triangulation_3<Triangulation> Complex;
  typedef CGAL::Mesh_criteria_3<Triangulation> Criteria;

  if(!surface.has_oriented_normals())
    throw Invalid_input("meshing needs oriented normals: keep orient_normals on or give a normal map");
  for(double v : {options.facet_size, options.facet_distance})
    if(!(v >= 0) || !std::isfinite(v)) throw Invalid_input("facet sizes must be 0 (automatic) or positive numbers");
  if(!(options.facet_angle > 0 && options.facet_angle <= 30))
    throw Invalid_input("the facet angle must be in (0, 30] degrees");
  if(!(options.relative_error > 0 && options.relative_error < 1))
    throw Invalid_input("the relative error must be in (0, 1)");

  std::vector<double> spacing(surface.size());
  for(std::size_t i = 0; i < surface.size(); ++i) spacing[i] = surface.sampling_radius(i);
  std::nth_element(spacing.begin(), spacing.begin() + std::ptrdiff_t(spacing.size() / 2), spacing.end());
  const double s = spacing[spacing.size() / 2];
  const double facet_size = options.facet_size > 0 ? options.facet_size : 2 * s;
  const double facet_distance = options.facet_distance > 0 ? options.facet_distance : 0.5 * s;

  const CGAL::Bbox_3 box = surface.bbox();
  const Point_3 centre((box.xmin() + box.xmax()) / 2, (box.ymin() + box.ymax()) / 2, (box.zmin() + box.zmax()) / 2);
  const double half_diagonal = 0.5 * std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                               CGAL::square(box.zmax() - box.zmin()));
  const double radius = half_diagonal + 4 * s;

  // The mesher wants a function negative inside; outside a detected boundary counts as outside.
  const auto inside_negative = [&surface](const Point_3& x) -> FT {
    const auto e = surface.evaluate(x);
    return e.inside ? FT(-e.raw_value) : FT(1);
  };
  CGAL::Random random(options.seed);
  const Mesh_domain domain = Mesh_domain::create_implicit_mesh_domain(
    inside_negative, typename Kernel::Sphere_3(centre, FT(radius * radius)),
    CGAL::parameters::relative_error_bound = FT(options.relative_error), CGAL::parameters::p_rng = &random);
  const Criteria criteria(CGAL::parameters::facet_angle = FT(options.facet_angle),
                          CGAL::parameters::facet_size = FT(facet_size),
                          CGAL::parameters::facet_distance = FT(facet_distance));
  // Cells are not refined, perturbed or exuded: only the surface facets are wanted.
  const Complex complex = CGAL::make_mesh_3<Complex>(domain, criteria, CGAL::parameters::no_perturb(),
                                                     CGAL::parameters::no_exude(), CGAL::parameters::manifold());
  clear(mesh);
  CGAL::facets_in_complex_3_to_triangle_mesh(complex, mesh);
}

} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_MESH_POINT_SET_SURFACE_H
