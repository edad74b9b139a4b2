// Property tests of verify_graph(): on generated 2D and 3D inputs (random, grids, co-circular and
// co-spherical sets, duplicates, collinear and coplanar sets, perturbations, huge and tiny
// coordinates), the true graph given as the candidate is equal; a candidate with edges removed,
// edges added, an edge repeated and a duplicate's index is reported exactly as those changes; and
// every certificate is checked from the definitions in rational arithmetic, independently of the
// library's predicates:
//  - lune graphs: the witness lies inside (closed: inside or on) the ball or lune, and no site of
//    lower index does;
//  - Delaunay: the weights are positive and sum to 1, the combination of the sites is the point t
//    of the segment, 0 < t < 1, and the lifted combination lies strictly below the lifted segment;
//  - Delaunay triangulation: a removed edge is reported iff some sphere through its ends has every
//    other site strictly outside (Fourier-Motzkin with strict inequalities);
//  - k nearest neighbours: true ranks by counting nearer sites exactly;
//  - spanning tree: a heavier replacement, a cycle, a missing connection.
// Catch2 tags [2d], [3d] (one CTest entry each).

#include "property_test_support.h"

#include "generators/point_generators.h"
#include "oracle/exact_oracle.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/delaunay_triangulation_edges.h>
#include <CGAL/Proximity_graphs/make_graph.h>
#include <CGAL/Proximity_graphs/verify_graph.h>

#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include <algorithm>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace pt = pg_property_test;
namespace PG = CGAL::Proximity_graphs;
using pg_oracle::Edge;
using pg_oracle::Edges;
using Q = mpq_class;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

namespace {

template <std::size_t D>
using Kpoint = std::conditional_t<D == 2, K::Point_2, K::Point_3>;

template <std::size_t D>
std::vector<Kpoint<D>> kernel_points(const pg_gen::Points<D>& p)
{
  std::vector<Kpoint<D>> out;
  for (const auto& x : p) {
    if constexpr (D == 2) out.emplace_back(x[0], x[1]);
    else out.emplace_back(x[0], x[1], x[2]);
  }
  return out;
}

struct Case {
  PG::Graph_kind kind;
  PG::Graph_arguments<double> arguments;
  std::string name;
};

std::vector<Case> cases(double radius)
{
  std::vector<Case> c;
  const auto add = [&](PG::Graph_kind kind, const std::string& name, auto set) {
    Case x{kind, {}, name};
    set(x.arguments);
    c.push_back(x);
  };
  for (bool closed : {false, true}) {
    const auto policy = [closed](PG::Graph_arguments<double>& a) {
      a.neighborhood = closed ? PG::Neighborhood::closed : PG::Neighborhood::open;
    };
    const std::string suffix = closed ? " closed" : " open";
    add(PG::Graph_kind::gabriel, "gabriel" + suffix, policy);
    add(PG::Graph_kind::relative_neighborhood, "rng" + suffix, policy);
    add(PG::Graph_kind::beta_skeleton, "beta 1.5" + suffix, [&](auto& a) { policy(a); a.beta = 1.5; });
  }
  add(PG::Graph_kind::delaunay, "delaunay", [](auto&) {});
  add(PG::Graph_kind::sphere_of_influence, "sig", [](auto&) {});
  add(PG::Graph_kind::sphere_of_influence, "rsig r=2 pruned", [](auto& a) { a.r = 2; a.prune_factor = 0.5; });
  add(PG::Graph_kind::ellipsoidal_sphere_of_influence, "esig r=2 k=3",
      [](auto& a) { a.r = 2; a.pca_neighbors = 3; });
  add(PG::Graph_kind::unit_disk, "udg", [radius](auto& a) { a.radius = radius; a.strict = true; });
  add(PG::Graph_kind::k_nearest_neighbors, "knn k=3 symmetric",
      [](auto& a) { a.k = 3; a.symmetry = PG::Knn_graph_kind::symmetric; });
  add(PG::Graph_kind::nearest_centroid_neighbors, "ncn k=2 mutual",
      [](auto& a) { a.k = 2; a.symmetry = PG::Knn_graph_kind::mutual; });
  return c;
}

// The sites as the library numbers them: representatives and the groups they stand for.
struct Sites {
  std::vector<std::size_t> representative; // per input index
  std::vector<std::size_t> list;           // the representatives, ascending
};

template <std::size_t D>
Sites sites_of(const pg_oracle::Rational_points<D>& q)
{
  const pg_oracle::Sites s = pg_oracle::merge_duplicates<D>(q);
  Sites out;
  out.representative.resize(q.size());
  for (std::size_t i = 0; i < q.size(); ++i) out.representative[i] = i;
  for (const auto& g : s.duplicate_groups)
    for (std::size_t i : g) out.representative[i] = g.front();
  out.list = s.representatives;
  return out;
}

Q parse_fraction(const std::string& s)
{
  Q x(s, 10);
  x.canonicalize();
  return x;
}

// Whether some sphere through p and q has every other site strictly outside: the strict system
// 2 w.c < |v|^2 - |p|^2 (w = v - p) with c on the bisector, by Fourier-Motzkin elimination that
// carries strictness (a combination is strict if either side is).
template <std::size_t D>
bool in_every_triangulation(const pg_oracle::Rational_points<D>& pts, const std::vector<std::size_t>& reps,
                            std::size_t ip, std::size_t iq)
{
  struct Row {
    std::vector<Q> a;
    Q b;
  };
  const auto& p = pts[ip];
  const auto n = pg_oracle::minus(pts[iq], p);
  const Q rhs = pg_oracle::dot(pts[iq], pts[iq]) - pg_oracle::dot(p, p);
  std::size_t k = 0;
  while (n[k] == 0) ++k;
  std::vector<Row> sys;
  for (std::size_t iv : reps) {
    if (iv == ip || iv == iq) continue;
    const auto w = pg_oracle::minus(pts[iv], p);
    Row r;
    for (std::size_t j = 0; j < D; ++j)
      if (j != k) r.a.push_back(2 * (w[j] - w[k] * n[j] / n[k]));
    r.b = pg_oracle::dot(pts[iv], pts[iv]) - pg_oracle::dot(p, p) - w[k] * rhs / n[k];
    sys.push_back(r);
  }
  for (std::size_t m = D - 1; m-- > 0;) {
    std::vector<Row> pos, neg, next;
    for (auto& r : sys) (r.a[m] > 0 ? pos : r.a[m] < 0 ? neg : next).push_back(r);
    for (const auto& P : pos)
      for (const auto& N : neg) {
        const Q sp = 1 / P.a[m], sn = -1 / N.a[m];
        Row r;
        r.a.resize(m);
        for (std::size_t j = 0; j < m; ++j) r.a[j] = sp * P.a[j] + sn * N.a[j];
        r.b = sp * P.b + sn * N.b;
        next.push_back(r);
      }
    for (auto& r : next) r.a.resize(m);
    sys = std::move(next);
  }
  for (const auto& r : sys)
    if (!(r.b > 0)) return false; // 0 < b must hold for every strict row
  return true;
}

struct Tally {
  std::size_t inputs = 0, verified = 0, equal_runs = 0, reports = 0, witnesses = 0, delaunay_certificates = 0,
              triangulation_checks = 0, triangulation_reported = 0, knn_ranks = 0, trees = 0, exchanges = 0;
};

using Problems = std::vector<std::string>;

template <std::size_t D>
class Checker {
public:
  Checker(const pg_gen::Named_points<D>& in, pg_gen::Engine& engine, Tally& t, Problems& pr)
    : in_(in), pts_(kernel_points<D>(in.points)), q_(pg_oracle::to_rational(in.points)), sites_(sites_of<D>(q_)),
      e_(engine), t_(t), pr_(pr)
  {}

