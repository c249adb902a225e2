// The measured level of the trackers on the POV-Ray validation set (validation/povray_stats.hpp), so that
// a regression fails: a bit above the figures of docs/perception.md "Independent validation" (every
// error bound under twice its figure), and never a wrong value (> 10 % off).
// The targets, not all met (docs/status.md), are in povray_targets_test.cpp.

#include <gtest/gtest.h>

#include "validation/povray_stats.hpp"

namespace {

using platoon::test::expectWithin;
using platoon::test::povrayStats;

// docs/perception.md: 89.2 % detected, range 0.10 / 1.31 %, bearing 0.036 / 0.83 deg, 0 wrong.
TEST(PovrayGuard, AprilTagTrackerKeepsItsLevel) { expectWithin(povrayStats("apriltag"), {85.0, 0.2, 1.6, 0.05, 1.5}); }

// docs/perception.md: 84.1 % detected, range 0.25 / 5.25 %, bearing 0.007 / 0.043 deg, 0 wrong.
TEST(PovrayGuard, SphereTrackerKeepsItsLevel) { expectWithin(povrayStats("sphere"), {84.0, 0.3, 5.5, 0.01, 0.06}); }

}  // namespace
