// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Parsing of coordinates and parameters for the proximity_graph command-line program:
// doubles (nearest IEEE double, std::from_chars) and exact rationals (decimals such as 0.1 or
// 1.5e-3 and fractions such as 1/3, read without rounding).

#ifndef PROXIMITY_GRAPH_TOOLS_NUMBER_PARSING_H
#define PROXIMITY_GRAPH_TOOLS_NUMBER_PARSING_H

#include <gmp.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>

namespace pg_cli {

enum class Parse_status { ok, not_a_number, not_finite, out_of_range, zero_denominator, exponent_too_large };

inline const char* parse_status_message(Parse_status s)
{
  switch(s) {
    case Parse_status::ok: return "ok";
    case Parse_status::not_a_number: return "is not a number";
    case Parse_status::not_finite: return "is not a finite number";
    case Parse_status::out_of_range: return "is out of the range of double precision numbers";
    case Parse_status::zero_denominator: return "has a zero denominator";
    case Parse_status::exponent_too_large: return "has an exponent too large for exact arithmetic";
  }
  return "is invalid";
}

namespace internal {

inline bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Whether the decimal `token` (the syntax std::from_chars reads: [-]digits[.digits][(e|E)[sign]digits])
// is at least 1 in magnitude. Tells apart the two ways std::from_chars fails with
// result_out_of_range, overflow and underflow to zero, whose magnitudes are far from 1.
inline bool decimal_at_least_one(std::string_view token)
{
  std::size_t i = (!token.empty() && token[0] == '-') ? 1 : 0;
  const std::size_t integer_begin = i;
  while(i < token.size() && is_digit(token[i])) ++i;
  const std::size_t integer_end = i;
  // The power of ten of the first non-zero digit.
  long long order = 0;
  bool nonzero = false;
  for(std::size_t k = integer_begin; k < integer_end && !nonzero; ++k)
    if(token[k] != '0') {
      nonzero = true;
      order = (long long)(integer_end - k) - 1;
    }
  if(i < token.size() && token[i] == '.') {
    const std::size_t fraction_begin = ++i;
    for(; i < token.size() && is_digit(token[i]); ++i)
      if(!nonzero && token[i] != '0') {
        nonzero = true;
        order = -(long long)(i - fraction_begin) - 1;
      }
  }
  if(!nonzero)
    return false;
  long long e = 0;   // saturated: only its sign matters beyond the length of a token
  if(i < token.size() && (token[i] == 'e' || token[i] == 'E')) {
    ++i;
    const bool negative = i < token.size() && token[i] == '-';
    if(i < token.size() && (token[i] == '-' || token[i] == '+')) ++i;
    for(; i < token.size() && is_digit(token[i]); ++i)
      e = std::min(e * 10 + (token[i] - '0'), 1000000000000000LL);
    if(negative) e = -e;
  }
  return order + e >= 0;
}

} // namespace internal

// The shortest decimal that reads back as the same double (the inverse of parse_double()).
inline std::string shortest_decimal(double x)
{
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, r.ptr);
}

// Parses the whole of `token` as a double (nearest IEEE double). Accepts an optional leading '+'.
// "nan", "inf" and "infinity" (any case) are recognised and reported as not finite; a value whose
// magnitude rounds to infinity is out of range; values below the smallest subnormal round to zero.
// Does not depend on the locale.
inline Parse_status parse_double(std::string_view token, double& value)
{
  const char* first = token.data();
  const char* last = first + token.size();
  if(first != last && *first == '+') {
    ++first;
    if(first != last && (*first == '-' || *first == '+'))
      return Parse_status::not_a_number;
  }
  if(first == last)
    return Parse_status::not_a_number;
  auto [ptr, ec] = std::from_chars(first, last, value);
  if(ec == std::errc::result_out_of_range && ptr == last) {
    // from_chars reports both overflow and underflow to zero, leaving `value` as it was. (Not
    // strtod: it reads the decimal point of the locale.)
    if(internal::decimal_at_least_one(std::string_view(first, std::size_t(last - first))))
      return Parse_status::out_of_range;
    value = *first == '-' ? -0.0 : 0.0;
    return Parse_status::ok;
  }
  if(ec != std::errc() || ptr != last)
    return Parse_status::not_a_number;
  if(!std::isfinite(value))
    return Parse_status::not_finite;
  return Parse_status::ok;
}

