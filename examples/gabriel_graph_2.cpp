// Gabriel graph of a small 2D point set, with both neighbourhood policies, printed as index pairs.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/gabriel_graph.h>

#include <iostream>
#include <iterator>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

int main()
{
  // A unit square and a point below it: the square's diagonals have the other two corners on
  // their diametral circle, so they are open-Gabriel edges but not closed-Gabriel edges.
  const std::vector<K::Point_2> points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, -2}};

  std::vector<PG::Edge> open_edges, closed_edges;
  PG::gabriel_graph(points, std::back_inserter(open_edges));
  PG::gabriel_graph(points, std::back_inserter(closed_edges),
                    PG::parameters::neighborhood(PG::Neighborhood::closed));

  std::cout << "open Gabriel graph:";
  for(const PG::Edge& e : open_edges) std::cout << ' ' << e.first << '-' << e.second;
  std::cout << "\nclosed Gabriel graph:";
  for(const PG::Edge& e : closed_edges) std::cout << ' ' << e.first << '-' << e.second;
  std::cout << '\n';

  // the two diagonals 0-2 and 1-3 make the difference
  return (open_edges.size() == closed_edges.size() + 2) ? 0 : 1;
}
