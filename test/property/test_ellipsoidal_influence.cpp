// Property tests of the ellipsoidal r-sphere-of-influence graph
// (make_ellipsoidal_sphere_of_influence_graph) in 2D, 3D and 5D, against the exact brute-force
// oracle of test/oracle/ellipsoid_oracle.h on generated inputs (the degenerate families of
// test/generators plus larger, scaled, perturbed and duplicate-heavy ones).
//
// The ellipsoids come from a floating-point PCA that the oracle does not redo: it takes the shape
// matrices S_p and scales s_p the library reports, as exact rationals, and decides every pair
// from the definition (|pq| <= rho_p + rho_q) with the exact r_p. What the PCA must produce is
// checked separately, as invariants of the reported ellipsoids (symmetry, scale, semi-axes,
// volume, orthonormal axes, the eigenvalues of S), and exactly where the definition fixes it: ratio 1 and isotropic
// neighbourhoods give the sphere, S_p = I and s_p = 1, bit for bit.
//
// Catch2 tags: [2d], [3d], [5d] (one CTest entry each); within them [oracle] (the oracle's own
// checks), [sweep] (library == oracle, edges and radii), [ratio1], [isotropic], [shape]
// (invariants of the ellipsoids), [bounds] (the sandwich between the balls of the shortest and
// the longest semi-axes, and the counterexamples to containment in the r-SIG), [prune], [same]
// (concurrency, spatial index and kernel do not change the output), [duplicates] and [named]
// (errors).
// Options (besides Catch2's): --pg-seed N, --pg-inputs N, --pg-first N (see
// property_test_support.h). Every failing generated input is printed with the options that
// regenerate exactly that input.

#include "property_test_support.h"

#include "generators/influence_families.h"
#include "generators/point_generators.h"
#include "oracle/ellipsoid_oracle.h"
#include "oracle/influence_oracle.h"

#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/tags.h>

#include <CGAL/Proximity_graphs/Duplicates_policy.h>
#include <CGAL/Proximity_graphs/Ellipsoidal_influence_graph.h>
#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/edge_pruning.h>
#include <CGAL/Proximity_graphs/ellipsoidal_sphere_of_influence_graph.h>
#include <CGAL/Proximity_graphs/parameters.h>
#include <CGAL/Proximity_graphs/sphere_of_influence_graph.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <iterator>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace pt = pg_property_test;
namespace O = pg_influence_oracle;
namespace E = pg_ellipsoid_oracle;
namespace PG = CGAL::Proximity_graphs;
namespace P = CGAL::Proximity_graphs::parameters;

using O::Edge;
using O::Edges;
using O::Q;

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Kd5 = CGAL::Epick_d<CGAL::Dimension_tag<5>>;
using Kdyn = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;
using Seq = CGAL::Sequential_tag;
using Graph = PG::Ellipsoidal_influence_graph;

// The shared plumbing of property_test_support.h (compare_edges: below).
using pt::Groups, pt::Problems, pt::have_parallel, pt::inf;
using pt::describe_edges, pt::difference, pt::expect_invalid, pt::guarded, pt::index_name, pt::report, pt::to_kernel;

std::string strictness(bool strict) { return strict ? "strict" : "closed"; }

// ---------------------------------------------------------------------------
// Points of the kernels under test
// ---------------------------------------------------------------------------

// The kernel of the main checks per dimension (Epick; the dynamic-dimension Epick_d in 5D), and
// the second kernel of the same points (Epeck; the fixed-dimension Epick_d in 5D).
template <std::size_t D>
using Main_kernel = std::conditional_t<(D <= 3), Epick, Kdyn>;
template <std::size_t D>
using Other_kernel = std::conditional_t<(D <= 3), Epeck, Kd5>;

// ---------------------------------------------------------------------------
// The parameters swept
// ---------------------------------------------------------------------------

const std::size_t ranks[] = {1, 2, 3};

// What fixes the ellipsoids: k (pca_neighbors) and rho (minimum_axis_ratio). They do not depend
// on r nor on strictness.
struct Shape_params {
  std::size_t k;
  double ratio;
};

const Shape_params all_shape_params[] = {{2, 0.25}, {4, 0.25}, {8, 0.25},  {2, 0.125}, {4, 0.125},
                                         {8, 0.125}, {2, 1.0}, {4, 1.0},   {8, 1.0}};

std::string describe(const Shape_params& s)
{
  return "k=" + std::to_string(s.k) + " ratio=" + pt::format_double(s.ratio);
}

std::string describe(const Shape_params& s, std::size_t r, bool strict)
{
  return "r=" + std::to_string(r) + " " + describe(s) + " " + strictness(strict);
}

template <class Tag = Seq, class Pts>
Graph esig(const Pts& pts, std::size_t r, const Shape_params& s, bool strict,
           PG::Spatial_index index = PG::Spatial_index::automatic)
{
  return PG::make_ellipsoidal_sphere_of_influence_graph<Tag>(
      pts, r, P::pca_neighbors(s.k).minimum_axis_ratio(s.ratio).strict(strict).spatial_index(index));
}

template <class Tag = Seq, class Pts>
Graph esig_pruned(const Pts& pts, std::size_t r, const Shape_params& s, bool strict, double F)
{
  return PG::make_ellipsoidal_sphere_of_influence_graph<Tag>(
      pts, r, P::pca_neighbors(s.k).minimum_axis_ratio(s.ratio).strict(strict).prune_factor(F));
}

// The library refuses fewer than max(r, k) + 1 sites.
bool enough_sites(std::size_t sites, std::size_t r, std::size_t k) { return sites >= std::max(r, k) + 1; }

// ---------------------------------------------------------------------------
// Inputs
// ---------------------------------------------------------------------------

using pg_gen::Engine;
using pg_gen::Family;
using pg_gen::small_size;

// 2^664 is about 1.2e200: squared distances of such coordinates overflow doubles (and those of
// 2^-664 underflow), which the library's frame must absorb.
constexpr int exponent_1e200 = 664;

// Two parallel sheets (lines in 2D, planes in 3D, 4-flats in 5D) at distance `gap`, points spread
// over [0,10] along the sheets with a little noise across: the input the ellipsoids are made for
// (flat along the sheets, so fewer edges between them).
template <std::size_t D>
pg_gen::Points<D> sheets(Engine& e, std::size_t n, double gap)
{
  pg_gen::Points<D> p;
  for (std::size_t i = 0; i < n; ++i) {
    pg_gen::Point<D> q;
    for (std::size_t c = 0; c + 1 < D; ++c) q[c] = pg_gen::random_real(e, 0.0, 10.0);
    q[D - 1] = double(i % 2) * gap + pg_gen::random_real(e, -0.05, 0.05);
    p.push_back(q);
  }
  return p;
}

// Larger and extreme inputs for 2D and 3D (up to 40 points), so that k = 8 and r = 3 have enough
// sites and the neighbourhoods are local.
template <std::size_t D>
std::vector<Family<D>> larger_families()
{
  using namespace pg_gen;
  std::vector<Family<D>> f;
  f.push_back(uniform_family<D>("uniform-many", 10, 40));
  f.push_back(grid_large_family<D>(10));
  f.push_back(full_box_family<D>());
  f.emplace_back("sheets", [](Engine& e) { return sheets<D>(e, small_size(e, 12, 40), random_real(e, 0.3, 1.5)); });
  f.emplace_back("duplicates-heavy", [](Engine& e) {
    // Many copies: groups of up to about six points, a third of the points or more.
    Points<D> base = coin(e) ? uniform_doubles<D>(e, small_size(e, 6, 20)) : grid_subset<D>(e, 10);
    return with_duplicates(e, base, small_size(e, base.size() / 2, base.size() + 4));
  });
  f.emplace_back("scaled-1e200", [](Engine& e) {
    return scaled<D>(coin(e) ? grid_subset<D>(e, 10) : uniform_doubles<D>(e, small_size(e, 10, 30)), exponent_1e200);
  });
  f.emplace_back("scaled-1e-200", [](Engine& e) {
    return scaled<D>(coin(e) ? grid_subset<D>(e, 10) : uniform_doubles<D>(e, small_size(e, 10, 30)), -exponent_1e200);
  });
  f.push_back(grid_ulp_family<D>(10, exponent_1e200, 0.3));
  f.push_back(cospherical_large_family<D>());
  f.push_back(collinear_family<D>("collinear-large", 9, 25));
  f.push_back(clustered_family<D>(10));
  if constexpr (D == 3) {
    f.push_back(coplanar_large_family());
    f.emplace_back("coplanar-circle-large", [](Engine& e) {
      return embed_in_plane(e, random_subset(e, circle_lattice_points(65), small_size(e, 9, 24)), true);
    });
  }
  return f;
}

