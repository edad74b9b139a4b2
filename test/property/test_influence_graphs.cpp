// Property tests of the radius-based graphs in 2D, 3D and 5D: the r-sphere-of-influence
// graph, the unit disk graph and the k-nearest-neighbour lists and graphs, each against
// the exact brute-force oracle of test/oracle/influence_oracle.h on generated inputs
// (degenerate families and random ones), plus the edge pruning, the error cases, the
// edge-count bounds and a large clustered input.
//
// Catch2 tags: [2d], [3d], [5d] (one CTest entry each); within them [sig], [udg], [knn]
// (generated sweeps), [exact] (rational input with Epeck), [subnormal] (coordinates
// below the smallest normal double), [named] (hand-worked cases and errors), [bound]
// (edge counts), [clustered], [radius] (accuracy of the reported radii, tallied over
// the test cases run before it), and [oracle] for the oracle's own checks.
// Options (besides Catch2's): --pg-seed N, --pg-inputs N, --pg-first N (see
// property_test_support.h). Every failing generated input is printed with the
// options that regenerate exactly that input.

#include "property_test_support.h"

#include "generators/influence_families.h"
#include "generators/point_generators.h"
#include "generators/rational_generators.h"
#include "oracle/influence_oracle.h"

#include <CGAL/Epick_d.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/tags.h>

#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/edge_pruning.h>
#include <CGAL/Proximity_graphs/k_nearest_neighbor_graph.h>
#include <CGAL/Proximity_graphs/nearest_centroid_neighbors.h>
#include <CGAL/Proximity_graphs/parameters.h>
#include <CGAL/Proximity_graphs/sphere_of_influence_graph.h>
#include <CGAL/Proximity_graphs/unit_disk_graph.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <iterator>
#include <limits>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace pt = pg_property_test;
namespace O = pg_influence_oracle;
namespace PG = CGAL::Proximity_graphs;
namespace P = CGAL::Proximity_graphs::parameters;

using O::Edge;
using O::Edges;
using O::Q;

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;
using Cartesian = CGAL::Simple_cartesian<double>;
using Kd5 = CGAL::Epick_d<CGAL::Dimension_tag<5>>;
using Kdyn = CGAL::Epick_d<CGAL::Dynamic_dimension_tag>;

// The shared plumbing of property_test_support.h.
using pt::Groups, pt::Problems, pt::have_parallel, pt::inf, pt::index_name;
using pt::compare_edges, pt::difference, pt::expect_invalid, pt::guarded, pt::report;

const PG::Spatial_index all_indices[] = {PG::Spatial_index::grid, PG::Spatial_index::kd_tree,
                                         PG::Spatial_index::automatic};

std::string strictness(bool strict) { return strict ? "strict" : "closed"; }

// ---------------------------------------------------------------------------
// Points of the kernels under test
// ---------------------------------------------------------------------------

using pt::to_kernel;

Epeck::FT exact_ft(const Q& q)
{
  using ET = Epeck::FT::ET;
  return Epeck::FT(ET(q.get_mpq_t()));
}

template <std::size_t D>
auto to_epeck(const pg_gen::Rational_points<D>& in)
{
  if constexpr (D == 2) {
    std::vector<Epeck::Point_2> out;
    for (const auto& p : in) out.emplace_back(exact_ft(p[0]), exact_ft(p[1]));
    return out;
  } else {
    std::vector<Epeck::Point_3> out;
    for (const auto& p : in) out.emplace_back(exact_ft(p[0]), exact_ft(p[1]), exact_ft(p[2]));
    return out;
  }
}

// The kernel of the main sweep per dimension, and the second kernel checked on a
// share of the inputs.
template <std::size_t D>
using Main_kernel = std::conditional_t<(D <= 3), Epick, Kd5>;
template <std::size_t D>
using Other_kernel = std::conditional_t<(D <= 3), Epeck, Kdyn>;

// ---------------------------------------------------------------------------
// Inputs
// ---------------------------------------------------------------------------

using pg_gen::clustered;
using pg_gen::Engine;
using pg_gen::Family;
using pg_gen::small_size;

// Most of the n points (all but n/8, at least 2 outside) in a cube of side 1e-6, so that
// most edges are inside the cluster and the quartiles of the edge lengths are cluster
// lengths, 1e-6 of the bounding box or less.
template <std::size_t D>
Family<D> mostly_clustered_family()
{
  return {"mostly-clustered", [](Engine& e) {
            const std::size_t n = small_size(e, 8, 40);
            return clustered<D>(e, n, n - std::max<std::size_t>(2, n / 8));
          }};
}

// Larger inputs (up to 40 points) for 2D and 3D, so that r = 8 and k = 8 have
// enough sites and neighbour distances tie in many ways.
template <std::size_t D>
std::vector<Family<D>> larger_families()
{
  using namespace pg_gen;
  std::vector<Family<D>> f;
  f.push_back(grid_large_family<D>(12));
  f.push_back(full_box_family<D>());
  f.push_back(uniform_family<D>("uniform-many", 10, 40));
  f.push_back(small_integers_family<D>("small-integers-dense", 10, 40, 4));
  f.emplace_back("grid-huge-or-tiny", [](Engine& e) { return scaled<D>(grid_subset<D>(e, 12), coin(e) ? 400 : -400); });
  f.push_back(grid_ulp_family<D>(12, 400, 0.2));
  f.push_back(clustered_family<D>(8));
  f.push_back(mostly_clustered_family<D>());
  f.emplace_back("duplicates-large", [](Engine& e) {
    return with_duplicates(e, grid_subset<D>(e, 12), small_size(e, 2, 10));
  });
  f.push_back(collinear_family<D>("collinear-large", 9, 25));
  f.push_back(cospherical_large_family<D>());
  if constexpr (D == 3) f.push_back(coplanar_large_family());
  return f;
}

// The 5D families: integer lattices, duplicated rows, random doubles, point sets
// with many exactly equal distances, scaled and perturbed variants.
inline std::vector<Family<5>> families_5()
{
  using namespace pg_gen;
  std::vector<Family<5>> f = common_families_5("equal-norm-shell");
  f.emplace_back("duplicated-rows", [](Engine& e) {
    Points<5> base = coin(e) ? uniform_doubles<5>(e, small_size(e, 2, 20)) : lattice_5(e);
    return with_duplicates(e, base, small_size(e, 1, 8));
  });
  f.push_back(uniform_family<5>("uniform", 3, 40));
  f.push_back(uniform_family<5>("uniform-few", 0, 5));
  f.push_back(all_equal_family());
  f.push_back(collinear_family<5>("collinear", 2, 20));
  f.push_back(huge_or_tiny_family());
  f.push_back(lattice_ulp_family(400));
  f.push_back(clustered_family<5>(8));
  f.push_back(mostly_clustered_family<5>());
  f.emplace_back("planar-in-5d", [](Engine& e) {
    // A 2D integer grid embedded by two integer vectors: many ties, rank 2.
    Point<5> u = random_integer_point<5>(e, -2, 2), v = random_integer_point<5>(e, -2, 2);
    Points<5> p;
    for (const auto& g : random_subset(e, integer_grid<2>(5), small_size(e, 3, 25))) {
      Point<5> q;
      for (std::size_t k = 0; k < 5; ++k) q[k] = g[0] * u[k] + g[1] * v[k];
      p.push_back(q);
    }
    return p;
  });
  return f;
}

// Input number `index` of a sweep: in 2D and 3D two thirds come from the shared
// generators (small degenerate sets) and one third from the larger families above;
// 5D uses its own families. The input depends on (seed, index, dimension) only.
template <std::size_t D>
pg_gen::Named_points<D> influence_input(std::uint64_t seed, std::size_t index)
{
  static const auto fam = [] { if constexpr (D == 5) return families_5(); else return larger_families<D>(); }();
  return pg_gen::sweep_input<D>(fam, D == 5 ? 0x5d : 0x1a7e, seed, index);
}

// Subnormal coordinates: integer points times 2^-1074 (so the coordinates and their
// differences are exact multiples of the smallest subnormal and squared distances are
// far below the smallest double), and sets that mix such points with ordinary ones.
template <std::size_t D>
pg_gen::Named_points<D> subnormal_input(std::uint64_t seed, std::size_t index)
{
  using namespace pg_gen;
  std::seed_seq seq{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(index), std::uint32_t(0x5ab),
                    std::uint32_t(D)};
  Engine e(seq);
  const std::size_t side = D == 2 ? 5 : 3;
  switch (index % 4) {
  case 0:
    return {"subnormal-grid",
            scaled<D>(random_subset(e, integer_grid<D>(side), small_size(e, 2, 20)), -1074 + int(random_int(e, 0, 3)))};
  case 1: {
    Points<D> p;
    for (std::size_t k = 0, n = small_size(e, 2, 25); k < n; ++k) p.push_back(random_integer_point<D>(e, -40, 40));
    return {"subnormal-integers", scaled<D>(p, -1074)};
  }
  case 2: {
    // Subnormal points near the origin and a few ordinary ones.
    Points<D> p = scaled<D>(random_subset(e, integer_grid<D>(side), small_size(e, 2, 14)), -1074);
    for (const auto& q : uniform_doubles<D>(e, small_size(e, 1, 4))) p.push_back(q);
    shuffle(e, p);
    return {"subnormal-and-ordinary", p};
  }
  default:
    // Zero coordinates moved by one ulp: differences of 2^-1074 next to unit distances.
    return {"zero-ulp", ulp_perturbed<D>(e, random_subset(e, integer_grid<D>(side), small_size(e, 3, 20)), 0.5)};
  }
}

// ---------------------------------------------------------------------------
// Comparison helpers
// ---------------------------------------------------------------------------

void check_well_formed(const std::string& what, const Edges& e, std::size_t n, Problems& pr)
{
  for (std::size_t k = 0; k < e.size(); ++k)
    if (!(e[k].first < e[k].second) || e[k].second >= n || (k > 0 && !(e[k - 1] < e[k]))) {
      pr.push_back(what + ": edges are not sorted pairs i < j of input indices");
      return;
    }
}

std::string describe_row(const std::vector<std::size_t>& v)
{
  std::string s = "[";
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? " " : "") + std::to_string(v[k]);
  return s + "]";
}

// Reported radii are "r_p rounded to double". They are checked against the exact
// root in two grades: rounding (at most one ulp off) and gross error (more than one
// ulp plus 1e-12 relative). Both are tallied over the whole run and reported once per
// grade, with the worst example, by the last test case, so that a radius problem
// does not hide the results of the graph comparisons (which fail per input).
struct Radius_grade {
  std::size_t off = 0;
  double worst_ulps = 0;
  std::string worst_example;
};

struct Radius_tally {
  std::size_t checked = 0;
  Radius_grade rounding, gross;
};

Radius_tally& radius_tally()
{
  static Radius_tally r;
  return r;
}

// The description of the input being checked, for the radius report.
std::string& current_input()
{
  static std::string s;
  return s;
}

