// Shared plumbing of the property tests: the command-line seed, the number of
// generated inputs, readable descriptions of failing inputs, the list of problems of one
// input and how it is reported, edge-list comparisons, and the generated points in the
// kernels under test.
//
// Extra options, removed before the remaining arguments go to Catch2:
//   --pg-seed N       base seed of the generated inputs (default: a fixed value, so
//                     that runs are reproducible; "random" draws one)
//   --pg-inputs N     number of generated inputs per dimension (default per test)
//   --pg-first N      index of the first generated input (default 0); with
//                     --pg-inputs 1 this reruns exactly the input a failure names

#ifndef PG_PROPERTY_TEST_SUPPORT_H
#define PG_PROPERTY_TEST_SUPPORT_H

#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>

#include "generators/point_generators.h"

#include <CGAL/Epick_d.h>

#include <CGAL/Proximity_graphs/Influence_graph.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace pg_property_test {

inline std::uint64_t& seed_storage()
{
  static std::uint64_t s = 20240611u;
  return s;
}

inline std::size_t& inputs_storage()
{
  static std::size_t n = 0; // 0: use each test's default
  return n;
}

inline std::size_t& first_storage()
{
  static std::size_t n = 0;
  return n;
}

inline std::uint64_t seed() { return seed_storage(); }

// Index of the first generated input.
inline std::size_t first_input() { return first_storage(); }

// Number of generated inputs for a test whose default is `fallback`.
inline std::size_t inputs(std::size_t fallback)
{
  return inputs_storage() != 0 ? inputs_storage() : fallback;
}

inline std::string format_double(double x)
{
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x); // round-trips every double
  return buf;
}

// One line per point, in a form that can be pasted into an input file.
template <std::size_t D>
std::string describe(std::uint64_t seed, std::size_t index, const pg_gen::Named_points<D>& in)
{
  std::ostringstream os;
  os << "input " << index << " of seed " << seed << " (rerun: --pg-seed " << seed << " --pg-first " << index
     << " --pg-inputs 1), family " << in.family << ", " << in.points.size() << " points in " << D << "D:\n";
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    os << "  [" << i << "]";
    for (double x : in.points[i]) os << ' ' << format_double(x);
    os << '\n';
  }
  return os.str();
}

// ---------------------------------------------------------------------------
// Problems of one input, and how they are reported
// ---------------------------------------------------------------------------

// The problems found on one input (or one named case), one line each; none: all good.
using Problems = std::vector<std::string>;
// Groups of coincident input points, as the library and the oracles report them.
using Groups = std::vector<std::vector<std::size_t>>;

#ifdef CGAL_LINKED_WITH_TBB
constexpr bool have_parallel = true;
#else
constexpr bool have_parallel = false;
#endif

constexpr double inf = std::numeric_limits<double>::infinity();

// Fails the current test with the description of the input and its problems, if any.
// Returns whether there were none.
inline bool report(const std::string& description, const Problems& pr)
{
  if (pr.empty()) return true;
  std::string msg = description;
  for (const auto& p : pr) msg += "  problem: " + p + "\n";
  FAIL_CHECK(msg);
  return false;
}

// Runs f; an exception it throws is a problem.
template <class F>
void guarded(F&& f, Problems& pr)
{
  try {
    f();
  } catch (const std::exception& ex) {
    pr.push_back(std::string("unexpected exception: ") + ex.what());
  }
}

// Runs f and expects Invalid_input.
template <class F>
void expect_invalid(const std::string& what, F&& f, Problems& pr)
{
  try {
    f();
    pr.push_back(what + ": no exception, expected Invalid_input");
  } catch (const CGAL::Proximity_graphs::Invalid_input&) {
  } catch (const std::exception& ex) {
    pr.push_back(what + ": exception other than Invalid_input: " + ex.what());
  }
}

// ---------------------------------------------------------------------------
// Edge lists: sorted pairs (i, j), i < j, of input indices
// ---------------------------------------------------------------------------

using Edge_pairs = std::vector<std::pair<std::size_t, std::size_t>>;

inline std::string describe_edges(const Edge_pairs& e)
{
  std::ostringstream os;
  os << '{';
  for (std::size_t k = 0; k < e.size(); ++k) os << (k ? " " : "") << e[k].first << '-' << e[k].second;
  os << '}';
  return os.str();
}

