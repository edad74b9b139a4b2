// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

// The point-cloud surface commands of proximity_graph: evaluate, project, intersect and mesh. The
// cloud is a point file (three numbers per line, or six: the point and an oriented normal) or the
// vertices of a PLY/OFF file; the queries are point files (six numbers per line for rays). One
// output line per query line, in the order of the input; where the surface is not defined at a
// query (no plane fits the cloud there) the line is nan and a warning names the query's line. The
// queries are answered in parallel, each into a slot of its own, and written in their order: the
// output is the same for any number of threads.

#include "commands/surface_commands.h"
#include "commands/intersection_command.h"
#include "commands/surface_inputs.h"

#include "cli/arguments.h"
#include "cli/help.h"
#include "cli/option_values.h"
#include "cli_error.h"
#include "number_parsing.h"
#include "mesh_file_reader.h"
#include "output_writers.h"
#include "point_reader.h"
#include "progress.h"
#include "thread_limit.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/mesh_point_set_surface.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

namespace PG = CGAL::Proximity_graphs;

namespace pg_cli {
namespace {

const char* const program_name = "proximity_graph";

typedef CGAL::Epick K;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef PG::Point_set_surface_3<K> Surface;

enum class Command { evaluate, project, intersect, mesh };

struct Surface_command_options
{
  Command command = Command::evaluate;
  PG::Point_set_surface_options surface;
  PG::Surface_meshing_options meshing;
  std::size_t max_vertices = 10000000;
  std::vector<std::string> inputs;
  std::string output;
  bool quiet = false;
  bool status = false; // project: append the status word to each line
  std::size_t threads = 0; // --threads (0: all cores)
};

const std::pair<const char*, Command> command_names[] = {
  {"evaluate", Command::evaluate}, {"project", Command::project}, {"intersect", Command::intersect},
  {"intersect-rays", Command::intersect}, {"mesh", Command::mesh}};

// the command of two clouds (commands/intersection_command.cpp)
const char* const cloud_intersection_name = "intersect-clouds";

std::string command_name(Command c)
{
  for(const auto& [name, command] : command_names)
    if(command == c) return name;
  return "";
}

// The options of each command, with their help.
const std::vector<Option>& options_of(Command c)
{
  static const std::vector<Option>& surface = surface_options();
  static const std::vector<Option> mesh = {
    {"--facet-size", nullptr, "S", "the largest facet radius (default: 2 times the\nmedian spacing)"},
    {"--facet-distance", nullptr, "D", "the largest distance of a facet to the surface\n(default: 1/2 the median spacing)"},
    {"--max-vertices", nullptr, "N", "fail rather than make a mesh of more than N\nvertices (10000000)"},
  };
  static const std::vector<Option> output = {{"--output", "-o", "FILE", "write to FILE instead of standard output"}};
  static const std::vector<Option> mesh_output = {{"--output", "-o", "FILE", "the mesh file, .off or .ply (required)"}};
  static const std::vector<Option> threads = {threads_option()};
  static const std::vector<Option> quiet = {{"--quiet", "-q", nullptr, "no progress or summary on stderr"}};
  static const std::vector<Option> status = {
    {"--status", nullptr, nullptr,
     "append how each projection ended: converged,\noutside-domain, no-support, outside-boundary or\nno-convergence"}};
  static const std::vector<Option> quiet_queries = {
    {"--quiet", "-q", nullptr, "no progress or summary on stderr (the warnings\nabout queries stay)"}};
  static const auto joined = [](std::vector<std::vector<Option>> parts) {
    std::vector<Option> all;
    for(const auto& p : parts) all.insert(all.end(), p.begin(), p.end());
    return all;
  };
  static const std::vector<Option> queries = joined({surface, output, threads, quiet_queries}),
                                   projections = joined({surface, status, output, threads, quiet_queries}),
                                   meshing = joined({surface, mesh, mesh_output, threads, quiet});
  return c == Command::mesh ? meshing : (c == Command::project ? projections : queries);
}

} // namespace

const std::vector<Option>& surface_options()
{
  static const std::vector<Option> surface = {
    {"--distance", nullptr, "euclidean|geodesic",
     "how the weights measure distance (geodesic: from the\nquery's foot, separated along the graph; the default)"},
    {"--kernel", nullptr, "gaussian|cubic|tricube|wendland", "the weight function (gaussian)"},
    {"--graph", nullptr, "rsig|esig",
     "the graph on the cloud: the r-sphere-of-influence\ngraph (the default) or its ellipsoidal variant,\nwhich joins close sheets less"},
    {"--r", nullptr, "K", "r of the (ellipsoidal) r-sphere-of-influence graph (3)"},
    {"--eta", nullptr, "E", "scale of the automatic bandwidth (3)"},
    {"--bandwidth", nullptr, "H", "a fixed bandwidth instead of the automatic one"},
    {"--no-boundary", nullptr, nullptr, "no boundary detection (closed clouds)"},
    {"--prune", nullptr, "F",
     "build the graph pruned: edges at least Q3 + F IQR long\nare virtual (f uses the real edges only)"},
  };
  return surface;
}

bool apply_surface_option(const std::string& a, const std::string& v, PG::Point_set_surface_options& surface)
{
  if(a == "--distance") {
    if(v == "euclidean") surface.distance = PG::Surface_distance::euclidean;
    else if(v == "geodesic") surface.distance = PG::Surface_distance::geodesic;
    else throw Cli_error("--distance must be euclidean or geodesic, got " + internal::quoted_token(v));
  } else if(a == "--graph") {
    if(v == "rsig") surface.graph = PG::Surface_graph::r_sphere_of_influence;
    else if(v == "esig") surface.graph = PG::Surface_graph::ellipsoidal_sphere_of_influence;
    else throw Cli_error("--graph must be rsig or esig, got " + internal::quoted_token(v));
  } else if(a == "--kernel") {
    if(v == "gaussian") surface.kernel = PG::Surface_kernel::gaussian;
    else if(v == "cubic") surface.kernel = PG::Surface_kernel::cubic;
    else if(v == "tricube") surface.kernel = PG::Surface_kernel::tricube;
    else if(v == "wendland") surface.kernel = PG::Surface_kernel::wendland;
    else throw Cli_error("--kernel must be gaussian, cubic, tricube or wendland, got " + internal::quoted_token(v));
  } else if(a == "--r") {
    const double r = parse_nonnegative("--r", v, false);
    if(r != std::floor(r) || r > 1e6) throw Cli_error("--r must be an integer >= 1, got " + internal::quoted_token(v));
    surface.r = std::size_t(r);
  } else if(a == "--eta") surface.eta = parse_nonnegative("--eta", v, false);
  else if(a == "--bandwidth") surface.bandwidth = parse_nonnegative("--bandwidth", v, false);
  else if(a == "--no-boundary") surface.detect_boundary = false;
  else if(a == "--prune") surface.prune_factor = parse_nonnegative("--prune", v, true);
  else return false;
  return true;
}

namespace {

Surface_command_options parse_arguments(int argc, char** argv)
{
  Surface_command_options o;
  for(const auto& [name, command] : command_names)
    if(std::string_view(argv[1]) == name) o.command = command;
  const std::string cmd = command_name(o.command);
  o.inputs = parse_options(argc, argv, 2, options_of(o.command), Option_syntax::separate, cmd,
                           [&](const Option& option, const std::string& v) {
    const std::string a = option.name;
    if(apply_surface_option(a, v, o.surface)) return;
    if(a == "--facet-size") o.meshing.facet_size = parse_nonnegative(a, v, false);
    else if(a == "--facet-distance") o.meshing.facet_distance = parse_nonnegative(a, v, false);
    else if(a == "--max-vertices") {
      // an integer, also written 1e7; 2^53 keeps every such number exact
      const double n = parse_nonnegative(a, v, false);
      if(n != std::floor(n) || n < 4 || n > 9007199254740992.0)
        throw Cli_error("--max-vertices must be an integer >= 4, got " + internal::quoted_token(v));
      o.max_vertices = std::size_t(n);
    }
    else if(a == "--output") o.output = v;
    else if(a == "--threads") o.threads = parse_thread_count(v, Option_syntax::separate);
    else if(a == "--quiet") o.quiet = true;
    else if(a == "--status") o.status = true;
  });
  const std::size_t wanted = o.command == Command::mesh ? 1 : 2;
  if(o.inputs.size() != wanted)
    throw Cli_error(cmd + " takes " + (wanted == 1 ? "one input, CLOUD" : "two inputs, CLOUD and " +
                                                        std::string(o.command == Command::intersect ? "RAYS" : "QUERIES")) +
                    "; got " + std::to_string(o.inputs.size()));
  if(o.command == Command::mesh && o.output.empty()) throw Cli_error("mesh needs -o OUT.off or -o OUT.ply");
  if(o.command == Command::mesh && !has_extension(o.output, ".off") && !has_extension(o.output, ".ply"))
    throw Cli_error("mesh writes .off or .ply files, not " + internal::quoted_token(o.output));
  return o;
}

} // namespace

// A point file with `allowed` numbers per line (3, or 3 and 6), or the vertices of a PLY/OFF file.
Raw_points<double> read_points(const std::string& path, const std::vector<int>& allowed, const std::string& what,
                               Progress& progress)
{
  const std::string name = display_name(path);
  if(is_mesh_file(path)) {
    if(allowed.front() != 3) throw Cli_error(name, 0, what + " must be a text file with six numbers per line");
    return read_mesh_points(path);
  }
  Dimension_range dims;
  dims.min = allowed.front();
  dims.max = allowed.back();
  dims.graph = what;
  Input_text text(path);
  Raw_points<double> raw = parse_point_text<double>(
    text.view(), name, dims, [](std::string_view t, double& v) { return parse_double(t, v); },
    [](std::string_view, Parse_status) { return std::string(); }, &progress);
  bool ok = false;
  for(int d : allowed) ok = ok || raw.dimension == d;
  if(!ok) {
    std::string counts = std::to_string(allowed.front());
    if(allowed.size() > 1) counts += " or " + std::to_string(allowed.back());
    throw Cli_error(name, raw.line_of(0), std::to_string(raw.dimension) + " numbers per line, but " + what + " needs " +
                                           counts + " (x y z" + (allowed.size() > 1 ? ", optionally followed by a normal)" : ")"));
  }
  return raw;
}

namespace {

// What is wrong with a normal or a ray direction (x, y, z), or nullptr: any nonzero finite vector
// will do, however long or short, since the library scales it to unit length.
const char* direction_problem(const double* v)
{
  if(!(std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]))) return "is not finite";
  if(v[0] == 0 && v[1] == 0 && v[2] == 0) return "is zero";
  return nullptr;
}

} // namespace

