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

fs::path stemPathOf(const std::string& video, const std::string& suffix) {
  const fs::path p(video);
  return p.parent_path() / (p.stem().string() + suffix);
}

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

// The format this machine writes (mp4 where OpenCV's FFmpeg has it, else avi); tests need one.
std::string videoName() { return "run." + (videoFormats().empty() ? std::string("none") : videoFormats().front()); }

fs::path indexOf(const std::string& video) { return stemPathOf(video, "-frames.csv"); }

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

// Frames that show which source step they came from (for step k, a white band at columns
// [40 k, 40 k + 40) on black): a video of a 2 s run whose steps come at 15 Hz, at 30 frames/s and
// the given speed, decoded frame by frame.
std::vector<int> stepsShown(double speed, const fs::path& dir) {
  VideoOptions o;
  o.path = (dir / videoName()).string();
  o.speed = speed;
  VideoRecording recording(o, VideoContext{1, false, 2.0, true, "", {}}, false);  // force: the second run replaces it
  for (int k = 0; k < 30; ++k) {
    cv::Mat frame(720, 1280, CV_8UC3, cv::Scalar::all(0));
    frame(cv::Rect(40 * k, 0, 40, 720)).setTo(cv::Scalar::all(255));
    recording.write(frame, (k + 1) / 15.0);
  }
  recording.finish();
  std::vector<int> shown;
  cv::VideoCapture cap(o.path);
  for (cv::Mat f; cap.read(f);) {
    cv::Mat columns;
    cv::reduce(f, columns, 0, cv::REDUCE_AVG, CV_64F);
    cv::Point brightest;
    double best = -1.0;
    for (int u = 0; u < columns.cols; ++u)
      if (columns.at<cv::Vec3d>(0, u)[0] > best) best = columns.at<cv::Vec3d>(0, u)[0], brightest.x = u;
    shown.push_back(brightest.x / 40);
  }
  return shown;
}

TEST(VideoRecording, EachFrameShowsTheLastStepAtOrBeforeItsTime) {
  const test::TempDir tmp("video-timeline");
  // Speed 1: frame j at j / 30 s shows step floor(j / 2).
  const std::vector<int> real_time = stepsShown(1.0, tmp.path());
  ASSERT_EQ(real_time.size(), 60u);
  for (std::size_t j = 0; j < real_time.size(); ++j) EXPECT_EQ(real_time[j], static_cast<int>(j / 2)) << j;
  // Speed 4: frame j at 4 j / 30 s shows step floor(2 j).
  const std::vector<int> fast = stepsShown(4.0, tmp.path());
  ASSERT_EQ(fast.size(), 15u);
  for (std::size_t j = 0; j < fast.size(); ++j) EXPECT_EQ(fast[j], static_cast<int>(2 * j)) << j;
}

TEST(VideoOptions, CheckedAgainstTheRun) {
  const test::TempDir tmp("video-check");
  VideoOptions o;
  o.path = (tmp.path() / videoName()).string();
  const auto field = [&](const VideoOptions& v, const VideoContext& c) {
    try {
      checkVideoOptions(v, c);
    } catch (const ConfigError& e) {
      return e.field() + ": " + e.reason();
    }
    return std::string("accepted");
  };
  const VideoContext run{3, true, 10.0, false, "", {}};
  EXPECT_EQ(field(o, run), "accepted");
  VideoContext own = run;
  own.reserved = {(tmp.path() / "." / videoName()).string()};  // the same file, spelt otherwise
  EXPECT_EQ(field(o, own), "--video: is one of the run's own files");
  VideoOptions slow = o;
  slow.speed = 1e-4;  // 3e6 frames for 10 s
  EXPECT_EQ(field(slow, run).substr(0, 30), "--video-speed: gives 3000000 f");
  VideoOptions stills = o;
  stills.stills = 2;
  VideoContext unknown = run;
  unknown.duration_s = 0.0;
  EXPECT_EQ(field(stills, unknown).substr(0, 36), "--video-stills: needs a run of known");
  EXPECT_EQ(field(stills, run), "accepted");
  // The results directory the run creates, named with a trailing separator.
  VideoOptions inside = o;
  inside.path = (tmp.path() / "out" / videoName()).string();
  VideoContext creates = run;
  creates.created_dir = (tmp.path() / "out").string() + "/";
  EXPECT_EQ(field(inside, creates), "accepted");
  EXPECT_EQ(field(inside, run), "--video: directory does not exist");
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
    const std::vector<std::string> row = csvRow(indexOf(video.path), k + 1);
    ASSERT_EQ(row.size(), 8u);
    EXPECT_EQ(std::stoul(row[0]), k);
    EXPECT_NEAR(std::stod(row[1]), run.steps[k].t, 1e-6);
    const TopViewMapping m{std::stod(row[3]), std::stod(row[4]), std::stod(row[5]), std::stod(row[6]),
                           std::stod(row[7])};
    const PlatoonStep& step = run.steps[k];
    std::vector<cv::Scalar> colours{leaderColour()};
    for (const FollowerStep& f : step.followers) colours.push_back(stateColour(followerState(f, law, step.t)));
    const int r = static_cast<int>(0.5 * std::hypot(0.30, 0.24) * m.px_per_m) + 3;
    for (std::size_t j = 0; j < colours.size(); ++j) {
      // log.csv: a header, then t,follower,x,y,... for the leader and the 3 followers at each step.
      const std::vector<std::string> logged = csvRow(tmp.path() / "out" / "log.csv", 1 + 4 * k + j);
      ASSERT_EQ(std::stoul(logged[1]), j);
      EXPECT_NEAR(std::stod(logged[0]), step.t, 1e-6);  // 9 digits
      const cv::Point2d expected = m.toPixel(std::stod(logged[2]), std::stod(logged[3]));
      int count = 0;
      const cv::Point2d seen = centroidNear(frames[k], expected, r, colours[j], count);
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
  const fs::path index = indexOf(video.path);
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
  const fs::path index = indexOf(o.video.path);
  EXPECT_EQ(csvRow(index, 240)[0], "239");
  EXPECT_EQ(csvRow(index, 240)[2], "2");  // the second still is the last frame
  EXPECT_TRUE(fs::exists(tmp.path() / "with" / "run-still-1.png"));
  EXPECT_TRUE(fs::exists(tmp.path() / "with" / "run-still-2.png"));
}
