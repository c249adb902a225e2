// The closed loop through images: render -> track -> PPC -> move, with each marker type. A shorter
// version of the paper scenario (3 followers, 20 s) in the grey void must keep every guarantee, and
// so must a 10 s run through the realistic room; the full 7 x 60 s runs are in the README.
#include "platoon/io/scenario.hpp"
#include "platoon/kinematics/unicycle.hpp"
#include "platoon/sim/image_sensor.hpp"
#include "platoon/sim/run_metrics.hpp"
#include "test_helpers.hpp"

using namespace platoon;

namespace {

// The paper scenario in the grey void, linear and static (the test pattern these tests were made
// for), plus `overrides`.
Scenario paper(std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(), {"render.scene=void", "render.gamma=linear", "render.vignetting=0", "render.exposure_s=0"});
  return loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml", overrides);
}

std::shared_ptr<ImageSensor> sensorFor(const Scenario& sc) {
  return std::make_shared<ImageSensor>(ImageSensorConfig{sc.camera_model, sc.camera_mount, sc.marker, sc.render, sc.tracker},
                                       sc.sim.followers);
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

}  // namespace

class ImageLoop : public ::testing::TestWithParam<const char*> {};

TEST_P(ImageLoop, ShortPaperScenarioKeepsEveryGuarantee) {
  const Scenario sc = paper({"followers=3", "duration_s=20", std::string("marker.type=") + GetParam()});
  const RunMetrics m = runThroughImages(sc);
  EXPECT_LE(m.frames_marker_lost, m.follower_steps / 100);  // at most 1 % of frames
  EXPECT_LT(m.range_error_median_m, 0.01);
  EXPECT_LT(m.bearing_error_max_rad, deg2rad(0.5));
  EXPECT_LE(m.steady_state_max_abs_e_d_m, 0.0625);
  EXPECT_LE(m.steady_state_max_abs_e_beta_rad, deg2rad(1.15));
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
  EXPECT_LT(first_u, 320.0);                                       // left half of the image
  EXPECT_GT(s0.followers[0].measured.bearing, deg2rad(14.0));      // beta > 0
  EXPECT_GT(s0.followers[0].command.omega, 0.0);                   // turn left
  const double phi0 = s0.followers[0].pose.phi;
  while (!sim.done()) sim.step();
  EXPECT_GT(sim.poses()[1].phi, phi0 + deg2rad(5));               // it did turn left
  const double beta_end = rangeBearing(sim.poses()[1], sim.poses()[0]).bearing;
  EXPECT_GT(beta_end, 0.0);
  EXPECT_LT(beta_end, deg2rad(15));
}

INSTANTIATE_TEST_SUITE_P(Markers, ImageLoop, ::testing::Values("sphere", "apriltag"));

// Through the room of paper.yaml as shipped (sRGB, vignetting, motion blur, bodies, walls, door).
namespace {
void expectRoomLoopKeepsEveryGuarantee(const char* marker) {
  const Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
                                   {"followers=3", "duration_s=10", std::string("marker.type=") + marker});
  ASSERT_EQ(sc.render.scene.type, SceneType::room);
  runThroughImages(sc);
}
}  // namespace

TEST(RoomLoop, AprilTagKeepsEveryGuarantee) { expectRoomLoopKeepsEveryGuarantee("apriltag"); }

TEST(RoomLoop, SphereKeepsEveryGuarantee) { expectRoomLoopKeepsEveryGuarantee("sphere"); }
