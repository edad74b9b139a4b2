// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Shared by the fuzz targets of the input readers. FUZZ_CHECK(condition, what) stops the run with a
// trap when a property of a reader's result does not hold, so that libFuzzer keeps the input as a
// crash; a legitimate refusal is a Cli_error, which the targets catch and check with
// check_refusal(). line_count() is the number of lines of a text as the readers count them, the
// largest line number an error or a point may name. decimal() writes a double so that it reads back
// as the same double, for the targets that write what a reader accepted and read it again.

#ifndef PROXIMITY_GRAPHS_FUZZ_CHECK_H
#define PROXIMITY_GRAPHS_FUZZ_CHECK_H

#include "cli_error.h"

#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

#define FUZZ_CHECK(condition, what)                                                               \
  do {                                                                                            \
    if(!(condition)) {                                                                            \
      std::fprintf(stderr, "property violated at %s:%d: %s (%s)\n", __FILE__, __LINE__, what,     \
                   #condition);                                                                   \
      __builtin_trap();                                                                           \
    }                                                                                             \
  } while(0)

// The lines of `text` when LF, CRLF and a lone CR each end one and a UTF-8 byte order mark at the
// start is not text: a last line without a line end counts, an empty text has none.
inline std::size_t line_count(std::string_view text)
{
  if(text.substr(0, 3) == "\xEF\xBB\xBF")
    text.remove_prefix(3);
  std::size_t n = 0;
  for(std::size_t i = 0; i < text.size(); ++i)
    if(text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')))
      ++n;
  const bool open_last_line = !text.empty() && text.back() != '\n' && text.back() != '\r';
  return n + (open_last_line ? 1 : 0);
}

// Whether `s` holds no control character: none of the bytes of the input reach the terminal
// raw (quoted_token() shows them as '?'), and a NUL would cut the message printed as a C string.
inline bool printable(std::string_view s)
{
  for(char c : s)
    if(static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      return false;
  return true;
}

// A refusal names the file it was given, a line of the text or none (0), and has a message that
// can be printed.
inline void check_refusal(const pg_cli::Cli_error& e, const std::string& name, std::size_t lines)
{
  const std::string message = e.formatted("proximity_graph");
  if(!printable(message))
    std::fprintf(stderr, "message with control characters: [%s]\n", message.c_str());
  FUZZ_CHECK(printable(message), "an error message holds no control character");
  FUZZ_CHECK(e.what()[0] != '\0', "an error has a message");
  FUZZ_CHECK(e.file() == name, "an error names the file");
  FUZZ_CHECK(e.line() <= lines, "an error names a line of the file, or none");
}

// Seventeen significant digits identify every double (printf rounds correctly, subnormals included).
inline std::string decimal(double x)
{
  char s[40];
  std::snprintf(s, sizeof s, "%.17g", x);
  return s;
}

#endif // PROXIMITY_GRAPHS_FUZZ_CHECK_H
