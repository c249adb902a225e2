// The accuracy targets for the trackers on the POV-Ray validation set (validation/povray_stats.hpp),
// not all met (docs/status.md): label `targets`, run with `ctest -L targets`; povray_guard_test.cpp
// holds the measured level.

#include <gtest/gtest.h>

#include "validation/povray_stats.hpp"

namespace {

using platoon::test::expectWithin;
using platoon::test::povrayStats;

// detected >= 95 %, range error median / max <= 1 % / 3 %, bearing <= 0.05 / 0.2 deg, 0 wrong.
TEST(PovrayTargets, SphereTrackerMeetsTheTargets) { expectWithin(povrayStats("sphere"), {95.0, 1.0, 3.0, 0.05, 0.2}); }

// detected >= 97 %, range error median / max <= 0.4 % / 1.0 %, bearing <= 0.03 / 0.1 deg, 0 wrong.
TEST(PovrayTargets, AprilTagTrackerMeetsTheTargets) {
  expectWithin(povrayStats("apriltag"), {97.0, 0.4, 1.0, 0.03, 0.1});
}

}  // namespace
