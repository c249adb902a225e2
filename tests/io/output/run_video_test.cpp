// The run video: the file opens with cv::VideoCapture with the expected frames, the drawn bodies
// are where the log says the vehicles were, a run with a video logs the same as one without, and
// bad options are refused before anything is written.
#include "platoon/io/output/run_video.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "platoon/core/config_error.hpp"
#include "platoon/io/runners/experiment.hpp"
#include "platoon/io/runners/track_run.hpp"
#include "temp_dir.hpp"
#include "test_helpers.hpp"

namespace fs = std::filesystem;
using namespace platoon;

namespace {

const std::string kPaper = std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml";

std::string fileText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> csvRow(const fs::path& p, std::size_t row) {
  std::ifstream in(p);
  std::string line;
  for (std::size_t k = 0; k <= row && std::getline(in, line); ++k) {
  }
  std::vector<std::string> fields;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) fields.push_back(f);
  return fields;
}

// The format this machine writes (mp4 where OpenCV's FFmpeg has it, else avi).
std::string videoName() { return "run." + videoFormats().front(); }

struct RunRecord {
  std::vector<PlatoonStep> steps;
  ExperimentResult result;
};

RunRecord runWith(const Scenario& sc, const fs::path& out, const VideoOptions& video) {
  RunRecord run;
  ExperimentOptions opt;
  opt.output_dir = out.string();
  opt.plots = false;
  opt.threads = 1;
  opt.video = video;
  opt.on_step = [&](const PlatoonStep& s) { run.steps.push_back(s); };
  run.result = runExperiment(sc, opt);
  return run;
}

// Centroid of the pixels of `colour` (within 40 per channel) in a box of half-size r around c.
cv::Point2d centroidNear(const cv::Mat& frame, cv::Point2d c, int r, const cv::Scalar& colour, int& count) {
  double su = 0, sv = 0;
  count = 0;
  for (int v = static_cast<int>(c.y) - r; v <= static_cast<int>(c.y) + r; ++v)
    for (int u = static_cast<int>(c.x) - r; u <= static_cast<int>(c.x) + r; ++u) {
      if (u < 0 || v < 0 || u >= frame.cols || v >= frame.rows) continue;
      const cv::Vec3b p = frame.at<cv::Vec3b>(v, u);
      bool match = true;
      for (int ch = 0; ch < 3; ++ch) match = match && std::abs(p[ch] - colour[ch]) < 40;
      if (match) su += u, sv += v, ++count;
    }
  return count > 0 ? cv::Point2d(su / count, sv / count) : cv::Point2d(-1, -1);
}

}  // namespace

TEST(VideoTimeline, FramesFallWhereTheirTimeIs) {
  VideoTimeline at_30(30.0, 1.0);
  EXPECT_EQ(at_30.framesBefore(2.0), 60u);
  EXPECT_EQ(at_30.take(1.0 / 30.0), 1u);  // frame 0 at t = 0
  EXPECT_EQ(at_30.take(0.5), 14u);        // frames 1..14 (frame 15 is at 0.5 s)
  EXPECT_EQ(at_30.next(), 15u);
  VideoTimeline fast(30.0, 4.0);  // 4 run seconds per video second
  EXPECT_EQ(fast.framesBefore(2.0), 15u);
  EXPECT_DOUBLE_EQ(fast.timeOf(3), 0.4);
}

TEST(FollowerState, FromTheTrueErrorsAndTheFunnels) {
  const PpcController law(PpcSpec{}, PpcGains{});  // d_des 0.75, d_col 0.0375, d_con 2: e_d in (-0.7125, 1.25) at t = 0
  FollowerStep f;
  f.mode = FollowerMode::tracking;
  f.truth = {0.75 + 0.2, 0.0};
  EXPECT_EQ(followerState(f, law, 0.0), FollowerState::inside);
  f.truth = {0.75 + 1.2, 0.0};  // above 0.9 * 1.25
  EXPECT_EQ(followerState(f, law, 0.0), FollowerState::near_bound);
  f.truth = {0.75 - 0.65, 0.0};  // below 0.9 * -0.7125
  EXPECT_EQ(followerState(f, law, 0.0), FollowerState::near_bound);
  f.truth = {0.75 + 1.3, 0.0};
  EXPECT_EQ(followerState(f, law, 0.0), FollowerState::outside);
  f.truth = {0.75, deg2rad(44.0)};  // beta within 10 % of beta_con = 45 deg
  EXPECT_EQ(followerState(f, law, 0.0), FollowerState::near_bound);
  f.mode = FollowerMode::lost_hold;
  f.truth = {0.75, 0.0};
  EXPECT_EQ(followerState(f, law, 0.0), FollowerState::lost);
}

