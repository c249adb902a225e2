// The closed loop through images: render -> track -> PPC -> move, with each marker type. A shorter
// version of the paper scenario (3 followers, 20 s) in the grey void must keep every guarantee, and
// so must a 10 s run through the realistic room; the full 7 x 60 s runs are in docs/perception.md.
#include "platoon/io/formats/scenario.hpp"
#include "platoon/kinematics/unicycle.hpp"
#include "platoon/sim/image_sensor.hpp"
#include "platoon/sim/run_metrics.hpp"
#include "test_helpers.hpp"

using namespace platoon;

namespace {

// The paper scenario in the grey void, linear and static (the test pattern these tests were made
// for), plus `overrides`.
Scenario paper(std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(),
                   {"render.scene=void", "render.gamma=linear", "render.vignetting=0", "render.exposure_s=0"});
  return loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml", overrides);
}

std::shared_ptr<ImageSensor> sensorFor(const Scenario& sc) {
  return std::make_shared<ImageSensor>(
      ImageSensorConfig{sc.camera_model, sc.camera_mount, sc.marker, sc.render, sc.tracker}, sc.sim.followers);
}

// Runs the scenario through its image sensor; the paper's guarantees must all hold.
RunMetrics runThroughImages(const Scenario& sc) {
  PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), sensorFor(sc));
  RunMetricsAccumulator acc(sim.controller(), sc.sim.followers, defaultSteadyStateStart(sim.controller()));
  while (!sim.done()) acc.add(sim.step());
  const RunMetrics& m = acc.metrics();
  EXPECT_EQ(m.funnel_violations, 0u);
  EXPECT_EQ(m.collisions, 0u);
  EXPECT_EQ(m.connectivity_breaks, 0u);
  EXPECT_EQ(m.nan_commands, 0u);
  return m;
}

// Bounds on a loop's measurement errors against the true (d, beta), at about twice the measured figures
// so that a regression to twice the error fails.
struct ErrorBounds {
  double range_median_m, range_max_m, bearing_max_deg;
};

void expectErrorsWithin(const RunMetrics& m, const ErrorBounds& b) {
  EXPECT_LE(m.range_error_median_m, b.range_median_m);
  EXPECT_LE(m.range_error_max_m, b.range_max_m);
  EXPECT_LE(m.bearing_error_max_rad, deg2rad(b.bearing_max_deg));
}

}  // namespace

class ImageLoop : public ::testing::TestWithParam<const char*> {};

TEST_P(ImageLoop, ShortPaperScenarioKeepsEveryGuarantee) {
  const std::string marker = GetParam();
  const Scenario sc = paper({"followers=3", "duration_s=20", "marker.type=" + marker});
  const RunMetrics m = runThroughImages(sc);
  EXPECT_LE(m.frames_marker_lost, m.follower_steps / 100);  // at most 1 % of frames
  // Measured on this 3 x 20 s void loop: sphere 0.64 / 2.35 mm range error median / max and
  // 0.0078 deg bearing error max; AprilTag 0.072 / 0.57 mm and 0.050 deg (docs/perception.md
  // "Closed loop through images" quotes the 7 x 60 s room loops: AprilTag 0.07 / 0.58 mm, sphere
  // 0.66 mm median).
  expectErrorsWithin(m, marker == "sphere" ? ErrorBounds{0.0013, 0.0047, 0.013} : ErrorBounds{0.00012, 0.0012, 0.10});
  // The specification is 0.0625 m and 1.15 deg; measured 0.0262 m and 0.204 deg (sphere), 0.0254 m
  // and 0.213 deg (AprilTag), as in the ideal-sensor paper run (docs/paper.md "Gains": 0.0256 m, 0.256 deg).
  EXPECT_LE(m.steady_state_max_abs_e_d_m, 0.045);
  EXPECT_LE(m.steady_state_max_abs_e_beta_rad, deg2rad(0.4));
}

TEST_P(ImageLoop, MarkerOnTheLeftMeansPositiveBearingAndALeftTurn) {
  // Leader parked 0.8 m ahead, 15 deg to the left of the follower.
  Scenario sc = paper({"followers=1", "duration_s=4", std::string("marker.type=") + GetParam()});
  sc.leader.segments = {{SegmentType::straight, 4.0, 0.0, 0.0}};
  sc.sim.initial = {RelativeState{0.8, deg2rad(15), 0.0}};
  const std::shared_ptr<ImageSensor> sensor = sensorFor(sc);
  double first_u = -1.0;
  sensor->setFrameHook([&](const ImageSensor::FrameInfo& f, const vpImage<unsigned char>&) {
    if (f.frame == 0) first_u = f.measured.u;
  });
  PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), sensor);
  const PlatoonStep& s0 = sim.step();
  ASSERT_TRUE(s0.followers[0].measured.visible);
  EXPECT_LT(first_u, 320.0);                                   // left half of the image
  EXPECT_GT(s0.followers[0].measured.bearing, deg2rad(14.0));  // beta > 0
  EXPECT_GT(s0.followers[0].command.omega, 0.0);               // turn left
  const double phi0 = s0.followers[0].pose.phi;
  while (!sim.done()) sim.step();
  EXPECT_GT(sim.poses()[1].phi, phi0 + deg2rad(5));  // it did turn left
  const double beta_end = rangeBearing(sim.poses()[1], sim.poses()[0]).bearing;
  EXPECT_GT(beta_end, 0.0);
  EXPECT_LT(beta_end, deg2rad(15));
}

INSTANTIATE_TEST_SUITE_P(Markers, ImageLoop, ::testing::Values("sphere", "apriltag"));

// Through the room of paper.yaml as shipped (sRGB, vignetting, motion blur, bodies, walls, door).
namespace {
void expectRoomLoopKeepsEveryGuarantee(const char* marker, const ErrorBounds& bounds) {
  const Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
                                   {"followers=3", "duration_s=10", std::string("marker.type=") + marker});
  ASSERT_EQ(sc.render.scene.type, SceneType::room);
  expectErrorsWithin(runThroughImages(sc), bounds);
}
}  // namespace

// Measured on this 3 x 10 s room loop: range error median / max 0.079 / 0.50 mm, bearing error max
// 0.060 deg (docs/perception.md "Closed loop through images", 7 x 60 s: 0.07 / 0.58 mm, 0.060 deg).
TEST(RoomLoop, AprilTagKeepsEveryGuarantee) { expectRoomLoopKeepsEveryGuarantee("apriltag", {0.00016, 0.001, 0.12}); }

// Measured on this 3 x 10 s room loop: range error median / max 0.94 / 3.8 mm, bearing error max
// 0.018 deg (docs/perception.md "Closed loop through images", 7 x 60 s: 0.66 / 12.1 mm, 0.032 deg).
TEST(RoomLoop, SphereKeepsEveryGuarantee) { expectRoomLoopKeepsEveryGuarantee("sphere", {0.0019, 0.0076, 0.036}); }
