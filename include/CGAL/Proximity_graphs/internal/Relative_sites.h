// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_RELATIVE_SITES_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_RELATIVE_SITES_H

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>
#include <vector>

// On x86 with GCC or Clang, the float filter's inner loop has an AVX2 version chosen at run time.
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__)) && !defined(CGAL_PROXIMITY_GRAPHS_X86_DISPATCH)
#define CGAL_PROXIMITY_GRAPHS_X86_DISPATCH 1
#include <immintrin.h>
#endif

namespace CGAL {
namespace Proximity_graphs {
namespace internal {

// Error factors of the diametral-ball filter of Relative_sites, fixed by the dimension and the
// coordinate error of the mapped points (Lune_graphs_d sets them; the derivation is at
// Relative_sites::ball_sign()).
struct Ball_filter_factors
{
  double coordinate = 0;     // c = 2e + u, e the coordinate error, u = 2^-53 (times 1.01)
  double absolute = 0;       // 2 d c^2 and underflow
  double relative = 0;       // 2 (d + 2) u
  double float_relative = 0; // (d + 4) 2^-24: the float dot product
  double float_absolute = 0; // conversions and products that underflow in float
};

// Sites seen from one site p, relative to it: w = (mapped site) - (mapped p), with |w|^2 (summed
// as the approximate squared distances are, so that the frame's distance bounds apply to it), |w|
// and the L1 norm of w, on which the error bound of the filter depends.
//
// The question asked of such a set is whether a site v lies inside the ball of diameter pr:
// (v - p).(v - r) = a.a - a.b < 0 with a = v - p, b = r - p. Answering it for one r against many
// v is the inner loop of the triangulation-free Gabriel graph, so the vectors are also kept in
// float, by blocks of `lanes` sites stored coordinate by coordinate: one r is tested against a
// block with `lanes` independent multiply-adds per coordinate, which the compiler turns into SIMD
// instructions. Only where that float evaluation cannot decide, the double one (and then the
// caller's exact predicate) is asked.
class Relative_sites
{
public:
  typedef std::uint32_t Id;
  static constexpr std::size_t lanes = 8;

  void reset(int dimension, const Ball_filter_factors& factors)
  {
    d_ = dimension;
    f_ = factors;
    coordinate_float_ = round_up(f_.coordinate);
    clear();
  }
  void clear()
  {
    w_.clear();
    norm2_.clear();
    norm_.clear();
    l1_.clear();
    site_.clear();
    blocks_.clear();
    norm2f_.clear();
    bias_.clear();
    slope_.clear();
  }

  std::size_t size() const { return site_.size(); }
  Id site(std::size_t i) const { return site_[i]; }
  double norm2(std::size_t i) const { return norm2_[i]; }

  // One site r seen from p, ready to be tested against a set (first_inside()) or added to it:
  // b = r - p in float, |b|^2, |b| and |b|_1 in double, the last two also rounded up to float,
  // and where to find b in double: y - x (the mapped site and p), or y itself when x is null. The
  // double b is read only for the few tests the float filter leaves open and for push().
  struct Target
  {
    Id site = 0;
    const float* b = nullptr; // d floats: `own`, or the caller's
    std::vector<float> own;
    double norm2 = 0, norm = 0, l1 = 0;
    float norm_up = 0, l1_up = 0;
    const double* y = nullptr;
    const double* x = nullptr;

    double w(int k) const { return x ? y[k] - x[k] : y[k]; }
  };

  // Site s at mapped coordinates y, seen from the mapped point x.
  void make_target(Id s, const double* y, const double* x, Target& t) const
  {
    t.own.resize(std::size_t(d_));
    double n2 = 0, l = 0;
    for(int k = 0; k < d_; ++k) {
      const double c = y[k] - x[k];
      t.own[std::size_t(k)] = float(c);
      n2 += c * c;
      l += std::abs(c);
    }
    set_target(s, t.own.data(), n2, l, y, x, t);
  }

  // Entry j as a target.
  void make_target(std::size_t j, Target& t) const
  {
    t.own.resize(std::size_t(d_));
    for(int k = 0; k < d_; ++k) t.own[std::size_t(k)] = blocks_[float_index(j, k)];
    set_target(site_[j], t.own.data(), norm2_[j], l1_[j], at(j), nullptr, t);
  }

