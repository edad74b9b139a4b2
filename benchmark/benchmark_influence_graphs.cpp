// Cost of the sphere-of-influence, unit disk and k-nearest-neighbour constructions, and of two
// all-points k-NN baselines (CGAL's kd-tree and nanoflann) measured in the same run. One line per
// measurement, `key=value` fields separated by spaces:
//
//   dataset=uniform3_1e6 n=1000000 dim=3 graph=rsig params=r:1 wall_seconds=... cpu_seconds=...
//     edges=... mean_degree=... peak_rss_mb=... ns_per_point=...
//
// then ratio lines computed from those measurements (`ratio=knn_vs_nanoflann wall_ratio=...`) and
// consistency checks (`check=...`). cpu_seconds counts every thread; ns_per_point is wall time per
// input point; edges is the number of list entries (n * k) for the k-NN lines; peak_rss_mb is the
// resident-set high-water mark during the measurement, input points included.
//
// Every measurement runs in a child process of its own, which generates its input again from a
// fixed seed, so that its memory and its caches are its own.
//
// Usage: benchmark_influence_graphs [--quick] [--dataset NAME]... [--threads [N]] [--repeat K]
//   datasets: uniform3_1e5 uniform3_1e6 uniform2_1e6 clustered3_1e6 outlier2_1e6_3e38
//     outlier3_1e6_3e38 (default: all)
//   --quick: the same kinds of data with n = 2e4 (a smoke run), the outlier at three distances:
//     uniform3_2e4 uniform2_2e4 clustered3_2e4 outlier2_2e4_1e3 outlier2_2e4_1e12
//     outlier2_2e4_3e38 outlier3_2e4_1e3 outlier3_2e4_1e12 outlier3_2e4_3e38
//   --repeat K: run every measurement K times, each in a fresh child, and report the run of median
//     wall time (`runs=K`, and the fastest and slowest wall times of the K), so that one slow moment
//     of a shared machine does not decide a ratio (default 1)
//   --threads N: also the Parallel_tag versions, and the baselines' queries in parallel, on N
//     threads (default: all cores)
//
// The clustered set is half uniform in the unit cube, half uniform in a cube of side 1e-6 at a
// random place inside it: a uniform grid sized for the average density is useless there. An
// outlier set `outlierD_N_F` is the uniform set of its size and dimension with the last point
// moved to (F h, ..., F h), h = n^(-1/d) the spacing of the uniform points (F = 3e38 stands for
// 3.4e38): its bounding box is F times the others' spacing, which must not make the searches
// slower (`ratio=outlier_vs_uniform` lines compare it with the uniform set).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_2.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>
#include <CGAL/Proximity_graphs/k_nearest_neighbor_graph.h>
#include <CGAL/Proximity_graphs/sphere_of_influence_graph.h>
#include <CGAL/Proximity_graphs/unit_disk_graph.h>

#ifdef PG_HAVE_NANOFLANN
#include <nanoflann.hpp>
#endif
#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#endif

#include <boost/iterator/counting_iterator.hpp>

#include <sys/mman.h>
#include "clocks.h"
#include "edge_hash.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

namespace PG = CGAL::Proximity_graphs;
typedef CGAL::Epick K;