// The edges of a that are not in b.
inline Edge_pairs difference(const Edge_pairs& a, const Edge_pairs& b)
{
  Edge_pairs out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

// The library's edges against the expected ones, with the edges missing and the extra ones;
// `expected_name` is what the message calls the expected edges.
inline void compare_edges(const std::string& what, const Edge_pairs& lib, const Edge_pairs& expected, Problems& pr,
                          const char* expected_name = "oracle")
{
  if (lib == expected) return;
  pr.push_back(what + ": library " + describe_edges(lib) + " " + expected_name + " " + describe_edges(expected) +
               " missing " + describe_edges(difference(expected, lib)) + " extra " +
               describe_edges(difference(lib, expected)));
}

// ---------------------------------------------------------------------------
// Results of the radius-based graphs
// ---------------------------------------------------------------------------

inline const char* index_name(CGAL::Proximity_graphs::Spatial_index s)
{
  switch (s) {
  case CGAL::Proximity_graphs::Spatial_index::grid: return "grid";
  case CGAL::Proximity_graphs::Spatial_index::kd_tree: return "kd_tree";
  default: return "automatic";
  }
}

// The fields of Influence_graph (the r-SIG, and what the graphs derived from it share) are the
// same in two results, bit for bit; `expected_name` is what an edge difference calls b's edges.
inline void compare_influence_fields(const std::string& what, const CGAL::Proximity_graphs::Influence_graph& a,
                                     const CGAL::Proximity_graphs::Influence_graph& b, Problems& pr,
                                     const char* expected_name = "oracle")
{
  if (a.edges != b.edges) compare_edges(what + " (edges)", a.edges, b.edges, pr, expected_name);
  if (a.is_virtual != b.is_virtual) pr.push_back(what + ": is_virtual differs");
  if (a.radius != b.radius) pr.push_back(what + ": radius differs");
  if (a.radius_witness != b.radius_witness) pr.push_back(what + ": radius_witness differs");
  if (!(a.prune_threshold == b.prune_threshold)) pr.push_back(what + ": prune_threshold differs");
  if (a.duplicate_groups != b.duplicate_groups) pr.push_back(what + ": duplicate_groups differ");
}

// ---------------------------------------------------------------------------
// Generated points in the kernels under test
// ---------------------------------------------------------------------------

template <class K>
struct is_kernel_d : std::false_type {};
template <class Dim>
struct is_kernel_d<CGAL::Epick_d<Dim>> : std::true_type {};

// Point_d of a dD kernel, or Point_2 / Point_3 of a 2D / 3D kernel.
template <class K, std::size_t D>
auto to_kernel(const pg_gen::Points<D>& in)
{
  if constexpr (is_kernel_d<K>::value) {
    std::vector<typename K::Point_d> out;
    for (const auto& p : in) out.emplace_back(p.begin(), p.end());
    return out;
  } else if constexpr (D == 2) {
    std::vector<typename K::Point_2> out;
    for (const auto& p : in) out.emplace_back(p[0], p[1]);
    return out;
  } else {
    static_assert(D == 3, "2D and 3D points, or a dD kernel");
    std::vector<typename K::Point_3> out;
    for (const auto& p : in) out.emplace_back(p[0], p[1], p[2]);
    return out;
  }
}

// Parses and removes the --pg-* options, prints the seed, runs Catch2.
inline int run_catch(int argc, char* argv[])
{
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if ((a == "--pg-seed" || a == "--pg-inputs" || a == "--pg-first") && i + 1 < argc) {
      const std::string v = argv[++i];
      if (a == "--pg-seed")
        seed_storage() = (v == "random") ? std::random_device{}() * 0x100000001ull + std::random_device{}()
                                         : std::strtoull(v.c_str(), nullptr, 10);
      else if (a == "--pg-inputs")
        inputs_storage() = std::size_t(std::strtoull(v.c_str(), nullptr, 10));
      else
        first_storage() = std::size_t(std::strtoull(v.c_str(), nullptr, 10));
    } else {
      rest.push_back(argv[i]);
    }
  }
  std::cout << "property tests: --pg-seed " << seed() << std::endl;
  Catch::Session session;
  const int rc = session.applyCommandLine(int(rest.size()), rest.data());
  if (rc != 0) return rc;
  const int failures = session.run();
  if (failures != 0) std::cout << "property tests failed; rerun with --pg-seed " << seed() << std::endl;
  return failures;
}

} // namespace pg_property_test

#endif // PG_PROPERTY_TEST_SUPPORT_H
