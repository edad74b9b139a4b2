// The surface of a scanned point cloud: the bundled kitten scan with its normals, f at a few
// locations, a noisy copy of the scan projected back onto the surface, a ray shot at it, and its
// zero set meshed to an OFF file (kitten_surface.off, or the file given as the second argument).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/mesh_point_set_surface.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef std::pair<Point_3, Vector_3> Point_with_normal;

int main(int argc, char** argv)
{
  const std::string data = argc > 1 ? argv[1] : "data";
  std::ifstream in(data + "/scans/kitten.xyz");
  std::vector<Point_with_normal> scan;
  for(double x, y, z, nx, ny, nz; in >> x >> y >> z >> nx >> ny >> nz;) scan.push_back({Point_3(x, y, z), Vector_3(nx, ny, nz)});
  if(scan.empty()) {
    std::cerr << "cannot read " << data << "/scans/kitten.xyz\n";
    return 1;
  }

  // Geodesic weights over the 3-SIG, automatic bandwidth; the scan's normals give the sign of f.
  // A closed scan needs no boundary detection.
  PG::Point_set_surface_options options;
  options.detect_boundary = false;
  const PG::Point_set_surface_3<K> surface(
    scan, options,
    CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
      .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));

  // f is about the signed distance near the surface: positive inside, negative outside.
  const Point_with_normal& p = scan[100];
  for(double offset : {-0.01, 0.0, 0.01}) {
    const auto e = surface.evaluate(p.first + offset * p.second);
    std::cout << "f at " << offset << " along the normal: " << e.value << " (" << e.support << " points weighted)\n";
  }

  // Noise of about a third of the spacing, then projection back onto the surface.
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 0.3 * surface.sampling_radius(0));
  double moved = 0, residual = 0;
  std::size_t projected = 0;
  for(std::size_t i = 0; i < scan.size(); i += 10) {
    const Point_3 noisy = scan[i].first + Vector_3(noise(rng), noise(rng), noise(rng));
    if(const std::optional<Point_3> q = surface.project(noisy)) {
      ++projected;
      moved += std::sqrt(CGAL::squared_distance(noisy, *q));
      residual += std::abs(surface(*q));
    }
  }
  std::cout << projected << " of " << (scan.size() + 9) / 10 << " noisy points projected, moved "
            << moved / double(projected) << " on average, |f| after " << residual / double(projected) << "\n";

  // A ray along -z through the middle of the scan's box, from beyond it: the kitten's front.
  const CGAL::Bbox_3 box = surface.bbox();
  const Point_3 above((box.xmin() + box.xmax()) / 2, (box.ymin() + box.ymax()) / 2, box.zmax() + 1);
  const std::optional<Point_3> hit = surface.intersect(K::Ray_3(above, Vector_3(0, 0, -1)));
  if(hit) std::cout << "the ray along -z meets the surface at " << *hit << "\n";

  // The zero set as a triangle mesh.
  CGAL::Surface_mesh<Point_3> mesh;
  PG::mesh_point_set_surface(surface, mesh);
  const std::string output = argc > 2 ? argv[2] : "kitten_surface.off";
  if(!CGAL::IO::write_polygon_mesh(output, mesh, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << output << "\n";
    return 1;
  }
  std::cout << "mesh of " << num_vertices(mesh) << " vertices and " << num_faces(mesh) << " triangles"
            << (CGAL::is_closed(mesh) ? ", closed" : "") << ", written to " << output << "\n";
  // The example checks itself: all noisy points projected, a hit, a closed mesh.
  return projected == (scan.size() + 9) / 10 && hit && CGAL::is_closed(mesh) ? 0 : 1;
}
