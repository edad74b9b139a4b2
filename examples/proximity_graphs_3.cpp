// All graphs of the package on a 3D point set, with their sizes and the inclusion chain
// MST ⊆ RNG ⊆ Gabriel ⊆ Delaunay graph checked. Reads `x y z` lines from a file if one is given.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/proximity_graphs.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

int main(int argc, char** argv)
{
  std::vector<K::Point_3> points;
  if(argc > 1) {
    std::ifstream in(std::string(argv[1]) + "/linked_rings_3d.txt");
    std::string line;
    while(std::getline(in, line)) {
      if(line.empty() || line[0] == '#') continue;
      double x, y, z;
      if(std::sscanf(line.c_str(), "%lf %lf %lf", &x, &y, &z) == 3) points.emplace_back(x, y, z);
    }
  }
  if(points.empty()) { // no data: random points in a cube
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    for(int i = 0; i < 2000; ++i) points.emplace_back(u(rng), u(rng), u(rng));
  }

  const PG::Edge_list dg = PG::make_delaunay_graph(points);
  const PG::Edge_list gg = PG::make_gabriel_graph(points);
  const PG::Edge_list rng = PG::make_relative_neighborhood_graph(points);
  const PG::Edge_list mst = PG::make_euclidean_minimum_spanning_tree<CGAL::Parallel_if_available_tag>(points);

  std::cout << points.size() << " points\n"
            << "Delaunay graph:      " << dg.edges.size() << " edges\n"
            << "Gabriel graph:       " << gg.edges.size() << " edges\n"
            << "relative neighbours: " << rng.edges.size() << " edges\n"
            << "minimum spanning tree: " << mst.edges.size() << " edges\n";

  auto subgraph = [](const PG::Edge_list& a, const PG::Edge_list& b) { // edges are sorted
    return std::includes(b.edges.begin(), b.edges.end(), a.edges.begin(), a.edges.end());
  };
  const bool chain = subgraph(mst, rng) && subgraph(rng, gg) && subgraph(gg, dg);
  std::cout << "inclusion chain holds: " << (chain ? "yes" : "NO") << '\n';
  return chain ? 0 : 1;
}
