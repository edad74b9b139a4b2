// Cost of each graph relative to building CGAL's Delaunay triangulation, measured in the same
// process. One line per measurement, `key=value` fields separated by spaces:
//
//   dataset=uniform3 n=1000000 what=gabriel seconds=... ratio_to_cgal_build=... peak_mb=...
//
// Every dataset/graph pair runs in a child process of its own, so that its peak memory is its own.
// Usage: benchmark_proximity_graphs [--quick] [--dataset NAME]... [--threads]
//   datasets: uniform3_1e5 uniform3_1e6 uniform2_1e6 grid3_100 (default: all four)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/proximity_graphs.h>
#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/kruskal_min_spanning_tree.hpp>
#include <CGAL/Proximity_graphs/delaunay_graph_builder.h>

#include "clocks.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Epick K;

namespace {

double peak_mb()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

struct Dataset { std::string name; int dimension; std::size_t n; bool grid; };

template <class Point>
std::vector<Point> make_points(const Dataset& d)
{
  std::vector<Point> pts;
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(0, 1);
  if(d.grid) {
    const int side = int(std::lround(std::cbrt(double(d.n))));
    for(int x = 0; x < side; ++x)
      for(int y = 0; y < side; ++y)
        for(int z = 0; z < side; ++z)
          if constexpr(CGAL::Ambient_dimension<Point>::value == 3) pts.emplace_back(x, y, z);
    std::shuffle(pts.begin(), pts.end(), rng);
    return pts;
  }
  for(std::size_t i = 0; i < d.n; ++i) {
    if constexpr(CGAL::Ambient_dimension<Point>::value == 2) pts.emplace_back(u(rng), u(rng));
    else pts.emplace_back(u(rng), u(rng), u(rng));
  }
  return pts;
}

struct Timing { double wall, cpu; };

Timing since(const Timing& start) { return {now() - start.wall, cpu_now() - start.cpu}; }
Timing start_timer() { return {now(), cpu_now()}; }

void report(const Dataset& d, const std::string& what, const Timing& t, const Timing& build, std::size_t edges)
{
  std::printf("dataset=%s n=%zu what=%s seconds=%.4f cpu_seconds=%.4f ratio_to_cgal_build=%.3f edges=%zu peak_mb=%.0f\n",
              d.name.c_str(), d.n, what.c_str(), t.wall, t.cpu, t.wall / build.wall, edges, peak_mb());
  std::fflush(stdout);
}

// CGAL's own build, as a user would write it: points with their index, range insertion.
template <int D>
Timing cgal_build_time(const std::vector<typename std::conditional_t<D == 2, K::Point_2, K::Point_3>>& pts,
                       std::size_t* edges)
{
  typedef std::conditional_t<D == 2, K::Point_2, K::Point_3> Point;
  std::vector<std::pair<Point, std::size_t>> with_index;
  for(std::size_t i = 0; i < pts.size(); ++i) with_index.emplace_back(pts[i], i);
  const Timing t0 = start_timer();
  if constexpr(D == 2) {
    typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K> Vb;
    CGAL::Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<Vb>> dt(with_index.begin(), with_index.end());
    const Timing t = since(t0);
    *edges = dt.number_of_vertices() + dt.number_of_faces() - 1; // Euler: finite edges
    return t;
  } else {
    typedef CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K> Vb;
    CGAL::Delaunay_triangulation_3<K, CGAL::Triangulation_data_structure_3<Vb>> dt(with_index.begin(), with_index.end());
    const Timing t = since(t0);
    *edges = dt.number_of_finite_edges();
    return t;
  }
}

// The package's own triangulation step (validation, Hilbert sort, insertion, duplicates) against
// CGAL's build, timed in the order CGAL, package, package, CGAL, so that a drift of the machine's
// speed during the child cancels out of the ratio of the sums.
template <int D>
void run_package_triangulation(const Dataset& d)
{
  typedef std::conditional_t<D == 2, K::Point_2, K::Point_3> Point;
  typedef std::conditional_t<D == 2, PG::Proximity_graph_traits_2<K>, PG::Proximity_graph_traits_3<K>> GT;
  const std::vector<Point> pts = make_points<Point>(d);
  Timing cgal{0, 0}, package{0, 0};
  std::size_t sites = 0, cgal_edges = 0;
  auto add = [](Timing& sum, const Timing& t) { sum.wall += t.wall; sum.cpu += t.cpu; };
  auto package_build_time = [&]() {
    const Timing t0 = start_timer();
    sites = PG::Delaunay_graph_builder<GT, D>(pts).number_of_sites();
    return since(t0);
  };
  add(cgal, cgal_build_time<D>(pts, &cgal_edges));
  add(package, package_build_time());
  add(package, package_build_time());
  add(cgal, cgal_build_time<D>(pts, &cgal_edges));
  report(d, "package_triangulation", {package.wall / 2, package.cpu / 2}, {cgal.wall / 2, cgal.cpu / 2}, sites);
}

// One child: CGAL's build, then the package's phases and one graph, sequential or parallel.
template <int D, class Tag>
void run_graph(const Dataset& d, const std::string& graph)
{
  typedef std::conditional_t<D == 2, K::Point_2, K::Point_3> Point;
  typedef std::conditional_t<D == 2, PG::Proximity_graph_traits_2<K>, PG::Proximity_graph_traits_3<K>> GT;
  const std::vector<Point> pts = make_points<Point>(d);
  std::size_t cgal_edges = 0;
  const Timing build = cgal_build_time<D>(pts, &cgal_edges);
  if(graph == "cgal_build") {
    report(d, "cgal_build", build, build, cgal_edges);
    return;
  }
  Timing t0 = start_timer();
  const PG::Delaunay_graph_builder<GT, D, Tag> builder(pts);
  const Timing t_tri = since(t0);

  const bool parallel = std::is_same<Tag, CGAL::Parallel_tag>::value;
  const std::string suffix = parallel ? "_parallel" : "";
  t0 = start_timer();
  std::vector<PG::Edge> edges;
  if(graph == "triangulation_edges") edges = builder.triangulation_edges();
  else if(graph == "delaunay_graph") edges = builder.delaunay_graph();
  else if(graph == "gabriel") edges = builder.gabriel_graph(PG::Neighborhood::open);
  else if(graph == "gabriel_closed") edges = builder.gabriel_graph(PG::Neighborhood::closed);
  else if(graph == "rng") edges = builder.relative_neighborhood_graph(PG::Neighborhood::open);
  else if(graph == "beta_1.5") edges = builder.beta_skeleton(1.5, PG::Neighborhood::open);
  else if(graph == "mst") edges = builder.euclidean_minimum_spanning_tree();
  else if(graph == "bgl_kruskal_baseline") {
    // What CGAL's BGL example does: Kruskal over all triangulation edges with double weights
    // (inexact on ties); for comparison with the exact tree only.
    typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, boost::no_property,
                                  boost::property<boost::edge_weight_t, double>> G;
    const std::vector<PG::Edge> all = builder.triangulation_edges();
    G g(pts.size());
    for(const PG::Edge& e : all) boost::add_edge(e.first, e.second, CGAL::to_double(CGAL::squared_distance(pts[e.first], pts[e.second])), g);
    std::vector<boost::graph_traits<G>::edge_descriptor> tree;
    boost::kruskal_minimum_spanning_tree(g, std::back_inserter(tree));
    for(const auto& e : tree) edges.emplace_back(boost::source(e, g), boost::target(e, g));
  }
  const Timing t = since(t0);
  report(d, graph + suffix + "_extra", t, build, edges.size());
  report(d, graph + suffix + "_total", {t_tri.wall + t.wall, t_tri.cpu + t.cpu}, build, edges.size());
}

template <int D>
void run_in_child(const Dataset& d, const std::string& graph, bool parallel)
{
  const pid_t pid = fork();
  if(pid == 0) {
    if(graph == "package_triangulation") run_package_triangulation<D>(d);
    else
#ifdef CGAL_LINKED_WITH_TBB
    if(parallel) run_graph<D, CGAL::Parallel_tag>(d, graph);
    else
#endif
      run_graph<D, CGAL::Sequential_tag>(d, graph);
    std::fflush(stdout);
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  if(!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    std::printf("dataset=%s what=%s error=child_failed\n", d.name.c_str(), graph.c_str());
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<Dataset> all = {{"uniform3_1e5", 3, 100000, false}, {"uniform3_1e6", 3, 1000000, false},
                              {"uniform2_1e6", 2, 1000000, false}, {"grid3_100", 3, 1000000, true}};
  std::vector<Dataset> chosen;
  bool threads = false, quick = false;
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--threads")) threads = true;
    else if(!std::strcmp(argv[i], "--quick")) quick = true;
    else if(!std::strcmp(argv[i], "--dataset") && i + 1 < argc) {
      const std::string name = argv[++i];
      for(const Dataset& d : all) if(d.name == name) chosen.push_back(d);
    }
  }
  if(quick) chosen = {{"uniform3_2e4", 3, 20000, false}, {"uniform2_2e4", 2, 20000, false}};
  if(chosen.empty()) chosen = all;
  const std::vector<std::string> graphs = {"cgal_build", "package_triangulation", "triangulation_edges", "delaunay_graph", "gabriel",
                                           "gabriel_closed", "rng", "beta_1.5", "mst", "bgl_kruskal_baseline"};
  for(const Dataset& d : chosen)
    for(const std::string& g : graphs) {
      if(d.dimension == 2) run_in_child<2>(d, g, false); else run_in_child<3>(d, g, false);
      if(threads && (g == "gabriel" || g == "rng" || g == "mst")) {
        if(d.dimension == 2) run_in_child<2>(d, g, true); else run_in_child<3>(d, g, true);
      }
    }
  return 0;
}