std::unique_ptr<Surface> read_surface(const std::string& path, const PG::Point_set_surface_options& options,
                                      Progress& progress)
{
  progress.phase(("reading " + display_name(path)).c_str());
  const Raw_points<double> cloud = read_points(path, {3, 6}, "the cloud", progress);
  const std::size_t d = std::size_t(cloud.dimension);
  std::vector<std::pair<Point_3, Vector_3>> points;
  const std::string name = display_name(path);
  for(std::size_t i = 0; i < cloud.size(); ++i) {
    const double* c = cloud.coordinates.data() + d * i;
    points.push_back({Point_3(c[0], c[1], c[2]), d == 6 ? Vector_3(c[3], c[4], c[5]) : Vector_3(0, 0, 0)});
    if(d == 6)
      if(const char* problem = direction_problem(c + 3))
        throw Cli_error(name, cloud.line_of(i), std::string("the normal ") + problem);
  }
  progress.phase("building the surface");
  const CGAL::First_of_pair_property_map<std::pair<Point_3, Vector_3>> point_map;
  const CGAL::Second_of_pair_property_map<std::pair<Point_3, Vector_3>> normal_map;
  try {
    if(d == 6)
      return std::make_unique<Surface>(points, options, CGAL::parameters::point_map(point_map).normal_map(normal_map));
    return std::make_unique<Surface>(points, options, CGAL::parameters::point_map(point_map));
  } catch(const PG::Invalid_input& e) {
    // An error about one point names its line as well.
    if(e.index() != PG::Invalid_input::npos && cloud.line_of(e.index()) > 0)
      throw Cli_error(name, cloud.line_of(e.index()), e.what());
    throw;
  }
}

