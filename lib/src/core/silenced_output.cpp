#include "platoon/core/silenced_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace platoon {
namespace {

// What is already buffered belongs to the caller and goes out before the redirection;
// what the silenced call left in stdio's buffer is dropped with it.
void flushAll() {
  std::cout.flush();
  std::cerr.flush();
  std::clog.flush();
  std::fflush(stdout);
  std::fflush(stderr);
}

}  // namespace

SilencedOutput::SilencedOutput(StdStream stream) : fd_(stream == StdStream::out ? STDOUT_FILENO : STDERR_FILENO) {
  flushAll();
  streams_[0] = stream == StdStream::out ? &std::cout : &std::cerr;
  streams_[1] = stream == StdStream::out ? nullptr : &std::clog;
  for (int i = 0; i < 2; ++i)
    if (streams_[i]) buffers_[i] = streams_[i]->rdbuf(&discard_);
  const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null < 0) return;  // the descriptor stays as it is
  saved_ = ::dup(fd_);
  if (saved_ >= 0 && ::dup2(null, fd_) < 0) {
    ::close(saved_);
    saved_ = -1;
  }
  ::close(null);
}

SilencedOutput::~SilencedOutput() {
  flushAll();
  for (int i = 0; i < 2; ++i)
    if (streams_[i]) streams_[i]->rdbuf(buffers_[i]);
  if (saved_ < 0) return;
  ::dup2(saved_, fd_);
  ::close(saved_);
}

}  // namespace platoon