// An exact rational number read from text, owned mpq_t.
class Rational
{
public:
  Rational() { mpq_init(q_); }
  ~Rational() { mpq_clear(q_); }
  Rational(const Rational&) = delete;
  Rational& operator=(const Rational&) = delete;

  mpq_ptr get() { return q_; }
  mpq_srcptr get() const { return q_; }

  // The value as a double when it is exactly representable as one.
  bool to_exact_double(double& d) const
  {
    d = mpq_get_d(q_);
    if(!std::isfinite(d))
      return false;
    mpq_t back;
    mpq_init(back);
    mpq_set_d(back, d);
    const bool same = (mpq_equal(back, q_) != 0);
    mpq_clear(back);
    return same;
  }

  // The double nearest to the value (ties to even; infinite beyond the doubles, -0.0 for a negative
  // value that rounds to zero). The quotient is rounded once, at the precision of the result: 53
  // bits for a normal double, a multiple of 2^-1074 for a subnormal one. Rounding to 53 bits first
  // and then to the subnormal (mpfr_set_q, then mpfr_get_d) rounds twice and can miss by one unit:
  // 2.4703282292062328e-324, just above half the smallest subnormal, came out 0.
  double to_nearest_double() const
  {
    const int sign = mpq_sgn(q_);
    if(sign == 0)
      return 0.0;
    mpz_t a, b, t;
    mpz_init(a);
    mpz_init_set(b, mpq_denref(q_));
    mpz_init(t);
    mpz_abs(a, mpq_numref(q_));
    // e = floor(log2(a / b)), so that 2^e <= a / b < 2^(e + 1).
    long e = long(mpz_sizeinbase(a, 2)) - long(mpz_sizeinbase(b, 2));
    if(e >= 0) {
      mpz_mul_2exp(t, b, static_cast<mp_bitcnt_t>(e));
      if(mpz_cmp(a, t) < 0) --e;
    } else {
      mpz_mul_2exp(t, a, static_cast<mp_bitcnt_t>(-e));
      if(mpz_cmp(t, b) < 0) --e;
    }
    double d = 0;
    if(e > 1023) {
      d = HUGE_VAL;   // at least 2^1024
    } else if(e >= -1076) {   // below 2^-1075, half the smallest subnormal, it rounds to 0
      // The weight of the last bit of the result; n = a / b / 2^s rounded to an integer, ties to even.
      const long s = std::max(e - 52, -1074L);
      if(s >= 0)
        mpz_mul_2exp(b, b, static_cast<mp_bitcnt_t>(s));
      else
        mpz_mul_2exp(a, a, static_cast<mp_bitcnt_t>(-s));
      mpz_fdiv_qr(a, t, a, b);   // a: the quotient, t: the remainder
      mpz_mul_2exp(t, t, 1);
      const int c = mpz_cmp(t, b);
      if(c > 0 || (c == 0 && mpz_odd_p(a)))
        mpz_add_ui(a, a, 1);
      // a <= 2^53 is a double; the scaling is exact unless it overflows (to infinity, rightly).
      d = std::ldexp(mpz_get_d(a), int(s));
    }
    mpz_clear(a);
    mpz_clear(b);
    mpz_clear(t);
    return sign < 0 ? -d : d;
  }

  std::string to_string() const
  {
    char* s = mpq_get_str(nullptr, 10, q_);
    std::string r(s);
    void (*freefunc)(void*, std::size_t);
    mp_get_memory_functions(nullptr, nullptr, &freefunc);
    freefunc(s, r.size() + 1);
    return r;
  }

private:
  mpq_t q_;
};