// The 5D families: lattices, co-spherical shells, a 2-flat, sheets, duplicates, random doubles,
// scaled and perturbed variants.
inline std::vector<Family<5>> families_5()
{
  using namespace pg_gen;
  std::vector<Family<5>> f = common_families_5("cospherical-shell");
  f.emplace_back("duplicated-rows", [](Engine& e) {
    Points<5> base = coin(e) ? uniform_doubles<5>(e, small_size(e, 4, 20)) : lattice_5(e);
    return with_duplicates(e, base, small_size(e, 2, base.size() + 2));
  });
  f.push_back(uniform_family<5>("uniform", 3, 40));
  f.push_back(uniform_family<5>("uniform-few", 0, 6));
  f.push_back(all_equal_family());
  f.push_back(collinear_family<5>("collinear", 2, 20));
  f.emplace_back("planar-in-5d", [](Engine& e) {
    // A 2D integer grid embedded by two integer vectors: points in a 2-flat, many ties.
    Point<5> u, v;
    do {
      u = random_integer_point<5>(e, -2, 2);
      v = random_integer_point<5>(e, -2, 2);
    } while (std::all_of(u.begin(), u.end(), [](double x) { return x == 0; }) ||
             std::all_of(v.begin(), v.end(), [](double x) { return x == 0; }));
    const Point<5> o = random_integer_point<5>(e, -3, 3);
    Points<5> p;
    for (const auto& g : random_subset(e, integer_grid<2>(5), small_size(e, 3, 25))) {
      Point<5> q;
      for (std::size_t k = 0; k < 5; ++k) q[k] = o[k] + g[0] * u[k] + g[1] * v[k];
      p.push_back(q);
    }
    return p;
  });
  f.emplace_back("sheets", [](Engine& e) { return sheets<5>(e, small_size(e, 12, 40), random_real(e, 0.5, 3.0)); });
  f.push_back(huge_or_tiny_family());
  f.emplace_back("scaled-1e200", [](Engine& e) {
    return scaled<5>(coin(e) ? lattice_5(e) : uniform_doubles<5>(e, small_size(e, 5, 30)),
                     coin(e) ? exponent_1e200 : -exponent_1e200);
  });
  f.push_back(lattice_ulp_family(exponent_1e200));
  f.push_back(clustered_family<5>(8));
  return f;
}

// Input number `index` of a sweep. In 2D and 3D two thirds come from the shared generators (small
// degenerate sets: collinear, co-circular, co-planar, duplicates, 1-ulp perturbations, huge and
// tiny) and one third from the larger families above; 5D uses its own. Depends on (seed, index,
// dimension) only, so that --pg-first/--pg-inputs regenerate one input.
template <std::size_t D>
pg_gen::Named_points<D> esig_input(std::uint64_t seed, std::size_t index)
{
  static const auto fam = [] { if constexpr (D == 5) return families_5(); else return larger_families<D>(); }();
  return pg_gen::sweep_input<D>(fam, D == 5 ? 0xe55d : 0xe551, seed, index);
}

// ---------------------------------------------------------------------------
// Comparison and reporting helpers
// ---------------------------------------------------------------------------

// The library's edges against the expected ones (the oracle's, or another result's).
void compare_edges(const std::string& what, const Edges& lib, const Edges& expected, Problems& pr)
{
  pt::compare_edges(what, lib, expected, pr, "expected");
}

std::string describe_row(const double* x, std::size_t n)
{
  std::string s = "[";
  for (std::size_t k = 0; k < n; ++k) s += (k ? " " : "") + pt::format_double(x[k]);
  return s + "]";
}