namespace {

// Where no plane fits the cloud, the reason in words.
std::string no_plane_reason(PG::Surface_fit fit)
{
  return fit == PG::Surface_fit::point ? "the cloud points weighted there are all at one place"
                                       : "the cloud points weighted there lie on one line";
}

// The warnings of the queries where the surface is not defined: "FILE:LINE: warning: ...", the
// first `named_limit` of them one by one, then how many more, so that a whole file of such queries
// does not flood the terminal.
class Query_warnings
{
public:
  static constexpr std::size_t named_limit = 20;

  Query_warnings(std::string file, Progress& progress) : file_(std::move(file)), progress_(progress) {}

  void add(std::size_t line, const std::string& text)
  {
    if(++count_ <= named_limit) progress_.message(file_ + ":" + std::to_string(line) + ": warning: " + text);
  }

  void finish(const std::string& what)
  {
    if(count_ > named_limit)
      progress_.message(std::string(program_name) + ": " + file_ + ": warning: " + std::to_string(count_ - named_limit) +
                        " more " + what + " (the first " + std::to_string(named_limit) + " are named above)");
  }

  std::size_t count() const { return count_; }

private:
  std::string file_;
  Progress& progress_;
  std::size_t count_ = 0;
};

void write_point(Writer& w, const std::optional<Point_3>& p, const char* status = nullptr)
{
  if(!p)
    w << "nan nan nan";
  else
    w << p->x() << ' ' << p->y() << ' ' << p->z();
  if(status != nullptr) w << ' ' << status;
  w << '\n';
}

// What one query gives, kept until the query's line is written: f (evaluate), the point found
// (project, intersect), how the projection ended, and how the weighted points spread where no
// plane fits them (for the warnings).
struct Answer
{
  double value = 0;
  std::optional<Point_3> point;
  PG::Projection_status status = PG::Projection_status::converged;
  PG::Surface_fit fit = PG::Surface_fit::plane;
};

// Answers the query at c (x y z, and for a ray dx dy dz): the surface's const queries may run
// from several threads at once.
Answer answer(Command command, const Surface& surface, const double* c)
{
  const Point_3 x(c[0], c[1], c[2]);
  Answer a;
  if(command == Command::evaluate) {
    const Surface::Evaluation e = surface.evaluate(x);
    a.value = e.value;
    a.fit = e.fit;
  } else if(command == Command::project) {
    const Surface::Projection p = surface.projection(x);
    a.point = p.point;
    a.status = p.status;
    a.fit = p.fit;
  } else {
    // (not a Ray_3: its second point would lose a direction much shorter than the source's coordinates)
    a.point = surface.intersect(x, Vector_3(c[3], c[4], c[5]));
  }
  return a;
}

// The queries are answered a block at a time, in parallel within the block, and each block is
// written, warnings included, in query order before the next is answered: the memory stays bounded
// however many queries there are. The chunks are small since queries cost very unevenly (a
// projection takes up to 50 evaluations of f, one outside its domain none).
constexpr std::size_t query_block = 8192;
constexpr std::size_t query_grain = 16;

// Calls f(begin, end) on chunks covering [0, n): TBB's, split no finer than query_grain items, or
// without TBB one call. (The library's loop of this kind is internal to it: tools may not use it.)
template <class F>
void for_each_query_chunk(std::size_t n, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, query_grain),
                    [&](const tbb::blocked_range<std::size_t>& r) { f(r.begin(), r.end()); });
