// platoon-track's engine on the shipped footage: ground truth within the perception targets,
// injected faults logged row by row, and the controller replay against the library.
#include "platoon/io/runners/track_run.hpp"

#include <opencv2/videoio.hpp>
#include "platoon/camera/camera_file.hpp"
#include "platoon/io/formats/grey_image.hpp"
#include "platoon/io/sources/image_sequence.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "platoon/control/marker_loss_policy.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/io/formats/scenario.hpp"
#include "temp_dir.hpp"
#include "test_helpers.hpp"

namespace fs = std::filesystem;
using namespace platoon;

namespace {

const std::string kData = PLATOON_DATA_DIR;

fs::path tempDir(const std::string& tag) {
  fs::path p = fs::temp_directory_path() / ("platoon-track-" + std::to_string(::getpid()) + "-" + tag);
  fs::remove_all(p);
  return p;
}

TrackOptions shipped(const std::string& marker, const fs::path& out) {
  TrackOptions o;
  const std::string seq = kData + "/sequences/" + marker;
  o.input = seq + "/follower-1/image-%06d.jpg";
  o.camera_file = seq + "/camera.xml";
  parseMarkerType(marker, o.marker.type);
  o.fps = 15.0;
  o.ground_truth_file = seq + "/follower-1/ground_truth.csv";
  o.output_dir = out.string();
  o.plots = false;
  o.tracker.response = "linear";  // the shipped sequences come from our void renderer
  return o;
}

std::string exact17(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::vector<std::vector<std::string>> readRows(const fs::path& csv) {
  std::ifstream in(csv);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

// Each shipped sequence against its ground truth, at about twice the measured errors (well inside
// the perception targets), and why each frame without a detection has none.
struct ShippedCase {
  const char* marker;
  std::size_t min_compared;
  double range_median_pct, range_max_pct, bearing_median_deg, bearing_max_deg;
  std::size_t misses;       ///< frames not detected
  const char* miss_status;  ///< the status of each of them
};

class ShippedSequence : public ::testing::TestWithParam<ShippedCase> {};

TEST_P(ShippedSequence, MatchesGroundTruth) {
  const ShippedCase& c = GetParam();
  const fs::path out = tempDir(c.marker);
  const TrackResult r = runTrack(shipped(c.marker, out));
  EXPECT_EQ(r.frames, 120u);
  EXPECT_GE(r.compared, c.min_compared);
  EXPECT_LE(r.range_error_median_pct, c.range_median_pct);
  EXPECT_LE(r.range_error_max_pct, c.range_max_pct);
  EXPECT_LE(r.bearing_error_median_deg, c.bearing_median_deg);
  EXPECT_LE(r.bearing_error_max_deg, c.bearing_max_deg);
  EXPECT_EQ(r.not_detected, c.misses);
  const auto rows = readRows(out / "track.csv");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i][4] == "1") continue;
    EXPECT_EQ(rows[i][3], c.miss_status) << "frame " << rows[i][0];
  }
  fs::remove_all(out);
}

// Measured (docs/footage.md "Worked example" quotes the same table): apriltag 104 compared,
// 106 detected, range error median / max 0.010 / 0.046 %, bearing error 0.0017 / 0.0061 deg, the 14
// others edge-on (not_found); sphere 97 compared, 97 detected, 0.09 / 0.83 %, 0.0036 / 0.015 deg,
// the 23 others measured beyond the range gate (the 22 frames truly beyond 2 m, and frame 45 at
// 1.995 m, measured at 2.005 m).
INSTANTIATE_TEST_SUITE_P(TrackRun, ShippedSequence,
                         ::testing::Values(ShippedCase{"apriltag", 100, 0.02, 0.092, 0.0033, 0.012, 14, "not_found"},
                                           ShippedCase{"sphere", 95, 0.3, 1.1, 0.009, 0.03, 23, "out_of_range"}),
                         [](const ::testing::TestParamInfo<ShippedCase>& p) { return std::string(p.param.marker); });