// Runs a sweep over generated inputs: `check` returns the problems of one input; stops after 10
// failing inputs. Returns the number of failing inputs.
template <std::size_t D, class Check>
std::size_t sweep(const char* title, std::size_t count, Check&& check)
{
  const std::uint64_t s = pt::seed();
  const auto start = std::chrono::steady_clock::now();
  std::size_t failures = 0, inputs = 0;
  for (std::size_t i = pt::first_input(); i < pt::first_input() + count; ++i) {
    const auto in = esig_input<D>(s, i);
    Problems pr;
    guarded([&] { check(in, i, pr); }, pr);
    ++inputs;
    if (!report(pt::describe(s, i, in), pr) && ++failures >= 10) {
      FAIL_CHECK("stopping after 10 failing inputs");
      break;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << D << "D " << title << ": " << inputs << " inputs, " << failures << " failing, " << seconds << " s"
            << std::endl;
  return failures;
}

// ---------------------------------------------------------------------------
// Checks of one result
// ---------------------------------------------------------------------------

// The fields every result must have, whatever the ellipsoids: sizes, the parameters echoed, no
// pruning, the duplicate groups, edges sorted i < j between sites only.
void check_layout(const std::string& what, const Graph& g, const E::Ellipsoid_oracle& o, std::size_t r,
                  const Shape_params& s, bool pruned, Problems& pr)
{
  const O::Influence_oracle& so = o.sites();
  const std::size_t n = so.number_of_points(), d = so.dimension();
  if (g.number_of_points != n || g.r != r || g.dimension != int(d) || g.pca_neighbors != s.k ||
      !(g.minimum_axis_ratio == s.ratio))
    pr.push_back(what + ": number_of_points " + std::to_string(g.number_of_points) + ", r " + std::to_string(g.r) +
                 ", dimension " + std::to_string(g.dimension) + ", pca_neighbors " + std::to_string(g.pca_neighbors) +
                 ", minimum_axis_ratio " + pt::format_double(g.minimum_axis_ratio));
  if (g.shape.size() != n * d * d || g.axes.size() != n * d * d || g.semi_axes.size() != n * d ||
      g.scale.size() != n || g.radius.size() != n || g.radius_witness.size() != n ||
      g.is_virtual.size() != g.edges.size())
    pr.push_back(what + ": per-point arrays of the wrong size");
  for (std::size_t e = 0; e < g.edges.size(); ++e) {
    const Edge& x = g.edges[e];
    if (!(x.first < x.second) || x.second >= n || (e > 0 && !(g.edges[e - 1] < x))) {
      pr.push_back(what + ": edges are not sorted pairs i < j of input indices");
      break;
    }
    if (so.site_of(x.first) != x.first || so.site_of(x.second) != x.second) {
      pr.push_back(what + ": edge " + std::to_string(x.first) + "-" + std::to_string(x.second) +
                   " has an endpoint that is not a site (not the lowest index of its duplicate group)");
      break;
    }
  }
  if (!pruned) {
    if (std::count(g.is_virtual.begin(), g.is_virtual.end(), 0) != std::ptrdiff_t(g.is_virtual.size()))
      pr.push_back(what + ": virtual edges without pruning");
    if (!(std::isinf(g.prune_threshold) && g.prune_threshold > 0))
      pr.push_back(what + ": prune_threshold " + pt::format_double(g.prune_threshold) + " without pruning");
  }
  if (g.duplicate_groups != so.duplicate_groups()) pr.push_back(what + ": duplicate_groups differ from the oracle's");
}

// The radii: the witness of every point is a site other than its own at exactly the r-th distance
// (the oracle's exact r_p), and the radius is that distance within one ulp.
void check_radii(const std::string& what, const PG::Influence_graph& g, const O::Influence_oracle& o, std::size_t r,
                 Problems& pr)
{
  const std::size_t n = o.number_of_points();
  if (g.radius.size() != n || g.radius_witness.size() != n) return; // reported by check_layout
  for (std::size_t i = 0; i < n; ++i) {
    const Q r2 = o.squared_radius(i, r);
    const std::size_t w = g.radius_witness[i];
    if (!(w < n && o.site_of(w) == w && w != o.site_of(i) && o.squared_distance_between(i, w) == r2)) {
      pr.push_back(what + ": radius_witness[" + std::to_string(i) + "] = " + std::to_string(w) +
                   " is not a site at exactly the r-th distance (the oracle's witness is " +
                   std::to_string(o.radius_witness(i, r)) + ")");
      return;
    }
    // At most one ulp: faithfully rounded, what Influence_graph documents for radius.
    const double ulps = O::error_in_ulps(g.radius[i], r2);
    if (!(ulps <= 1)) {
      pr.push_back(what + ": radius[" + std::to_string(i) + "] = " + pt::format_double(g.radius[i]) + " is " +
                   pt::format_double(ulps) + " ulps from the exact r_p " + pt::format_double(O::length_of(r2)));
      return;
    }
  }
}

// The ellipsoid fields of two results are identical, bit for bit. The semi-axes are t_i s_p r_p, so
// results for different r share only S, s and the axes.
void compare_ellipsoids(const std::string& what, const Graph& a, const Graph& b, Problems& pr,
                        bool same_radii = true)
{
  if (a.shape != b.shape) pr.push_back(what + ": shape differs");
  if (a.scale != b.scale) pr.push_back(what + ": scale differs");
  if (same_radii && a.semi_axes != b.semi_axes) pr.push_back(what + ": semi_axes differ");
  if (a.axes != b.axes) pr.push_back(what + ": axes differ");
}

// Two results are the same output, bit for bit (concurrency, spatial index, kernel).
void compare_same(const std::string& what, const Graph& a, const Graph& b, Problems& pr)
{
  pt::compare_influence_fields(what, a, b, pr, "expected");
  if (a.number_of_points != b.number_of_points || a.r != b.r || a.dimension != b.dimension ||
      a.pca_neighbors != b.pca_neighbors || !(a.minimum_axis_ratio == b.minimum_axis_ratio))
    pr.push_back(what + ": sizes or parameters differ");
  compare_ellipsoids(what, a, b, pr);
}

// The invariants of the reported ellipsoid of every site (manual, section "Ellipsoids of Influence",
// and the documentation of Ellipsoidal_influence_graph): S symmetric bit for bit, s >= 1, semi-axes positive and
// ascending, the longest s r_p, the ratio of the shortest to the longest at least rho, the volume
// that of the ball of radius r_p (product of the semi-axes r_p^d), orthonormal axes, the
// eigenvalues of S (computed here in long double, independently of the library's decomposition) at
// least 1 and equal to lambda_j = 1 / t_j^2 = (longest / semi-axis j)^2, and S the quadric of the
// reported axes: S a_j = lambda_j a_j. The eigenvalue check and the axis checks are separate on
// purpose: S decides the edges, the axes are only reported.
// The tolerances are far above rounding (a few ulps of a d x d eigen-decomposition) and far below
// any real error. Semi-axes below the normal range (r_p subnormal, as in the 1-ulp perturbations
// of 0) carry only their absolute precision of 2^-1074: for them only the sign, the order and the
// longest semi-axis (to that absolute precision) are checked; S, s and the axes do not depend on the
// magnitude and are checked in full.
struct Shape_tally {
  std::size_t ellipsoids = 0, anisotropic = 0, clamped = 0, subnormal = 0;
  double worst_orthonormality = 0, worst_eigen = 0, worst_volume = 0, worst_longest = 0, worst_spectrum = 0;
};

// The eigenvalues of the d x d symmetric row-major S, ascending, in long double.
std::vector<long double> eigenvalues_of(const double* S, std::size_t d)
{
  Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic> m(d, d);
  for (std::size_t j = 0; j < d; ++j)
    for (std::size_t k = 0; k < d; ++k) m(Eigen::Index(j), Eigen::Index(k)) = S[j * d + k];
  Eigen::SelfAdjointEigenSolver<decltype(m)> solver(m, Eigen::EigenvaluesOnly);
  std::vector<long double> out(d);
  for (std::size_t j = 0; j < d; ++j) out[j] = solver.eigenvalues()[Eigen::Index(j)];
  return out;
}

void check_shapes(const std::string& what, const Graph& g, const O::Influence_oracle& o, std::size_t r, double ratio,
                  Shape_tally& t, Problems& pr)
{
  const std::size_t d = o.dimension();
  for (std::size_t p : o.representatives()) {
    const std::string at = what + " point " + std::to_string(p) + ": ";
    const double* S = g.shape_of(p);
    const double* a = g.semi_axes_of(p);
    const double* x = g.axes_of(p);
    const double s = g.scale[p];
    ++t.ellipsoids;
    for (std::size_t j = 0; j < d; ++j)
      for (std::size_t k = j + 1; k < d; ++k)
        if (!(S[j * d + k] == S[k * d + j])) {
          pr.push_back(at + "S is not symmetric: " + describe_row(S, d * d));
          return;
        }
    if (!(s >= 1) || !std::isfinite(s)) {
      pr.push_back(at + "scale " + pt::format_double(s) + " is not a finite number >= 1");
      return;
    }
    // Orthonormal axes.
    double worst = 0;
    for (std::size_t i = 0; i < d; ++i)
      for (std::size_t j = i; j < d; ++j) {
        double dot = 0;
        for (std::size_t k = 0; k < d; ++k) dot += x[i * d + k] * x[j * d + k];
        worst = std::max(worst, std::fabs(dot - (i == j ? 1.0 : 0.0)));
      }
    t.worst_orthonormality = std::max(t.worst_orthonormality, worst);
    if (!(worst <= 1e-12))
      pr.push_back(at + "axes not orthonormal (error " + pt::format_double(worst) + "): " + describe_row(x, d * d));
    const std::vector<long double> mu = eigenvalues_of(S, d);
    if (!(mu[0] >= 1 - 1e-12L))
      pr.push_back(at + "S has the eigenvalue " + pt::format_double(double(mu[0])) + " < 1: " + describe_row(S, d * d));
    const double rp = O::length_of(o.squared_radius(p, r));
    const bool normal = ratio * rp >= std::ldexp(std::numeric_limits<double>::min(), 20);
    for (std::size_t j = 0; j < d; ++j)
      if (!((normal ? a[j] > 0 : a[j] >= 0) && std::isfinite(a[j])) || (j > 0 && !(a[j - 1] <= a[j]))) {
        pr.push_back(at + "semi-axes not positive and ascending: " + describe_row(a, d));
        return;
      }
    const double longest = a[d - 1];
    const double longest_error = std::fabs(longest - s * rp);
    if (!normal) {
      ++t.subnormal;
      if (!(longest_error <= 1e-12 * s * rp + 2 * std::numeric_limits<double>::denorm_min()))
        pr.push_back(at + "longest semi-axis " + pt::format_double(longest) + ", s r_p = " + pt::format_double(s * rp));
      continue;
    }
    t.worst_longest = std::max(t.worst_longest, longest_error / (s * rp));
    if (!(longest_error <= 1e-12 * s * rp))
      pr.push_back(at + "longest semi-axis " + pt::format_double(longest) + ", s r_p = " + pt::format_double(s * rp));
    if (!(a[0] / longest >= ratio * (1 - 1e-12)))
      pr.push_back(at + "shortest / longest = " + pt::format_double(a[0] / longest) + " < minimum_axis_ratio " +
                   pt::format_double(ratio));
    if (a[0] / longest < 1 - 1e-12) ++t.anisotropic;
    if (std::fabs(a[0] / longest - ratio) <= 1e-12 && ratio < 1) ++t.clamped;
    // Volume: prod (a_j / r_p) = 1, as a sum of logarithms (r_p^d overflows at 1e200 in 5D).
    double log_volume = 0;
    for (std::size_t j = 0; j < d; ++j) log_volume += std::log(a[j] / rp);
    t.worst_volume = std::max(t.worst_volume, std::fabs(log_volume));
    if (!(std::fabs(log_volume) <= 1e-9))
      pr.push_back(at + "the product of the semi-axes " + describe_row(a, d) + " is not r_p^d (r_p = " +
                   pt::format_double(rp) + "): log ratio " + pt::format_double(log_volume));
    // The spectrum of S: mu ascending against lambda_j = (longest / a_j)^2 descending in j.
    double worst_spectrum = 0;
    for (std::size_t j = 0; j < d; ++j) {
      const long double lambda = (long double)(longest / a[d - 1 - j]) * (long double)(longest / a[d - 1 - j]);
      worst_spectrum = std::max(worst_spectrum, double(std::fabs(mu[j] - lambda) / lambda));
    }
    t.worst_spectrum = std::max(t.worst_spectrum, worst_spectrum);
    if (!(worst_spectrum <= 1e-10))
      pr.push_back(at + "the eigenvalues of S are not (longest / semi-axis)^2 (relative error " +
                   pt::format_double(worst_spectrum) + "): S " + describe_row(S, d * d) + ", semi-axes " +
                   describe_row(a, d));
    // S a_j = lambda_j a_j with lambda_j = (longest / a_j)^2 = 1 / t_j^2, so a_j^T S a_j = lambda_j.
    double worst_eigen = 0;
    for (std::size_t j = 0; j < d; ++j) {
      const double lambda = (longest / a[j]) * (longest / a[j]);
      double form = 0;
      for (std::size_t k = 0; k < d; ++k) {
        double row = 0;
        for (std::size_t l = 0; l < d; ++l) row += S[k * d + l] * x[j * d + l];
        form += row * x[j * d + k];
        worst_eigen = std::max(worst_eigen, std::fabs(row - lambda * x[j * d + k]) / lambda);
      }
      worst_eigen = std::max(worst_eigen, std::fabs(form - lambda) / lambda);
    }
    t.worst_eigen = std::max(t.worst_eigen, worst_eigen);
    if (!(worst_eigen <= 1e-10))
      pr.push_back(at + "S is not the quadric of the axes and semi-axes (relative error " +
                   pt::format_double(worst_eigen) + "): S " + describe_row(S, d * d) + ", semi-axes " +
                   describe_row(a, d));
    if (pr.size() > 8) return;
  }
}

// Coincident points share their site's ellipsoid and radius, bit for bit.
void check_duplicates_share(const std::string& what, const Graph& g, const O::Influence_oracle& o, Problems& pr)
{
  const std::size_t d = o.dimension();
  for (const auto& group : o.duplicate_groups())
    for (std::size_t m : group) {
      const std::size_t p = group.front();
      const bool same = std::equal(g.shape_of(m), g.shape_of(m) + d * d, g.shape_of(p)) &&
                        std::equal(g.axes_of(m), g.axes_of(m) + d * d, g.axes_of(p)) &&
                        std::equal(g.semi_axes_of(m), g.semi_axes_of(m) + d, g.semi_axes_of(p)) &&
                        g.scale[m] == g.scale[p] && g.radius[m] == g.radius[p] &&
                        g.radius_witness[m] == g.radius_witness[p];
      if (!same) {
        pr.push_back(what + ": point " + std::to_string(m) + " does not share the ellipsoid or radius of its site " +
                     std::to_string(p));
        return;
      }
    }
}

// ---------------------------------------------------------------------------
// 1. Library == oracle
// ---------------------------------------------------------------------------

struct Sweep_tally {
  std::size_t cases = 0, throwing = 0, ties = 0, differs_from_sig = 0, max_sites = 0, edges = 0;
};

// The (k, ratio) pairs of input `index`: all nine on small inputs, three (rotating with the index,
// so that every pair meets every family) on larger ones, where the quadratic oracle is dearer.
std::vector<Shape_params> shape_params_for(std::size_t index, std::size_t sites)
{
  if (sites <= 16) return {std::begin(all_shape_params), std::end(all_shape_params)};
  std::vector<Shape_params> out;
  for (std::size_t j : {index % 9, (index + 4) % 9, (index + 7) % 9}) out.push_back(all_shape_params[j]);
  return out;
}

template <std::size_t D>
void oracle_checks(const pg_gen::Named_points<D>& in, std::size_t index, Sweep_tally& t, Problems& pr)
{
  const E::Ellipsoid_oracle o(in.points);
  const O::Influence_oracle& so = o.sites();
  const std::size_t sites = o.number_of_sites();
  t.max_sites = std::max(t.max_sites, sites);
  const auto pts = to_kernel<Main_kernel<D>, D>(in.points);
  for (const Shape_params& s : shape_params_for(index, sites)) {
    // The ellipsoids do not depend on r or strictness: the forms N_p(w) are computed from the first
    // result and every later result must report the same ellipsoids.
    const Graph* first = nullptr;
    std::vector<Graph> kept;
    kept.reserve(2 * std::size(ranks));
    E::Given_ellipsoids given;
    std::vector<Q> forms;
    for (std::size_t r : ranks) {
      const std::string what = describe(s, r, false);
      ++t.cases;
      if (!enough_sites(sites, r, s.k)) {
        ++t.throwing;
        for (bool strict : {false, true})
          expect_invalid(describe(s, r, strict) + " with " + std::to_string(sites) + " sites",
                         [&] { esig(pts, r, s, strict); }, pr);
        continue;
      }
      kept.push_back(esig(pts, r, s, false));
      const Graph& closed = kept.back();
      kept.push_back(esig(pts, r, s, true));
      const Graph& strict = kept.back();
      if (!first) {
        first = &closed;
        given = o.read(closed.shape, closed.scale);
        forms = o.forms(given);
      } else {
        compare_ellipsoids(what + " vs " + describe(s, first->r, false) + " (ellipsoids depend on r)", closed, *first,
                           pr, false);
      }
      compare_ellipsoids(describe(s, r, true) + " vs closed (ellipsoids depend on strictness)", strict, closed, pr);
      const auto expected = o.graphs(r, given, forms);
      for (const Graph* g : {&closed, &strict}) {
        const bool is_strict = g == &strict;
        const std::string w = describe(s, r, is_strict);
        check_layout(w, *g, o, r, s, false, pr);
        compare_edges(w, g->edges, is_strict ? expected.second : expected.first, pr);
        check_radii(w, *g, so, r, pr);
        check_duplicates_share(w, *g, so, pr);
      }
      if (expected.first != expected.second) ++t.ties;
      if (expected.first != so.sphere_of_influence_graph(r, false)) ++t.differs_from_sig;
      t.edges += expected.first.size();
      if (pr.size() > 10) return;
    }
  }
}

// ---------------------------------------------------------------------------
// 5. The sandwich between the balls of the shortest and of the longest semi-axes
// ---------------------------------------------------------------------------

struct Bounds_tally {
  std::size_t pairs = 0, forced_edges = 0, excluded_pairs = 0, graphs = 0;
};

// Every edge pq has |pq| <= A_p + A_q (A: the longest semi-axis, grown by 1e-9), and every pair
// with |pq| <= a_p + a_q (a: the shortest, shrunk by 1e-9) is an edge: rho_p(w) lies between the
// two for every direction. Decided exactly: D(p,q) against (x + y)^2 with x, y the doubles. A
// subnormal semi-axis is only accurate to its absolute spacing, so the margins also add and
// subtract two of those (2^-1074 each).
void check_sandwich(const std::string& what, const Graph& g, const O::Influence_oracle& o, Bounds_tally& t,
                    Problems& pr)
{
  const std::size_t d = o.dimension();
  const auto& reps = o.representatives();
  ++t.graphs;
  for (std::size_t a = 0; a < reps.size(); ++a)
    for (std::size_t b = a + 1; b < reps.size(); ++b) {
      const std::size_t p = reps[a], q = reps[b];
      const Q& D2 = o.squared_distance_between(p, q);
      const bool edge = std::binary_search(g.edges.begin(), g.edges.end(), Edge(p, q));
      const double tiny = 2 * std::numeric_limits<double>::denorm_min();
      const auto grow = [&](double x) { return x * (1 + 1e-9) + tiny; };
      const auto shrink = [&](double x) { return std::max(0.0, x * (1 - 1e-9) - tiny); };
      const double Ap = grow(g.semi_axes_of(p)[d - 1]), Aq = grow(g.semi_axes_of(q)[d - 1]);
      const double ap = shrink(g.semi_axes_of(p)[0]), aq = shrink(g.semi_axes_of(q)[0]);
      ++t.pairs;
      const bool within_longest = E::within_sum(D2, Ap, Aq), within_shortest = E::within_sum(D2, ap, aq);
      if (edge && !within_longest)
        pr.push_back(what + ": edge " + std::to_string(p) + "-" + std::to_string(q) + " of length " +
                     pt::format_double(O::length_of(D2)) + " is longer than the sum of the longest semi-axes " +
                     pt::format_double(Ap) + " + " + pt::format_double(Aq));
      if (!edge && within_shortest)
        pr.push_back(what + ": pair " + std::to_string(p) + "-" + std::to_string(q) + " of length " +
                     pt::format_double(O::length_of(D2)) + " within the sum of the shortest semi-axes " +
                     pt::format_double(ap) + " + " + pt::format_double(aq) + " is not an edge");
      t.forced_edges += within_shortest;
      t.excluded_pairs += !within_longest;
      if (pr.size() > 8) return;
    }
}

// ---------------------------------------------------------------------------
// 6. Pruning
// ---------------------------------------------------------------------------

// With prune_factor(F): the same edges and ellipsoids as without; is_virtual[e] iff
// D(e) >= T^2 exactly, T the reported threshold (O::check_pruning); T equal, to rounding, to
// interquartile_prune_threshold of the correctly rounded edge lengths; real and virtual edges
// partition the edges, and the output-iterator form writes the real ones.
template <class Pts>
void check_pruned(const std::string& what, const Pts& pts, const E::Ellipsoid_oracle& o, std::size_t r,
                  const Shape_params& s, bool strict, double F, const Graph& unpruned, std::size_t& with_virtual,
                  std::size_t& bitwise_threshold, Problems& pr)
{
  const Graph g = esig_pruned(pts, r, s, strict, F);
  check_layout(what, g, o, r, s, true, pr);
  compare_edges(what + " (edges vs unpruned)", g.edges, unpruned.edges, pr);
  compare_ellipsoids(what + " vs unpruned", g, unpruned, pr);
  const std::vector<Q> len2 = o.sites().squared_lengths(g.edges);
  for (const auto& p : O::check_pruning(len2, g.is_virtual, g.prune_threshold, F)) pr.push_back(what + ": " + p);
  std::vector<double> lengths;
  for (const Q& x : len2) lengths.push_back(O::length_of(x));
  const double reference = PG::interquartile_prune_threshold(lengths, F);
  const double tolerance = 1e-12 * std::fabs(reference) + 16 * (1 + F) * std::numeric_limits<double>::denorm_min();
  if (!(g.prune_threshold == reference || std::fabs(g.prune_threshold - reference) <= tolerance))
    pr.push_back(what + ": threshold " + pt::format_double(g.prune_threshold) +
                 ", interquartile_prune_threshold of the correctly rounded lengths " + pt::format_double(reference));
  if (!g.virtual_edges().empty()) ++with_virtual;
  bitwise_threshold += g.prune_threshold == reference;
  Edges both = g.real_edges();
  const Edges v = g.virtual_edges();
  both.insert(both.end(), v.begin(), v.end());
  std::sort(both.begin(), both.end());
  if (both != g.edges) pr.push_back(what + ": real_edges() and virtual_edges() do not partition the edges");
  Edges out;
  PG::ellipsoidal_sphere_of_influence_graph(
      pts, r, std::back_inserter(out),
      P::pca_neighbors(s.k).minimum_axis_ratio(s.ratio).strict(strict).prune_factor(F));
  compare_edges(what + " (output iterator: the real edges)", out, g.real_edges(), pr);
}

// ---------------------------------------------------------------------------
// Small helpers for the named tests
// ---------------------------------------------------------------------------

template <std::size_t D>
pg_gen::Point<D> unit(std::size_t i, double length)
{
  pg_gen::Point<D> p{};
  p[i] = length;
  return p;
}

template <std::size_t D>
pg_gen::Point<D> plus(pg_gen::Point<D> a, const pg_gen::Point<D>& b)
{
  for (std::size_t k = 0; k < D; ++k) a[k] += b[k];
  return a;
}

bool is_identity(const double* S, std::size_t d)
{
  for (std::size_t j = 0; j < d; ++j)
    for (std::size_t k = 0; k < d; ++k)
      if (!(S[j * d + k] == (j == k ? 1.0 : 0.0))) return false;
  return true;
}

} // namespace

// ===========================================================================
// The oracle by itself
// ===========================================================================

TEST_CASE("oracle: the square-root-free ellipsoid test by hand", "[oracle][2d][3d][5d]")
{
  // Spheres (S = I, s = 1): the test is the r-SIG test on (D, r_p^2, r_q^2), N_p = N_q = D.
  auto sphere = [](const Q& D, const Q& bp, const Q& bq) { return E::ellipsoid_sum_test(D, D, bp, bq); };
  CHECK(sphere(4, 1, 1).closed);        // 2 <= 1 + 1
  CHECK_FALSE(sphere(4, 1, 1).strict);  // a tie
  CHECK(sphere(25, 9, 4).closed);       // 5 <= 3 + 2
  CHECK_FALSE(sphere(25, 9, 4).strict);
  CHECK_FALSE(sphere(26, 9, 4).closed); // sqrt 26 > 5
  CHECK(sphere(13, 9, 4).strict);       // T = 0, strict by the second clause
  // An ellipse: p = (0,0) with S_p = diag(4, 1), s_p = 1, r_p = 2: radius 1 along x and 2 along y;
  // q = (3,0) with the sphere of radius 2. Along x: 3 <= 1 + 2, a tie.
  const std::vector<Q> Sp = {4, 0, 0, 1}, I = {1, 0, 0, 1};
  const O::Point wx = {3, 0}, wy = {0, 3};
  CHECK(E::quadratic_form(Sp, wx) == 36);
  CHECK(E::quadratic_form(Sp, wy) == 9);
  const auto tx = E::ellipsoid_sum_test(E::quadratic_form(Sp, wx), E::quadratic_form(I, wx), 4, 4);
  CHECK(tx.closed);
  CHECK_FALSE(tx.strict);
  // Along y the ellipse reaches 2: 3 < 2 + 2.
  const auto ty = E::ellipsoid_sum_test(E::quadratic_form(Sp, wy), E::quadratic_form(I, wy), 4, 4);
  CHECK(ty.strict);
  // Along (3,4)/5 at distance 5: rho_p^2 = 25 * 4 / (4*9 + 16) = 100/52, rho_p = 1.3868...,
  // rho_q = 2: 5 > 3.39 (not an edge); with r_q = 4 (M_q = 16): 5 <= 1.39 + 4.
  const O::Point w = {3, 4};
  CHECK(E::quadratic_form(Sp, w) == 52);
  CHECK_FALSE(E::ellipsoid_sum_test(52, 25, 4, 4).closed);
  CHECK(E::ellipsoid_sum_test(52, 25, 4, 16).strict);
  // The form uses both triangles: a non-symmetric matrix is read as written.
  CHECK(E::quadratic_form({1, 2, 0, 1}, {1, 1}) == 4);
  // Against long double square roots on random values away from ties.
  pg_gen::Engine e(7);
  int compared = 0;
  for (int k = 0; k < 20000; ++k) {
    const double np = pg_gen::random_real(e, 0.1, 10), nq = pg_gen::random_real(e, 0.1, 10),
                 mp = pg_gen::random_real(e, 0, 3), mq = pg_gen::random_real(e, 0, 3);
    const long double gap = 1 - std::sqrt((long double)mp / np) - std::sqrt((long double)mq / nq);
    if (std::fabs(gap) < 1e-12L) continue;
    ++compared;
    const auto t = E::ellipsoid_sum_test(Q(np), Q(nq), Q(mp), Q(mq));
    if (t.closed != (gap < 0) || t.strict != (gap < 0))
      FAIL("ellipsoid_sum_test disagrees with sqrt at " << np << " " << nq << " " << mp << " " << mq);
  }
  CHECK(compared > 19000);
}

// With identity shapes and unit scales the oracle is the r-SIG oracle, on generated inputs.
template <std::size_t D>
void check_oracle_with_spheres(std::size_t count)
{
  std::size_t compared = 0;
  const std::size_t failures = sweep<D>("oracle with spheres == r-SIG oracle", count, [&](const auto& in, std::size_t,
                                                                                        Problems& pr) {
    const E::Ellipsoid_oracle o(in.points);
    const std::size_t n = in.points.size();
    std::vector<double> shape(n * D * D, 0.0), scale(n, 1.0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < D; ++j) shape[i * D * D + j * D + j] = 1;
    for (std::size_t r : ranks) {
      if (r >= o.number_of_sites()) continue;
      ++compared;
      for (bool strict : {false, true})
        compare_edges("identity ellipsoids r=" + std::to_string(r) + " " + strictness(strict),
                      o.graph(r, shape, scale, strict), o.sites().sphere_of_influence_graph(r, strict), pr);
    }
    // Scale 2 everywhere: the spheres of radius 2 r_p.
    if (o.number_of_sites() >= 2) {
      std::fill(scale.begin(), scale.end(), 2.0);
      const auto& so = o.sites();
      Edges doubled;
      for (std::size_t a : so.representatives())
        for (std::size_t b : so.representatives())
          if (a < b && O::sphere_of_influence_test(so.squared_distance_between(a, b), 4 * so.squared_radius(a, 1),
                                                   4 * so.squared_radius(b, 1), false))
            doubled.emplace_back(a, b);
      compare_edges("identity ellipsoids, scale 2", o.graph(1, shape, scale, false), doubled, pr);
    }
  });
  std::cout << D << "D: " << compared << " rank cases compared" << std::endl;
  CHECK(failures == 0);
  CHECK(compared > count / 2);
}

TEST_CASE("2D oracle: identity ellipsoids give the r-SIG", "[oracle][2d]")
{
  check_oracle_with_spheres<2>(pt::inputs(300));
}
TEST_CASE("3D oracle: identity ellipsoids give the r-SIG", "[oracle][3d]")
{
  check_oracle_with_spheres<3>(pt::inputs(300));
}
TEST_CASE("5D oracle: identity ellipsoids give the r-SIG", "[oracle][5d]")
{
  check_oracle_with_spheres<5>(pt::inputs(150));
}

// ===========================================================================
// 1. Library == oracle: edges (closed and strict) and radii on generated inputs
// ===========================================================================

template <std::size_t D>
void check_library_against_oracle(std::size_t count)
{
  Sweep_tally t;
  const std::size_t failures = sweep<D>("library == oracle", count, [&](const auto& in, std::size_t i, Problems& pr) {
    oracle_checks<D>(in, i, t, pr);
  });
  std::cout << D << "D library == oracle: " << t.cases << " (r, k, ratio) cases, closed and strict (" << t.throwing
            << " expecting Invalid_input), up to " << t.max_sites << " sites, " << t.edges << " closed edges; "
            << t.ties << " cases where strict differs from closed, " << t.differs_from_sig
            << " where the graph is not the r-SIG"
            << std::endl;
  CHECK(failures == 0);
  // The sweep must reach the interesting cases, or it proves little.
  CHECK(t.throwing > 0);
  CHECK(t.cases - t.throwing > count);
  CHECK(t.differs_from_sig > 0);
  CHECK(t.ties > 0);
}

TEST_CASE("2D: library == oracle (edges, radii)", "[2d][sweep]") { check_library_against_oracle<2>(pt::inputs(1500)); }
TEST_CASE("3D: library == oracle (edges, radii)", "[3d][sweep]") { check_library_against_oracle<3>(pt::inputs(1500)); }
TEST_CASE("5D: library == oracle (edges, radii)", "[5d][sweep]") { check_library_against_oracle<5>(pt::inputs(800)); }

// ===========================================================================
// 2. minimum_axis_ratio(1): the spheres, and the r-SIG edge for edge
// ===========================================================================

template <std::size_t D>
void check_ratio_one(std::size_t count)
{
  std::size_t cases = 0, with_duplicates = 0;
  const std::size_t failures = sweep<D>("ratio 1 == r-SIG", count, [&](const auto& in, std::size_t, Problems& pr) {
    const O::Influence_oracle o(in.points);
    const auto pts = to_kernel<Main_kernel<D>, D>(in.points);
    with_duplicates += !o.duplicate_groups().empty();
    for (std::size_t k : {2, 4, 8})
      for (std::size_t r : ranks) {
        if (!enough_sites(o.number_of_sites(), r, k)) continue;
        for (bool strict : {false, true}) {
          const std::string what = describe(Shape_params{k, 1.0}, r, strict);
          ++cases;
          const Graph g = esig(pts, r, Shape_params{k, 1.0}, strict);
          const PG::Influence_graph sig = PG::make_r_sphere_of_influence_graph(pts, r, P::strict(strict));
          compare_edges(what + " vs the r-SIG", g.edges, sig.edges, pr);
          if (g.radius != sig.radius || g.radius_witness != sig.radius_witness)
            pr.push_back(what + ": radius or radius_witness differ from the r-SIG's");
          for (std::size_t i = 0; i < in.points.size(); ++i)
            if (!is_identity(g.shape_of(i), D) || !(g.scale[i] == 1) ||
                !std::all_of(g.semi_axes_of(i), g.semi_axes_of(i) + D, [&](double a) { return a == g.radius[i]; })) {
              pr.push_back(what + ": point " + std::to_string(i) + " has S " + describe_row(g.shape_of(i), D * D) +
                           ", s " + pt::format_double(g.scale[i]) + ", semi-axes " +
                           describe_row(g.semi_axes_of(i), D) + ": not the sphere of radius " +
                           pt::format_double(g.radius[i]));
              break;
            }
          if (pr.size() > 8) return;
        }
      }
  });
  std::cout << D << "D ratio 1: " << cases << " cases, " << with_duplicates << " inputs with duplicates" << std::endl;
  CHECK(failures == 0);
  CHECK(cases > count);
  CHECK(with_duplicates > 0);
}

TEST_CASE("2D: minimum_axis_ratio 1 gives the spheres and the r-SIG", "[2d][ratio1]")
{
  check_ratio_one<2>(pt::inputs(1000));
}
TEST_CASE("3D: minimum_axis_ratio 1 gives the spheres and the r-SIG", "[3d][ratio1]")
{
  check_ratio_one<3>(pt::inputs(1000));
}
TEST_CASE("5D: minimum_axis_ratio 1 gives the spheres and the r-SIG", "[5d][ratio1]")
{
  check_ratio_one<5>(pt::inputs(600));
}

// ===========================================================================
// 3. Isotropic neighbourhoods give the sphere exactly
// ===========================================================================

// The centre c of an axis-aligned cross (c +- h e_i, k = 2d) or of a cube (c + h (+-1, ..., +-1),
// k = 2^d): the offsets are exact, their centroid is c, and the covariance is exactly a multiple
// of the identity in floating point (the off-diagonal sums cancel exactly, the diagonal entries are
// equal sums of equal squares). The definition then gives every t_i = 1: S_c = I and s_c = 1 bit
// for bit, whatever rho. A few far points make sure k nearest means the cross or cube; scales 1, 3,
// 2^-664 and 2^664 and a translated centre check the rescaling of the offsets.
template <std::size_t D>
void check_isotropic()
{
  Problems pr;
  std::size_t checked = 0;
  for (int shape = 0; shape < 2; ++shape)
    for (double h : {1.0, 3.0, std::ldexp(1.0, -exponent_1e200), std::ldexp(1.0, exponent_1e200)})
      for (bool translated : {false, true}) {
        pg_gen::Point<D> c{};
        if (translated)
          for (std::size_t k = 0; k < D; ++k) c[k] = h * double(2 * k + 5);
        pg_gen::Points<D> pts = {c};
        if (shape == 0) {
          for (std::size_t i = 0; i < D; ++i)
            for (double sgn : {-1.0, 1.0}) pts.push_back(plus<D>(c, unit<D>(i, sgn * h)));
        } else {
          for (std::size_t m = 0; m < (std::size_t(1) << D); ++m) {
            pg_gen::Point<D> q = c;
            for (std::size_t k = 0; k < D; ++k) q[k] += ((m >> k) & 1) ? h : -h;
            pts.push_back(q);
          }
        }
        const std::size_t k = pts.size() - 1;
        for (std::size_t j = 0; j < 3; ++j) pts.push_back(plus<D>(c, unit<D>(j % D, (j + 1) * 40 * h)));
        const auto in = to_kernel<Main_kernel<D>, D>(pts);
        for (double ratio : {0.25, 0.125, 1.0})
          for (std::size_t r : {std::size_t(1), std::size_t(3)}) {
            const std::string what = std::string(shape == 0 ? "cross" : "cube") + " h=" + pt::format_double(h) +
                                     (translated ? " translated" : "") + " " +
                                     describe(Shape_params{k, ratio}, r, false);
            guarded(
                [&] {
                  const Graph g = esig(in, r, Shape_params{k, ratio}, false);
                  ++checked;
                  if (!is_identity(g.shape_of(0), D) || !(g.scale[0] == 1))
                    pr.push_back(what + ": the centre has S " + describe_row(g.shape_of(0), D * D) + ", s " +
                                 pt::format_double(g.scale[0]) + ", expected I and 1");
                  const double* a = g.semi_axes_of(0);
                  if (!std::all_of(a, a + D, [&](double x) { return x == g.radius[0]; }))
                    pr.push_back(what + ": the centre's semi-axes " + describe_row(g.semi_axes_of(0), D) +
                                 " are not all r_p = " + pt::format_double(g.radius[0]));
                  // The 2d >= 4 arms of the cross are all at distance h: r_p = h exactly for r = 1 and 3.
                  if (shape == 0 && !(g.radius[0] == h))
                    pr.push_back(what + ": the centre's radius " + pt::format_double(g.radius[0]) + ", expected " +
                                 pt::format_double(h));
                  // And the graph is still the oracle's for the reported ellipsoids.
                  const E::Ellipsoid_oracle o(pts);
                  compare_edges(what, g.edges, o.graph(r, g.shape, g.scale, false), pr);
                },
                pr);
          }
      }
  std::cout << D << "D isotropic neighbourhoods: " << checked << " cases" << std::endl;
  CHECK(checked == 2 * 4 * 2 * 3 * 2);
  report(std::to_string(D) + "D isotropic neighbourhoods:\n", pr);
}

TEST_CASE("2D: an isotropic neighbourhood gives S = I and s = 1 exactly", "[2d][isotropic]") { check_isotropic<2>(); }
TEST_CASE("3D: an isotropic neighbourhood gives S = I and s = 1 exactly", "[3d][isotropic]") { check_isotropic<3>(); }
TEST_CASE("5D: an isotropic neighbourhood gives S = I and s = 1 exactly", "[5d][isotropic]") { check_isotropic<5>(); }

// ===========================================================================
// 4. Invariants of the reported ellipsoids
// ===========================================================================

template <std::size_t D>
void check_shape_invariants(std::size_t count)
{
  Shape_tally t;
  const std::size_t failures = sweep<D>("shape invariants", count, [&](const auto& in, std::size_t i, Problems& pr) {
    const O::Influence_oracle o(in.points);
    const auto pts = to_kernel<Main_kernel<D>, D>(in.points);
    for (const Shape_params& s : all_shape_params) {
      const std::size_t r = ranks[i % 3];
      if (!enough_sites(o.number_of_sites(), r, s.k)) continue;
      const Graph g = esig(pts, r, s, false);
      check_shapes(describe(s, r, false), g, o, r, s.ratio, t, pr);
      if (pr.size() > 8) return;
    }
  });
  std::cout << D << "D shape invariants: " << t.ellipsoids << " ellipsoids (" << t.anisotropic << " anisotropic, "
            << t.clamped << " with the shortest axis clamped to the ratio, " << t.subnormal
            << " with subnormal semi-axes); worst errors: orthonormality "
            << t.worst_orthonormality << ", spectrum of S " << t.worst_spectrum << ", S a_j = lambda_j a_j "
            << t.worst_eigen << ", log volume " << t.worst_volume
            << ", longest semi-axis " << t.worst_longest << std::endl;
  CHECK(failures == 0);
  CHECK(t.anisotropic > t.ellipsoids / 4);
  CHECK(t.clamped > 0);
}

// The smallest case of the 3D failures of the sweep above: four collinear points, k = 2. The
// covariance of every neighbourhood has rank 1 (eigenvalues 0, 0, l), so S has the double
// eigenvalue 1 / rho^2 = 16 and the simple eigenvalue 1, which it has (to 1e-15); but the reported
// unit directions are orthonormal only to about 7e-10 (the direction of the longest semi-axis is
// off the null space of S - I by that angle), not to a few ulps as Ellipsoidal_influence_graph
// documents. The edges are not affected: they are decided on S.
TEST_CASE("3D: the axes of a collinear neighbourhood are orthonormal", "[3d][shape]")
{
  const pg_gen::Points<3> raw = {{30, -24, 29}, {15, -12, 11}, {20, -16, 17}, {-20, 16, -31}};
  const Graph g = esig(to_kernel<Epick, 3>(raw), 1, Shape_params{2, 0.25}, false);
  for (std::size_t p = 0; p < raw.size(); ++p) {
    const std::vector<long double> mu = eigenvalues_of(g.shape_of(p), 3);
    INFO("point " << p << ": S " << describe_row(g.shape_of(p), 9) << ", axes " << describe_row(g.axes_of(p), 9));
    CHECK(std::fabs(mu[0] - 1) <= 1e-12L);
    CHECK(std::fabs(mu[1] - 16) <= 16e-12L);
    CHECK(std::fabs(mu[2] - 16) <= 16e-12L);
    double worst = 0;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = i; j < 3; ++j) {
        double dot = 0;
        for (std::size_t k = 0; k < 3; ++k) dot += g.axes_of(p)[i * 3 + k] * g.axes_of(p)[j * 3 + k];
        worst = std::max(worst, std::fabs(dot - (i == j ? 1.0 : 0.0)));
      }
    CHECK(worst <= 1e-12);
  }
}

