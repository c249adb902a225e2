#pragma once
// Output files are never silently overwritten and never left half-written:
//   - checkOutputDir finds, without touching anything, whether prepareOutputDir would refuse: a run
//     with several outputs checks them all before it prepares any;
//   - prepareOutputDir refuses a directory that already holds files, unless `force`, in which case it
//     removes only the files (and directories) this run will write (a user's other files stay);
//   - AtomicFile writes to "<name>.part" and renames on commit(); if the run fails before that,
//     the destructor removes the partial file.

#include <fstream>
#include <string>
#include <vector>

namespace platoon {

/// @throws ConfigError if `dir` exists and is not empty (unless force), is not a directory, or
/// cannot be created (its nearest existing ancestor is not a writable directory). Changes nothing.
void checkOutputDir(const std::string& dir, bool force);

/// @throws ConfigError if the file `path` is a directory, exists (unless force), or its directory
/// does not exist or is not writable. Changes nothing.
void checkOutputFile(const std::string& path, bool force);

/// checkOutputDir, then creates `dir` (and parents) or, with force, removes `outputs` from it.
void prepareOutputDir(const std::string& dir, bool force, const std::vector<std::string>& outputs);

class AtomicFile {
 public:
  /// @throws ConfigError if the temporary file cannot be opened.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ofstream& stream() { return out_; }
  /// Flushes, checks the stream, renames into place. @throws ConfigError on a write error.
  void commit();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string part_;
  std::ofstream out_;
  bool committed_{false};
};

/// Writes a whole text file atomically.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace platoon