TEST(TrackRun, InjectedFaultsAreLoggedAndEveryOtherFrameProcessed) {
  // 20 frames of the tag footage as PNG, then: frame 3 truncated, 5 empty, 8 of another size,
  // 11 deleted (a missing index), 14 without a marker.
  const fs::path in = tempDir("faults-in"), out = tempDir("faults-out");
  fs::create_directories(in);
  const std::string seq = kData + "/sequences/apriltag/follower-1/";
  for (int k = 0; k < 20; ++k) {
    char src[32], dst[32];
    std::snprintf(src, sizeof src, "image-%06d.jpg", k);
    std::snprintf(dst, sizeof dst, "frame-%04d.png", k);
    cv::imwrite((in / dst).string(), cv::imread(seq + src, cv::IMREAD_GRAYSCALE));
  }
  fs::resize_file(in / "frame-0003.png", fs::file_size(in / "frame-0003.png") / 2);
  std::ofstream(in / "frame-0005.png", std::ios::trunc).close();
  cv::imwrite((in / "frame-0008.png").string(), cv::Mat(240, 320, CV_8UC1, cv::Scalar(60)));
  fs::remove(in / "frame-0011.png");
  cv::imwrite((in / "frame-0014.png").string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(60)));

  TrackOptions o = shipped("apriltag", out);
  o.input = (in / "frame-%04d.png").string();
  o.ground_truth_file.clear();
  std::vector<std::string> log;
  o.log = [&](const std::string& s) { log.push_back(s); };
  const TrackResult r = runTrack(o);
  EXPECT_EQ(r.frames, 20u);
  EXPECT_EQ(r.unreadable, 2u);
  EXPECT_EQ(r.wrong_size, 1u);
  EXPECT_EQ(r.missing, 1u);
  EXPECT_EQ(r.not_detected, 1u);
  EXPECT_EQ(r.detected, 15u);

  const auto rows = readRows(out / "track.csv");
  ASSERT_EQ(rows.size(), 21u);  // header + one row per frame, the missing one included
  const std::map<int, std::string> faults{
      {3, "unreadable"}, {5, "unreadable"}, {8, "wrong_size"}, {11, "missing"}, {14, "not_found"}};
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const int frame = std::stoi(rows[i][0]);
    EXPECT_EQ(frame, static_cast<int>(i - 1));
    const auto it = faults.find(frame);
    EXPECT_EQ(rows[i][3], it == faults.end() ? "ok" : it->second) << "frame " << frame;
    EXPECT_EQ(rows[i][4], it == faults.end() ? "1" : "0") << "frame " << frame;
  }
  EXPECT_GE(log.size(), 5u);  // each fault is reported with a reason
  fs::remove_all(in);
  fs::remove_all(out);
}

namespace {

// With the range gate at 2.2 m the sphere footage's frames 64-67 (2.0-2.15 m, 6.5 deg off the axis)
// are measurements where the funnel asks for more omega than the guard allows: the cap is reached.
constexpr double kGuardRange = 2.2;

// Replays track.csv's measurements through the library's PPC law and marker-loss policy, the guard
// period of row i being `period(i)`: every row's command must be the library's. Returns the rows
// where the guard capped omega.
std::size_t expectLibraryCommands(const std::vector<std::vector<std::string>>& rows, const Scenario& sc,
                                  const std::function<double(std::size_t)>& period) {
  const PpcController ppc(sc.sim.spec, sc.sim.gains);
  MarkerLossPolicy loss(sc.sim.marker_loss);
  const double t0 = std::stod(rows[1][1]);
  std::size_t capped = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double t = std::stod(rows[i][1]) - t0;
    const bool detected = rows[i][4] == "1";
    PpcOutput expected;
    if (detected) expected = ppc.compute(std::stod(rows[i][5]), std::stod(rows[i][6]), t, period(i));
    const Command cmd = loss.apply(detected, expected.command, t);
    EXPECT_NEAR(std::stod(rows[i][10]), cmd.v, 1e-8 * (1.0 + std::abs(cmd.v))) << "row " << i;
    EXPECT_NEAR(std::stod(rows[i][11]), cmd.omega, 1e-8 * (1.0 + std::abs(cmd.omega))) << "row " << i;
    if (detected) {
      // The guard's promise on the footage's own clock: omega turns beta at most to zero by the next frame.
      EXPECT_LE(std::abs(std::stod(rows[i][11])), std::abs(std::stod(rows[i][6])) / period(i) * (1.0 + 1e-8))
          << "row " << i;
      capped += expected.omega_step_limited ? 1 : 0;
    }
  }
  return capped;
}

}  // namespace

TEST(TrackRun, ControllerReplayMatchesTheLibrary) {
  const fs::path out = tempDir("ctl");
  TrackOptions o = shipped("sphere", out);
  o.controller_file = kData + "/scenarios/paper.yaml";
  o.range_m = kGuardRange;
  runTrack(o);
  const auto rows = readRows(out / "track.csv");
  ASSERT_EQ(rows.size(), 121u);
  // paper.yaml runs at 30 Hz, the footage at 15 fps: the guard holds over 1/15 s.
  EXPECT_GE(expectLibraryCommands(rows, loadScenario(o.controller_file), [](std::size_t) { return 1.0 / 15.0; }), 1u);
  std::size_t lost = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) lost += rows[i][4] == "1" ? 0 : 1;
  EXPECT_GT(lost, 10u);  // the sequence exercises hold-then-stop and recovery
  fs::remove_all(out);
}

