// Trackers on rendered, noisy 640x480 frames (sigma = 2 grey levels) against ground truth. The
// measured accuracy, well inside the targets, is guarded on a representative subset of the grid
// platoon-accuracy prints.
#include "platoon/core/config_error.hpp"
#include "platoon/core/stats.hpp"
#include "platoon/io/runners/accuracy_grid.hpp"
#include "platoon/kinematics/unicycle.hpp"
#include "platoon/perception/apriltag_tracker.hpp"
#include "platoon/perception/sphere_tracker.hpp"
#include "test_helpers.hpp"

#include <algorithm>

using namespace platoon;

namespace {

AccuracyGridSpec subset() {
  AccuracyGridSpec g;
  g.ranges_m = {0.3, 0.75, 1.25, 1.9};
  g.bearings_deg = {-40, -20, 0, 25, 40};
  g.yaws_deg = {-30, 0, 30};
  g.frames_per_point = 1;
  return g;
}

MarkerSpec marker(MarkerType type) {
  MarkerSpec m;
  m.type = type;
  return m;
}

vpImage<unsigned char> frame(const std::vector<MarkerInView>& markers, double noise = 2.0) {
  RenderOptions opt = voidTestPattern();
  opt.response.noise_sigma = noise;
  SceneRenderer scene(defaultCamera(), opt);
  vpImage<unsigned char> I;
  scene.render(I, markers);
  return I;
}

// Our void renderer writes linear intensities: the trackers are told so.
TrackerOptions linearFrames() {
  TrackerOptions o;
  o.response = "linear";
  return o;
}

MarkerInView at(const Pose2& carrier, const MarkerSpec& m, int id = 0) {
  return MarkerInView{markerInCamera(Pose2{}, carrier, CameraMount{}, m), m, id};
}

}  // namespace

TEST(AprilTagTracker, PoseMethodNamesReadBack) {
  for (const PoseMethod m : {PoseMethod::homography, PoseMethod::vvs, PoseMethod::ortho_iteration})
    EXPECT_EQ(parsePoseMethod(toString(m), "tracker.pose_method"), m);
  EXPECT_STREQ(toString(PoseMethod::vvs), "vvs");
  EXPECT_STREQ(toString(TrackerOptions{}.pose_method), "vvs");
  try {
    parsePoseMethod("VVS", "tracker.pose_method");
    ADD_FAILURE() << "VVS accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "tracker.pose_method: unknown pose method 'VVS' (homography, vvs, ortho_iteration)");
  }
}

TEST(AprilTagTracker, MeetsTheAccuracyTargets) {
  const auto st = summarize(
      runAccuracyGrid(defaultCamera(), marker(MarkerType::apriltag), voidTestPattern(), linearFrames(), subset()));
  ASSERT_GT(st.in_view, 40u);
  // Measured on this subset: 48 of 48 found, range error median / max 0.025 / 0.38 %, bearing
  // error 0.0017 / 0.010 deg (docs/perception.md "Accuracy against ground truth", whole grid: 652 of 652,
  // 0.02 / 0.37 %, 0.002 / 0.011 deg). The bounds are about twice that, inside the targets
  // (0.4 / 1.0 %, 0.03 / 0.1 deg).
  EXPECT_EQ(st.valid_in_view, st.in_view);
  EXPECT_LE(st.range_err_median_pct, 0.05);
  EXPECT_LE(st.range_err_max_pct, 0.8);
  EXPECT_LE(st.bearing_err_median_deg, 0.0035);
  EXPECT_LE(st.bearing_err_max_deg, 0.02);
  EXPECT_EQ(st.gross_errors, 0u);  // no valid measurement off by > 10 %, partly visible ones included
}

TEST(SphereTracker, MeetsTheAccuracyTargets) {
  const auto st = summarize(
      runAccuracyGrid(defaultCamera(), marker(MarkerType::sphere), voidTestPattern(), linearFrames(), subset()));
  ASSERT_GT(st.in_view, 15u);
  // Measured on this subset: 18 of 18 found, range error median / max 0.13 / 0.55 %, bearing
  // error 0.0028 / 0.0134 deg (docs/perception.md "Accuracy against ground truth", whole grid: 136 of 136,
  // 0.13 / 0.49 %, 0.002 / 0.010 deg). The bounds are at most about twice that (the targets: 1 / 3 %,
  // 0.05 / 0.2 deg).
  EXPECT_EQ(st.valid_in_view, st.in_view);
  EXPECT_LE(st.range_err_median_pct, 0.17);
  EXPECT_LE(st.range_err_max_pct, 1.1);
  EXPECT_LE(st.bearing_err_median_deg, 0.005);
  EXPECT_LE(st.bearing_err_max_deg, 0.027);
  EXPECT_EQ(st.gross_errors, 0u);
}

