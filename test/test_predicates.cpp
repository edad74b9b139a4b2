// The package's own predicates against the kernel's: the β-lune for β = 1 and β = 2 must be the
// Gabriel ball and the RNG lune, exactly, on inputs where boundary cases abound (small grids,
// and the same grids scaled to huge and tiny magnitudes or shifted by one ulp).

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/Proximity_graph_traits_2.h>
#include <CGAL/Proximity_graphs/Proximity_graph_traits_3.h>
#include <CGAL/Proximity_graphs/internal/delaunay/Circumcenter_buckets.h>
#include <CGAL/Proximity_graphs/internal/delaunay/Exact_tests.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

namespace PG = CGAL::Proximity_graphs;

namespace {

typedef CGAL::Epick K;
typedef CGAL::Epeck EK;

// RNG lune from its definition, on the exact kernel (Epick's squared_distance is a rounded double):
// strictly closer to both p and q than they are to each other.
CGAL::Bounded_side rng_side(const K::Point_3& p, const K::Point_3& q, const K::Point_3& v)
{
  const EK::Point_3 ep(p.x(), p.y(), p.z()), eq(q.x(), q.y(), q.z()), ev(v.x(), v.y(), v.z());
  const EK::FT dpq = CGAL::squared_distance(ep, eq);
  const CGAL::Comparison_result a = CGAL::compare(CGAL::squared_distance(ep, ev), dpq);
  const CGAL::Comparison_result b = CGAL::compare(CGAL::squared_distance(eq, ev), dpq);
  if(a == CGAL::LARGER || b == CGAL::LARGER) return CGAL::ON_UNBOUNDED_SIDE;
  return (a == CGAL::SMALLER && b == CGAL::SMALLER) ? CGAL::ON_BOUNDED_SIDE : CGAL::ON_BOUNDARY;
}

std::vector<K::Point_3> grid_points(int side, double scale, bool perturb)
{
  std::vector<K::Point_3> pts;
  for(int x = 0; x < side; ++x)
    for(int y = 0; y < side; ++y)
      for(int z = 0; z < 2; ++z) {
        double c[3] = {x * scale, y * scale, z * scale};
        if(perturb && (x + 2 * y + 3 * z) % 3 == 0) c[(x + y) % 3] = std::nextafter(c[(x + y) % 3], 1e300);
        pts.emplace_back(c[0], c[1], c[2]);
      }
  return pts;
}

} // namespace

TEST_CASE("beta lune at beta = 1 and 2 equals the kernel's Gabriel ball and RNG lune (3D)", "[predicates]")
{
  const PG::Proximity_graph_traits_3<K> traits;
  const auto lune = traits.side_of_beta_lune_3_object();
  const auto ball = traits.side_of_bounded_sphere_3_object();
  const double scales[] = {1.0, std::ldexp(1.0, 400), std::ldexp(1.0, -400), 0.1};
  std::size_t checked = 0, boundary = 0;
  for(double scale : scales)
    for(bool perturb : {false, true}) {
      const auto pts = grid_points(4, scale, perturb);
      for(const auto& p : pts)
        for(const auto& q : pts) {
          if(p == q) continue;
          for(const auto& v : pts) {
            if(v == p || v == q) continue;
            const CGAL::Bounded_side g = lune(p, q, v, 1.0);
            REQUIRE(g == ball(p, q, v));
            REQUIRE(lune(p, q, v, 2.0) == rng_side(p, q, v));
            boundary += (g == CGAL::ON_BOUNDARY);
            ++checked;
          }
        }
    }
  CHECK(checked > 100000);
  CHECK(boundary > 1000); // the grids really exercise the boundary case
}

TEST_CASE("beta lune agrees between Epick and Epeck on random near-degenerate triples", "[predicates]")
{
  std::mt19937_64 rng(12345);
  std::uniform_int_distribution<int> small(-3, 3);
  const PG::Proximity_graph_traits_2<K> tk;
  const PG::Proximity_graph_traits_2<EK> te;
  const double betas[] = {1.0, 1.25, 1.5, 2.0, 3.0, 10.0};
  for(int it = 0; it < 20000; ++it) {
    const K::Point_2 p(small(rng), small(rng)), q(small(rng), small(rng)), v(small(rng), small(rng));
    if(p == q || v == p || v == q) continue;
    for(double beta : betas) {
      const EK::Point_2 ep(p.x(), p.y()), eq(q.x(), q.y()), ev(v.x(), v.y());
      REQUIRE(tk.side_of_beta_lune_2_object()(p, q, v, beta) == te.side_of_beta_lune_2_object()(ep, eq, ev, beta));
    }
  }
}