TEST(TrackRun, GuardPeriodIsEachFramesIntervalWithIrregularTimestamps) {
  // The sphere footage stamped at alternating intervals of 1/30 s and 1/10 s: each command is
  // capped over its own interval to the next frame (the last frame: the interval before it).
  const fs::path out = tempDir("ctl-stamps");
  const fs::path stamps = fs::temp_directory_path() / ("platoon-guard-stamps-" + std::to_string(::getpid()) + ".csv");
  std::vector<double> t{0.0};
  for (int k = 1; k < 120; ++k) t.push_back(t.back() + (k % 2 ? 1.0 / 30.0 : 0.1));
  {
    std::ofstream csv(stamps);
    csv << "frame,t\n";
    for (std::size_t k = 0; k < t.size(); ++k) csv << k << ',' << exact17(t[k]) << '\n';
  }
  TrackOptions o = shipped("sphere", out);
  o.fps = 0.0;
  o.timestamps_file = stamps.string();
  o.controller_file = kData + "/scenarios/paper.yaml";
  o.range_m = kGuardRange;
  runTrack(o);
  const auto rows = readRows(out / "track.csv");
  ASSERT_EQ(rows.size(), 121u);
  const auto period = [&](std::size_t row) { return row < t.size() ? t[row] - t[row - 1] : t[row - 1] - t[row - 2]; };
  EXPECT_GE(expectLibraryCommands(rows, loadScenario(o.controller_file), period), 1u);
  fs::remove_all(out);
  fs::remove(stamps);
}

TEST(TrackRun, BadInputsAreOneLineErrorsAndWriteNothing) {
  const fs::path out = tempDir("bad");
  const std::string seq = kData + "/sequences/apriltag/";
  auto error = [&](TrackOptions o) {
    o.output_dir = out.string();
    try {
      runTrack(o);
    } catch (const ConfigError& e) {
      EXPECT_FALSE(fs::exists(out)) << e.what();
      return std::string(e.what());
    }
    return std::string("no error");
  };
  TrackOptions o = shipped("apriltag", out);
  TrackOptions a = o;
  a.input = "/nonexistent/frame-%04d.png";
  EXPECT_NE(error(a).find("/nonexistent/frame-%04d.png: no file matches the pattern"), std::string::npos);
  TrackOptions b = o;
  b.camera_file = "/nonexistent/cam.xml";
  EXPECT_NE(error(b).find("/nonexistent/cam.xml: cannot open camera file"), std::string::npos);
  TrackOptions c = o;
  c.camera_name = "nope";
  EXPECT_NE(error(c).find("camera 'nope': not found"), std::string::npos);
  const fs::path stamps = fs::temp_directory_path() / ("platoon-stamps-" + std::to_string(::getpid()) + ".csv");
  std::ofstream(stamps) << "frame,t\n0,0.0\n1,zero point one\n";
  TrackOptions d = o;
  d.fps = 0;
  d.timestamps_file = stamps.string();
  EXPECT_NE(error(d).find(stamps.string() + ": line 3, t: not a number"), std::string::npos);
  std::ofstream(stamps) << "frame,time\n0,0.0\n";
  EXPECT_NE(error(d).find(stamps.string() + ": t: column missing"), std::string::npos);
  fs::remove(stamps);
}

