#pragma once
// One platoon-sim run: scenario -> closed loop -> results directory
//   log.csv, summary.json, scenario.yaml (resolved copy), and the four figures (optional).

#include <functional>
#include <memory>
#include <string>

#include "platoon/io/formats/scenario.hpp"
#include "platoon/io/formats/summary.hpp"
#include "platoon/io/output/plots.hpp"
#include "platoon/io/output/video_options.hpp"
#include "platoon/sim/image_sensor.hpp"
#include "platoon/sim/platoon_simulation.hpp"
#include "platoon/sim/run_metrics.hpp"

namespace platoon {

struct ExperimentOptions {
  std::string output_dir;            ///< results directory
  bool force{false};                 ///< replace results already in output_dir
  bool plots{true};                  ///< draw the figures with gnuplot
  std::string record_dir;            ///< image sensor: record every frame there (empty = no)
  std::string record_format{"png"};  ///< png or jpg
  /// Called about every simulated second with (fraction done [0, 1], simulated time [s]).
  std::function<void(double, double)> progress;
  /// Called after every control step (a bag recorder, say), and with every rendered frame (image sensor).
  std::function<void(const PlatoonStep&)> on_step;
  ImageSensor::FrameHook on_frame;
  /// A video of the run (run_video.hpp); path empty: none. Checked with the other outputs, before
  /// anything is written.
  VideoOptions video;
  /// Image sensor: threads rendering and tracking the followers (0: the cores available). With
  /// --record or on_frame the frames are made one after another, in order.
  unsigned threads{0};
};

struct ExperimentResult {
  RunMetrics metrics;
  LoopGainReport gains;
  RunTiming timing;
  PlotResult plots;  ///< ok == false with an empty message when plots were not requested
  std::string log_csv, summary_json, scenario_yaml;  ///< paths written
};

/// The files a run writes (what --force replaces).
const std::vector<std::string>& experimentOutputs();

/// Makes the sensor named by the scenario; an image sensor renders and tracks on `threads` threads
/// (0: the cores available; the results do not depend on it). @throws ConfigError for an unknown sensor.
std::unique_ptr<Sensor> makeSensor(const Scenario& scenario, unsigned threads = 1);

/// Runs the scenario and writes the results. @throws ConfigError for input/output problems (nothing
/// half-written is left behind).
ExperimentResult runExperiment(const Scenario& scenario, const ExperimentOptions& options);

/// The same with a closed loop the caller built from the scenario, whose followers may sense and
/// decide elsewhere (the ROS simulator node's are nodes). `camera`: the image sensor that renders
/// the followers' frames, if any (null for the ideal sensor).
ExperimentResult runExperiment(const Scenario& scenario, PlatoonSimulation& sim, ImageSensor* camera,
                               const ExperimentOptions& options);

}  // namespace platoon
