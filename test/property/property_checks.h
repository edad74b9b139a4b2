// The property checks shared by the 2D and 3D test files: every graph of the library
// against the brute-force oracle, edge for edge, plus the structural invariants
// (inclusion chain, beta monotonicity, policies, triangulation counts).

#ifndef PG_PROPERTY_CHECKS_H
#define PG_PROPERTY_CHECKS_H

#include "property_test_support.h"

#include "generators/point_generators.h"
#include "generators/rational_generators.h"
#include "oracle/exact_oracle.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#include <CGAL/tags.h>

#include <CGAL/proximity_graphs.h>

#include <array>
#include <iterator>
#include <string>
#include <type_traits>
#include <vector>

namespace pg_property_test {

namespace PG = CGAL::Proximity_graphs;
using pg_oracle::Edges;
using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

// The lune parameters checked everywhere; all are exact doubles.
constexpr std::array<double, 4> betas = {1.0, 1.5, 2.0, 3.0};
constexpr std::size_t beta_1 = 0, beta_2 = 2;

template <class K, std::size_t D>
using Kernel_point = std::conditional_t<D == 2, typename K::Point_2, typename K::Point_3>;

// Exact conversion of rationals into an exact kernel (double points: to_kernel of
// property_test_support.h).
template <class K, std::size_t D>
std::vector<Kernel_point<K, D>> to_kernel(const pg_gen::Rational_points<D>& in)
{
  using ET = typename K::FT::ET;
  auto ft = [](const mpq_class& q) { return typename K::FT(ET(q.get_mpq_t())); };
  std::vector<Kernel_point<K, D>> out;
  for (const auto& p : in) {
    if constexpr (D == 2) out.emplace_back(ft(p[0]), ft(p[1]));
    else out.emplace_back(ft(p[0]), ft(p[1]), ft(p[2]));
  }
  return out;
}

inline PG::Neighborhood policy(bool closed)
{
  return closed ? PG::Neighborhood::closed : PG::Neighborhood::open;
}

inline const char* policy_name(bool closed) { return closed ? "closed" : "open"; }

// Every graph once, as the oracle or the library computes it. Index [c] is the
// policy: 0 open, 1 closed.
struct All_graphs {
  Edges delaunay;
  Edges gabriel[2];
  Edges rng[2];
  Edges beta[betas.size()][2];
  Edges mst;
  std::vector<std::vector<std::size_t>> duplicate_groups;
};

template <class Points>
All_graphs oracle_graphs(const Points& in, const std::vector<pg_oracle::Q>& beta_values)
{
  const auto pts = pg_oracle::to_rational(in);
  All_graphs g;
  g.delaunay = pg_oracle::delaunay_graph(pts);
  for (int c = 0; c < 2; ++c) {
    g.gabriel[c] = pg_oracle::gabriel(pts, c == 1);
    g.rng[c] = pg_oracle::rng(pts, c == 1);
    for (std::size_t b = 0; b < beta_values.size(); ++b)
      g.beta[b][c] = pg_oracle::beta_skeleton(pts, beta_values[b], c == 1);
  }
  g.mst = pg_oracle::mst(pts);
  g.duplicate_groups = pg_oracle::merge_duplicates(pts).duplicate_groups;
  return g;
}

inline std::vector<pg_oracle::Q> default_oracle_betas()
{
  std::vector<pg_oracle::Q> v;
  for (double b : betas) v.emplace_back(b);
  return v;
}

// Checks that an Edge_list is well formed and returns its edges.
inline Edges edges_of(const PG::Edge_list& l, std::size_t n, std::vector<std::string>& problems,
                      const std::string& what)
{
  if (l.number_of_points != n) problems.push_back(what + ": number_of_points " + std::to_string(l.number_of_points));
  for (std::size_t k = 0; k < l.edges.size(); ++k) {
    const auto& e = l.edges[k];
    if (!(e.first < e.second) || e.second >= n || (k > 0 && !(l.edges[k - 1] < e)))
      problems.push_back(what + ": edges not sorted pairs i<j of input indices");
  }
  return Edges(l.edges.begin(), l.edges.end());
}

template <class Tag, class Pts, class Beta>
All_graphs library_graphs(const Pts& pts, const std::vector<Beta>& beta_values,
                          std::vector<std::string>& problems)
{
  namespace P = PG::parameters;
  const std::size_t n = pts.size();
  All_graphs g;
  const PG::Edge_list dg = PG::make_delaunay_graph<Tag>(pts);
  g.delaunay = edges_of(dg, n, problems, "delaunay_graph");
  g.duplicate_groups = dg.duplicate_groups;
  auto same_groups = [&](const PG::Edge_list& l, const std::string& what) {
    if (l.duplicate_groups != g.duplicate_groups) problems.push_back(what + ": duplicate groups differ");
  };
  for (int c = 0; c < 2; ++c) {
    const std::string pol = policy_name(c == 1);
    const auto gg = PG::make_gabriel_graph<Tag>(pts, P::neighborhood(policy(c == 1)));
    g.gabriel[c] = edges_of(gg, n, problems, "gabriel " + pol);
    same_groups(gg, "gabriel " + pol);
    const auto rng = PG::make_relative_neighborhood_graph<Tag>(pts, P::neighborhood(policy(c == 1)));
    g.rng[c] = edges_of(rng, n, problems, "rng " + pol);
    same_groups(rng, "rng " + pol);
    for (std::size_t b = 0; b < beta_values.size(); ++b) {
      const auto bs = PG::make_beta_skeleton<Tag>(pts, beta_values[b], P::neighborhood(policy(c == 1)));
      g.beta[b][c] = edges_of(bs, n, problems, "beta_skeleton " + pol);
      same_groups(bs, "beta_skeleton " + pol);
    }
  }
  const auto mst = PG::make_euclidean_minimum_spanning_tree<Tag>(pts);
  g.mst = edges_of(mst, n, problems, "mst");
  same_groups(mst, "mst");
  return g;
}

// Reports the difference of two edge lists under a graph name.
inline void compare(const std::string& what, const Edges& library, const Edges& oracle,
                    std::vector<std::string>& problems)
{
  compare_edges(what, library, oracle, problems);
}

inline void compare_all(const std::string& label, const All_graphs& lib, const All_graphs& ora,
                        const std::vector<std::string>& beta_names, std::vector<std::string>& problems)
{
  compare(label + "delaunay_graph", lib.delaunay, ora.delaunay, problems);
  for (int c = 0; c < 2; ++c) {
    const std::string pol = std::string(" (") + policy_name(c == 1) + ")";
    compare(label + "gabriel" + pol, lib.gabriel[c], ora.gabriel[c], problems);
    compare(label + "rng" + pol, lib.rng[c], ora.rng[c], problems);
    for (std::size_t b = 0; b < beta_names.size(); ++b)
      compare(label + "beta_skeleton beta=" + beta_names[b] + pol, lib.beta[b][c], ora.beta[b][c], problems);
  }
  compare(label + "mst", lib.mst, ora.mst, problems);
  if (lib.duplicate_groups != ora.duplicate_groups) problems.push_back(label + "duplicate groups differ");
}

inline void require_subset(const std::string& what, const Edges& a, const Edges& b,
                           std::vector<std::string>& problems)
{
  if (!pg_oracle::is_subset(a, b))
    problems.push_back("inclusion " + what + " fails: " + describe_edges(pg_oracle::difference(a, b)));
}

// Invariants that hold on every input (applied to the library's graphs).
inline void check_invariants(const All_graphs& g, std::size_t sites, std::vector<std::string>& problems)
{
  require_subset("MST in RNG(open)", g.mst, g.rng[0], problems);
  require_subset("RNG(open) in GG(closed)", g.rng[0], g.gabriel[1], problems);
  require_subset("GG(closed) in GG(open)", g.gabriel[1], g.gabriel[0], problems);
  require_subset("GG(open) in DG", g.gabriel[0], g.delaunay, problems);
  require_subset("RNG(closed) in RNG(open)", g.rng[1], g.rng[0], problems);
  for (int c = 0; c < 2; ++c) {
    if (g.beta[beta_1][c] != g.gabriel[c]) problems.push_back(std::string("beta=1 differs from GG ") + policy_name(c == 1));
    if (g.beta[beta_2][c] != g.rng[c]) problems.push_back(std::string("beta=2 differs from RNG ") + policy_name(c == 1));
    for (std::size_t b = 1; b < betas.size(); ++b)
      require_subset("beta monotonicity", g.beta[b][c], g.beta[b - 1][c], problems);
  }
  for (std::size_t b = 0; b < betas.size(); ++b) {
    require_subset("beta closed in open", g.beta[b][1], g.beta[b][0], problems);
    if (betas[b] > 1) require_subset("beta>1 in GG(closed)", g.beta[b][0], g.gabriel[1], problems);
  }
  if (g.mst.size() != (sites == 0 ? 0 : sites - 1)) problems.push_back("MST is not a spanning tree");
}

// The triangulation edges: between GG(closed) and the Delaunay graph, and the right
// number of edges for a triangulation of the sites when that number is determined
// (planar sets: 3n - 3 - h, h the sites on the hull boundary; collinear: n - 1).
template <std::size_t D, class Points>
void check_triangulation_edges(const Edges& dt, const Points& in, const All_graphs& ora,
                               const std::string& family, std::vector<std::string>& problems)
{
  require_subset("GG(closed) in triangulation", ora.gabriel[1], dt, problems);
  require_subset("triangulation in DG", dt, ora.delaunay, problems);
  const auto pts = pg_oracle::to_rational(in);
  const std::size_t n = pg_oracle::number_of_sites(pts);
  bool planar = (D == 2);
  if constexpr (D == 3) planar = pg_oracle::all_coplanar(pts);
  std::size_t expected = std::size_t(-1);
  if (n < 2) expected = 0;
  else if (pg_oracle::all_collinear<D>(pts)) expected = n - 1;
  else if (planar) expected = 3 * n - 3 - pg_oracle::hull_boundary_count_planar<D>(pts);
  if (expected != std::size_t(-1) && dt.size() != expected)
    problems.push_back("triangulation has " + std::to_string(dt.size()) + " edges, expected " +
                       std::to_string(expected));
  // Random doubles are in general position (with probability one): there the
  // triangulation is the Delaunay graph.
  if ((family == "uniform" || family == "uniform-large") && dt != ora.delaunay)
    problems.push_back("triangulation differs from DG on a random input");
}

// Output-iterator and named-parameter forms must agree with the make_ forms.
template <class Tag, class Pts>
void check_output_iterator_forms(const Pts& pts, const All_graphs& lib, std::vector<std::string>& problems)
{
  namespace P = PG::parameters;
  auto collect = [](auto f) {
    Edges e;
    f(std::back_inserter(e));
    return e;
  };
  compare("delaunay_graph(out)", collect([&](auto out) { PG::delaunay_graph<Tag>(pts, out); }), lib.delaunay, problems);
  for (int c = 0; c < 2; ++c) {
    const auto np = P::neighborhood(policy(c == 1));
    compare("gabriel_graph(out)", collect([&](auto out) { PG::gabriel_graph<Tag>(pts, out, np); }), lib.gabriel[c], problems);
    compare("relative_neighborhood_graph(out)",
            collect([&](auto out) { PG::relative_neighborhood_graph<Tag>(pts, out, np); }), lib.rng[c], problems);
    compare("beta_skeleton(out)", collect([&](auto out) { PG::beta_skeleton<Tag>(pts, betas[3], out, np); }),
            lib.beta[3][c], problems);
  }
  compare("euclidean_minimum_spanning_tree(out)",
          collect([&](auto out) { PG::euclidean_minimum_spanning_tree<Tag>(pts, out); }), lib.mst, problems);
  // Duplicate groups through the named parameter, and the reject policy.
  std::vector<std::vector<std::size_t>> groups;
  Edges e;
  PG::gabriel_graph<Tag>(pts, std::back_inserter(e), P::duplicate_groups_output(std::back_inserter(groups)));
  if (groups != lib.duplicate_groups) problems.push_back("duplicate_groups_output differs");
  bool threw = false;
  try {
    Edges r;
    PG::relative_neighborhood_graph<Tag>(pts, std::back_inserter(r), P::duplicates(PG::Duplicates_policy::reject));
    if (r != lib.rng[0]) problems.push_back("rng with Duplicates_policy::reject differs");
  } catch (const PG::Invalid_input&) {
    threw = true;
  }
  if (threw != !lib.duplicate_groups.empty())
    problems.push_back(threw ? "reject threw without duplicates" : "reject did not throw on duplicates");
}

// The overloads taking an existing Delaunay triangulation whose vertices carry the
// input index (inputs without duplicates only: a triangulation keeps one vertex per
// point).
template <std::size_t D, class Pts>
void check_triangulation_overloads(const Pts& pts, const All_graphs& lib, std::vector<std::string>& problems)
{
  namespace P = PG::parameters;
  using K = typename CGAL::Kernel_traits<typename Pts::value_type>::Kernel;
  using Vb = std::conditional_t<D == 2, CGAL::Triangulation_vertex_base_with_info_2<std::size_t, K>,
                                CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K>>;
  using DT = std::conditional_t<D == 2,
                                CGAL::Delaunay_triangulation_2<K, CGAL::Triangulation_data_structure_2<
                                                                      Vb, CGAL::Triangulation_face_base_2<K>>>,
                                CGAL::Delaunay_triangulation_3<K, CGAL::Triangulation_data_structure_3<
                                                                      Vb, CGAL::Delaunay_triangulation_cell_base_3<K>>>>;
  std::vector<std::pair<typename Pts::value_type, std::size_t>> v;
  for (std::size_t i = 0; i < pts.size(); ++i) v.emplace_back(pts[i], i);
  const DT dt(v.begin(), v.end());
  auto collect = [](auto f) {
    Edges e;
    f(std::back_inserter(e));
    return e;
  };
  for (int c = 0; c < 2; ++c) {
    const auto np = P::neighborhood(policy(c == 1));
    compare("gabriel_graph(triangulation)", collect([&](auto out) { PG::gabriel_graph(dt, out, np); }),
            lib.gabriel[c], problems);
    compare("relative_neighborhood_graph(triangulation)",
            collect([&](auto out) { PG::relative_neighborhood_graph(dt, out, np); }), lib.rng[c], problems);
    compare("beta_skeleton(triangulation)", collect([&](auto out) { PG::beta_skeleton(dt, betas[1], out, np); }),
            lib.beta[1][c], problems);
  }
  compare("euclidean_minimum_spanning_tree(triangulation)",
          collect([&](auto out) { PG::euclidean_minimum_spanning_tree(dt, out); }), lib.mst, problems);
}

inline std::string beta_label(double b)
{
  return format_double(b);
}

inline std::vector<std::string> default_beta_names()
{
  std::vector<std::string> v;
  for (double b : betas) v.push_back(beta_label(b));
  return v;
}

// The kernel-level lune predicate of the traits against the oracle's ball test, on
// every ordered triple (p, q, v) of distinct points among the first eight sites,
// v = p and v = q included.
template <std::size_t D, class K = Epick>
void check_lune_predicate(const pg_gen::Points<D>& in, std::vector<std::string>& problems)
{
  using Traits = std::conditional_t<D == 2, PG::Proximity_graph_traits_2<K>, PG::Proximity_graph_traits_3<K>>;
  const Traits traits;
  const auto side = [&] {
    if constexpr (D == 2) return traits.side_of_beta_lune_2_object();
    else return traits.side_of_beta_lune_3_object();
  }();
  const auto rat = pg_oracle::to_rational(in);
  const auto pts = to_kernel<K, D>(in);
  auto reps = pg_oracle::merge_duplicates<D>(rat).representatives;
  if (reps.size() > 8) reps.resize(8);
  const double lune_betas[] = {1.0, 1.5, 2.0, 3.0, 1000.0};
  for (std::size_t a : reps)
    for (std::size_t b : reps) {
      if (a == b) continue;
      for (std::size_t c : reps)
        for (double beta : lune_betas) {
          const int expected = pg_oracle::beta_lune_side<D>(rat[a], rat[b], rat[c], pg_oracle::Q(beta));
          const CGAL::Bounded_side got = side(pts[a], pts[b], pts[c], beta);
          const int g = got == CGAL::ON_BOUNDED_SIDE ? -1 : (got == CGAL::ON_BOUNDARY ? 0 : 1);
          if (g != expected)
            problems.push_back("Side_of_beta_lune(p=" + std::to_string(a) + ", q=" + std::to_string(b) +
                               ", v=" + std::to_string(c) + ", beta=" + format_double(beta) + ") = " +
                               std::to_string(g) + ", oracle " + std::to_string(expected) +
                               " (-1 inside, 0 boundary, 1 outside)");
        }
    }
}

struct Checks {
  bool parallel = false, epeck = false, forms = false, predicate = false;
};

// All checks of one double input; returns the problems found (empty: all good).
template <std::size_t D>
std::vector<std::string> check_input(const pg_gen::Named_points<D>& in, Checks what)
{
  const auto oracle_betas = default_oracle_betas();
  const auto names = default_beta_names();
  const std::vector<double> lib_betas(betas.begin(), betas.end());
  std::vector<std::string> problems;
  try {
    const All_graphs ora = oracle_graphs(in.points, oracle_betas);
    const auto pts = to_kernel<Epick, D>(in.points);
    const All_graphs lib = library_graphs<CGAL::Sequential_tag>(pts, lib_betas, problems);
    compare_all("", lib, ora, names, problems);
    check_invariants(lib, pg_oracle::number_of_sites(in.points), problems);
    const auto dt = PG::make_delaunay_triangulation_edges<CGAL::Sequential_tag>(pts);
    check_triangulation_edges<D>(edges_of(dt, pts.size(), problems, "delaunay_triangulation_edges"), in.points,
                                 ora, in.family, problems);
    if constexpr (have_parallel) {
      if (what.parallel) {
        const All_graphs par = library_graphs<CGAL::Parallel_tag>(pts, lib_betas, problems);
        compare_all("Parallel_tag vs Sequential_tag: ", par, lib, names, problems);
        const auto dtp = PG::make_delaunay_triangulation_edges<CGAL::Parallel_tag>(pts);
        if (dtp.edges != dt.edges) problems.push_back("Parallel_tag triangulation edges differ");
      }
    }
    if (what.epeck) {
      const auto epts = to_kernel<Epeck, D>(in.points);
      const All_graphs ex = library_graphs<CGAL::Sequential_tag>(epts, lib_betas, problems);
      compare_all("Epeck: ", ex, ora, names, problems);
    }
    if (what.predicate) check_lune_predicate<D>(in.points, problems);
    if (what.forms) {
      check_output_iterator_forms<CGAL::Sequential_tag>(pts, lib, problems);
      if (lib.duplicate_groups.empty()) check_triangulation_overloads<D>(pts, lib, problems);
    }
  } catch (const std::exception& ex) {
    problems.push_back(std::string("exception: ") + ex.what());
  }
  return problems;
}

struct Sweep_counts {
  std::size_t inputs = 0, parallel = 0, epeck = 0, forms = 0, predicate = 0, failures = 0;
};

// The main sweep: `count` generated inputs of dimension D, each checked with Epick
// (sequential) against the oracle, with the invariants and the triangulation checks;
// every `parallel_every`-th input also in parallel, every `epeck_every`-th also with
// Epeck, every `forms_every`-th through the output-iterator and triangulation forms.
template <std::size_t D>
Sweep_counts sweep(std::size_t first_index, std::size_t count, std::size_t parallel_every,
                   std::size_t epeck_every, std::size_t forms_every)
{
  const std::uint64_t s = seed();
  Sweep_counts counts;
  first_index += first_input();
  for (std::size_t i = first_index; i < first_index + count; ++i) {
    const auto in = pg_gen::generate<D>(s, i);
    Checks what;
    what.parallel = have_parallel && i % parallel_every == 0;
    what.epeck = i % epeck_every == 0;
    what.forms = i % forms_every == 0;
    what.predicate = i % 3 == 0;
    const auto problems = check_input<D>(in, what);
    ++counts.inputs;
    counts.parallel += what.parallel;
    counts.epeck += what.epeck;
    counts.forms += what.forms;
    counts.predicate += what.predicate;
    if (!report(describe(s, i, in), problems) && ++counts.failures >= 10) FAIL("stopping after 10 failing inputs");
  }
  return counts;
}

// A fixed, named input: all checks.
template <std::size_t D>
bool check_named(const std::string& name, const pg_gen::Points<D>& points)
{
  const pg_gen::Named_points<D> in{name, points};
  Checks all;
  all.parallel = all.epeck = all.forms = all.predicate = true;
  std::string d = "named input " + name + " (" + std::to_string(points.size()) + " points):\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    d += "  [" + std::to_string(i) + "]";
    for (double x : points[i]) d += " " + format_double(x);
    d += "\n";
  }
  return report(d, check_input<D>(in, all));
}