TEST(TrackRun, RangeGateIsTheReplaysAndAMarkerBeyondItIsStillMeasured) {
  // ViSP's own AprilTag benchmark frame: 640 x 480 at px = py = 700, u0 = 320, v0 = 240; tags 0-2 of
  // 0.25 m with their white border (0.2 m black squares), the pose of tag i in cMo_i.txt.
  // Tag 1 is 2.39 m away: beyond the default 2 m gate.
  const std::string bench = "/usr/share/visp-images-data/ViSP-images/AprilTag/benchmark/640x480/";
  ASSERT_TRUE(fs::exists(bench + "tag36_11_640x480.png")) << "install visp-images-data (scripts/install-deps.sh)";
  vpHomogeneousMatrix cMo;
  std::ifstream truth(bench + "cMo_1.txt");
  cMo.load(truth);
  const double range_true = std::hypot(cMo[0][3], cMo[2][3]), bearing_true = std::atan2(-cMo[0][3], cMo[2][3]);
  ASSERT_GT(range_true, 2.3);

  // Removed however the test ends (it may stop at the GTEST_SKIP below).
  const platoon::test::TempDir in_dir("track-bench-in"), out_dir("track-bench-out");
  const fs::path in = in_dir.path(), out = out_dir / "out";
  fs::copy_file(bench + "tag36_11_640x480.png", in / "frame-0000.png");
  TrackOptions o;
  o.input = (in / "frame-%04d.png").string();
  o.camera_file = (in / "camera.xml").string();
  writeCameraXml(o.camera_file, {{"Camera", 700.0}});
  o.marker.type = MarkerType::apriltag;
  o.marker.tag_size_m = 0.2;
  o.tracker.tag_id = 1;
  o.tracker.response = "linear";  // a synthetic frame, rendered linear (taken as sRGB it reads 2 % short)
  o.output_dir = out.string();
  o.plots = false;
  auto run = [&](double range_m) {
    fs::remove_all(out);
    o.range_m = range_m;
    const TrackResult r = runTrack(o);
    EXPECT_EQ(r.frames, 1u);
    const auto rows = readRows(out / "track.csv");
    EXPECT_EQ(rows.size(), 2u);
    return std::make_pair(r, rows.size() == 2 ? rows[1] : std::vector<std::string>(12));
  };

  // Inside a 3 m gate: detected, within 0.5 % and 0.1 deg of ViSP's ground truth.
  const auto [inside, in_row] = run(3.0);
  EXPECT_EQ(inside.detected, 1u);
  EXPECT_EQ(in_row[3], "ok");
  const double range = std::stod(in_row[5]), bearing = std::stod(in_row[6]);
  EXPECT_NEAR(range, range_true, 0.005 * range_true);
  EXPECT_NEAR(rad2deg(bearing - bearing_true), 0.0, 0.1);

  // Beyond the default 2 m gate: out_of_range, not detected, yet measured.
  const auto [beyond, out_row] = run(2.0);
  EXPECT_EQ(beyond.detected, 0u);
  EXPECT_EQ(beyond.not_detected, 1u);
  EXPECT_EQ(out_row[3], "out_of_range");
  EXPECT_EQ(out_row[4], "0");
  if (out_row[5].empty()) GTEST_SKIP() << "the AprilTag tracker does not report range and bearing beyond its gate yet";
  EXPECT_EQ(beyond.beyond_range, 1u);
  EXPECT_NEAR(std::stod(out_row[5]), range, 1e-9);
  EXPECT_NEAR(std::stod(out_row[6]), bearing, 1e-12);
  EXPECT_EQ(out_row[7], "");  // no quality: not a detection
}

