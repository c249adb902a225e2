// platoon-calibrate: calibrates a camera from views of a chessboard or circle grid and writes the
// camera files platoon-sim and platoon-track read; or writes a printable target (--make-pattern).
// Exit codes: 0 done, 2 usage or input error (nothing written), 1 internal error.

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app_main.hpp"
#include "platoon/calib/patterns.hpp"
#include "platoon/calib/synthetic_views.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/io/formats/grey_image.hpp"
#include "platoon/io/runners/calibration_run.hpp"
#include "platoon/io/sources/image_sequence.hpp"

namespace {

// WxH with W and H plain decimal numbers (no sign, no space); the sizes are checked by validateTarget.
cv::Size parseBoard(const std::string& s) {
  const auto bad = [&] { return platoon::ConfigError("--board", "expected WxH, e.g. 9x6 (got '" + s + "')"); };
  const auto x = s.find_first_of("xX");
  if (x == std::string::npos) throw bad();
  int w = 0, h = 0;
  const char* end = s.data() + s.size();
  const auto a = std::from_chars(s.data(), s.data() + x, w);
  const auto b = std::from_chars(s.data() + x + 1, end, h);
  if (x == 0 || a.ec != std::errc() || a.ptr != s.data() + x || b.ec != std::errc() || b.ptr != end ||
      b.ptr == s.data() + x + 1)
    throw bad();
  return cv::Size(w, h);
}

[[noreturn]] void fail(const std::string& field, const std::string& reason, const std::string& file = {}) {
  throw platoon::ConfigError(field, reason, file);
}

// The command line, as given.
struct CalibrateCommandLine {
  platoon::CalibrateOptions o;
  std::string pattern = "chessboard", board = "9x6", make_pattern, make_views, output;
  double dpi = 300.0, tag_size = 0.16;
  int tag_id = 0;
  std::string tag_family = platoon::toString(platoon::TagFamily::tag36h11);
  bool quiet = false;
};

void addOptions(CLI::App& app, CalibrateCommandLine& c) {
  app.add_option("-i,--input", c.o.input,
                 "Views: printf pattern (views/img-%02d.png: consecutive files at most " +
                     std::to_string(platoon::kMaxIndexGap) + " apart) or directory");
  app.add_option("--pattern", c.pattern, "chessboard, circles or acircles (asymmetric circles)")
      ->check(CLI::IsMember({"chessboard", "circles", "acircles"}))
      ->capture_default_str();
  app.add_option("--board", c.board, "Inner corners (chessboard) or circles, WxH; 9x6 = a 10x7-square board")
      ->capture_default_str();
  app.add_option("--square", c.o.target.square_m, "Square side or circle spacing [m]")->capture_default_str();
  app.add_option("-o,--output", c.output,
                 "ViSP camera XML to write (default camera.xml; with --make-pattern, the PNG)");
  app.add_option("--yaml", c.o.yaml_out, "Also write an OpenCV calibration YAML");
  app.add_option("--camera-name", c.o.camera_name, "Camera name in the XML")->capture_default_str();
  app.add_flag("--fix-aspect-ratio", c.o.fix_aspect_ratio, "Estimate one focal length (fx = fy)");
  app.add_option("--marker-size", c.o.marker_size_m, "Marker size [m] for the feasibility report")
      ->check(platoon::app::PositiveFinite);
  app.add_option("--range", c.o.range_m, "Range [m] for the feasibility report (the paper: 2)")
      ->check(platoon::app::PositiveFinite);
  app.add_option("--beta-con", c.o.beta_con_deg, "Connectivity bearing [deg] to check against AoV / 2")
      ->capture_default_str()
      ->check(platoon::app::FiniteNumber);
  app.add_flag("--force", c.o.force, "Replace existing output files");
  app.add_option("--make-pattern", c.make_pattern,
                 "Write a printable target instead: chessboard, circles, acircles or apriltag")
      ->check(CLI::IsMember({"chessboard", "circles", "acircles", "apriltag"}));
  app.add_option(
      "--make-views", c.make_views,
      "Write 15 synthetic chessboard views (a 640x480 camera, px 400, k1 -0.12) to DIR, to try the workflow");
  app.add_option("--dpi", c.dpi, "Printer resolution for --make-pattern")
      ->check(platoon::app::FiniteNumber & CLI::Range(50.0, 2400.0))
      ->capture_default_str();
  app.add_option("--tag-family", c.tag_family, "AprilTag family for --make-pattern apriltag")->capture_default_str();
  app.add_option("--tag-id", c.tag_id, "AprilTag id for --make-pattern apriltag")->capture_default_str();
  app.add_option("--tag-size", c.tag_size, "AprilTag black-square edge [m] for --make-pattern apriltag")
      ->capture_default_str();
  app.add_flag("-q,--quiet", c.quiet, "Only errors on stderr");
}

// --make-pattern: a printable target.
int makePattern(CalibrateCommandLine& c) {
  platoon::CalibrateOptions& o = c.o;
  if (c.output.empty()) fail("--make-pattern", "needs -o FILE.png");
  if (std::filesystem::exists(c.output) && !o.force) fail("", "exists (use --force to replace it)", c.output);
  cv::Mat img;
  if (c.make_pattern == "apriltag") {
    img =
        platoon::makeAprilTagImage(platoon::parseTagFamily(c.tag_family, "--tag-family"), c.tag_id, c.tag_size, c.dpi);
  } else {
    o.target.board = parseBoard(c.board);
    platoon::parsePatternType(c.make_pattern, o.target.pattern);
    img = platoon::makeTargetImage(o.target, c.dpi);
  }
  platoon::writeImageFile(c.output, img);
  if (!c.quiet)
    std::cout << "wrote " << c.output << ": " << img.cols << " x " << img.rows << " px = " << img.cols * 25.4 / c.dpi
              << " x " << img.rows * 25.4 / c.dpi << " mm at " << c.dpi << " dpi (print at 100 %)\n";
  return 0;
}

// --make-views: synthetic chessboard views to try the workflow on.
int makeViews(CalibrateCommandLine& c) {
  platoon::CalibrateOptions& o = c.o;
  std::error_code ec;
  if (std::filesystem::exists(c.make_views) && !std::filesystem::is_empty(c.make_views, ec) && !o.force)
    fail("", "not empty (use --force)", c.make_views);
  std::filesystem::create_directories(c.make_views, ec);
  o.target.pattern = platoon::PatternType::chessboard;
  const platoon::SyntheticCamera camera;
  const auto poses = platoon::syntheticBoardPoses();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "/view-%02zu.png", k);
    platoon::writeImageFile(c.make_views + name, platoon::renderChessboardView(o.target, camera, poses[k]));
  }
  if (!c.quiet) std::cout << "wrote " << poses.size() << " views to " << c.make_views << "/\n";
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"Calibrate a camera from views of a target, or write a printable target"};
  CalibrateCommandLine c;
  addOptions(app, c);
  if (const auto done = platoon::app::parseCommandLine(app, argc, argv)) return *done;
  if (!c.make_pattern.empty()) return makePattern(c);
  platoon::CalibrateOptions& o = c.o;
  o.target.board = parseBoard(c.board);
  platoon::validateTarget(o.target);
  if (!c.make_views.empty()) return makeViews(c);
  if (o.input.empty()) fail("-i,--input", "required (or --make-pattern, --make-views)");
  platoon::parsePatternType(c.pattern, o.target.pattern);
  o.xml_out = c.output.empty() ? "camera.xml" : c.output;
  if (!c.quiet) o.log = [](const std::string& s) { std::fprintf(stderr, "platoon-calibrate: %s\n", s.c_str()); };
  const platoon::CalibrateOutcome outcome = platoon::runCalibration(o);
  std::cout << outcome.report_text << "wrote               " << o.xml_out
            << (o.yaml_out.empty() ? "" : ", " + o.yaml_out) << ", " << outcome.report_json << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return platoon::app::runMain("platoon-calibrate", [&] { return run(argc, argv); });
}