void check_radius(double got, const Q& squared_radius, const std::string& what)
{
  const double ulps = O::error_in_ulps(got, squared_radius);
  Radius_tally& rt = radius_tally();
  ++rt.checked;
  if (!(ulps > 1)) return;
  const double nearest = O::length_of(squared_radius);
  const double ulp = std::nextafter(nearest, inf) - nearest;
  const bool gross = !(ulps <= 1 + 1e-12 * nearest / ulp);
  for (Radius_grade* g : {&rt.rounding, gross ? &rt.gross : nullptr}) {
    if (!g) continue;
    ++g->off;
    if (ulps > g->worst_ulps) {
      g->worst_ulps = ulps;
      g->worst_example = what + ": radius " + pt::format_double(got) + ", exact r_p rounded " +
                         pt::format_double(nearest) + ", " + pt::format_double(ulps) + " ulps off, relative error " +
                         pt::format_double(std::fabs(got - nearest) / nearest) + ", on " + current_input();
    }
  }
}

// The library's r-SIG against the oracle: edges, radii and witnesses, groups; with
// `pruned` false, no edge may be virtual and the threshold must be +inf.
void compare_influence_graph(const std::string& what, const PG::Influence_graph& g, const O::Influence_oracle& o,
                             std::size_t r, bool strict, bool pruned, Problems& pr)
{
  const std::size_t n = o.number_of_points();
  if (g.number_of_points != n) pr.push_back(what + ": number_of_points " + std::to_string(g.number_of_points));
  if (g.r != r) pr.push_back(what + ": r " + std::to_string(g.r));
  check_well_formed(what, g.edges, n, pr);
  compare_edges(what, g.edges, o.sphere_of_influence_graph(r, strict), pr);
  if (g.is_virtual.size() != g.edges.size()) pr.push_back(what + ": is_virtual has the wrong size");
  if (!pruned) {
    if (std::count(g.is_virtual.begin(), g.is_virtual.end(), 0) != std::ptrdiff_t(g.is_virtual.size()))
      pr.push_back(what + ": virtual edges without pruning");
    if (!(std::isinf(g.prune_threshold) && g.prune_threshold > 0))
      pr.push_back(what + ": prune_threshold " + pt::format_double(g.prune_threshold) + " without pruning");
  }
  if (g.radius.size() != n || g.radius_witness.size() != n) {
    pr.push_back(what + ": radius or radius_witness has the wrong size");
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const Q r2 = o.squared_radius(i, r);
      const std::size_t w = g.radius_witness[i], expected = o.radius_witness(i, r);
      if (w != expected) {
        const bool at_radius = w < n && o.site_of(w) == w && o.site_of(w) != o.site_of(i) &&
                               o.squared_distance_between(i, w) == r2;
        pr.push_back(what + ": radius_witness[" + std::to_string(i) + "] = " + std::to_string(w) + ", expected " +
                     std::to_string(expected) + " (the r-th by (distance, index))" +
                     (at_radius ? "; it is a site at exactly r_p" : "; it is not a site at exactly r_p"));
      }
      check_radius(g.radius[i], r2, what + " radius[" + std::to_string(i) + "]");
    }
  }
  if (g.duplicate_groups != o.duplicate_groups()) pr.push_back(what + ": duplicate_groups differ");
}

// Two library results must be identical (search structure, concurrency).
void compare_same(const std::string& what, const PG::Influence_graph& a, const PG::Influence_graph& b, Problems& pr)
{
  pt::compare_influence_fields(what, a, b, pr);
  if (a.number_of_points != b.number_of_points || a.r != b.r) pr.push_back(what + ": sizes differ");
}

void compare_edge_list(const std::string& what, const PG::Edge_list& l, const Edges& expected,
                       const O::Influence_oracle& o, Problems& pr)
{
  if (l.number_of_points != o.number_of_points())
    pr.push_back(what + ": number_of_points " + std::to_string(l.number_of_points));
  check_well_formed(what, l.edges, o.number_of_points(), pr);
  compare_edges(what, l.edges, expected, pr);
  if (l.duplicate_groups != o.duplicate_groups()) pr.push_back(what + ": duplicate_groups differ");
}

void compare_rows(const std::string& what, const PG::Nearest_neighbor_lists& l, const O::Influence_oracle& o,
                  std::size_t k, const std::vector<std::vector<std::size_t>>& rows, Problems& pr)
{
  const std::size_t n = o.number_of_points();
  if (l.number_of_points != n || l.k != k || l.neighbors.size() != n * k) {
    pr.push_back(what + ": sizes (number_of_points " + std::to_string(l.number_of_points) + ", k " +
                 std::to_string(l.k) + ", " + std::to_string(l.neighbors.size()) + " entries)");
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const auto got = l.neighbors_of(i);
    if (got != rows[i]) {
      pr.push_back(what + ": row " + std::to_string(i) + " " + describe_row(got) + ", oracle " +
                   describe_row(rows[i]));
      break;
    }
  }
  if (l.duplicate_groups != o.duplicate_groups()) pr.push_back(what + ": duplicate_groups differ");
}

void compare_lists(const std::string& what, const PG::Nearest_neighbor_lists& l, const O::Influence_oracle& o,
                   std::size_t k, Problems& pr)
{
  compare_rows(what, l, o, k, o.k_nearest_neighbors(k), pr);
}

// ---------------------------------------------------------------------------
// One input, one graph
// ---------------------------------------------------------------------------

// Which extra checks an input gets (shares of the sweep).
struct Extras {
  bool indices = false, parallel = false, other_kernel = false, forms = false;
};

Extras extras_for(std::size_t i)
{
  Extras x;
  x.indices = i % 3 == 0;
  x.parallel = have_parallel && i % 5 == 0;
  x.other_kernel = i % 7 == 0;
  x.forms = i % 4 == 0;
  return x;
}

struct Tally {
  std::size_t inputs = 0, cases = 0, throwing = 0, indices = 0, parallel = 0, other_kernel = 0, failures = 0;
  std::size_t ties = 0;          // cases where a tie matters (closed != strict; k-th distance tied)
  std::size_t virtual_cases = 0; // pruning cases with at least one virtual edge
  std::size_t max_sites = 0;
};

const std::size_t sig_ranks[] = {1, 2, 3, 8};

// The edge-count bound of the r-SIG: 17.5 n for r = 1 in the plane (known), and a
// generous c * r * n otherwise (the 1-SIG of a 3D integer grid has about 14.4 n edges,
// random 3D points about 3.4 r n).
constexpr double sig_bound_constant_2d = 17.5, sig_bound_constant_other = 40.0;

template <std::size_t D>
double sig_edge_bound(std::size_t r, std::size_t sites)
{
  if (D == 2 && r == 1) return sig_bound_constant_2d * double(sites);
  return sig_bound_constant_other * double(r) * double(sites);
}

template <class Tag, class Pts>
PG::Influence_graph library_sig(const Pts& pts, std::size_t r, bool strict,
                                PG::Spatial_index index = PG::Spatial_index::automatic)
{
  return PG::make_r_sphere_of_influence_graph<Tag>(pts, r, P::strict(strict).spatial_index(index));
}

template <std::size_t D, class Pts>
void sig_checks_one_kernel(const Pts& pts, const O::Influence_oracle& o, const std::string& label, bool full,
                           const Extras& x, Tally& t, Problems& pr)
{
  using Seq = CGAL::Sequential_tag;
  const std::size_t sites = o.number_of_sites();
  for (std::size_t r : sig_ranks)
    for (bool strict : {false, true}) {
      const std::string what = label + "r-SIG r=" + std::to_string(r) + " " + strictness(strict);
      ++t.cases;
      if (r >= sites) {
        ++t.throwing;
        expect_invalid(what, [&] { library_sig<Seq>(pts, r, strict); }, pr);
        continue;
      }
      const PG::Influence_graph g = library_sig<Seq>(pts, r, strict);
      compare_influence_graph(what, g, o, r, strict, false, pr);
      if (strict && o.sphere_of_influence_graph(r, true) != o.sphere_of_influence_graph(r, false)) ++t.ties;
      if (double(g.edges.size()) > sig_edge_bound<D>(r, sites))
        pr.push_back(what + ": " + std::to_string(g.edges.size()) + " edges exceed the bound for " +
                     std::to_string(sites) + " sites");
      if (!full) continue;
      if (x.indices && r <= 3) {
        for (PG::Spatial_index s : all_indices)
          compare_same(what + " Spatial_index::" + index_name(s) + " vs default", library_sig<Seq>(pts, r, strict, s),
                       g, pr);
      }
#ifdef CGAL_LINKED_WITH_TBB
      if (x.parallel) {
        compare_same(what + " Parallel_tag vs Sequential_tag", library_sig<CGAL::Parallel_tag>(pts, r, strict), g, pr);
        if (x.indices && r == 1)
          compare_same(what + " Parallel_tag kd_tree vs Sequential_tag",
                       library_sig<CGAL::Parallel_tag>(pts, r, strict, PG::Spatial_index::kd_tree), g, pr);
      }
#endif
    }
  if (sites < 2) return;

  // Pruning: the same edges, classified by Q3 + F * IQR.
  struct Prune_case {
    std::size_t r;
    double F;
    bool strict;
  };
  const Prune_case prune_cases[] = {{1, 1.0, false}, {1, 1.5, false}, {2, 1.0, true}, {3, 0.0, false}};
  for (const auto& c : prune_cases) {
    if (c.r >= sites || (!full && c.r > 1)) continue;
    const std::string what = label + "pruned r-SIG r=" + std::to_string(c.r) + " F=" + pt::format_double(c.F) + " " +
                             strictness(c.strict);
    ++t.cases;
    const PG::Influence_graph g =
        PG::make_r_sphere_of_influence_graph(pts, c.r, P::strict(c.strict).prune_factor(c.F));
    compare_influence_graph(what, g, o, c.r, c.strict, true, pr);
    if (!g.virtual_edges().empty()) ++t.virtual_cases;
    for (const auto& p : O::check_pruning(o.squared_lengths(g.edges), g.is_virtual, g.prune_threshold, c.F))
      pr.push_back(what + ": " + p);
    // real_edges() and virtual_edges() partition the edges.
    Edges both = g.real_edges();
    const Edges v = g.virtual_edges();
    both.insert(both.end(), v.begin(), v.end());
    std::sort(both.begin(), both.end());
    if (both != g.edges) pr.push_back(what + ": real_edges() and virtual_edges() do not partition edges");
    if (full && x.forms) {
      Edges out;
      PG::r_sphere_of_influence_graph(pts, c.r, std::back_inserter(out), P::strict(c.strict).prune_factor(c.F));
      compare_edges(what + " (output iterator: real edges)", out, g.real_edges(), pr);
      if (g.real_edge_list().edges != g.real_edges()) pr.push_back(what + ": real_edge_list() differs");
    }
    if (full && x.indices && c.r == 1) {
      for (PG::Spatial_index s : all_indices)
        compare_same(what + " Spatial_index::" + index_name(s),
                     PG::make_r_sphere_of_influence_graph(pts, c.r,
                                                          P::strict(c.strict).prune_factor(c.F).spatial_index(s)),
                     g, pr);
    }
  }

  if (full && x.forms && sites >= 2) {
    const std::string what = label + "r-SIG call forms";
    Edges out;
    Groups groups;
    PG::r_sphere_of_influence_graph(pts, 1, std::back_inserter(out),
                                    P::duplicate_groups_output(std::back_inserter(groups)));
    compare_edges(what + " r_sphere_of_influence_graph(out)", out, o.sphere_of_influence_graph(1, false), pr);
    if (groups != o.duplicate_groups()) pr.push_back(what + ": duplicate_groups_output differs");
    Edges out1;
    PG::sphere_of_influence_graph(pts, std::back_inserter(out1), P::strict(true));
    compare_edges(what + " sphere_of_influence_graph(out, strict)", out1, o.sphere_of_influence_graph(1, true), pr);
    compare_same(what + " make_sphere_of_influence_graph", PG::make_sphere_of_influence_graph(pts),
                 library_sig<CGAL::Sequential_tag>(pts, 1, false), pr);
    const bool dup = !o.duplicate_groups().empty();
    try {
      const auto g = PG::make_r_sphere_of_influence_graph(pts, 1, P::duplicates(PG::Duplicates_policy::reject));
      if (dup) pr.push_back(what + ": Duplicates_policy::reject did not throw on duplicates");
      else compare_influence_graph(what + " reject", g, o, 1, false, false, pr);
    } catch (const PG::Invalid_input&) {
      if (!dup) pr.push_back(what + ": Duplicates_policy::reject threw without duplicates");
    }
  }
}

