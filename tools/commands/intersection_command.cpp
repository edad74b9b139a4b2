// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// proximity_graph intersect-clouds A B: where the surfaces of two point clouds intersect, by the
// library's point_cloud_intersection(); both surfaces are built once, then one query per pose
// (--pose, or each line of --poses). Every query runs before any output is written, so that an
// error leaves no partial output behind.

#include "commands/intersection_command.h"
#include "commands/surface_inputs.h"

#include "cli/arguments.h"
#include "cli/help.h"
#include "cli/option_values.h"
#include "cli_error.h"
#include "number_parsing.h"
#include "output_writers.h"
#include "progress.h"
#include "thread_limit.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/Surface_path_tables.h>
#include <CGAL/Proximity_graphs/point_cloud_intersection.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace PG = CGAL::Proximity_graphs;

namespace pg_cli {
namespace {

typedef CGAL::Epick K;
typedef K::Point_3 Point_3;
typedef PG::Point_set_surface_3<K> Surface;
typedef CGAL::Aff_transformation_3<K> Transformation;
typedef PG::Intersection_point<K> Record;

enum class Format { points, brackets, polylines, json };
enum class Method { chapter, brute_force };

struct Pose
{
  double q[4] = {1, 0, 0, 0}; // qw qx qy qz
  double t[3] = {0, 0, 0};
};

struct Intersection_options
{
  PG::Point_set_surface_options surface;
  std::size_t samples = 200;
  double probability = 0.97;
  double precision = 0;
  PG::Intersection_refinement refinement = PG::Intersection_refinement::sphere_sampling;
  PG::Intersection_paths paths = PG::Intersection_paths::on_the_fly;
  std::size_t table_entries = 1024;
  bool virtual_edges = true, symmetric = false, all_brackets = false, test = false, stats = false;
  unsigned seed = 0;
  std::optional<Pose> pose;
  std::string poses;
  Format format = Format::points;
  Method method = Method::chapter;
  std::vector<std::string> inputs;
  std::string output;
  bool quiet = false;
  std::size_t threads = 0;
};

const std::vector<Option>& options()
{
  static const std::vector<Option> own = {
    {"--samples", nullptr, "N", "the samples drawn from A in the common box (200)"},
    {"--probability", nullptr, "P", "the probability that they cover every surfel (0.97)"},
    {"--precision", nullptr, "E", "refine each approximate point to |f_A|, |f_B| <= E\n(default 0: approximate points only)"},
    {"--refine", nullptr, "sampling|covering|newton",
     "how: random points in the intersection sphere (the\ndefault), the centres of its covering, or Newton steps"},
    {"--paths", nullptr, "on-the-fly|precomputed",
     "search the paths from each sample (the default), or\nread them from tables built with the surfaces"},
    {"--table-entries", nullptr, "N",
     "the most entries of a precomputed list (1024; the\ntables take 16 N bytes per point of A)"},
    {"--no-virtual", nullptr, nullptr, "paths take no virtual (pruned) edges"},
    {"--symmetric", nullptr, nullptr, "also sample B and bracket it against A's surface"},
    {"--all-brackets", nullptr, nullptr, "every partner of opposite sign, not the first"},
    {"--seed", nullptr, "S", "the random seed (0)"},
    {"--pose", nullptr, "\"qw qx qy qz tx ty tz\"",
     "place B by this rotation (a quaternion of any\nnonzero length) and translation"},
    {"--poses", nullptr, "FILE", "one query per line of FILE (seven numbers as --pose);\nthe surfaces are built once"},
    {"--test", nullptr, nullptr, "print intersect or disjoint; exit status 0 or 1"},
    {"--format", nullptr, "points|brackets|polylines|json",
     "points: x y z kind f_a f_b per point (the precise ones\nwith --precision); brackets: i j f(i) f(j);\npolylines: CGAL's text format; json: all of it"},
    {"--stats", nullptr, nullptr, "key=value lines about each query on stderr"},
    {"--method", nullptr, "chapter|brute-force",
     "the randomized query (the default) or every graph edge\nin the common box (the reference)"},
  };
  static const std::vector<Option> all = [] {
    std::vector<Option> a = surface_options();
    a.insert(a.end(), own.begin(), own.end());
    a.push_back({"--output", "-o", "FILE", "write to FILE instead of standard output"});
    a.push_back(threads_option());
    a.push_back({"--quiet", "-q", nullptr, "no progress or summary on stderr"});
    return a;
  }();
  return all;
}

// "qw qx qy qz tx ty tz": seven finite numbers, the quaternion not zero.
Pose parse_pose(const std::string& where, const std::vector<double>& v)
{
  if(v.size() != 7) throw Cli_error(where + " needs seven numbers, qw qx qy qz tx ty tz; got " + std::to_string(v.size()));
  for(double x : v)
    if(!std::isfinite(x)) throw Cli_error(where + ": the numbers must be finite");
  Pose p;
  std::copy(v.begin(), v.begin() + 4, p.q);
  std::copy(v.begin() + 4, v.end(), p.t);
  if(p.q[0] == 0 && p.q[1] == 0 && p.q[2] == 0 && p.q[3] == 0) throw Cli_error(where + ": the quaternion is zero");
  return p;
}

// the rigid motion of a pose: the rotation of its quaternion scaled to unit length, then the shift
Transformation transformation_of(const Pose& p)
{
  const double l = std::hypot(std::hypot(p.q[0], p.q[1]), std::hypot(p.q[2], p.q[3]));
  const double w = p.q[0] / l, x = p.q[1] / l, y = p.q[2] / l, z = p.q[3] / l;
  return Transformation(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), p.t[0],
                        2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x), p.t[1],
                        2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y), p.t[2]);
}

