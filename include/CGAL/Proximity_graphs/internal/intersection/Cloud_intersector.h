// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_CLOUD_INTERSECTOR_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_CLOUD_INTERSECTOR_H

#include <CGAL/Proximity_graphs/Intersection_point.h>
#include <CGAL/Proximity_graphs/Invalid_input.h>
#include <CGAL/Proximity_graphs/Point_set_surface_3.h>
#include <CGAL/Proximity_graphs/internal/intersection/Coverage.h>
#include <CGAL/Proximity_graphs/internal/intersection/Intersection_refiner.h>
#include <CGAL/Proximity_graphs/internal/intersection/Interpolation_search.h>
#include <CGAL/Proximity_graphs/internal/intersection/Path_search.h>
#include <CGAL/Proximity_graphs/internal/intersection/Surface_access.h>
#include <CGAL/Proximity_graphs/internal/platform/parallel.h>

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Random.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// The settings of one query, read from its named parameters by `point_cloud_intersection()`.
template <class Kernel>
struct Intersection_settings
{
  std::size_t samples = 200;
  double probability = 0.97;
  double precision = 0;
  Intersection_refinement refinement = Intersection_refinement::sphere_sampling;
  bool virtual_edges = true;
  Intersection_paths paths = Intersection_paths::on_the_fly;
  const Path_table_storage* tables = nullptr;
  bool all_brackets = false;
  bool symmetric = false;
  bool weighted = false;
  std::uint64_t seed = 0;
  std::size_t max_evaluations = 100000;
  std::size_t max_points = 100000;
  CGAL::Aff_transformation_3<Kernel> transformation{CGAL::IDENTITY};
  bool exhaustive = false; // every graph edge in the box instead of the samples
  bool first_only = false; // stop at the first confirmed bracket
};

// What a query found: the points in the order written, the confirmed brackets, the points chained
// into polylines, the outcome and the statistics.
template <class Kernel>
struct Intersection_result
{
  std::vector<Intersection_point<Kernel>> points;
  std::vector<Intersection_bracket> brackets;
  std::vector<std::vector<typename Kernel::Point_3>> polylines;
  Point_cloud_intersection_status status = Point_cloud_intersection_status::none_found;
  Intersection_statistics statistics;
};

// Checks that `t` is a rigid motion: an orthogonal linear part (within a relative 1e-9) of
// determinant +1, and a finite translation.
template <class Kernel>
void check_rigid(const CGAL::Aff_transformation_3<Kernel>& t)
{
  double m[3][3];
  for(int i = 0; i < 3; ++i) {
    for(int j = 0; j < 3; ++j) m[i][j] = CGAL::to_double(t.m(i, j));
    if(!std::isfinite(CGAL::to_double(t.m(i, 3)))) throw Invalid_input("the transformation is not finite");
  }
  const double hw = CGAL::to_double(t.hm(3, 3));
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j) {
      if(!std::isfinite(m[i][j])) throw Invalid_input("the transformation is not finite");
      double dot = 0;
      for(int k = 0; k < 3; ++k) dot += m[k][i] * m[k][j];
      if(!(std::abs(dot - (i == j ? 1.0 : 0.0)) <= 1e-9))
        throw Invalid_input("the transformation is not rigid (its linear part is not a rotation)");
    }
  const double det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  if(!(det > 0) || !(hw != 0)) throw Invalid_input("the transformation is not rigid (it is a reflection)");
}

// One direction of the query (manual, section "Intersection of Two Clouds"): samples of cloud S
// bracketed against the surface O. `to_other` maps S's frame to O's, `from_other` back, `to_output`
// maps S's frame to the frame of the output (the first cloud's).
template <class Kernel, class ConcurrencyTag>
class Intersection_pass
{
public:
  typedef Point_set_surface_3<Kernel> Surface;
  typedef typename Kernel::Point_3 Point_3;
  typedef typename Kernel::Vector_3 Vector_3;
  typedef CGAL::Aff_transformation_3<Kernel> Transformation;

  Intersection_pass(const Surface& s, const Surface& o, const Transformation& to_other, const Transformation& from_other,
                    const Transformation& to_output, int cloud, const Intersection_settings<Kernel>& settings)
    : s_(s), o_(o), to_other_(to_other), from_other_(from_other), to_output_(to_output), cloud_(cloud), settings_(settings),
      c_(coverage_constant(settings.probability))
  {}

