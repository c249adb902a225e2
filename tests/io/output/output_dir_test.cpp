#include "platoon/io/output/output_dir.hpp"

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "platoon/core/config_error.hpp"
#include "test_helpers.hpp"

namespace fs = std::filesystem;
using namespace platoon;

namespace {
struct TempDir {
  fs::path path = fs::temp_directory_path() / ("platoon-test-" + std::to_string(::getpid()) + "-" +
                                               ::testing::UnitTest::GetInstance()->current_test_info()->name());
  TempDir() { fs::remove_all(path); }
  ~TempDir() { fs::remove_all(path); }
};
void touch(const fs::path& p) { std::ofstream(p) << "x"; }
}  // namespace

TEST(OutputDir, CreatesMissingDirectories) {
  TempDir t;
  prepareOutputDir((t.path / "a" / "b").string(), false, {"log.csv"});
  EXPECT_TRUE(fs::is_directory(t.path / "a" / "b"));
}

TEST(OutputDir, RefusesANonEmptyDirectoryWithoutForce) {
  TempDir t;
  fs::create_directories(t.path);
  touch(t.path / "log.csv");
  EXPECT_THROW(prepareOutputDir(t.path.string(), false, {"log.csv"}), ConfigError);
  EXPECT_TRUE(fs::exists(t.path / "log.csv"));
}

TEST(OutputDir, ForceRemovesOnlyOurFiles) {
  TempDir t;
  fs::create_directories(t.path);
  touch(t.path / "log.csv");
  touch(t.path / "notes.txt");
  prepareOutputDir(t.path.string(), true, {"log.csv", "summary.json"});
  EXPECT_FALSE(fs::exists(t.path / "log.csv"));
  EXPECT_TRUE(fs::exists(t.path / "notes.txt"));
}

TEST(OutputDir, RefusesAFile) {
  TempDir t;
  fs::create_directories(t.path);
  touch(t.path / "f");
  EXPECT_THROW(prepareOutputDir((t.path / "f").string(), true, {}), ConfigError);
}

TEST(AtomicFile, AppearsOnlyOnCommit) {
  TempDir t;
  fs::create_directories(t.path);
  const fs::path p = t.path / "out.txt";
  {
    AtomicFile f(p.string());
    f.stream() << "hello";
    EXPECT_FALSE(fs::exists(p));
    f.commit();
  }
  EXPECT_TRUE(fs::exists(p));
  EXPECT_FALSE(fs::exists(p.string() + ".part"));
}

TEST(AtomicFile, AbandonedWriteLeavesNothing) {
  TempDir t;
  fs::create_directories(t.path);
  const fs::path p = t.path / "out.txt";
  {
    AtomicFile f(p.string());
    f.stream() << "half";
  }  // e.g. an exception unwound past it
  EXPECT_FALSE(fs::exists(p));
  EXPECT_FALSE(fs::exists(p.string() + ".part"));
}

TEST(AtomicFile, UnwritableLocationIsAConfigErrorNamingTheFile) {
  try {
    AtomicFile f("/nonexistent-dir/x.csv");
    ADD_FAILURE() << "opened";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent-dir/x.csv: cannot open for writing (its temporary x.csv.part)");
  }
}

TEST(OutputDir, CheckFindsWhatPrepareWouldRefuseAndChangesNothing) {
  TempDir t;
  checkOutputDir((t.path / "a" / "b").string(), false);
  EXPECT_FALSE(fs::exists(t.path));
  fs::create_directories(t.path);
  touch(t.path / "log.csv");
  EXPECT_THROW(checkOutputDir(t.path.string(), false), ConfigError);
  checkOutputDir(t.path.string(), true);
  EXPECT_TRUE(fs::exists(t.path / "log.csv"));
  try {
    checkOutputDir((t.path / "log.csv" / "sub").string(), false);
    ADD_FAILURE() << "a directory under a file";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), (t.path / "log.csv" / "sub").string() + ": cannot create output directory: " +
                                         (t.path / "log.csv").string() + " is not a writable directory");
  }
}

TEST(OutputDir, ForceReplacesOurDirectoriesToo) {
  TempDir t;
  fs::create_directories(t.path / "overlay");
  touch(t.path / "overlay" / "overlay-000000.png");
  prepareOutputDir(t.path.string(), true, {"overlay"});
  EXPECT_FALSE(fs::exists(t.path / "overlay"));
}

TEST(OutputDir, CheckOutputFileRefusesAnExistingFileUnlessForcedAndAMissingDirectory) {
  TempDir t;
  fs::create_directories(t.path);
  checkOutputFile((t.path / "camera.xml").string(), false);
  EXPECT_FALSE(fs::exists(t.path / "camera.xml"));
  touch(t.path / "camera.xml");
  EXPECT_THROW(checkOutputFile((t.path / "camera.xml").string(), false), ConfigError);
  checkOutputFile((t.path / "camera.xml").string(), true);
  EXPECT_THROW(checkOutputFile(t.path.string(), true), ConfigError);  // a directory
  EXPECT_THROW(checkOutputFile((t.path / "no" / "camera.xml").string(), true), ConfigError);
}