Intersection_options parse_arguments(int argc, char** argv)
{
  Intersection_options o;
  o.surface.prune_factor = 1.0;
  o.inputs = parse_options(argc, argv, 2, options(), Option_syntax::separate, "intersect-clouds",
                           [&](const Option& option, const std::string& v) {
    const std::string a = option.name;
    if(apply_surface_option(a, v, o.surface)) return;
    if(a == "--samples") o.samples = parse_count("--samples", v);
    else if(a == "--probability") {
      o.probability = parse_nonnegative(a, v, false);
      if(!(o.probability < 1)) throw Cli_error("--probability must lie strictly between 0 and 1, got " + internal::quoted_token(v));
    } else if(a == "--precision") o.precision = parse_nonnegative(a, v, true);
    else if(a == "--refine") {
      if(v == "sampling") o.refinement = PG::Intersection_refinement::sphere_sampling;
      else if(v == "covering") o.refinement = PG::Intersection_refinement::sphere_covering;
      else if(v == "newton") o.refinement = PG::Intersection_refinement::newton;
      else throw Cli_error("--refine must be sampling, covering or newton, got " + internal::quoted_token(v));
    } else if(a == "--paths") {
      if(v == "on-the-fly") o.paths = PG::Intersection_paths::on_the_fly;
      else if(v == "precomputed") o.paths = PG::Intersection_paths::precomputed;
      else throw Cli_error("--paths must be on-the-fly or precomputed, got " + internal::quoted_token(v));
    } else if(a == "--table-entries") o.table_entries = parse_count("--table-entries", v);
    else if(a == "--no-virtual") o.virtual_edges = false;
    else if(a == "--symmetric") o.symmetric = true;
    else if(a == "--all-brackets") o.all_brackets = true;
    else if(a == "--seed") {
      const std::size_t s = parse_count("--seed", v, true);
      o.seed = unsigned(s);
    } else if(a == "--pose") {
      std::vector<double> numbers;
      std::istringstream in(v);
      for(std::string token; in >> token;) {
        double x = 0;
        if(parse_double(token, x) != Parse_status::ok)
          throw Cli_error("--pose: " + internal::quoted_token(token) + " is not a number");
        numbers.push_back(x);
      }
      o.pose = parse_pose("--pose", numbers);
    } else if(a == "--poses") o.poses = v;
    else if(a == "--test") o.test = true;
    else if(a == "--format") {
      if(v == "points") o.format = Format::points;
      else if(v == "brackets") o.format = Format::brackets;
      else if(v == "polylines") o.format = Format::polylines;
      else if(v == "json") o.format = Format::json;
      else throw Cli_error("--format must be points, brackets, polylines or json, got " + internal::quoted_token(v));
    } else if(a == "--stats") o.stats = true;
    else if(a == "--method") {
      if(v == "chapter") o.method = Method::chapter;
      else if(v == "brute-force") o.method = Method::brute_force;
      else throw Cli_error("--method must be chapter or brute-force, got " + internal::quoted_token(v));
    } else if(a == "--output") o.output = v;
    else if(a == "--threads") o.threads = parse_thread_count(v, Option_syntax::separate);
    else if(a == "--quiet") o.quiet = true;
  });
  if(o.inputs.size() != 2) throw Cli_error("intersect-clouds takes two inputs, A and B; got " + std::to_string(o.inputs.size()));
  if(o.pose && !o.poses.empty()) throw Cli_error("--pose and --poses exclude each other");
  if(o.test && o.precision > 0) throw Cli_error("--test answers yes or no: it takes no --precision");
  return o;
}