template <std::size_t D, class Pts, class Radius>
void udg_case(const Pts& pts, const O::Influence_oracle& o, const Radius& R, const Q& R_exact, const std::string& label,
              bool full, const Extras& x, Tally& t, Problems& pr)
{
  using Seq = CGAL::Sequential_tag;
  for (bool strict : {false, true}) {
    const std::string what = label + "UDG R=" + pt::format_double(R_exact.get_d()) +
                             (R_exact == Q(R_exact.get_d()) ? "" : " (rational " + R_exact.get_str() + ")") + " " +
                             strictness(strict);
    ++t.cases;
    const Edges expected = o.unit_disk_graph(R_exact * R_exact, strict);
    if (strict && expected != o.unit_disk_graph(R_exact * R_exact, false)) ++t.ties;
    const PG::Edge_list g = PG::make_unit_disk_graph<Seq>(pts, R, P::strict(strict));
    compare_edge_list(what, g, expected, o, pr);
    if (!full) continue;
    if (x.indices) {
      for (PG::Spatial_index s : all_indices)
        compare_edge_list(what + " Spatial_index::" + index_name(s),
                          PG::make_unit_disk_graph<Seq>(pts, R, P::strict(strict).spatial_index(s)), expected, o, pr);
    }
#ifdef CGAL_LINKED_WITH_TBB
    if (x.parallel)
      compare_edge_list(what + " Parallel_tag", PG::make_unit_disk_graph<CGAL::Parallel_tag>(pts, R, P::strict(strict)),
                        expected, o, pr);
#endif
    if (x.forms) {
      Edges out;
      Groups groups;
      PG::unit_disk_graph<Seq>(pts, R, std::back_inserter(out),
                               P::strict(strict).duplicate_groups_output(std::back_inserter(groups)));
      compare_edges(what + " (output iterator)", out, expected, pr);
      if (groups != o.duplicate_groups()) pr.push_back(what + ": duplicate_groups_output differs");
    }
  }
}

// Radii for one input: exact inter-site distances whose root is a double (ties,
// where closed and strict differ), their neighbouring doubles, rounded roots of other
// distances, midpoints, and extreme magnitudes.
std::vector<double> udg_radii(const O::Influence_oracle& o, Engine& e, std::size_t index)
{
  std::vector<double> radii;
  const std::vector<Q> d = o.distinct_squared_distances();
  std::vector<double> ties, others;
  for (const Q& q : d) {
    const double root = O::length_of(q);
    for (double c : {root, std::nextafter(root, inf)})
      if (Q(c) * Q(c) == q) ties.push_back(c);
    others.push_back(root);
  }
  ties.erase(std::unique(ties.begin(), ties.end()), ties.end());
  if (!ties.empty()) {
    const double a = ties[std::size_t(pg_gen::random_int(e, 0, (long long)ties.size() - 1))];
    radii.push_back(a);
    radii.push_back(ties.front());
    radii.push_back(std::nextafter(a, inf));
    radii.push_back(std::nextafter(a, 0.0));
  }
  if (!others.empty()) {
    const std::size_t k = std::size_t(pg_gen::random_int(e, 0, (long long)others.size() - 1));
    radii.push_back(others[k]);
    if (k + 1 < others.size()) radii.push_back(0.5 * others[k] + 0.5 * others[k + 1]);
  }
  if (radii.empty()) radii.push_back(1.0);
  if (index % 10 == 0) {
    radii.push_back(1e300);                                 // R^2 is not a double
    radii.push_back(std::numeric_limits<double>::denorm_min()); // nor is this one
  }
  std::sort(radii.begin(), radii.end());
  radii.erase(std::unique(radii.begin(), radii.end()), radii.end());
  radii.erase(std::remove_if(radii.begin(), radii.end(), [](double r) { return !(r > 0) || !std::isfinite(r); }),
              radii.end());
  return radii;
}

// The nearest centroid neighbours against the oracle: the kd-tree (the default up to 8 dimensions),
// on some inputs also the scan, in parallel, and every row's first entry against the k-NN.
template <class Pts>
void ncn_checks(const Pts& pts, const O::Influence_oracle& o, const std::string& label, std::size_t k, bool full,
                const Extras& x, Tally& t, Problems& pr)
{
  using Seq = CGAL::Sequential_tag;
  const std::string what = label + "NCN k=" + std::to_string(k);
  ++t.cases;
  const auto rows = o.nearest_centroid_neighbors(k);
  const PG::Nearest_neighbor_lists l = PG::nearest_centroid_neighbors<Seq>(pts, k);
  compare_rows(what, l, o, k, rows, pr);
  const auto nearest = o.k_nearest_neighbors(1);
  for (std::size_t i = 0; i < o.number_of_points(); ++i)
    if (rows[i].front() != nearest[i].front()) {
      pr.push_back(what + ": the oracle's first centroid neighbour of " + std::to_string(i) + " is not its nearest");
      break;
    }
  if (!full || !x.indices) return;
  compare_rows(what + " scan",
               PG::internal::nearest_centroid_neighbors<Seq>(pts, k, CGAL::parameters::default_values(),
                                                             PG::internal::Centroid_search::scan),
               o, k, rows, pr);
#ifdef CGAL_LINKED_WITH_TBB
  if (x.parallel) compare_rows(what + " Parallel_tag", PG::nearest_centroid_neighbors<CGAL::Parallel_tag>(pts, k), o, k, rows, pr);
#endif
}

template <std::size_t D, class Pts>
void knn_checks_one_kernel(const Pts& pts, const O::Influence_oracle& o, const std::string& label, bool full,
                           const Extras& x, Tally& t, Problems& pr)
{
  using Seq = CGAL::Sequential_tag;
  const std::size_t sites = o.number_of_sites();
  for (std::size_t k : {std::size_t(1), std::size_t(3), std::size_t(8)}) {
    const std::string what = label + "k-NN k=" + std::to_string(k);
    ++t.cases;
    if (k >= sites) {
      ++t.throwing;
      expect_invalid(what, [&] { PG::k_nearest_neighbors<Seq>(pts, k); }, pr);
      expect_invalid(label + "NCN k=" + std::to_string(k), [&] { PG::nearest_centroid_neighbors<Seq>(pts, k); }, pr);
      expect_invalid(what + " graph", [&] { PG::make_k_nearest_neighbor_graph<Seq>(pts, k, PG::Knn_graph_kind::mutual); },
                     pr);
      continue;
    }
    const PG::Nearest_neighbor_lists l = PG::k_nearest_neighbors<Seq>(pts, k);
    compare_lists(what, l, o, k, pr);
    ncn_checks(pts, o, label, k, full, x, t, pr);
    if (k + 1 < sites) {
      // A tie at the k-th distance (broken by index) for some site?
      for (std::size_t rep : o.representatives()) {
        const auto order = o.neighbor_order(rep);
        if (o.squared_distance_between(rep, order[k - 1]) == o.squared_distance_between(rep, order[k])) {
          ++t.ties;
          break;
        }
      }
    }
    const std::pair<PG::Knn_graph_kind, O::Knn_kind> kinds[] = {{PG::Knn_graph_kind::symmetric, O::Knn_kind::symmetric},
                                                               {PG::Knn_graph_kind::mutual, O::Knn_kind::mutual}};
    for (const auto& kind : kinds) {
      const std::string wk = what + (kind.second == O::Knn_kind::symmetric ? " symmetric" : " mutual");
      const Edges expected = o.k_nearest_neighbor_graph(k, kind.second);
      compare_edge_list(wk, PG::k_nearest_neighbor_graph(l, kind.first), expected, o, pr);
      if (full && (x.forms || x.indices))
        compare_edge_list(wk + " make_k_nearest_neighbor_graph",
                          PG::make_k_nearest_neighbor_graph<Seq>(pts, k, kind.first), expected, o, pr);
      if (full && x.forms) {
        Edges out;
        Groups groups;
        PG::k_nearest_neighbor_graph<Seq>(pts, k, kind.first, std::back_inserter(out),
                                          P::duplicate_groups_output(std::back_inserter(groups)));
        compare_edges(wk + " (output iterator)", out, expected, pr);
        if (groups != o.duplicate_groups()) pr.push_back(wk + ": duplicate_groups_output differs");
      }
    }
    if (!full) continue;
    if (x.indices) {
            for (PG::Spatial_index s : all_indices)
        compare_lists(what + " Spatial_index::" + index_name(s), PG::k_nearest_neighbors<Seq>(pts, k, P::spatial_index(s)),
                      o, k, pr);
    }
#ifdef CGAL_LINKED_WITH_TBB
    if (x.parallel) {
      compare_lists(what + " Parallel_tag", PG::k_nearest_neighbors<CGAL::Parallel_tag>(pts, k), o, k, pr);
    }
#endif
  }
  if (full && x.forms && sites >= 2) {
    const bool dup = !o.duplicate_groups().empty();
    try {
      const auto l = PG::k_nearest_neighbors(pts, 1, P::duplicates(PG::Duplicates_policy::reject));
      if (dup) pr.push_back(label + "k-NN: Duplicates_policy::reject did not throw on duplicates");
      else compare_lists(label + "k-NN reject", l, o, 1, pr);
    } catch (const PG::Invalid_input&) {
      if (!dup) pr.push_back(label + "k-NN: Duplicates_policy::reject threw without duplicates");
    }
  }
}

enum class Graph { sig, udg, knn };

const char* graph_name(Graph g)
{
  switch (g) {
  case Graph::sig: return "r-SIG";
  case Graph::udg: return "UDG";
  default: return "k-NN";
  }
}

