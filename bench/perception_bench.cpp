// Per-frame cost of rendering (the grey void, and the room) and tracking noisy (sigma = 2) 640x480
// frames, against copying one frame (the in-process baseline); AprilTag acquisition on our room and
// on the POV-Ray set; the real-time factor of the 7-follower paper scenario closed through images
// (1 and 2 threads); and the image loop's cost per follower-step for 1 to 50 followers.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <random>

#include "platoon/core/stats.hpp"
#include "platoon/io/formats/grey_image.hpp"
#include "platoon/io/formats/scenario.hpp"
#include "platoon/io/runners/experiment.hpp"
#include "platoon/io/runners/labelled_dataset.hpp"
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
BENCHMARK(BM_RenderRoomFrame)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"marker", "moving"})
    ->Unit(benchmark::kMicrosecond);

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
BENCHMARK(BM_TrackFrame)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"marker", "tracking"})
    ->Unit(benchmark::kMicrosecond);

// Whole-frame AprilTag acquisition (no track) on noisy (sigma 2) 640x480 realistic frames:
// range(0) = 0, our room (follower 2's view, its predecessor 0.75 m ahead, the leader behind it);
// 1, the POV-Ray set's first 16 fully-in-view frames (a renderer that is not ours).
void BM_AcquireTag(benchmark::State& state) {
  std::vector<vpImage<unsigned char>> frames;
  std::unique_ptr<MarkerTracker> tracker;
  TrackerOptions opt;
  if (state.range(0) == 0) {
    const Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml", {"marker.type=apriltag"});
    SceneRenderer scene(sc.camera_model, sc.render, sc.camera_mount, sc.marker);
    const std::vector<VehicleState> ahead{{Pose2{1.5, 0.05, 0.0}, Command{}, 0},
                                          {Pose2{0.75, 0.02, 0.05}, Command{}, 1}};
    for (int k = 0; k < 16; ++k) scene.render(frames.emplace_back(), VehicleState{Pose2{}, Command{}, 2}, ahead);
    opt = sc.tracker;
    opt.tag_id = 1;
    tracker = makeTracker(sc.camera_model, sc.camera_mount, sc.marker, opt);
  } else {
    const LabelledDataset set = loadLabelledDataset(std::string(PLATOON_DATA_DIR) + "/validation/povray/apriltag", "");
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 2.0);
    for (const LabelledFrame& f : set.frames) {
      if (!f.fully_in_view || frames.size() == 16) continue;
      vpImage<unsigned char>& I = frames.emplace_back();
      toVispImage(readGreyImage(f.image_path), I);
      for (unsigned i = 0; i < I.getSize(); ++i)
        I.bitmap[i] = static_cast<unsigned char>(std::clamp(std::lround(I.bitmap[i] + noise(rng)), 0L, 255L));
      if (!tracker) {
        opt.tag_id = f.tag_id;
        tracker = makeTracker(set.camera, f.camera_mount, f.marker, opt);
      }
    }
  }
  std::size_t k = 0, lost = 0;
  std::vector<double> ms;  // per frame, for the median (far or steep tags need the slow full-resolution search)
  for (auto _ : state) {
    tracker->reset();
    const auto t0 = std::chrono::steady_clock::now();
    lost += tracker->track(frames[k++ % frames.size()]).status == TrackStatus::not_found ? 1 : 0;
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["not_found"] = static_cast<double>(lost) / static_cast<double>(state.iterations());
  state.counters["median_ms"] = median(ms);
  state.SetLabel(state.range(0) == 0 ? "our room" : "POV-Ray set");
}
BENCHMARK(BM_AcquireTag)->Arg(0)->Arg(1)->ArgName("povray")->Unit(benchmark::kMicrosecond);