// One query's outcome.
struct Query
{
  std::vector<Record> points;
  std::vector<PG::Intersection_bracket> brackets;
  std::vector<std::vector<Point_3>> polylines;
  PG::Intersection_statistics statistics;
  PG::Point_cloud_intersection_status status = PG::Point_cloud_intersection_status::none_found;
  bool found = false;
};

Query run_query(const Intersection_options& o, const Surface& a, const Surface& b, const Transformation& t,
                const PG::Surface_path_tables<K>* tables)
{
  Query q;
  const auto np = PG::parameters::coverage_probability(o.probability)
                    .precision(o.precision)
                    .refinement(o.refinement)
                    .use_virtual_edges(o.virtual_edges)
                    .paths(tables != nullptr ? PG::Intersection_paths::precomputed : PG::Intersection_paths::on_the_fly)
                    .all_brackets(o.all_brackets)
                    .symmetric(o.symmetric)
                    .exhaustive(o.method == Method::brute_force)
                    .statistics(q.statistics)
                    .status(q.status)
                    .brackets_output(std::back_inserter(q.brackets))
                    .polylines_output(std::back_inserter(q.polylines));
  // the query with the package's parameters `package` (with or without the tables), then CGAL's
  const auto query = [&](const auto& package) {
    const auto all = package.number_of_samples(o.samples).random_seed(o.seed).transformation(t);
    if(o.test) {
      q.found = PG::do_point_clouds_intersect(a, b, all);
    } else {
      PG::point_cloud_intersection<CGAL::Parallel_tag>(a, b, std::back_inserter(q.points), all);
      q.found = !q.points.empty();
    }
  };
  if(tables != nullptr)
    query(np.path_tables(*tables));
  else
    query(np);
  return q;
}

const char* kind_name(PG::Intersection_point_kind k)
{
  return k == PG::Intersection_point_kind::precise ? "precise" : "approximate";
}

// the points a query writes: the precise ones with --precision, else the approximate ones
bool written(const Intersection_options& o, const Record& p)
{
  return (p.kind == PG::Intersection_point_kind::precise) == (o.precision > 0);
}