namespace {

// Linux resets the high-water mark of the resident set to the current size on "5" written to
// clear_refs, so a measurement's peak excludes what came before it in the process.
bool reset_peak_rss()
{
  std::ofstream f("/proc/self/clear_refs");
  f << "5";
  f.flush();
  return bool(f);
}

double peak_rss_mb()
{
  std::ifstream f("/proc/self/status");
  std::string line;
  while(std::getline(f, line))
    if(line.compare(0, 6, "VmHWM:") == 0) return std::atof(line.c_str() + 6) / 1024.0; // kB
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

// ---------------------------------------------------------------------------------------------
// data

struct Dataset
{
  std::string name;
  int dimension;
  std::size_t n;
  bool clustered;
  double outlier = 0; // if not 0, every coordinate of the last point, in units of the spacing
};

constexpr double cluster_side = 1e-6;

double unit_ball_volume(int d) { return d == 2 ? M_PI : 4.0 * M_PI / 3.0; }

// The radius that gives a mean degree of about 8. Uniform in the unit cube: n V R^d = 8. Clustered:
// the uniform half has (n/2) V R^d neighbours per point, the cluster half (n/2) V R^d / s^d (R much
// smaller than the side s), so the mean (n/4) V R^d (1 + s^-d) = 8.
double udg_radius(const Dataset& d)
{
  const double v = unit_ball_volume(d.dimension), n = double(d.n);
  if(!d.clustered) return std::pow(8.0 / (n * v), 1.0 / d.dimension);
  return std::pow(32.0 / (n * v * (1.0 + std::pow(cluster_side, -d.dimension))), 1.0 / d.dimension);
}

template <class Point>
std::vector<Point> make_points(const Dataset& d)
{
  constexpr int D = CGAL::Ambient_dimension<Point>::value;
  std::mt19937_64 rng(20261214);
  std::uniform_real_distribution<double> u(0, 1);
  auto point = [](const double* c) {
    if constexpr(D == 2) return Point(c[0], c[1]);
    else return Point(c[0], c[1], c[2]);
  };
  std::vector<Point> pts;
  pts.reserve(d.n);
  const std::size_t uniform = d.clustered ? d.n - d.n / 2 : d.n;
  double c[3];
  for(std::size_t i = 0; i < uniform; ++i) {
    for(int j = 0; j < D; ++j) c[j] = u(rng);
    pts.push_back(point(c));
  }
  if(d.clustered) {
    double corner[3];
    for(int j = 0; j < D; ++j) corner[j] = u(rng) * (1.0 - cluster_side);
    for(std::size_t i = uniform; i < d.n; ++i) {
      for(int j = 0; j < D; ++j) c[j] = corner[j] + cluster_side * u(rng);
      pts.push_back(point(c));
    }
    std::shuffle(pts.begin(), pts.end(), rng); // input order must not give the cluster away
  }
  if(d.outlier != 0 && !pts.empty()) {
    const double spacing = std::pow(double(d.n), -1.0 / D);
    for(int j = 0; j < D; ++j) c[j] = d.outlier * spacing;
    pts.back() = point(c);
  }
  return pts;
}

// ---------------------------------------------------------------------------------------------
// what a child reports to the parent

// Per point, a hash of its k neighbours as a set: the baselines order equal distances their own
// way, and only the set is comparable.
void row_hashes(const std::vector<std::size_t>& rows, std::size_t n, std::size_t k, std::uint64_t* out)
{
  std::vector<std::size_t> row(k);
  for(std::size_t i = 0; i < n; ++i) {
    std::copy(rows.begin() + i * k, rows.begin() + (i + 1) * k, row.begin());
    std::sort(row.begin(), row.end());
    std::uint64_t h = k;
    for(std::size_t j : row) h = mix(h, j);
    out[i] = h;
  }
}

struct Record
{
  int ok = 0;
  double wall = 0, cpu = 0, peak_mb = 0;
  std::uint64_t edges = 0;
  std::uint64_t hash = 0;
  char note[64] = {0};
};

enum class Kind { rsig, udg, knn, cgal_kdtree_knn, nanoflann_knn };

struct Job
{
  Kind kind;
  std::size_t param; // r for the r-SIG, k for the k-NN lines
  bool parallel;

  std::string graph() const
  {
    static const char* names[] = {"rsig", "udg", "knn", "cgal_kdtree_knn", "nanoflann_knn"};
    return std::string(names[int(kind)]) + (parallel ? "_parallel" : "");
  }
  bool lists() const { return kind == Kind::knn || kind == Kind::cgal_kdtree_knn || kind == Kind::nanoflann_knn; }
  std::string params(const Dataset& d, int threads) const
  {
    char buf[96];
    if(kind == Kind::rsig) std::snprintf(buf, sizeof buf, "r:%zu", param);
    else if(kind == Kind::udg) std::snprintf(buf, sizeof buf, "R:%.6g", udg_radius(d));
    else if(kind == Kind::nanoflann_knn) std::snprintf(buf, sizeof buf, "k:%zu,leaf:10", param);
    else std::snprintf(buf, sizeof buf, "k:%zu", param);
    std::string s = buf;
    if(parallel) s += ",threads:" + std::to_string(threads);
    return s;
  }
};

struct Timer
{
  double wall = now(), cpu = cpu_now();
  void stop(Record& r) const { r.wall = now() - wall; r.cpu = cpu_now() - cpu; r.peak_mb = peak_rss_mb(); }
};

// Runs `f(begin, end)` over [0, n), on all allowed threads if `parallel`.
template <class F>
void for_range(std::size_t n, bool parallel, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(parallel) {
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256),
                      [&](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end()); });
    return;
  }