  void run()
  {
    if (sites_.list.size() < 4) return;
    double radius = 0;
    {
      std::vector<double> d;
      for (std::size_t a = 0; a < sites_.list.size(); ++a)
        for (std::size_t b = a + 1; b < sites_.list.size(); ++b)
          d.push_back(std::sqrt(pg_oracle::squared_distance(q_[sites_.list[a]], q_[sites_.list[b]]).get_d()));
      std::nth_element(d.begin(), d.begin() + d.size() / 4, d.end());
      radius = d[d.size() / 4];
      if (!(radius > 0) || !std::isfinite(radius)) return;
    }
    for (const Case& c : cases(radius)) check_case(c);
    check_triangulation();
    check_knn_lists();
    check_tree();
  }

private:
  // A random pair of distinct sites that is not in `edges`, or none.
  bool random_non_edge(const Edges& edges, Edge& out)
  {
    const std::size_t m = sites_.list.size();
    for (int attempt = 0; attempt < 20; ++attempt) {
      std::size_t a = sites_.list[std::size_t(pg_gen::random_int(e_, 0, (long long)m - 1))];
      std::size_t b = sites_.list[std::size_t(pg_gen::random_int(e_, 0, (long long)m - 1))];
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      if (!std::binary_search(edges.begin(), edges.end(), Edge{a, b})) {
        out = {a, b};
        return true;
      }
    }
    return false;
  }

  std::vector<PG::Edge_report> verify(const Case& c, const std::vector<PG::Edge>& candidate, PG::Verification_summary& s)
  {
    std::vector<PG::Edge_report> reports;
    try {
      s = PG::verify_graph(c.kind, pts_, c.arguments, candidate, std::back_inserter(reports));
    } catch (const std::exception& x) {
      fail(c.name + ": exception " + x.what() + " on the candidate " +
           pt::describe_edges(std::vector<Edge>(candidate.begin(), candidate.end())));
      s = PG::Verification_summary();
    }
    ++t_.verified;
    t_.reports += reports.size();
    return reports;
  }

  void fail(const std::string& what) { pr_.push_back(what); }