#else
  if(n > 0) f(std::size_t(0), n);
#endif
}

int run_queries(const Surface_command_options& o, const Surface& surface, Progress& progress)
{
  const bool rays = o.command == Command::intersect;
  progress.phase(("reading " + display_name(o.inputs[1])).c_str());
  const Raw_points<double> queries = read_points(o.inputs[1], {rays ? 6 : 3}, rays ? "a ray" : "a query", progress);
  const std::size_t d = std::size_t(queries.dimension), n = queries.size();
  progress.phase((command_name(o.command) + " " + std::to_string(n) + (rays ? " rays" : " queries")).c_str());
  const std::string name = display_name(o.inputs[1]);
  std::size_t failed = 0;
  Query_warnings warnings(name, progress);
  // Every ray is checked before any output, so that a bad one leaves no partial output behind.
  if(rays)
    for(std::size_t i = 0; i < n; ++i)
      if(const char* problem = direction_problem(queries.coordinates.data() + d * i + 3))
        throw Cli_error(name, queries.line_of(i), std::string("the ray's direction ") + problem);
  // The fraction done counts every thread's queries; only the calling thread reports it, so that
  // it never goes back.
  std::atomic<std::size_t> done{0};
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<Answer> answers;
  write_output(o.output, [&](Writer& w) {
    for(std::size_t first = 0; first < n; first += query_block) {
      const std::size_t count = (std::min)(query_block, n - first);
      answers.assign(count, Answer());
      for_each_query_chunk(count, [&](std::size_t begin, std::size_t end) {
        for(std::size_t k = begin; k < end; ++k)
          answers[k] = answer(o.command, surface, queries.coordinates.data() + d * (first + k));
        const std::size_t now = done.fetch_add(end - begin) + (end - begin);
        if(std::this_thread::get_id() == caller) progress.fraction(double(now) / double(n));
      });
      for(std::size_t k = 0; k < count; ++k) {
        const Answer& a = answers[k];
        const std::size_t line = queries.line_of(first + k);
        if(o.command == Command::evaluate) {
          if(std::isnan(a.value)) {
            ++failed;
            warnings.add(line, "no plane fits the cloud near this query (" + no_plane_reason(a.fit) +
                                 ") and no oriented normal is known there: f is not defined (nan)");
            w << "nan\n";
          } else {
            w << a.value << '\n';
          }
        } else if(o.command == Command::project) {
          failed += !a.point;
          if(a.status == PG::Projection_status::no_support)
            warnings.add(line, "no plane fits the cloud on the way from this query to the surface (" +
                                 no_plane_reason(a.fit) + "): not projected (nan nan nan)");
          write_point(w, a.point, o.status ? PG::projection_status_name(a.status) : nullptr);
        } else {
          failed += !a.point;
          write_point(w, a.point);
        }
      }
    }
  });
  warnings.finish(o.command == Command::evaluate ? "queries have no value" : "queries have no plane on the way");
  std::string summary = std::to_string(surface.size()) + " cloud points, " + std::to_string(n) + (rays ? " rays" : " queries");
  if(o.command == Command::evaluate)
    summary += failed > 0 ? ", " + std::to_string(failed) + " without a value" : "";
  else
    summary += ", " + std::to_string(failed) + (rays ? " without a hit" : " not projected") +
               (warnings.count() > 0 ? " (" + std::to_string(warnings.count()) + " for want of a plane)" : "");
  progress.finish(summary);
  return 0;
}