  // Runs the pass, appending to `result`; returns false if the widened boxes do not meet.
  bool run(Intersection_result<Kernel>& result)
  {
    Intersection_statistics& st = result.statistics;
    if(!common_box()) return false;
    collect_pieces();
    st.points_in_box += sites_;
    st.surfel_radius = s_.surface().surfel_radius();
    if(sites_ == 0) return true;
    if(settings_.exhaustive) {
      const std::vector<std::size_t> sites = box_sites();
      surfels_ = double(sites.size());
      set_sampling_radius(sites.front());
      st.samples += sites.size();
      st.surfels = surfels_;
      st.sampling_radius = s_.outer(sampling_radius_);
      std::vector<Sample_result> slots(sites.size());
      exhaustive(sites, slots);
      merge(slots, result);
      return true;
    }
    std::vector<std::size_t> samples = draw_samples();
    st.samples += samples.size();
    st.surfels = surfels_;
    st.sampling_radius = s_.outer(sampling_radius_);
    // every sample into its own slot: the result does not depend on the threads
    std::vector<Sample_result> slots(samples.size());
    std::atomic<bool> stop{false};
    const auto work = [&](std::size_t begin, std::size_t end) {
      for(std::size_t k = begin; k < end && !stop.load(std::memory_order_relaxed); ++k) {
        if(samples[k] == none) continue; // drawn before
        process(k, samples[k], slots[k]);
        if(settings_.first_only && !slots[k].found.empty()) stop = true;
      }
    };
    if(settings_.first_only)
      work(0, samples.size()); // in sample order, to stop at the first
    else
      for_each_chunk<ConcurrencyTag>(samples.size(), work, 1);
    merge(slots, result);
    return true;
  }

  // The link length of the polylines: one and a half times the spacing of the brackets, 2 r(S').
  double link_length() const { return s_.outer(3 * sampling_radius_); }

private:
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  // how much longer than the bracket radius a path found on the fly may be
  static constexpr double path_stretch = 2;

  struct Found
  {
    std::size_t low, high;        // the straddling pair (graph vertices of S)
    double value_low, value_high; // f_O there
    std::size_t sample, partner;
    double value_sample, value_partner;
    std::size_t aip = 0;          // the approximate point: the end with the smaller |f_O|
    double value_o = 0;           // f_O there
    double value_s = 0;           // f_S there
  };

  struct Sample_result
  {
    std::vector<Found> found;
    bool processed = false, skipped = false, overlapping = false;
    std::size_t evaluations_s = 0, evaluations_o = 0, brackets = 0, rejected = 0, away = 0, settled = 0;
    std::size_t table_hits = 0, table_misses = 0, unreachable = 0;
  };

  // f_O at x of S's frame (see signed_value())
  double other_value(const Point_3& x) const { return signed_value(o_.evaluate(to_other_.transform(x))); }