TEST_CASE("2D: the ellipsoids' invariants", "[2d][shape]") { check_shape_invariants<2>(pt::inputs(1000)); }
TEST_CASE("3D: the ellipsoids' invariants", "[3d][shape]") { check_shape_invariants<3>(pt::inputs(1000)); }
TEST_CASE("5D: the ellipsoids' invariants", "[5d][shape]") { check_shape_invariants<5>(pt::inputs(600)); }

// ===========================================================================
// 5. Between the balls of the shortest and the longest semi-axes; not a sub- or supergraph of the r-SIG
// ===========================================================================

template <std::size_t D>
void check_bounds(std::size_t count)
{
  Bounds_tally t;
  const std::size_t failures = sweep<D>("semi-axis sandwich", count, [&](const auto& in, std::size_t i, Problems& pr) {
    const O::Influence_oracle o(in.points);
    const auto pts = to_kernel<Main_kernel<D>, D>(in.points);
    for (const Shape_params& s : shape_params_for(i, 100))
      for (bool strict : {false, true}) {
        const std::size_t r = ranks[(i + strict) % 3];
        if (!enough_sites(o.number_of_sites(), r, s.k)) continue;
        check_sandwich(describe(s, r, strict), esig(pts, r, s, strict), o, t, pr);
      }
  });
  std::cout << D << "D semi-axis sandwich: " << t.graphs << " graphs, " << t.pairs << " pairs, " << t.forced_edges
            << " within the shortest semi-axes, " << t.excluded_pairs << " beyond the longest" << std::endl;
  CHECK(failures == 0);
  CHECK(t.forced_edges > 0);
  CHECK(t.excluded_pairs > 0);
}

