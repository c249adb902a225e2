// platoon-accuracy: tracker accuracy on rendered, noisy 640x480 frames over a grid of range,
// bearing and marker yaw; prints a Markdown table per marker and the summary against the targets.
// With --dataset DIR: the same figures on a labelled set of frames (io/runners/labelled_dataset.hpp), for
// the project's trackers and, on the set's AprilTag frames, vpDetectorAprilTag with its defaults.
// Everything is computed before anything is printed: an error is one line on stderr, exit code 2
// (1 for an internal error).
// --scene void (the default): the markers alone on grey, linear response; --scene
// room: the scenario's room, mounts and camera response, the predecessor's body under its marker.

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "app_main.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/io/formats/scenario.hpp"
#include "platoon/io/output/output_dir.hpp"
#include "platoon/io/runners/accuracy_grid.hpp"
#include "platoon/io/runners/labelled_dataset.hpp"

namespace {

/// "median / max" with `digits` decimals, or "-" when nothing was detected (no error to state).
std::string medianMax(const platoon::AccuracyStats& st, double median, double max, int digits) {
  if (st.valid_in_view == 0) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f / %.*f", digits, median, digits, max);
  return b;
}

std::string rangeErr(const platoon::AccuracyStats& st) {
  return medianMax(st, st.range_err_median_pct, st.range_err_max_pct, 2);
}
std::string bearingErr(const platoon::AccuracyStats& st) {
  return medianMax(st, st.bearing_err_median_deg, st.bearing_err_max_deg, 3);
}

void printDatasetRow(const char* who, const platoon::AccuracyStats& st) {
  char pct[32] = "-";
  if (st.in_view)
    std::snprintf(pct, sizeof pct, "%.1f",
                  100.0 * static_cast<double>(st.valid_in_view) / static_cast<double>(st.in_view));
  std::printf("| %s | %zu | %zu | %s | %s | %s | %zu | %zu |\n", who, st.samples, st.in_view, pct, rangeErr(st).c_str(),
              bearingErr(st).c_str(), st.gross_errors_in_view, st.valid_not_in_view);
}

std::string exact(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

void writePerFrame(std::ostream& out, const char* who, const platoon::LabelledDataset& set,
                   const platoon::DatasetRun& run) {
  for (std::size_t i = 0; i < run.samples.size(); ++i) {
    const auto& s = run.samples[i];
    out << who << ',' << set.frames[run.frame[i]].image_path << ',' << s.fully_in_view << ',' << exact(s.range_m) << ','
        << exact(s.bearing_rad) << ',' << platoon::toString(s.measured.status) << ',';
    if (s.measured.valid())
      out << exact(s.measured.range) << ',' << exact(s.measured.bearing);
    else
      out << ',';
    out << '\n';
  }
}

int runDataset(const std::string& dir, const std::string& camera_name, double noise, unsigned seed,
               const platoon::TrackerOptions& tracker, const std::string& per_frame) {
  if (!per_frame.empty()) {  // checked before the run: never replaced, and writable
    if (std::filesystem::exists(per_frame))
      throw platoon::ConfigError("", "exists (platoon-accuracy does not replace it: remove it or name another)",
                                 per_frame);
    platoon::checkOutputFile(per_frame, false);
  }
  const platoon::LabelledDataset set = platoon::loadLabelledDataset(dir, camera_name);
  bool any_tag = false;
  for (const auto& f : set.frames) any_tag = any_tag || f.marker.type == platoon::MarkerType::apriltag;
  const auto ours = platoon::runOnDataset(set, platoon::DatasetDetector::platoon, tracker, noise, seed);
  platoon::DatasetRun visp;
  if (any_tag) visp = platoon::runOnDataset(set, platoon::DatasetDetector::visp_tag_defaults, tracker, noise, seed);
  if (!per_frame.empty()) {
    platoon::AtomicFile out(per_frame);
    out.stream() << "detector,file,fully_in_view,range_m,bearing_rad,status,range_meas_m,bearing_meas_rad\n";
    writePerFrame(out.stream(), "platoon", set, ours);
    if (any_tag) writePerFrame(out.stream(), "visp_defaults", set, visp);
    out.commit();
  }
  std::printf("\n%s: %zu frames, noise sigma %.1f (seed %u), each frame tracked on its own\n\n", dir.c_str(),
              set.frames.size(), noise, seed);
  std::printf(
      "| detector | frames | fully in view | detected [%%] | range err median / max [%%] | "
      "bearing err median / max [deg] | wrong (> 10 %%) | valid while not in view |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  printDatasetRow("platoon", platoon::summarize(ours.samples));
  if (any_tag) printDatasetRow("vpDetectorAprilTag defaults (AprilTag frames)", platoon::summarize(visp.samples));
  std::printf(
      "\nOver the fully-in-view frames; wrong = valid with range off by more than 10 %%; "
      "- = nothing detected.\n");
  return 0;
}

// One marker's grid as a Markdown table, one row per range, and the totals.
void printGridTable(const std::string& name, const platoon::MarkerSpec& marker, const std::string& scene, double noise,
                    const std::vector<platoon::AccuracySample>& samples) {
  // Per range row: median / max |range error| [%] and |bearing error| [deg] over the in-view samples.
  std::printf("\n%s (%s), %s, noise sigma %.1f, %zu frames\n\n", name.c_str(),
              marker.type == platoon::MarkerType::sphere ? "R = 0.05 m" : "36h11, 0.16 m black square", scene.c_str(),
              noise, samples.size());
  std::printf("| range [m] | in view | detected | range err median / max [%%] | bearing err median / max [deg] |\n");
  std::printf("|---:|---:|---:|---:|---:|\n");
  std::map<double, std::vector<platoon::AccuracySample>> rows;
  for (const auto& s : samples) rows[std::round(s.range_m * 100) / 100].push_back(s);
  for (const auto& [r, v] : rows) {
    const auto st = platoon::summarize(v);
    std::printf("| %.2f | %zu | %zu | %s | %s |\n", r, st.in_view, st.valid_in_view, rangeErr(st).c_str(),
                bearingErr(st).c_str());
  }
  const auto st = platoon::summarize(samples);
  std::printf("| **all** | %zu | %zu | **%s** | **%s** |\n\n", st.in_view, st.valid_in_view, rangeErr(st).c_str(),
              bearingErr(st).c_str());
  std::printf("valid while not fully in view: %zu; valid anywhere off by > 10 %%: %zu (worst %.1f %%)\n",
              st.valid_not_in_view, st.gross_errors, st.max_range_err_pct_any);
}

int run(int argc, char** argv) {
  CLI::App app{"Tracker accuracy against ground truth on rendered frames"};
  std::string marker_name = "both";
  double noise = 2.0;
  int frames = 2;
  double decimate = 2.0;
  std::string scene = "void", scenario_file;  // default: the installed paper scenario
  std::string dataset, camera_name, per_frame;
  unsigned seed = 1;
  auto* dataset_opt =
      app.add_option("--dataset", dataset, "Labelled frames: DIR with ground_truth.csv, camera.xml and the images");
  app.add_option("--marker", marker_name, "sphere, apriltag or both (grid)")
      ->check(CLI::IsMember({"sphere", "apriltag", "both"}))
      ->excludes(dataset_opt);
  app.add_option("--noise", noise, "Sensor noise sigma [grey levels]")->check(platoon::app::NonNegativeFinite);
  app.add_option("--frames", frames, "Noise draws per grid point (grid)")
      ->check(CLI::Range(1, 100))
      ->excludes(dataset_opt);
  app.add_option("--quad-decimate", decimate, "AprilTag quad_decimate")
      ->check(platoon::app::FiniteNumber & CLI::Range(1.0, 8.0));
  app.add_option("--camera-name", camera_name, "Camera in DIR/camera.xml; default: the file's only camera")
      ->needs(dataset_opt);
  app.add_option("--seed", seed, "Noise seed (--dataset)")->needs(dataset_opt);
  app.add_option("--per-frame", per_frame, "Write one CSV row per frame and detector (--dataset)")->needs(dataset_opt);
  app.add_option("--scene", scene, "void (markers on grey, linear) or room (the scenario's world and mounts) (grid)")
      ->check(CLI::IsMember({"void", "room"}))
      ->capture_default_str()
      ->excludes(dataset_opt);
  app.add_option("--scenario", scenario_file,
                 "Scenario giving the room, the camera response and the mounts (--scene room)")
      ->default_str("<data>/scenarios/paper.yaml")
      ->excludes(dataset_opt);
  if (const auto done = platoon::app::parseCommandLine(app, argc, argv)) return *done;
  if (!dataset.empty()) {
    platoon::TrackerOptions tracker;
    tracker.quad_decimate = decimate;
    return runDataset(dataset, camera_name, noise, seed, tracker, per_frame);
  }
  const platoon::CameraModel camera = platoon::defaultCamera();
  platoon::RenderOptions render = platoon::voidTestPattern();
  platoon::TrackerOptions tracker;
  tracker.quad_decimate = decimate;
  platoon::AccuracyGridSpec grid;
  grid.frames_per_point = frames;
  if (scene == "room" && scenario_file.empty()) scenario_file = platoon::app::dataDir() + "/scenarios/paper.yaml";
  if (scene == "room") {
    const platoon::Scenario sc = platoon::loadScenario(scenario_file, {"render.scene=room"});
    render = sc.render;
    grid.camera_mount = sc.camera_mount;
  }
  render.response.noise_sigma = noise;
  tracker.response = render.response.curve.spec();  // the renderer's own camera response
  // Every marker is loaded before the first table is printed: a bad scenario writes nothing.
  std::vector<std::pair<std::string, platoon::MarkerSpec>> markers;
  for (const char* name : {"sphere", "apriltag"}) {
    if (marker_name != "both" && marker_name != name) continue;
    platoon::MarkerSpec marker;
    platoon::parseMarkerType(name, marker.type);
    if (scene == "room") marker = platoon::loadScenario(scenario_file, {std::string("marker.type=") + name}).marker;
    markers.emplace_back(name, marker);
  }
  for (const auto& [name, marker] : markers)
    printGridTable(name, marker, scene, noise, platoon::runAccuracyGrid(camera, marker, render, tracker, grid));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return platoon::app::runMain("platoon-accuracy", [&] { return run(argc, argv); });
}
