// Shared plumbing of the property tests: the command-line seed, the number of
// generated inputs, and readable descriptions of failing inputs.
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

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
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

inline std::string describe_edges(const std::vector<std::pair<std::size_t, std::size_t>>& e)
{
  std::ostringstream os;
  os << '{';
  for (std::size_t k = 0; k < e.size(); ++k) os << (k ? " " : "") << e[k].first << '-' << e[k].second;
  os << '}';
  return os.str();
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