TEST(Trackers, BearingSignThroughTheImage) {
  // Predecessor 1 m ahead, 20 deg to the LEFT: its marker is on the left of the image, beta > 0.
  for (MarkerType type : {MarkerType::sphere, MarkerType::apriltag}) {
    const MarkerSpec m = marker(type);
    const Pose2 pred{std::cos(deg2rad(20)), std::sin(deg2rad(20)), 0.0};
    const vpImage<unsigned char> I = frame({at(pred, m)});
    auto tracker = makeTracker(defaultCamera(), CameraMount{}, m, linearFrames());
    const MarkerMeasurement r = tracker->track(I);
    ASSERT_TRUE(r.valid()) << toString(type) << ": " << toString(r.status);
    EXPECT_LT(r.u, 320.0) << toString(type);
    EXPECT_NEAR(r.bearing, deg2rad(20), deg2rad(0.3)) << toString(type);
    EXPECT_NEAR(r.range, 1.0, 0.02) << toString(type);
  }
}

TEST(Trackers, ReportNotVisibleRatherThanAWrongValue) {
  const CameraModel cam = defaultCamera();
  for (MarkerType type : {MarkerType::sphere, MarkerType::apriltag}) {
    const MarkerSpec m = marker(type);
    auto tracker = makeTracker(cam, CameraMount{}, m, linearFrames());
    // Nothing there.
    EXPECT_EQ(tracker->track(frame({})).status, TrackStatus::not_found) << toString(type);
    // Cut by the left border: bearing just under AoV/2 at 0.5 m. The sphere's outline is found and
    // touches the border; the tag detector decodes no tag that is cut.
    const Pose2 edge{0.5 * std::cos(deg2rad(44)), 0.5 * std::sin(deg2rad(44)), 0.0};
    const MarkerMeasurement cut = tracker->track(frame({at(edge, m)}));
    EXPECT_EQ(cut.status, type == MarkerType::sphere ? TrackStatus::cut_by_border : TrackStatus::not_found)
        << toString(type) << " " << toString(cut.status);
    // Beyond the camera range (2 m): the tag is measured there but not valid (out_of_range); a sphere
    // found fresh beyond the gate is not reported at all (clutter imitates small far spheres).
    tracker->reset();
    const MarkerMeasurement far = tracker->track(frame({at(Pose2{2.2, 0.0, 0.0}, m)}));
    EXPECT_EQ(far.status, type == MarkerType::sphere ? TrackStatus::not_found : TrackStatus::out_of_range)
        << toString(type) << " " << toString(far.status);
  }
}

TEST(Trackers, ImagesTooSmallForAMarkerGiveNoMeasurement) {
  // The AprilTag library reads out of bounds on images of fewer than 5 rows after its decimation
  // (a crash the fuzzer found in the 4x coarse look): sizes around 5 rows at decimation 2 and 4,
  // and from 32 px up, where the coarse look runs. Out-of-bounds reads show under ASan.
  for (MarkerType type : {MarkerType::sphere, MarkerType::apriltag}) {
    auto tracker = makeTracker(defaultCamera(), CameraMount{}, marker(type), linearFrames());
    for (const auto& [h, w] : std::vector<std::pair<unsigned, unsigned>>{
             {1, 1}, {4, 640}, {8, 640}, {9, 640}, {19, 640}, {480, 19}, {31, 31}, {32, 32}, {33, 640}, {640, 33}}) {
      vpImage<unsigned char> I(h, w, 200);
      for (unsigned k = 0; k < I.getSize(); k += 3) I.bitmap[k] = 20;
      EXPECT_FALSE(tracker->track(I).valid()) << toString(type) << " " << w << "x" << h;
    }
  }
}

TEST(AprilTagTracker, ADecodedTagWithinTheBorderMarginIsCut) {
  // 1.2 m away, 41 deg to the left: the whole tag is on the image, its left corners about 13 px from
  // the border. Valid with the default 2 px margin, cut_by_border with a 20 px one.
  const MarkerSpec m = marker(MarkerType::apriltag);
  const vpImage<unsigned char> I = frame({at(Pose2{1.2 * std::cos(deg2rad(41)), 1.2 * std::sin(deg2rad(41)), 0.0}, m)});
  TrackerOptions opt = linearFrames();
  EXPECT_EQ(AprilTagTracker(defaultCamera(), CameraMount{}, m, opt).track(I).status, TrackStatus::ok);
  opt.border_margin_px = 20;
  EXPECT_EQ(AprilTagTracker(defaultCamera(), CameraMount{}, m, opt).track(I).status, TrackStatus::cut_by_border);
}

