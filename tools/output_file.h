// Copyright (c) 2026 The Proximity_graphs project.
// This file is part of Proximity_graphs; you can redistribute it and/or modify it under the terms of
// the GNU General Public License as published by the Free Software Foundation, either version 3 of the
// License, or (at your option) any later version.
//
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The one way the proximity_graph program writes a file named on its command line (-o FILE,
// --output-csv FILE). What it does depends on what FILE is (manual, section
// "Guarantees of the Program"):
//  - a new name, or an existing regular file: the output goes to a temporary file in the same
//    directory, renamed over FILE only once complete, so that FILE holds either its old content
//    or the whole new output. A replaced file keeps its mode (and its owner where the program may
//    set it); a symbolic link is followed and its target replaced, the link kept. A file with other
//    hard links, or one that is read-only, is refused: replacing it would break the links or
//    overrule the protection.
//  - anything else (a device, a FIFO) is written directly, as a shell redirection would; a name
//    of one of the program's own descriptors (/dev/stdout, /proc/self/fd/N) writes to that
//    descriptor.
// Every signal that ends the program by default (all but SIGKILL and SIGSTOP) removes the
// temporary file before the program ends; after SIGKILL a hidden ".NAME.tmp.XXXXXX" (or
// ".pg.XXXXXX") may stay behind, FILE itself untouched.

#ifndef PROXIMITY_GRAPH_TOOLS_OUTPUT_FILE_H
#define PROXIMITY_GRAPH_TOOLS_OUTPUT_FILE_H

#include "buffered_writer.h"
#include "cli_error.h"

#include <fcntl.h>
#include <limits.h>
#include <pthread.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

namespace pg_cli {

namespace internal {

constexpr std::size_t pending_path_capacity = PATH_MAX + 64;

// The temporary file to remove when a signal ends the program; a fixed buffer, since a signal
// handler may not allocate. Changed only with the signals below blocked in the main thread and
// `pending_mutex()` held, which makes the change atomic for both ways a signal is handled.
inline char* pending_temporary_path()
{
  static char path[pending_path_capacity] = {0};
  return path;
}

inline std::mutex& pending_mutex()
{
  static std::mutex m;
  return m;
}

// Signals sent to the process as a whole (kill, a terminal, a timer) whose default action ends
// it. The kernel delivers such a signal to any thread that does not block it, and the threads of
// the parallel algorithms are not ours to prepare; so they are blocked in every thread, from the
// start of main() on (threads inherit the mask), and one thread of the program's own receives
// them with sigwait(). The real-time signals are added at run time (their numbers are not
// constants).
inline std::vector<int> process_signals()
{
  std::vector<int> s = {SIGHUP, SIGINT, SIGQUIT, SIGUSR1, SIGUSR2, SIGALRM, SIGTERM, SIGXCPU, SIGVTALRM, SIGPROF};
#ifdef SIGSTKFLT
  s.push_back(SIGSTKFLT);
#endif
#ifdef SIGPOLL
  s.push_back(SIGPOLL);
#endif
#ifdef SIGPWR
  s.push_back(SIGPWR);
#endif
#ifdef SIGRTMIN
  for(int r = SIGRTMIN; r <= SIGRTMAX; ++r)
    s.push_back(r);
#endif
  return s;
}

// Signals raised in the thread that caused them: SIGPIPE and SIGXFSZ by a write (the main
// thread's), and the faults. They keep a handler, which runs in that thread.
inline const std::vector<int>& thread_signals()
{
  static const std::vector<int> s = {SIGPIPE, SIGXFSZ, SIGILL, SIGTRAP, SIGABRT, SIGBUS, SIGFPE, SIGSEGV, SIGSYS};
  return s;
}

inline bool has_default_action(int sig)
{
  struct sigaction old;
  return ::sigaction(sig, nullptr, &old) == 0 && (old.sa_flags & SA_SIGINFO) == 0 && old.sa_handler == SIG_DFL;
}

// Ends the process with `sig`'s default action, as if the signal had not been handled.
inline void die_of(int sig)
{
  ::signal(sig, SIG_DFL);
  sigset_t one;
  sigemptyset(&one);
  sigaddset(&one, sig);
  ::pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
  ::raise(sig);
  ::_exit(128 + sig);   // not reached for a signal whose default action ends the process
}

extern "C" inline void remove_pending_temporary(int sig)
{
  char* p = pending_temporary_path();
  if(p[0] != '\0')
    ::unlink(p);
  die_of(sig);
}

// Blocks, for its lifetime, the signals handled in the main thread and holds `pending_mutex()`,
// so that the pending path and the file it names change together for every handler.
class Pending_change
{
public:
  Pending_change()
  {
    sigset_t set;
    sigemptyset(&set);
    for(int s : thread_signals())
      sigaddset(&set, s);
    ::pthread_sigmask(SIG_BLOCK, &set, &saved_);
    pending_mutex().lock();
  }
  ~Pending_change()
  {
    pending_mutex().unlock();
    ::pthread_sigmask(SIG_SETMASK, &saved_, nullptr);
  }
  Pending_change(const Pending_change&) = delete;
  Pending_change& operator=(const Pending_change&) = delete;

private:
  sigset_t saved_;
};

} // namespace internal

/// Prepares the removal of an unfinished output file on every signal that ends the program by
/// default, except SIGKILL and SIGSTOP (which cannot be caught). Call it first in main(), before
/// any other thread exists. A signal that the program was started with ignored or handled is left
/// as it is (e.g. SIGHUP under nohup); the others end the program as they would without this, once
/// the temporary file is removed.
inline void start_output_cleanup_on_signals()
{
  static bool started = false;
  if(started)
    return;
  started = true;
  sigset_t set;
  sigemptyset(&set);
  bool any = false;
  for(int s : internal::process_signals())
    if(internal::has_default_action(s)) {
      sigaddset(&set, s);
      any = true;
    }
  if(any && ::pthread_sigmask(SIG_BLOCK, &set, nullptr) == 0) {
    try {
      std::thread([set] {
        for(;;) {
          int sig = 0;
          if(::sigwait(&set, &sig) != 0)
            continue;
          {
            std::lock_guard<std::mutex> lock(internal::pending_mutex());
            char* p = internal::pending_temporary_path();
            if(p[0] != '\0')
              ::unlink(p);
            internal::die_of(sig);   // with the lock held: no new temporary file from here on
          }
        }
      }).detach();
    } catch(const std::system_error&) {
      ::pthread_sigmask(SIG_UNBLOCK, &set, nullptr);   // no thread: the signals act as by default
    }
  }
  for(int s : internal::thread_signals()) {
    if(!internal::has_default_action(s))
      continue;   // keep what the parent set or a sanitizer installed
    struct sigaction sa;
    std::memset(&sa, 0, sizeof(sa));
    sa.sa_handler = internal::remove_pending_temporary;
    sigemptyset(&sa.sa_mask);
    ::sigaction(s, &sa, nullptr);
  }
}

namespace internal {

inline std::string directory_of(const std::string& path)
{
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

inline std::string base_name_of(const std::string& path)
{
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The descriptor of this process that `path` names (/dev/stdout, /dev/fd/N, /proc/self/fd/N,
// /proc/PID/fd/N with our PID), or -1. Writing there means writing to that descriptor at its
// position, as a redirection does, never replacing or truncating the file behind it.
inline int descriptor_named(const std::string& path)
{
  if(path == "/dev/stdin") return 0;
  if(path == "/dev/stdout") return 1;
  if(path == "/dev/stderr") return 2;
  const std::string own = "/proc/" + std::to_string(::getpid()) + "/fd/";
  for(const std::string prefix : {std::string("/dev/fd/"), std::string("/proc/self/fd/"), own}) {
    if(path.size() <= prefix.size() || path.compare(0, prefix.size(), prefix) != 0)
      continue;
    int fd = 0;
    for(std::size_t i = prefix.size(); i < path.size(); ++i) {
      if(path[i] < '0' || path[i] > '9' || fd > 1000000)
        return -1;
      fd = 10 * fd + (path[i] - '0');
    }
    return fd;
  }
  return -1;
}

// Where a chain of symbolic links ends, when it ends at a name that does not exist yet (a
// dangling link): the new file is created there. At most 40 links, as the kernel allows.
inline std::string follow_dangling_links(std::string path)
{
  for(int hops = 0; hops < 40; ++hops) {
    struct stat st;
    if(::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode))
      return path;
    std::vector<char> buffer(std::size_t(st.st_size > 0 ? st.st_size : PATH_MAX) + 1);
    const ssize_t n = ::readlink(path.c_str(), buffer.data(), buffer.size() - 1);
    if(n < 0)
      return path;
    const std::string link(buffer.data(), std::size_t(n));
    path = (!link.empty() && link[0] == '/') ? link : directory_of(path) + link;
  }
  throw Cli_error("cannot write to '" + path + "': " + std::strerror(ELOOP));
}

} // namespace internal

/// An output file named on the command line; see the top of this file for what happens to each
/// kind of target. Write to fd(), then commit(); destroying it uncommitted (an error, an
/// exception) removes the temporary file and leaves a replaced target as it was.
class Output_file
{
public:
  explicit Output_file(const std::string& target) : target_(target)
  {
    if(target_.empty())
      throw Cli_error("the output file name is empty");
    const int descriptor = internal::descriptor_named(target_);
    if(descriptor >= 0) {
      fd_ = ::fcntl(descriptor, F_DUPFD_CLOEXEC, 0);
      if(fd_ < 0)
        fail_with(errno);
      return;
    }
    struct stat st;
    if(::stat(target_.c_str(), &st) == 0) {
      if(S_ISDIR(st.st_mode))
        fail_with(EISDIR);
      if(!S_ISREG(st.st_mode)) {
        open_directly();
        return;
      }
      replace_regular_file(st);
      return;
    }
    if(errno != ENOENT)
      fail_with(errno);
    create_file(internal::follow_dangling_links(target_), nullptr);
  }

  ~Output_file() { discard(); }

  Output_file(const Output_file&) = delete;
  Output_file& operator=(const Output_file&) = delete;

  int fd() const { return fd_; }
  std::string name() const { return "'" + target_ + "'"; }

  // Completes the output: closes the file and, for a replaced or new file, renames it into place.
  void commit()
  {
    const int fd = fd_;
    fd_ = -1;
    if(::close(fd) != 0)
      fail_with(errno);
    if(temporary_.empty())
      return;
    internal::Pending_change change;
    if(::rename(temporary_.c_str(), final_path_.c_str()) != 0)
      fail_with(errno);
    internal::pending_temporary_path()[0] = '\0';
    temporary_.clear();
  }

  // Gives up the output: nothing of it stays behind in place of a file written through a rename.
  void discard()
  {
    if(fd_ >= 0) {
      ::close(fd_);
      fd_ = -1;
    }
    if(!temporary_.empty()) {
      internal::Pending_change change;
      ::unlink(temporary_.c_str());
      internal::pending_temporary_path()[0] = '\0';
      temporary_.clear();
    }
  }

private:
  [[noreturn]] void fail_with(int err, const std::string& why = std::string()) const
  {
    throw Cli_error("cannot write to '" + target_ + "': " + (why.empty() ? std::strerror(err) : why));
  }

  // Devices and FIFOs: the data goes straight there, as with a redirection.
  void open_directly()
  {
    fd_ = ::open(target_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if(fd_ < 0)
      fail_with(errno);
  }

  void replace_regular_file(const struct stat& st)
  {
    if(st.st_nlink > 1)
      fail_with(0, "it has " + std::to_string(st.st_nlink) +
                     " hard links, which replacing it would break (remove the other links, or write elsewhere)");
    if((st.st_mode & (S_IWUSR | S_IWGRP | S_IWOTH)) == 0 || ::access(target_.c_str(), W_OK) != 0)
      fail_with(0, "it is read-only");
    char real[PATH_MAX];
    if(::realpath(target_.c_str(), real) == nullptr)   // the file behind the links, replaced in its own directory
      fail_with(errno);
    create_file(real, &st);
  }

  // A temporary file beside `path`, with the mode (and owner) of `old` when it replaces a file, else
  // the usual mode of a new file.
  void create_file(const std::string& path, const struct stat* old)
  {
    final_path_ = path;
    const std::string dir = internal::directory_of(path);
    const std::string base = internal::base_name_of(path);
    const long name_max = ::pathconf(dir.empty() ? "." : dir.c_str(), _PC_NAME_MAX);
    std::string name = "." + base + ".tmp.XXXXXX";
    if(name_max > 0 && name.size() > std::size_t(name_max))
      name = ".pg.XXXXXX";   // the long form would not fit: a short name in the same directory
    std::string templ = dir + name;
    if(templ.size() + 1 > internal::pending_path_capacity)
      fail_with(ENAMETOOLONG);
    std::vector<char> buffer(templ.begin(), templ.end());
    buffer.push_back('\0');
    {
      internal::Pending_change change;
      fd_ = ::mkostemp(buffer.data(), O_CLOEXEC);
      if(fd_ < 0)
        fail_with(errno);
      temporary_.assign(buffer.data());
      std::strcpy(internal::pending_temporary_path(), temporary_.c_str());
    }
    if(old != nullptr) {
      // Only root may give a file away; a member of the file's group may keep the group. The mode
      // is kept in any case (after the owner, since changing the owner may clear set-id bits).
      if(::fchown(fd_, old->st_uid, old->st_gid) != 0) {
        const int group_only = ::fchown(fd_, uid_t(-1), old->st_gid);
        (void)group_only;
      }
      if(::fchmod(fd_, old->st_mode & 07777) != 0)
        fail_with(errno);
    } else {
      const mode_t mask = ::umask(0);
      ::umask(mask);
      ::fchmod(fd_, 0666 & ~mask);
    }
  }

  std::string target_;       // as given, for the messages
  std::string final_path_;   // where the temporary file is renamed to
  std::string temporary_;
  int fd_ = -1;
};

/// Writes what `write(Writer&)` makes to `path` through an Output_file, or to standard output
/// when `path` is empty or "-": the one output path of every command.
template <class Write>
void write_output(const std::string& path, const Write& write)
{
  std::unique_ptr<Output_file> file;
  if(!path.empty() && path != "-")
    file.reset(new Output_file(path));
  Writer w(file ? file->fd() : STDOUT_FILENO, file ? file->name() : std::string("standard output"));
  write(w);
  w.flush();
  if(file)
    file->commit();
}

} // namespace pg_cli

#endif // PROXIMITY_GRAPH_TOOLS_OUTPUT_FILE_H
