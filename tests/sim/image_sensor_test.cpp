// The image sensor's speed-ups change no measurement: ROI readout (only the tracking window is
// rendered while tracking) and the followers rendered and tracked concurrently give, step for step,
// bit for bit, the run of whole frames made one after another.
#include "platoon/sim/image_sensor.hpp"

#include "platoon/io/scenario.hpp"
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
    for (const FollowerStep& f : sim.step().followers) r.measured.push_back(f.measured), r.commands.push_back(f.command);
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
  const Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
                                   {"sensor=image", std::string("marker.type=") + GetParam(), "followers=3",
                                    "duration_s=2"});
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