namespace internal {

inline bool iequals(std::string_view a, const char* b)
{
  std::size_t i = 0;
  for(; i < a.size() && b[i] != '\0'; ++i) {
    char c = a[i];
    if(c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    if(c != b[i]) return false;
  }
  return i == a.size() && b[i] == '\0';
}

// Parses [sign] digits [. digits] [(e|E) [sign] digits] into mpz `mantissa` and a power of ten.
inline Parse_status parse_decimal(std::string_view s, mpz_t mantissa, long& exponent10)
{
  std::size_t i = 0;
  bool negative = false;
  if(i < s.size() && (s[i] == '+' || s[i] == '-')) { negative = (s[i] == '-'); ++i; }
  {
    std::string_view rest = s.substr(i);
    if(iequals(rest, "nan") || iequals(rest, "inf") || iequals(rest, "infinity"))
      return Parse_status::not_finite;
  }
  std::string digits;
  std::size_t n_int = 0, n_frac = 0;
  while(i < s.size() && is_digit(s[i])) { digits.push_back(s[i]); ++i; ++n_int; }
  if(i < s.size() && s[i] == '.') {
    ++i;
    while(i < s.size() && is_digit(s[i])) { digits.push_back(s[i]); ++i; ++n_frac; }
  }
  if(n_int + n_frac == 0)
    return Parse_status::not_a_number;
  long e = 0;
  bool e_too_large = false;
  if(i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if(i < s.size() && (s[i] == '+' || s[i] == '-')) { eneg = (s[i] == '-'); ++i; }
    if(i == s.size() || !is_digit(s[i]))
      return Parse_status::not_a_number;
    // All the digits are read even when the exponent is too large: "1e9999999999x" is no number.
    for(; i < s.size() && is_digit(s[i]); ++i) {
      if(e > 100000000L) e_too_large = true;
      else e = e * 10 + (s[i] - '0');
    }
    if(eneg) e = -e;
  }
  if(i != s.size())
    return Parse_status::not_a_number;
  exponent10 = e - long(n_frac);
  // Cap the size of the numbers so that a stray "1e999999999" cannot exhaust memory.
  if(e_too_large || exponent10 > 100000 || exponent10 < -100000)
    return Parse_status::exponent_too_large;
  if(digits.size() <= 18) {
    std::uint64_t v = 0;
    for(char c : digits) v = v * 10 + std::uint64_t(c - '0');
    mpz_set_ui(mantissa, 0);
    mpz_import(mantissa, 1, 1, sizeof(v), 0, 0, &v);
  } else {
    mpz_set_str(mantissa, digits.c_str(), 10);
  }
  if(negative) mpz_neg(mantissa, mantissa);
  return Parse_status::ok;
}

// q = mantissa * 10^exponent10
inline void set_scaled(mpq_ptr q, mpz_srcptr mantissa, long exponent10)
{
  mpq_set_z(q, mantissa);
  if(exponent10 == 0)
    return;
  mpz_t p;
  mpz_init(p);
  mpz_ui_pow_ui(p, 10, static_cast<unsigned long>(exponent10 > 0 ? exponent10 : -exponent10));
  if(exponent10 > 0)
    mpz_mul(mpq_numref(q), mpq_numref(q), p);
  else
    mpz_mul(mpq_denref(q), mpq_denref(q), p);
  mpz_clear(p);
  mpq_canonicalize(q);
}

} // namespace internal

// Parses the whole of `token` exactly: a decimal ("-12", "0.1", "2.5e-3") or a fraction of two
// decimals ("1/3", "-2.5/7"). The result is canonical. A token that is no number is reported as
// such even when a part of it has an exponent over the cap.
inline Parse_status parse_rational(std::string_view token, Rational& value)
{
  const std::size_t slash = token.find('/');
  mpz_t m;
  mpz_init(m);
  long e = 0;
  Parse_status st = internal::parse_decimal(token.substr(0, slash), m, e);
  if(st == Parse_status::ok)
    internal::set_scaled(value.get(), m, e);
  if(slash != std::string_view::npos && (st == Parse_status::ok || st == Parse_status::exponent_too_large)) {
    const std::string_view den = token.substr(slash + 1);
    Parse_status st_den = Parse_status::not_a_number;
    if(!den.empty() && den[0] != '+' && den[0] != '-')
      st_den = internal::parse_decimal(den, m, e);
    if(st_den != Parse_status::ok && st_den != Parse_status::exponent_too_large) {
      st = st_den;   // the denominator is no number
    } else if(st != Parse_status::ok || st_den != Parse_status::ok) {
      st = Parse_status::exponent_too_large;
    } else {
      Rational d;
      internal::set_scaled(d.get(), m, e);
      if(mpq_sgn(d.get()) == 0)
        st = Parse_status::zero_denominator;
      else
        mpq_div(value.get(), value.get(), d.get());
    }
  }
  mpz_clear(m);
  return st;
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_NUMBER_PARSING_H
