// Per-frame cost of rendering (the grey void, and the room) and tracking noisy (sigma = 2) 640x480
// frames with the predecessor's marker 1 m ahead, 10 deg to the side, against copying one frame (the in-process baseline), and
// the real-time factor of the 7-follower paper scenario closed through images (one core).
#include <benchmark/benchmark.h>

#include <cstring>

#include "platoon/io/scenario.hpp"
#include "platoon/kinematics/unicycle.hpp"
#include "platoon/sim/image_sensor.hpp"
#include "platoon/sim/run_metrics.hpp"

namespace {

using namespace platoon;

MarkerSpec markerOf(int type) {
  MarkerSpec m;
  m.type = type == 0 ? MarkerType::sphere : MarkerType::apriltag;
  return m;
}

MarkerInView predecessor(const MarkerSpec& m) {
  const Pose2 pred{std::cos(deg2rad(10)), std::sin(deg2rad(10)), 0.0};
  return MarkerInView{markerInCamera(Pose2{}, pred, CameraMount{}, m), m, 0};
}

void BM_Baseline_CopyFrame(benchmark::State& state) {
  vpImage<unsigned char> a(480, 640, 60), b(480, 640);
  for (auto _ : state) {
    std::memcpy(b.bitmap, a.bitmap, a.getSize());
    benchmark::DoNotOptimize(b.bitmap);
  }
}
BENCHMARK(BM_Baseline_CopyFrame)->Unit(benchmark::kMicrosecond);

void BM_RenderFrame(benchmark::State& state) {
  const MarkerSpec m = markerOf(static_cast<int>(state.range(0)));
  SceneRenderer scene(defaultCamera(), voidTestPattern());
  vpImage<unsigned char> I;
  for (auto _ : state) {
    scene.render(I, {predecessor(m)});
    benchmark::DoNotOptimize(I.bitmap);
  }
  state.SetLabel(std::string(toString(m.type)) + ", void");
}
BENCHMARK(BM_RenderFrame)->Arg(0)->Arg(1)->ArgName("marker")->Unit(benchmark::kMicrosecond);

// The room of paper.yaml seen by follower 2 of a straight platoon at d_des (its predecessor's body
// and marker, the leader's behind it); range(1) = 1: everyone moving at 0.3 m/s, turning at
// 0.1 rad/s, with the default 3 ms exposure (motion blur sub-frames).
void BM_RenderRoomFrame(benchmark::State& state) {
  const Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
                                   {std::string("marker.type=") + (state.range(0) == 0 ? "sphere" : "apriltag")});
  const bool moving = state.range(1) != 0;
  SceneRenderer scene(sc.camera_model, sc.render, sc.camera_mount, sc.marker);
  const Command cmd = moving ? Command{0.3, 0.1} : Command{};
  const VehicleState self{Pose2{0.0, 0.0, 0.0}, cmd, 2};
  const std::vector<VehicleState> ahead{{Pose2{1.5, 0.05, 0.0}, cmd, 0}, {Pose2{0.75, 0.02, 0.05}, cmd, 1}};
  vpImage<unsigned char> I;
  for (auto _ : state) {
    scene.render(I, self, ahead);
    benchmark::DoNotOptimize(I.bitmap);
  }
  state.counters["subframes"] = scene.lastSubframes();
  state.SetLabel(std::string(toString(sc.marker.type)) + ", room" + (moving ? ", moving" : ""));
}
BENCHMARK(BM_RenderRoomFrame)->ArgsProduct({{0, 1}, {0, 1}})->ArgNames({"marker", "moving"})->Unit(benchmark::kMicrosecond);

// range(1) = 0: each frame on its own (whole-image search); 1: tracking from frame to frame.
void BM_TrackFrame(benchmark::State& state) {
  const MarkerSpec m = markerOf(static_cast<int>(state.range(0)));
  const bool tracking = state.range(1) != 0;
  SceneRenderer scene(defaultCamera(), voidTestPattern());
  std::vector<vpImage<unsigned char>> frames(16);
  for (auto& I : frames) scene.render(I, {predecessor(m)});  // independent noise draws
  TrackerOptions opt;
  opt.response = voidTestPattern().response.curve.spec();
  auto tracker = makeTracker(defaultCamera(), CameraMount{}, m, opt);
  std::size_t k = 0, lost = 0;
  for (auto _ : state) {
    if (!tracking) tracker->reset();
    lost += tracker->track(frames[k++ % frames.size()]).valid() ? 0 : 1;
  }
  state.counters["lost"] = static_cast<double>(lost);
  state.SetLabel(std::string(toString(m.type)) + (tracking ? ", tracking" : ", whole frame"));
}
BENCHMARK(BM_TrackFrame)->ArgsProduct({{0, 1}, {0, 1}})->ArgNames({"marker", "tracking"})->Unit(benchmark::kMicrosecond);

void BM_ImageLoopRealTimeFactor(benchmark::State& state) {
  const char* type = state.range(0) == 0 ? "sphere" : "apriltag";
  const Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
                                   {"sensor=image", std::string("marker.type=") + type, "duration_s=10"});
  double simulated = 0.0, pixels = 0.0, lost = 0.0;
  for (auto _ : state) {
    auto sensor = std::make_shared<ImageSensor>(
        ImageSensorConfig{sc.camera_model, sc.camera_mount, sc.marker, sc.render, sc.tracker}, sc.sim.followers);
    PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), sensor);
    RunMetricsAccumulator acc(sim.controller(), sc.sim.followers, 12.0);
    while (!sim.done()) acc.add(sim.step());
    benchmark::DoNotOptimize(acc.metrics().funnel_violations);
    simulated += sc.sim.duration_s;
    pixels = sensor->meanPixelsRendered();
    lost = static_cast<double>(acc.metrics().frames_marker_lost);
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["pixels_per_frame"] = pixels;
  state.counters["frames_lost"] = lost;
  state.SetLabel(std::string(type) + ", 7 followers");
}
BENCHMARK(BM_ImageLoopRealTimeFactor)->Arg(0)->Arg(1)->ArgName("marker")->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
