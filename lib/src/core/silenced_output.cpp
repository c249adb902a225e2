#include "platoon/core/silenced_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <mutex>
#include <streambuf>

namespace platoon {
namespace {

struct Discard : std::streambuf {
  int_type overflow(int_type c) override { return traits_type::not_eof(c); }
};

/// One standard stream's redirection, shared by every instance alive on it.
struct Redirection {
  int depth{0};  // instances alive
  Discard discard;
  std::streambuf* buffers[2]{nullptr, nullptr};  // the C++ streams' own buffers, put back at the end
  int saved{-1};                                 // the original descriptor, -1 if it could not be redirected
};

std::mutex g_mutex;
Redirection g_redirections[2];  // StdStream::out, StdStream::err

// What is already buffered belongs to the caller and goes out before the redirection;
// what the silenced call left in stdio's buffer is dropped with it.
void flushAll() {
  std::cout.flush();
  std::cerr.flush();
  std::clog.flush();
  std::fflush(stdout);
  std::fflush(stderr);
}

void cppStreams(StdStream s, std::ostream* (&streams)[2]) {
  streams[0] = s == StdStream::out ? &std::cout : &std::cerr;
  streams[1] = s == StdStream::out ? nullptr : &std::clog;
}

}  // namespace

SilencedOutput::SilencedOutput(StdStream stream) : stream_(stream) {
  const std::lock_guard<std::mutex> lock(g_mutex);
  Redirection& r = g_redirections[stream == StdStream::out ? 0 : 1];
  if (r.depth++ > 0) return;
  flushAll();
  std::ostream* streams[2];
  cppStreams(stream, streams);
  for (int i = 0; i < 2; ++i)
    if (streams[i]) r.buffers[i] = streams[i]->rdbuf(&r.discard);
  const int fd = stream == StdStream::out ? STDOUT_FILENO : STDERR_FILENO;
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null < 0) return;                       // the descriptor stays as it is
  r.saved = ::fcntl(fd, F_DUPFD_CLOEXEC, 0);  // a child started meanwhile must not inherit it
  if (r.saved >= 0 && ::dup2(null, fd) < 0) {
    ::close(r.saved);
    r.saved = -1;
  }
  ::close(null);
}

SilencedOutput::~SilencedOutput() {
  const std::lock_guard<std::mutex> lock(g_mutex);
  Redirection& r = g_redirections[stream_ == StdStream::out ? 0 : 1];
  if (--r.depth > 0) return;
  flushAll();
  std::ostream* streams[2];
  cppStreams(stream_, streams);
  for (int i = 0; i < 2; ++i)
    if (streams[i]) streams[i]->rdbuf(r.buffers[i]);
  if (r.saved < 0) return;
  const int fd = stream_ == StdStream::out ? STDOUT_FILENO : STDERR_FILENO;
  ::dup2(r.saved, fd);
  ::close(r.saved);
  r.saved = -1;
}

}  // namespace platoon
