// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Progress report of the proximity_graph command-line program: when standard error is a terminal,
// a run that takes longer than a second shows the current phase, its progress when known, and the
// elapsed time on one status line of standard error.

#ifndef PROXIMITY_GRAPH_TOOLS_PROGRESS_H
#define PROXIMITY_GRAPH_TOOLS_PROGRESS_H

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

namespace pg_cli {

class Progress
{
  using Clock = std::chrono::steady_clock;

public:
  // `enabled` is false with --quiet. The status line is drawn only when stderr is a terminal.
  Progress(const char* program, bool enabled)
    : program_(program), start_(Clock::now()),
      live_(enabled && ::isatty(STDERR_FILENO) == 1)
  {
    if(live_)
      ticker_ = std::thread([this] { run(); });
  }

  ~Progress() { stop(); }

  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void phase(const char* name)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    phase_ = name;
    fraction_.store(-1.0, std::memory_order_relaxed);
  }

  // Fraction of the current phase done, in [0,1]; negative when unknown.
  void fraction(double f) { fraction_.store(f, std::memory_order_relaxed); }

  // Prints a line on stderr without garbling the status line.
  void message(const std::string& text)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    clear_line();
    std::fprintf(stderr, "%s\n", text.c_str());
    std::fflush(stderr);
  }

  // Stops the status line; when it was shown, prints a one-line summary.
  void finish(const std::string& summary)
  {
    stop();
    if(shown_) {
      std::fprintf(stderr, "%s: %s in %.1f s\n", program_, summary.c_str(), elapsed());
      std::fflush(stderr);
    }
  }

  // Stops the status line and erases it.
  void stop()
  {
    if(!ticker_.joinable())
      return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    ticker_.join();
    std::lock_guard<std::mutex> lock(mutex_);
    clear_line();
  }

private:
  double elapsed() const
  {
    return std::chrono::duration<double>(Clock::now() - start_).count();
  }

  void clear_line()
  {
    if(line_drawn_) {
      std::fputs("\r\033[K", stderr);
      std::fflush(stderr);
      line_drawn_ = false;
    }
  }

  void run()
  {
    std::unique_lock<std::mutex> lock(mutex_);
    while(!done_) {
      wake_.wait_for(lock, std::chrono::milliseconds(150));
      if(done_)
        break;
      const double t = elapsed();
      if(t < 1.0)
        continue;
      const double f = fraction_.load(std::memory_order_relaxed);
      if(f >= 0.0)
        std::fprintf(stderr, "\r\033[K%s: %s %3d%%  %.1f s", program_, phase_.c_str(),
                     int(f * 100.0 + 0.5 > 100.0 ? 100.0 : f * 100.0), t);
      else
        std::fprintf(stderr, "\r\033[K%s: %s...  %.1f s", program_, phase_.c_str(), t);
      std::fflush(stderr);
      line_drawn_ = true;
      shown_ = true;
    }
  }

  const char* program_;
  Clock::time_point start_;
  bool live_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread ticker_;
  std::string phase_ = "starting";
  std::atomic<double> fraction_{-1.0};
  bool done_ = false;
  bool line_drawn_ = false;
  bool shown_ = false;
};

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_PROGRESS_H