TEST_CASE("2D: edges lie between the shortest and the longest semi-axes", "[2d][bounds]")
{
  check_bounds<2>(pt::inputs(1000));
}
TEST_CASE("3D: edges lie between the shortest and the longest semi-axes", "[3d][bounds]")
{
  check_bounds<3>(pt::inputs(1000));
}
TEST_CASE("5D: edges lie between the shortest and the longest semi-axes", "[5d][bounds]")
{
  check_bounds<5>(pt::inputs(500));
}

// Neither graph contains the other (default k = 8, ratio 1/4, r = 1): an r-SIG edge whose segment
// the two ellipsoids do not cover, and an ellipsoidal edge between two points whose spheres do not
// touch. Both directions are decided by the oracles' exact arithmetic, not only by the library.
template <std::size_t D, class Pts>
void check_not_nested(const std::string& what, const pg_gen::Points<D>& raw, const Pts& pts, Problems& pr,
                      bool print = false)
{
  const Graph g = PG::make_ellipsoidal_sphere_of_influence_graph(pts, 1);
  const Edges sig = PG::make_r_sphere_of_influence_graph(pts, 1).edges;
  const E::Ellipsoid_oracle o(raw);
  compare_edges(what + " ellipsoidal vs oracle", g.edges, o.graph(1, g.shape, g.scale, false), pr);
  compare_edges(what + " r-SIG vs oracle", sig, o.sites().sphere_of_influence_graph(1, false), pr);
  const Edges sig_only = difference(sig, g.edges), esig_only = difference(g.edges, sig);
  if (sig_only.empty()) pr.push_back(what + ": every r-SIG edge is an ellipsoidal edge");
  if (esig_only.empty()) pr.push_back(what + ": every ellipsoidal edge is an r-SIG edge");
  const auto& so = o.sites();
  for (const Edge& e : sig_only)
    if (o.test_pair(e.first, e.second, 1, g.shape, g.scale).closed)
      pr.push_back(what + ": the oracle finds r-SIG-only edge " + std::to_string(e.first) + "-" +
                   std::to_string(e.second) + " covered by the ellipsoids");
  for (const Edge& e : esig_only)
    if (O::sphere_of_influence_test(so.squared_distance_between(e.first, e.second), so.squared_radius(e.first, 1),
                                    so.squared_radius(e.second, 1), false))
      pr.push_back(what + ": the oracle finds ellipsoidal-only edge " + std::to_string(e.first) + "-" +
                   std::to_string(e.second) + " in the r-SIG");
  if (print)
    std::cout << D << "D " << what << ": r-SIG only " << describe_edges(sig_only) << ", ellipsoidal only "
              << describe_edges(esig_only) << std::endl;
}

