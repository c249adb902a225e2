#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "platoon/core/config_error.hpp"
#include "platoon/io/runners/labelled_dataset.hpp"

namespace {

namespace fs = std::filesystem;

const char* kHeader =
    "file,marker,range_m,bearing_rad,camera_forward_m,camera_height_m,marker_forward_m,marker_height_m,"
    "sphere_radius_m,tag_family,tag_size_m,tag_id,marker_yaw_rad,fully_in_view\n";

class LabelledDatasetFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("platoon_dataset_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
    fs::copy_file(fs::path(PLATOON_DATA_DIR) / "validation/povray/sphere/camera.xml", dir_ / "camera.xml",
                  fs::copy_options::overwrite_existing);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void writeCsv(const std::string& text) { std::ofstream(dir_ / "ground_truth.csv") << text; }
  std::string error() {
    try {
      platoon::loadLabelledDataset(dir_.string(), "povray");
    } catch (const platoon::ConfigError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(LabelledDatasetFiles, ReadsEveryColumnByName) {
  // Columns in another order than the generator's, and one it does not know.
  writeCsv(
      "tag_id,extra,file,marker,range_m,bearing_rad,camera_forward_m,camera_height_m,marker_forward_m,"
      "marker_height_m,sphere_radius_m,tag_family,tag_size_m,marker_yaw_rad,fully_in_view\n"
      "7,x,a.png,apriltag,1.25,-0.5,0.1,0.3,-0.26,0.25,0.05,36h11,0.16,0.2,1\n\n"
      "0,y,b.png,sphere,0.8,0.25,0.12,0.3,0,0.45,0.04,36h11,0.16,0,0\n");
  const auto set = platoon::loadLabelledDataset(dir_.string(), "povray");
  EXPECT_EQ(set.camera.width, 640u);
  EXPECT_DOUBLE_EQ(set.camera.cam.get_v0(), 239.5);
  ASSERT_EQ(set.frames.size(), 2u);
  const auto& a = set.frames[0];
  EXPECT_EQ(a.image_path, (dir_ / "a.png").string());
  EXPECT_EQ(a.marker.type, platoon::MarkerType::apriltag);
  EXPECT_EQ(a.tag_id, 7);
  EXPECT_DOUBLE_EQ(a.range_m, 1.25);
  EXPECT_DOUBLE_EQ(a.bearing_rad, -0.5);
  EXPECT_DOUBLE_EQ(a.yaw_rad, 0.2);
  EXPECT_DOUBLE_EQ(a.camera_mount.forward_m, 0.1);
  EXPECT_DOUBLE_EQ(a.marker.forward_m, -0.26);
  EXPECT_DOUBLE_EQ(a.marker.tag_size_m, 0.16);
  EXPECT_TRUE(a.fully_in_view);
  EXPECT_EQ(set.frames[1].marker.type, platoon::MarkerType::sphere);
  EXPECT_DOUBLE_EQ(set.frames[1].marker.sphere_radius_m, 0.04);
  EXPECT_FALSE(set.frames[1].fully_in_view);
}

TEST_F(LabelledDatasetFiles, BadInputIsOneLineNamingFileLineAndColumn) {
  const std::string csv = (dir_ / "ground_truth.csv").string();
  // One good row, then the row under test (line 3).
  const std::string good = "a.png,sphere,1.0,0,0,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n";
  auto expect = [&](const std::string& row, const std::string& message) {
    writeCsv(std::string(kHeader) + good + row);
    EXPECT_EQ(error(), csv + ": " + message) << row;
  };
  expect("a.png,sphere,1.0,abc,0,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n", "line 3, bearing_rad: not a number: 'abc'");
  expect("a.png,cube,1.0,0,0,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n",
         "line 3, marker: unknown marker 'cube' (sphere, apriltag)");
  expect("a.png,sphere,0,0,0,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n", "line 3, range_m: must be > 0 (got 0)");
  expect("a.png,sphere,-1.5,0,0,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n", "line 3, range_m: must be > 0 (got -1.5)");
  expect("a.png,sphere,1.0,0,0,0.3,0,0.45,-0.05,36h11,0.16,0,0,1\n",
         "line 3, sphere_radius_m: must be > 0 (got -0.05)");
  expect("a.png,apriltag,1.0,0,0,0.3,0,0.45,0.05,36h11,0,0,0,1\n", "line 3, tag_size_m: must be > 0 (got 0)");
  expect("a.png,apriltag,1.0,0,0,0.3,0,0.45,0.05,36h11,0.16,-1,0,1\n",
         "line 3, tag_id: not a non-negative integer: '-1'");
  expect("a.png,apriltag,1.0,0,0,0.3,0,0.45,0.05,36h11,0.16,1.5,0,1\n",
         "line 3, tag_id: not a non-negative integer: '1.5'");
  expect("a.png,apriltag,1.0,0,0,0.3\n", "line 3, marker_yaw_rad: missing value");
  writeCsv("file,marker\na.png,sphere\n");
  EXPECT_EQ(error(), csv + ": range_m: column missing from the header");
  fs::remove(dir_ / "ground_truth.csv");
  EXPECT_EQ(error(), csv + ": cannot open");
}

TEST_F(LabelledDatasetFiles, TheFilesOnlyCameraIsUsedWhateverItsName) {
  writeCsv(std::string(kHeader) + "a.png,sphere,1.0,0,0,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n");
  EXPECT_DOUBLE_EQ(platoon::loadLabelledDataset(dir_.string(), "").camera.cam.get_px(), 320.0);
  EXPECT_THROW(platoon::loadLabelledDataset(dir_.string(), "Camera"), platoon::ConfigError);
}

TEST_F(LabelledDatasetFiles, AnUnreadableImageIsAConfigError) {
  writeCsv(std::string(kHeader) + "missing.png,apriltag,1.0,0,0,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n");
  const auto set = platoon::loadLabelledDataset(dir_.string(), "povray");
  EXPECT_THROW(platoon::runOnDataset(set, platoon::DatasetDetector::platoon, {}, 2.0, 1), platoon::ConfigError);
  EXPECT_THROW(platoon::runOnDataset(set, platoon::DatasetDetector::visp_tag_defaults, {}, 2.0, 1),
               platoon::ConfigError);
}

// The vpDetectorAprilTag baseline runs on the AprilTag frames and skips the others (their images
// are not even read), keeping the index of each frame it ran on.
TEST_F(LabelledDatasetFiles, TheViSPBaselineSkipsSphereFrames) {
  fs::copy_file(fs::path(PLATOON_DATA_DIR) / "validation/povray/apriltag/frame_0001.png", dir_ / "tag.png");
  writeCsv(std::string(kHeader) + "nowhere.png,sphere,1.0,0,0,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n" +
           "tag.png,apriltag,1.0,0,0,0.3,0,0.45,0.05,36h11,0.16,0,0,1\n");
  const auto set = platoon::loadLabelledDataset(dir_.string(), "povray");
  const auto run = platoon::runOnDataset(set, platoon::DatasetDetector::visp_tag_defaults, {}, 0.0, 1);
  ASSERT_EQ(run.frame.size(), 1u);
  EXPECT_EQ(run.frame[0], 1u);
  EXPECT_EQ(run.samples.size(), 1u);
}

}  // namespace