// All checks of one graph on one double input.
template <std::size_t D>
Problems check_input(Graph graph, const pg_gen::Named_points<D>& in, std::size_t index, Tally& t)
{
  Problems pr;
  guarded(
      [&] {
        const O::Influence_oracle o(in.points);
        t.max_sites = std::max(t.max_sites, o.number_of_sites());
        const Extras x = extras_for(index);
        t.indices += x.indices;
        t.parallel += x.parallel;
        const auto pts = to_kernel<Main_kernel<D>, D>(in.points);
        switch (graph) {
        case Graph::sig:
          sig_checks_one_kernel<D>(pts, o, "", true, x, t, pr);
          if (x.other_kernel) {
            ++t.other_kernel;
            sig_checks_one_kernel<D>(to_kernel<Other_kernel<D>, D>(in.points), o, "second kernel: ", false, x, t, pr);
            if constexpr (D <= 3)
              if (index % 11 == 0)
                sig_checks_one_kernel<D>(to_kernel<Cartesian, D>(in.points), o, "Simple_cartesian: ", false, x, t, pr);
          }
          break;
        case Graph::udg: {
          std::seed_seq seq{std::uint32_t(index), std::uint32_t(0xd15c), std::uint32_t(D)};
          Engine e(seq);
          const std::vector<double> radii = udg_radii(o, e, index);
          for (double R : radii) udg_case<D>(pts, o, R, Q(R), "", true, x, t, pr);
          if (x.other_kernel) {
            ++t.other_kernel;
            const auto other = to_kernel<Other_kernel<D>, D>(in.points);
            for (double R : radii) udg_case<D>(other, o, R, Q(R), "second kernel: ", false, x, t, pr);
            if constexpr (D <= 3) {
              // Rational radii, exact in Epeck: roots of squared distances that are
              // rational squares, and a radius that is not a double.
              std::vector<Q> rq;
              for (const Q& d : o.distinct_squared_distances()) {
                Q root;
                if (O::rational_sqrt(d, root)) rq.push_back(root);
              }
              if (!rq.empty()) rq.push_back(rq[std::size_t(pg_gen::random_int(e, 0, (long long)rq.size() - 1))] * Q(4, 3));
              rq.push_back(Q(radii.front()) / 3 + Q(radii.back()) / 3);
              for (auto& q : rq) q.canonicalize();
              if (rq.size() > 4) rq.erase(rq.begin() + 1, rq.end() - 3);
              for (const Q& R : rq)
                if (sgn(R) > 0) udg_case<D>(other, o, exact_ft(R), R, "Epeck: ", false, x, t, pr);
            }
          }
          break;
        }
        case Graph::knn:
          knn_checks_one_kernel<D>(pts, o, "", true, x, t, pr);
          if (x.other_kernel) {
            ++t.other_kernel;
            knn_checks_one_kernel<D>(to_kernel<Other_kernel<D>, D>(in.points), o, "second kernel: ", false, x, t, pr);
          }
          break;
        }
      },
      pr);
  return pr;
}

template <std::size_t D>
Tally sweep(Graph graph, std::size_t count, pg_gen::Named_points<D> (*input)(std::uint64_t, std::size_t) = nullptr,
            const char* title = "")
{
  if (!input) input = &influence_input<D>;
  const std::uint64_t s = pt::seed();
  Tally t;
  for (std::size_t i = pt::first_input(); i < pt::first_input() + count; ++i) {
    const auto in = input(s, i);
    current_input() = pt::describe(s, i, in);
    const Problems pr = check_input<D>(graph, in, i, t);
    ++t.inputs;
    if (!report(pt::describe(s, i, in), pr) && ++t.failures >= 10) {
      FAIL_CHECK("stopping after 10 failing inputs");
      break;
    }
  }
  std::cout << D << "D " << graph_name(graph) << title << " sweep: " << t.inputs << " inputs (up to " << t.max_sites
            << " sites), " << t.cases << " library-vs-oracle cases (" << t.throwing << " expecting Invalid_input), "
            << t.indices << " inputs also with every spatial index, " << t.parallel << " also in parallel, "
            << t.other_kernel << " also with a second kernel; " << t.ties
            << (graph == Graph::knn ? " cases with a tie at the k-th distance"
                                    : " strict cases differ from the closed graph (ties)");
  if (graph == Graph::sig) std::cout << ", " << t.virtual_cases << " pruned cases with virtual edges";
  std::cout << std::endl;
  return t;
}

// Exact rational input with Epeck (2D, 3D): all three graphs, rational radii.
template <std::size_t D>
Tally rational_sweep(std::size_t count)
{
  const std::uint64_t s = pt::seed();
  Tally t;
  for (std::size_t i = pt::first_input(); i < pt::first_input() + count; ++i) {
    const auto in = pg_gen::generate_rational<D>(s, i);
    current_input() = "exact input " + std::to_string(i) + " of seed " + std::to_string(s) + ", family " + in.family;
    Problems pr;
    guarded(
        [&] {
          const O::Influence_oracle o(in.points);
          const auto pts = to_epeck<D>(in.points);
          Extras x;
          x.indices = i % 3 == 0;
          x.parallel = have_parallel && i % 5 == 0;
          x.forms = i % 4 == 0;
          t.indices += x.indices;
          t.parallel += x.parallel;
          sig_checks_one_kernel<D>(pts, o, "Epeck rational: ", true, x, t, pr);
          knn_checks_one_kernel<D>(pts, o, "Epeck rational: ", true, x, t, pr);
          std::vector<Q> rq = {Q(1, 3), Q(2, 3), Q(1)};
          for (const Q& d : o.distinct_squared_distances()) {
            Q root;
            if (O::rational_sqrt(d, root)) rq.push_back(root);
          }
          for (auto& q : rq) q.canonicalize();
          std::sort(rq.begin(), rq.end());
          rq.erase(std::unique(rq.begin(), rq.end()), rq.end());
          if (rq.size() > 6) rq.erase(rq.begin() + 3, rq.end() - 3);
          for (const Q& R : rq) udg_case<D>(pts, o, exact_ft(R), R, "Epeck rational: ", true, x, t, pr);
        },
        pr);
    ++t.inputs;
    if (!pr.empty()) {
      std::string d = "exact input " + std::to_string(i) + " of seed " + std::to_string(s) + " (rerun: --pg-seed " +
                      std::to_string(s) + " --pg-first " + std::to_string(i) + " --pg-inputs 1), family " +
                      in.family + ":\n";
      for (std::size_t k = 0; k < in.points.size(); ++k) {
        d += "  [" + std::to_string(k) + "]";
        for (const auto& c : in.points[k]) d += " " + c.get_str();
        d += "\n";
      }
      report(d, pr);
      if (++t.failures >= 10) {
        FAIL_CHECK("stopping after 10 failing inputs");
        break;
      }
    }
  }
  std::cout << D << "D exact-input sweep (Epeck, rational coordinates and radii): " << t.inputs << " inputs, "
            << t.cases << " cases" << std::endl;
  return t;
}

// ---------------------------------------------------------------------------
// The hand-worked example: sites on a line at 0, 1, 2, 3, 4, 5 and 8.25
// ---------------------------------------------------------------------------
//
// r = 1: every radius is 1 except r_6 = 3.25. Edges: the five unit pairs, the four
// pairs at distance 2 (2 <= 1 + 1, a tie), 5-6 (3.25 <= 4.25) and 4-6 (4.25 <= 4.25,
// a tie). Strict: the unit pairs and 5-6.
//
// r = 2 (second nearest, distances with multiplicity): radii 2, 1, 1, 1, 1, 2, 4.25
// (site 1 has two sites at distance 1, so its second distance is 1). Closed edges:
// 0-1 0-2 0-3 1-2 1-3 2-3 2-4 2-5 3-4 3-5 3-6 4-5 4-6 5-6; the ties 0-3 (3 = 2 + 1),
// 1-3, 2-4 (2 = 1 + 1), 2-5 (3 = 1 + 2) and 3-6 (5.25 = 1 + 4.25) drop out when strict.
//
// Pruning the 1-SIG: the 11 lengths sorted are 1 1 1 1 1 2 2 2 2 3.25 4.25 (m = 11).
// Type 7: Q1 at h = 10 * 0.25 = 2.5: x[2] + 0.5 (x[3] - x[2]) = 1; Q3 at h = 7.5:
// x[7] + 0.5 (x[8] - x[7]) = 2; IQR = 1. So T = 2 + F:
//   F = 0    -> T = 2:    the four 2-edges, 5-6 and 4-6 are virtual (2 >= 2: ties are virtual);
//   F = 1    -> T = 3:    5-6 (3.25) and 4-6 (4.25) are virtual;
//   F = 1.25 -> T = 3.25: the same two (3.25 >= 3.25);
//   F = 1.5  -> T = 3.5:  only 4-6 is virtual.

template <std::size_t D>
pg_gen::Points<D> line_example()
{
  pg_gen::Points<D> p;
  for (double x : {0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 8.25}) {
    pg_gen::Point<D> q{};
    q[0] = x;
    p.push_back(q);
  }
  return p;
}

const Edges line_sig1_closed = {{0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}, {2, 4}, {3, 4}, {3, 5}, {4, 5}, {4, 6}, {5, 6}};
const Edges line_sig1_strict = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {5, 6}};
const Edges line_sig2_closed = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}, {2, 4},
                                {2, 5}, {3, 4}, {3, 5}, {3, 6}, {4, 5}, {4, 6}, {5, 6}};
const Edges line_sig2_strict = {{0, 1}, {0, 2}, {1, 2}, {2, 3}, {3, 4}, {3, 5}, {4, 5}, {4, 6}, {5, 6}};

struct Pruning_expectation {
  double F, T;
  Edges virtual_edges;
};

const std::vector<Pruning_expectation> line_pruning = {
    {0.0, 2.0, {{0, 2}, {1, 3}, {2, 4}, {3, 5}, {4, 6}, {5, 6}}},
    {1.0, 3.0, {{4, 6}, {5, 6}}},
    {1.25, 3.25, {{4, 6}, {5, 6}}},
    {1.5, 3.5, {{4, 6}}},
};