  // A target from its parts: b in float (kept by the caller), |b|^2 and |b|_1 as make_target()
  // computes them, y and x as in Target.
  static void set_target(Id s, const float* b, double n2, double l, const double* y, const double* x, Target& t)
  {
    t.site = s;
    t.b = b;
    t.norm2 = n2;
    t.norm = std::sqrt(n2);
    t.l1 = l;
    t.norm_up = round_up(t.norm);
    t.l1_up = round_up(t.l1);
    t.y = y;
    t.x = x;
  }

  // Appends the target's site.
  void push(const Target& t)
  {
    const std::size_t i = size();
    for(int k = 0; k < d_; ++k) w_.push_back(t.w(k));
    site_.push_back(t.site);
    norm2_.push_back(t.norm2);
    norm_.push_back(t.norm);
    l1_.push_back(t.l1);
    if(i % lanes == 0) {
      blocks_.resize(blocks_.size() + lanes * std::size_t(d_), 0.0f);
      norm2f_.resize(norm2f_.size() + lanes);
      bias_.resize(bias_.size() + lanes);
      slope_.resize(slope_.size() + lanes);
      for(std::size_t l = i; l < i + lanes; ++l) set_padding(l);
    }
    for(int k = 0; k < d_; ++k) blocks_[float_index(i, k)] = t.b[std::size_t(k)];
    norm2f_[i] = float(t.norm2);
    bias_[i] = round_up(f_.coordinate * 3 * t.l1 + f_.absolute + f_.float_absolute + (f_.relative + std::ldexp(1.0, -22)) * t.norm2);
    slope_[i] = round_up((f_.relative + f_.float_relative + std::ldexp(1.0, -23)) * t.norm);
  }

  void swap_entries(std::size_t i, std::size_t j)
  {
    if(i == j) return;
    std::swap_ranges(w_.begin() + std::ptrdiff_t(i * std::size_t(d_)), w_.begin() + std::ptrdiff_t((i + 1) * std::size_t(d_)),
                     w_.begin() + std::ptrdiff_t(j * std::size_t(d_)));
    std::swap(site_[i], site_[j]);
    std::swap(norm2_[i], norm2_[j]);
    std::swap(norm_[i], norm_[j]);
    std::swap(l1_[i], l1_[j]);
    for(int k = 0; k < d_; ++k) std::swap(blocks_[float_index(i, k)], blocks_[float_index(j, k)]);
    std::swap(norm2f_[i], norm2f_[j]);
    std::swap(bias_[i], bias_[j]);
    std::swap(slope_[i], slope_[j]);
  }

  // The sign of (v - p).(v - r) = a.a - a.b, v entry i of this set and r the target, when
  // the double evaluation decides it, else 0. Its error bound:
  //  - each computed coordinate of a and b is within c = 2e + u of the true mapped difference
  //    (e the coordinate error, u = 2^-53 the rounding of the difference, which is at most 1), so
  //    the true value differs from a.(a - b) by at most c (|a|_1 + |a - b|_1) + c |a|_1 + 2 d c^2
  //    <= c (3 |a|_1 + |b|_1) + 2 d c^2;
  //  - a.a and a.b are sums of d products, each within d u / (1 - d u) times the sum of the
  //    absolute products, that is |a|^2 and |a| |b| at most; their difference adds a rounding u;
  //    all of this is below 2 (d + 2) u (|a|^2 + |a| |b|) with the roundings of |a|_1, |a|^2 and
  //    |a| themselves, and the factor 1.01 covers their products;
  //  - 1e-300 covers products that underflow.
  int ball_sign(std::size_t i, const Target& t) const
  {
    const double nn = norm_[i] * t.norm;
    const double bound = f_.coordinate * (3 * l1_[i] + t.l1) + f_.absolute + f_.relative * (norm2_[i] + nn);
    const double* a = at(i);
    double dot = 0;
    for(int k = 0; k < d_; ++k) dot += a[k] * t.w(k);
    const double s = norm2_[i] - dot;
    return s > bound ? 1 : (s < -bound ? -1 : 0);
  }

