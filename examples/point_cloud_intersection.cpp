// Where two scans intersect: the bundled kitten scan against a copy of itself turned by 30 degrees
// about the vertical axis and shifted, by the transformation parameter (the copy's surface is the
// kitten's, nothing is rebuilt). Prints whether they intersect, how many approximate and precise
// points were found and how far the precise ones are from both surfaces, the polylines through
// them, and that a copy moved far away is reported as disjoint without any evaluation. With a second
// argument, a folder, it writes there what the figure of the manual draws (doc/fig/render_intersection.py):
// the two clouds (kitten_a.xyz, kitten_b.xyz), the points (kitten_points.txt: x y z kind f_a f_b) and
// the polylines (kitten_lines.txt, CGAL's text format).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/point_cloud_intersection.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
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
  PG::Point_set_surface_options options;
  options.prune_factor = 1; // keep the pruned edges as virtual ones: paths may bridge small holes
  const PG::Point_set_surface_3<K> kitten(
    scan, options,
    CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
      .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));

  const double angle = 3.141592653589793 / 6;
  const CGAL::Aff_transformation_3<K> pose(std::cos(angle), -std::sin(angle), 0, 0.05, std::sin(angle), std::cos(angle), 0, 0,
                                           0, 0, 1, 0.02);
  const bool touch = PG::do_point_clouds_intersect(kitten, kitten, PG::parameters::transformation(pose));
  std::cout << "the kitten and its turned copy " << (touch ? "intersect" : "do not intersect") << "\n";

  const double precision = 1e-3;
  std::vector<PG::Intersection_point<K>> points;
  std::vector<std::vector<Point_3>> polylines;
  PG::Intersection_statistics statistics;
  PG::Point_cloud_intersection_status status;
  PG::point_cloud_intersection<CGAL::Parallel_tag>(
    kitten, kitten, std::back_inserter(points),
    PG::parameters::precision(precision)
      .refinement(PG::Intersection_refinement::newton)
      .polylines_output(std::back_inserter(polylines))
      .statistics(statistics)
      .status(status)
      .transformation(pose));
  double worst = 0;
  for(const PG::Intersection_point<K>& p : points)
    if(p.kind == PG::Intersection_point_kind::precise)
      worst = (std::max)({worst, std::abs(p.value_a), std::abs(p.value_b)});
  std::cout << PG::point_cloud_intersection_status_name(status) << ": " << statistics.approximate_points
            << " approximate points, " << statistics.precise_points << " precise ones (largest |f| " << worst << " <= "
            << precision << "), " << polylines.size() << " polylines, " << statistics.evaluations_b
            << " evaluations of the copy's surface\n";

  if(argc > 2) {
    const std::string folder = argv[2];
    std::ofstream a(folder + "/kitten_a.xyz"), b(folder + "/kitten_b.xyz"), p(folder + "/kitten_points.txt"),
      l(folder + "/kitten_lines.txt");
    for(std::ostream* o : {static_cast<std::ostream*>(&a), static_cast<std::ostream*>(&b), static_cast<std::ostream*>(&p),
                           static_cast<std::ostream*>(&l)})
      o->precision(9);
    for(const Point_with_normal& s : scan) {
      a << s.first << '\n';
      b << pose.transform(s.first) << '\n';
    }
    for(const PG::Intersection_point<K>& q : points)
      p << q.point << ' ' << (q.kind == PG::Intersection_point_kind::precise ? "precise" : "approximate") << ' ' << q.value_a
        << ' ' << q.value_b << '\n';
    for(const std::vector<Point_3>& line : polylines) {
      l << line.size();
      for(const Point_3& q : line) l << ' ' << q;
      l << '\n';
    }
  }

  const CGAL::Aff_transformation_3<K> far(CGAL::TRANSLATION, Vector_3(10, 0, 0));
  PG::point_cloud_intersection(kitten, kitten, std::back_inserter(points),
                               PG::parameters::status(status).statistics(statistics).transformation(far));
  std::cout << "moved far away: " << PG::point_cloud_intersection_status_name(status) << ", "
            << statistics.evaluations_b << " evaluations\n";
  const bool ok = touch && statistics.evaluations_b == 0 && status == PG::Point_cloud_intersection_status::disjoint_boxes &&
                  worst <= precision && !polylines.empty();
  return ok ? 0 : 1;
}
