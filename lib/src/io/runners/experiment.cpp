#include "platoon/io/runners/experiment.hpp"
#include "platoon/core/stats.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "platoon/core/config_error.hpp"
#include "platoon/io/formats/step_log.hpp"
#include "platoon/io/output/frame_recorder.hpp"
#include "platoon/io/output/output_dir.hpp"
#include "platoon/io/output/run_video.hpp"
#include "platoon/sim/ideal_sensor.hpp"
#include "platoon/sim/image_sensor.hpp"

namespace platoon {

const std::vector<std::string>& experimentOutputs() {
  static const std::vector<std::string> files{"log.csv",
                                              "summary.json",
                                              "scenario.yaml",
                                              "figures.gp",
                                              "figures.log",
                                              "fig_distance_errors.png",
                                              "fig_heading_errors.png",
                                              "fig_distances.png",
                                              "fig_trajectories.png"};
  return files;
}

std::unique_ptr<Sensor> makeSensor(const Scenario& sc, unsigned threads) {
  if (sc.sensor == SensorType::ideal) return std::make_unique<IdealSensor>(sc.camera, sc.sensor_noise, sc.seed);
  return std::make_unique<ImageSensor>(
      ImageSensorConfig{sc.camera_model, sc.camera_mount, sc.marker, sc.render, sc.tracker, true, threads},
      sc.sim.followers);
}

namespace {

// What the run's video is checked against: the run's length and its own files in output_dir.
VideoContext videoContext(const Scenario& sc, const PlatoonSimulation& sim, bool image_sensor,
                          const ExperimentOptions& opt) {
  VideoContext c{sc.sim.followers, image_sensor,   static_cast<double>(sim.totalSteps()) * sim.period(),
                 opt.force,        opt.output_dir, {}};
  for (const std::string& f : experimentOutputs()) c.reserved.push_back(opt.output_dir + "/" + f);
  return c;
}

}  // namespace

ExperimentResult runExperiment(const Scenario& sc, const ExperimentOptions& opt) {
  const std::shared_ptr<Sensor> sensor = makeSensor(sc, opt.threads);
  PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), sensor);
  return runExperiment(sc, sim, dynamic_cast<ImageSensor*>(sensor.get()), opt);
}

ExperimentResult runExperiment(const Scenario& sc, PlatoonSimulation& sim, ImageSensor* camera,
                               const ExperimentOptions& opt) {
  const PpcController& controller = sim.controller();
  const double ss_from = sc.steady_state_from_s >= 0.0 ? sc.steady_state_from_s : defaultSteadyStateStart(controller);

  if (!opt.record_dir.empty() && !camera)
    throw ConfigError("--record", "needs the image sensor (--sensor image)", sc.source);
  // Every output is checked before any is touched.
  checkOutputDir(opt.output_dir, opt.force);
  if (!opt.record_dir.empty()) FrameRecorder::check(opt.record_dir, opt.force);
  const VideoContext video_context = videoContext(sc, sim, camera != nullptr, opt);
  if (!opt.video.path.empty()) checkVideoOptions(opt.video, video_context);
  prepareOutputDir(opt.output_dir, opt.force, experimentOutputs());
  std::unique_ptr<FrameRecorder> recorder;
  if (!opt.record_dir.empty())
    recorder = std::make_unique<FrameRecorder>(opt.record_dir, sc, opt.force, opt.record_format);
  std::optional<RunVideo> video;
  if (!opt.video.path.empty()) video.emplace(opt.video, video_context, sc, sim);
  if (camera && (recorder || opt.on_frame))
    camera->setFrameHook([&](const ImageSensor::FrameInfo& info, const vpImage<unsigned char>& I) {
      if (recorder) recorder->record(info, I);
      if (opt.on_frame) opt.on_frame(info, I);
    });
  // The hook refers to this call's recorder and options: the caller's camera must not keep it.
  struct HookReset {
    ImageSensor* camera;
    ~HookReset() {
      if (camera) camera->setFrameHook(nullptr);
    }
  } hook_reset{camera};
  ExperimentResult res;
  res.log_csv = opt.output_dir + "/log.csv";
  res.summary_json = opt.output_dir + "/summary.json";
  res.scenario_yaml = opt.output_dir + "/scenario.yaml";
  res.gains = analyzeLoopGains(controller, sim.period());

  AtomicFile log(res.log_csv);
  StepLogWriter writer(log.stream(), controller);
  RunMetricsAccumulator metrics(controller, sc.sim.followers, ss_from);
  metrics.reserve(sim.totalSteps() * sc.sim.followers);
  const auto every = static_cast<std::size_t>(std::max(1.0, std::round(sc.sim.control_rate_hz)));

  const auto start = std::chrono::steady_clock::now();
  while (!sim.done()) {
    const PlatoonStep& step = sim.step();
    writer.write(step);
    metrics.add(step);
    if (video) video->add(step, camera);
    if (opt.on_step) opt.on_step(step);
    if (opt.progress && step.index % every == 0)
      opt.progress(static_cast<double>(step.index) / static_cast<double>(sim.totalSteps()), step.t);
  }
  writer.flush();
  log.commit();
  if (recorder) recorder->finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (opt.progress) opt.progress(1.0, sc.sim.duration_s);

  res.metrics = metrics.metrics();
  res.timing.wall_time_s = wall;
  res.timing.real_time_factor = wall > 0.0 ? sc.sim.duration_s / wall : 0.0;
  if (camera) {
    res.timing.render_ms_median = median(camera->timing().render_ms);
    res.timing.track_ms_median = median(camera->timing().track_ms);
  }
  writeTextFile(res.scenario_yaml, toYaml(sc));
  writeTextFile(res.summary_json, summaryJson(sc, res.metrics, res.gains, res.timing));
  if (video) video->finish();  // last: a video is there only if the run's own files are
  if (opt.plots) res.plots = plotPaperFigures(opt.output_dir, sc);
  return res;
}

}  // namespace platoon