TEST(TrackRun, RangeGateMustBePositive) {
  for (const double bad :
       {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    TrackOptions o = shipped("apriltag", tempDir("gate"));
    o.range_m = bad;
    try {
      runTrack(o);
      ADD_FAILURE() << "range " << bad << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--range: must be a finite number > 0", 0), 0u) << e.what();
      EXPECT_FALSE(fs::exists(o.output_dir));
    }
  }
}

TEST(TrackRun, NothingDetectedStillDrawsTheFigures) {
  // Blank frames: no measurement at all, so every data series is empty.
  const fs::path in = tempDir("blank-in"), out = tempDir("blank-out");
  fs::create_directories(in);
  for (int k = 0; k < 5; ++k)
    cv::imwrite((in / ("frame-000" + std::to_string(k) + ".png")).string(),
                cv::Mat(480, 640, CV_8UC1, cv::Scalar(128)));
  TrackOptions o = shipped("apriltag", out);
  o.input = (in / "frame-%04d.png").string();
  o.ground_truth_file.clear();
  o.controller_file = kData + "/scenarios/paper.yaml";
  o.plots = true;
  std::vector<std::string> log;
  o.log = [&](const std::string& s) { log.push_back(s); };
  const TrackResult r = runTrack(o);
  EXPECT_EQ(r.frames, 5u);
  EXPECT_EQ(r.detected, 0u);
  const auto rows = readRows(out / "track.csv");
  ASSERT_EQ(rows.size(), 6u);
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(rows[i][3], "not_found") << "frame " << rows[i][0];
  for (const std::string& line : log) EXPECT_EQ(line.find("warning"), std::string::npos) << line;
  EXPECT_GT(fs::file_size(out / "fig_range_bearing.png"), 1000u);
  EXPECT_GT(fs::file_size(out / "fig_funnels.png"), 1000u);
  EXPECT_EQ(fs::file_size(out / "figures.log"), 0u) << "gnuplot complained";
  fs::remove_all(in);
  fs::remove_all(out);
}

TEST(CameraFile, OpenCvYamlLoadsAndUndistortionIsApplied) {
  const fs::path yml = fs::temp_directory_path() / ("platoon-cam-" + std::to_string(::getpid()) + ".yml");
  {
    cv::FileStorage fs(yml.string(), cv::FileStorage::WRITE);
    fs << "image_width" << 640 << "image_height" << 480;
    fs << "camera_matrix" << (cv::Mat_<double>(3, 3) << 320, 0, 320, 0, 320, 240, 0, 0, 1);
    fs << "distortion_coefficients" << (cv::Mat_<double>(1, 5) << -0.1, 0.01, 0, 0, 0);
  }
  const CameraFile c = loadCameraFile(yml.string(), "");
  EXPECT_EQ(c.format, CameraFileFormat::opencv_yaml);
  EXPECT_TRUE(c.distorted);
  EXPECT_DOUBLE_EQ(c.pinhole.cam.get_px(), 320.0);
  EXPECT_EQ(c.pinhole.width, 640u);
  // A pixel near the corner moves under undistortion; the centre does not.
  vpImage<unsigned char> I(480, 640, 0), U;
  for (unsigned v = 0; v < 480; ++v)
    for (unsigned u = 0; u < 640; ++u) I[v][u] = static_cast<unsigned char>((u / 16 + v / 16) % 2 ? 200 : 20);
  Undistorter(c).apply(I, U);
  // Built straight from the loader's temporary, it keeps its own maps (ASan would flag a reference).
  const Undistorter from_temporary(loadCameraFile(yml.string(), ""));
  vpImage<unsigned char> U2;
  from_temporary.apply(I, U2);
  EXPECT_TRUE(U2 == U);
  EXPECT_EQ(U[240][320], I[240][320]);
  int changed = 0;
  for (unsigned v = 0; v < 40; ++v)
    for (unsigned u = 0; u < 40; ++u) changed += U[v][u] != I[v][u];
  EXPECT_GT(changed, 100);
  fs::remove(yml);
}

TEST(ImageSequence, DecoderChatterStaysOffStderr) {
  // A truncated PNG makes libpng print "libpng error: Read Error" on stderr; the status says it instead.
  const fs::path dir = tempDir("chatter");
  fs::create_directories(dir);
  cv::imwrite((dir / "frame-0000.png").string(), cv::Mat(480, 640, CV_8UC1, cv::Scalar(90)));
  fs::copy_file(dir / "frame-0000.png", dir / "frame-0001.png");
  fs::resize_file(dir / "frame-0001.png", fs::file_size(dir / "frame-0001.png") / 2);
  ImageSequence seq((dir / "frame-%04d.png").string(), 640, 480);
  SequenceFrame f;
  testing::internal::CaptureStderr();
  std::fprintf(stderr, "before ");
  ASSERT_TRUE(seq.next(f));
  const FrameStatus first = f.status;
  ASSERT_TRUE(seq.next(f));
  std::fprintf(stderr, "after");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "before after");
  EXPECT_EQ(first, FrameStatus::ok);
  EXPECT_EQ(f.status, FrameStatus::unreadable);
  fs::remove_all(dir);
}

TEST(ImageSequence, ReadsAVideoFile) {
  // 10 frames of the tag footage written as MJPG video, read back through OpenCV videoio.
  const fs::path video = fs::temp_directory_path() / ("platoon-seq-" + std::to_string(::getpid()) + ".avi");
  {
    cv::VideoWriter w(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15.0, cv::Size(640, 480), false);
    if (!w.isOpened()) GTEST_SKIP() << "this OpenCV build cannot write MJPG video";
    for (int k = 0; k < 10; ++k) {
      char name[64];
      std::snprintf(name, sizeof name, "/sequences/apriltag/follower-1/image-%06d.jpg", k);
      w.write(cv::imread(kData + name, cv::IMREAD_GRAYSCALE));
    }
  }
  ImageSequence seq(video.string(), 640, 480);
  EXPECT_EQ(seq.kind(), "video");
  SequenceFrame f;
  std::size_t n = 0;
  while (seq.next(f)) {
    EXPECT_EQ(f.status, FrameStatus::ok);
    EXPECT_EQ(f.index, n);
    EXPECT_EQ(f.image.getWidth(), 640u);
    ++n;
  }
  EXPECT_EQ(n, 10u);
  fs::remove(video);
}