int run_mesh(const Surface_command_options& o, const Surface& surface, Progress& progress)
{
  progress.phase("meshing the zero set");
  CGAL::Surface_mesh<Point_3> mesh;
  try {
    PG::mesh_point_set_surface(surface, mesh, o.meshing, PG::parameters::maximum_number_of_vertices(o.max_vertices));
  } catch(const PG::Invalid_input& e) {
    // The cloud is what cannot be meshed (open, or too large for the bound): name its file.
    std::string what = e.what();
    if(what.find("the largest number of vertices allowed") != std::string::npos)
      what += "; raise --max-vertices or the facet size";
    throw Cli_error(display_name(o.inputs[0]), 0, what);
  }
  if(num_faces(mesh) == 0) throw Cli_error("the mesher found no surface in the cloud's bounding sphere");
  progress.phase("writing");
  const bool ply = has_extension(o.output, ".ply");
  write_output(o.output, [&](Writer& w) {
    // Vertex indices of the mesh are contiguous: it was just built, nothing removed.
    if(ply)
      w << "ply\nformat ascii 1.0\nelement vertex " << std::size_t(num_vertices(mesh))
        << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << std::size_t(num_faces(mesh))
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    else
      w << "OFF\n" << std::size_t(num_vertices(mesh)) << ' ' << std::size_t(num_faces(mesh)) << " 0\n";
    for(auto v : vertices(mesh)) w << mesh.point(v).x() << ' ' << mesh.point(v).y() << ' ' << mesh.point(v).z() << '\n';
    for(auto f : faces(mesh)) {
      w << "3";
      for(auto v : vertices_around_face(halfedge(f, mesh), mesh)) w << ' ' << std::size_t(v);
      w << '\n';
    }
  });
  progress.finish(std::to_string(surface.size()) + " cloud points, mesh of " + std::to_string(num_vertices(mesh)) +
                  " vertices and " + std::to_string(num_faces(mesh)) + " triangles" +
                  (CGAL::is_closed(mesh) ? ", closed" : ", with borders"));
  return 0;
}

} // namespace