  Edges true_edges(const Case& c)
  {
    const PG::Any_graph g = PG::make_graph(c.kind, pts_, c.arguments);
    if (const auto* e = std::get_if<PG::Edge_list>(&g)) return e->edges;
    if (const auto* ig = std::get_if<PG::Influence_graph>(&g)) return ig->real_edges();
    return std::get<PG::Ellipsoidal_influence_graph>(g).real_edges();
  }

  // The certificate of one extra edge, from the definitions.
  void check_extra(const Case& c, const PG::Edge_report& r)
  {
    const std::string at = c.name + " extra " + std::to_string(r.i) + "-" + std::to_string(r.j) + ": ";
    const bool closed = c.arguments.neighborhood == PG::Neighborhood::closed;
    switch (c.kind) {
    case PG::Graph_kind::gabriel:
    case PG::Graph_kind::relative_neighborhood:
    case PG::Graph_kind::beta_skeleton: {
      const Q beta = c.kind == PG::Graph_kind::gabriel ? Q(1) : c.kind == PG::Graph_kind::relative_neighborhood ? Q(2)
                                                                                                             : Q(c.arguments.beta);
      if (r.witnesses.size() != 1) return fail(at + "expected one witness");
      const std::size_t w = r.witnesses[0];
      const int side = pg_oracle::beta_lune_side<D>(q_[r.i], q_[r.j], q_[w], beta);
      const bool expected = r.reason == PG::Edge_reason::site_inside ? side < 0
                            : r.reason == PG::Edge_reason::site_on_boundary ? (side == 0 && closed) : false;
      if (!expected) return fail(at + "witness " + std::to_string(w) + " on side " + std::to_string(side));
      // The exact values of the test, as the report gives them.
      const auto& p = q_[r.i];
      const auto& q = q_[r.j];
      const auto& x = q_[w];
      std::vector<Q> expected_values;
      if (beta == 1) expected_values = {pg_oracle::dot(pg_oracle::minus(x, p), pg_oracle::minus(x, q))};
      else
        expected_values = {beta * pg_oracle::dot(pg_oracle::minus(x, p), pg_oracle::minus(q, p)) -
                             pg_oracle::squared_distance(x, p),
                           beta * pg_oracle::dot(pg_oracle::minus(x, q), pg_oracle::minus(p, q)) -
                             pg_oracle::squared_distance(x, q)};
      if (r.values.size() != expected_values.size()) return fail(at + "values");
      for (std::size_t k = 0; k < r.values.size(); ++k)
        if (parse_fraction(r.values[k]) != expected_values[k]) return fail(at + "value " + r.values[k]);
      for (std::size_t v : sites_.list) {
        if (v >= w) break;
        if (v == r.i || v == r.j) continue;
        const int s = pg_oracle::beta_lune_side<D>(q_[r.i], q_[r.j], q_[v], beta);
        if (s < 0 || (closed && s == 0)) return fail(at + "site " + std::to_string(v) + " is a lower witness");
      }
      ++t_.witnesses;
      return;
    }
    case PG::Graph_kind::delaunay:
    case PG::Graph_kind::delaunay_triangulation: {
      if (r.reason != PG::Edge_reason::not_delaunay || r.witnesses.empty() || r.witnesses.size() > D + 1 ||
          r.weights.size() != r.witnesses.size())
        return fail(at + "not a Delaunay certificate");
      const Q t = parse_fraction(r.segment_parameter);
      Q sum = 0, lifted = 0;
      std::array<Q, D> x;
      for (auto& v : x) v = 0;
      for (std::size_t k = 0; k < r.witnesses.size(); ++k) {
        const Q w = parse_fraction(r.weights[k]);
        if (!(w > 0)) return fail(at + "weight " + r.weights[k]);
        sum += w;
        const auto& v = q_[r.witnesses[k]];
        for (std::size_t j = 0; j < D; ++j) x[j] += w * v[j];
        lifted += w * pg_oracle::dot(v, v);
      }
      if (sum != 1) return fail(at + "weights do not sum to 1");
      if (!(t > 0 && t < 1)) return fail(at + "t = " + r.segment_parameter);
      for (std::size_t j = 0; j < D; ++j)
        if (x[j] != (1 - t) * q_[r.i][j] + t * q_[r.j][j]) {
          std::string w;
          for (std::size_t k = 0; k < r.witnesses.size(); ++k) w += " " + std::to_string(r.witnesses[k]) + ":" + r.weights[k];
          return fail(at + "not the point t = " + r.segment_parameter + " of the segment (sites" + w + ")");
        }
      const Q chord = (1 - t) * pg_oracle::dot(q_[r.i], q_[r.i]) + t * pg_oracle::dot(q_[r.j], q_[r.j]);
      if (!(lifted < chord)) return fail(at + "the lifted combination is not below the segment");
      ++t_.delaunay_certificates;
      return;
    }
    case PG::Graph_kind::sphere_of_influence:
    case PG::Graph_kind::ellipsoidal_sphere_of_influence: {
      if (r.reason == PG::Edge_reason::virtual_edge) {
        if (!(r.length >= r.radius_i)) return fail(at + "a virtual edge shorter than the threshold");
        return;
      }
      if (r.reason != PG::Edge_reason::beyond_radii) return fail(at + "reason");
      if (!(r.radius_i > 0 && r.radius_j > 0 && r.length > r.radius_i + r.radius_j - 1e-9 * r.length))
        return fail(at + "the length is not beyond the radii");
      if (c.kind == PG::Graph_kind::ellipsoidal_sphere_of_influence) return;
      // d(i,j) > r_i + r_j exactly, with the exact radii: t = D - B - C > 0 and t^2 > 4BC.
      const Q a = pg_oracle::squared_distance(q_[r.i], q_[r.j]);
      const Q b = squared_radius(r.i, c.arguments.r), cc = squared_radius(r.j, c.arguments.r);
      const Q t = a - b - cc;
      if (!(t > 0 && t * t > 4 * b * cc)) return fail(at + "within the exact radii");
      const auto near = [](double x, const Q& x2) { return std::fabs(x * x - x2.get_d()) <= 1e-12 * x2.get_d(); };
      if (!near(r.radius_i, b) || !near(r.radius_j, cc)) return fail(at + "radii not the exact ones");
      return;
    }
    case PG::Graph_kind::unit_disk:
      if (r.reason != PG::Edge_reason::beyond_radius || r.radius_i != c.arguments.radius) return fail(at + "radius");
      return;
    default:
      if (r.reason != PG::Edge_reason::not_nearest) return fail(at + "reason");
      if (c.kind == PG::Graph_kind::k_nearest_neighbors) {
        if (r.true_rank != rank_of(r.i, r.j) || r.reverse_rank != rank_of(r.j, r.i)) return fail(at + "ranks");
        if (r.true_rank <= c.arguments.k || r.reverse_rank <= c.arguments.k) return fail(at + "ranks within k");
        ++t_.knn_ranks;
      }
      return;
    }
  }

