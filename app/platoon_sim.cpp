// platoon-sim: runs a platoon scenario in closed loop and writes log.csv, summary.json, the resolved
// scenario and the paper's figures. Exit codes: 0 done, 2 usage or input error, 3 with --strict
// when a guarantee was broken (funnel violation, collision, connectivity break or NaN command),
// 1 internal error.

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "app_main.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/core/thread_pool.hpp"
#include "platoon/io/output/frame_recorder.hpp"
#include "platoon/io/output/output_dir.hpp"
#include "platoon/io/runners/experiment.hpp"
#ifdef PLATOON_WITH_ROS
#include "platoon_ros/bag_recorder.hpp"
#endif

namespace {

constexpr int kGuaranteeBroken = 3;

void warnAboutGains(const platoon::LoopGainReport& g, const platoon::Scenario& sc) {
  // A discrete loop x[k+1] = (1 - gT) x[k] oscillates for gT > 1 and diverges for gT > 2.
  if (g.bearing_gain_per_step > 1.0)
    std::cerr << "platoon-sim: warning: bearing loop gain per step " << g.bearing_gain_per_step << " > 1 at "
              << sc.sim.control_rate_hz << " Hz: expect oscillation; lower k_beta\n";
  if (g.distance_gain_per_step > 1.0)
    std::cerr << "platoon-sim: warning: distance loop gain per step " << g.distance_gain_per_step << " > 1 at "
              << sc.sim.control_rate_hz << " Hz: expect oscillation; lower k_d\n";
  platoon::LeaderManeuver m = platoon::makeLeaderManeuver(sc);
  if (m.maxSpeed() > g.max_follow_speed)
    std::cerr << "platoon-sim: warning: leader speed up to " << m.maxSpeed()
              << " m/s, but with k_d = " << sc.sim.gains.k_d << " a follower reaches only " << g.max_follow_speed
              << " m/s at 90% of its funnel: raise k_d\n";
}

// The command line, as given.
struct SimCommandLine {
  std::string scenario_file;  // default: the installed paper scenario
  std::string output_dir;
  std::size_t followers = 0;
  double duration = 0.0;
  std::string seed;  // checked by the scenario reader, which refuses what does not fit (CLI11 clamps)
  bool no_plots = false, force = false, quiet = false, strict = false;
  std::string sensor, marker, record_dir, record_format = "png", record_bag;
  std::vector<std::string> overrides;
  unsigned threads = platoon::ThreadPool::hardwareThreads();
  platoon::VideoOptions video;
};

void addOptions(CLI::App& app, SimCommandLine& c) {
  app.add_option("scenario", c.scenario_file, "Scenario YAML file")->default_str("<data>/scenarios/paper.yaml");
  app.add_option("-o,--output", c.output_dir, "Results directory (default: results/<scenario file name>)");
  app.add_option("--followers", c.followers, "Number of followers N (overrides the scenario)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--duration", c.duration, "Simulated time [s] (overrides the scenario)")
      ->check(platoon::app::PositiveFinite);
  app.add_option("--seed", c.seed, "Random seed, a whole number >= 0 (overrides the scenario)");
  app.add_option("--set", c.overrides, "Override a scenario key, e.g. --set k_d=0.3 --set leader.segments.0.v=0.2")
      ->allow_extra_args(false);  // one KEY=VALUE per --set, so a scenario file after it is not swallowed
  app.add_option("--sensor", c.sensor, "ideal (geometry) or image (render -> track); overrides the scenario")
      ->check(CLI::IsMember(platoon::sensorTypeNames()));
  app.add_option("--marker", c.marker, "Marker for the image sensor; overrides the scenario")
      ->check(CLI::IsMember({"sphere", "apriltag"}));
  app.add_option("--record", c.record_dir, "Record every camera frame and its ground truth in DIR (image sensor)");
  app.add_option("--record-format", c.record_format, "png (lossless) or jpg (quality 80)")
      ->check(CLI::IsMember({"png", "jpg"}))
      ->capture_default_str();
  app.add_option(
      "--record-bag", c.record_bag,
      "Record the cameras, CameraInfo, ground truth and commands in a rosbag (image sensor; /robotN/... topics)");
  app.add_option("--threads", c.threads,
                 "Image sensor: threads rendering and tracking the followers (default: the cores available; "
                 "the results do not depend on it)")
      ->check(CLI::Range(1u, 256u))
      ->capture_default_str();
  CLI::Option* video = platoon::app::addVideoOptions(
      app, c.video, "the platoon from above, the cameras' frames (image sensor) and one follower's funnels");
  app.add_option("--video-cameras", c.video.cameras,
                 "Followers whose camera frames the video shows, e.g. 1,3 (default: all)")
      ->delimiter(',')
      ->needs(video);
  app.add_option("--video-follower", c.video.follower, "Follower whose funnels the video's strip shows")
      ->capture_default_str()
      ->needs(video);
  app.add_flag("--no-plots", c.no_plots, "Do not draw the figures");
  app.add_flag("--force", c.force, "Replace results already in the output directory (and the video's files)");
  app.add_flag("-q,--quiet", c.quiet, "No progress on stderr");
  app.add_flag("--strict", c.strict, "Exit with code 3 if a guarantee was broken");
}

// The options that override scenario keys, as --set assignments after the user's own.
std::vector<std::string> scenarioOverrides(const SimCommandLine& c) {
  std::vector<std::string> overrides = c.overrides;
  if (c.followers > 0) overrides.push_back("followers=" + std::to_string(c.followers));
  if (c.duration > 0.0) {
    std::ostringstream d;
    d.precision(17);
    d << c.duration;
    overrides.push_back("duration_s=" + d.str());
  }
  if (!c.seed.empty()) overrides.push_back("seed=" + c.seed);
  if (!c.sensor.empty()) overrides.push_back("sensor=" + c.sensor);
  if (!c.marker.empty()) overrides.push_back("marker.type=" + c.marker);
  return overrides;
}

void printResults(const platoon::Scenario& sc, const platoon::ExperimentResult& res, const std::string& output_dir,
                  const std::string& record_bag, const std::string& video) {
  const auto& m = res.metrics;
  const bool image = sc.sensor == platoon::SensorType::image;
  std::cout << "scenario            " << sc.name << " (" << sc.source << ")\n"
            << "followers           " << sc.sim.followers << ", " << sc.sim.duration_s << " s at "
            << sc.sim.control_rate_hz << " Hz, sensor " << platoon::toString(sc.sensor)
            << (image ? std::string(" (") + platoon::toString(sc.marker.type) + ")" : "") << "\n"
            << "funnel violations   " << m.funnel_violations << "\n"
            << "collisions          " << m.collisions << "\n"
            << "connectivity breaks " << m.connectivity_breaks << "\n"
            << "nan commands        " << m.nan_commands << "\n"
            << "distance range      " << m.min_distance_m << " .. " << m.max_distance_m << " m\n"
            << "steady state (t >= " << m.steady_state_from_s << " s): max |e_d| = " << m.steady_state_max_abs_e_d_m
            << " m, max |e_beta| = " << platoon::rad2deg(m.steady_state_max_abs_e_beta_rad) << " deg\n"
            << "peak commands       |v| = " << m.max_abs_v << " m/s, |omega| = " << m.max_abs_omega << " rad/s\n"
            << "real-time factor    " << res.timing.real_time_factor << "\n";
  if (image)
    std::cout << "measurement error   range median " << m.range_error_median_m << " m, max " << m.range_error_max_m
              << " m; bearing median " << platoon::rad2deg(m.bearing_error_median_rad) << " deg, max "
              << platoon::rad2deg(m.bearing_error_max_rad) << " deg\n"
              << "frames lost         " << m.frames_marker_lost << " of " << m.follower_steps << "\n"
              << "per frame           render " << res.timing.render_ms_median << " ms, track "
              << res.timing.track_ms_median << " ms (medians)\n";
  std::cout << "results             " << output_dir << "/ (log.csv, summary.json, scenario.yaml"
            << (res.plots.ok ? ", fig_*.png" : "") << ")" << (record_bag.empty() ? "" : ", " + record_bag)
            << (video.empty() ? "" : ", " + video) << "\n";
}

int run(int argc, char** argv) {
  CLI::App app{"Closed-loop simulation of a vision-based platoon under prescribed performance control"};
  SimCommandLine cl;
  addOptions(app, cl);
  if (const auto done = platoon::app::parseCommandLine(app, argc, argv)) return *done;

  const std::string scenario_file =
      cl.scenario_file.empty() ? platoon::app::dataDir() + "/scenarios/paper.yaml" : cl.scenario_file;
  const platoon::Scenario sc = platoon::loadScenario(scenario_file, scenarioOverrides(cl));
  platoon::ExperimentOptions opt;
  opt.output_dir =
      cl.output_dir.empty() ? "results/" + std::filesystem::path(scenario_file).stem().string() : cl.output_dir;
  opt.force = cl.force;
  opt.plots = !cl.no_plots;
  opt.record_dir = cl.record_dir;
  opt.record_format = cl.record_format;
  opt.threads = cl.threads;
  opt.video = cl.video;
#ifdef PLATOON_WITH_ROS
  std::unique_ptr<platoon::BagRecorder> bag;
  if (!cl.record_bag.empty()) {
    if (sc.sensor != platoon::SensorType::image)
      throw platoon::ConfigError("--record-bag", "needs the image sensor (--sensor image)", sc.source);
    // Every output is checked before any is written.
    platoon::checkOutputDir(opt.output_dir, cl.force);
    if (!cl.record_dir.empty()) platoon::FrameRecorder::check(cl.record_dir, cl.force);
    bag = std::make_unique<platoon::BagRecorder>(cl.record_bag, sc.camera_model, cl.force);
    opt.on_frame = [&](const platoon::ImageSensor::FrameInfo& info, const vpImage<unsigned char>& I) {
      bag->frame(info, I);
    };
    opt.on_step = [&](const platoon::PlatoonStep& step) { bag->step(step); };
  }
#else
  if (!cl.record_bag.empty())
    throw platoon::ConfigError("--record-bag", "needs platoon-sim built with ROS (this one was built without ROS)");
#endif
  const auto start = std::chrono::steady_clock::now();
  auto last = start;
  if (!cl.quiet) {
    // Only long runs report progress, once a wall-clock second.
    opt.progress = [&](double fraction, double t) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::seconds(1) && fraction < 1.0) return;
      if (fraction >= 1.0 && now - start < std::chrono::seconds(1)) return;
      last = now;
      std::fprintf(stderr, "platoon-sim: %5.1f%%  t = %.1f / %.1f s\n", 100.0 * fraction, t, sc.sim.duration_s);
    };
  }
  warnAboutGains(
      platoon::analyzeLoopGains(platoon::PpcController(sc.sim.spec, sc.sim.gains), 1.0 / sc.sim.control_rate_hz), sc);
  const auto res = platoon::runExperiment(sc, opt);
#ifdef PLATOON_WITH_ROS
  if (bag) bag->finish();
#endif
  if (opt.plots && !res.plots.ok) std::cerr << "platoon-sim: warning: " << res.plots.message << "\n";
  printResults(sc, res, opt.output_dir, cl.record_bag, cl.video.path);
  const auto& m = res.metrics;
  const bool broken = m.funnel_violations || m.collisions || m.connectivity_breaks || m.nan_commands;
  return cl.strict && broken ? kGuaranteeBroken : 0;
}

}  // namespace

int main(int argc, char** argv) {
  return platoon::app::runMain("platoon-sim", [&] { return run(argc, argv); });
}