bool is_surface_command(std::string_view name)
{
  if(name == cloud_intersection_name) return true;
  for(const auto& entry : command_names)
    if(name == entry.first) return true;
  return false;
}

int run_surface_command(int argc, char** argv)
{
  if(std::string_view(argv[1]) == cloud_intersection_name) return run_cloud_intersection(argc, argv);
  const Surface_command_options o = parse_arguments(argc, argv);
  const Thread_limit thread_limit(o.threads); // building the surface as well as the queries
  Progress progress(program_name, !o.quiet);
  const std::unique_ptr<Surface> surface = read_surface(o.inputs[0], o.surface, progress);
  return o.command == Command::mesh ? run_mesh(o, *surface, progress) : run_queries(o, *surface, progress);
}

const char* const cloud_help =
  "CLOUD: x y z per line, or x y z nx ny nz with oriented normals, or the vertices\n"
  "of a PLY or OFF file. The surface is the zero set of f(x) = n(x).(a(x) - x),\n"
  "weights over the cloud's r-sphere-of-influence graph.\n";

std::string surface_command_help(std::string_view name)
{
  if(name == cloud_intersection_name) return cloud_intersection_help();
  Command c = Command::evaluate;
  for(const auto& [n, command] : command_names)
    if(name == n) c = command;
  std::string h;
  switch(c) {
    case Command::evaluate:
      h = "Usage: proximity_graph evaluate [options] CLOUD QUERIES\n\n"
          "Prints f at each query point (x y z per line of QUERIES), or 'nan' where f is\n"
          "not defined: no plane fits the cloud there (its points near the query lie on\n"
          "a line or at one place) and no oriented normal is known; a warning on stderr\n"
          "names the line of each such query.\n";
      break;
    case Command::project:
      h = "Usage: proximity_graph project [options] CLOUD QUERIES\n\n"
          "Prints each query point (x y z per line) projected onto the surface, 'x y z',\n"
          "or 'nan nan nan' where that fails: the query is more than 5 local spacings from\n"
          "the cloud, the point found is outside a detected boundary, or the steps do not\n"
          "converge; where it fails because no plane fits the cloud on the way, a warning\n"
          "on stderr names the query's line. With --status each line ends with how the\n"
          "projection ended.\n";
      break;
    case Command::intersect:
      h = "Usage: proximity_graph intersect [options] CLOUD RAYS\n\n"
          "Prints the first crossing of each ray (ox oy oz dx dy dz per line) with the\n"
          "surface, or 'nan nan nan'.\n";
      break;
    case Command::mesh:
      h = "Usage: proximity_graph mesh [options] CLOUD -o OUT.off|OUT.ply\n\n"
          "Meshes the zero set. The cloud must be closed: an open one (a patch, a\n"
          "hemisphere) is refused before meshing. So is a mesh of more than\n"
          "--max-vertices vertices, estimated from the facet size before meshing, or\n"
          "reached while meshing (the mesher then stops).\n";
      break;
  }
  h += "\n" + std::string(cloud_help) + "\nOptions:\n";
  append_option_help(h, options_of(c));
  append_help_option(h);
  return h;
}

std::string surface_commands_overview()
{
  std::string h = "Point-cloud surface commands (CLOUD: x y z [nx ny nz] per line, or PLY/OFF):\n";
  append_help_entry(h, "evaluate CLOUD QUERIES", "the function whose zero set is the surface");
  append_help_entry(h, "project CLOUD QUERIES", "the queries projected onto the surface");
  append_help_entry(h, "intersect CLOUD RAYS", "the first crossing of each ray with the surface\n(also: intersect-rays)");
  append_help_entry(h, "intersect-clouds A B", "where the surfaces of two clouds intersect");
  append_help_entry(h, "mesh CLOUD -o FILE", "a mesh of the surface (.off or .ply)");
  return h;
}

} // namespace pg_cli