  // The squared distance from site i to its r-th nearest other site.
  Q squared_radius(std::size_t i, std::size_t r) const
  {
    std::vector<Q> d;
    for (std::size_t v : sites_.list)
      if (v != i) d.push_back(pg_oracle::squared_distance(q_[i], q_[v]));
    std::sort(d.begin(), d.end());
    return d[r - 1];
  }

  // 1 + the number of sites nearer to i than j, or as near with a lower index.
  std::size_t rank_of(std::size_t i, std::size_t j) const
  {
    const Q dj = pg_oracle::squared_distance(q_[i], q_[j]);
    std::size_t r = 1;
    for (std::size_t v : sites_.list) {
      if (v == i || v == j) continue;
      const Q dv = pg_oracle::squared_distance(q_[i], q_[v]);
      if (dv < dj || (dv == dj && v < j)) ++r;
    }
    return r;
  }

  // The candidate: the true edges shuffled and flipped at random, some removed, some added, one
  // repeated, one through a duplicate's index; the reports must be exactly those changes.
  void check_case(const Case& c)
  {
    const Edges truth = true_edges(c);
    std::vector<PG::Edge> candidate(truth.begin(), truth.end());
    pg_gen::shuffle(e_, candidate);
    for (auto& x : candidate)
      if (pg_gen::coin(e_)) std::swap(x.first, x.second);
    PG::Verification_summary s;
    if (!verify(c, candidate, s).empty() || !s.equal) return fail(c.name + ": the true graph is not equal to itself");
    ++t_.equal_runs;

    std::set<Edge> removed, added, repeated, duplicate;
    for (int k = 0; k < 3 && !candidate.empty(); ++k) {
      const std::size_t at = std::size_t(pg_gen::random_int(e_, 0, (long long)candidate.size() - 1));
      const Edge x = candidate[at];
      removed.insert({std::min(x.first, x.second), std::max(x.first, x.second)});
      candidate.erase(candidate.begin() + std::ptrdiff_t(at));
    }
    for (int k = 0; k < 3; ++k) {
      Edge x;
      if (random_non_edge(truth, x) && !added.count(x)) {
        added.insert(x);
        candidate.push_back(x);
      }
    }
    if (!candidate.empty()) {
      const Edge x = candidate[std::size_t(pg_gen::random_int(e_, 0, (long long)candidate.size() - 1))];
      repeated.insert({std::min(x.first, x.second), std::max(x.first, x.second)});
      candidate.emplace_back(x.second, x.first);
    }
    for (std::size_t i = 0; i < sites_.representative.size() && duplicate.empty(); ++i)
      if (sites_.representative[i] != i) {
        const std::size_t other = sites_.list[sites_.list[0] == sites_.representative[i] ? 1 : 0];
        duplicate.insert({std::min(i, other), std::max(i, other)});
        candidate.emplace_back(i, other);
      }

    const std::vector<PG::Edge_report> reports = verify(c, candidate, s);
    std::set<Edge> got_missing, got_extra, got_repeated, got_duplicate;
    for (const PG::Edge_report& r : reports) {
      const Edge x{r.i, r.j};
      if (r.verdict == PG::Edge_verdict::missing) got_missing.insert(x);
      else if (r.verdict == PG::Edge_verdict::repeated) got_repeated.insert(x);
      else if (r.verdict == PG::Edge_verdict::extra && r.reason == PG::Edge_reason::duplicate_point) got_duplicate.insert(x);
      else if (r.verdict == PG::Edge_verdict::extra) {
        got_extra.insert(x);
        check_extra(c, r);
      } else fail(c.name + ": unexpected verdict");
    }
    // A repeated edge that was also removed once is still given once: not missing.
    for (const Edge& x : repeated) removed.erase(x);
    const auto show = [](const std::set<Edge>& s) { return pt::describe_edges(Edges(s.begin(), s.end())); };
    if (got_missing != removed) fail(c.name + ": missing " + show(got_missing) + ", removed " + show(removed));
    if (got_extra != added) fail(c.name + ": extra " + show(got_extra) + ", added " + show(added));
    if (got_repeated != repeated) fail(c.name + ": repeated " + show(got_repeated) + ", expected " + show(repeated));
    if (got_duplicate != duplicate) fail(c.name + ": duplicate " + show(got_duplicate) + ", expected " + show(duplicate));
    if (s.equal != reports.empty()) fail(c.name + ": summary.equal");
  }

