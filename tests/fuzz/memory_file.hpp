#pragma once
// The fuzz input as a file the library's path-taking readers can open, without writing one: an
// anonymous in-memory file (memfd_create), reached through /proc/self/fd/N.

#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace platoon::fuzz {

class MemoryFile {
 public:
  MemoryFile() : fd_(::memfd_create("platoon-fuzz", MFD_CLOEXEC)) {
    if (fd_ < 0) std::abort();  // no input file, no fuzzing: fail loudly, not silently
    path_ = "/proc/self/fd/" + std::to_string(fd_);
  }
  ~MemoryFile() { ::close(fd_); }
  MemoryFile(const MemoryFile&) = delete;
  MemoryFile& operator=(const MemoryFile&) = delete;

  /// Replaces the file's content with `data`; returns the path to open.
  const std::string& assign(const std::uint8_t* data, std::size_t size) {
    if (::ftruncate(fd_, 0) != 0) std::abort();
    for (std::size_t done = 0; done < size;) {
      const ssize_t n = ::pwrite(fd_, data + done, size - done, static_cast<off_t>(done));
      if (n <= 0) std::abort();
      done += static_cast<std::size_t>(n);
    }
    return path_;
  }

 private:
  int fd_;
  std::string path_;
};

}  // namespace platoon::fuzz