#endif
  (void)parallel;
  f(std::size_t(0), n);
}

// Keeps the k of the k + 1 found that are not the query itself; if the query is not among them
// (a tie at distance zero cannot happen on distinct points, but be safe), the farthest goes.
template <class It>
void store_without_self(std::size_t self, It found, std::size_t found_count, std::size_t k, std::size_t* row)
{
  std::size_t j = 0;
  for(std::size_t t = 0; t < found_count && j < k; ++t)
    if(std::size_t(found[t]) != self) row[j++] = std::size_t(found[t]);
}

// ---- baseline 1: CGAL's Orthogonal_k_neighbor_search on a Kd_tree of point indices
template <int D, class Point>
std::vector<std::size_t> cgal_kdtree_knn(const std::vector<Point>& pts, std::size_t k, bool parallel)
{
  typedef std::conditional_t<D == 2, CGAL::Search_traits_2<K>, CGAL::Search_traits_3<K>> Traits_base;
  typedef typename CGAL::Pointer_property_map<Point>::const_type Point_map;
  typedef CGAL::Search_traits_adapter<std::size_t, Point_map, Traits_base> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  typedef typename Search::Tree Tree;
  typedef typename Search::Distance Distance;
  const Point_map pmap = CGAL::make_property_map(pts);
  Tree tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(pts.size()),
            typename Tree::Splitter(), Traits(pmap));
  tree.build(); // before any (concurrent) query
  const Distance distance(pmap);
  std::vector<std::size_t> rows(pts.size() * k);
  for_range(pts.size(), parallel, [&](std::size_t begin, std::size_t end) {
    std::vector<std::size_t> found;
    for(std::size_t i = begin; i < end; ++i) {
      const Search search(tree, pts[i], unsigned(k + 1), 0, true, distance);
      found.clear();
      for(auto it = search.begin(); it != search.end(); ++it) found.push_back(it->first);
      store_without_self(i, found.begin(), found.size(), k, rows.data() + i * k);
    }
  });
  return rows;
}

#ifdef PG_HAVE_NANOFLANN
// ---- baseline 2: nanoflann's KDTreeSingleIndexAdaptor straight over the CGAL points
template <class Point>
struct Cloud
{
  const std::vector<Point>& pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t dim) const { return pts[i][int(dim)]; }
  template <class Box> bool kdtree_get_bbox(Box&) const { return false; }
};

template <int D, class Point>
std::vector<std::size_t> nanoflann_knn(const std::vector<Point>& pts, std::size_t k, bool parallel)
{
  typedef Cloud<Point> C;
  typedef nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, C>, C, D> Tree; // 32-bit indices
  const C cloud{pts};
  const Tree tree(D, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10)); // builds the index
  std::vector<std::size_t> rows(pts.size() * k);
  for_range(pts.size(), parallel, [&](std::size_t begin, std::size_t end) {
    std::vector<std::uint32_t> found(k + 1);
    std::vector<double> squared(k + 1);
    double q[D];
    for(std::size_t i = begin; i < end; ++i) {
      for(int j = 0; j < D; ++j) q[j] = pts[i][j];
      const std::size_t got = tree.knnSearch(q, k + 1, found.data(), squared.data());
      store_without_self(i, found.begin(), got, k, rows.data() + i * k);
    }
  });
  return rows;
}
#endif

