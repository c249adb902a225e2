// The image sensor's speed-ups change no measurement: ROI readout (only the tracking window is
// rendered while tracking) and the followers rendered and tracked concurrently give, step for step,
// bit for bit, the run of whole frames made one after another.
#include "platoon/sim/image_sensor.hpp"

#include "platoon/io/formats/scenario.hpp"
#include "platoon/sim/platoon_simulation.hpp"
#include "test_helpers.hpp"

using namespace platoon;

namespace {

struct LoopRun {
  std::vector<Measurement> measured;  // every follower at every step
  std::vector<Command> commands;
  double pixels_per_frame{0.0};
};

LoopRun runWith(const Scenario& sc, bool roi_readout, unsigned threads) {
  auto sensor = std::make_shared<ImageSensor>(
      ImageSensorConfig{sc.camera_model, sc.camera_mount, sc.marker, sc.render, sc.tracker, roi_readout, threads},
      sc.sim.followers);
  PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), sensor);
  LoopRun r;
  while (!sim.done())
    for (const FollowerStep& f : sim.step().followers)
      r.measured.push_back(f.measured), r.commands.push_back(f.command);
  r.pixels_per_frame = sensor->meanPixelsRendered();
  return r;
}

void expectSameRun(const LoopRun& a, const LoopRun& b) {
  ASSERT_EQ(a.measured.size(), b.measured.size());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.measured.size(); ++k)
    differ += a.measured[k].visible != b.measured[k].visible || a.measured[k].range != b.measured[k].range ||
              a.measured[k].bearing != b.measured[k].bearing || a.commands[k].v != b.commands[k].v ||
              a.commands[k].omega != b.commands[k].omega;
  EXPECT_EQ(differ, 0u) << "of " << a.measured.size() << " follower-steps";
}

}  // namespace

class ImageSensorSpeedups : public ::testing::TestWithParam<const char*> {};

TEST_P(ImageSensorSpeedups, RoiReadoutAndThreadsChangeNoMeasurement) {
  // The shipped room scene, 3 followers, 2 s: the vehicles move (motion blur), the trackers acquire
  // and then track.
  const Scenario sc =
      loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
                   {"sensor=image", std::string("marker.type=") + GetParam(), "followers=3", "duration_s=2"});
  const LoopRun reference = runWith(sc, false, 1);
  const LoopRun roi = runWith(sc, true, 1);
  const LoopRun roi_threads = runWith(sc, true, 2);
  expectSameRun(reference, roi);
  expectSameRun(reference, roi_threads);
  std::size_t visible = 0;
  for (const Measurement& m : reference.measured) visible += m.visible;
  EXPECT_EQ(visible, reference.measured.size());
  EXPECT_EQ(reference.pixels_per_frame, 640.0 * 480.0);
  EXPECT_LT(roi.pixels_per_frame, 0.25 * 640 * 480);  // the windows are what was rendered
}

INSTANTIATE_TEST_SUITE_P(Markers, ImageSensorSpeedups, ::testing::Values("sphere", "apriltag"),
                         [](const ::testing::TestParamInfo<const char*>& p) { return std::string(p.param); });

TEST(ImageSensorCulling, LeavesOutOnlyWhatTheCameraCannotSee) {
  // Twelve vehicles on a circle of radius 2 m, each facing along it: the last follower's camera has
  // some ahead in view, some behind it and some beyond the room's walls (3 m along world x and y).
  // Untextured walls and painting: an empty tile of a textured wall interpolates its texture across
  // the tile, a tile with a vehicle's box in it samples it per pixel, a few grey levels apart.
  const Scenario sc = loadScenario(
      std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
      {"sensor=image", "marker.type=apriltag", "render.walls.texture=\"\"", "render.painting.texture=\"\""});
  const std::size_t n = 12;
  std::vector<Pose2> poses;
  std::vector<Command> commands(n, Command{0.5, 0.25});  // moving: motion blur
  for (std::size_t k = 0; k < n; ++k) {
    const double a = -0.5 * static_cast<double>(k);  // vehicle k, 0.5 rad behind vehicle k - 1
    poses.push_back(Pose2{2.0 * std::cos(a), 2.0 * std::sin(a), a + kPi / 2});
  }
  // The leader beside the last follower, out of its view, driving fast: drawn, it must not change
  // any tile's motion-blur sub-frames (its image, off the frame, sweeps none of them).
  const Pose2& last = poses[n - 1];
  const double fwd = 0.45, left = 1.2;  // [m] in the last follower's body frame: 76 deg to its left
  poses[0] = Pose2{last.x + fwd * std::cos(last.phi) - left * std::sin(last.phi),
                   last.y + fwd * std::sin(last.phi) + left * std::cos(last.phi), last.phi};
  commands[0] = Command{2.0, 0.0};
  ImageSensor sensor(ImageSensorConfig{sc.camera_model, sc.camera_mount, sc.marker, sc.render, sc.tracker}, n - 1);
  const vpImage<unsigned char> culled = sensor.render(poses, commands, n - 1);
  EXPECT_LT(sensor.meanVehiclesDrawn(), static_cast<double>(n - 1));
  EXPECT_GE(sensor.meanVehiclesDrawn(), 2.0);
  // Every vehicle ahead drawn, with the same camera (its seed is the sensor's for follower n - 1).
  RenderOptions r = sc.render;
  r.seed = sc.render.seed + 7919 * (n - 1);
  SceneRenderer all(sc.camera_model, r, sc.camera_mount, sc.marker);
  std::vector<VehicleState> ahead;
  for (std::size_t k = 0; k + 1 < n; ++k) ahead.push_back(VehicleState{poses[k], commands[k], static_cast<int>(k)});
  vpImage<unsigned char> full;
  all.render(full, VehicleState{poses[n - 1], commands[n - 1], static_cast<int>(n - 1)}, ahead);
  ASSERT_GT(all.lastSubframes(), 1);
  // The same picture: an edge pixel may differ by a grey level where the tile tests take another
  // path (an empty tile), but no vehicle is missing.
  int worst = 0;
  for (unsigned i = 0; i < full.getSize(); ++i) worst = std::max(worst, std::abs(full.bitmap[i] - culled.bitmap[i]));
  EXPECT_LE(worst, 2);
}

