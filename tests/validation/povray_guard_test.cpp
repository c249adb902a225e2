// The measured level of the trackers on the POV-Ray validation set (validation/povray_stats.hpp), so that
// a regression fails: a bit above the figures of docs/perception.md "Independent validation" (every
// error bound at most twice its figure), and never a wrong value (> 10 % off).
// The targets, not all met (docs/status.md), are in povray_targets_test.cpp.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "validation/povray_stats.hpp"

namespace {

using platoon::test::expectWithin;
using platoon::test::povrayStats;

// 100 % detected, range 0.05 / 0.29 %, bearing 0.014 / 0.31 deg, 0 wrong (the bearing error is the
// plate's yaw error through the 0.262 m from the plate to the predecessor's reference point).
TEST(PovrayGuard, AprilTagTrackerKeepsItsLevel) {
  expectWithin(povrayStats("apriltag"), {98.0, 0.1, 0.48, 0.025, 0.6});
}

// docs/perception.md: 95.5 % detected (42 of 44), range 0.19 / 1.70 %, bearing 0.006 / 0.024 deg,
// 0 wrong. Issue 8's targets are met: >= 95 % (no frame to spare), range <= 1 % / 3 %, and the
// bearing held at twice its figures (the target is 0.05 / 0.2 deg).
TEST(PovrayGuard, SphereTrackerMeetsTheTargets) {
  expectWithin(povrayStats("sphere"), {95.0, 0.38, 3.0, 0.012, 0.048});
}

// One frame of a set, alone.
platoon::LabelledDataset oneFrame(const std::string& marker, const std::string& file) {
  auto set = platoon::loadLabelledDataset(std::string(PLATOON_DATA_DIR) + "/validation/povray/" + marker, "povray");
  const auto frame = std::find_if(set.frames.begin(), set.frames.end(), [&](const auto& f) {
    return std::filesystem::path(f.image_path).filename() == file;
  });
  EXPECT_NE(frame, set.frames.end()) << file;
  if (frame != set.frames.end()) set.frames = {*frame};
  return set;
}

// What `detector` measures on the one frame of `set` (oneFrame) in noise draw `seed` of sigma
// `noise` [grey levels].
platoon::MarkerMeasurement measuredAlone(const platoon::LabelledDataset& set, unsigned seed,
                                         platoon::DatasetDetector detector = platoon::DatasetDetector::platoon,
                                         double noise = 2.0) {
  const auto run = platoon::runOnDataset(set, detector, {}, noise, seed);
  EXPECT_EQ(run.samples.size(), 1u);
  return run.samples.empty() ? platoon::MarkerMeasurement{} : run.samples[0].measured;
}

// How many of six noise draws measure the one frame `file` of the sphere set, each within `range_pct`
// of its range and 0.05 deg of its bearing. (The frame alone is frame 0 of its set: its draws are
// seed_seq{seed, 0}, not the whole set's draws of that frame.)
int sphereDrawsMeasured(const std::string& file, double range_pct) {
  const auto set = oneFrame("sphere", file);
  EXPECT_EQ(set.frames.size(), 1u);
  if (set.frames.size() != 1u) return 0;
  const auto& truth = set.frames[0];
  EXPECT_TRUE(truth.fully_in_view);
  int valid = 0;
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const auto m = measuredAlone(set, seed);
    if (!m.valid()) continue;
    ++valid;
    EXPECT_NEAR(m.range, truth.range_m, 0.01 * range_pct * truth.range_m) << file << ", seed " << seed;
    EXPECT_NEAR(m.bearing, truth.bearing_rad, platoon::deg2rad(0.05)) << file << ", seed " << seed;
  }
  return valid;
}

// Frame 39: a sphere before a painting of about its own brightness, whose texture runs up to the
// limb. Where the background is textured the limb is located at the gradient's peak (coverageEdge),
// not by coverage, which takes the texture for the sphere: then 1 of these 6 noise draws gives a
// value, 12.5 % long. Measured: 6 of 6, the worst 1.46 % and 0.031 deg off (1.1 % and 0.01 deg on the
// depth-3 frames), near the 1.5 % bound: a change that moves this limb is to be looked at.
TEST(PovrayGuard, ASphereBeforeAPaintingIsMeasured) { EXPECT_GE(sphereDrawsMeasured("frame_0039.png", 1.5), 5); }

// Frame 43: a sphere at range 0.59 m, 35 deg off the optical axis, its image an ellipse of semi-axes
// 47 and 39 px, its top before a wall of its own brightness. Its box response is weak, and a circle
// of radial gradient misses its outline by up to 4 px: the gradient outlines searched are the camera
// model's ellipses, stretched by 1 / cos(theta) away from the principal point, and the outline found
// is the prior of the sphere's edge search (gradientOutlines). Measured: 6 of 6 draws, within
// 0.13 %; with circles, without the prior, or without the test of a smooth inside (kSmoothInside:
// then the painting's texture fills the list of outlines), 2 of 6 each: those of the box
// response's blob.
TEST(PovrayGuard, ANearSphereFarOffAxisIsFoundByItsEllipse) {
  EXPECT_EQ(sphereDrawsMeasured("frame_0043.png", 0.5), 6);
}

