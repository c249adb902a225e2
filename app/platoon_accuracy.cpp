// platoon-accuracy: tracker accuracy on rendered, noisy 640x480 frames over a grid of range,
// bearing and marker yaw; prints a Markdown table per marker and the summary against the targets.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <map>

#include "platoon/core/config_error.hpp"
#include "platoon/sim/accuracy_grid.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Tracker accuracy against ground truth on rendered frames"};
  std::string marker_name = "both";
  double noise = 2.0;
  int frames = 2;
  double decimate = 2.0;
  app.add_option("--marker", marker_name, "sphere, apriltag or both")->check(CLI::IsMember({"sphere", "apriltag", "both"}));
  app.add_option("--noise", noise, "Sensor noise sigma [grey levels]")->check(CLI::NonNegativeNumber);
  app.add_option("--frames", frames, "Noise draws per grid point")->check(CLI::Range(1, 100));
  app.add_option("--quad-decimate", decimate, "AprilTag quad_decimate")->check(CLI::Range(1.0, 8.0));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    const platoon::CameraModel camera = platoon::defaultCamera();
    platoon::RenderOptions render;
    render.noise_sigma = noise;
    platoon::TrackerOptions tracker;
    tracker.quad_decimate = decimate;
    tracker.response = "linear";  // the void renderer's frames
    platoon::AccuracyGridSpec grid;
    grid.frames_per_point = frames;
    for (const char* name : {"sphere", "apriltag"}) {
      if (marker_name != "both" && marker_name != name) continue;
      platoon::MarkerSpec marker;
      platoon::parseMarkerType(name, marker.type);
      const auto samples = platoon::runAccuracyGrid(camera, marker, render, tracker, grid);
      // Per range row: median / max |range error| [%] and |bearing error| [deg] over the in-view samples.
      std::printf("\n%s (%s), noise sigma %.1f, %zu frames\n\n", name,
                  marker.type == platoon::MarkerType::sphere ? "R = 0.05 m" : "36h11, 0.16 m black square", noise,
                  samples.size());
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
