#pragma once
// A fresh directory under the system temp dir for one test, removed with everything in it when the
// guard goes out of scope (also when an ASSERT returns early or the test throws). keep() leaves it
// in place for a failed test worth inspecting.

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <string>

namespace platoon::test {

class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("platoon-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    if (!keep_) std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  void keep() { keep_ = true; }

 private:
  std::filesystem::path path_;
  bool keep_{false};
};

}  // namespace platoon::test
