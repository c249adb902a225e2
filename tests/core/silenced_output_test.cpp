#include "platoon/core/silenced_output.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "temp_dir.hpp"

namespace {

using platoon::SilencedOutput;
using platoon::StdStream;

/// Points the stdout descriptor at a file for the test's lifetime, so what reaches it can be read.
class CapturedStdout {
 public:
  explicit CapturedStdout(const std::string& path) : path_(path) {
    std::fflush(stdout);
    saved_ = ::dup(STDOUT_FILENO);
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    ::dup2(fd, STDOUT_FILENO);
    ::close(fd);
  }
  ~CapturedStdout() { restore(); }
  std::string text() {
    restore();
    std::ifstream in(path_);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stdout);
    ::dup2(saved_, STDOUT_FILENO);
    ::close(saved_);
    saved_ = -1;
  }
  std::string path_;
  int saved_{-1};
};

void writeFd(const char* s) { ASSERT_GT(::write(STDOUT_FILENO, s, std::char_traits<char>::length(s)), 0); }

bool isCloexec(int fd) { return (::fcntl(fd, F_GETFD) & FD_CLOEXEC) != 0; }

std::set<int> openDescriptors() {
  std::set<int> fds;
  for (int fd = 0; fd < 256; ++fd)
    if (::fcntl(fd, F_GETFD) != -1) fds.insert(fd);
  return fds;
}

TEST(SilencedOutput, RestoresTheCallersStreamBuffer) {
  std::stringstream mine;
  std::streambuf* const original = std::cout.rdbuf(mine.rdbuf());
  {
    const SilencedOutput quiet(StdStream::out);
    std::cout << "hidden";
    EXPECT_NE(std::cout.rdbuf(), mine.rdbuf());
  }
  EXPECT_EQ(std::cout.rdbuf(), mine.rdbuf());
  std::cout << "shown";
  std::cout.rdbuf(original);
  EXPECT_EQ(mine.str(), "shown");
}

TEST(SilencedOutput, SilencesTheDescriptorAndNests) {
  const platoon::test::TempDir dir("silenced");
  CapturedStdout cap((dir / "out.txt").string());
  writeFd("a");
  {
    const SilencedOutput outer(StdStream::out);
    writeFd("b");
    {
      const SilencedOutput inner(StdStream::out);
      writeFd("c");
      std::printf("d");
    }
    writeFd("e");  // the outer one still silences
    std::cout << "f";
  }
  writeFd("g");
  EXPECT_EQ(cap.text(), "ag");
}

// Instances on two threads need not end in the reverse order they began: the stream must stay
// silent until the last one ends, and must not be left silenced afterwards.
TEST(SilencedOutput, OverlappingInstancesEndingOutOfOrder) {
  const platoon::test::TempDir dir("silenced");
  CapturedStdout cap((dir / "out.txt").string());
  std::optional<SilencedOutput> first(std::in_place, StdStream::out), second(std::in_place, StdStream::out);
  writeFd("a");
  first.reset();
  writeFd("b");
  second.reset();
  writeFd("c");
  EXPECT_EQ(cap.text(), "c");
}

TEST(SilencedOutput, RestoresWhenAnExceptionLeavesTheScope) {
  const platoon::test::TempDir dir("silenced");
  CapturedStdout cap((dir / "out.txt").string());
  std::streambuf* const before = std::cout.rdbuf();
  try {
    const SilencedOutput quiet(StdStream::out);
    writeFd("x");
    throw std::runtime_error("from the silenced call");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(std::cout.rdbuf(), before);
  writeFd("y");
  EXPECT_EQ(cap.text(), "y");
}

TEST(SilencedOutput, KeepsNoInheritableDescriptorAndLeaksNone) {
  const std::set<int> before = openDescriptors();
  {
    const SilencedOutput quiet(StdStream::err);
    std::cerr << "hidden";
    std::clog << "hidden";
    // The saved original must not reach a child process started meanwhile.
    int added = 0;
    for (int fd : openDescriptors())
      if (!before.count(fd)) {
        ++added;
        EXPECT_TRUE(isCloexec(fd)) << "descriptor " << fd;
      }
    EXPECT_EQ(added, 1);
  }
  EXPECT_EQ(openDescriptors(), before);
}

}  // namespace
