// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_RELATIVE_SITES_H
#define CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_RELATIVE_SITES_H

#include <CGAL/Proximity_graphs/internal/arithmetic/Approximate_frame.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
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
// v is the inner loop of the triangulation-free Gabriel graph, so the vectors are kept in float,
// by blocks of `lanes` sites stored coordinate by coordinate (in double, w is computed again from
// the mapped points where needed, exactly as it was at first): one r is tested against a
// block with `lanes` independent multiply-adds per coordinate, which the compiler turns into SIMD
// instructions. Only where that float evaluation cannot decide, the double one (and then the
// caller's exact predicate) is asked.
class Relative_sites
{
public:
  typedef std::uint32_t Id;
  static constexpr std::size_t lanes = 8;

  // An empty set of sites seen from the mapped point `origin` (p; it must outlive the set's use).
  void reset(int dimension, const Ball_filter_factors& factors, const double* origin)
  {
    d_ = dimension;
    f_ = factors;
    origin_ = origin;
    coordinate_float_ = round_up(f_.coordinate);
    point_.clear();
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
  // and where to find b in double: y - x (the mapped site and p), read only for the few tests the
  // float filter leaves open.
  struct Target
  {
    Id site = 0;
    const float* b = nullptr; // d floats: `own`, or the caller's
    std::vector<float> own;
    double norm2 = 0, norm = 0, l1 = 0;
    float norm_up = 0, l1_up = 0;
    const double* y = nullptr;
    const double* x = nullptr;
  };

  // Site s at mapped coordinates y, seen from the mapped point x.
  void make_target(Id s, const double* y, const double* x, Target& t) const
  {
    t.own.resize(std::size_t(d_));
    const double l = float_difference(y, x, d_, t.own.data());
    set_target(s, t.own.data(), squared_distance_of(y, x, d_), l, y, x, t);
  }

  // b = y - x in float, d coordinates; returns |y - x|_1. With squared_distance_of(y, x, d), the
  // parts of a target that set_target() takes.
  static double float_difference(const double* y, const double* x, int d, float* b)
  {
    double l = 0;
    for(int k = 0; k < d; ++k) {
      const double c = y[k] - x[k];
      b[k] = float(c);
      l += std::abs(c);
    }
    return l;
  }

  // Entry j as a target.
  void make_target(std::size_t j, Target& t) const
  {
    t.own.resize(std::size_t(d_));
    for(int k = 0; k < d_; ++k) t.own[std::size_t(k)] = blocks_[float_index(j, k)];
    set_target(site_[j], t.own.data(), norm2_[j], l1_[j], point_[j], origin_, t);
  }

  // A target from its parts: b in float (kept by the caller), |b|^2 and |b|_1 as make_target()
  // computes them (float_difference(), squared_distance_of()), y and x as in Target (both must
  // outlive the target's use).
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
    point_.push_back(t.y);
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
    constexpr double u22 = 1.0 / (1 << 22), u23 = 1.0 / (1 << 23);
    bias_[i] = round_up(f_.coordinate * 3 * t.l1 + f_.absolute + f_.float_absolute + (f_.relative + u22) * t.norm2);
    slope_[i] = round_up((f_.relative + f_.float_relative + u23) * t.norm);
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
    // a and b as they were computed when v and r were added: the same differences
    const double* y = point_[i];
    const double* x = origin_;
    double s0 = 0, s1 = 0;
    int k = 0;
    for(; k + 2 <= d_; k += 2) {
      s0 += (y[k] - x[k]) * (t.y[k] - t.x[k]);
      s1 += (y[k + 1] - x[k + 1]) * (t.y[k + 1] - t.x[k + 1]);
    }
    if(k < d_) s0 += (y[k] - x[k]) * (t.y[k] - t.x[k]);
    const double s = norm2_[i] - (s0 + s1);
    return s > bound ? 1 : (s < -bound ? -1 : 0);
  }

