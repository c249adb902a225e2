// platoon-accuracy: tracker accuracy on rendered, noisy 640x480 frames over a grid of range,
// bearing and marker yaw; prints a Markdown table per marker and the summary against the targets.
// With --dataset DIR: the same figures on a labelled set of frames (sim/labelled_dataset.hpp), for
// the project's trackers and, on AprilTag frames, vpDetectorAprilTag with its defaults.
// --scene void: the markers alone on grey, linear response (the grid as it always was); --scene
// room: the scenario's room, mounts and camera response, the predecessor's body under its marker.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <map>

#include "platoon/core/config_error.hpp"
#include "platoon/io/scenario.hpp"
#include "platoon/sim/accuracy_grid.hpp"
#include "platoon/sim/labelled_dataset.hpp"

namespace {

void printDatasetRow(const char* who, const platoon::AccuracyStats& st) {
  const double detected = st.in_view ? 100.0 * static_cast<double>(st.valid_in_view) / static_cast<double>(st.in_view) : 0.0;
  std::printf("| %s | %zu | %zu | %.1f | %.2f / %.2f | %.3f / %.3f | %zu | %zu |\n", who, st.samples, st.in_view,
              detected, st.range_err_median_pct, st.range_err_max_pct, st.bearing_err_median_deg, st.bearing_err_max_deg,
              st.gross_errors_in_view, st.valid_not_in_view);
}

void writePerFrame(std::ofstream& out, const char* who, const platoon::LabelledDataset& set,
                   const std::vector<platoon::AccuracySample>& samples) {
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const auto& s = samples[k];
    out << who << ',' << set.frames[k].image_path << ',' << s.fully_in_view << ',' << s.range_m << ',' << s.bearing_rad
        << ',' << platoon::toString(s.measured.status) << ',';
    if (s.measured.valid()) out << s.measured.range << ',' << s.measured.bearing;
    else out << ',';
    out << '\n';
  }
}

int runDataset(const std::string& dir, const std::string& camera_name, double noise, unsigned seed,
               const platoon::TrackerOptions& tracker, const std::string& per_frame) {
  const platoon::LabelledDataset set = platoon::loadLabelledDataset(dir, camera_name);
  bool all_tags = !set.frames.empty();
  for (const auto& f : set.frames) all_tags = all_tags && f.marker.type == platoon::MarkerType::apriltag;
  std::printf("\n%s: %zu frames, noise sigma %.1f (seed %u), each frame tracked on its own\n\n", dir.c_str(),
              set.frames.size(), noise, seed);
  std::printf("| detector | frames | fully in view | detected [%%] | range err median / max [%%] | "
              "bearing err median / max [deg] | wrong (> 10 %%) | valid while not in view |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  std::ofstream out;
  if (!per_frame.empty()) {
    out.open(per_frame);
    if (!out) throw platoon::ConfigError("--per-frame", "cannot write", per_frame);
    out << "detector,file,fully_in_view,range_m,bearing_rad,status,range_meas_m,bearing_meas_rad\n";
  }
  const auto ours = platoon::runOnDataset(set, platoon::DatasetDetector::platoon, tracker, noise, seed);
  printDatasetRow("platoon", platoon::summarize(ours));
  if (out.is_open()) writePerFrame(out, "platoon", set, ours);
  if (all_tags) {
    const auto visp = platoon::runOnDataset(set, platoon::DatasetDetector::visp_tag_defaults, tracker, noise, seed);
    printDatasetRow("vpDetectorAprilTag defaults", platoon::summarize(visp));
    if (out.is_open()) writePerFrame(out, "visp_defaults", set, visp);
  }
  std::printf("\nOver the fully-in-view frames; wrong = valid with range off by more than 10 %%.\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Tracker accuracy against ground truth on rendered frames"};
  std::string marker_name = "both";
  double noise = 2.0;
  int frames = 2;
  double decimate = 2.0;
  std::string scene = "void", scenario_file = std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml";
  app.add_option("--marker", marker_name, "sphere, apriltag or both")->check(CLI::IsMember({"sphere", "apriltag", "both"}));
  app.add_option("--noise", noise, "Sensor noise sigma [grey levels]")->check(CLI::NonNegativeNumber);
  app.add_option("--frames", frames, "Noise draws per grid point")->check(CLI::Range(1, 100));
  app.add_option("--quad-decimate", decimate, "AprilTag quad_decimate")->check(CLI::Range(1.0, 8.0));
  std::string dataset, camera_name = "povray", per_frame;
  unsigned seed = 1;
  app.add_option("--dataset", dataset, "Labelled frames: DIR with ground_truth.csv, camera.xml and the images");
  app.add_option("--camera-name", camera_name, "Camera in DIR/camera.xml (--dataset)");
  app.add_option("--seed", seed, "Noise seed (--dataset)");
  app.add_option("--per-frame", per_frame, "Write one CSV row per frame and detector (--dataset)");
  app.add_option("--scene", scene, "void (markers on grey, linear) or room (the scenario's world and mounts)")
      ->check(CLI::IsMember({"void", "room"}))->capture_default_str();
  app.add_option("--scenario", scenario_file, "Scenario giving the room, the camera response and the mounts (--scene room)")
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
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
    if (scene == "room") {
      const platoon::Scenario sc = platoon::loadScenario(scenario_file, {"render.scene=room"});
      render = sc.render;
      grid.camera_mount = sc.camera_mount;
    }
    render.response.noise_sigma = noise;
    tracker.response = render.response.curve.spec();  // the renderer's own camera response
    for (const char* name : {"sphere", "apriltag"}) {
      if (marker_name != "both" && marker_name != name) continue;
      platoon::MarkerSpec marker;
      platoon::parseMarkerType(name, marker.type);
      if (scene == "room") marker = platoon::loadScenario(scenario_file, {std::string("marker.type=") + name}).marker;
      const auto samples = platoon::runAccuracyGrid(camera, marker, render, tracker, grid);
      // Per range row: median / max |range error| [%] and |bearing error| [deg] over the in-view samples.
      std::printf("\n%s (%s), %s, noise sigma %.1f, %zu frames\n\n", name,
                  marker.type == platoon::MarkerType::sphere ? "R = 0.05 m" : "36h11, 0.16 m black square", scene.c_str(),
                  noise, samples.size());
      std::printf("| range [m] | in view | detected | range err median / max [%%] | bearing err median / max [deg] |\n");
      std::printf("|---:|---:|---:|---:|---:|\n");
      std::map<double, std::vector<platoon::AccuracySample>> rows;
      for (const auto& s : samples) rows[std::round(s.range_m * 100) / 100].push_back(s);
      for (const auto& [r, v] : rows) {
        const auto st = platoon::summarize(v);
        std::printf("| %.2f | %zu | %zu | %.2f / %.2f | %.3f / %.3f |\n", r, st.in_view, st.valid_in_view,
                    st.range_err_median_pct, st.range_err_max_pct, st.bearing_err_median_deg, st.bearing_err_max_deg);
      }
      const auto st = platoon::summarize(samples);
      std::printf("| **all** | %zu | %zu | **%.2f / %.2f** | **%.3f / %.3f** |\n\n", st.in_view, st.valid_in_view,
                  st.range_err_median_pct, st.range_err_max_pct, st.bearing_err_median_deg, st.bearing_err_max_deg);
      std::printf("valid while not fully in view: %zu; valid anywhere off by > 10 %%: %zu (worst %.1f %%)\n",
                  st.valid_not_in_view, st.gross_errors, st.max_range_err_pct_any);
    }
  } catch (const platoon::ConfigError& e) {
    std::fprintf(stderr, "platoon-accuracy: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
