#include "platoon/io/output/output_dir.hpp"

#include <unistd.h>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "platoon/core/config_error.hpp"

namespace fs = std::filesystem;

namespace platoon {

void checkOutputDir(const std::string& dir, bool force) {
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (!fs::is_directory(dir, ec)) throw ConfigError("", "exists and is not a directory", dir);
    if (!fs::is_empty(dir, ec) && !force)
      throw ConfigError("", "output directory is not empty (use --force to replace its results)", dir);
    if (::access(dir.c_str(), W_OK | X_OK) != 0) throw ConfigError("", "output directory is not writable", dir);
    return;
  }
  fs::path ancestor = fs::absolute(dir, ec).parent_path();
  while (!fs::exists(ancestor, ec) && ancestor.has_parent_path() && ancestor != ancestor.parent_path())
    ancestor = ancestor.parent_path();
  if (!fs::is_directory(ancestor, ec) || ::access(ancestor.c_str(), W_OK | X_OK) != 0)
    throw ConfigError("", "cannot create output directory: " + ancestor.string() + " is not a writable directory", dir);
}

void checkOutputFile(const std::string& path, bool force) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw ConfigError("", "is a directory", path);
  if (fs::exists(path, ec) && !force) throw ConfigError("", "exists (use --force to replace it)", path);
  const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw ConfigError("", "directory does not exist", dir.string());
  if (::access(dir.c_str(), W_OK | X_OK) != 0) throw ConfigError("", "cannot write in this directory", dir.string());
}

void prepareOutputDir(const std::string& dir, bool force, const std::vector<std::string>& outputs) {
  checkOutputDir(dir, force);
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    if (force)
      for (const std::string& name : outputs) fs::remove_all(fs::path(dir) / name, ec);
    return;
  }
  fs::create_directories(dir, ec);
  if (ec) throw ConfigError("", "cannot create output directory: " + ec.message(), dir);
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), part_(path_ + ".part") {
  out_.open(part_, std::ios::out | std::ios::trunc | std::ios::binary);
  if (!out_)
    throw ConfigError("", "cannot open for writing (its temporary " + fs::path(part_).filename().string() + ")", path_);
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