  // An entry i in [begin, end) whose site v removes the edge pr, r the target (seen from the
  // same p), or `end` if there is none: one that the float filter finds strictly inside the ball
  // of diameter pr, else the first undecided one for which `undecided(i)` says yes (it answers
  // under the caller's policy, with ball_sign() and the exact predicate). Blocks are screened in
  // order, so an entry of an earlier block is preferred.
  //
  // The float bound adds to that of ball_sign() the float dot product ((d + 4) 2^-24 |a| |b| for
  // the conversions, products and sums in any order, and d 2^-120 for what underflows), the
  // rounding of |a|^2 to float and of the difference (2^-22 |a|^2 + 2^-23 |a| |b|, twice the
  // rounding errors), and the evaluation of the bound itself in float, three roundings of
  // positive terms, which the factor 1.001 covers. The per-entry parts of the bound, |b| and
  // |b|_1 are rounded up to float once (round_up()).
  template <class Undecided>
  std::size_t first_inside(const Target& t, std::size_t begin, std::size_t end, Undecided&& undecided) const
  {
    if(begin >= end) return end;
    const Screen_input in{t.b, std::size_t(d_), t.norm_up, coordinate_float_ * t.l1_up};
    const std::size_t last_block = (end - 1) / lanes;
    // the first block alone: a site found there saves the rest
    for(std::size_t block = begin / lanes, count = 1; block <= last_block; block += count, count = group) {
      count = (std::min)(count, last_block + 1 - block);
      const std::size_t first = block * lanes;
      std::uint32_t open = 0;
      std::uint32_t inside = screen(first, count, in, open);
      // only the lanes of [begin, end)
      const std::size_t lo = begin > first ? begin - first : 0, hi = (std::min)(end - first, count * lanes);
      const std::uint32_t range = (hi >= 32 ? ~std::uint32_t(0) : (std::uint32_t(1) << hi) - 1) & ~((std::uint32_t(1) << lo) - 1);
      inside &= range;
      open &= range;
      if(inside != 0) return first + lowest_bit(inside);
      for(; open != 0; open &= open - 1)
        if(undecided(first + lowest_bit(open))) return first + lowest_bit(open);
    }
    return end;
  }


private:
  static constexpr std::size_t group = 4; // blocks tested together, at most 32 lanes

  struct Screen_input
  {
    const float* b; // the target's b in float
    std::size_t d;
    float target_norm, cl; // |b| rounded up, and the coordinate term of the bound
  };