// Exact-input sweep: rational coordinates in Epeck, including beta = 4/3 and 5/2.
template <std::size_t D>
std::size_t rational_sweep(std::size_t count)
{
  const std::uint64_t s = seed();
  std::vector<pg_oracle::Q> oracle_betas = default_oracle_betas();
  oracle_betas[1] = pg_oracle::Q(4, 3);
  oracle_betas[3] = pg_oracle::Q(5, 2);
  std::vector<std::string> names = default_beta_names();
  names[1] = "4/3";
  names[3] = "5/2";
  using ET = typename Epeck::FT::ET;
  const std::vector<Epeck::FT> lib_betas = {Epeck::FT(1), Epeck::FT(ET(4) / ET(3)), Epeck::FT(2),
                                            Epeck::FT(ET(5) / ET(2))};
  std::size_t failures = 0;
  for (std::size_t i = first_input(); i < first_input() + count; ++i) {
    const auto in = pg_gen::generate_rational<D>(s, i);
    std::vector<std::string> problems;
    try {
      const All_graphs ora = oracle_graphs(in.points, oracle_betas);
      const auto pts = to_kernel<Epeck, D>(in.points);
      const All_graphs lib = library_graphs<CGAL::Sequential_tag>(pts, lib_betas, problems);
      compare_all("", lib, ora, names, problems);
      check_invariants(lib, pg_oracle::number_of_sites(in.points), problems);
      const auto dt = PG::make_delaunay_triangulation_edges<CGAL::Sequential_tag>(pts);
      check_triangulation_edges<D>(edges_of(dt, pts.size(), problems, "delaunay_triangulation_edges"),
                                   in.points, ora, in.family, problems);
    } catch (const std::exception& ex) {
      problems.push_back(std::string("exception: ") + ex.what());
    }
    if (!problems.empty()) {
      std::string d = "exact input " + std::to_string(i) + " of seed " + std::to_string(s) + " (rerun: --pg-seed " +
                      std::to_string(s) + " --pg-first " + std::to_string(i) + " --pg-inputs 1), family " +
                      in.family + ":\n";
      for (std::size_t k = 0; k < in.points.size(); ++k) {
        d += "  [" + std::to_string(k) + "]";
        for (const auto& x : in.points[k]) d += " " + x.get_str();
        d += "\n";
      }
      report(d, problems);
      if (++failures >= 10) FAIL("stopping after 10 failing inputs");
    }
  }
  return count;
}

} // namespace pg_property_test

#endif // PG_PROPERTY_CHECKS_H
