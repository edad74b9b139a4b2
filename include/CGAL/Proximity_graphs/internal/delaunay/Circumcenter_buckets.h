// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_CIRCUMCENTER_BUCKETS_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_CIRCUMCENTER_BUCKETS_H

#include <CGAL/Proximity_graphs/internal/platform/Memory_hints.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// A circumcentre of a triangle (D = 2) or tetrahedron (D = 3) of double coordinates, computed in
// double, with a bound on its error. Relative to the first vertex, the centre is N / (2 det) with
// N and det polynomials in the coordinate differences d (rounded, relative error 2^-53 each). A
// polynomial of degree g evaluated in k dependent operations errs by at most gamma_(g+k) times the
// same expression on absolute values, gamma_j = j 2^-53 / (1 - j 2^-53), here g + k <= 10 for N
// and <= 8 for det (3D; less in 2D), so 3e-15 is a safe factor. With m = max |d_i|, the absolute
// expressions are at most 18 m^4 and 6 m^3 (3D) or 4 m^3 and 2 m^2 (2D). m is kept within
// [1e-60, 1e60] so that nothing overflows, and an absolute 1e-200 covers what underflow in a
// partial product can lose.
template <int D>
struct Approximate_circumcenter
{
  typedef std::array<double, D> Coords;

  // False when no useful bound exists (a flat or tiny cell, coordinates out of range).
  static bool compute(const Coords (&p)[D + 1], Coords& center, double& error)
  {
    Coords d[D];
    double m = 0;
    for(int k = 0; k < D; ++k)
      for(int i = 0; i < D; ++i) {
        d[k][i] = p[k + 1][i] - p[0][i];
        m = (std::max)(m, std::fabs(d[k][i]));
      }
    if(!(m > 1e-60 && m < 1e60)) return false;
    Coords n;
    double det, error_n, error_det;
    const double m2 = m * m;
    if constexpr(D == 2) {
      const Coords& u = d[0];
      const Coords& v = d[1];
      const double uu = u[0] * u[0] + u[1] * u[1], vv = v[0] * v[0] + v[1] * v[1];
      det = u[0] * v[1] - u[1] * v[0];
      n = {uu * v[1] - vv * u[1], vv * u[0] - uu * v[0]};
      error_n = 3e-15 * 4 * m2 * m + 1e-200;
      error_det = 3e-15 * 2 * m2 + 1e-200;
    } else {
      const Coords& u = d[0];
      const Coords& v = d[1];
      const Coords& w = d[2];
      const Coords vw = cross(v, w), wu = cross(w, u), uv = cross(u, v);
      const double uu = dot(u, u), vv = dot(v, v), ww = dot(w, w);
      det = dot(u, vw);
      for(int i = 0; i < 3; ++i) n[i] = uu * vw[i] + vv * wu[i] + ww * uv[i];
      error_n = 3e-15 * 18 * m2 * m2 + 1e-200;
      error_det = 3e-15 * 6 * m2 * m + 1e-200;
    }
    const double abs_det = std::fabs(det);
    if(!(abs_det > 2 * error_det)) return false;
    const double inverse = 1 / (2 * det);
    double o_max = 0, p_max = 0;
    for(int i = 0; i < D; ++i) {
      const double o = n[i] * inverse;
      o_max = (std::max)(o_max, std::fabs(o));
      p_max = (std::max)(p_max, std::fabs(p[0][i]));
      center[i] = p[0][i] + o;
    }
    // |N'/det' - N/det| <= (|N'| e_det + e_N |det'|) / (|det'| (|det'| - e_det)), halved, is
    // (o e_det + e_N / 2) / (|det'| - e_det); plus the roundings of the reciprocal, the product and
    // the addition, and 1.01 for the rounding of the bound itself.
    error = 1.01 * (o_max * error_det + error_n / 2) / (abs_det - error_det) + 6e-16 * (o_max + p_max);
    return std::isfinite(error);
  }

private:
  static double dot(const Coords& a, const Coords& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static Coords cross(const Coords& a, const Coords& b)
  {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  }
};

// Buckets of Delaunay cells by circumcentre, to find the cells that share their circumsphere
// without walking the triangulation: two such cells have the same circumcentre (and conversely
// two cells of a Delaunay triangulation with the same circumcentre have the same sphere, since a
// smaller concentric sphere would leave vertices inside the larger one).
//
// Space is cut into cubes of side h = 2^-24 of the points' extent. A cell goes into every cube
// that its centre's error box meets, so two cells with the same exact centre always share the cube
// of that centre: the quantisation floor((x - lo) / h), evaluated in floating point, is monotone
// in x, hence the cube of any point of a box lies between the cubes of the box's corners. Cells
// whose box spans more than two cubes per axis, or whose centre is far outside the points' box,
// are refused; the caller tests those against their neighbours exactly. Buckets are 32-bit hashes
// of the cube: a collision only adds a candidate pair, which the caller's exact test rejects.
template <int D>
class Circumcenter_buckets
{
public:
  typedef std::array<double, D> Coords;