  // For the `count` (1 to group) blocks from entry `first` (a multiple of lanes), s = |a|^2 - a.b
  // with its bound (see first_inside()) for each lane: returns the mask of the lanes (bit
  // c lanes + l) where s < -bound, v inside for sure, and sets `open` to those where s <= bound,
  // v maybe inside. The dot products use two sums per lane (even and odd k), whose additions
  // overlap; the error bound holds for any order.
  std::uint32_t screen(std::size_t first, std::size_t count, const Screen_input& in, std::uint32_t& open) const
  {
#if CGAL_PROXIMITY_GRAPHS_X86_DISPATCH
    // AVX2 and FMA where the processor has them, whatever the compiler's target: a block of eight
    // float lanes takes one instruction instead of the two of the baseline SSE2 of x86-64. Fused
    // multiply-adds round less, which the bound covers.
    static const bool fast = [] {
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    }();
    if(fast) {
      switch(count) {
        case 1: return screen_avx2<1>(first, in, open);
        case 2: return screen_avx2<2>(first, in, open);
        case 3: return screen_avx2<3>(first, in, open);
        default: return screen_avx2<4>(first, in, open);
      }
    }
#endif
    std::uint32_t inside = 0;
    open = 0;
    for(std::size_t c = 0; c < count; ++c) {
      std::uint32_t o = 0;
      inside |= screen_block(first + c * lanes, in, o) << (c * lanes);
      open |= o << (c * lanes);
    }
    return inside;
  }

#if CGAL_PROXIMITY_GRAPHS_X86_DISPATCH
  template <std::size_t B>
  __attribute__((target("avx2,fma"))) std::uint32_t screen_avx2(std::size_t first, const Screen_input& in,
                                                                std::uint32_t& open) const
  {
    static_assert(lanes == 8, "one 8-float register per block");
    const std::size_t stride = lanes * in.d;
    const float* v = blocks_.data() + (first / lanes) * stride;
    __m256 even[B], odd[B];
    for(std::size_t c = 0; c < B; ++c) even[c] = odd[c] = _mm256_setzero_ps();
    std::size_t k = 0;
    for(; k + 2 <= in.d; k += 2) {
      const __m256 b0 = _mm256_set1_ps(in.b[k]), b1 = _mm256_set1_ps(in.b[k + 1]);
      for(std::size_t c = 0; c < B; ++c) {
        even[c] = _mm256_fmadd_ps(_mm256_loadu_ps(v + c * stride + k * lanes), b0, even[c]);
        odd[c] = _mm256_fmadd_ps(_mm256_loadu_ps(v + c * stride + (k + 1) * lanes), b1, odd[c]);
      }
    }
    if(k < in.d) {
      const __m256 b0 = _mm256_set1_ps(in.b[k]);
      for(std::size_t c = 0; c < B; ++c) even[c] = _mm256_fmadd_ps(_mm256_loadu_ps(v + c * stride + k * lanes), b0, even[c]);
    }
    const __m256 tn = _mm256_set1_ps(in.target_norm), cl = _mm256_set1_ps(in.cl), widen = _mm256_set1_ps(1.001f);
    std::uint32_t inside = 0;
    open = 0;
    for(std::size_t c = 0; c < B; ++c) {
      const std::size_t i = first + c * lanes;
      const __m256 sc = _mm256_sub_ps(_mm256_loadu_ps(norm2f_.data() + i), _mm256_add_ps(even[c], odd[c]));
      const __m256 bc = _mm256_mul_ps(
          _mm256_add_ps(_mm256_fmadd_ps(_mm256_loadu_ps(slope_.data() + i), tn, _mm256_loadu_ps(bias_.data() + i)), cl), widen);
      open |= std::uint32_t(_mm256_movemask_ps(_mm256_cmp_ps(sc, bc, _CMP_LE_OQ))) << (c * lanes);
      const __m256 below = _mm256_sub_ps(_mm256_setzero_ps(), bc);
      inside |= std::uint32_t(_mm256_movemask_ps(_mm256_cmp_ps(sc, below, _CMP_LT_OQ))) << (c * lanes);
    }
    return inside;
  }
#endif