  // CGAL's triangulation is a Delaunay triangulation; the Delaunay graph is the union of all of
  // them. Each triangulation edge removed is reported iff it is in every triangulation.
  void check_triangulation()
  {
    Case c{PG::Graph_kind::delaunay_triangulation, {}, "delaunay-triangulation"};
    PG::Verification_summary s;
    const Edges dt = PG::make_delaunay_triangulation_edges(pts_).edges;
    if (!verify(c, dt, s).empty()) return fail("the triangulation's edges are not a Delaunay triangulation");
    const Edges dg = PG::make_delaunay_graph(pts_).edges;
    if (!verify(c, dg, s).empty()) return fail("the Delaunay graph is not accepted as a Delaunay triangulation");
    ++t_.equal_runs;
    for (int k = 0; k < 3 && !dt.empty(); ++k) {
      Edges candidate = dt;
      const std::size_t at = std::size_t(pg_gen::random_int(e_, 0, (long long)candidate.size() - 1));
      const Edge x = candidate[at];
      candidate.erase(candidate.begin() + std::ptrdiff_t(at));
      const auto reports = verify(c, candidate, s);
      const bool every = in_every_triangulation<D>(q_, sites_.list, x.first, x.second);
      const bool reported = reports.size() == 1 && reports[0].verdict == PG::Edge_verdict::missing &&
                            Edge{reports[0].i, reports[0].j} == x;
      ++t_.triangulation_checks;
      t_.triangulation_reported += reported;
      if (every != reported || (!every && !reports.empty()))
        fail("delaunay-triangulation without " + std::to_string(x.first) + "-" + std::to_string(x.second) +
             ": in every triangulation " + (every ? "yes" : "no") + ", " + std::to_string(reports.size()) + " reports");
    }
  }

  // The directed k-NN lists: a swap is two misranked entries, a replaced entry is extra (with its
  // true rank) and missing.
  void check_knn_lists()
  {
    for (PG::Graph_kind kind : {PG::Graph_kind::k_nearest_neighbors, PG::Graph_kind::nearest_centroid_neighbors}) {
      Case c{kind, {}, kind == PG::Graph_kind::k_nearest_neighbors ? "knn lists" : "ncn lists"};
      c.arguments.k = 3;
      const auto lists = std::get<PG::Nearest_neighbor_lists>(PG::make_graph(kind, pts_, c.arguments));
      std::vector<PG::Edge> candidate = PG::directed_neighbor_edges(lists);
      PG::Verification_summary s;
      if (!verify(c, candidate, s).empty()) return fail(c.name + ": the true lists are not equal to themselves");
      const std::size_t i = sites_.list[std::size_t(pg_gen::random_int(e_, 0, (long long)sites_.list.size() - 1))];
      std::size_t first = 0;
      while (candidate[first].first != i) ++first;
      std::swap(candidate[first].second, candidate[first + 1].second);
      // A site outside the list of i, in place of its last entry.
      std::size_t outsider = lists.number_of_points;
      for (std::size_t v : sites_.list)
        if (v != i && std::find(lists.neighbors_begin(i), lists.neighbors_end(i), v) == lists.neighbors_end(i)) {
          outsider = v;
          break;
        }
      const std::size_t dropped = candidate[first + 2].second;
      if (outsider != lists.number_of_points) candidate[first + 2].second = outsider;
      const auto reports = verify(c, candidate, s);
      std::size_t misranked = 0, extra = 0, missing = 0;
      for (const auto& r : reports) {
        if (r.verdict == PG::Edge_verdict::misranked) ++misranked;
        if (r.verdict == PG::Edge_verdict::extra) {
          ++extra;
          if (r.j != outsider || r.rank != 3) fail(c.name + ": extra entry");
          if (kind == PG::Graph_kind::k_nearest_neighbors && r.true_rank != rank_of(i, outsider))
            fail(c.name + ": true rank " + std::to_string(r.true_rank) + ", counted " + std::to_string(rank_of(i, outsider)));
        }
        if (r.verdict == PG::Edge_verdict::missing) {
          ++missing;
          if (r.j != dropped || r.true_rank != 3) fail(c.name + ": missing entry");
        }
      }
      const std::size_t replaced = outsider != lists.number_of_points;
      if (misranked != 2 || extra != replaced || missing != replaced)
        fail(c.name + ": " + std::to_string(misranked) + " misranked, " + std::to_string(extra) + " extra, " +
             std::to_string(missing) + " missing");
      ++t_.knn_ranks;
    }
  }