// What a run video draws from a camera: its last frame as read out, and the tracker's outline.
TEST_P(ImageSensorSpeedups, LastFrameIsWhatTheCameraReadAndTheTrackerSaw) {
  const Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
                                   {"sensor=image", std::string("marker.type=") + GetParam(), "followers=1"});
  ImageSensor sensor(ImageSensorConfig{sc.camera_model, sc.camera_mount, sc.marker, sc.render, sc.tracker}, 1);
  const std::vector<Pose2> poses{Pose2{1.0, 0.05, 0.02}, Pose2{}};
  const std::vector<Command> commands{Command{0.2, 0.0}, Command{0.2, 0.0}};
  for (int k = 0; k < 3; ++k) {
    const Measurement m = sensor.measure(poses, commands, 1, k / 30.0);
    const ImageSensor::LastFrame last = sensor.lastFrame(1);
    ASSERT_TRUE(m.visible);
    EXPECT_EQ(last.measured.range, m.range);
    EXPECT_EQ(last.measured.bearing, m.bearing);
    EXPECT_EQ(last.image.getWidth(), 640u);
    // The first frame is acquired whole; the next ones read the tracking window only.
    EXPECT_EQ(last.read.empty(), k == 0) << "frame " << k;
    if (k > 0) {
      EXPECT_LT(last.read.area(), 640 * 480 / 4);
      EXPECT_TRUE(last.read.holds(last.measured.u, last.measured.v, last.measured.u, last.measured.v, 640, 480));
    }
    const ImageOutline& o = last.measured.outline;
    if (std::string(GetParam()) == "sphere") {
      ASSERT_EQ(o.shape, ImageOutline::Shape::ellipse);
      EXPECT_NEAR(o.u, last.measured.u, 0.5);
      EXPECT_NEAR(o.v, last.measured.v, 0.5);
      // A sphere of radius R at distance D, its centre theta off the optical axis, images as an
      // ellipse of minor semi-axis f sin(a) / sqrt(cos^2(theta) - sin^2(a)), sin(a) = R / D.
      const double D =
          std::sqrt(last.measured.marker_x * last.measured.marker_x + last.measured.marker_y * last.measured.marker_y +
                    last.measured.marker_z * last.measured.marker_z);
      const double sin_a = sc.marker.sphere_radius_m / D, cos_theta = last.measured.marker_z / D;
      EXPECT_NEAR(o.semi_minor, sc.camera_model.cam.get_px() * sin_a / std::sqrt(cos_theta * cos_theta - sin_a * sin_a),
                  0.3);
      EXPECT_GE(o.semi_major, o.semi_minor);
    } else {
      ASSERT_EQ(o.shape, ImageOutline::Shape::quad);
      double u = 0.0, v = 0.0;
      for (const auto& c : o.corners) u += 0.25 * c[0], v += 0.25 * c[1];
      EXPECT_NEAR(u, last.measured.u, 1.0);  // the centre is the detector's corners' mean, before refinement
      EXPECT_NEAR(v, last.measured.v, 1.0);
      // A 0.16 m tag (0.2 m plate) about 0.85 m away spans some 60 px.
      EXPECT_NEAR(std::hypot(o.corners[0][0] - o.corners[2][0], o.corners[0][1] - o.corners[2][1]),
                  std::sqrt(2.0) * sc.camera_model.cam.get_px() * sc.marker.tag_size_m / last.measured.marker_z, 3.0);
    }
  }
}