TEST_CASE("2D: the ellipsoidal graph and the r-SIG are not nested (a counterexample by hand)", "[2d][bounds]")
{
  // Twelve integer points, found by a search over random small-integer sets. With r = 1, k = 8 and
  // ratio 1/4 (the defaults):
  //  - 0-11: |pq| = 4 = r_0 + r_11 = 1 + 3, an r-SIG edge (a tie), but rho_0 + rho_11 = 3.52;
  //  - 3-8: |pq| = 2.83 < r_3 + r_8 = 1 + 2, but rho_3 + rho_8 = 2.80;
  //  - 0-7: |pq| = 3 sqrt 2 = 4.24 > r_0 + r_7 = 1 + sqrt 10 = 4.16, but rho_0 + rho_7 = 4.30.
  // The closest call of the ellipsoid test on this input is 1% from a tie, so the example does not
  // hinge on the last bits of the PCA.
  const pg_gen::Points<2> raw = {{5, 7}, {0, 7}, {0, 10}, {0, 9},  {10, 8}, {5, 6},
                                 {4, 11}, {8, 4}, {2, 11}, {9, 10}, {4, 12}, {5, 3}};
  Problems pr;
  check_not_nested<2>("12 integer points", raw, to_kernel<Epick, 2>(raw), pr, true);
  const Graph g = PG::make_ellipsoidal_sphere_of_influence_graph(to_kernel<Epick, 2>(raw), 1);
  const Edges sig = PG::make_r_sphere_of_influence_graph(to_kernel<Epick, 2>(raw), 1).edges;
  CHECK(difference(sig, g.edges) == (Edges{{0, 11}, {3, 8}}));
  CHECK(difference(g.edges, sig) == (Edges{{0, 7}}));
  report("2D counterexample to containment:\n", pr);
}

