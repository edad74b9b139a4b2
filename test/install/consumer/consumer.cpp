// Uses the installed package: the Gabriel graph of a square with its centre is the four spokes
// plus the four sides (the centre lies on each diagonal's ball, strictly inside it).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/gabriel_graph.h>

#include <iostream>
#include <vector>

int main()
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_2 Point;
  const std::vector<Point> points = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};
  const auto graph = CGAL::Proximity_graphs::make_gabriel_graph(points);
  const std::vector<CGAL::Proximity_graphs::Edge> expected = {{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 3}, {2, 4}, {3, 4}};
  if(graph.edges != expected) {
    std::cerr << "unexpected Gabriel graph\n";
    return 1;
  }
  std::cout << "consumer: ok\n";
  return 0;
}