template <std::size_t D>
void check_line_example_with_library()
{
  using K = Main_kernel<D>;
  const auto pts = to_kernel<K, D>(line_example<D>());
  auto g1 = PG::make_sphere_of_influence_graph(pts);
  CHECK(g1.edges == line_sig1_closed);
  CHECK(g1.radius == std::vector<double>{1, 1, 1, 1, 1, 1, 3.25});
  CHECK(g1.radius_witness == std::vector<std::size_t>{1, 0, 1, 2, 3, 4, 5});
  CHECK(PG::make_sphere_of_influence_graph(pts, P::strict(true)).edges == line_sig1_strict);
  auto g2 = PG::make_r_sphere_of_influence_graph(pts, 2);
  CHECK(g2.edges == line_sig2_closed);
  CHECK(g2.radius == std::vector<double>{2, 1, 1, 1, 1, 2, 4.25});
  CHECK(g2.radius_witness == std::vector<std::size_t>{2, 2, 3, 4, 5, 3, 4});
  CHECK(PG::make_r_sphere_of_influence_graph(pts, 2, P::strict(true)).edges == line_sig2_strict);
  for (const auto& c : line_pruning) {
    INFO("F = " << c.F);
    const auto g = PG::make_sphere_of_influence_graph(pts, P::prune_factor(c.F));
    CHECK(g.edges == line_sig1_closed);
    CHECK(g.prune_threshold == Approx(c.T).epsilon(1e-12));
    CHECK(g.virtual_edges() == c.virtual_edges);
    CHECK(g.real_edges() == difference(line_sig1_closed, c.virtual_edges));
    Edges out;
    PG::sphere_of_influence_graph(pts, std::back_inserter(out), P::prune_factor(c.F));
    CHECK(out == g.real_edges());
  }
  // UDG R = 2 and kNN k = 2 on the same points.
  CHECK(PG::make_unit_disk_graph(pts, 2.0).edges ==
        Edges{{0, 1}, {0, 2}, {1, 2}, {1, 3}, {2, 3}, {2, 4}, {3, 4}, {3, 5}, {4, 5}});
  CHECK(PG::make_unit_disk_graph(pts, 2.0, P::strict(true)).edges == Edges{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}});
  const auto l = PG::k_nearest_neighbors(pts, 2);
  CHECK(l.neighbors == std::vector<std::size_t>{1, 2, 0, 2, 1, 3, 2, 4, 3, 5, 4, 3, 5, 4});
  CHECK(PG::k_nearest_neighbor_graph(l, PG::Knn_graph_kind::symmetric).edges ==
        Edges{{0, 1}, {0, 2}, {1, 2}, {2, 3}, {3, 4}, {3, 5}, {4, 5}, {4, 6}, {5, 6}});
  CHECK(PG::k_nearest_neighbor_graph(l, PG::Knn_graph_kind::mutual).edges ==
        Edges{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}});
}

template <std::size_t D>
void check_line_example_with_oracle()
{
  const O::Influence_oracle o(line_example<D>());
  CHECK(o.sphere_of_influence_graph(1, false) == line_sig1_closed);
  CHECK(o.sphere_of_influence_graph(1, true) == line_sig1_strict);
  CHECK(o.sphere_of_influence_graph(2, false) == line_sig2_closed);
  CHECK(o.sphere_of_influence_graph(2, true) == line_sig2_strict);
  const std::vector<Q> r2 = {4, 1, 1, 1, 1, 4, Q(289, 16)};
  const std::vector<std::size_t> w2 = {2, 2, 3, 4, 5, 3, 4};
  for (std::size_t i = 0; i < 7; ++i) {
    CHECK(o.squared_radius(i, 2) == r2[i]);
    CHECK(o.radius_witness(i, 2) == w2[i]);
    CHECK(o.squared_radius(i, 1) == (i == 6 ? Q(169, 16) : Q(1)));
  }
  CHECK(o.unit_disk_graph(4, false).size() == 9);
  CHECK(o.unit_disk_graph(4, true).size() == 5);
  CHECK(o.k_nearest_neighbor_graph(2, O::Knn_kind::mutual) == Edges{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}});
  CHECK(o.k_nearest_neighbor_graph(2, O::Knn_kind::symmetric).size() == 9);
  CHECK_THROWS(o.sphere_of_influence_graph(7, false));
  CHECK_THROWS(o.k_nearest_neighbors(0));
  // Pruning checker: the hand-worked classifications pass, wrong ones do not.
  const auto len2 = o.squared_lengths(line_sig1_closed);
  for (const auto& c : line_pruning) {
    std::vector<unsigned char> v(line_sig1_closed.size(), 0);
    for (std::size_t e = 0; e < v.size(); ++e)
      v[e] = std::find(c.virtual_edges.begin(), c.virtual_edges.end(), line_sig1_closed[e]) != c.virtual_edges.end();
    CHECK(O::check_pruning(len2, v, c.T, c.F).empty());
    CHECK_FALSE(O::check_pruning(len2, v, std::nextafter(c.T, 10.0) * (1 + 1e-11), c.F).empty());
    v.back() = !v.back();
    CHECK_FALSE(O::check_pruning(len2, v, c.T, c.F).empty());
  }
}

} // namespace

// ===========================================================================
// The oracle by itself
// ===========================================================================

TEST_CASE("oracle: the square-root-free sphere-of-influence test", "[oracle][2d]")
{
  // (a, b, c) = (D, r_p^2, r_q^2) with integer roots: d vs r_p + r_q.
  CHECK(O::sphere_of_influence_test(4, 1, 1, false));   // 2 <= 1 + 1
  CHECK_FALSE(O::sphere_of_influence_test(4, 1, 1, true));
  CHECK(O::sphere_of_influence_test(25, 9, 4, false));  // 5 <= 3 + 2
  CHECK_FALSE(O::sphere_of_influence_test(25, 9, 4, true));
  CHECK(O::sphere_of_influence_test(24, 9, 4, true));   // sqrt 24 < 5
  CHECK_FALSE(O::sphere_of_influence_test(26, 9, 4, false));
  CHECK(O::sphere_of_influence_test(13, 9, 4, true));   // a - b - c = 0
  CHECK(O::sphere_of_influence_test(2, 1, 1, true));    // a - b - c < 0
  CHECK(O::sphere_of_influence_test(Q(1, 4), Q(1, 16), Q(1, 16), false)); // 1/2 <= 1/4 + 1/4
  CHECK_FALSE(O::sphere_of_influence_test(Q(1, 4), Q(1, 16), Q(1, 16), true));
  // Against long double square roots, away from ties.
  pg_gen::Engine e(11);
  int compared = 0;
  for (int k = 0; k < 20000; ++k) {
    const double a = pg_gen::random_real(e, 0, 10), b = pg_gen::random_real(e, 0, 3), c = pg_gen::random_real(e, 0, 3);
    const long double gap = std::sqrt((long double)a) - std::sqrt((long double)b) - std::sqrt((long double)c);
    if (std::fabs(gap) < 1e-12L) continue;
    ++compared;
    const bool expected = gap < 0;
    if (O::sphere_of_influence_test(Q(a), Q(b), Q(c), false) != expected ||
        O::sphere_of_influence_test(Q(a), Q(b), Q(c), true) != expected)
      FAIL("sphere_of_influence_test disagrees with sqrt at " << a << " " << b << " " << c);
  }
  CHECK(compared > 19000);
}

TEST_CASE("oracle: quartiles, thresholds and exact roots", "[oracle][2d]")
{
  auto t7 = [](std::vector<long double> v, long double p) {
    std::sort(v.begin(), v.end());
    return O::type7_quantile(v, p);
  };
  CHECK(t7({1, 2, 3, 4}, 0.25L) == 1.75L);
  CHECK(t7({1, 2, 3, 4}, 0.75L) == 3.25L);
  CHECK(t7({3, 1, 2}, 0.25L) == 1.5L);
  CHECK(t7({7}, 0.75L) == 7);
  CHECK(O::reference_prune_threshold({}, 1) == std::numeric_limits<long double>::infinity());
  CHECK(O::reference_prune_threshold({1, 2, 3, 4}, 1) == 4.75L);
  CHECK(O::reference_prune_threshold({1, 1, 1, 1, 1, 2, 2, 2, 2, 3.25L, 4.25L}, 1.5L) == 3.5L);
  Q root;
  CHECK(O::rational_sqrt(Q(49, 9), root));
  CHECK(root == Q(7, 3));
  CHECK_FALSE(O::rational_sqrt(Q(2), root));
  CHECK(O::length_of(Q(2)) == std::sqrt(2.0));
  CHECK(O::length_of(Q(std::ldexp(9.0, 800))) == std::ldexp(3.0, 400));
  // Correct rounding: sqrt 2 = 1.41421356237309504880..., the nearest double is above
  // the truncated 53 bits; subnormal roots round at 2^-1074.
  CHECK(O::length_of(Q(2)) == 1.4142135623730951);
  const double t = std::numeric_limits<double>::denorm_min();
  CHECK(Q(t) * Q(std::ldexp(1.0, 1000)) * Q(std::ldexp(1.0, 74)) == 1);
  CHECK(O::length_of(Q(t) * Q(t) * 2) == t);          // 1.414 t rounds to t
  CHECK(O::length_of(Q(t) * Q(t) * 9) == 3 * t);
  CHECK(O::length_of(Q(t) * Q(t) * Q(25, 4)) == 2 * t); // 2.5 t: a tie, to even
  CHECK(O::length_of(Q(t) * Q(t) * Q(49, 4)) == 4 * t); // 3.5 t: a tie, to even
  CHECK(O::length_of(Q(std::ldexp(1.0, -1022)) * Q(std::ldexp(1.0, -1022))) == std::ldexp(1.0, -1022));
  CHECK(O::length_of(Q(std::numeric_limits<double>::max()) * Q(std::numeric_limits<double>::max())) ==
        std::numeric_limits<double>::max());
  CHECK(O::length_of(Q(0)) == 0);
  // Against std::sqrt (correctly rounded by IEEE 754) on random doubles.
  pg_gen::Engine e(17);
  for (int k = 0; k < 2000; ++k) {
    const double x = std::ldexp(pg_gen::random_real(e, 1, 2), int(pg_gen::random_int(e, -1000, 1000)));
    if (O::length_of(Q(x)) != std::sqrt(x)) FAIL("length_of(" << x << ")");
  }
}

TEST_CASE("oracle: the line example and duplicates by hand", "[oracle][2d]")
{
  check_line_example_with_oracle<2>();
  // Duplicates: groups, representatives, rows of duplicates.
  const pg_gen::Points<2> d = {{1, 1}, {0, 0}, {1, 1}, {2, 0}, {0, 0}, {0, 3}, {1, 1}};
  const O::Influence_oracle o(d);
  CHECK(o.number_of_sites() == 4);
  CHECK(o.duplicate_groups() == Groups{{0, 2, 6}, {1, 4}});
  CHECK(o.k_nearest_neighbors(1)[6] == std::vector<std::size_t>{1}); // (0,0) and (2,0) both at D = 2: lower index
  CHECK(o.k_nearest_neighbors(2)[4] == std::vector<std::size_t>{0, 3});
  CHECK(o.squared_radius(5, 1) == 5); // (0,3): nearest (1,1) at D = 5
  // Radii^2 2, 2, 2, 5 at sites 0, 1, 3, 5: even 3-5 (sqrt 13 <= sqrt 2 + sqrt 5) is an edge.
  CHECK(o.sphere_of_influence_graph(1, false) == Edges{{0, 1}, {0, 3}, {0, 5}, {1, 3}, {1, 5}, {3, 5}});
  CHECK(o.sphere_of_influence_graph(1, true) == Edges{{0, 1}, {0, 3}, {0, 5}, {1, 3}, {1, 5}, {3, 5}});
  // r = 2: radii^2 2, 4, 4, 9; every pair is an edge, 3-5 by a tie of the squared test (13 = 4 + 9).
  CHECK(o.sphere_of_influence_graph(2, false).size() == 6);
  CHECK(o.sphere_of_influence_graph(2, true).size() == 6);
}