// The same in every dimension on a specific seeded random input (a fixed seed, not --pg-seed): 30
// uniform points in the unit square in 2D, 40 points on two sheets at distance 1 in 3D and 5D.
template <std::size_t D>
void check_not_nested_random()
{
  Engine e(1000 + D);
  const pg_gen::Points<D> raw = D == 2 ? pg_gen::uniform_doubles<D>(e, 30) : sheets<D>(e, 40, 1.0);
  Problems pr;
  check_not_nested<D>(std::string(D == 2 ? "30 uniform points" : "40 points on two sheets") + " of seed " +
                          std::to_string(1000 + D),
                      raw, to_kernel<Main_kernel<D>, D>(raw), pr, true);
  report(std::to_string(D) + "D counterexample to containment:\n", pr);
}

TEST_CASE("2D: not nested on a seeded random input", "[2d][bounds]") { check_not_nested_random<2>(); }
TEST_CASE("3D: not nested on a seeded random input", "[3d][bounds]") { check_not_nested_random<3>(); }
TEST_CASE("5D: not nested on a seeded random input", "[5d][bounds]") { check_not_nested_random<5>(); }

// ===========================================================================
// 6. Pruning
// ===========================================================================

template <std::size_t D>
void check_pruning(std::size_t count)
{
  std::size_t cases = 0, with_virtual = 0, bitwise_threshold = 0;
  const std::size_t failures = sweep<D>("pruning", count, [&](const auto& in, std::size_t i, Problems& pr) {
    const E::Ellipsoid_oracle o(in.points);
    const auto pts = to_kernel<Main_kernel<D>, D>(in.points);
    const Shape_params s = all_shape_params[i % 9];
    const std::size_t r = ranks[i % 3];
    const bool strict = i % 2 == 1;
    if (!enough_sites(o.number_of_sites(), r, s.k)) {
      expect_invalid("pruned with too few sites", [&] { esig_pruned(pts, r, s, strict, 1.0); }, pr);
      return;
    }
    const Graph unpruned = esig(pts, r, s, strict);
    for (double F : {0.0, 1.0, 1.5}) {
      ++cases;
      check_pruned(describe(s, r, strict) + " F=" + pt::format_double(F), pts, o, r, s, strict, F, unpruned,
                   with_virtual, bitwise_threshold, pr);
    }
  });
  std::cout << D << "D pruning: " << cases << " cases, " << with_virtual << " with virtual edges, " << bitwise_threshold
            << " with the threshold equal bit for bit to that of the correctly rounded lengths" << std::endl;
  CHECK(failures == 0);
  CHECK(with_virtual > cases / 4);
}

TEST_CASE("2D: pruning by Q3 + F IQR, decided exactly", "[2d][prune]") { check_pruning<2>(pt::inputs(1000)); }
TEST_CASE("3D: pruning by Q3 + F IQR, decided exactly", "[3d][prune]") { check_pruning<3>(pt::inputs(1000)); }
TEST_CASE("5D: pruning by Q3 + F IQR, decided exactly", "[5d][prune]") { check_pruning<5>(pt::inputs(500)); }

TEST_CASE("2D: pruning by hand on a line", "[2d][prune]")
{
  // Sites on a line at 0, 1, 2, 3, 4, 5, 8.25 (the r-SIG example of test_influence_graphs.cpp) with
  // ratio 1: the ellipsoids are the spheres, so the 1-SIG edges 0-1 1-2 2-3 3-4 4-5 (length 1),
  // 0-2 1-3 2-4 3-5 (2), 5-6 (3.25), 4-6 (4.25). Q1 = 1, Q3 = 2: F = 1 gives T = 3, and 5-6 and
  // 4-6 are virtual; F = 1.25 gives T = 3.25 = |56|, virtual too (ties are virtual).
  std::vector<Epick::Point_2> pts;
  for (double x : {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 8.25}) pts.emplace_back(x, 0.0);
  for (double F : {1.0, 1.25}) {
    const Graph g = PG::make_ellipsoidal_sphere_of_influence_graph(
        pts, 1, P::pca_neighbors(2).minimum_axis_ratio(1.0).prune_factor(F));
    CHECK(g.edges.size() == 11);
    CHECK(g.prune_threshold == Approx(2 + F).epsilon(1e-15));
    CHECK(g.virtual_edges() == (Edges{{4, 6}, {5, 6}}));
  }
}

// ===========================================================================
// 7. The same output whatever the concurrency, spatial index and kernel
// ===========================================================================

template <std::size_t D>
void check_same_output(std::size_t count)
{
  std::size_t parallel = 0, indices = 0, kernels = 0, kernel_same_ellipsoids = 0;
  const std::size_t failures = sweep<D>("same output", count, [&](const auto& in, std::size_t i, Problems& pr) {
    const std::size_t sites = O::Influence_oracle(in.points).number_of_sites();
    const auto pts = to_kernel<Main_kernel<D>, D>(in.points);
    const Shape_params s = all_shape_params[(i / 2) % 9];
    const std::size_t r = ranks[i % 3];
    const bool strict = i % 4 == 3;
    if (!enough_sites(sites, r, s.k)) return;
    const std::string what = describe(s, r, strict);
    const Graph g = esig(pts, r, s, strict);
#ifdef CGAL_LINKED_WITH_TBB
    ++parallel;
    compare_same(what + " Parallel_tag vs Sequential_tag", esig<CGAL::Parallel_tag>(pts, r, s, strict), g, pr);
    compare_same(what + " Parallel_tag kd_tree vs Sequential_tag",
                 esig<CGAL::Parallel_tag>(pts, r, s, strict, PG::Spatial_index::kd_tree), g, pr);
    compare_same(what + " Parallel_tag pruned vs Sequential_tag pruned",
                 esig_pruned<CGAL::Parallel_tag>(pts, r, s, strict, 1.0), esig_pruned(pts, r, s, strict, 1.0), pr);
#endif
    ++indices;
    for (PG::Spatial_index x : {PG::Spatial_index::grid, PG::Spatial_index::kd_tree, PG::Spatial_index::automatic})
      compare_same(what + " Spatial_index::" + index_name(x) + " vs default", esig(pts, r, s, strict, x), g, pr);
    // The second kernel (Epeck in 2D and 3D, Epick_d with a static dimension in 5D) on the same
    // double points: the same edges, and its own ellipsoids give the oracle's graph.
    ++kernels;
    const auto other = to_kernel<Other_kernel<D>, D>(in.points);
    const Graph h = esig(other, r, s, strict);
    compare_edges(what + " second kernel vs Epick", h.edges, g.edges, pr);
    if (h.radius_witness != g.radius_witness) pr.push_back(what + ": second kernel: radius_witness differs");
    // Not required (the documentation promises the edges), tallied: for double input both kernels
    // map the same coordinates, so the ellipsoids are expected to be equal bit for bit.
    kernel_same_ellipsoids += h.shape == g.shape && h.scale == g.scale;
    if (i % 3 == 0) {
      const E::Ellipsoid_oracle o(in.points);
      compare_edges(what + " second kernel vs the oracle on its ellipsoids", h.edges,
                    o.graph(r, h.shape, h.scale, strict), pr);
    }
  });
  std::cout << D << "D same output: " << parallel << " inputs in parallel, " << indices << " with every index, "
            << kernels << " with the second kernel (" << kernel_same_ellipsoids
            << " of them with bitwise equal ellipsoids)" << std::endl;
  CHECK(failures == 0);
  CHECK(indices > count / 2);
  CHECK(parallel == (have_parallel ? indices : 0));
}

