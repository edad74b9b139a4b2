// The β-skeleton family: the number of edges falls as β grows, from the Gabriel graph (β = 1)
// through the relative neighbourhood graph (β = 2). Uses an exact kernel so that β = 3/2 is exact.
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/beta_skeleton.h>
#include <CGAL/Proximity_graphs/gabriel_graph.h>
#include <CGAL/Proximity_graphs/relative_neighborhood_graph.h>

#include <iostream>
#include <random>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Exact_predicates_exact_constructions_kernel K;

int main()
{
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coordinate(0, 40); // a small grid: many ties and co-circular points
  std::vector<K::Point_2> points;
  for(int i = 0; i < 300; ++i) points.emplace_back(coordinate(rng), coordinate(rng));

  const K::FT betas[] = {K::FT(1), K::FT(3) / 2, K::FT(2), K::FT(3)};
  std::size_t previous = std::size_t(-1);
  bool decreasing = true;
  for(const K::FT& beta : betas) {
    const std::size_t edges = PG::make_beta_skeleton(points, beta).edges.size();
    std::cout << "beta = " << beta << ": " << edges << " edges\n";
    decreasing = decreasing && edges <= previous;
    previous = edges;
  }
  const bool ends_match = PG::make_beta_skeleton(points, K::FT(1)).edges == PG::make_gabriel_graph(points).edges &&
                          PG::make_beta_skeleton(points, K::FT(2)).edges ==
                            PG::make_relative_neighborhood_graph(points).edges;
  std::cout << "beta = 1 is the Gabriel graph and beta = 2 the RNG: " << (ends_match ? "yes" : "NO") << '\n';
  return (decreasing && ends_match) ? 0 : 1;
}