TEST(RunVideo, OpensWithTheExpectedFramesAndShowsTheVehiclesWhereTheLogSays) {
  const test::TempDir tmp("video");
  const Scenario sc = loadScenario(kPaper, {"followers=3", "duration_s=2"});
  VideoOptions video;
  video.path = (tmp.path() / "out" / videoName()).string();  // inside the results directory the run creates
  const RunRecord run = runWith(sc, tmp.path() / "out", video);

  cv::VideoCapture cap(video.path);
  ASSERT_TRUE(cap.isOpened());
  std::vector<cv::Mat> frames;
  for (cv::Mat f; cap.read(f);) frames.push_back(f.clone());
  ASSERT_EQ(frames.size(), 60u);  // 2 s at 30 frames/s
  EXPECT_EQ(frames[0].cols, 1280);
  EXPECT_EQ(frames[0].rows, 720);

  const PpcController law(sc.sim.spec, sc.sim.gains);
  for (const std::size_t k : {0u, 30u, 59u}) {  // frame k shows control step k (30 Hz)
    const std::vector<std::string> row = csvRow(fs::path(video.path).replace_extension(".csv"), k + 1);
    ASSERT_EQ(row.size(), 8u);
    EXPECT_EQ(std::stoul(row[0]), k);
    EXPECT_NEAR(std::stod(row[1]), run.steps[k].t, 1e-6);
    const TopViewMapping m{std::stod(row[3]), std::stod(row[4]), std::stod(row[5]), std::stod(row[6]),
                           std::stod(row[7])};
    const PlatoonStep& step = run.steps[k];
    std::vector<std::pair<Pose2, cv::Scalar>> vehicles{{step.leader, leaderColour()}};
    for (const FollowerStep& f : step.followers)
      vehicles.emplace_back(f.pose, stateColour(followerState(f, law, step.t)));
    const int r = static_cast<int>(0.5 * std::hypot(0.30, 0.24) * m.px_per_m) + 3;
    for (std::size_t j = 0; j < vehicles.size(); ++j) {
      const cv::Point2d expected = m.toPixel(vehicles[j].first.x, vehicles[j].first.y);
      int count = 0;
      const cv::Point2d seen = centroidNear(frames[k], expected, r, vehicles[j].second, count);
      EXPECT_GT(count, 0.5 * 0.30 * 0.24 * m.px_per_m * m.px_per_m) << "frame " << k << " vehicle " << j;
      EXPECT_NEAR(seen.x, expected.x, 2.0) << "frame " << k << " vehicle " << j;
      EXPECT_NEAR(seen.y, expected.y, 2.0) << "frame " << k << " vehicle " << j;
    }
  }
}

TEST(RunVideo, ThroughImagesWithStillsAndTheSameLogAsWithout) {
  const test::TempDir tmp("video-image");
  const Scenario sc = loadScenario(kPaper, {"followers=2", "duration_s=1", "sensor=image", "marker.type=sphere"});
  VideoOptions video;
  video.path = (tmp.path() / videoName()).string();
  video.stills = 3;
  video.follower = 2;
  runWith(sc, tmp.path() / "with", video);
  runWith(sc, tmp.path() / "without", VideoOptions{});
  EXPECT_EQ(fileText(tmp.path() / "with" / "log.csv"), fileText(tmp.path() / "without" / "log.csv"));

  cv::VideoCapture cap(video.path);
  ASSERT_TRUE(cap.isOpened());
  std::size_t n = 0;
  for (cv::Mat f; cap.read(f);) ++n;
  EXPECT_EQ(n, 30u);
  for (int k = 1; k <= 3; ++k) {
    const cv::Mat still = cv::imread((tmp.path() / ("run-still-" + std::to_string(k) + ".png")).string());
    ASSERT_FALSE(still.empty()) << "still " << k;
    EXPECT_EQ(still.size(), cv::Size(1280, 720));
  }
  EXPECT_FALSE(fs::exists(tmp.path() / "run-still-4.png"));
  // Stills at frames 0, 15 and 29, flagged in the index.
  const fs::path index = fs::path(video.path).replace_extension(".csv");
  EXPECT_EQ(csvRow(index, 1)[2], "1");
  EXPECT_EQ(csvRow(index, 16)[2], "2");
  EXPECT_EQ(csvRow(index, 30)[2], "3");
  EXPECT_EQ(csvRow(index, 2)[2], "0");
}