  // The spanning tree: itself; without an edge (missing, 2 components); with an extra edge
  // (closes a cycle); with an edge replaced by the longest edge reconnecting the two parts
  // (heavier, unless all reconnecting edges are as long: then it is another minimum tree).
  void check_tree()
  {
    Case c{PG::Graph_kind::minimum_spanning_tree, {}, "mst"};
    const Edges tree = true_edges(c);
    PG::Verification_summary s;
    if (!verify(c, tree, s).empty() || !s.equal) return fail("mst: not equal to itself");
    if (tree.empty()) return;
    const std::size_t at = std::size_t(pg_gen::random_int(e_, 0, (long long)tree.size() - 1));
    Edges cut = tree;
    const Edge removed = cut[at];
    cut.erase(cut.begin() + std::ptrdiff_t(at));
    auto reports = verify(c, cut, s);
    if (reports.size() != 1 || reports[0].verdict != PG::Edge_verdict::missing || s.components != 2 || s.equal)
      fail("mst without an edge: " + std::to_string(reports.size()) + " reports, " + std::to_string(s.components) +
           " components");
    // The two parts after the cut.
    std::vector<int> part(sites_.representative.size(), -1);
    {
      std::vector<std::vector<std::size_t>> adj(part.size());
      for (const Edge& e : cut) adj[e.first].push_back(e.second), adj[e.second].push_back(e.first);
      std::vector<std::size_t> stack{removed.first};
      part[removed.first] = 0;
      while (!stack.empty()) {
        const std::size_t v = stack.back();
        stack.pop_back();
        for (std::size_t w : adj[v])
          if (part[w] < 0) part[w] = 0, stack.push_back(w);
      }
    }
    Edge longest = removed;
    Q longest2 = pg_oracle::squared_distance(q_[removed.first], q_[removed.second]);
    for (std::size_t a : sites_.list)
      for (std::size_t b : sites_.list)
        if (a < b && (part[a] == 0) != (part[b] == 0)) {
          const Q d = pg_oracle::squared_distance(q_[a], q_[b]);
          if (d > longest2) longest2 = d, longest = {a, b};
        }
    Edges other = cut;
    other.push_back(longest);
    reports = verify(c, other, s);
    const Q removed2 = pg_oracle::squared_distance(q_[removed.first], q_[removed.second]);
    const auto in_tree = [&](std::size_t a, std::size_t b) {
      return std::find(tree.begin(), tree.end(), Edge{std::min(a, b), std::max(a, b)}) != tree.end();
    };
    // An edge in no minimum tree must be longer than its witness, an edge of the true tree.
    const auto check_no_tree = [&](const PG::Edge_report& r, const std::string& what) {
      const Q e2 = pg_oracle::squared_distance(q_[r.i], q_[r.j]);
      if (r.witnesses.size() != 2 || !in_tree(r.witnesses[0], r.witnesses[1]) ||
          !(pg_oracle::squared_distance(q_[r.witnesses[0]], q_[r.witnesses[1]]) < e2))
        fail(what + ": the witness of an edge in no minimum tree");
    };
    if (longest != removed) {
      if (reports.size() == 2 && reports[0].reason == PG::Edge_reason::in_no_minimum_tree) {
        // The reconnecting edge is in no minimum tree: it is left out, and the removed edge is missing.
        check_no_tree(reports[0], "mst with a heavier edge");
        if (!(reports[1].verdict == PG::Edge_verdict::missing && Edge{reports[1].i, reports[1].j} == removed))
          fail("mst with a heavier edge: the removed edge is not missing");
      } else if (reports.size() == 2 && reports[1].reason == PG::Edge_reason::in_no_minimum_tree) {
        check_no_tree(reports[1], "mst with a heavier edge");
        if (!(reports[0].verdict == PG::Edge_verdict::missing && Edge{reports[0].i, reports[0].j} == removed))
          fail("mst with a heavier edge: the removed edge is not missing");
      } else if (reports.size() != 1 || reports[0].reason != PG::Edge_reason::heavier_edge ||
                 reports[0].witnesses != std::vector<std::size_t>{removed.first, removed.second}) {
        // Otherwise the candidate is a spanning tree: one edge f on its path between the ends of
        // the removed edge (the reconnecting edge, or a longer one beside it) is heavier.
        fail("mst with a heavier edge: " + std::to_string(reports.size()) + " reports");
      } else {
        const Edge f{reports[0].i, reports[0].j};
        if (std::find(other.begin(), other.end(), f) == other.end()) fail("mst: the heavier edge is not the candidate's");
        if (!(pg_oracle::squared_distance(q_[f.first], q_[f.second]) > removed2))
          fail("mst: the replacing edge is not lighter");
        ++t_.exchanges;
      }
    } else if (!reports.empty()) {
      fail("mst: another minimum tree was not accepted");
    }
    cut = tree;
    Edge x;
    if (random_non_edge(tree, x)) {
      cut.push_back(x);
      reports = verify(c, cut, s);
      if (reports.size() != 1 || Edge{reports[0].i, reports[0].j} != x) fail("mst with an extra edge: reports");
      else if (reports[0].reason == PG::Edge_reason::in_no_minimum_tree) check_no_tree(reports[0], "mst extra edge");
      else if (reports[0].reason != PG::Edge_reason::closes_cycle) fail("mst with an extra edge: reason");
    }
    // A random spanning tree of the Delaunay graph: minimal iff its sorted squared lengths are the
    // true tree's; otherwise every report is an edge in no minimum tree or a heavier edge.
    {
      Edges dg = PG::make_delaunay_graph(pts_).edges;
      pg_gen::shuffle(e_, dg);
      std::vector<std::size_t> root(sites_.representative.size());
      for (std::size_t i = 0; i < root.size(); ++i) root[i] = i;
      const std::function<std::size_t(std::size_t)> find = [&](std::size_t v) {
        return root[v] == v ? v : root[v] = find(root[v]);
      };
      Edges random_tree;
      for (const Edge& e : dg)
        if (find(e.first) != find(e.second)) root[find(e.first)] = find(e.second), random_tree.push_back(e);
      std::vector<Q> mine, best;
      for (const Edge& e : random_tree) mine.push_back(pg_oracle::squared_distance(q_[e.first], q_[e.second]));
      for (const Edge& e : tree) best.push_back(pg_oracle::squared_distance(q_[e.first], q_[e.second]));
      std::sort(mine.begin(), mine.end());
      std::sort(best.begin(), best.end());
      reports = verify(c, random_tree, s);
      if ((mine == best) != reports.empty()) fail("mst: a random spanning tree judged wrongly");
      for (const auto& r : reports) {
        const Q f2 = pg_oracle::squared_distance(q_[r.i], q_[r.j]);
        if (r.reason == PG::Edge_reason::in_no_minimum_tree) check_no_tree(r, "random spanning tree");
        else if (r.reason == PG::Edge_reason::heavier_edge) {
          if (r.witnesses.size() != 2 || !in_tree(r.witnesses[0], r.witnesses[1]) ||
              !(pg_oracle::squared_distance(q_[r.witnesses[0]], q_[r.witnesses[1]]) < f2))
            fail("random spanning tree: the witness of a heavier edge");
          ++t_.exchanges;
        } else if (r.verdict != PG::Edge_verdict::missing) fail("random spanning tree: unexpected report");
      }
    }
    ++t_.trees;
  }

