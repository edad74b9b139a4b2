// The end-to-end reference for `proximity_graph`: read a 3D point file, build CGAL's Delaunay
// triangulation, write its edges sorted, one `i j` per line — what a user would write with CGAL
// alone. Also generates the uniform random input file.
//
//   baseline_triangulation_edges INPUT OUTPUT
//   baseline_triangulation_edges --generate N FILE [SEED]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Epick K;
typedef CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K> Vb;
typedef CGAL::Delaunay_triangulation_3<K, CGAL::Triangulation_data_structure_3<Vb>> DT;

int main(int argc, char** argv)
{
  if(argc >= 4 && !std::strcmp(argv[1], "--generate")) {
    const std::size_t n = std::strtoull(argv[2], nullptr, 10);
    std::mt19937_64 rng(argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 1);
    std::uniform_real_distribution<double> u(0, 1);
    std::FILE* f = std::fopen(argv[3], "w");
    if(!f) return 2;
    for(std::size_t i = 0; i < n; ++i) {
      const double x = u(rng), y = u(rng), z = u(rng);
      std::fprintf(f, "%.17g %.17g %.17g\n", x, y, z);
    }
    return std::fclose(f) == 0 ? 0 : 2;
  }
  if(argc != 3) {
    std::fprintf(stderr, "usage: %s INPUT OUTPUT | --generate N FILE [SEED]\n", argv[0]);
    return 2;
  }
  std::FILE* in = std::fopen(argv[1], "rb");
  if(!in) return 2;
  std::string text;
  char buffer[1 << 16];
  for(std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, in)) > 0;) text.append(buffer, got);
  std::fclose(in);

  std::vector<std::pair<K::Point_3, std::size_t>> points;
  const char* p = text.data();
  const char* end = p + text.size();
  auto skip_space = [&] { while(p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p; };
  for(;;) {
    double c[3];
    bool complete = true;
    for(double& x : c) {
      skip_space();
      const auto r = std::from_chars(p, end, x);
      if(r.ec != std::errc()) { complete = false; break; }
      p = r.ptr;
    }
    if(!complete) break;
    points.emplace_back(K::Point_3(c[0], c[1], c[2]), points.size());
  }

  const DT dt(points.begin(), points.end());
  std::vector<std::uint64_t> keys;
  keys.reserve(dt.number_of_finite_edges());
  for(auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    std::uint64_t i = e->first->vertex(e->second)->info(), j = e->first->vertex(e->third)->info();
    if(j < i) std::swap(i, j);
    keys.push_back(i << 32 | j);
  }
  std::sort(keys.begin(), keys.end());

  std::FILE* out = std::fopen(argv[2], "wb");
  if(!out) return 2;
  std::string chunk;
  char number[24];
  for(std::uint64_t k : keys) {
    chunk.append(number, std::to_chars(number, number + 24, k >> 32).ptr);
    chunk.push_back(' ');
    chunk.append(number, std::to_chars(number, number + 24, k & 0xffffffffu).ptr);
    chunk.push_back('\n');
    if(chunk.size() > (1 << 20)) { std::fwrite(chunk.data(), 1, chunk.size(), out); chunk.clear(); }
  }
  std::fwrite(chunk.data(), 1, chunk.size(), out);
  return std::fclose(out) == 0 ? 0 : 2;
}
