// Today's level of the trackers on the POV-Ray validation set (validation/povray_stats.hpp), so that
// a regression fails: a bit above the README's figures, and never a wrong value (> 10 % off).
// Issue 8's own targets, not all met yet, are in povray_targets_test.cpp.

#include <gtest/gtest.h>

#include "validation/povray_stats.hpp"

namespace {

using platoon::test::detectedPct;
using platoon::test::povrayStats;

// README: 88.2 % detected, range 0.11 / 1.34 %, bearing 0.037 / 1.19 deg, 0 wrong.
TEST(PovrayGuard, AprilTagTrackerKeepsItsLevel) {
  const auto st = povrayStats("apriltag");
  EXPECT_GE(detectedPct(st), 85.0);
  EXPECT_LE(st.range_err_median_pct, 0.2);
  EXPECT_LE(st.range_err_max_pct, 1.6);
  EXPECT_LE(st.bearing_err_median_deg, 0.05);
  EXPECT_LE(st.bearing_err_max_deg, 1.5);
  EXPECT_EQ(st.gross_errors_in_view, 0u);
}

// README: 84.1 % detected, range 0.42 / 5.43 %, bearing 0.007 / 0.170 deg, 0 wrong.
TEST(PovrayGuard, SphereTrackerKeepsItsLevel) {
  const auto st = povrayStats("sphere");
  EXPECT_GE(detectedPct(st), 80.0);
  EXPECT_LE(st.range_err_median_pct, 0.6);
  EXPECT_LE(st.range_err_max_pct, 6.0);
  EXPECT_LE(st.bearing_err_median_deg, 0.02);
  EXPECT_LE(st.bearing_err_max_deg, 0.25);
  EXPECT_EQ(st.gross_errors_in_view, 0u);
}

}  // namespace