// One child: generate the data, time one construction.
template <int D, class Tag>
Record run_job(const Dataset& d, const Job& job, std::uint64_t* rows_out)
{
  typedef std::conditional_t<D == 2, K::Point_2, K::Point_3> Point;
  const std::vector<Point> pts = make_points<Point>(d);
  Record rec;
  reset_peak_rss();
  std::vector<std::size_t> rows;
  switch(job.kind) {
  case Kind::rsig: {
    const Timer t;
    const PG::Influence_graph g = PG::make_r_sphere_of_influence_graph<Tag>(pts, job.param);
    t.stop(rec);
    rec.edges = g.edges.size();
    rec.hash = edges_hash(g.edges);
    break;
  }
  case Kind::udg: {
    const Timer t;
    const PG::Edge_list g = PG::make_unit_disk_graph<Tag>(pts, udg_radius(d));
    t.stop(rec);
    rec.edges = g.edges.size();
    rec.hash = edges_hash(g.edges);
    break;
  }
  case Kind::knn: {
    const Timer t;
    PG::Nearest_neighbor_lists l = PG::k_nearest_neighbors<Tag>(pts, job.param);
    t.stop(rec);
    rows = std::move(l.neighbors);
    break;
  }
  case Kind::cgal_kdtree_knn: {
    const Timer t;
    rows = cgal_kdtree_knn<D>(pts, job.param, job.parallel);
    t.stop(rec);
    break;
  }
  case Kind::nanoflann_knn: {
#ifdef PG_HAVE_NANOFLANN
    const Timer t;
    rows = nanoflann_knn<D>(pts, job.param, job.parallel);
    t.stop(rec);
#else
    std::snprintf(rec.note, sizeof rec.note, "skipped=nanoflann_not_found");
    return rec;
#endif
    break;
  }
  }
  if(job.lists()) {
    rec.edges = rows.size();
    if(rows_out != nullptr && rows.size() == d.n * job.param) row_hashes(rows, d.n, job.param, rows_out);
  }
  rec.ok = 1;
  return rec;
}

template <class Tag>
Record run_job(const Dataset& d, const Job& job, std::uint64_t* rows_out)
{
  return d.dimension == 2 ? run_job<2, Tag>(d, job, rows_out) : run_job<3, Tag>(d, job, rows_out);
}