TEST_CASE("oracle and library: nearest centroid neighbours by hand", "[oracle][2d]")
{
  // From (0,0): (1,0) is nearest; then r = 2p - (1,0) = (-1,0) makes (-1.5,0) nearest; then
  // r = 3p - (1,0) - (-1.5,0) = (0.5,0) makes (2,0) nearer than (0,3). The duplicate shares the row.
  const pg_gen::Points<2> p = {{0, 0}, {1, 0}, {2, 0}, {-1.5, 0}, {0, 3}, {0, 0}};
  const auto rows = O::Influence_oracle(p).nearest_centroid_neighbors(3);
  CHECK(rows[0] == std::vector<std::size_t>{1, 3, 2});
  CHECK(rows[4] == std::vector<std::size_t>{0, 1, 3}); // r = (0,6), then (-1,9)
  CHECK(rows[5] == rows[0]);
  // The cross around the origin: all four at distance 1 (lowest index), then the opposite arm
  // (distance 0 from r), then a tie at distance 1 again.
  const pg_gen::Points<2> c = {{0, 0}, {1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  const auto cross = O::Influence_oracle(c).nearest_centroid_neighbors(3);
  CHECK(cross[0] == std::vector<std::size_t>{1, 3, 2});
  const auto lp = PG::nearest_centroid_neighbors(to_kernel<Main_kernel<2>, 2>(p), 3);
  const auto lc = PG::nearest_centroid_neighbors(to_kernel<Main_kernel<2>, 2>(c), 3);
  for (std::size_t i = 0; i < p.size(); ++i) CHECK(lp.neighbors_of(i) == rows[i]);
  for (std::size_t i = 0; i < c.size(); ++i) CHECK(lc.neighbors_of(i) == cross[i]);
  CHECK(lp.duplicate_groups == Groups{{0, 5}});
  CHECK_THROWS_AS(PG::nearest_centroid_neighbors(to_kernel<Main_kernel<2>, 2>(c), 0), PG::Invalid_input);
  CHECK_THROWS_AS(PG::nearest_centroid_neighbors(to_kernel<Main_kernel<2>, 2>(c), 5), PG::Invalid_input);
}

// Larger inputs, where the quadratic oracle is too slow: the rows of sampled sites against the
// definition, on a grid with ties everywhere (kd-tree in 3D) and on 16D points (scan and kd-tree).
TEST_CASE("nearest centroid neighbours of sampled sites on larger inputs", "[3d][ncn]")
{
  std::vector<Main_kernel<3>::Point_3> grid;
  pg_gen::Points<3> raw;
  for (int x = 0; x < 16; ++x)
    for (int y = 0; y < 16; ++y)
      for (int z = 0; z < 12; ++z) {
        raw.push_back({double(x), double(y), double(z)});
        grid.emplace_back(x, y, z);
      }
  const O::Points exact = O::to_points(raw);
  const auto lists = PG::nearest_centroid_neighbors(grid, 6);
  pg_gen::Engine e(23);
  for (int s = 0; s < 40; ++s) {
    const std::size_t a = std::size_t(pg_gen::random_int(e, 0, (long long)raw.size() - 1));
    REQUIRE(lists.neighbors_of(a) == O::centroid_neighbors_of(exact, a, 6));
  }
  typedef CGAL::Epick_d<CGAL::Dimension_tag<16>> K16;
  std::vector<K16::Point_d> high;
  O::Points high_exact;
  for (int i = 0; i < 1500; ++i) {
    std::vector<double> c(16);
    for (double& x : c) x = std::round(pg_gen::random_real(e, -4, 4)) / 2; // many ties
    high.emplace_back(c.begin(), c.end());
    O::Point q;
    for (double x : c) q.push_back(O::Q(x));
    high_exact.push_back(q);
  }
  const auto scan = PG::nearest_centroid_neighbors(high, 4);
  REQUIRE(scan.duplicate_groups.empty()); // 9^16 cells: no duplicates with this seed
  CHECK(PG::nearest_centroid_neighbors(high, 4, P::spatial_index(PG::Spatial_index::kd_tree)).neighbors == scan.neighbors);
  for (int s = 0; s < 40; ++s) {
    const std::size_t a = std::size_t(pg_gen::random_int(e, 0, 1499));
    REQUIRE(scan.neighbors_of(a) == O::centroid_neighbors_of(high_exact, a, 4));
  }
}

TEST_CASE("oracle: the line example in 3D; filtered radii against the oracle", "[oracle][3d]")
{
  check_line_example_with_oracle<3>();
  pg_gen::Engine e(5);
  auto p = clustered<3>(e, 300);
  const auto exact = O::to_points(p);
  const O::Influence_oracle o(p);
  REQUIRE(o.number_of_sites() == 300);
  for (std::size_t r : {1, 3}) {
    const auto f = O::filtered_squared_radii<3>(p, exact, r);
    for (std::size_t i = 0; i < p.size(); ++i) REQUIRE(f[i] == o.squared_radius(i, r));
  }
  // And on a grid, where the r-th distances tie.
  const auto g = pg_gen::integer_grid<3>(4);
  const O::Influence_oracle og(g);
  const auto fg = O::filtered_squared_radii<3>(g, O::to_points(g), 3);
  for (std::size_t i = 0; i < g.size(); ++i) REQUIRE(fg[i] == og.squared_radius(i, 3));
}

TEST_CASE("oracle: the line example in 5D", "[oracle][5d]")
{
  check_line_example_with_oracle<5>();
  CHECK_THROWS_AS(O::to_points(std::vector<std::vector<double>>{{1, 2, 3, 4, 5}, {1, 2, 3, 4}}),
                  std::invalid_argument);
}

// ===========================================================================
// Library against the oracle: generated inputs
// ===========================================================================

TEST_CASE("2D: r-SIG equals the oracle", "[2d][sig]") { CHECK(sweep<2>(Graph::sig, pt::inputs(2000)).failures == 0); }
TEST_CASE("2D: UDG equals the oracle", "[2d][udg]") { CHECK(sweep<2>(Graph::udg, pt::inputs(2000)).failures == 0); }
TEST_CASE("2D: k-NN equals the oracle", "[2d][knn]") { CHECK(sweep<2>(Graph::knn, pt::inputs(2000)).failures == 0); }
TEST_CASE("3D: r-SIG equals the oracle", "[3d][sig]") { CHECK(sweep<3>(Graph::sig, pt::inputs(2000)).failures == 0); }
TEST_CASE("3D: UDG equals the oracle", "[3d][udg]") { CHECK(sweep<3>(Graph::udg, pt::inputs(2000)).failures == 0); }
TEST_CASE("3D: k-NN equals the oracle", "[3d][knn]") { CHECK(sweep<3>(Graph::knn, pt::inputs(2000)).failures == 0); }
TEST_CASE("5D: r-SIG equals the oracle", "[5d][sig]") { CHECK(sweep<5>(Graph::sig, pt::inputs(2000)).failures == 0); }
TEST_CASE("5D: UDG equals the oracle", "[5d][udg]") { CHECK(sweep<5>(Graph::udg, pt::inputs(2000)).failures == 0); }
TEST_CASE("5D: k-NN equals the oracle", "[5d][knn]") { CHECK(sweep<5>(Graph::knn, pt::inputs(2000)).failures == 0); }

TEST_CASE("2D: subnormal coordinates", "[2d][subnormal]")
{
  for (Graph g : {Graph::sig, Graph::udg, Graph::knn})
    CHECK(sweep<2>(g, pt::inputs(300), &subnormal_input<2>, " subnormal").failures == 0);
}

TEST_CASE("3D: subnormal coordinates", "[3d][subnormal]")
{
  for (Graph g : {Graph::sig, Graph::udg, Graph::knn})
    CHECK(sweep<3>(g, pt::inputs(300), &subnormal_input<3>, " subnormal").failures == 0);
}

TEST_CASE("5D: subnormal coordinates", "[5d][subnormal]")
{
  for (Graph g : {Graph::sig, Graph::udg, Graph::knn})
    CHECK(sweep<5>(g, pt::inputs(300), &subnormal_input<5>, " subnormal").failures == 0);
}

TEST_CASE("2D: exact rational input and radii with Epeck", "[2d][exact]")
{
  CHECK(rational_sweep<2>(pt::inputs(300)).failures == 0);
}

TEST_CASE("3D: exact rational input and radii with Epeck", "[3d][exact]")
{
  CHECK(rational_sweep<3>(pt::inputs(300)).failures == 0);
}

// ===========================================================================
// Pruning and the threshold function by hand
// ===========================================================================

TEST_CASE("2D: hand-worked r-SIG, pruning, UDG and k-NN on a line", "[2d][named]")
{
  check_line_example_with_library<2>();
}

TEST_CASE("3D: hand-worked r-SIG, pruning, UDG and k-NN on a line", "[3d][named]")
{
  check_line_example_with_library<3>();
}

TEST_CASE("5D: hand-worked r-SIG, pruning, UDG and k-NN on a line", "[5d][named]")
{
  check_line_example_with_library<5>();
}

TEST_CASE("2D: interquartile_prune_threshold on hand-worked values", "[2d][named]")
{
  using PG::interquartile_prune_threshold;
  CHECK(std::isinf(interquartile_prune_threshold({}, 1.0)));
  CHECK(interquartile_prune_threshold({}, 1.0) > 0);
  // One value: Q1 = Q3 = the value, IQR = 0.
  CHECK(interquartile_prune_threshold({5.0}, 1.0) == Approx(5.0).epsilon(1e-15));
  CHECK(interquartile_prune_threshold({5.0}, 1.5) == Approx(5.0).epsilon(1e-15));
  // {1, 2}: Q1 at h = 0.25 -> 1.25, Q3 at h = 0.75 -> 1.75, IQR = 0.5.
  CHECK(interquartile_prune_threshold({2.0, 1.0}, 1.0) == Approx(2.25).epsilon(1e-15));
  CHECK(interquartile_prune_threshold({2.0, 1.0}, 1.5) == Approx(2.5).epsilon(1e-15));
  // {3, 1, 2} (odd, unsorted): Q1 at h = 0.5 -> 1.5, Q3 at h = 1.5 -> 2.5, IQR = 1.
  CHECK(interquartile_prune_threshold({3.0, 1.0, 2.0}, 1.0) == Approx(3.5).epsilon(1e-15));
  CHECK(interquartile_prune_threshold({3.0, 1.0, 2.0}, 1.5) == Approx(4.0).epsilon(1e-15));
  // {1, 2, 3, 4} (even): Q1 at h = 0.75 -> 1.75, Q3 at h = 2.25 -> 3.25, IQR = 1.5.
  CHECK(interquartile_prune_threshold({4.0, 3.0, 2.0, 1.0}, 0.0) == Approx(3.25).epsilon(1e-15));
  CHECK(interquartile_prune_threshold({4.0, 3.0, 2.0, 1.0}, 1.0) == Approx(4.75).epsilon(1e-15));
  CHECK(interquartile_prune_threshold({4.0, 3.0, 2.0, 1.0}, 1.5) == Approx(5.5).epsilon(1e-15));
  // {10, 20, 30, 40, 1000} (five values, an outlier): Q1 at h = 1 -> 20, Q3 at h = 3 -> 40.
  CHECK(interquartile_prune_threshold({1000.0, 10.0, 40.0, 20.0, 30.0}, 1.0) == Approx(60.0).epsilon(1e-15));
  CHECK(interquartile_prune_threshold({1000.0, 10.0, 40.0, 20.0, 30.0}, 1.5) == Approx(70.0).epsilon(1e-15));
  // Equal values: IQR = 0.
  CHECK(interquartile_prune_threshold({2.0, 2.0, 2.0, 2.0, 2.0, 2.0}, 1.5) == Approx(2.0).epsilon(1e-15));
  // The lengths of the line example.
  CHECK(interquartile_prune_threshold({1, 1, 1, 1, 1, 2, 2, 2, 2, 3.25, 4.25}, 1.0) == Approx(3.0).epsilon(1e-15));
  // Against the oracle's long double computation on random vectors.
  pg_gen::Engine e(3);
  for (int k = 0; k < 500; ++k) {
    std::vector<double> v(std::size_t(pg_gen::random_int(e, 1, 60)));
    for (double& x : v) x = pg_gen::random_real(e, 0.0, 10.0);
    const double F = pg_gen::random_real(e, 0.0, 3.0);
    const long double ref = O::reference_prune_threshold(std::vector<long double>(v.begin(), v.end()), F);
    const double got = interquartile_prune_threshold(v, F);
    if (std::fabs((long double)got - ref) > 1e-12L * std::fabs(ref)) FAIL("threshold " << got << " vs " << (double)ref);
  }
}

// ===========================================================================
// Errors
// ===========================================================================

template <std::size_t D>
void check_invalid_parameters()
{
  Problems pr;
  using K = Main_kernel<D>;
  Engine e(1);
  const auto four = to_kernel<K, D>(pg_gen::random_subset(e, pg_gen::integer_grid<D>(2), 4));
  const double nan = std::nan("");
  expect_invalid("r = 0", [&] { PG::make_r_sphere_of_influence_graph(four, 0); }, pr);
  expect_invalid("r = sites", [&] { PG::make_r_sphere_of_influence_graph(four, 4); }, pr);
  expect_invalid("r > sites", [&] { PG::make_r_sphere_of_influence_graph(four, 100); }, pr);
  expect_invalid("prune factor < 0", [&] { PG::make_sphere_of_influence_graph(four, P::prune_factor(-1.0)); }, pr);
  expect_invalid("prune factor NaN", [&] { PG::make_sphere_of_influence_graph(four, P::prune_factor(nan)); }, pr);
  expect_invalid("prune factor inf", [&] { PG::make_sphere_of_influence_graph(four, P::prune_factor(inf)); }, pr);
  expect_invalid("k = 0", [&] { PG::k_nearest_neighbors(four, 0); }, pr);
  expect_invalid("k = sites", [&] { PG::k_nearest_neighbors(four, 4); }, pr);
  expect_invalid("k = sites (graph)",
                 [&] { PG::make_k_nearest_neighbor_graph(four, 4, PG::Knn_graph_kind::symmetric); }, pr);
  for (double R : {0.0, -0.0, -1.0, nan, inf, -inf})
    expect_invalid("R = " + pt::format_double(R), [&] { PG::make_unit_disk_graph(four, R); }, pr);
  // Fewer sites than r + 1 through duplicates: 4 points, 2 sites.
  pg_gen::Points<D> dup(4);
  dup[1][0] = 1;
  dup[3][0] = 1;
  const auto two_sites = to_kernel<K, D>(dup);
  expect_invalid("r = 2 with two sites", [&] { PG::make_r_sphere_of_influence_graph(two_sites, 2); }, pr);
  expect_invalid("k = 2 with two sites", [&] { PG::k_nearest_neighbors(two_sites, 2); }, pr);
  CHECK(PG::make_sphere_of_influence_graph(two_sites).edges == Edges{{0, 1}});
  CHECK(PG::k_nearest_neighbors(two_sites, 1).neighbors == std::vector<std::size_t>{1, 0, 1, 0});
  CHECK(PG::make_unit_disk_graph(two_sites, 1).edges == Edges{{0, 1}}); // an int radius converts to FT
  // Duplicates rejected.
  const auto reject = P::duplicates(PG::Duplicates_policy::reject);
  expect_invalid("reject (SIG)", [&] { PG::make_sphere_of_influence_graph(two_sites, reject); }, pr);
  expect_invalid("reject (UDG)", [&] { PG::make_unit_disk_graph(two_sites, 1.0, reject); }, pr);
  expect_invalid("reject (k-NN)", [&] { PG::k_nearest_neighbors(two_sites, 1, reject); }, pr);
  expect_invalid("reject (k-NN graph)",
                 [&] { PG::make_k_nearest_neighbor_graph(two_sites, 1, PG::Knn_graph_kind::mutual, reject); }, pr);
  // Non-finite coordinates.
  pg_gen::Points<D> bad = pg_gen::integer_grid<D>(2);
  bad[1][D - 1] = nan;
  const auto badp = to_kernel<K, D>(bad);
  expect_invalid("NaN coordinate (SIG)", [&] { PG::make_sphere_of_influence_graph(badp); }, pr);
  expect_invalid("NaN coordinate (UDG)", [&] { PG::make_unit_disk_graph(badp, 1.0); }, pr);
  expect_invalid("NaN coordinate (k-NN)", [&] { PG::k_nearest_neighbors(badp, 1); }, pr);
  bad[1][D - 1] = -inf;
  const auto badq = to_kernel<K, D>(bad);
  expect_invalid("-inf coordinate (SIG)", [&] { PG::make_sphere_of_influence_graph(badq); }, pr);
  expect_invalid("-inf coordinate (UDG)", [&] { PG::make_unit_disk_graph(badq, 1.0); }, pr);
  expect_invalid("-inf coordinate (k-NN)", [&] { PG::k_nearest_neighbors(badq, 1); }, pr);
  // Empty and single-point input: no UDG edges; the other graphs need more sites.
  const decltype(four) none;
  CHECK(PG::make_unit_disk_graph(none, 1.0).edges.empty());
  expect_invalid("SIG of no points", [&] { PG::make_sphere_of_influence_graph(none); }, pr);
  expect_invalid("k-NN of no points", [&] { PG::k_nearest_neighbors(none, 1); }, pr);
  report(std::to_string(D) + "D invalid parameters:\n", pr);
}

TEST_CASE("2D: invalid parameters and input", "[2d][named]") { check_invalid_parameters<2>(); }
TEST_CASE("3D: invalid parameters and input", "[3d][named]") { check_invalid_parameters<3>(); }
TEST_CASE("5D: invalid parameters and input", "[5d][named]")
{
  check_invalid_parameters<5>();
  // Dynamic dimension: points of different dimensions are invalid.
  std::vector<Kdyn::Point_d> mixed;
  const double a[] = {0, 0, 0, 0, 0}, b[] = {1, 0, 0, 0};
  mixed.emplace_back(std::begin(a), std::end(a));
  mixed.emplace_back(std::begin(b), std::end(b));
  mixed.emplace_back(std::begin(a) + 1, std::end(a));
  Problems pr;
  expect_invalid("mixed dimensions (SIG)", [&] { PG::make_sphere_of_influence_graph(mixed); }, pr);
  expect_invalid("mixed dimensions (UDG)", [&] { PG::make_unit_disk_graph(mixed, 1.0); }, pr);
  expect_invalid("mixed dimensions (k-NN)", [&] { PG::k_nearest_neighbors(mixed, 1); }, pr);
  report("5D dynamic-dimension points of dimensions 5, 4, 4:\n", pr);
}

// ===========================================================================
// Edge-count bounds on larger inputs (library only)
// ===========================================================================

TEST_CASE("2D: the 1-SIG has at most 17.5 n edges", "[2d][bound]")
{
  pg_gen::Engine e(pt::seed() + 2);
  const std::vector<std::pair<std::string, pg_gen::Points<2>>> inputs = {
      {"uniform 20000", pg_gen::uniform_doubles<2>(e, 20000)},
      {"grid 120x120", pg_gen::integer_grid<2>(120)},
      {"clustered 10000", clustered<2>(e, 10000)},
      {"small integers 5000 in [0,40]^2", pg_gen::integer_points_2(e, 5000, 40)},
  };
  for (const auto& in : inputs) {
    const auto pts = to_kernel<Epick, 2>(in.second);
    for (bool strict : {false, true}) {
      const auto g = PG::make_sphere_of_influence_graph(pts, P::strict(strict));
      std::size_t n = in.second.size();
      for (const auto& gr : g.duplicate_groups) n -= gr.size() - 1;
      INFO(in.first << " " << strictness(strict) << ": " << g.edges.size() << " edges, " << n << " sites");
      std::cout << "2D 1-SIG " << strictness(strict) << " on " << in.first << ": " << g.edges.size() << " edges = "
                << double(g.edges.size()) / double(n) << " n" << std::endl;
      CHECK(double(g.edges.size()) <= 17.5 * double(n));
    }
  }
}

TEST_CASE("3D: r-SIG edge counts are at most c r n", "[3d][bound]")
{
  pg_gen::Engine e(pt::seed() + 3);
  const std::vector<std::pair<std::string, pg_gen::Points<3>>> inputs = {
      {"uniform 20000", pg_gen::uniform_doubles<3>(e, 20000)},
      {"grid 20^3", pg_gen::integer_grid<3>(20)},
      {"clustered 10000", clustered<3>(e, 10000)},
  };
  for (const auto& in : inputs) {
    const auto pts = to_kernel<Epick, 3>(in.second);
    for (std::size_t r : {1, 2, 3, 8}) {
      const auto g = PG::make_r_sphere_of_influence_graph(pts, r);
      const std::size_t n = in.second.size(); // all distinct
      REQUIRE(g.duplicate_groups.empty());
      std::cout << "3D " << r << "-SIG on " << in.first << ": " << g.edges.size() << " edges = "
                << double(g.edges.size()) / double(r * n) << " r n" << std::endl;
      CHECK(double(g.edges.size()) <= sig_bound_constant_other * double(r * n));
    }
  }
}

// ===========================================================================
// Clustered data: half the points in a cube 1e-6 the size of the bounding box
// ===========================================================================

// Inputs that take the unit disk graph's sparse grid: most points in a cube of side 1e-6, so that
// the dense grid's cell of the cluster holds far more than its limit and finer dense cells would be
// too many. Half of the inputs put the cluster on a lattice of spacing 2^-24 (exact in double, many
// duplicates) with R a multiple of the spacing, so that distances tie with R.
template <std::size_t D>
void check_sparse_grid_udg(std::size_t inputs)
{
  using namespace pg_gen;
  Engine e(pt::seed() + 31000 + D);
  const double spacing = std::ldexp(1.0, -24);
  Problems pr;
  std::size_t edges = 0, ties = 0;
  for (std::size_t t = 0; t < inputs && pr.empty(); ++t) {
    const std::size_t n = small_size(e, 150, 400), inside = n - n / 8;
    const bool lattice = coin(e);
    Points<D> p;
    double R;
    if (!lattice) {
      p = clustered<D>(e, n, inside);
      R = random_real(e, 1e-8, 4e-7);
    } else {
      p = uniform_doubles<D>(e, n - inside, 0.0, 1.0);
      Point<D> corner;
      for (std::size_t c = 0; c < D; ++c) corner[c] = std::round(random_real(e, 0.2, 0.8) / spacing) * spacing;
      for (std::size_t k = 0; k < inside; ++k) {
        const Point<D> q = random_integer_point<D>(e, 0, 6);
        Point<D> x;
        for (std::size_t c = 0; c < D; ++c) x[c] = corner[c] + q[c] * spacing; // exact
        p.push_back(x);
      }
      shuffle(e, p);
      R = spacing * double(small_size(e, 1, 3));
    }
    const auto pts = to_kernel<Epick, D>(p);
    {
      // the structure unit_disk_graph() builds for this input
      namespace I = PG::internal;
      const auto input = I::read_input_sites(pts, CGAL::parameters::default_values());
      const I::Approximate_frame frame = I::frame_of(input);
      const auto sites = I::make_unit_disk_sites<CGAL::Sequential_tag>(input, frame, I::radius_in_frame(frame, {R, R}).second,
                                                                       PG::Spatial_index::automatic);
      if (std::string(sites->structure_name()) != "sparse grid")
        pr.push_back("input " + std::to_string(t) + " took the " + sites->structure_name() + ", not the sparse grid");
    }
    const O::Influence_oracle o(p);
    for (bool strict : {false, true}) {
      const std::string what = "input " + std::to_string(t) + " (" + (lattice ? "lattice" : "random") + " cluster, " +
                               std::to_string(n) + " points) UDG R=" + pt::format_double(R) + " " + strictness(strict);
      const Edges expected = o.unit_disk_graph(Q(R) * Q(R), strict);
      if (strict && expected != o.unit_disk_graph(Q(R) * Q(R), false)) ++ties;
      edges += expected.size();
      compare_edge_list(what, PG::make_unit_disk_graph(pts, R, P::strict(strict)), expected, o, pr);
#ifdef CGAL_LINKED_WITH_TBB
      compare_edge_list(what + " Parallel_tag", PG::make_unit_disk_graph<CGAL::Parallel_tag>(pts, R, P::strict(strict)),
                        expected, o, pr);
#endif
    }
  }
  std::cout << D << "D sparse-grid UDG: " << inputs << " inputs, " << edges << " oracle edges, " << ties
            << " with ties at R" << std::endl;
  CHECK(ties > 0);
  report(std::to_string(D) + "D clustered UDG on the sparse grid (seed " + std::to_string(pt::seed()) + "):\n", pr);
}

TEST_CASE("2D: clustered UDG on the sparse grid equals the oracle", "[2d][clustered][udg]") { check_sparse_grid_udg<2>(60); }
TEST_CASE("3D: clustered UDG on the sparse grid equals the oracle", "[3d][clustered][udg]") { check_sparse_grid_udg<3>(60); }

TEST_CASE("3D: clustered input, all spatial indices, checked on sampled sites", "[3d][clustered]")
{
  pg_gen::Engine e(pt::seed() + 20000);
  pg_gen::Points<3> in = clustered<3>(e, 20000);
  current_input() = "the 3D clustered input of 20000 points (seed " + std::to_string(pt::seed()) + ")";
  {
    auto sorted = in;
    std::sort(sorted.begin(), sorted.end());
    REQUIRE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()); // distinct
  }
  const auto pts = to_kernel<Epick, 3>(in);
  const std::size_t r = 2, k = 8;
  const double R = 5e-8; // about the spacing inside the cluster; no edge between spread points
  const double F = 1.0;
  std::vector<PG::Influence_graph> sig;
  std::vector<PG::Edge_list> udg;
  std::vector<PG::Nearest_neighbor_lists> knn;
  for (PG::Spatial_index s : all_indices) {
    sig.push_back(PG::make_r_sphere_of_influence_graph(pts, r, P::prune_factor(F).spatial_index(s)));
    udg.push_back(PG::make_unit_disk_graph(pts, R, P::spatial_index(s)));
    knn.push_back(PG::k_nearest_neighbors(pts, k, P::spatial_index(s)));
  }
  Problems pr;
  for (std::size_t a = 1; a < 3; ++a) {
    const std::string w = std::string(index_name(all_indices[a])) + " vs " + index_name(all_indices[0]);
    compare_same("clustered r-SIG " + w, sig[a], sig[0], pr);
    if (udg[a].edges != udg[0].edges) pr.push_back("clustered UDG " + w + ": edges differ");
    if (knn[a].neighbors != knn[0].neighbors) pr.push_back("clustered k-NN " + w + ": lists differ");
  }
  std::cout << "3D clustered: 20000 points, " << r << "-SIG " << sig[0].edges.size() << " edges, UDG(R=5e-8) "
            << udg[0].edges.size() << " edges" << std::endl;

  // The oracle on sampled sites: exact r_p^2 of every point (filtered quadratic scan,
  // exact ranking), then for each sampled site its exact distances to all points.
  const O::Points exact = O::to_points(in);
  const std::vector<Q> radii2 = O::filtered_squared_radii<3>(in, exact, r);
  const Q R2 = Q(R) * Q(R);
  std::vector<std::size_t> sample;
  {
    std::vector<std::size_t> inside, outside;
    // The cluster: points with an exact neighbour within 1e-5 (spread points are ~0.05 apart).
    for (std::size_t i = 0; i < in.size(); ++i) (radii2[i] < Q(1e-10) ? inside : outside).push_back(i);
    CHECK(inside.size() >= 9000);
    for (std::size_t i : pg_gen::random_subset(e, inside, 12)) sample.push_back(i);
    for (std::size_t i : pg_gen::random_subset(e, outside, 12)) sample.push_back(i);
  }
  std::vector<std::vector<std::size_t>> sig_adj(in.size()), udg_adj(in.size());
  std::set<std::size_t> sampled(sample.begin(), sample.end());
  for (const auto& ed : sig[0].edges)
    for (std::size_t v : {ed.first, ed.second})
      if (sampled.count(v)) sig_adj[v].push_back(ed.first + ed.second - v);
  for (const auto& ed : udg[0].edges)
    for (std::size_t v : {ed.first, ed.second})
      if (sampled.count(v)) udg_adj[v].push_back(ed.first + ed.second - v);
  for (std::size_t p : sample) {
    const std::vector<Q> row = O::squared_distances_from(exact, p);
    const auto nearest = O::nearest_from_row(row, p, std::max(k, r));
    const std::string w = "clustered site " + std::to_string(p) + ": ";
    if (row[nearest[r - 1]] != radii2[p]) pr.push_back(w + "the two oracle computations of r_p differ");
    if (sig[0].radius_witness[p] != nearest[r - 1])
      pr.push_back(w + "radius_witness " + std::to_string(sig[0].radius_witness[p]) + ", expected " +
                   std::to_string(nearest[r - 1]));
    check_radius(sig[0].radius[p], radii2[p], w + "radius");
    std::vector<std::size_t> sig_expected, udg_expected;
    for (std::size_t q = 0; q < in.size(); ++q) {
      if (q == p) continue;
      if (O::sphere_of_influence_test(row[q], radii2[p], radii2[q], false)) sig_expected.push_back(q);
      if (O::unit_disk_test(row[q], R2, false)) udg_expected.push_back(q);
    }
    std::sort(sig_adj[p].begin(), sig_adj[p].end());
    std::sort(udg_adj[p].begin(), udg_adj[p].end());
    if (sig_adj[p] != sig_expected)
      pr.push_back(w + "r-SIG neighbours " + describe_row(sig_adj[p]) + ", expected " + describe_row(sig_expected));
    if (udg_adj[p] != udg_expected)
      pr.push_back(w + "UDG neighbours " + describe_row(udg_adj[p]) + ", expected " + describe_row(udg_expected));
    const std::vector<std::size_t> knn_expected(nearest.begin(), nearest.begin() + std::ptrdiff_t(k));
    if (knn[0].neighbors_of(p) != knn_expected)
      pr.push_back(w + "k-NN " + describe_row(knn[0].neighbors_of(p)) + ", expected " + describe_row(knn_expected));
  }
  std::cout << "3D clustered: " << sample.size() << " sampled sites checked against all 20000 points" << std::endl;
  // The pruning of all edges, from their exact lengths.
  {
    std::vector<Q> len2;
    for (const auto& ed : sig[0].edges) len2.push_back(O::squared_distance(exact[ed.first], exact[ed.second]));
    for (const auto& p : O::check_pruning(len2, sig[0].is_virtual, sig[0].prune_threshold, F))
      pr.push_back("clustered r-SIG pruned with F = 1: " + p);
    std::cout << "3D clustered: threshold " << pt::format_double(sig[0].prune_threshold) << ", "
              << sig[0].virtual_edges().size() << " virtual edges" << std::endl;
  }
  report("3D clustered input (seed " + std::to_string(pt::seed()) + "):\n", pr);
}

TEST_CASE("3D: mostly clustered input, pruning from exact lengths", "[3d][clustered]")
{
  // 7/8 of 4000 points in the cube: the quartiles of the edge lengths are lengths
  // inside the cluster, about 1e-8 while the bounding box is about 1.
  pg_gen::Engine e(pt::seed() + 4000);
  const pg_gen::Points<3> in = clustered<3>(e, 4000, 3500);
  current_input() = "the 3D mostly clustered input of 4000 points (seed " + std::to_string(pt::seed()) + ")";
  const auto pts = to_kernel<Epick, 3>(in);
  const O::Points exact = O::to_points(in);
  Problems pr;
  for (double F : {1.0, 1.5})
    for (PG::Spatial_index s : all_indices) {
      const auto g = PG::make_sphere_of_influence_graph(pts, P::prune_factor(F).spatial_index(s));
      std::vector<Q> len2;
      for (const auto& ed : g.edges) len2.push_back(O::squared_distance(exact[ed.first], exact[ed.second]));
      for (const auto& p : O::check_pruning(len2, g.is_virtual, g.prune_threshold, F))
        pr.push_back("F = " + pt::format_double(F) + " " + index_name(s) + ": " + p);
      std::cout << "3D mostly clustered, F = " << F << ", " << index_name(s) << ": threshold "
                << pt::format_double(g.prune_threshold) << ", " << g.virtual_edges().size() << " of "
                << g.edges.size() << " edges virtual" << std::endl;
    }
  report(current_input() + ":\n", pr);
}

// Runs last (Catch2 runs test cases in declaration order by default): the radius
// tallies of all the test cases run before.
TEST_CASE("2D, 3D, 5D: reported radii are r_p rounded to double", "[2d][3d][5d][radius]")
{
  const Radius_tally& rt = radius_tally();
  std::cout << "radii: " << rt.checked << " checked against the exact r_p; " << rt.rounding.off
            << " more than one ulp off, " << rt.gross.off << " of them also more than 1e-12 relative" << std::endl;
  {
    INFO("worst rounding error: " << rt.rounding.worst_example);
    CHECK(rt.rounding.off == 0);
  }
  {
    INFO("worst gross error: " << rt.gross.worst_example);
    CHECK(rt.gross.off == 0);
  }
}

int main(int argc, char* argv[]) { return pt::run_catch(argc, argv); }