// Frame 29: a grey sphere 0.97 m away before a grey wall and a painting, two lights giving it a
// sharp terminator, which is the strongest edge of many rays; its limb before the wall is weak.
// Counting those rays as a D shape's (raysInside: 19-24 of them, for a bound of 21) refused it in
// 5 of these 6 draws; they count only where the ray shows no step at the fitted outline.
// Measured: 6 of 6, the worst 0.50 % and 0.015 deg off.
TEST(PovrayGuard, ASphereWithASharpTerminatorIsMeasured) { EXPECT_EQ(sphereDrawsMeasured("frame_0029.png", 1.0), 6); }

// The one frame `file` of the AprilTag set, measured in noise draws first_seed..6 (draw 0: no
// noise), each valid and within `range_frac` of its range and `bearing_deg` of its bearing.
void expectPlateDrawsWithin(const std::string& file, unsigned first_seed, double range_frac, double bearing_deg) {
  const auto set = oneFrame("apriltag", file);
  ASSERT_EQ(set.frames.size(), 1u);
  const auto& truth = set.frames[0];
  ASSERT_TRUE(truth.fully_in_view);
  for (unsigned seed = first_seed; seed <= 6; ++seed) {
    const auto m = measuredAlone(set, seed, platoon::DatasetDetector::platoon, seed == 0 ? 0.0 : 2.0);
    ASSERT_TRUE(m.valid()) << file << ", seed " << seed << ": " << platoon::toString(m.status);
    EXPECT_NEAR(m.range, truth.range_m, range_frac * truth.range_m) << file << ", seed " << seed;
    EXPECT_NEAR(m.bearing, truth.bearing_rad, platoon::deg2rad(bearing_deg)) << file << ", seed " << seed;
  }
}

// Frame 61: a plate 0.73 m away, nearly facing the camera. In some noise draws the edge model moves
// a corner onto another edge; refined corners that no longer fit a square's image are refused
// (kMaxRefinedResidual); without that check 2 of these 6 draws read 0.8 and 4.7 deg off, one of
// them 7.3 % short. Measured: within 0.06 % and 0.04 deg.
TEST(PovrayGuard, ARefinedCornerOffItsEdgeIsRefused) { expectPlateDrawsWithin("frame_0061.png", 1, 0.002, 0.2); }

// Frame 0: a plate in shade, yawed 30 deg away, beside a bright door. On encoded values the
// detector's threshold puts the plate's grey border with the black square, so neither ViSP's
// detector (decimation 1, no blur) nor ours closes a quad; on log intensity ours does.
TEST(PovrayGuard, APlateInShadeBesideABrightDoorIsFound) {
  const auto set = oneFrame("apriltag", "frame_0000.png");
  ASSERT_EQ(set.frames.size(), 1u);
  const auto frame = set.frames.begin();
  ASSERT_TRUE(frame->fully_in_view);
  EXPECT_EQ(measuredAlone(set, 1, platoon::DatasetDetector::visp_tag_defaults).status, platoon::TrackStatus::not_found);
  const auto m = measuredAlone(set, 1);
  ASSERT_TRUE(m.valid()) << platoon::toString(m.status);
  EXPECT_NEAR(m.range, frame->range_m, 0.004 * frame->range_m);       // measured 0.10 % off
  EXPECT_NEAR(m.bearing, frame->bearing_rad, platoon::deg2rad(0.1));  // measured 0.028 deg off
}

// Frame 78: a plate 1.87 m away, yawed 13 deg, 28 px wide, a robot further ahead beside it. A free
// 6-DoF pose reads its range 0.27 % short; the level plate (X, Y, Z, yaw) 0.03 % short.
TEST(PovrayGuard, AFarYawedPlateIsMeasuredAsALevelPlate) {
  const auto set = oneFrame("apriltag", "frame_0078.png");
  ASSERT_EQ(set.frames.size(), 1u);
  ASSERT_TRUE(set.frames[0].fully_in_view);
  const auto m = measuredAlone(set, 1);
  ASSERT_TRUE(m.valid()) << platoon::toString(m.status);
  EXPECT_NEAR(m.range, set.frames[0].range_m, 0.0015 * set.frames[0].range_m);
}

// Frame 55: a plate 0.75 m away, yawed 11 deg, a bright door behind its top right corner. There
// the detector's corner can lie so far off that the edge is more than a profile's half-width from
// the detector's edge (edgeLine). Clamped at that half-width, those profiles bent the edge's line
// towards the detector's: the corners reprojected 0.2 px rms and the plate's yaw read 1.1 deg off,
// so the predecessor 0.33 % short and 0.26 deg off in bearing without noise, and 0.37 % / 0.31 deg
// in draw 3. Measured: at most 0.05 % and 0.035 deg off, without noise and in each of the 6 draws.
TEST(PovrayGuard, AnEdgeFarFromTheDetectorsIsLocatedWhereItIs) {
  expectPlateDrawsWithin("frame_0055.png", 0, 0.001, 0.07);
}

}  // namespace