// The paper scenario (7 followers, 10 s) closed through images of the shipped room scene, on
// range(1) threads.
void BM_ImageLoopRealTimeFactor(benchmark::State& state) {
  const char* type = state.range(0) == 0 ? "sphere" : "apriltag";
  const auto threads = static_cast<unsigned>(state.range(1));
  const Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
                                   {"sensor=image", std::string("marker.type=") + type, "duration_s=10"});
  double simulated = 0.0, pixels = 0.0, lost = 0.0;
  for (auto _ : state) {
    auto sensor = std::make_shared<ImageSensor>(
        ImageSensorConfig{sc.camera_model, sc.camera_mount, sc.marker, sc.render, sc.tracker, true, threads},
        sc.sim.followers);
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
  state.SetLabel(std::string(type) + ", room, 7 followers");
}
BENCHMARK(BM_ImageLoopRealTimeFactor)
    ->ArgsProduct({{0, 1}, {1, 2}})
    ->ArgNames({"marker", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()  // the real-time factor is simulated time over wall time, whatever the threads
    ->Iterations(1);

// One camera tracking its predecessor 1 m ahead in the room (both moving): the cost of a frame in
// tracking mode, render (ROI readout) + track.
void BM_TrackingModeFrame(benchmark::State& state) {
  const char* type = state.range(0) == 0 ? "sphere" : "apriltag";
  const Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
                                   {"sensor=image", std::string("marker.type=") + type});
  ImageSensor sensor(ImageSensorConfig{sc.camera_model, sc.camera_mount, sc.marker, sc.render, sc.tracker}, 1);
  const std::vector<Pose2> poses{Pose2{1.0, 0.1, 0.05}, Pose2{}};
  const std::vector<Command> commands{Command{0.3, 0.05}, Command{0.3, 0.0}};
  std::size_t lost = 0;
  lost += sensor.measure(poses, commands, 1, 0.0).visible ? 0 : 1;  // acquisition
  for (auto _ : state) lost += sensor.measure(poses, commands, 1, 0.0).visible ? 0 : 1;
  state.counters["lost"] = static_cast<double>(lost);
  state.counters["pixels_per_frame"] = sensor.meanPixelsRendered();
  state.SetLabel(std::string(type) + ", room, tracking");
}
BENCHMARK(BM_TrackingModeFrame)->Arg(0)->Arg(1)->ArgName("marker")->Unit(benchmark::kMicrosecond);

// Growth with the platoon's length: the image loop's cost per follower-step (one thread, sphere,
// the room, 3 s of the paper scenario's leader) for 1 to 50 followers, every follower starting at
// d_des straight behind its predecessor (so that each camera's task is the same whatever N). Flat
// means no term grows with the vehicles ahead: cameras draw only what they can see.
void BM_ImageLoopPerFollowerStep(benchmark::State& state) {
  Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
                             {"sensor=image", "marker.type=sphere", "duration_s=3"});
  const auto n = static_cast<std::size_t>(state.range(0));
  sc.sim.initial.assign(n, RelativeState{sc.sim.spec.d_des, 0.0, 0.0});
  sc.sim.followers = n;
  std::size_t follower_steps = 0;
  for (auto _ : state) {
    auto sensor = std::make_shared<ImageSensor>(
        ImageSensorConfig{sc.camera_model, sc.camera_mount, sc.marker, sc.render, sc.tracker, true, 1},
        sc.sim.followers);
    PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), sensor);
    while (!sim.done()) benchmark::DoNotOptimize(sim.step().followers.back().command);
    follower_steps += sim.totalSteps() * sc.sim.followers;
    state.counters["pixels_per_frame"] = sensor->meanPixelsRendered();
    state.counters["vehicles_drawn"] = sensor->meanVehiclesDrawn();
  }
  state.SetItemsProcessed(static_cast<int64_t>(follower_steps));
  state.counters["s_per_follower_step"] = benchmark::Counter(static_cast<double>(follower_steps),
                                                             benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetLabel(std::to_string(state.range(0)) + " followers");
}
BENCHMARK(BM_ImageLoopPerFollowerStep)
    ->Arg(1)
    ->Arg(7)
    ->Arg(25)
    ->Arg(50)
    ->ArgName("followers")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

// What a run video costs (issue 13: at most twice the run): the paper scenario through the room's
// images (7 followers, 10 s, the cores available), run by platoon-sim's runner with log.csv and no
// figures, without and then with --video (all cameras in the mosaic), in the same iteration.
void BM_ImageLoopVideoCost(benchmark::State& state) {
  if (videoFormats().empty()) {
    state.SkipWithError("this OpenCV writes no video");
    return;
  }
  const char* type = state.range(0) == 0 ? "sphere" : "apriltag";
  const Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
                                   {"sensor=image", std::string("marker.type=") + type, "duration_s=10"});
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("platoon-bench-video-" + std::to_string(::getpid()));
  const auto wall = [&](bool video) {
    std::filesystem::remove_all(dir);
    ExperimentOptions opt;
    opt.output_dir = (dir / "out").string();
    opt.plots = false;
    if (video) opt.video.path = (dir / "out" / ("run." + videoFormats().front())).string();
    const auto t0 = std::chrono::steady_clock::now();
    runExperiment(sc, opt);
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  double without = 0.0, with = 0.0;
  for (auto _ : state) {
    without = wall(false);
    with = wall(true);
  }
  std::filesystem::remove_all(dir);
  state.counters["without_video_s"] = without;
  state.counters["with_video_s"] = with;
  state.counters["video_cost_ratio"] = with / without;
  state.SetLabel(std::string(type) + ", room, 7 followers, 10 s, " + videoFormats().front());
}
BENCHMARK(BM_ImageLoopVideoCost)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("marker")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
