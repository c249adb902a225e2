#include "platoon/io/output_dir.hpp"

#include <cstdio>
#include <filesystem>
#include <system_error>

#include "platoon/core/config_error.hpp"

namespace fs = std::filesystem;

namespace platoon {

void prepareOutputDir(const std::string& dir, bool force, const std::vector<std::string>& outputs) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw ConfigError("", "exists and is not a directory", dir);
    if (!fs::is_empty(dir, ec)) {
      if (!force) throw ConfigError("", "output directory is not empty (use --force to replace its results)", dir);
      for (const std::string& name : outputs) fs::remove(fs::path(dir) / name, ec);
    }
    return;
  }
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError("", "cannot create output directory: " + ec.message(), dir);
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), part_(path_ + ".part") {
  out_.open(part_, std::ios::out | std::ios::trunc);
  if (!out_) throw ConfigError("", "cannot open for writing", part_);
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::remove(part_.c_str());
}

void AtomicFile::commit() {
  out_.flush();
  if (!out_) throw ConfigError("", "write error", part_);
  out_.close();
  std::error_code ec;
  fs::rename(part_, path_, ec);
  if (ec) throw ConfigError("", "cannot rename into place: " + ec.message(), path_);
  committed_ = true;
}

void writeTextFile(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

}  // namespace platoon
