// The AprilTag tracker's accuracy targets on the POV-Ray validation set (validation/povray_stats.hpp),
// not met (docs/status.md: its worst bearing error): label `targets`, run with `ctest -L targets`;
// povray_guard_test.cpp holds the measured level, and the sphere's targets, which are met.

#include <gtest/gtest.h>

#include "validation/povray_stats.hpp"

namespace {

using platoon::test::expectWithin;
using platoon::test::povrayStats;

// detected >= 97 %, range error median / max <= 0.4 % / 1.0 %, bearing <= 0.03 / 0.1 deg, 0 wrong.
TEST(PovrayTargets, AprilTagTrackerMeetsTheTargets) {
  expectWithin(povrayStats("apriltag"), {97.0, 0.4, 1.0, 0.03, 0.1});
}

}  // namespace