  // screen() for the one block from entry `first`, without AVX2.
  std::uint32_t screen_block(std::size_t first, const Screen_input& in, std::uint32_t& open) const
  {
    const float* v = blocks_.data() + (first / lanes) * lanes * in.d;
    std::uint32_t inside = 0;
    open = 0;
#if defined(__GNUC__)
    // Vectors of four lanes, the width of the baseline x86-64 and ARM registers, so that the
    // compiler neither vectorizes over k (it then shuffles each block and sums lanes one by one)
    // nor spills wider vectors. Loads and stores through memcpy: no alignment is assumed.
    typedef float Quad __attribute__((vector_size(4 * sizeof(float))));
    typedef int Mask __attribute__((vector_size(4 * sizeof(int))));
    constexpr std::size_t q = lanes / 4;
    Quad even[q] = {}, odd[q] = {};
    std::size_t k = 0;
    for(; k + 2 <= in.d; k += 2) {
      const Quad b0 = {in.b[k], in.b[k], in.b[k], in.b[k]}, b1 = {in.b[k + 1], in.b[k + 1], in.b[k + 1], in.b[k + 1]};
      for(std::size_t h = 0; h < q; ++h) {
        Quad r0, r1;
        std::memcpy(&r0, v + k * lanes + h * 4, sizeof(Quad));
        std::memcpy(&r1, v + (k + 1) * lanes + h * 4, sizeof(Quad));
        even[h] += r0 * b0;
        odd[h] += r1 * b1;
      }
    }
    if(k < in.d) {
      const Quad b0 = {in.b[k], in.b[k], in.b[k], in.b[k]};
      for(std::size_t h = 0; h < q; ++h) {
        Quad r0;
        std::memcpy(&r0, v + k * lanes + h * 4, sizeof(Quad));
        even[h] += r0 * b0;
      }
    }
    const Quad tn = {in.target_norm, in.target_norm, in.target_norm, in.target_norm}, cl = {in.cl, in.cl, in.cl, in.cl};
    for(std::size_t h = 0; h < q; ++h) {
      Quad n2, bias, slope;
      std::memcpy(&n2, norm2f_.data() + first + h * 4, sizeof(Quad));
      std::memcpy(&bias, bias_.data() + first + h * 4, sizeof(Quad));
      std::memcpy(&slope, slope_.data() + first + h * 4, sizeof(Quad));
      const Quad sq = n2 - (even[h] + odd[h]), bq = (bias + slope * tn + cl) * 1.001f;
      const Mask m = sq <= bq, in_m = sq < -bq;
      for(std::size_t l = 0; l < 4; ++l) {
        open |= std::uint32_t(m[l] != 0) << (h * 4 + l);
        inside |= std::uint32_t(in_m[l] != 0) << (h * 4 + l);
      }
    }
#else
    for(std::size_t l = 0; l < lanes; ++l) {
      float even = 0, odd = 0;
      std::size_t k = 0;
      for(; k + 2 <= in.d; k += 2) {
        even += v[k * lanes + l] * in.b[k];
        odd += v[(k + 1) * lanes + l] * in.b[k + 1];
      }
      if(k < in.d) even += v[k * lanes + l] * in.b[k];
      const float sl = norm2f_[first + l] - (even + odd);
      const float bl = (bias_[first + l] + slope_[first + l] * in.target_norm + in.cl) * 1.001f;
      open |= std::uint32_t(sl <= bl) << l;
      inside |= std::uint32_t(sl < -bl) << l;
    }
#endif
    return inside;
  }

  static std::size_t lowest_bit(std::uint32_t m)
  {
#if defined(__GNUC__)
    return std::size_t(__builtin_ctz(m));
#else
    std::size_t l = 0;
    while(!(m & 1)) {
      m >>= 1;
      ++l;
    }
    return l;
#endif
  }

  std::size_t float_index(std::size_t i, int k) const
  {
    return (i / lanes) * lanes * std::size_t(d_) + std::size_t(k) * lanes + i % lanes;
  }

  // A float >= x, for x >= 0 finite and below the largest float, without a branch: the relative
  // widening covers the rounding of a normal float (2^-24), the absolute term that of a subnormal
  // one (2^-150 at most). Used for terms of error bounds, where a little more only costs more
  // undecided tests.
  static float round_up(double x)
  {
    constexpr double widen = 1 + 1.0 / (1 << 20);
    return float(x * widen) + 1e-37f;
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
  const double* origin_ = nullptr;
  std::vector<const double*> point_; // the mapped sites: w = point - origin
  std::vector<double> norm2_, norm_, l1_;
  std::vector<Id> site_;
  // the float data: entry i, coordinate k at float_index(i, k); the per-entry parts of the bound
  std::vector<float> blocks_, norm2f_, bias_, slope_;
};

} // namespace internal
} // namespace Proximity_graphs
} // namespace CGAL

#endif // CGAL_PROXIMITY_GRAPHS_INTERNAL_METRIC_RELATIVE_SITES_H