void write_json(Writer& w, const Intersection_options& o, const Query& q)
{
  w << "{\"status\": \"" << PG::point_cloud_intersection_status_name(q.status) << "\", \"points\": [";
  bool first = true;
  for(const Record& p : q.points) {
    if(!written(o, p)) continue;
    w << (first ? "" : ", ") << "{\"x\": " << p.point.x() << ", \"y\": " << p.point.y() << ", \"z\": " << p.point.z()
      << ", \"kind\": \"" << kind_name(p.kind) << "\", \"cloud\": " << p.cloud << ", \"index\": " << p.index
      << ", \"f_a\": " << p.value_a << ", \"f_b\": " << p.value_b << ", \"radius\": " << p.radius << "}";
    first = false;
  }
  w << "], \"brackets\": [";
  first = true;
  for(const PG::Intersection_bracket& b : q.brackets) {
    w << (first ? "" : ", ") << "[" << b.cloud << ", " << b.sample << ", " << b.partner << ", " << b.value_sample << ", "
      << b.value_partner << "]";
    first = false;
  }
  w << "], \"polylines\": " << q.polylines.size() << "}";
}

void write_query(Writer& w, const Intersection_options& o, const Query& q, const std::string& prefix)
{
  if(o.test) {
    w << prefix << (q.found ? "intersect" : "disjoint") << '\n';
    return;
  }
  switch(o.format) {
  case Format::points:
    for(const Record& p : q.points)
      if(written(o, p))
        w << prefix << p.point.x() << ' ' << p.point.y() << ' ' << p.point.z() << ' ' << kind_name(p.kind) << ' '
          << p.value_a << ' ' << p.value_b << '\n';
    break;
  case Format::brackets:
    for(const PG::Intersection_bracket& b : q.brackets)
      w << prefix << (o.symmetric ? (b.cloud == 0 ? "A " : "B ") : "") << b.sample << ' ' << b.partner << ' '
        << b.value_sample << ' ' << b.value_partner << '\n';
    break;
  case Format::polylines:
    for(const auto& line : q.polylines) {
      w << line.size();
      for(const Point_3& p : line) w << ' ' << p.x() << ' ' << p.y() << ' ' << p.z();
      w << '\n';
    }
    break;
  case Format::json:
    write_json(w, o, q);
    w << '\n';
    break;
  }
}

std::string statistics_lines(const Query& q, const std::string& prefix, double build_seconds, std::size_t table_bytes)
{
  const PG::Intersection_statistics& s = q.statistics;
  std::ostringstream out;
  out.precision(9);
  out << prefix << "status=" << PG::point_cloud_intersection_status_name(q.status) << " samples=" << s.samples
      << " a=" << s.surfels << " r_sample=" << s.sampling_radius << " r_surfel=" << s.surfel_radius
      << " points_in_box=" << s.points_in_box << " skipped=" << s.samples_skipped << " evaluations_a=" << s.evaluations_a
      << " evaluations_b=" << s.evaluations_b << " brackets=" << s.brackets << " rejected_jumps=" << s.rejected_jumps
      << " rejected_away=" << s.rejected_away << " approximate=" << s.approximate_points << " precise=" << s.precise_points
      << " refinement_failures=" << s.refinement_failures << " table_hits=" << s.table_hits
      << " table_misses=" << s.table_misses << " settled=" << s.settled_vertices << " time_build_s=" << build_seconds
      << " time_query_s=" << s.seconds << " table_bytes=" << table_bytes << " seed=" << s.seed;
  return out.str();
}

} // namespace

