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
#include <mpfr.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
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

// Parses the whole of `token` as a double (nearest IEEE double). Accepts an optional leading '+'.
// "nan", "inf" and "infinity" (any case) are recognised and reported as not finite; a value whose
// magnitude rounds to infinity is out of range; values below the smallest subnormal round to zero.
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
    // from_chars reports both overflow and underflow; strtod tells them apart.
    std::string copy(first, last);
    errno = 0;
    value = std::strtod(copy.c_str(), nullptr);
    return std::isfinite(value) ? Parse_status::ok : Parse_status::out_of_range;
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

  // The double nearest to the value (ties to even).
  double to_nearest_double() const
  {
    mpfr_t f;
    mpfr_init2(f, 53);
    mpfr_set_q(f, q_, MPFR_RNDN);
    const double d = mpfr_get_d(f, MPFR_RNDN);
    mpfr_clear(f);
    return d;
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

inline bool is_digit(char c) { return c >= '0' && c <= '9'; }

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
  if(i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if(i < s.size() && (s[i] == '+' || s[i] == '-')) { eneg = (s[i] == '-'); ++i; }
    if(i == s.size() || !is_digit(s[i]))
      return Parse_status::not_a_number;
    while(i < s.size() && is_digit(s[i])) {
      if(e > 100000000L) return Parse_status::exponent_too_large;
      e = e * 10 + (s[i] - '0');
      ++i;
    }
    if(eneg) e = -e;
  }
  if(i != s.size())
    return Parse_status::not_a_number;
  exponent10 = e - long(n_frac);
  // Cap the size of the numbers so that a stray "1e999999999" cannot exhaust memory.
  if(exponent10 > 100000 || exponent10 < -100000)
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
// decimals ("1/3", "-2.5/7"). The result is canonical.
inline Parse_status parse_rational(std::string_view token, Rational& value)
{
  const std::size_t slash = token.find('/');
  mpz_t m;
  mpz_init(m);
  long e = 0;
  Parse_status st = internal::parse_decimal(token.substr(0, slash), m, e);
  if(st == Parse_status::ok)
    internal::set_scaled(value.get(), m, e);
  if(st == Parse_status::ok && slash != std::string_view::npos) {
    std::string_view den = token.substr(slash + 1);
    if(den.empty() || den[0] == '+' || den[0] == '-')
      st = Parse_status::not_a_number;
    else
      st = internal::parse_decimal(den, m, e);
    if(st == Parse_status::ok) {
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
