// platoon-track: replays recorded camera footage through a marker tracker (and optionally the
// follower's PPC controller) and writes track.csv, summary.json, plots and overlays.
// Exit codes: 0 done, 2 usage or input error (nothing written), 1 internal error.

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app_main.hpp"
#include "platoon/camera/camera_response.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/io/runners/track_run.hpp"
#include "platoon/io/sources/image_sequence.hpp"
#include "platoon/render/textures.hpp"
#ifdef PLATOON_WITH_ROS
#include "platoon_ros/bag_source.hpp"
#endif

namespace {

// An id outside the family would never be detected: every frame would read not_found.
void checkTag(platoon::TagFamily family, int id) {
  const int codes = platoon::aprilTagCodes(family);
  if (id >= codes)
    throw platoon::ConfigError("--tag-id", "family " + std::string(platoon::toString(family)) + " has ids 0.." +
                                               std::to_string(codes - 1) + " (got " + std::to_string(id) + ")");
}

bool isBag(const std::string& input) { return std::filesystem::path(input).extension() == ".bag"; }

// A .bag input: its camera topic as the frame source (ROS builds only).
void openBag(platoon::TrackOptions& o, const std::string& topic) {
#ifdef PLATOON_WITH_ROS
  if (topic.empty()) {
    std::string list;
    for (const std::string& t : platoon::bagImageTopics(o.input)) list += (list.empty() ? "" : ", ") + t;
    throw platoon::ConfigError(
        "--topic",
        "is required for a rosbag input (" +
            (list.empty() ? std::string("it holds no sensor_msgs/Image topic") : "its image topics: " + list) + ")",
        o.input);
  }
  o.open_source = [input = o.input, topic] { return std::make_unique<platoon::BagFrameSource>(input, topic); };
#else
  static_cast<void>(topic);
  throw platoon::ConfigError("", "a rosbag input needs platoon-track built with ROS (this one was built without ROS)",
                             o.input);
#endif
}

// The command line, as given.
struct TrackCommandLine {
  platoon::TrackOptions o;
  std::string marker = "apriltag", topic, tag_family = platoon::toString(platoon::MarkerSpec{}.tag_family);
  bool quiet = false, no_plots = false;
};

void addOptions(CLI::App& app, TrackCommandLine& c) {
  app.add_option("-i,--input", c.o.input,
                 "Image pattern (frames/image-%04d.png: every index from the first file to the last, consecutive files "
                 "at most " +
                     std::to_string(platoon::kMaxIndexGap) +
                     " apart), directory, video file or rosbag (.bag, with --topic)")
      ->required();
  app.add_option("--topic", c.topic, "Image topic of a rosbag input, e.g. /robot1/camera/image_raw");
  app.add_option("--camera", c.o.camera_file,
                 "Camera file: ViSP .xml or OpenCV .yml/.yaml (a rosbag's own CameraInfo if not given)");
  app.add_option("--camera-name", c.o.camera_name, "Camera name in a ViSP file (needed only if it holds several)");
  app.add_option("--range", c.o.range_m, "Camera range gate [m]: a marker beyond it is out_of_range")
      ->capture_default_str();
  app.add_option("--marker", c.marker, "apriltag or sphere")
      ->check(CLI::IsMember({"apriltag", "sphere"}))
      ->capture_default_str();
  app.add_option("--tag-family", c.tag_family, "AprilTag family")->capture_default_str();
  app.add_option("--tag-id", c.o.tracker.tag_id, "AprilTag id of the predecessor")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--response", c.o.tracker.response, "Camera response of the frames: srgb, linear or a gamma (2.2)")
      ->capture_default_str();
  app.add_option("--tag-size", c.o.marker.tag_size_m, "AprilTag black-square edge [m]")
      ->capture_default_str()
      ->check(platoon::app::PositiveFinite);
  app.add_option("--sphere-radius", c.o.marker.sphere_radius_m, "Sphere radius [m]")
      ->capture_default_str()
      ->check(platoon::app::PositiveFinite);
  app.add_option("--camera-forward", c.o.mount.forward_m, "Camera forward of the follower's reference point [m]")
      ->capture_default_str()
      ->check(platoon::app::FiniteNumber);
  app.add_option("--camera-height", c.o.mount.height_m, "Camera height above the reference point [m]")
      ->capture_default_str()
      ->check(platoon::app::FiniteNumber);
  app.add_option("--marker-forward", c.o.marker.forward_m,
                 "Marker forward of the predecessor's reference point [m] (< 0 behind)")
      ->capture_default_str()
      ->check(platoon::app::FiniteNumber);
  app.add_option("--marker-height", c.o.marker.height_m, "Marker height above the predecessor's reference point [m]")
      ->capture_default_str()
      ->check(platoon::app::FiniteNumber);
  auto* fps = app.add_option("--fps", c.o.fps, "Frame rate [Hz] (default: frame index at 30 Hz)")
                  ->check(platoon::app::PositiveFinite);
  app.add_option("--timestamps", c.o.timestamps_file, "CSV with columns frame,t [s]")->excludes(fps);
  app.add_option("--controller", c.o.controller_file, "Scenario YAML: run its PPC controller on the measurements");
  app.add_option("--ground-truth", c.o.ground_truth_file,
                 "CSV with frame,range_m,bearing_rad[,visible] (as platoon-sim --record writes)");
  app.add_option("-o,--output", c.o.output_dir, "Results directory (default: results/track-<input name>)");
  app.add_flag("--overlay", c.o.overlay, "Write annotated frames to <output>/overlay/");
  platoon::app::addVideoOptions(
      app, c.o.video, "the footage with the tracker's result and, with --controller, v, omega and the funnels");
  app.add_flag("--no-plots", c.no_plots, "Do not draw the plots");
  app.add_flag("--force", c.o.force, "Replace results already in the output directory");
  app.add_flag("-q,--quiet", c.quiet, "Only errors on stderr");
}

void printResult(const platoon::TrackResult& r, const platoon::TrackOptions& o) {
  std::cout << "frames              " << r.frames << " (" << r.detected << " detected, " << r.not_detected
            << " not detected"
            << (r.beyond_range ? " of which " + std::to_string(r.beyond_range) + " beyond range" : "") << ", "
            << r.unreadable << " unreadable, " << r.missing << " missing, " << r.wrong_size << " of another size, "
            << r.wrong_depth << " not 8-bit)\n"
            << "tracker             " << r.tracker_ms_median << " ms median, " << r.tracker_ms_p95 << " ms p95\n"
            << "throughput          " << r.frames_per_second << " frames/s\n";
  if (r.compared > 0)
    std::cout << "vs ground truth     range error median " << r.range_error_median_pct << " %, max "
              << r.range_error_max_pct << " %; bearing error median " << r.bearing_error_median_deg << " deg, max "
              << r.bearing_error_max_deg << " deg (" << r.compared << " frames)\n";
  std::cout << "results             " << o.output_dir << "/ (track.csv, summary.json" << (o.plots ? ", fig_*.png" : "")
            << (o.overlay ? ", overlay/" : "") << ")" << (o.video.path.empty() ? "" : ", " + o.video.path) << "\n";
}

int run(int argc, char** argv) {
  CLI::App app{"Replay a recorded sequence through a marker tracker and the PPC controller"};
  TrackCommandLine c;
  addOptions(app, c);
  if (const auto done = platoon::app::parseCommandLine(app, argc, argv)) return *done;
  platoon::TrackOptions& o = c.o;
  if (isBag(o.input))
    openBag(o, c.topic);
  else if (!c.topic.empty())
    throw platoon::ConfigError("--topic", "is only for a rosbag input (.bag)", o.input);
  else if (o.camera_file.empty())
    throw CLI::RequiredError("--camera");
  platoon::parseMarkerType(c.marker, o.marker.type);
  platoon::CameraResponse::parse(o.tracker.response, "--response");
  if (o.marker.type == platoon::MarkerType::apriltag) {
    o.marker.tag_family = platoon::parseTagFamily(c.tag_family, "--tag-family");
    checkTag(o.marker.tag_family, o.tracker.tag_id);
  }
  o.plots = !c.no_plots;
  if (o.output_dir.empty()) {
    std::filesystem::path in(o.input);
    const std::string stem = (in.has_filename() && in.filename() != "." ? in : in.parent_path()).filename().string();
    o.output_dir =
        "results/track-" + (stem.find('%') != std::string::npos ? in.parent_path().filename().string() : stem);
  }
  if (!c.quiet) o.log = [](const std::string& line) { std::fprintf(stderr, "platoon-track: %s\n", line.c_str()); };
  printResult(platoon::runTrack(o), o);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return platoon::app::runMain("platoon-track", [&] { return run(argc, argv); });
}