int run_cloud_intersection(int argc, char** argv)
{
  const Intersection_options o = parse_arguments(argc, argv);
  const Thread_limit thread_limit(o.threads);
  Progress progress("proximity_graph", !o.quiet);
  std::vector<Pose> poses;
  if(!o.poses.empty()) {
    progress.phase(("reading " + display_name(o.poses)).c_str());
    const Raw_points<double> rows = read_points(o.poses, {7}, "a pose", progress);
    for(std::size_t i = 0; i < rows.size(); ++i) {
      const std::vector<double> v(rows.coordinates.begin() + std::ptrdiff_t(7 * i),
                                  rows.coordinates.begin() + std::ptrdiff_t(7 * i + 7));
      try {
        poses.push_back(parse_pose("the pose", v));
      } catch(const Cli_error& e) {
        throw Cli_error(display_name(o.poses), rows.line_of(i), std::string(e.what()));
      }
    }
  } else {
    poses.push_back(o.pose ? *o.pose : Pose());
  }
  const auto started = std::chrono::steady_clock::now();
  const std::unique_ptr<Surface> a = read_surface(o.inputs[0], o.surface, progress);
  const std::unique_ptr<Surface> b = read_surface(o.inputs[1], o.surface, progress);
  // The tables reach the largest bracket radius a query can ask (the whole of A in the common box);
  // a list beyond --table-entries is cut, and its samples search as on the fly.
  std::unique_ptr<PG::Surface_path_tables<K>> tables;
  if(o.paths == PG::Intersection_paths::precomputed && o.method == Method::chapter) {
    progress.phase("building the path tables");
    const double radius = PG::Surface_path_tables<K>::largest_bracket_radius(*a, o.samples, o.probability);
    tables = std::make_unique<PG::Surface_path_tables<K>>(
      PG::Surface_path_tables<K>::build<CGAL::Parallel_tag>(*a, radius, o.table_entries, o.virtual_edges));
  }
  const double build_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  progress.phase(("intersecting, " + std::to_string(poses.size()) + (poses.size() == 1 ? " pose" : " poses")).c_str());
  std::vector<Query> queries;
  for(std::size_t i = 0; i < poses.size(); ++i) {
    queries.push_back(run_query(o, *a, *b, transformation_of(poses[i]), tables.get()));
    progress.fraction(double(i + 1) / double(poses.size()));
  }
  const bool several = !o.poses.empty();
  std::size_t intersecting = 0;
  write_output(o.output, [&](Writer& w) {
    if(several && o.format == Format::json && !o.test) w << "[\n";
    for(std::size_t i = 0; i < queries.size(); ++i) {
      intersecting += queries[i].found;
      const std::string prefix = several && o.format != Format::polylines && o.format != Format::json ? std::to_string(i) + " " : "";
      write_query(w, o, queries[i], prefix);
      if(several && o.format == Format::json && !o.test && i + 1 < queries.size()) w << ",\n";
    }
    if(several && o.format == Format::json && !o.test) w << "]\n";
  });
  // (message() writes even with --quiet: they were asked for)
  if(o.stats)
    for(std::size_t i = 0; i < queries.size(); ++i)
      progress.message(statistics_lines(queries[i], several ? "pose=" + std::to_string(i) + " " : "", build_seconds,
                                        tables ? tables->bytes() : 0));
  progress.finish(std::to_string(a->size()) + " and " + std::to_string(b->size()) + " cloud points, " +
                  std::to_string(queries.size()) + (queries.size() == 1 ? " query, " : " queries, ") +
                  std::to_string(intersecting) + " intersecting");
  if(o.test) return intersecting > 0 ? 0 : 1;
  return 0;
}

std::string cloud_intersection_help()
{
  std::string h =
    "Usage: proximity_graph intersect-clouds [options] A B\n\n"
    "Where the surfaces of the clouds A and B intersect (both as for the other\n"
    "surface commands; the graphs are built pruned, --prune 1, so that paths can\n"
    "bridge small holes over the virtual edges, which f does not use). Samples of A\n"
    "in the common box are bracketed against B's surface by partners along A's\n"
    "graph; each bracket is narrowed by interpolation search along a path of the\n"
    "graph to an approximate point (a point of A), which --precision refines. With\n"
    "--pose or --poses, B is first moved by the rigid motion. The output is the same\n"
    "for any number of threads; --seed changes the samples.\n"
    "Exit status: 0, or with --test 0 if an intersection is found and 1 if not; 2 on\n"
    "error (then nothing is written).\n\nOptions:\n";
  append_option_help(h, options());
  append_help_option(h);
  return h;
}

} // namespace pg_cli