  const pg_gen::Named_points<D>& in_;
  const std::vector<Kpoint<D>> pts_;
  const pg_oracle::Rational_points<D> q_;
  const Sites sites_;
  pg_gen::Engine& e_;
  Tally& t_;
  Problems& pr_;
};

template <std::size_t D>
void sweep(std::size_t count)
{
  Tally t;
  std::size_t failing = 0;
  for (std::size_t index = pt::first_input(); index < pt::first_input() + count; ++index) {
    const pg_gen::Named_points<D> in = pg_gen::generate<D>(pt::seed(), index);
    if (in.points.size() > 40) continue;
    pg_gen::Engine engine(pt::seed() * 7919 + index);
    Problems pr;
    Checker<D>(in, engine, t, pr).run();
    ++t.inputs;
    if (!pr.empty()) {
      ++failing;
      std::ostringstream os;
      os << pt::describe<D>(pt::seed(), index, in);
      for (std::size_t k = 0; k < pr.size() && k < 8; ++k) os << "  problem: " << pr[k] << "\n";
      FAIL_CHECK(os.str());
      if (failing > 5) break;
    }
  }
  std::cout << D << "D verify: " << t.inputs << " inputs, " << t.verified << " verifications, " << t.equal_runs
            << " true graphs accepted, " << t.reports << " reports, " << t.witnesses << " lune witnesses and "
            << t.delaunay_certificates << " Delaunay certificates checked, " << t.triangulation_checks
            << " triangulation edges removed (" << t.triangulation_reported << " in every triangulation), "
            << t.knn_ranks << " rank checks, " << t.trees << " trees (" << t.exchanges << " heavier spanning trees)"
            << std::endl;
  CHECK(failing == 0);
  CHECK(t.witnesses > 0);
  CHECK(t.delaunay_certificates > 0);
  CHECK(t.triangulation_reported > 0);
  CHECK(t.triangulation_reported < t.triangulation_checks);
  // (Heavier spanning trees of edges each in some minimum tree are rare among random inputs; the
  // named 3D case below makes one on purpose.)
}

} // namespace