  // Box(S, O) in S's frame: the two boxes (O's mapped into S's frame), each widened by both supports.
  bool common_box()
  {
    const double widen = s_.margin() + Surface_intersection_access<Kernel>(o_).margin();
    const std::array<double, 6>& sb = s_.box();
    const std::array<double, 6>& ob = Surface_intersection_access<Kernel>(o_).box();
    double olo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity()};
    double ohi[3] = {-olo[0], -olo[1], -olo[2]};
    for(int corner = 0; corner < 8; ++corner) {
      const Point_3 p = from_other_.transform(
        Point_3(ob[(corner & 1) ? 3 : 0], ob[(corner & 2) ? 4 : 1], ob[(corner & 4) ? 5 : 2]));
      for(int k = 0; k < 3; ++k) {
        olo[k] = (std::min)(olo[k], CGAL::to_double(p[k]));
        ohi[k] = (std::max)(ohi[k], CGAL::to_double(p[k]));
      }
    }
    for(int k = 0; k < 3; ++k) {
      lo_[k] = (std::max)(sb[std::size_t(k)], olo[k]) - widen;
      hi_[k] = (std::min)(sb[std::size_t(k) + 3], ohi[k]) + widen;
      if(!(lo_[k] <= hi_[k])) return false;
    }
    return true;
  }

  // the pieces of the kd-tree in the box, with the weights of their sites
  void collect_pieces()
  {
    const std::vector<std::uint32_t>& sites = s_.site_prefix();
    const std::vector<double>& areas = s_.area_prefix();
    s_.for_each_piece_in_box(lo_, hi_, [&](std::size_t begin, std::size_t end) {
      const double weight = settings_.weighted ? areas[end] - areas[begin] : double(sites[end] - sites[begin]);
      if(!(weight > 0)) return;
      pieces_.push_back(Piece{begin, end, total_});
      total_ += weight;
      sites_ += sites[end] - sites[begin];
      area_ += areas[end] - areas[begin];
    });
  }

  // Lemma 5: the samples, each a graph vertex of S or `none` where drawn before; sets the sampling
  // radius r(S') and the number of surfels.
  std::vector<std::size_t> draw_samples()
  {
    std::vector<std::size_t> samples;
    if(sites_ <= settings_.samples) { // every site of the box is a sample
      samples = box_sites();
      surfels_ = double(sites_);
    } else {
      surfels_ = surfels_for_draws(double(settings_.samples), c_);
      CGAL::Random random(stream_seed(settings_.seed, std::uint64_t(cloud_)));
      std::unordered_set<std::size_t> drawn;
      for(std::size_t i = 0; i < settings_.samples; ++i) {
        const std::size_t v = draw(random);
        samples.push_back(drawn.insert(v).second ? v : none);
      }
    }
    set_sampling_radius(samples.front());
    return samples;
  }

  // r(S')^2 = F / (pi a), F = the sum of pi rho^2 / r over the box: the surfel radius measured in the
  // box. Without radii (a graph given without them) the mean edge length at a site of the box,
  // `site`, stands for the surfel radius.
  void set_sampling_radius(std::size_t site)
  {
    const double r = double(s_.surface().options().r);
    sampling_radius_ = std::sqrt(area_ / r / surfels_);
    if(!(sampling_radius_ > 0)) sampling_radius_ = s_.graph().mean_edge(site) * std::sqrt(double(sites_) / surfels_);
  }

  // every site of the box, in the kd-tree's order
  std::vector<std::size_t> box_sites() const
  {
    std::vector<std::size_t> out;
    const std::vector<std::uint32_t>& sites = s_.site_prefix();
    for(const Piece& piece : pieces_)
      for(std::size_t position = piece.begin; position < piece.end; ++position)
        if(sites[position + 1] > sites[position]) out.push_back(s_.vertex_at(position));
    return out;
  }

  // one site of the box at random, uniformly or by area, without enumerating the box
  std::size_t draw(CGAL::Random& random) const
  {
    const double u = random.get_double(0, total_);
    auto piece = std::upper_bound(pieces_.begin(), pieces_.end(), u, [](double x, const Piece& p) { return x < p.before; });
    if(piece != pieces_.begin()) --piece;
    const std::size_t begin = piece->begin, end = piece->end;
    const auto weight = [&](std::size_t position) {
      return settings_.weighted ? s_.area_prefix()[position] : double(s_.site_prefix()[position]);
    };
    const double target = weight(begin) + (u - piece->before);
    // the last position whose prefix is at most the target; a zero-weight one is never found
    std::size_t l = begin, h = end; // weight(l) <= target, the answer in [l, h)
    while(h - l > 1) {
      const std::size_t m = l + (h - l) / 2;
      (weight(m) <= target ? l : h) = m;
    }
    // (u rounded up to the piece's total can land on a last position of no weight: step back)
    while(l > begin && !(weight(l + 1) > weight(l))) --l;
    return s_.vertex_at(l);
  }

  // The brackets of sample k (vertex v) and their approximate points.
  void process(std::size_t k, std::size_t v, Sample_result& out) const
  {
    out.processed = true;
    const Cloud_graph& g = s_.graph();
    const double dv = other_value(s_.point(v));
    ++out.evaluations_o;
    const double bracket_radius = 2 * sampling_radius_;
    if(std::isnan(dv) || std::abs(dv) > s_.outer(bracket_radius)) {
      out.skipped = true;
      return;
    }
    out.overlapping = std::abs(dv) < s_.outer(g.mean_edge(v));
    // The partners: the points of the annulus of radii [R - delta, R] about v, R = 2 r(S') the
    // bracket radius, delta the longest edge at v, so that every path leaving the ball has a point
    // in it; where the cloud ends sooner, the rim of what there is. With a path table the radii are
    // path lengths along the graph and the paths come with the list; on the fly they are straight
    // distances (a kd-tree query, which costs a scan of the ball instead of a search of the graph)
    // and the path to a partner is found by a directed search, at most path_stretch times R long.
    const double delta = g.longest_edge(v);
    const Path_table_storage* tables = settings_.paths == Intersection_paths::precomputed ? settings_.tables : nullptr;
    static thread_local std::vector<std::pair<double, std::size_t>> candidates; // (radius, entry or point)
    candidates.clear();
    const Path_entry* entries = nullptr;
    if(tables != nullptr && tables->covered[v] >= bracket_radius) {
      entries = tables->entries.data() + tables->start[v];
      const std::size_t m = tables->start[v + 1] - tables->start[v];
      const auto length = [&](std::size_t i) { return entries[i].length; };
      const std::size_t count =
        interpolation_lower_bound(m, length, std::nextafter(bracket_radius, std::numeric_limits<double>::infinity()));
      if(count <= 1) return; // v has no neighbour
      std::size_t first = interpolation_lower_bound(count, length, bracket_radius - delta);
      if(first >= count) first = interpolation_lower_bound(count, length, entries[count - 1].length - delta);
      for(std::size_t i = (std::max)(first, std::size_t(1)); i < count; ++i) candidates.emplace_back(entries[i].length, i);
      ++out.table_hits;
    } else {
      if(tables != nullptr) ++out.table_misses;
      const auto collect = [&](double inner) {
        s_.for_each_in_shell(v, inner, bracket_radius, [&](std::size_t w, double d) {
          if(w != v && g.representative(w) == w && !g.isolated(w)) candidates.emplace_back(d, w);
        });
      };
      collect(bracket_radius - delta);
      if(candidates.empty()) { // the cloud ends sooner: its rim within the ball
        collect(0);
        double farthest = 0;
        for(const auto& c : candidates) farthest = (std::max)(farthest, c.first);
        candidates.erase(std::remove_if(candidates.begin(), candidates.end(),
                                        [&](const std::pair<double, std::size_t>& c) { return c.first < farthest - delta; }),
                         candidates.end());
      }
      // the kd-tree's order of visit is its own: sort, so that the draws below do not depend on it
      std::sort(candidates.begin(), candidates.end());
    }
    // Lemma 5 again, over the arcs of the annulus one surfel diameter 2 r(S') long (2 pi of them on
    // a circle of radius 2 r(S')), so that each arc holds a partner with the coverage probability
    // and a curve through the ball has one on its far side.
    const double arcs = 2 * 3.141592653589793;
    const std::size_t tries = (std::min)(candidates.size(), std::size_t(std::ceil(draws_for_surfels(arcs, c_))));
    CGAL::Random random(stream_seed(settings_.seed, (std::uint64_t(cloud_) << 40) + std::uint64_t(k) + 1));
    std::vector<std::size_t> path;
    for(std::size_t t = 0; t < tries; ++t) {
      std::swap(candidates[t], candidates[t + std::size_t(random.get_int(0, int(candidates.size() - t)))]);
      const std::size_t w = entries != nullptr ? entries[candidates[t].second].vertex : candidates[t].second;
      const double dw = other_value(s_.point(w));
      ++out.evaluations_o;
      if(std::isnan(dw) || ((dw < 0) == (dv < 0) && dw != 0 && dv != 0)) continue;
      if(entries != nullptr) {
        rebuild_path(entries, candidates[t].second, path);
      } else if(Path_search::of_this_thread().directed_path(g, v, w, path_stretch * bracket_radius, settings_.virtual_edges,
                                                              path, out.settled) < 0) {
        ++out.unreachable;
        continue;
      }
      const Straddle straddle = interpolation_search(path.size(), dv, dw, [&](std::size_t i) {
        return other_value(s_.point(path[i]));
      });
      out.evaluations_o += straddle.evaluations;
      if(!straddle.defined) continue;
      if(!confirm(path[straddle.low], path[straddle.high], straddle.value_low, straddle.value_high, v, w, dv, dw, out))
        continue;
      if(!settings_.all_brackets) break;
    }
  }

  // Confirms the straddling edge (low, high) of cloud S, f_O = dl, dh at its ends, of a bracket of
  // `sample` and `partner`: its approximate point is recorded in `out` unless the sign change is a
  // jump of f or the point is too far from the other cloud for f to be trusted.
  bool confirm(std::size_t low, std::size_t high, double dl, double dh, std::size_t sample, std::size_t partner,
               double d_sample, double d_partner, Sample_result& out) const
  {
    const Point_3 pl = s_.point(low), ph = s_.point(high);
    const double edge = std::sqrt(CGAL::to_double(CGAL::squared_distance(pl, ph)));
    // a sign change over an edge shorter than both values is a jump of f, not a crossing
    if(!((std::min)(std::abs(dl), std::abs(dh)) <= edge)) {
      ++out.rejected;
      return false;
    }
    const std::size_t aip = std::abs(dl) <= std::abs(dh) ? low : high;
    // Far from the other cloud f is the distance to a plane fitted some spacings away and its
    // sign can turn beside that cloud: the point must be within |f| and two spacings (4 r(x),
    // r(x) about half a spacing with r = 3) of the other cloud's nearest point.
    const typename Surface::Evaluation there = o_.evaluate(to_other_.transform(s_.point(aip)));
    ++out.evaluations_o;
    if(!(there.nearest_distance <= std::abs(there.raw_value) + 4 * there.sampling_radius)) {
      ++out.away;
      return false;
    }
    ++out.brackets;
    Found f{low, high, dl, dh, sample, partner, d_sample, d_partner};
    f.aip = aip;
    f.value_o = aip == low ? dl : dh;
    f.value_s = s_.surface().evaluate(s_.point(aip)).raw_value;
    ++out.evaluations_s;
    out.found.push_back(f);
    return true;
  }

  // The exhaustive reference: f_O at every site of the box, every graph edge between two of them
  // along which its sign changes, each confirmed as a bracket of its own (one slot per site, the
  // edges to later sites).
  void exhaustive(const std::vector<std::size_t>& sites, std::vector<Sample_result>& slots) const
  {
    const Cloud_graph& g = s_.graph();
    std::vector<double> value(g.size(), std::numeric_limits<double>::quiet_NaN());
    std::vector<char> in_box(g.size(), 0);
    for(std::size_t v : sites) in_box[v] = 1;
    for_each_chunk<ConcurrencyTag>(sites.size(), [&](std::size_t begin, std::size_t end) {
      for(std::size_t k = begin; k < end; ++k) {
        value[sites[k]] = other_value(s_.point(sites[k]));
        ++slots[k].evaluations_o;
        slots[k].processed = true;
        slots[k].overlapping = std::abs(value[sites[k]]) < s_.outer(g.mean_edge(sites[k]));
      }
    }, 64);
    for_each_chunk<ConcurrencyTag>(sites.size(), [&](std::size_t begin, std::size_t end) {
      for(std::size_t k = begin; k < end; ++k) {
        const std::size_t v = sites[k];
        const double dv = value[v];
        if(std::isnan(dv)) continue;
        const auto edge = [&](std::size_t w) {
          if(w <= v || !in_box[w] || std::isnan(value[w])) return;
          const double dw = value[w];
          if((dw < 0) == (dv < 0) && dw != 0 && dv != 0) return;
          const bool v_low = dv < 0 || (dv == 0 && !(dw < 0));
          confirm(v_low ? v : w, v_low ? w : v, v_low ? dv : dw, v_low ? dw : dv, v, w, dv, dw, slots[k]);
        };
        for(std::size_t e = g.edges_begin(v); e < g.edges_end(v); ++e) edge(g.neighbor(e));
        if(settings_.virtual_edges)
          for(std::size_t e = g.virtual_begin(v); e < g.virtual_end(v); ++e) edge(g.virtual_neighbor(e));
      }
    }, 64);
  }

  // The slots in sample order into the result: repeated approximate points once, then refined.
  void merge(const std::vector<Sample_result>& slots, Intersection_result<Kernel>& result) const
  {
    Intersection_statistics& st = result.statistics;
    std::size_t processed = 0, overlapping = 0;
    std::unordered_set<std::size_t> seen;
    std::vector<Found> unique;
    for(const Sample_result& s : slots) {
      processed += s.processed;
      st.samples_skipped += s.skipped;
      overlapping += s.overlapping;
      (cloud_ == 0 ? st.evaluations_a : st.evaluations_b) += s.evaluations_s;
      (cloud_ == 0 ? st.evaluations_b : st.evaluations_a) += s.evaluations_o;
      st.brackets += s.brackets;
      st.rejected_jumps += s.rejected;
      st.rejected_away += s.away;
      st.settled_vertices += s.settled;
      st.table_hits += s.table_hits;
      st.table_misses += s.table_misses;
      st.unreachable_partners += s.unreachable;
      for(const Found& f : s.found) {
        result.brackets.push_back(Intersection_bracket{cloud_, s_.input_index(f.sample), s_.input_index(f.partner),
                                                       f.value_sample, f.value_partner});
        if(seen.insert(f.aip).second) unique.push_back(f);
      }
    }
    overlapping_ = overlapping_ || 2 * overlapping > processed;
    std::vector<std::optional<Refined_point<Kernel>>> refined(unique.size());
    if(settings_.precision > 0) {
      Intersection_refiner<Kernel> refiner(s_.surface(), o_, to_other_, from_other_, settings_.refinement,
                                           settings_.precision, c_, settings_.max_evaluations);
      // the cost of every refinement is checked before any is made
      for(const Found& f : unique) refiner.check_cost(s_.point(f.low), f.value_low, s_.point(f.high), f.value_high);
      std::vector<std::size_t> evaluations(unique.size(), 0);
      for_each_chunk<ConcurrencyTag>(unique.size(), [&](std::size_t begin, std::size_t end) {
        for(std::size_t i = begin; i < end; ++i) {
          const Found& f = unique[i];
          CGAL::Random random(stream_seed(settings_.seed, (std::uint64_t(cloud_ + 2) << 40) + std::uint64_t(i)));
          refined[i] = refiner.refine(s_.point(f.low), f.value_low, s_.point(f.high), f.value_high, random, evaluations[i]);
        }
      }, 1);
      for(std::size_t e : evaluations) {
        st.evaluations_a += e;
        st.evaluations_b += e;
        st.refinement_evaluations += e;
      }
    }
    for(std::size_t i = 0; i < unique.size(); ++i) {
      const Found& f = unique[i];
      Intersection_point<Kernel> p;
      p.point = to_output_.transform(s_.point(f.aip));
      p.kind = Intersection_point_kind::approximate;
      p.cloud = cloud_;
      p.index = s_.input_index(f.aip);
      p.value_a = cloud_ == 0 ? f.value_s : f.value_o;
      p.value_b = cloud_ == 0 ? f.value_o : f.value_s;
      p.radius = std::sqrt(CGAL::to_double(CGAL::squared_distance(s_.point(f.low), s_.point(f.high))));
      ++st.approximate_points;
      result.points.push_back(p);
      if(settings_.precision > 0) {
        if(!refined[i]) {
          ++st.refinement_failures;
          continue;
        }
        Intersection_point<Kernel> q = p;
        q.kind = Intersection_point_kind::precise;
        q.point = to_output_.transform(refined[i]->point);
        q.value_a = cloud_ == 0 ? refined[i]->value_s : refined[i]->value_o;
        q.value_b = cloud_ == 0 ? refined[i]->value_o : refined[i]->value_s;
        q.radius = refined[i]->radius;
        ++st.precise_points;
        result.points.push_back(q);
      }
    }
  }

