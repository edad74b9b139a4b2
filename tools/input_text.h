// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The bytes of an input file of the proximity_graph program, and its lines. Every reader of the
// program (points, tables, PLY and OFF files) goes through these two, so that all of them read
// files the same way: with read(2), never a memory map, whose pages fault with SIGBUS when the file
// is cut short while it is read; a file that shrinks while it is read is an error; and LF, CRLF
// and a lone CR (old Mac files) all end a line.

#ifndef PROXIMITY_GRAPH_TOOLS_INPUT_TEXT_H
#define PROXIMITY_GRAPH_TOOLS_INPUT_TEXT_H

#include "cli_error.h"
#include "progress.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

namespace pg_cli {

inline std::string display_name(const std::string& path)
{
  return path == "-" ? std::string("<stdin>") : path;
}

/// The bytes of an input file, or of standard input for "-", read whole.
class Input_text
{
public:
  // Reading is not reported as progress (it is short next to parsing, which is).
  explicit Input_text(const std::string& path)
  {
    const std::string name = display_name(path);
    int fd = STDIN_FILENO;
    if(path != "-") {
      fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
      if(fd < 0)
        throw Cli_error("cannot open '" + path + "': " + std::strerror(errno));
    }
    struct Closer
    {
      int fd;
      ~Closer() { if(fd != STDIN_FILENO) ::close(fd); }
    } closer{fd};
    struct stat st;
    if(::fstat(fd, &st) != 0)
      throw Cli_error("cannot read '" + name + "': " + std::strerror(errno));
    if(S_ISDIR(st.st_mode))
      throw Cli_error("cannot read '" + name + "': " + std::strerror(EISDIR));
    const bool regular = S_ISREG(st.st_mode);
    const std::size_t expected = regular && st.st_size > 0 ? std::size_t(st.st_size) : 0;
    read_all(fd, name, expected);
    // A regular file that ends before the size it had when opened was cut short while being read
    // (or is being rewritten): what was read is not the file.
    if(regular && size_ < expected)
      throw Cli_error("cannot read '" + name + "': the file shrank from " + std::to_string(expected) + " to " +
                      std::to_string(size_) + " bytes while it was read");
  }

  Input_text(const Input_text&) = delete;
  Input_text& operator=(const Input_text&) = delete;

  std::string_view view() const { return std::string_view(data_.get(), size_); }

private:
  void read_all(int fd, const std::string& name, std::size_t expected)
  {
    // One byte more than the size the file had: reaching it shows that the file grew.
    std::size_t capacity = std::max<std::size_t>(expected + 1, 1u << 16);
    data_.reset(new char[capacity]);
    for(;;) {
      if(size_ == capacity) {
        const std::size_t larger = 2 * capacity;
        std::unique_ptr<char[]> grown(new char[larger]);
        std::memcpy(grown.get(), data_.get(), size_);
        data_ = std::move(grown);
        capacity = larger;
      }
      const ssize_t r = ::read(fd, data_.get() + size_, std::min<std::size_t>(capacity - size_, 1u << 26));
      if(r < 0) {
        if(errno == EINTR)
          continue;
        throw Cli_error("cannot read '" + name + "': " + std::strerror(errno));
      }
      if(r == 0)
        break;
      size_ += std::size_t(r);
    }
  }

  std::unique_ptr<char[]> data_;
  std::size_t size_ = 0;
};

/// How a line ends: with the end of the text, LF, a lone CR or CRLF.
enum class Line_end { none, lf, cr, crlf };

/// The lines of a text with their 1-based numbers, each without its line end (LF, CRLF or CR); a
/// UTF-8 byte order mark at the start is skipped.
class Line_cursor
{
public:
  explicit Line_cursor(std::string_view text) : begin_(text.data()), p_(text.data()), end_(text.data() + text.size())
  {
    if(text.size() >= 3 && text.compare(0, 3, "\xEF\xBB\xBF") == 0)
      p_ += 3;
    next_lf_ = find(p_, '\n');
  }

  /// The next line; false at the end.
  bool next(std::string_view& line)
  {
    if(p_ >= end_)
      return false;
    // The next LF is kept from call to call, so that a text without any (CR only) is not scanned
    // to its end again for every line.
    if(next_lf_ < p_)
      next_lf_ = find(p_, '\n');
    const char* cr = static_cast<const char*>(std::memchr(p_, '\r', std::size_t(next_lf_ - p_)));
    const char* eol = cr != nullptr ? cr : next_lf_;
    line = std::string_view(p_, std::size_t(eol - p_));
    ++number_;
    if(eol == end_) {
      p_ = end_;
      line_end_ = Line_end::none;
    } else if(cr != nullptr && cr + 1 == next_lf_ && next_lf_ != end_) {   // CRLF: one line end
      p_ = next_lf_ + 1;
      line_end_ = Line_end::crlf;
    } else {
      p_ = eol + 1;
      line_end_ = cr != nullptr ? Line_end::cr : Line_end::lf;
    }
    return true;
  }

  /// The number of the line last returned, from 1.
  std::size_t number() const { return number_; }
  /// How the line last returned ended.
  Line_end line_end() const { return line_end_; }

  /// Where the next line starts (the end of the text after the last one).
  const char* position() const { return p_; }
  /// The same as an offset from the start of the text.
  std::size_t offset() const { return std::size_t(p_ - begin_); }
  /// The bytes after the line last returned.
  std::size_t remaining() const { return std::size_t(end_ - p_); }

  /// Reports the fraction of the text read so far, every few megabytes.
  void report(Progress* progress)
  {
    if(progress != nullptr && offset() >= next_report_) {
      progress->fraction(double(offset()) / double(std::max<std::size_t>(std::size_t(end_ - begin_), 1)));
      next_report_ = offset() + (std::size_t(1) << 22);
    }
  }

private:
  const char* find(const char* from, char c) const
  {
    const void* f = std::memchr(from, c, std::size_t(end_ - from));
    return f != nullptr ? static_cast<const char*>(f) : end_;
  }

  const char* begin_;
  const char* p_;
  const char* end_;
  const char* next_lf_;   // the first LF at or after p_, or end_
  std::size_t number_ = 0;
  Line_end line_end_ = Line_end::none;
  std::size_t next_report_ = 0;
};

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_INPUT_TEXT_H
