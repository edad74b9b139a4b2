// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Fuzz target of the number parsers of tools/number_parsing.h: parse_double() and parse_rational()
// on the whole input as one token, checked against references that share no code with them:
// - which tokens are accepted: a grammar written here (decimals for both, fractions for the
//   rationals, nan/inf spellings reported as not finite);
// - parse_double() of a decimal is strtod() of it (glibc rounds correctly, subnormals included; the
//   target runs in the C locale), overflow reported as out of range;
// - Rational::to_nearest_double() is MPFR's rounding in the exponent range of the doubles with
//   subnormals, and so is parse_double() of the decimals both read;
// - a rational is canonical and survives to_string() and back; to_exact_double() gives the number
//   itself or declines.

#include "fuzz_check.h"
#include "number_parsing.h"

#include <gmp.h>
#include <mpfr.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

using pg_cli::Parse_status;

namespace {

bool digit(char c) { return c >= '0' && c <= '9'; }

// [sign] digits [. digits] [(e|E) [sign] digits], at least one digit before the exponent.
bool decimal_syntax(std::string_view s, bool sign_allowed)
{
  std::size_t i = 0, digits = 0;
  if(sign_allowed && i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
  for(; i < s.size() && digit(s[i]); ++i) ++digits;
  if(i < s.size() && s[i] == '.')
    for(++i; i < s.size() && digit(s[i]); ++i) ++digits;
  if(digits == 0)
    return false;
  if(i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if(i < s.size() && (s[i] == '+' || s[i] == '-')) ++i;
    if(i == s.size() || !digit(s[i]))
      return false;
    while(i < s.size() && digit(s[i])) ++i;
  }
  return i == s.size();
}

// The double nearest to q, ties to even, subnormals rounded once at their own precision.
double reference_nearest_double(mpq_srcptr q)
{
  const mpfr_exp_t emin = mpfr_get_emin(), emax = mpfr_get_emax();
  mpfr_set_emin(-1073);   // 2^-1074 = 0.5 * 2^-1073, the smallest subnormal
  mpfr_set_emax(1024);
  mpfr_t f;
  mpfr_init2(f, 53);
  int t = mpfr_set_q(f, q, MPFR_RNDN);
  t = mpfr_check_range(f, t, MPFR_RNDN);
  mpfr_subnormalize(f, t, MPFR_RNDN);
  const double d = mpfr_get_d(f, MPFR_RNDN);
  mpfr_clear(f);
  mpfr_set_emin(emin);
  mpfr_set_emax(emax);
  return d;
}

// Equal, zeros of the same sign.
bool same_double(double a, double b) { return a == b && std::signbit(a) == std::signbit(b); }

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view token(reinterpret_cast<const char*>(data), size);
  const std::size_t slash = token.find('/');
  const bool is_decimal = decimal_syntax(token, true);
  const bool is_fraction = slash != std::string_view::npos && decimal_syntax(token.substr(0, slash), true) &&
                           decimal_syntax(token.substr(slash + 1), false);

  double d = 0;
  const Parse_status sd = pg_cli::parse_double(token, d);
  FUZZ_CHECK(pg_cli::parse_status_message(sd)[0] != '\0', "a message for every status");
  FUZZ_CHECK((sd == Parse_status::ok || sd == Parse_status::out_of_range) == is_decimal,
             "parse_double() reads exactly the decimals");
  if(sd == Parse_status::ok) {
    FUZZ_CHECK(std::isfinite(d), "parse_double() gives finite numbers only");
    const std::string copy(token);   // no NUL inside: a decimal
    char* end = nullptr;
    const double s = std::strtod(copy.c_str(), &end);
    FUZZ_CHECK(end == copy.c_str() + copy.size(), "strtod() reads all of a decimal");
    FUZZ_CHECK(same_double(d, s), "parse_double() gives the correctly rounded double, as strtod()");
  } else if(sd == Parse_status::out_of_range) {
    const std::string copy(token);
    FUZZ_CHECK(std::isinf(std::strtod(copy.c_str(), nullptr)), "out of range only when the double overflows");
  }

  pg_cli::Rational r;
  const Parse_status sr = pg_cli::parse_rational(token, r);
  FUZZ_CHECK(pg_cli::parse_status_message(sr)[0] != '\0', "a message for every status");
  const bool readable = sr == Parse_status::ok || sr == Parse_status::exponent_too_large ||
                        sr == Parse_status::zero_denominator;
  FUZZ_CHECK(readable == (is_decimal || is_fraction), "parse_rational() reads exactly the decimals and fractions");
  if(sr == Parse_status::zero_denominator)
    FUZZ_CHECK(is_fraction, "only a fraction has a denominator");
  // std::from_chars also reads "nan(chars)", which parse_rational() calls no number: refused either way.
  if(sd == Parse_status::not_finite && token.find('(') == std::string_view::npos)
    FUZZ_CHECK(sr == Parse_status::not_finite, "both parsers recognise nan and inf");

  if(sr == Parse_status::ok) {
    FUZZ_CHECK(mpz_sgn(mpq_denref(r.get())) > 0, "canonical rational: positive denominator");
    mpz_t g;
    mpz_init(g);
    mpz_gcd(g, mpq_numref(r.get()), mpq_denref(r.get()));
    FUZZ_CHECK(mpz_cmp_ui(g, 1) == 0, "canonical rational: coprime numerator and denominator");
    mpz_clear(g);

    pg_cli::Rational back;
    FUZZ_CHECK(pg_cli::parse_rational(r.to_string(), back) == Parse_status::ok && mpq_equal(back.get(), r.get()) != 0,
               "parse_rational(to_string()) gives the number back");

    const double reference = reference_nearest_double(r.get());
    FUZZ_CHECK(same_double(r.to_nearest_double(), reference),
               "Rational::to_nearest_double() is the correctly rounded double");
    double exact = 0;
    if(r.to_exact_double(exact))
      FUZZ_CHECK(exact == reference, "to_exact_double() gives the number itself");

    if(is_decimal) {
      if(std::isfinite(reference))
        FUZZ_CHECK(sd == Parse_status::ok && d == reference,
                   "parse_double() and parse_rational() of a decimal agree on its double");
      else
        FUZZ_CHECK(sd == Parse_status::out_of_range, "parse_double() of a decimal beyond the doubles: out of range");
    }
  }
  return 0;
}