// Forks, runs the job in the child, and returns what it sent back through a pipe.
Record run_in_child(const Dataset& d, const Job& job, int threads, std::uint64_t* rows_out)
{
  int fd[2];
  if(pipe(fd) != 0) return Record();
  std::fflush(stdout);
  const pid_t pid = fork();
  if(pid == 0) {
    close(fd[0]);
    Record rec;
    try {
#ifdef CGAL_LINKED_WITH_TBB
      if(job.parallel) {
        const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
        rec = run_job<CGAL::Parallel_tag>(d, job, rows_out);
      } else
#endif
        rec = run_job<CGAL::Sequential_tag>(d, job, rows_out);
    } catch(const std::exception& e) {
      rec = Record();
      std::snprintf(rec.note, sizeof rec.note, "error=exception");
      std::fprintf(stderr, "%s %s: %s\n", d.name.c_str(), job.graph().c_str(), e.what());
    }
    const ssize_t written = write(fd[1], &rec, sizeof rec);
    (void)written;
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  Record rec;
  std::size_t got = 0;
  while(got < sizeof rec) {
    const ssize_t r = read(fd[0], reinterpret_cast<char*>(&rec) + got, sizeof rec - got);
    if(r <= 0) break;
    got += std::size_t(r);
  }
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if(got != sizeof rec || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    rec = Record();
    std::snprintf(rec.note, sizeof rec.note, "error=child_failed");
  }
  return rec;
}

struct Result
{
  Dataset dataset;
  Job job;
  std::string params;
  Record rec;                  // the run of median wall time
  int runs = 1;
  double fastest = 0, slowest = 0; // wall seconds of the runs
  double ns_per_point() const { return 1e9 * rec.wall / double(dataset.n); }
};

// `runs` fresh children of the same job; the result is the one of median wall time (a failed run
// makes the result failed).
Result run_repeated(const Dataset& d, const Job& job, const std::string& params, int threads, std::uint64_t* rows_out,
                    int runs)
{
  std::vector<Record> records;
  for(int k = 0; k < runs; ++k) {
    records.push_back(run_in_child(d, job, threads, rows_out));
    if(!records.back().ok) return Result{d, job, params, records.back(), k + 1, 0, 0};
  }
  std::sort(records.begin(), records.end(), [](const Record& a, const Record& b) { return a.wall < b.wall; });
  return Result{d, job, params, records[records.size() / 2], runs, records.front().wall, records.back().wall};
}

void print_result(const Result& r)
{
  const Dataset& d = r.dataset;
  std::printf("dataset=%s n=%zu dim=%d graph=%s params=%s", d.name.c_str(), d.n, d.dimension,
              r.job.graph().c_str(), r.params.c_str());
  if(!r.rec.ok) {
    std::printf(" %s\n", r.rec.note[0] ? r.rec.note : "error=unknown");
  } else {
    std::printf(" wall_seconds=%.4f cpu_seconds=%.4f edges=%llu", r.rec.wall, r.rec.cpu,
                static_cast<unsigned long long>(r.rec.edges));
    if(!r.job.lists()) std::printf(" mean_degree=%.3f", 2.0 * double(r.rec.edges) / double(d.n));
    std::printf(" peak_rss_mb=%.0f ns_per_point=%.1f", r.rec.peak_mb, r.ns_per_point());
    if(r.runs > 1) std::printf(" runs=%d fastest_wall=%.4f slowest_wall=%.4f", r.runs, r.fastest, r.slowest);
    std::printf("\n");
  }
  std::fflush(stdout);
}

const Result* find(const std::vector<Result>& all, const std::string& dataset, const std::string& graph,
                   std::size_t param)
{
  for(const Result& r : all)
    if(r.dataset.name == dataset && r.job.graph() == graph && r.job.param == param && r.rec.ok) return &r;
  return nullptr;
}

void print_ratio(const char* name, const Result& a, const Result& b)
{
  std::printf("dataset=%s n=%zu dim=%d ratio=%s graph=%s params=%s baseline_graph=%s wall_ratio=%.3f cpu_ratio=%.3f\n",
              a.dataset.name.c_str(), a.dataset.n, a.dataset.dimension, name, a.job.graph().c_str(),
              a.params.c_str(), b.job.graph().c_str(), a.rec.wall / b.rec.wall, a.rec.cpu / b.rec.cpu);
}

void print_dataset_ratio(const char* name, const Result& a, const Result& b)
{
  std::printf("dataset=%s n=%zu dim=%d ratio=%s baseline_dataset=%s baseline_n=%zu graph=%s params=%s "
              "ns_per_point_ratio=%.3f cpu_ratio_per_point=%.3f\n",
              a.dataset.name.c_str(), a.dataset.n, a.dataset.dimension, name, b.dataset.name.c_str(),
              b.dataset.n, a.job.graph().c_str(), a.params.c_str(), a.ns_per_point() / b.ns_per_point(),
              (a.rec.cpu / double(a.dataset.n)) / (b.rec.cpu / double(b.dataset.n)));
}

} // namespace

