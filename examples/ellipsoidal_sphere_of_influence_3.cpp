// Two noisy parallel sheets two spacings apart: the r-sphere-of-influence graph joins them, the
// ellipsoidal one, whose ellipsoids are flattened across each sheet, much less. Prints the edges
// between the sheets of both, one point's ellipsoid, and builds a surface on the ellipsoidal graph.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/proximity_graphs.h>

#include <cmath>
#include <cstddef>
#include <iostream>
#include <random>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

// the edges whose ends lie on different sheets (even indices on the lower one)
template <class Graph>
std::size_t edges_between_sheets(const Graph& g)
{
  std::size_t n = 0;
  for(const PG::Edge& e : g.real_edges()) n += (e.first % 2) != (e.second % 2);
  return n;
}

int main()
{
  // 20000 points, density 1 per unit area on each sheet (spacing 1), noise 0.1 across.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> along(0, 100);
  std::normal_distribution<double> noise(0, 0.1);
  std::vector<K::Point_3> points;
  for(int i = 0; i < 20000; ++i) points.emplace_back(along(rng), along(rng), (i % 2) * 2.0 + noise(rng));

  const PG::Influence_graph spheres = PG::make_r_sphere_of_influence_graph(points, 3);
  const PG::Ellipsoidal_influence_graph ellipsoids = PG::make_ellipsoidal_sphere_of_influence_graph(points, 3);
  const std::size_t across_spheres = edges_between_sheets(spheres), across_ellipsoids = edges_between_sheets(ellipsoids);
  std::cout << "3-SIG: " << spheres.edges.size() << " edges, " << across_spheres << " between the sheets\n"
            << "ellipsoidal 3-SIG: " << ellipsoids.edges.size() << " edges, " << across_ellipsoids
            << " between the sheets\n";

  // The ellipsoid of point 0: the shortest semi-axis is across the sheet (direction near z).
  const double* a = ellipsoids.semi_axes_of(0);
  const double* e = ellipsoids.axes_of(0);
  std::cout << "point 0: radius of influence " << ellipsoids.radius[0] << ", semi-axes " << a[0] << ' ' << a[1] << ' '
            << a[2] << ", shortest along (" << e[0] << ", " << e[1] << ", " << e[2] << ")\n";

  // A surface on the ellipsoidal graph: f at a point between the sheets, near the lower one.
  PG::Point_set_surface_options options;
  options.graph = PG::Surface_graph::ellipsoidal_sphere_of_influence;
  const PG::Point_set_surface_3<K> surface(points, options);
  std::cout << "f(50, 50, 0.3) = " << surface(K::Point_3(50, 50, 0.3)) << '\n';

  const bool separated = 10 * across_ellipsoids <= across_spheres && std::abs(e[2]) > 0.9;
  return separated ? 0 : 1;
}