  // `lo`: the lower corner of the points' bounding box; `extent`: its largest side (> 0).
  Circumcenter_buckets(const Coords& lo, double extent, std::size_t expected_cells)
    : lo_(lo), extent_(extent), inverse_side_(std::ldexp(1.0, 24) / extent)
  {
    reserve_on_huge_pages(records_, expected_cells + expected_cells / 16);
  }

  // Registers cell `k` with vertices `p`; false when the cell is refused (see above).
  bool add(std::uint32_t k, const Coords (&p)[D + 1])
  {
    Coords center;
    double error;
    if(!Approximate_circumcenter<D>::compute(p, center, error)) return false;
    // Twice the bound also covers the rounding of center -/+ bound: that rounding is half an
    // ulp, and the bound is at least 2.7 ulp of every centre coordinate.
    error *= 2;
    std::int64_t first[D], count[D];
    bool single = true;
    for(int i = 0; i < D; ++i) {
      if(!(std::fabs(center[i] - lo_[i]) < 2 * extent_) || error > extent_) return false;
      first[i] = cube(center[i] - error, i);
      count[i] = cube(center[i] + error, i) - first[i] + 1;
      if(count[i] > 2) return false;
      single = single && count[i] == 1;
    }
    if(single) { // nearly always: the bound is far smaller than a cube
      records_.push_back((std::uint64_t(hash(first)) << 32) | k);
      return true;
    }
    // every cube of the box: the cartesian product of one or two cubes per axis
    const int corners = 1 << D;
    for(int c = 0; c < corners; ++c) {
      std::int64_t q[D];
      bool inside = true;
      for(int i = 0; i < D; ++i) {
        const int step = (c >> i) & 1;
        inside = inside && step < count[i];
        q[i] = first[i] + step;
      }
      if(inside) records_.push_back((std::uint64_t(hash(q)) << 32) | k);
    }
    return true;
  }

  // Calls `f(cells, size)` for each bucket holding at least two cells (cell indices, ascending,
  // distinct).
  template <class F>
  void for_each_shared_bucket(const F& f)
  {
    sort_by_key();
    std::vector<std::uint32_t> cells;
    for(std::size_t a = 0; a < records_.size();) {
      std::size_t b = a + 1;
      while(b < records_.size() && (records_[b] >> 32) == (records_[a] >> 32)) ++b;
      if(b - a >= 2) {
        cells.clear();
        for(std::size_t k = a; k < b; ++k) cells.push_back(std::uint32_t(records_[k]));
        std::sort(cells.begin(), cells.end()); // a cell in several cubes may meet itself
        cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
        if(cells.size() >= 2) f(cells.data(), cells.size());
      }
      a = b;
    }
  }

private:
  // floor((x - lo) / h), monotone in x; |x - lo| < 2 extent keeps it within 2^26
  std::int64_t cube(double x, int i) const
  {
    const double t = (x - lo_[i]) * inverse_side_;
    const std::int64_t q = std::int64_t(t); // rounds towards zero
    return q - std::int64_t(t < double(q));
  }

  static std::uint32_t hash(const std::int64_t (&q)[D])
  {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for(int i = 0; i < D; ++i) {
      h ^= std::uint64_t(q[i]) + 0x632BE59BD9B4E019ull + (h << 6) + (h >> 2);
      h *= 0xC2B2AE3D27D4EB4Full;
    }
    return std::uint32_t(h >> 32);
  }

  // LSD radix sort on the key (the upper 32 bits), one byte per pass.
  void sort_by_key()
  {
    std::vector<std::uint64_t> buffer;
    reserve_on_huge_pages(buffer, records_.size());
    buffer.resize(records_.size());
    for(int shift = 32; shift < 64; shift += 8) {
      std::size_t count[257] = {0};
      for(std::uint64_t r : records_) ++count[((r >> shift) & 255) + 1];
      for(int b = 0; b < 256; ++b) count[b + 1] += count[b];
      for(std::uint64_t r : records_) buffer[count[(r >> shift) & 255]++] = r;
      records_.swap(buffer);
    }
  }

  Coords lo_;
  double extent_, inverse_side_;
  std::vector<std::uint64_t> records_; // hash << 32 | cell
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_DELAUNAY_CIRCUMCENTER_BUCKETS_H