  // The first entry i in [begin, end) whose site v removes the edge pr, r the target (seen from
  // the same p), or `end`. Whether v lies
  // strictly inside the ball of diameter pr is decided in float where the bound allows; the
  // other entries are given to `undecided(i)`, in order, which answers whether v removes pr
  // under the caller's policy (with ball_sign() and the exact predicate).
  //
  // The float bound adds to that of ball_sign() the float dot product ((d + 4) 2^-24 |a| |b| for
  // the conversions, products and sums in any order, and d 2^-120 for what underflows), the
  // rounding of |a|^2 to float and of the difference (2^-22 |a|^2 + 2^-23 |a| |b|, counting two
  // units per rounding so that any rounding mode is covered), and the evaluation of the bound
  // itself in float, three roundings of positive terms, which the factor 1.001 covers. The
  // per-entry parts of the bound are rounded up to float once, when the entry is added.
  template <class Undecided>
  std::size_t first_inside(const Target& t, std::size_t begin, std::size_t end, Undecided&& undecided) const
  {
    if(begin >= end) return end;
    const float cl = coordinate_float_ * t.l1_up;
    const std::size_t d = std::size_t(d_);
    const std::size_t last_block = (end - 1) / lanes;
    float dot[group * lanes];
    // the first block alone: a site found there (the last successful one is put first) saves the rest
    for(std::size_t block = begin / lanes, count = 1; block <= last_block; block += count, count = group) {
      count = (std::min)(count, last_block + 1 - block);
      const float* v = blocks_.data() + block * lanes * d;
      if(count == group) full_group_dot(v, t.b, d, dot);
      else
        for(std::size_t c = 0; c < count; ++c) group_dot<1>(v + c * lanes * d, t.b, d, dot + c * lanes);
      const std::size_t first = block * lanes;
      const std::size_t n = count * lanes;
      float s[group * lanes], bound[group * lanes];
      bool any = false;
      for(std::size_t c = 0; c < count; ++c) any |= margins(first + c * lanes, dot + c * lanes, t.norm_up, cl, s + c * lanes, bound + c * lanes);
      if(!any) continue;
      for(std::size_t l = 0; l < n; ++l) {
        const std::size_t i = first + l;
        if(i < begin || i >= end || s[l] > bound[l]) continue;
        if(s[l] < -bound[l] || undecided(i)) return i;
      }
    }
    return end;
  }

  const double* at(std::size_t i) const { return w_.data() + i * std::size_t(d_); }

private:
  static constexpr std::size_t group = 4; // blocks tested together

  // group_dot<group>(), with AVX2 and FMA instructions where the processor has them, whatever the
  // compiler's target: two to three times faster than the baseline SSE2 of x86-64. The dot products
  // then have fewer roundings (fused multiply-adds), which the error bound covers.
  static void full_group_dot(const float* v, const float* b, std::size_t d, float* dot)
  {
#if CGAL_PROXIMITY_GRAPHS_X86_DISPATCH
    static const bool fast = [] {
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    }();
    if(fast) {
      group_dot_avx2(v, b, d, dot);
      return;
    }
#endif
    group_dot<group>(v, b, d, dot);
  }

#if CGAL_PROXIMITY_GRAPHS_X86_DISPATCH
  __attribute__((target("avx2,fma"))) static void group_dot_avx2(const float* v, const float* b, std::size_t d, float* dot)
  {
    static_assert(lanes == 8 && group == 4, "one 8-float register per block");
    const std::size_t stride = lanes * d;
    __m256 a0 = _mm256_setzero_ps(), a1 = _mm256_setzero_ps(), a2 = _mm256_setzero_ps(), a3 = _mm256_setzero_ps();
    for(std::size_t k = 0; k < d; ++k) {
      const __m256 bk = _mm256_set1_ps(b[k]);
      const float* row = v + k * lanes;
      a0 = _mm256_fmadd_ps(_mm256_loadu_ps(row), bk, a0);
      a1 = _mm256_fmadd_ps(_mm256_loadu_ps(row + stride), bk, a1);
      a2 = _mm256_fmadd_ps(_mm256_loadu_ps(row + 2 * stride), bk, a2);
      a3 = _mm256_fmadd_ps(_mm256_loadu_ps(row + 3 * stride), bk, a3);
    }
    _mm256_storeu_ps(dot, a0);
    _mm256_storeu_ps(dot + lanes, a1);
    _mm256_storeu_ps(dot + 2 * lanes, a2);
    _mm256_storeu_ps(dot + 3 * lanes, a3);
  }
#endif