public:
  // whether more than half of the samples lay on the other surface
  bool overlapping() const { return overlapping_; }

private:
  struct Piece
  {
    std::size_t begin, end; // kd-tree positions
    double before;          // the weight of the pieces before it
  };

  Surface_intersection_access<Kernel> s_;
  const Surface& o_;
  Transformation to_other_, from_other_, to_output_;
  int cloud_;
  const Intersection_settings<Kernel>& settings_;
  double c_;
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};
  std::vector<Piece> pieces_;
  double total_ = 0;       // the weight of all pieces
  std::size_t sites_ = 0;  // |S-bar|
  double area_ = 0;        // the sum of rho^2 over S-bar (S's scaled units)
  double surfels_ = 1;     // a
  double sampling_radius_ = 0; // r(S'), in S's scaled units
  mutable bool overlapping_ = false;
};

// Chains points into polylines: from each point not yet used, both ways to the nearest unused point
// within `link`.
template <class Point_3>
std::vector<std::vector<Point_3>> chain_polylines(const std::vector<Point_3>& points, double link)
{
  std::vector<std::vector<Point_3>> lines;
  std::vector<char> used(points.size(), 0);
  const double link2 = link * link;
  const auto nearest_unused = [&](const Point_3& p) {
    std::size_t best = points.size();
    double d2 = link2;
    for(std::size_t j = 0; j < points.size(); ++j) {
      if(used[j]) continue;
      const double e = CGAL::to_double(CGAL::squared_distance(p, points[j]));
      if(e <= d2) {
        d2 = e;
        best = j;
      }
    }
    return best;
  };
  for(std::size_t i = 0; i < points.size(); ++i) {
    if(used[i]) continue;
    used[i] = 1;
    std::vector<Point_3> forward{points[i]}, backward;
    for(std::size_t j; (j = nearest_unused(forward.back())) != points.size();) {
      used[j] = 1;
      forward.push_back(points[j]);
    }
    for(std::size_t j; (j = nearest_unused(backward.empty() ? points[i] : backward.back())) != points.size();) {
      used[j] = 1;
      backward.push_back(points[j]);
    }
    std::vector<Point_3> line(backward.rbegin(), backward.rend());
    line.insert(line.end(), forward.begin(), forward.end());
    lines.push_back(std::move(line));
  }
  return lines;
}