TEST_CASE("semi-static filter of the kill tests agrees with the exact predicates", "[predicates]")
{
  // Exact_tests answers Epick queries with a double filter first; compare it with the same tests
  // on the exact kernel for points that are one ulp off the boundary, at many magnitudes.
  std::mt19937_64 rng(777);
  std::uniform_int_distribution<int> small(-4, 4);
  std::uniform_int_distribution<int> exponent(-500, 500);
  std::size_t decided = 0, undecided = 0;
  for(PG::Neighborhood policy : {PG::Neighborhood::open, PG::Neighborhood::closed})
    for(double beta : {1.0, 2.0, 1.75}) {
      const PG::internal::Exact_tests<PG::Proximity_graph_traits_3<K>, 3> fast(PG::Proximity_graph_traits_3<K>(), policy, beta);
      const PG::internal::Exact_tests<PG::Proximity_graph_traits_3<EK>, 3> exact(PG::Proximity_graph_traits_3<EK>(), policy, beta);
      for(int it = 0; it < 20000; ++it) {
        const double s = std::ldexp(1.0, exponent(rng));
        double c[9];
        for(double& x : c) x = small(rng) * s;
        if(it % 2) c[small(rng) + 4] = std::nextafter(c[small(rng) + 4], 0.0);
        const K::Point_3 p(c[0], c[1], c[2]), q(c[3], c[4], c[5]), v(c[6], c[7], c[8]);
        if(p == q || v == p || v == q) continue;
        const EK::Point_3 ep(c[0], c[1], c[2]), eq(c[3], c[4], c[5]), ev(c[6], c[7], c[8]);
        REQUIRE(fast.kills_gabriel(p, q, v) == exact.kills_gabriel(ep, eq, ev));
        REQUIRE(fast.kills_lune(p, q, v) == exact.kills_lune(ep, eq, ev));
        // the squared-length form used on triangulation cells: when it decides, it is right
        typedef PG::internal::Exact_tests<PG::Proximity_graph_traits_3<K>, 3> Fast;
        const double pq = Fast::squared_length(p, q), pv = Fast::squared_length(p, v), qv = Fast::squared_length(q, v);
        const int g = fast.gabriel_from_squared_lengths(pq, pv, qv);
        if(g != -1) REQUIRE((g == 1) == exact.kills_gabriel(ep, eq, ev));
        const int l = fast.lune_from_squared_lengths(pq, pv, qv);
        if(l != -1) REQUIRE((l == 1) == exact.kills_lune(ep, eq, ev));
        decided += (g != -1) + (l != -1);
        undecided += (g == -1) + (l == -1);
      }
    }
  CHECK(decided > 50000);  // the filter decides most cases...
  CHECK(undecided > 1000); // ...and the inputs reach its boundary cases
}

namespace {

// Checks the circumcentre bound of one cell against the exact circumcentre; returns whether the
// cell was accepted (a bound was given).
template <int D>
bool check_circumcenter_bound(const std::array<double, D> (&p)[D + 1])
{
  std::array<double, D> center;
  double error;
  if(!PG::internal::Approximate_circumcenter<D>::compute(p, center, error)) return false;
  std::array<EK::FT, D> exact;
  if constexpr(D == 2) {
    const EK::Point_2 c = CGAL::circumcenter(EK::Point_2(p[0][0], p[0][1]), EK::Point_2(p[1][0], p[1][1]),
                                             EK::Point_2(p[2][0], p[2][1]));
    exact = {c.x(), c.y()};
  } else {
    const EK::Point_3 c = CGAL::circumcenter(EK::Point_3(p[0][0], p[0][1], p[0][2]), EK::Point_3(p[1][0], p[1][1], p[1][2]),
                                             EK::Point_3(p[2][0], p[2][1], p[2][2]), EK::Point_3(p[3][0], p[3][1], p[3][2]));
    exact = {c.x(), c.y(), c.z()};
  }
  for(int i = 0; i < D; ++i) {
    const EK::FT deviation = CGAL::abs(exact[i] - EK::FT(center[i]));
    INFO("coordinate " << i << ": centre " << center[i] << ", bound " << error);
    REQUIRE(deviation <= EK::FT(error));
  }
  return true;
}

} // namespace

TEST_CASE("approximate circumcentres are within their error bound", "[predicates]")
{
  // Well-shaped, flat (a vertex 1 ulp to 2^-30 off the plane of the others), lattice, shifted and
  // scaled cells; the exact circumcentre must lie within the bound whenever one is given.
  std::mt19937_64 rng(4242);
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> lattice(-3, 3), exponent(-200, 200), flatness(1, 30);
  std::size_t accepted[2] = {0, 0}, refused[2] = {0, 0};
  for(int it = 0; it < 12000; ++it) {
    const int family = it % 4;
    const double scale = family == 3 ? std::ldexp(1.0, exponent(rng)) : 1.0;
    const double shift = family == 2 ? 1e6 : 0.0;
    auto coordinate = [&]() { return family == 1 ? double(lattice(rng)) : shift + scale * unit(rng); };
    std::array<double, 3> p3[4];
    for(auto& v : p3) v = {coordinate(), coordinate(), coordinate()};
    std::array<double, 2> p2[3];
    for(int k = 0; k < 3; ++k) p2[k] = {p3[k][0], p3[k][1]};
    if(it % 3 == 0) { // nearly flat: the last vertex moved to the others' plane (line), then off it
      const double t = unit(rng), u = unit(rng) * (1 - t), off = std::ldexp(scale, -flatness(rng));
      for(int i = 0; i < 3; ++i)
        p3[3][i] = p3[0][i] + t * (p3[1][i] - p3[0][i]) + u * (p3[2][i] - p3[0][i]) + (i == 2 ? off : 0.0);
      for(int i = 0; i < 2; ++i) p2[2][i] = p2[0][i] + t * (p2[1][i] - p2[0][i]) + (i == 1 ? off : 0.0);
      if(it % 6 == 0) p3[3][0] = std::nextafter(p3[3][0], 1e300);
    }
    const bool ok2 = check_circumcenter_bound<2>(p2), ok3 = check_circumcenter_bound<3>(p3);
    ++(ok2 ? accepted : refused)[0];
    ++(ok3 ? accepted : refused)[1];
  }
  CHECK(accepted[0] > 8000); // the bound is useful on most cells...
  CHECK(accepted[1] > 8000);
  CHECK(refused[0] > 50);    // ...and flat or degenerate ones are refused
  CHECK(refused[1] > 50);
}