  // dot[c lanes + l] = sum over k of v[c lanes d + k lanes + l] b[k], for the B consecutive blocks
  // at v: B independent sums per lane, so that their additions overlap instead of waiting for
  // each other.
  template <std::size_t B>
  static void group_dot(const float* v, const float* b, std::size_t d, float* dot)
  {
#if defined(__GNUC__)
    // Vectors of four lanes, the width of the baseline x86-64 and ARM registers, so that the
    // compiler neither vectorizes over k (then it shuffles each block and sums lanes one by one)
    // nor spills wider vectors. Loads through memcpy: no alignment is assumed.
    typedef float Quad __attribute__((vector_size(4 * sizeof(float))));
    constexpr std::size_t q = lanes / 4;
    Quad acc[B * q] = {};
    for(std::size_t k = 0; k < d; ++k) {
      const Quad bk = {b[k], b[k], b[k], b[k]};
      for(std::size_t c = 0; c < B; ++c)
        for(std::size_t h = 0; h < q; ++h) {
          Quad row;
          std::memcpy(&row, v + c * lanes * d + k * lanes + h * 4, sizeof(Quad));
          acc[c * q + h] += row * bk;
        }
    }
    std::memcpy(dot, acc, sizeof(acc));
#else
    for(std::size_t c = 0; c < B; ++c)
      for(std::size_t l = 0; l < lanes; ++l) {
        float sum = 0;
        for(std::size_t k = 0; k < d; ++k) sum += v[c * lanes * d + k * lanes + l] * b[k];
        dot[c * lanes + l] = sum;
      }
#endif
  }

  // For the block of entries [first, first + lanes): s = |a|^2 - a.b and its bound, from the dot
  // products; whether any entry may be inside (s <= bound). A fixed number of lanes: one loop
  // the compiler vectorizes.
  bool margins(std::size_t first, const float* dot, float target_norm, float cl, float* s, float* bound) const
  {
#if defined(__GNUC__)
    typedef float Quad __attribute__((vector_size(4 * sizeof(float))));
    typedef int Mask __attribute__((vector_size(4 * sizeof(int))));
    const Quad tn = {target_norm, target_norm, target_norm, target_norm}, c = {cl, cl, cl, cl};
    Mask any = {};
    for(std::size_t h = 0; h < lanes; h += 4) {
      Quad n2, dt, bias, slope;
      std::memcpy(&n2, norm2f_.data() + first + h, sizeof(Quad));
      std::memcpy(&dt, dot + h, sizeof(Quad));
      std::memcpy(&bias, bias_.data() + first + h, sizeof(Quad));
      std::memcpy(&slope, slope_.data() + first + h, sizeof(Quad));
      const Quad sq = n2 - dt, bq = (bias + slope * tn + c) * 1.001f;
      any |= sq <= bq;
      std::memcpy(s + h, &sq, sizeof(Quad));
      std::memcpy(bound + h, &bq, sizeof(Quad));
    }
    return (any[0] | any[1] | any[2] | any[3]) != 0;
#else
    bool any = false;
    for(std::size_t l = 0; l < lanes; ++l) {
      s[l] = norm2f_[first + l] - dot[l];
      bound[l] = (bias_[first + l] + slope_[first + l] * target_norm + cl) * 1.001f;
      any = any || s[l] <= bound[l];
    }
    return any;
#endif
  }

  std::size_t float_index(std::size_t i, int k) const
  {
    return (i / lanes) * lanes * std::size_t(d_) + std::size_t(k) * lanes + i % lanes;
  }

  // The least float >= x, for x >= 0 finite and below the largest float: one step up by the
  // bit pattern when the conversion rounded down.
  static float round_up(double x)
  {
    float f = float(x);
    if(double(f) < x) {
      std::uint32_t bits;
      std::memcpy(&bits, &f, sizeof f);
      ++bits;
      std::memcpy(&f, &bits, sizeof f);
    }
    return f;
  }

  // A free lane of the last block: never inside (|a|^2 far above any dot product of the data,
  // whose coordinates are at most 1 in absolute value).
  void set_padding(std::size_t i)
  {
    norm2f_[i] = 1e30f;
    bias_[i] = 0;
    slope_[i] = 0;
  }

  int d_ = 0;
  Ball_filter_factors f_;
  float coordinate_float_ = 0;
  std::vector<double> w_, norm2_, norm_, l1_;
  std::vector<Id> site_;
  // the float data: entry i, coordinate k at float_index(i, k); the per-entry parts of the bound
  std::vector<float> blocks_, norm2f_, bias_, slope_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_RELATIVE_SITES_H