TEST(SphereTracker, RejectsBlobsThatAreNotASphere) {
  // A bright square (e.g. a light or a white box) is not a sphere's image.
  vpImage<unsigned char> I = frame({}, 0.0);
  for (unsigned v = 200; v < 240; ++v)
    for (unsigned u = 300; u < 340; ++u) I[v][u] = 230;
  SphereTracker t(defaultCamera(), CameraMount{}, marker(MarkerType::sphere), linearFrames());
  EXPECT_EQ(t.track(I).status, TrackStatus::implausible_shape);
}

TEST(SphereTracker, PicksThePredecessorAmongSeveralSpheres) {
  // The predecessor at 0.8 m and the vehicle ahead of it at 1.6 m, slightly to the side.
  const MarkerSpec m = marker(MarkerType::sphere);
  const vpImage<unsigned char> I = frame({at(Pose2{0.8, 0.05, 0}, m), at(Pose2{1.6, -0.25, 0}, m)});
  SphereTracker t(defaultCamera(), CameraMount{}, m, linearFrames());
  const MarkerMeasurement r = t.track(I);
  ASSERT_TRUE(r.valid());
  EXPECT_NEAR(r.range, std::hypot(0.8, 0.05), 0.01);
}

// A 150 deg camera: off axis a sphere's image stretches by up to 1 / cos(75 deg) = 3.9 near the
// image's sides, where the gradient vote's outlines searched reach beyond the image (each sample is
// checked; under the sanitizers, nothing outside it is read).
TEST(SphereTracker, AWideAngleCameraFindsTheSphere) {
  CameraModel wide = defaultCamera();
  const double px = 0.5 * wide.width / std::tan(deg2rad(75.0));
  wide.cam.initPersProjWithoutDistortion(px, px, 0.5 * wide.width - 0.5, 0.5 * wide.height - 0.5);
  const MarkerSpec m = marker(MarkerType::sphere);
  const Pose2 predecessor{0.5, 0.3, 0};
  RenderOptions opt = voidTestPattern();
  vpImage<unsigned char> I;
  SceneRenderer(wide, opt).render(I, {at(predecessor, m)});
  const MarkerMeasurement r = SphereTracker(wide, CameraMount{}, m, linearFrames()).track(I);
  ASSERT_TRUE(r.valid()) << toString(r.status);
  EXPECT_NEAR(r.range, std::hypot(0.5, 0.3), 0.03 * std::hypot(0.5, 0.3));
  EXPECT_NEAR(r.bearing, std::atan2(0.3, 0.5), deg2rad(0.5));
}

TEST(AprilTagTracker, PicksThePredecessorsIdAmongSeveralTags) {
  const MarkerSpec m = marker(MarkerType::apriltag);
  const vpImage<unsigned char> I = frame({at(Pose2{0.9, 0.15, 0}, m, 4), at(Pose2{1.5, -0.3, 0}, m, 3)});
  TrackerOptions opt = linearFrames();
  opt.tag_id = 3;
  AprilTagTracker t(defaultCamera(), CameraMount{}, m, opt);
  const MarkerMeasurement r = t.track(I);
  ASSERT_TRUE(r.valid());
  EXPECT_NEAR(r.range, std::hypot(1.5, 0.3), 0.02);
  opt.tag_id = 7;
  AprilTagTracker absent(defaultCamera(), CameraMount{}, m, opt);
  EXPECT_EQ(absent.track(I).status, TrackStatus::not_found);
}

TEST(AprilTagTracker, MountingIsUndone) {
  // Camera 0.2 m forward and 0.3 m up; tag 0.25 m behind the predecessor's reference point, 0.3 m up.
  MarkerSpec m = marker(MarkerType::apriltag);
  m.forward_m = -0.25;
  m.height_m = 0.3;
  const CameraMount mount{0.2, 0.3};
  const Pose2 pred{1.4, 0.2, deg2rad(10)};
  SceneRenderer scene(defaultCamera(), voidTestPattern());
  vpImage<unsigned char> I;
  scene.render(I, {MarkerInView{markerInCamera(Pose2{}, pred, mount, m), m, 0}});
  AprilTagTracker t(defaultCamera(), mount, m, linearFrames());
  const MarkerMeasurement r = t.track(I);
  ASSERT_TRUE(r.valid()) << toString(r.status);
  const RangeBearing truth = rangeBearing(Pose2{}, pred);
  EXPECT_NEAR(r.range, truth.range, 0.01 * truth.range);
  EXPECT_NEAR(r.bearing, truth.bearing, deg2rad(0.3));
}

