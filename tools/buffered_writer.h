// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The buffered writer on a file descriptor through which the proximity_graph program writes all
// its output: numbers in their shortest exact form, write errors as Cli_error.

#ifndef PROXIMITY_GRAPH_TOOLS_BUFFERED_WRITER_H
#define PROXIMITY_GRAPH_TOOLS_BUFFERED_WRITER_H

#include "cli_error.h"

#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pg_cli {

class Writer
{
public:
  Writer(int fd, std::string name) : fd_(fd), name_(std::move(name)) { buffer_.resize(1u << 20); }
  ~Writer() = default;
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  Writer& operator<<(std::string_view s)
  {
    if(s.size() > buffer_.size() - used_) {
      flush();
      if(s.size() > buffer_.size()) {
        write_all(s.data(), s.size());
        return *this;
      }
    }
    std::memcpy(&buffer_[used_], s.data(), s.size());
    used_ += s.size();
    return *this;
  }

  Writer& operator<<(char c)
  {
    if(used_ == buffer_.size())
      flush();
    buffer_[used_++] = c;
    return *this;
  }

  Writer& operator<<(std::size_t v)
  {
    reserve(24);
    auto r = std::to_chars(&buffer_[used_], &buffer_[used_] + 24, v);
    used_ = std::size_t(r.ptr - buffer_.data());
    return *this;
  }

  Writer& operator<<(int v)
  {
    reserve(24);
    auto r = std::to_chars(&buffer_[used_], &buffer_[used_] + 24, v);
    used_ = std::size_t(r.ptr - buffer_.data());
    return *this;
  }

  // Shortest representation that reads back as the same double.
  Writer& operator<<(double v)
  {
    reserve(32);
    if(v == 0.0) v = 0.0;   // no "-0"
    auto r = std::to_chars(&buffer_[used_], &buffer_[used_] + 32, v);
    used_ = std::size_t(r.ptr - buffer_.data());
    return *this;
  }

  // Fixed notation with `digits` digits after the point (SVG coordinates).
  void fixed(double v, int digits)
  {
    reserve(64);
    if(std::fabs(v) < 0.5 * std::pow(10.0, -digits)) v = 0.0;
    auto r = std::to_chars(&buffer_[used_], &buffer_[used_] + 64, v, std::chars_format::fixed, digits);
    if(r.ec != std::errc()) {
      *this << v;
      return;
    }
    char* b = &buffer_[used_];
    char* e = r.ptr;
    if(digits > 0) {   // trim trailing zeros: 12.50 -> 12.5, 3.00 -> 3
      while(e > b && e[-1] == '0') --e;
      if(e > b && e[-1] == '.') --e;
    }
    used_ = std::size_t(e - buffer_.data());
  }

  void flush()
  {
    if(used_ > 0)
      write_all(buffer_.data(), used_);
    used_ = 0;
  }

private:
  void reserve(std::size_t n)
  {
    if(buffer_.size() - used_ < n)
      flush();
  }

  void write_all(const char* data, std::size_t size)
  {
    while(size > 0) {
      ssize_t w = ::write(fd_, data, size);
      if(w < 0) {
        if(errno == EINTR)
          continue;
        throw Cli_error("cannot write to " + name_ + ": " + std::strerror(errno));
      }
      data += w;
      size -= std::size_t(w);
    }
  }

  int fd_;
  std::string name_;
  std::vector<char> buffer_;
  std::size_t used_ = 0;
};

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_BUFFERED_WRITER_H
