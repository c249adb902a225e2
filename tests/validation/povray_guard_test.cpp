// The measured level of the trackers on the POV-Ray validation set (validation/povray_stats.hpp), so that
// a regression fails: a bit above the figures of docs/perception.md "Independent validation" (every
// error bound under twice its figure), and never a wrong value (> 10 % off).
// The targets, not all met (docs/status.md), are in povray_targets_test.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "validation/povray_stats.hpp"

namespace {

using platoon::test::expectWithin;
using platoon::test::povrayStats;

// docs/perception.md: 100 % detected, range 0.10 / 1.31 %, bearing 0.040 / 0.83 deg, 0 wrong.
TEST(PovrayGuard, AprilTagTrackerKeepsItsLevel) { expectWithin(povrayStats("apriltag"), {98.0, 0.2, 1.6, 0.06, 1.5}); }

// docs/perception.md: 84.1 % detected, range 0.25 / 5.25 %, bearing 0.007 / 0.043 deg, 0 wrong.
TEST(PovrayGuard, SphereTrackerKeepsItsLevel) { expectWithin(povrayStats("sphere"), {84.0, 0.3, 5.5, 0.01, 0.06}); }

// Frame 0: a plate in shade, yawed 30 deg away, beside a bright door. On encoded values the
// detector's threshold puts the plate's grey border with the black square, so neither ViSP's
// detector (decimation 1, no blur) nor ours closes a quad; on log intensity ours does.
TEST(PovrayGuard, APlateInShadeBesideABrightDoorIsFound) {
  auto set = platoon::loadLabelledDataset(std::string(PLATOON_DATA_DIR) + "/validation/povray/apriltag", "povray");
  const auto frame = std::find_if(set.frames.begin(), set.frames.end(), [](const auto& f) {
    return std::filesystem::path(f.image_path).filename() == "frame_0000.png";
  });
  ASSERT_NE(frame, set.frames.end());
  ASSERT_TRUE(frame->fully_in_view);
  set.frames = {*frame};
  const auto visp = platoon::runOnDataset(set, platoon::DatasetDetector::visp_tag_defaults, {}, 2.0, 1);
  ASSERT_EQ(visp.samples.size(), 1u);
  EXPECT_EQ(visp.samples[0].measured.status, platoon::TrackStatus::not_found);
  const auto ours = platoon::runOnDataset(set, platoon::DatasetDetector::platoon, {}, 2.0, 1);
  ASSERT_EQ(ours.samples.size(), 1u);
  const auto& m = ours.samples[0].measured;
  ASSERT_TRUE(m.valid()) << platoon::toString(m.status);
  EXPECT_NEAR(m.range, frame->range_m, 0.004 * frame->range_m);       // measured 0.04 % off
  EXPECT_NEAR(m.bearing, frame->bearing_rad, platoon::deg2rad(0.1));  // measured 0.042 deg off
}

}  // namespace