namespace {

// The scenario's mounts: camera 0.12 m forward, 0.30 m up; tag 0.262 m behind the predecessor's
// reference point, its centre 0.26 m up.
const CameraMount kCameraMount{0.12, 0.30};
MarkerSpec plateOnRear() {
  MarkerSpec m = marker(MarkerType::apriltag);
  m.forward_m = -0.262;
  m.height_m = 0.26;
  return m;
}

// (d, beta) of a tag seen at cMo, through the tracker's mounts, with sensor noise sigma = 2.
MarkerMeasurement trackTagAt(const vpHomogeneousMatrix& cMo, const MarkerSpec& m, unsigned seed) {
  RenderOptions opt = voidTestPattern();
  opt.response.noise_sigma = 2.0;
  opt.seed = seed;
  SceneRenderer scene(defaultCamera(), opt);
  vpImage<unsigned char> I;
  scene.render(I, {MarkerInView{cMo, m, 0}});
  return AprilTagTracker(defaultCamera(), kCameraMount, m, linearFrames()).track(I);
}

}  // namespace

TEST(AprilTagTracker, AFarPlateOnTheRearOfItsVehicle) {
  // The plate 1.9 m ahead, yawed: 26 px wide. The predecessor's reference point is 0.262 m in
  // front of it, so an error in the plate's yaw moves the bearing. Over these 12 frames:
  // - range: the pose fitted as a level plate (X, Y, Z, yaw), measured 0.013 / 0.077 % median /
  //   max (a free 6-DoF pose: 0.051 / 0.090 %);
  // - bearing: the edges located a second time, to within 1.5 px of the corners found the first
  //   time, measured 0.012 / 0.115 deg (the middle 70 % of each edge alone: 0.033 / 0.12 deg).
  const MarkerSpec m = plateOnRear();
  std::vector<double> range_errs, bearing_errs;
  unsigned seed = 1;
  for (double b : {-20.0, 0.0, 20.0})
    for (double y : {-25.0, -10.0, 10.0, 25.0}) {
      const Pose2 pred{1.9 * std::cos(deg2rad(b)) + 0.4, 1.9 * std::sin(deg2rad(b)), deg2rad(y)};
      const MarkerMeasurement r = trackTagAt(markerInCamera(Pose2{}, pred, kCameraMount, m), m, seed++);
      ASSERT_TRUE(r.valid()) << b << " " << y << ": " << toString(r.status);
      const RangeBearing truth = rangeBearing(Pose2{}, pred);
      range_errs.push_back(100.0 * std::abs(r.range - truth.range) / truth.range);
      bearing_errs.push_back(rad2deg(std::abs(r.bearing - truth.bearing)));
    }
  const double range_max = *std::max_element(range_errs.begin(), range_errs.end());
  const double bearing_max = *std::max_element(bearing_errs.begin(), bearing_errs.end());
  EXPECT_LT(median(range_errs), 0.04);
  EXPECT_LT(range_max, 0.16);
  EXPECT_LT(median(bearing_errs), 0.022);
  EXPECT_LT(bearing_max, 0.24);
}

TEST(AprilTagTracker, APlateOffItsMountHeightOrSeenByAPitchedCamera) {
  // The level plate assumes a vertical plate and a level camera, not the mounts' heights: a tag 3 cm
  // higher than its mount says is measured as exactly as on its mount (measured 0.006 %,
  // 0.03 deg). A camera pitched by 2 deg sees the plate pitched, which the fit cannot follow: the
  // range reads short by about 0.3 % per degree (measured 0.63 %, bearing 0.09 deg off), where the
  // free pose would be within 0.3 %. (A fixed height would read 1 % off for 0.05 deg.)
  const MarkerSpec m = plateOnRear();
  const Pose2 pred{1.3, 0.25, deg2rad(15)};
  MarkerSpec higher = m;
  higher.height_m += 0.03;
  const vpHomogeneousMatrix pitched =
      vpHomogeneousMatrix(0, 0, 0, deg2rad(2), 0, 0) * markerInCamera(Pose2{}, pred, kCameraMount, m);
  struct Case {
    vpHomogeneousMatrix cMo;
    const char* what;
    double range_tol, bearing_tol_deg;
  };
  for (const Case& c : {Case{markerInCamera(Pose2{}, pred, kCameraMount, higher), "tag higher", 0.001, 0.06},
                        Case{pitched, "camera pitched", 0.01, 0.15}}) {
    const MarkerMeasurement r = trackTagAt(c.cMo, m, 1);
    ASSERT_TRUE(r.valid()) << c.what << ": " << toString(r.status);
    const RangeBearing seen = predecessorFromMarker(c.cMo, kCameraMount, m);
    EXPECT_NEAR(r.range, seen.range, c.range_tol * seen.range) << c.what;
    EXPECT_NEAR(r.bearing, seen.bearing, deg2rad(c.bearing_tol_deg)) << c.what;
    EXPECT_NEAR(r.marker_y, c.cMo[1][3], 0.003) << c.what;
  }
}
