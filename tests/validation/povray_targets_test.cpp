// Issue 8's targets for the trackers on the POV-Ray validation set (data/validation/povray/), over
// the fully-in-view frames, each frame tracked on its own with sensor noise sigma = 2 (seed 1) added
// at load time. `platoon-accuracy --dataset data/validation/povray/sphere` (or apriltag) prints the
// same figures, with vpDetectorAprilTag's defaults side by side.

#include <gtest/gtest.h>

#include "platoon/sim/labelled_dataset.hpp"

namespace {

const std::string kSet = std::string(PLATOON_DATA_DIR) + "/validation/povray/";

platoon::AccuracyStats run(const std::string& marker) {
  const auto set = platoon::loadLabelledDataset(kSet + marker, "povray");
  return platoon::summarize(platoon::runOnDataset(set, platoon::DatasetDetector::platoon, platoon::TrackerOptions{}, 2.0, 1).samples);
}

double detectedPct(const platoon::AccuracyStats& st) {
  return 100.0 * static_cast<double>(st.valid_in_view) / static_cast<double>(st.in_view);
}

TEST(PovrayTargets, SphereTrackerMeetsTheTargets) {
  const auto st = run("sphere");
  EXPECT_GE(detectedPct(st), 95.0);
  EXPECT_LE(st.range_err_median_pct, 1.0);
  EXPECT_LE(st.range_err_max_pct, 3.0);
  EXPECT_LE(st.bearing_err_median_deg, 0.05);
  EXPECT_LE(st.bearing_err_max_deg, 0.2);
  EXPECT_EQ(st.gross_errors_in_view, 0u);
}

TEST(PovrayTargets, AprilTagTrackerMeetsTheTargets) {
  const auto st = run("apriltag");
  EXPECT_GE(detectedPct(st), 97.0);
  EXPECT_LE(st.range_err_median_pct, 0.4);
  EXPECT_LE(st.range_err_max_pct, 1.0);
  EXPECT_LE(st.bearing_err_median_deg, 0.03);
  EXPECT_LE(st.bearing_err_max_deg, 0.1);
  EXPECT_EQ(st.gross_errors_in_view, 0u);
}

}  // namespace