int main(int argc, char** argv)
{
  const std::vector<Dataset> all = {{"uniform3_1e5", 3, 100000, false},
                                    {"uniform3_1e6", 3, 1000000, false},
                                    {"uniform2_1e6", 2, 1000000, false},
                                    {"clustered3_1e6", 3, 1000000, true},
                                    {"outlier2_1e6_3e38", 2, 1000000, false, 3.4e38},
                                    {"outlier3_1e6_3e38", 3, 1000000, false, 3.4e38}};
  const std::vector<Dataset> quick_sets = {{"uniform3_2e4", 3, 20000, false},
                                           {"uniform2_2e4", 2, 20000, false},
                                           {"clustered3_2e4", 3, 20000, true},
                                           {"outlier2_2e4_1e3", 2, 20000, false, 1e3},
                                           {"outlier2_2e4_1e12", 2, 20000, false, 1e12},
                                           {"outlier2_2e4_3e38", 2, 20000, false, 3.4e38},
                                           {"outlier3_2e4_1e3", 3, 20000, false, 1e3},
                                           {"outlier3_2e4_1e12", 3, 20000, false, 1e12},
                                           {"outlier3_2e4_3e38", 3, 20000, false, 3.4e38}};
  std::vector<std::string> names;
  bool quick = false;
  int threads = 0, repeat = 1;
  for(int i = 1; i < argc; ++i) {
    if(!std::strcmp(argv[i], "--quick")) quick = true;
    else if(!std::strcmp(argv[i], "--repeat") && i + 1 < argc && std::atoi(argv[i + 1]) > 0) repeat = std::atoi(argv[++i]);
    else if(!std::strcmp(argv[i], "--dataset") && i + 1 < argc) names.push_back(argv[++i]);
    else if(!std::strcmp(argv[i], "--threads")) {
      threads = int(std::max(1u, std::thread::hardware_concurrency()));
      if(i + 1 < argc && std::atoi(argv[i + 1]) > 0) threads = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--quick] [--dataset NAME]... [--threads [N]] [--repeat K]\n  datasets:", argv[0]);
      for(const Dataset& d : all) std::fprintf(stderr, " %s", d.name.c_str());
      std::fprintf(stderr, "\n  with --quick:");
      for(const Dataset& d : quick_sets) std::fprintf(stderr, " %s", d.name.c_str());
      std::fprintf(stderr, "\n");
      return 2;
    }
  }
  const std::vector<Dataset>& available = quick ? quick_sets : all;
  std::vector<Dataset> chosen;
  for(const std::string& name : names) {
    bool known = false;
    for(const Dataset& d : available)
      if(d.name == name) { chosen.push_back(d); known = true; }
    if(!known) { std::fprintf(stderr, "unknown dataset %s\n", name.c_str()); return 2; }
  }
  if(chosen.empty()) chosen = available;
#ifndef CGAL_LINKED_WITH_TBB
  if(threads > 0) {
    std::printf("threads=%d skipped=parallel_runs_need_tbb\n", threads);
    threads = 0;
  }