TEST(RunVideo, BadOptionsAreRefusedBeforeAnythingIsWritten) {
  const test::TempDir tmp("video-bad");
  const Scenario sc = loadScenario(kPaper, {"followers=3", "duration_s=1"});
  const auto refused = [&](VideoOptions v, const std::string& field) {
    const fs::path out = tmp.path() / "out";
    try {
      runWith(sc, out, v);
      ADD_FAILURE() << "accepted " << v.path;
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
    EXPECT_FALSE(fs::exists(out)) << field;
    EXPECT_TRUE(fs::is_empty(tmp.path())) << field;
  };
  VideoOptions ok;
  ok.path = (tmp.path() / videoName()).string();
  VideoOptions v = ok;
  v.fps = 0.0;
  refused(v, "--video-fps");
  v = ok, v.speed = -1.0;
  refused(v, "--video-speed");
  v = ok, v.follower = 4;
  refused(v, "--video-follower");
  v = ok, v.cameras = {1};  // the ideal sensor has no camera frames
  refused(v, "--video-cameras");
  v = ok, v.stills = 101;
  refused(v, "--video-stills");
  v = ok, v.path = (tmp.path() / "no-such-dir" / videoName()).string();
  refused(v, "--video");
  v = ok, v.path = (tmp.path() / "run.mkv").string();
  refused(v, "--video");
  { std::ofstream(ok.path) << "earlier"; }
  const auto before = fileText(ok.path);
  try {
    runWith(sc, tmp.path() / "out", ok);
    ADD_FAILURE() << "replaced a file without force";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "--video");
  }
  EXPECT_EQ(fileText(ok.path), before);
}

TEST(TrackVideo, TheReplayAtItsOwnTimeWithTheSameTrackCsvAsWithout) {
  const test::TempDir tmp("video-track");
  const std::string seq = std::string(PLATOON_DATA_DIR) + "/sequences/apriltag";
  TrackOptions o;
  o.input = seq + "/follower-1/image-%06d.jpg";  // 120 frames at 15 fps: 8 s
  o.camera_file = seq + "/camera.xml";
  o.marker.type = MarkerType::apriltag;
  o.tracker.response = "linear";
  o.fps = 15.0;
  o.controller_file = kPaper;
  o.plots = false;
  o.output_dir = (tmp.path() / "without").string();
  runTrack(o);
  o.output_dir = (tmp.path() / "with").string();
  o.video.path = (tmp.path() / "with" / videoName()).string();
  o.video.stills = 2;
  runTrack(o);
  EXPECT_EQ(fileText(tmp.path() / "with" / "track.csv"), fileText(tmp.path() / "without" / "track.csv"));

  cv::VideoCapture cap(o.video.path);
  ASSERT_TRUE(cap.isOpened());
  std::size_t n = 0;
  cv::Mat last;
  for (cv::Mat f; cap.read(f);) ++n, last = f.clone();
  EXPECT_EQ(n, 240u);  // 8 s at 30 frames/s: each footage frame shows twice
  EXPECT_EQ(last.size(), cv::Size(1280, 720));
  const fs::path index = fs::path(o.video.path).replace_extension(".csv");
  EXPECT_EQ(csvRow(index, 240)[0], "239");
  EXPECT_EQ(csvRow(index, 240)[2], "2");  // the second still is the last frame
  EXPECT_TRUE(fs::exists(tmp.path() / "with" / "run-still-1.png"));
  EXPECT_TRUE(fs::exists(tmp.path() / "with" / "run-still-2.png"));
}