TEST_CASE("2D: Parallel_tag, spatial index and Epeck give the same output", "[2d][same]")
{
  check_same_output<2>(pt::inputs(1000));
}
TEST_CASE("3D: Parallel_tag, spatial index and Epeck give the same output", "[3d][same]")
{
  check_same_output<3>(pt::inputs(1000));
}
TEST_CASE("5D: Parallel_tag, spatial index and Epick_d<5> give the same output", "[5d][same]")
{
  check_same_output<5>(pt::inputs(500));
}

// ===========================================================================
// 9. Coincident points
// ===========================================================================

// Members of a duplicate group share their site's ellipsoid, scale and radius; edges join sites
// only; and the graph is that of the sites alone: removing the duplicates (keeping the first of
// each group, so that the sites keep their relative order and ties by index break the same way)
// gives the same edges, renumbered, and the same ellipsoids. Duplicates_policy::reject throws.
template <std::size_t D>
void check_duplicates(std::size_t count)
{
  std::size_t inputs_with_groups = 0, cases = 0;
  const std::size_t failures = sweep<D>("duplicates", count, [&](const auto& in, std::size_t i, Problems& pr) {
    const E::Ellipsoid_oracle o(in.points);
    const O::Influence_oracle& so = o.sites();
    if (so.duplicate_groups().empty()) return;
    ++inputs_with_groups;
    const auto pts = to_kernel<Main_kernel<D>, D>(in.points);
    pg_gen::Points<D> distinct;
    std::vector<std::size_t> original;
    for (std::size_t p : so.representatives()) {
      distinct.push_back(in.points[p]);
      original.push_back(p);
    }
    const auto dpts = to_kernel<Main_kernel<D>, D>(distinct);
    for (const Shape_params& s : {all_shape_params[i % 9], all_shape_params[(i + 5) % 9]}) {
      const std::size_t r = ranks[i % 3];
      if (!enough_sites(so.number_of_sites(), r, s.k)) {
        expect_invalid(describe(s, r, false) + " with " + std::to_string(so.number_of_sites()) + " sites",
                       [&] { esig(pts, r, s, false); }, pr);
        continue;
      }
      ++cases;
      const std::string what = describe(s, r, false);
      const Graph g = esig(pts, r, s, false);
      check_layout(what, g, o, r, s, false, pr);
      check_duplicates_share(what, g, so, pr);
      compare_edges(what + " vs oracle", g.edges, o.graph(r, g.shape, g.scale, false), pr);
      const Graph h = esig(dpts, r, s, false);
      Edges renumbered;
      for (const Edge& e : h.edges) renumbered.emplace_back(original[e.first], original[e.second]);
      compare_edges(what + " vs the graph of the distinct points", g.edges, renumbered, pr);
      for (std::size_t a = 0; a < original.size(); ++a)
        if (!std::equal(h.shape_of(a), h.shape_of(a) + D * D, g.shape_of(original[a])) ||
            !(h.scale[a] == g.scale[original[a]])) {
          pr.push_back(what + ": the ellipsoid of site " + std::to_string(original[a]) +
                       " differs without the duplicates");
          break;
        }
      expect_invalid(what + " Duplicates_policy::reject",
                     [&] {
                       PG::make_ellipsoidal_sphere_of_influence_graph(
                           pts, r, P::pca_neighbors(s.k).duplicates(PG::Duplicates_policy::reject));
                     },
                     pr);
      Groups groups;
      Edges out;
      PG::ellipsoidal_sphere_of_influence_graph(
          pts, r, std::back_inserter(out),
          P::pca_neighbors(s.k).minimum_axis_ratio(s.ratio).duplicate_groups_output(std::back_inserter(groups)));
      compare_edges(what + " (output iterator)", out, g.edges, pr);
      if (groups != so.duplicate_groups()) pr.push_back(what + ": duplicate_groups_output differs");
    }
  });
  std::cout << D << "D duplicates: " << inputs_with_groups << " inputs with duplicate groups, " << cases << " cases"
            << std::endl;
  CHECK(failures == 0);
  CHECK(cases > 10);
}

TEST_CASE("2D: coincident points share their site's ellipsoid", "[2d][duplicates]")
{
  check_duplicates<2>(pt::inputs(1500));
}
TEST_CASE("3D: coincident points share their site's ellipsoid", "[3d][duplicates]")
{
  check_duplicates<3>(pt::inputs(1500));
}
TEST_CASE("5D: coincident points share their site's ellipsoid", "[5d][duplicates]")
{
  check_duplicates<5>(pt::inputs(1000));
}

// ===========================================================================
// 8. Errors
// ===========================================================================

template <std::size_t D>
void check_invalid_parameters()
{
  Problems pr;
  using K = Main_kernel<D>;
  const double nan = std::nan("");
  // 2^D + ... : enough distinct points for r and k up to 8 (a grid of side 3: 9, 27, 243 points).
  const pg_gen::Points<D> raw = pg_gen::integer_grid<D>(3);
  const auto pts = to_kernel<K, D>(raw);
  const std::size_t n = raw.size();
  expect_invalid("r = 0", [&] { PG::make_ellipsoidal_sphere_of_influence_graph(pts, 0); }, pr);
  expect_invalid("pca_neighbors(0)",
                 [&] { PG::make_ellipsoidal_sphere_of_influence_graph(pts, 1, P::pca_neighbors(0)); }, pr);
  for (double rho : {0.0, -0.0, -0.25, 1.5, 1.0000000000000002, nan, inf})
    expect_invalid("minimum_axis_ratio " + pt::format_double(rho),
                   [&] { PG::make_ellipsoidal_sphere_of_influence_graph(pts, 1, P::minimum_axis_ratio(rho)); }, pr);
  for (double F : {-1.0, -1e-300, nan, inf})
    expect_invalid("prune_factor " + pt::format_double(F),
                   [&] { PG::make_ellipsoidal_sphere_of_influence_graph(pts, 1, P::pca_neighbors(2).prune_factor(F)); },
                   pr);
  // Fewer than max(r, k) + 1 distinct points: exactly at the limit it works, one below it throws.
  expect_invalid("r = n", [&] { PG::make_ellipsoidal_sphere_of_influence_graph(pts, n, P::pca_neighbors(1)); }, pr);
  expect_invalid("k = n", [&] { PG::make_ellipsoidal_sphere_of_influence_graph(pts, 1, P::pca_neighbors(n)); }, pr);
  CHECK_NOTHROW(PG::make_ellipsoidal_sphere_of_influence_graph(pts, n - 1, P::pca_neighbors(1)));
  CHECK_NOTHROW(PG::make_ellipsoidal_sphere_of_influence_graph(pts, 1, P::pca_neighbors(n - 1)));
  // The default k = 8 needs 9 distinct points: a set of 8 (plus duplicates) throws.
  pg_gen::Points<D> eight(raw.begin(), raw.begin() + 8);
  expect_invalid("default k = 8 with 8 sites",
                 [&] { PG::make_ellipsoidal_sphere_of_influence_graph(to_kernel<K, D>(eight), 1); }, pr);
  eight.push_back(eight[3]);
  eight.push_back(eight[0]);
  expect_invalid("default k = 8 with 8 sites and 2 duplicates",
                 [&] { PG::make_ellipsoidal_sphere_of_influence_graph(to_kernel<K, D>(eight), 1); }, pr);
  eight.push_back(raw[8]);
  CHECK_NOTHROW(PG::make_ellipsoidal_sphere_of_influence_graph(to_kernel<K, D>(eight), 1));
  // Non-finite coordinates.
  for (double bad : {nan, inf, -inf}) {
    pg_gen::Points<D> b = raw;
    b[4][D - 1] = bad;
    expect_invalid(
        "coordinate " + pt::format_double(bad),
        [&] { PG::make_ellipsoidal_sphere_of_influence_graph(to_kernel<K, D>(b), 1, P::pca_neighbors(2)); }, pr);
  }
  // No points at all.
  expect_invalid("no points", [&] { PG::make_ellipsoidal_sphere_of_influence_graph(decltype(pts)(), 1); }, pr);
  report(std::to_string(D) + "D invalid parameters:\n", pr);
}

TEST_CASE("2D: invalid parameters and input", "[2d][named]") { check_invalid_parameters<2>(); }
TEST_CASE("3D: invalid parameters and input", "[3d][named]") { check_invalid_parameters<3>(); }
TEST_CASE("5D: invalid parameters and input", "[5d][named]")
{
  check_invalid_parameters<5>();
  // Dynamic dimension: points of different dimensions are invalid.
  std::vector<Kdyn::Point_d> mixed;
  for (int i = 0; i < 12; ++i) {
    std::vector<double> c(i == 7 ? 4 : 5, double(i));
    mixed.emplace_back(c.begin(), c.end());
  }
  Problems pr;
  expect_invalid("mixed dimensions", [&] { PG::make_ellipsoidal_sphere_of_influence_graph(mixed, 1); }, pr);
  report("5D dynamic-dimension points of dimensions 5 and 4:\n", pr);
}

int main(int argc, char* argv[]) { return pt::run_catch(argc, argv); }