// The whole query (manual, section "Intersection of Two Clouds").
template <class ConcurrencyTag, class Kernel>
Intersection_result<Kernel> intersect_point_clouds(const Point_set_surface_3<Kernel>& a, const Point_set_surface_3<Kernel>& b,
                                                   const Intersection_settings<Kernel>& settings)
{
  typedef CGAL::Aff_transformation_3<Kernel> Transformation;
  typedef typename Kernel::Point_3 Point_3;
  const auto started = std::chrono::steady_clock::now();
  if(!a.has_oriented_normals() || !b.has_oriented_normals())
    throw Invalid_input("both surfaces need oriented normals (orient_normals, or a normal map): the signs of f bracket "
                        "the intersections");
  if(settings.samples == 0) throw Invalid_input("the number of samples must be at least 1");
  if(!(settings.probability > 0 && settings.probability < 1))
    throw Invalid_input("the coverage probability must lie strictly between 0 and 1");
  if(!(settings.precision >= 0) || !std::isfinite(settings.precision))
    throw Invalid_input("the precision must be a finite number >= 0");
  if(settings.max_evaluations == 0) throw Invalid_input("the number of evaluations per point must be at least 1");
  check_rigid(settings.transformation);
  if(settings.tables != nullptr && settings.tables->virtual_edges != settings.virtual_edges)
    throw Invalid_input(std::string("the path tables were built ") + (settings.tables->virtual_edges ? "with" : "without") +
                        " virtual edges, the query asks " + (settings.virtual_edges ? "for them" : "for none"));
  if(settings.weighted && (!std::isfinite(a.surfel_radius()) || (settings.symmetric && !std::isfinite(b.surfel_radius()))))
    throw Invalid_input("weighted sampling needs the radii of influence of the graph, which the surface's graph lacks");
  if(settings.tables != nullptr && settings.tables->start.size() != a.size() + 1)
    throw Invalid_input("the path tables were built for another surface");
  Intersection_result<Kernel> result;
  result.statistics.seed = settings.seed;
  const Transformation identity(CGAL::IDENTITY);
  const Transformation to_b = settings.transformation.inverse();
  Intersection_pass<Kernel, ConcurrencyTag> forward(a, b, to_b, settings.transformation, identity, 0, settings);
  bool met = forward.run(result);
  double link = forward.link_length();
  bool overlapping = forward.overlapping();
  if(met && settings.symmetric && !(settings.first_only && !result.points.empty())) {
    Intersection_pass<Kernel, ConcurrencyTag> backward(b, a, settings.transformation, to_b, settings.transformation, 1,
                                                       settings);
    backward.run(result);
    link = (std::max)(link, backward.link_length());
    overlapping = overlapping || backward.overlapping();
  }
  if(!met)
    result.status = Point_cloud_intersection_status::disjoint_boxes;
  else if(overlapping)
    result.status = Point_cloud_intersection_status::overlapping_surfaces;
  else if(!result.points.empty())
    result.status = Point_cloud_intersection_status::intersecting;
  if(result.points.size() > settings.max_points) result.points.resize(settings.max_points);
  // the polylines through the precise points where there are any, else through the approximate ones
  const bool precise = std::any_of(result.points.begin(), result.points.end(), [](const Intersection_point<Kernel>& p) {
    return p.kind == Intersection_point_kind::precise;
  });
  std::vector<Point_3> chained;
  for(const Intersection_point<Kernel>& p : result.points)
    if((p.kind == Intersection_point_kind::precise) == precise) chained.push_back(p.point);
  result.polylines = chain_polylines(chained, link);
  result.statistics.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_INTERSECTION_CLOUD_INTERSECTOR_H