#endif

  std::vector<Job> jobs;
  for(bool parallel : {false, true}) {
    if(parallel && threads == 0) break;
    for(std::size_t r : {1, 3, 8}) jobs.push_back({Kind::rsig, r, parallel});
    jobs.push_back({Kind::udg, 0, parallel});
    jobs.push_back({Kind::knn, 8, parallel});
    jobs.push_back({Kind::cgal_kdtree_knn, 8, parallel});
    jobs.push_back({Kind::nanoflann_knn, 8, parallel});
  }

  std::vector<Result> results;
  for(const Dataset& d : chosen) {
    // The k-NN children write one hash per point here, shared with the parent across the fork.
    std::map<std::string, std::uint64_t*> rows;
    const std::size_t bytes = d.n * sizeof(std::uint64_t);
    for(const Job& job : jobs) {
      std::uint64_t* slot = nullptr;
      if(job.lists()) {
        void* m = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
        if(m != MAP_FAILED) rows[job.graph()] = slot = static_cast<std::uint64_t*>(m);
      }
      const Result r = run_repeated(d, job, job.params(d, threads), threads, slot, repeat);
      print_result(r);
      results.push_back(r);
    }

    // within the dataset: the package against the baselines, parallel against sequential
    const std::string par = "_parallel";
    for(const std::string& suffix : {std::string(), par}) {
      const Result* knn = find(results, d.name, "knn" + suffix, 8);
      const Result* nano = find(results, d.name, "nanoflann_knn" + suffix, 8);
      const Result* cgal = find(results, d.name, "cgal_kdtree_knn" + suffix, 8);
      if(knn && nano) print_ratio(suffix.empty() ? "knn_vs_nanoflann" : "knn_parallel_vs_nanoflann_parallel", *knn, *nano);
      if(knn && cgal) print_ratio(suffix.empty() ? "knn_vs_cgal_kdtree" : "knn_parallel_vs_cgal_kdtree_parallel", *knn, *cgal);
    }
    // The lists must be the same sets: distinct random points leave no ties to break differently.
    const std::pair<std::string, std::string> compared[] = {
      {"knn", "nanoflann_knn"}, {"knn", "cgal_kdtree_knn"}, {"cgal_kdtree_knn", "nanoflann_knn"},
      {"knn_parallel", "knn"}, {"cgal_kdtree_knn_parallel", "cgal_kdtree_knn"},
      {"nanoflann_knn_parallel", "nanoflann_knn"}};
    for(const auto& c : compared) {
      if(!rows.count(c.first) || !rows.count(c.second)) continue;
      if(!find(results, d.name, c.first, 8) || !find(results, d.name, c.second, 8)) continue;
      std::size_t differing = 0;
      for(std::size_t i = 0; i < d.n; ++i) differing += rows[c.first][i] != rows[c.second][i];
      std::printf("dataset=%s n=%zu check=knn_rows graph=%s against=%s rows_differing=%zu\n", d.name.c_str(), d.n,
                  c.first.c_str(), c.second.c_str(), differing);
    }
    for(const Job& job : jobs) {
      if(!job.parallel) continue;
      const Result* p = find(results, d.name, job.graph(), job.param);
      const Result* s = find(results, d.name, Job{job.kind, job.param, false}.graph(), job.param);
      if(!p || !s) continue;
      std::printf("dataset=%s n=%zu dim=%d ratio=parallel_speedup graph=%s params=%s wall_ratio=%.3f cpu_ratio=%.3f\n",
                  d.name.c_str(), d.n, d.dimension, s->job.graph().c_str(), p->params.c_str(),
                  s->rec.wall / p->rec.wall, s->rec.cpu / p->rec.cpu);
      if(!job.lists())
        std::printf("dataset=%s n=%zu check=parallel_equals_sequential graph=%s params=%s result=%s\n",
                    d.name.c_str(), d.n, s->job.graph().c_str(), s->params.c_str(),
                    p->rec.hash == s->rec.hash && p->rec.edges == s->rec.edges ? "identical" : "DIFFERENT");
    }
    for(auto& slot : rows) munmap(slot.second, bytes);
    std::fflush(stdout);
  }

  // across datasets: clustered and with an outlier against uniform of the same size and dimension,
  // and the time per point of a uniform set against a ten times larger one (flat = linear time)
  for(const Result& a : results) {
    for(const Result& b : results) {
      if(a.job.graph() != b.job.graph() || a.job.param != b.job.param || !a.rec.ok || !b.rec.ok) continue;
      if(a.dataset.dimension != b.dataset.dimension) continue;
      const bool a_uniform = !a.dataset.clustered && a.dataset.outlier == 0;
      const bool b_uniform = !b.dataset.clustered && b.dataset.outlier == 0;
      if(a.dataset.clustered && b_uniform && a.dataset.n == b.dataset.n) print_dataset_ratio("clustered_vs_uniform", a, b);
      if(a.dataset.outlier != 0 && b_uniform && a.dataset.n == b.dataset.n) print_dataset_ratio("outlier_vs_uniform", a, b);
      if(a_uniform && b_uniform && a.dataset.n > b.dataset.n) print_dataset_ratio("per_point_flatness", a, b);
    }
  }
  return 0;
}
