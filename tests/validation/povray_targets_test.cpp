// Issue 8's targets for the trackers on the POV-Ray validation set (validation/povray_stats.hpp).
// Not met yet: label `targets`, run with `ctest -L targets`; povray_guard_test.cpp keeps today's level.

#include <gtest/gtest.h>

#include "validation/povray_stats.hpp"

namespace {

using platoon::test::detectedPct;
using platoon::test::povrayStats;

TEST(PovrayTargets, SphereTrackerMeetsTheTargets) {
  const auto st = povrayStats("sphere");
  EXPECT_GE(detectedPct(st), 95.0);
  EXPECT_LE(st.range_err_median_pct, 1.0);
  EXPECT_LE(st.range_err_max_pct, 3.0);
  EXPECT_LE(st.bearing_err_median_deg, 0.05);
  EXPECT_LE(st.bearing_err_max_deg, 0.2);
  EXPECT_EQ(st.gross_errors_in_view, 0u);
}

TEST(PovrayTargets, AprilTagTrackerMeetsTheTargets) {
  const auto st = povrayStats("apriltag");
  EXPECT_GE(detectedPct(st), 97.0);
  EXPECT_LE(st.range_err_median_pct, 0.4);
  EXPECT_LE(st.range_err_max_pct, 1.0);
  EXPECT_LE(st.bearing_err_median_deg, 0.03);
  EXPECT_LE(st.bearing_err_max_deg, 0.1);
  EXPECT_EQ(st.gross_errors_in_view, 0u);
}

}  // namespace