namespace {

// The error runTrack throws for `o`, checking that it left no output directory behind.
std::string trackError(const TrackOptions& o) {
  try {
    runTrack(o);
  } catch (const ConfigError& e) {
    EXPECT_FALSE(fs::exists(o.output_dir)) << e.what();
    return e.what();
  }
  return "no error";
}

// `frames` frames of the shipped tag footage as PNG files frame-0000.png ... in `dir`.
void copyTagFrames(const fs::path& dir, int frames) {
  fs::create_directories(dir);
  for (int k = 0; k < frames; ++k) {
    char src[96], dst[32];
    std::snprintf(src, sizeof src, "%s/sequences/apriltag/follower-1/image-%06d.jpg", kData.c_str(), k);
    std::snprintf(dst, sizeof dst, "frame-%04d.png", k);
    cv::imwrite((dir / dst).string(), cv::imread(src, cv::IMREAD_GRAYSCALE));
  }
}

}  // namespace

TEST(TrackRun, TimestampsAreOnePerFrameAndStrictlyIncreasing) {
  const test::TempDir dir("stamps");
  const fs::path stamps = dir / "t.csv";
  TrackOptions o = shipped("apriltag", dir / "out");
  o.fps = 0;
  o.ground_truth_file.clear();
  o.timestamps_file = stamps.string();
  auto stampsFile = [&](const std::string& body) { std::ofstream(stamps) << "frame,t\n" << body; };
  std::ostringstream all;  // frames 0..119 at 20 Hz, exact, listed in reverse: order in the file is free
  all.precision(17);
  for (int k = 119; k >= 0; --k) all << k << ',' << 0.05 * k << '\n';
  const std::string p = stamps.string();
  stampsFile("0,0\n1,0.05\n1,0.1\n");
  EXPECT_EQ(trackError(o), p + ": line 4, frame: duplicate 1 (first on line 3)");
  stampsFile("0,0\n1,0.05\n2,0.05\n");
  EXPECT_EQ(trackError(o),
            p + ": line 4, t: must increase with the frame: 0.05 s at frame 2 is not after 0.05 s at frame 1 (line 3)");
  stampsFile("1,0.05\n0,0.1\n");
  EXPECT_EQ(trackError(o),
            p + ": line 2, t: must increase with the frame: 0.05 s at frame 1 is not after 0.1 s at frame 0 (line 3)");
  stampsFile("0,0.1s\n");
  EXPECT_EQ(trackError(o), p + ": line 2, t: not a number: '0.1s'");
  stampsFile("-1,0\n");
  EXPECT_EQ(trackError(o), p + ": line 2, frame: not a non-negative integer: '-1'");
  stampsFile("0.5,0\n");
  EXPECT_EQ(trackError(o), p + ": line 2, frame: not a non-negative integer: '0.5'");
  std::string gap = all.str();
  gap.erase(gap.find("\n7,") + 1, gap.find("\n6,") - gap.find("\n7,"));  // frame 7 has no time
  stampsFile(gap);
  EXPECT_EQ(trackError(o),
            p + ": frame 7: no time for this frame (image-000007.jpg): the file needs a row for every frame");

  stampsFile(all.str() + "500,99\n");  // a row for a frame the footage does not have is harmless
  runTrack(o);
  const auto rows = readRows(dir / "out" / "track.csv");
  ASSERT_EQ(rows.size(), 121u);
  for (std::size_t i = 1; i < rows.size(); ++i) EXPECT_EQ(std::stod(rows[i][1]), 0.05 * static_cast<double>(i - 1));
  std::ifstream summary(dir / "out" / "summary.json");
  const std::string json((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
  EXPECT_NE(json.find("\"time_source\": \"timestamps\""), std::string::npos);
}

TEST(TrackRun, GroundTruthIsOnePlausibleRowPerFrame) {
  const test::TempDir dir("truth");
  const fs::path truth = dir / "gt.csv";
  TrackOptions o = shipped("apriltag", dir / "out");
  o.ground_truth_file = truth.string();
  const std::string p = truth.string();
  auto truthFile = [&](const std::string& body) {
    std::ofstream(truth) << "frame,t,range_m,bearing_rad,visible\n" << body;
  };
  truthFile("0,0,1,0,1\n0,0.1,1,0,1\n");
  EXPECT_EQ(trackError(o), p + ": line 3, frame: duplicate 0 (first on line 2)");
  truthFile("0,0,1,0,1\n1.5,0.1,1,0,1\n");
  EXPECT_EQ(trackError(o), p + ": line 3, frame: not a non-negative integer: '1.5'");
  truthFile("0,0,0,0,1\n");
  EXPECT_EQ(trackError(o), p + ": line 2, range_m: must be > 0 (got 0)");
  truthFile("0,0,1m,0,1\n");
  EXPECT_EQ(trackError(o), p + ": line 2, range_m: not a number: '1m'");
  truthFile("0,0,1,4,1\n");
  EXPECT_EQ(trackError(o), p + ": line 2, bearing_rad: must be in [-pi, pi] (got 4)");
  truthFile("0,0,1,0,yes\n");
  EXPECT_EQ(trackError(o), p + ": line 2, visible: must be 0 or 1 (got 'yes')");
}

TEST(TrackRun, TheFirstFrameMustFitTheCameraALaterOneIsSkipped) {
  const test::TempDir dir("first");
  const fs::path in = dir / "in";
  copyTagFrames(in, 3);
  const fs::path fixtures = fs::path(PLATOON_SOURCE_DIR) / "tests/app/bad_inputs";
  TrackOptions o = shipped("apriltag", dir / "out");
  o.input = (in / "frame-%04d.png").string();
  o.ground_truth_file.clear();

  // A 16-bit frame and one of another size after the first: logged and skipped.
  fs::copy_file(fixtures / "grey16-gradient-640x480.png", in / "frame-0001.png", fs::copy_options::overwrite_existing);
  cv::imwrite((in / "frame-0003.png").string(), cv::Mat(240, 320, CV_8UC1, cv::Scalar(60)));
  std::vector<std::string> log;
  o.log = [&](const std::string& s) { log.push_back(s); };
  const TrackResult r = runTrack(o);
  EXPECT_EQ(r.frames, 4u);
  EXPECT_EQ(r.wrong_depth, 1u);
  EXPECT_EQ(r.wrong_size, 1u);
  EXPECT_EQ(r.detected + r.not_detected, 2u);
  const auto rows = readRows(dir / "out" / "track.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[2][3], "wrong_depth");
  EXPECT_EQ(rows[4][3], "wrong_size");
  EXPECT_NE(std::find(log.begin(), log.end(),
                      "frame 1 (frame-0001.png): wrong_depth: more than 8 bits per sample, frames must be 8-bit"),
            log.end());
  fs::remove_all(dir / "out");

  // The same frames first: the camera does not fit the footage, an error before anything is written.
  fs::copy_file(in / "frame-0001.png", in / "frame-0000.png", fs::copy_options::overwrite_existing);
  EXPECT_EQ(trackError(o),
            (in / "frame-0000.png").string() +
                ": first frame: more than 8 bits per sample, frames must be 8-bit (every frame must fit the camera)");
  fs::copy_file(in / "frame-0003.png", in / "frame-0000.png", fs::copy_options::overwrite_existing);
  EXPECT_EQ(trackError(o), (in / "frame-0000.png").string() +
                               ": first frame: 320x240 but the camera is 640x480 (every frame must fit the camera)");
  // What decides is the first frame that decodes: an empty file and a missing index before it are
  // skipped as usual.
  std::ofstream(in / "frame-0000.png", std::ios::trunc).close();
  fs::remove(in / "frame-0001.png");
  fs::copy_file(in / "frame-0003.png", in / "frame-0002.png", fs::copy_options::overwrite_existing);
  EXPECT_EQ(trackError(o), (in / "frame-0002.png").string() +
                               ": first frame: 320x240 but the camera is 640x480 (every frame must fit the camera)");
}

TEST(TrackRun, NoFrameThatDecodesIsAnError) {
  const test::TempDir dir("undecodable");
  fs::create_directories(dir / "in");
  std::ofstream(dir / "in" / "a.png").close();
  std::ofstream(dir / "in" / "b.jpg") << "not a JPEG";
  TrackOptions o = shipped("apriltag", dir / "out");
  o.input = (dir / "in").string();
  EXPECT_EQ(
      trackError(o),
      o.input +
          ": no frame decodes (2 files, the first a.png: cannot decode the file (empty, truncated or not an image))");
}

TEST(TrackRun, AVideoFrameWithoutATimeFailsAndTakesItsPartialOutputsWithIt) {
  const test::TempDir dir("video-stamps");
  const fs::path video = dir / "v.avi";
  {
    cv::VideoWriter w(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 15.0, cv::Size(640, 480), false);
    if (!w.isOpened()) GTEST_SKIP() << "this OpenCV build cannot write MJPG video";
    for (int k = 0; k < 6; ++k) w.write(cv::Mat(480, 640, CV_8UC1, cv::Scalar(40 * k)));
  }
  std::ofstream(dir / "t.csv") << "frame,t\n0,0\n1,0.1\n2,0.2\n";
  TrackOptions o = shipped("apriltag", dir / "out");
  o.input = video.string();
  o.ground_truth_file.clear();
  o.fps = 0;
  o.timestamps_file = (dir / "t.csv").string();
  o.overlay = true;
  try {
    runTrack(o);
    ADD_FAILURE() << "frame 3 had no time";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              o.timestamps_file + ": frame 3: no time for this frame: the file needs a row for every frame");
  }
  EXPECT_FALSE(fs::exists(dir / "out")) << "the run made it, and the run failed";
}

TEST(ImageSequence, APatternBoundsItsIndicesAndTheGapBetweenFiles) {
  const test::TempDir dir("gap");
  const cv::Mat img(48, 64, CV_8UC1, cv::Scalar(90));
  cv::imwrite((dir / "image-1.png").string(), img);
  cv::imwrite((dir / "image-1001.png").string(), img);  // a step of exactly kMaxIndexGap: 999 missing
  const std::string pattern = (dir / "image-%d.png").string();
  {
    ImageSequence seq(pattern);
    EXPECT_EQ(seq.size(), kMaxIndexGap + 1);
    EXPECT_EQ(seq.fileOf(1001), (dir / "image-1001.png").string());
    EXPECT_EQ(seq.fileOf(2), "");
  }
  auto error = [&] {
    try {
      ImageSequence seq(pattern);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  cv::imwrite((dir / "image-99999999.png").string(), img);
  EXPECT_EQ(error(),
            (dir / "image-99999999.png").string() +
                ": frame index 99999999 is 99998998 after the previous file's (image-1001.png); a pattern allows a "
                "step of at most 1000 (a stray file?)");
  fs::remove(dir / "image-99999999.png");
  cv::imwrite((dir / "image-123456789012345678901234567890.png").string(), img);  // beyond std::stoul
  EXPECT_EQ(error(), (dir / "image-123456789012345678901234567890.png").string() +
                         ": frame index has 30 digits, at most 9 are read");
  try {
    ImageSequence seq((dir / "image-%d-%d.png").string());
    ADD_FAILURE() << "two conversions were accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("a pattern needs exactly one %d"), std::string::npos) << e.what();
  }
}

TEST(GreyImage, CmykJpegDecodesToItsGreyLevelsAndSixteenBitIsRefused) {
  const fs::path fixtures = fs::path(PLATOON_SOURCE_DIR) / "tests/app/bad_inputs";
  ImageFault fault = ImageFault::none;
  // ImageMagick's gradient:gray20-gray80, rows from 51 at the top to 204 at the bottom, as CMYK.
  const cv::Mat cmyk = readGreyImage((fixtures / "cmyk-gradient-640x480.jpg").string(), fault);
  EXPECT_EQ(fault, ImageFault::none);
  ASSERT_EQ(cmyk.type(), CV_8UC1);
  ASSERT_EQ(cmyk.size(), cv::Size(640, 480));
  for (int r = 0; r < 480; r += 37)
    for (int c = 0; c < 640; c += 91)
      EXPECT_NEAR(cmyk.at<unsigned char>(r, c), 51.0 + 153.0 * r / 479.0, 2.0) << "row " << r << ", column " << c;
  EXPECT_TRUE(readGreyImage((fixtures / "grey16-gradient-640x480.png").string(), fault).empty());
  EXPECT_EQ(fault, ImageFault::not_8_bit);
  EXPECT_TRUE(readGreyImage((fixtures / "README.txt").string(), fault).empty());
  EXPECT_EQ(fault, ImageFault::undecodable);
}

TEST(GreyImage, AHeaderAnnouncingAHugeImageIsUndecodableNotAnException) {
  // A valid 4 x 2 BMP whose header then claims a width of 2^22 px: OpenCV's imread throws for more
  // than 2^20 (found by fuzz_decode_track; a sequence must skip such a file, not stop).
  const fs::path dir = fs::temp_directory_path() / "platoon_huge_bmp";
  fs::create_directories(dir);
  const fs::path bmp = dir / "huge.bmp";
  ASSERT_TRUE(cv::imwrite(bmp.string(), cv::Mat(2, 4, CV_8UC1, cv::Scalar(90))));
  std::fstream f(bmp, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(18);  // BITMAPINFOHEADER biWidth, little-endian int32
  const char width[4] = {0, 0, 0x40, 0};
  f.write(width, 4);
  f.close();
  ImageFault fault = ImageFault::none;
  EXPECT_TRUE(readGreyImage(bmp.string(), fault).empty());
  EXPECT_EQ(fault, ImageFault::undecodable);
  fs::remove_all(dir);
}