TEST_CASE("2D: verify_graph against the definitions", "[2d]") { sweep<2>(pt::inputs(2000)); }

TEST_CASE("3D: verify_graph against the definitions", "[3d]") { sweep<3>(pt::inputs(1500)); }

TEST_CASE("verify_graph: bad candidates are input errors", "[2d]")
{
  std::vector<K::Point_2> p = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
  PG::Graph_arguments<double> a;
  std::vector<PG::Edge_report> out;
  const std::vector<PG::Edge> out_of_range = {{0, 1}, {0, 4}};
  CHECK_THROWS_WITH(PG::verify_graph(PG::Graph_kind::gabriel, p, a, out_of_range, std::back_inserter(out)),
                    Catch::Contains("candidate edge 1 (0 4): index out of range"));
  const std::vector<PG::Edge> loop = {{2, 2}};
  CHECK_THROWS_WITH(PG::verify_graph(PG::Graph_kind::gabriel, p, a, loop, std::back_inserter(out)),
                    Catch::Contains("self-loop"));
  a.k = 0;
  CHECK_THROWS_AS(PG::verify_graph(PG::Graph_kind::k_nearest_neighbors, p, a, std::vector<PG::Edge>{},
                                   std::back_inserter(out)),
                  PG::Invalid_input);
}

TEST_CASE("verify_graph: the open Gabriel graph of a grid against a Delaunay-filtered one", "[2d]")
{
  // A filter of one Delaunay triangulation's edges loses the edges of co-circular cells that the
  // triangulation does not have: on a grid, one diagonal of every unit square.
  std::vector<K::Point_2> p;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y) p.emplace_back(x, y);
  PG::Graph_arguments<double> a;
  const PG::Edge_list dt = PG::make_delaunay_triangulation_edges(p);
  std::vector<PG::Edge> filtered;
  for (const auto& e : dt.edges) {
    std::vector<PG::Edge_report> r;
    // An edge of the triangulation is Gabriel iff verify finds no witness for it alone.
    if (PG::verify_graph(PG::Graph_kind::gabriel, p, a, std::vector<PG::Edge>{e}, std::back_inserter(r)).extra == 0)
      filtered.push_back(e);
  }
  std::vector<PG::Edge_report> reports;
  const PG::Verification_summary s = PG::verify_graph(PG::Graph_kind::gabriel, p, a, filtered, std::back_inserter(reports));
  CHECK(s.extra == 0);
  CHECK(s.missing == 9); // the 9 diagonals the triangulation left out
  for (const auto& r : reports) CHECK(r.verdict == PG::Edge_verdict::missing);
}

TEST_CASE("verify_graph: a spanning tree of edges that are each in some minimum tree", "[3d]")
{
  // ab = cd = 1 and the four other pairs sqrt(3/2): the minimum trees are ab, cd and one of the
  // four; the tree ac, ad, bc uses three of them and is not minimal.
  const std::vector<K::Point_3> p = {{-0.5, 0, 0}, {0.5, 0, 0}, {0, -0.5, 1}, {0, 0.5, 1}};
  PG::Graph_arguments<double> a;
  std::vector<PG::Edge_report> reports;
  const std::vector<PG::Edge> candidate = {{0, 2}, {0, 3}, {1, 2}};
  const PG::Verification_summary s =
    PG::verify_graph(PG::Graph_kind::minimum_spanning_tree, p, a, candidate, std::back_inserter(reports));
  CHECK_FALSE(s.equal);
  CHECK(s.components == 1);
  REQUIRE(reports.size() == 2);
  for (const auto& r : reports) {
    CHECK(r.verdict == PG::Edge_verdict::extra);
    CHECK(r.reason == PG::Edge_reason::heavier_edge);
    CHECK(r.radius_i == 1.0);
  }
  const std::set<std::vector<std::size_t>> witnesses = {reports[0].witnesses, reports[1].witnesses};
  CHECK(witnesses == std::set<std::vector<std::size_t>>{{0, 1}, {2, 3}});
  const std::vector<PG::Edge> minimal = {{0, 1}, {2, 3}, {1, 3}};
  CHECK(PG::verify_graph(PG::Graph_kind::minimum_spanning_tree, p, a, minimal, std::back_inserter(reports)).equal);
}

int main(int argc, char* argv[]) { return pt::run_catch(argc, argv); }
