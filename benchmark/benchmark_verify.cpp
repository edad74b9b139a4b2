// Cost of verify_graph() against building the graph, measured in the same process. One line per
// graph, `key=value` fields separated by spaces:
//
//   dataset=uniform3 n=1000000 graph=gabriel edges=... build_s=... verify_s=... ratio=...
//     perturbed_s=... perturbed_ratio=... reports=...
//
// `verify_s` is verify_graph() on the correct edge list (it builds the true graph itself, then
// compares); `perturbed_s` on the list with 100 edges removed and 100 near non-edges added, each of
// which gets its certificate. Sequential construction in both; the construction is timed on its
// second run.
// Usage: benchmark_verify [--n N] [--grid] [--graph NAME]...   (default: 10^6 uniform points in the
// unit cube; graphs gabriel, delaunay, rsig3, knn8)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/make_graph.h>
#include <CGAL/Proximity_graphs/verify_graph.h>

#include "clocks.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Epick K;

namespace {

std::vector<K::Point_3> make_points(std::size_t n, bool grid)
{
  std::vector<K::Point_3> pts;
  std::mt19937_64 rng(20261224);
  std::uniform_real_distribution<double> u(0, 1);
  if(grid) {
    const int side = int(std::lround(std::cbrt(double(n))));
    for(int x = 0; x < side; ++x)
      for(int y = 0; y < side; ++y)
        for(int z = 0; z < side; ++z) pts.emplace_back(x, y, z);
  } else {
    for(std::size_t i = 0; i < n; ++i) pts.emplace_back(u(rng), u(rng), u(rng));
  }
  return pts;
}

std::vector<PG::Edge> edges_of(const PG::Any_graph& g)
{
  if(const auto* e = std::get_if<PG::Edge_list>(&g)) return e->edges;
  if(const auto* l = std::get_if<PG::Nearest_neighbor_lists>(&g)) return PG::directed_neighbor_edges(*l);
  return std::get<PG::Influence_graph>(g).edges;
}

// 100 edges removed, 100 pairs of a vertex and a neighbour's neighbour added (near pairs, which
// need the certificates' searches; most of them are not edges).
std::vector<PG::Edge> perturbed(std::vector<PG::Edge> edges, std::mt19937_64& rng)
{
  std::vector<PG::Edge> sorted = edges;
  std::sort(sorted.begin(), sorted.end());
  std::uniform_int_distribution<std::size_t> pick(0, edges.size() - 1);
  std::vector<PG::Edge> added;
  for(int tries = 0; added.size() < 100 && tries < 10000; ++tries) {
    const PG::Edge a = edges[pick(rng)], b = edges[pick(rng)];
    const auto it = std::lower_bound(sorted.begin(), sorted.end(), PG::Edge(a.second, 0));
    if(it == sorted.end() || it->first != a.second) continue;
    const std::size_t c = it->second;
    if(c == a.first) continue;
    const PG::Edge x(std::min(a.first, c), std::max(a.first, c));
    if(!std::binary_search(sorted.begin(), sorted.end(), x)) added.push_back(x);
    (void)b;
  }
  for(int k = 0; k < 100 && !edges.empty(); ++k) {
    const std::size_t at = pick(rng) % edges.size();
    edges[at] = edges.back();
    edges.pop_back();
  }
  edges.insert(edges.end(), added.begin(), added.end());
  return edges;
}

} // namespace

int main(int argc, char** argv)
{
  std::size_t n = 1000000;
  bool grid = false;
  std::vector<std::string> graphs;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--n" && i + 1 < argc) n = std::size_t(std::strtoull(argv[++i], nullptr, 10));
    else if(a == "--grid") grid = true;
    else if(a == "--graph" && i + 1 < argc) graphs.push_back(argv[++i]);
    else {
      std::fprintf(stderr, "usage: benchmark_verify [--n N] [--grid] [--graph gabriel|delaunay|rsig3|knn8]...\n");
      return 2;
    }
  }
  if(graphs.empty()) graphs = {"gabriel", "delaunay", "rsig3", "knn8"};
  const std::vector<K::Point_3> pts = make_points(n, grid);
  std::mt19937_64 rng(7);
  for(const std::string& name : graphs) {
    PG::Graph_arguments<double> a;
    PG::Graph_kind kind = PG::Graph_kind::gabriel;
    if(name == "delaunay") kind = PG::Graph_kind::delaunay;
    else if(name == "rsig3") kind = PG::Graph_kind::sphere_of_influence, a.r = 3;
    else if(name == "knn8") kind = PG::Graph_kind::k_nearest_neighbors, a.k = 8;
    else if(name != "gabriel") {
      std::fprintf(stderr, "unknown graph %s\n", name.c_str());
      return 2;
    }
    // Built twice, the second time timed: the first pays for faulting in fresh memory, which the
    // construction inside verify_graph() does not.
    PG::make_graph(kind, pts, a);
    double t0 = now();
    const PG::Any_graph g = PG::make_graph(kind, pts, a);
    const double build = now() - t0;
    const std::vector<PG::Edge> edges = edges_of(g);

    std::vector<PG::Edge_report> reports;
    t0 = now();
    const PG::Verification_summary s = PG::verify_graph(kind, pts, a, edges, std::back_inserter(reports));
    const double verify = now() - t0;
    if(!s.equal) {
      std::fprintf(stderr, "%s: the graph's own edges differ\n", name.c_str());
      return 1;
    }
    const std::vector<PG::Edge> wrong = perturbed(edges, rng);
    reports.clear();
    t0 = now();
    PG::verify_graph(kind, pts, a, wrong, std::back_inserter(reports));
    const double perturbed_seconds = now() - t0;
    std::printf("dataset=%s n=%zu graph=%s edges=%zu build_s=%.3f verify_s=%.3f ratio=%.3f perturbed_s=%.3f "
                "perturbed_ratio=%.3f reports=%zu\n",
                grid ? "grid3" : "uniform3", pts.size(), name.c_str(), edges.size(), build, verify, verify / build,
                perturbed_seconds, perturbed_seconds / build, reports.size());
    std::fflush(stdout);
  }
  return 0;
}
