// Checking a Gabriel graph computed elsewhere: the usual Delaunay filter (keep the triangulation
// edges whose diametral ball is empty) on a 4 x 4 grid, verified against the open and the closed
// Gabriel graph, each difference with its certificate.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/delaunay_triangulation_edges.h>
#include <CGAL/Proximity_graphs/verify_graph.h>

#include <iostream>
#include <iterator>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

int main()
{
  std::vector<K::Point_2> points;
  for(int x = 0; x < 4; ++x)
    for(int y = 0; y < 4; ++y) points.emplace_back(x, y);

  // On a grid every triangulation edge has an empty open diametral ball, so the filter keeps them
  // all: one diagonal of each unit square.
  const std::vector<PG::Edge> candidate = PG::make_delaunay_triangulation_edges(points).edges;

  PG::Graph_arguments<double> open, closed;
  closed.neighborhood = PG::Neighborhood::closed;
  std::vector<PG::Edge_report> missing, extra;
  const PG::Verification_summary a =
    PG::verify_graph(PG::Graph_kind::gabriel, points, open, candidate, std::back_inserter(missing));
  const PG::Verification_summary b =
    PG::verify_graph(PG::Graph_kind::gabriel, points, closed, candidate, std::back_inserter(extra));

  std::cout << "open Gabriel graph: " << a.true_edges << " edges, the candidate " << a.candidate_edges << ", "
            << a.missing << " missing, " << a.extra << " extra\n";
  for(const PG::Edge_report& r : missing) std::cout << "  missing " << r.i << " " << r.j << "\n";
  std::cout << "closed Gabriel graph: " << b.true_edges << " edges, " << b.missing << " missing, " << b.extra
            << " extra\n";
  for(const PG::Edge_report& r : extra)
    std::cout << "  extra " << r.i << " " << r.j << ": site " << r.witnesses[0] << " on its diametral circle\n";

  // The other diagonals are what the triangulation lost; the candidate's diagonals are what the
  // closed policy excludes, each because of a corner of the square on the circle.
  const bool as_expected = a.missing == 9 && a.extra == 0 && b.extra == 9 && b.missing == 0;
  for(const PG::Edge_report& r : extra)
    if(r.reason != PG::Edge_reason::site_on_boundary) return 1;
  return as_expected ? 0 : 1;
}
