// The rosbag frame source on small bags written here with rosbag::Bag: encodings decode to the grey
// levels worked out by hand, a frame that cannot be converted is one unreadable frame, stamps and
// ground truth come from the messages, and errors name what is wrong.
#include "platoon_ros/bag_source.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <gtest/gtest.h>
#include <rosbag/bag.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "platoon/core/config_error.hpp"
#include "platoon/io/runners/track_run.hpp"
#include "platoon_ros/conversions.hpp"
#include "temp_dir.hpp"

using namespace platoon;

namespace {

constexpr unsigned kW = 8, kH = 6;
const std::string kTopic = "/robot1/camera/image_raw";

// A kW x kH image, every pixel `pixel` (its bytes per pixel in the encoding's order).
sensor_msgs::Image uniform(const std::string& encoding, const std::vector<std::uint8_t>& pixel, double stamp) {
  sensor_msgs::Image m;
  m.header.stamp = ros::Time(stamp);
  m.header.frame_id = "robot1/camera";
  m.width = kW;
  m.height = kH;
  m.encoding = encoding;
  m.step = static_cast<std::uint32_t>(kW * pixel.size());
  for (unsigned i = 0; i < kW * kH; ++i) m.data.insert(m.data.end(), pixel.begin(), pixel.end());
  return m;
}

// An RGGB mosaic of a uniform colour (r, g, b): even rows R G R G ..., odd rows G B G B ...
sensor_msgs::Image rggb(std::uint8_t r, std::uint8_t g, std::uint8_t b, double stamp) {
  sensor_msgs::Image m = uniform("bayer_rggb8", {0}, stamp);
  for (unsigned y = 0; y < kH; ++y)
    for (unsigned x = 0; x < kW; ++x) m.data[y * kW + x] = y % 2 == 0 ? (x % 2 == 0 ? r : g) : (x % 2 == 0 ? g : b);
  return m;
}

sensor_msgs::CameraInfo info(double stamp) {
  sensor_msgs::CameraInfo c;
  c.header.stamp = ros::Time(stamp);
  c.width = kW;
  c.height = kH;
  c.K = {4.0, 0.0, 3.5, 0.0, 4.0, 2.5, 0.0, 0.0, 1.0};
  c.distortion_model = "plumb_bob";
  c.D = {0.0, 0.0, 0.0, 0.0, 0.0};
  return c;
}

geometry_msgs::PoseStamped pose(double x, double y, double phi, double stamp) {
  std_msgs::Header h;
  h.stamp = ros::Time(stamp);
  h.frame_id = "world";
  return rosmsg::toPoseMsg(Pose2{x, y, phi}, h);
}

// mono8 77, bgr8 and rgb8 (R, G, B) = (200, 0, 0), a 16UC1 frame, a bayer_rggb8 mosaic of
// (200, 100, 50), at 10.0, 10.5, 11.25, 11.5, 12.0 s, with a CameraInfo and both robots' poses.
std::string writeBag(const test::TempDir& dir) {
  const std::string path = (dir / "small.bag").string();
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  bag.setCompression(rosbag::compression::LZ4);
  bag.write("/robot1/camera/camera_info", ros::Time(10.0), info(10.0));
  bag.write(kTopic, ros::Time(10.0), uniform("mono8", {77}, 10.0));
  bag.write(kTopic, ros::Time(10.5), uniform("bgr8", {0, 0, 200}, 10.5));
  bag.write(kTopic, ros::Time(11.25), uniform("rgb8", {200, 0, 0}, 11.25));
  bag.write(kTopic, ros::Time(11.5), uniform("16UC1", {0, 1}, 11.5));
  bag.write(kTopic, ros::Time(12.0), rggb(200, 100, 50, 12.0));
  // Predecessor 1 m straight ahead until 11 s, then 1 m ahead and 1 m to the left.
  bag.write("/robot0/ground_truth", ros::Time(10.0), pose(1.0, 0.0, 0.0, 10.0));
  bag.write("/robot1/ground_truth", ros::Time(10.0), pose(0.0, 0.0, 0.0, 10.0));
  bag.write("/robot0/ground_truth", ros::Time(11.0), pose(2.0, 1.0, 0.0, 11.0));
  bag.write("/robot1/ground_truth", ros::Time(11.0), pose(1.0, 0.0, 0.0, 11.0));
  bag.write("/robot1/cmd_vel", ros::Time(10.0), rosmsg::toTwist(Command{0.1, 0.0}));
  bag.close();
  return path;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no ConfigError";
}

unsigned char centre(const SequenceFrame& f) { return f.image[kH / 2][kW / 2]; }

}  // namespace

TEST(BagFrameSource, DecodesEachEncodingToItsGreyLevel) {
  const test::TempDir dir("bag-source");
  BagFrameSource source(writeBag(dir), kTopic);
  EXPECT_EQ(source.size(), 5u);
  EXPECT_EQ(source.kind(), "rosbag");
  SequenceFrame f;
  ASSERT_TRUE(source.next(f));
  EXPECT_EQ(f.status, FrameStatus::ok);
  EXPECT_EQ(f.image.getWidth(), kW);
  EXPECT_EQ(f.image.getHeight(), kH);
  EXPECT_EQ(centre(f), 77);
  // BT.601 luma, as OpenCV computes it: 0.299 * 200 = 59.8 -> 60 (0.114 * 200 = 23 had R and B been swapped).
  ASSERT_TRUE(source.next(f));
  EXPECT_EQ(f.status, FrameStatus::ok);
  EXPECT_EQ(centre(f), 60);
  ASSERT_TRUE(source.next(f));
  EXPECT_EQ(f.status, FrameStatus::ok);
  EXPECT_EQ(centre(f), 60);
  // 16-bit: one unreadable frame, named by its encoding; the next frame still comes.
  ASSERT_TRUE(source.next(f));
  EXPECT_EQ(f.status, FrameStatus::unreadable);
  EXPECT_NE(f.reason.find("16UC1"), std::string::npos) << f.reason;
  // RGGB of (200, 100, 50), demosaiced inside: 0.299 * 200 + 0.587 * 100 + 0.114 * 50 = 124.2 (a
  // BGGR reading would give 96.5).
  ASSERT_TRUE(source.next(f));
  EXPECT_EQ(f.status, FrameStatus::ok);
  EXPECT_EQ(centre(f), 124);
  EXPECT_FALSE(source.next(f));
}

TEST(BagFrameSource, StampsFromTheHeadersRelativeToTheFirstFrame) {
  const test::TempDir dir("bag-source");
  BagFrameSource source(writeBag(dir), kTopic);
  EXPECT_EQ(source.timeSource(), "bag");
  std::vector<double> stamps;
  std::vector<std::size_t> indices;
  for (SequenceFrame f; source.next(f);) {
    ASSERT_TRUE(f.stamp.has_value());
    stamps.push_back(*f.stamp);
    indices.push_back(f.index);
    EXPECT_TRUE(f.file.empty());
  }
  EXPECT_EQ(stamps, (std::vector<double>{0.0, 0.5, 1.25, 1.5, 2.0}));
  EXPECT_EQ(indices, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
}

TEST(BagFrameSource, CameraFromTheSiblingCameraInfo) {
  const test::TempDir dir("bag-source");
  const BagFrameSource source(writeBag(dir), kTopic);
  EXPECT_EQ(source.cameraInfoTopic(), "/robot1/camera/camera_info");
  const std::optional<CameraFile> c = source.camera(1.5);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->pinhole.width, kW);
  EXPECT_EQ(c->pinhole.height, kH);
  EXPECT_DOUBLE_EQ(c->pinhole.cam.get_px(), 4.0);
  EXPECT_DOUBLE_EQ(c->pinhole.cam.get_u0(), 3.5);
  EXPECT_DOUBLE_EQ(c->pinhole.cam.get_v0(), 2.5);
  EXPECT_DOUBLE_EQ(c->pinhole.range_m, 1.5);
  EXPECT_FALSE(c->distorted);
}

TEST(BagFrameSource, GroundTruthFromTheNearestPoses) {
  const test::TempDir dir("bag-source");
  BagFrameSource source(writeBag(dir), kTopic);
  ASSERT_TRUE(source.hasTruth());
  EXPECT_EQ(source.truthTopics().first, "/robot1/ground_truth");
  EXPECT_EQ(source.truthTopics().second, "/robot0/ground_truth");
  // Frames at 10.0 and 10.5 s: the poses at 10 s (1 m ahead); at 11.25 s and later: those at 11 s
  // (1 m ahead, 1 m left: sqrt(2) m at +45 deg).
  const std::vector<RangeBearing> expected{
      {1.0, 0.0}, {1.0, 0.0}, {std::sqrt(2.0), M_PI / 4}, {std::sqrt(2.0), M_PI / 4}, {std::sqrt(2.0), M_PI / 4}};
  std::size_t n = 0;
  for (SequenceFrame f; source.next(f); ++n) {
    ASSERT_TRUE(f.truth.has_value()) << n;
    EXPECT_NEAR(f.truth->range, expected[n].range, 1e-12) << n;
    EXPECT_NEAR(f.truth->bearing, expected[n].bearing, 1e-12) << n;
  }
  EXPECT_EQ(n, expected.size());
}

TEST(BagFrameSource, NoGroundTruthWithoutThePredecessorsPoses) {
  const test::TempDir dir("bag-source");
  const std::string path = (dir / "alone.bag").string();
  {
    rosbag::Bag bag(path, rosbag::bagmode::Write);
    bag.write("/robot2/camera/image_raw", ros::Time(1.0), uniform("mono8", {9}, 1.0));
    bag.write("/robot2/ground_truth", ros::Time(1.0), pose(0.0, 0.0, 0.0, 1.0));
  }
  BagFrameSource source(path, "/robot2/camera/image_raw");
  EXPECT_FALSE(source.hasTruth());
  EXPECT_FALSE(source.camera(2.0).has_value());
  SequenceFrame f;
  ASSERT_TRUE(source.next(f));
  EXPECT_FALSE(f.truth.has_value());
}

TEST(BagFrameSource, ErrorsNameTheFileAndListTheImageTopics) {
  const test::TempDir dir("bag-source");
  const std::string path = writeBag(dir);
  const std::string absent = errorOf([&] { BagFrameSource(path, "/robot9/camera/image_raw"); });
  EXPECT_NE(absent.find(path + ": --topic: '/robot9/camera/image_raw' is not in the bag"), std::string::npos) << absent;
  EXPECT_NE(absent.find("its image topics: /robot1/camera/image_raw"), std::string::npos) << absent;
  const std::string wrong_type = errorOf([&] { BagFrameSource(path, "/robot1/cmd_vel"); });
  EXPECT_NE(wrong_type.find("'/robot1/cmd_vel' is a geometry_msgs/Twist, not a sensor_msgs/Image"), std::string::npos)
      << wrong_type;
  EXPECT_EQ(bagImageTopics(path), std::vector<std::string>{kTopic});

  const std::string junk = (dir / "junk.bag").string();
  std::ofstream(junk) << "not a bag\n";
  const std::string unopened = errorOf([&] { BagFrameSource(junk, kTopic); });
  EXPECT_EQ(unopened.rfind(junk + ": cannot open as a rosbag", 0), 0u) << unopened;
  const std::string missing = errorOf([&] { BagFrameSource((dir / "none.bag").string(), kTopic); });
  EXPECT_EQ(missing, (dir / "none.bag").string() + ": no such file");
}

// runTrack on the bag: every message is a row, the 16UC1 one unreadable and the run goes on, the
// camera and the time come from the bag.
TEST(BagFrameSource, RunTrackReadsEveryFrame) {
  const test::TempDir dir("bag-source");
  const std::string path = writeBag(dir);
  TrackOptions o;
  o.input = path;
  o.open_source = [&] { return std::make_unique<BagFrameSource>(path, kTopic); };
  o.marker.type = MarkerType::sphere;
  o.output_dir = (dir / "out").string();
  o.plots = false;
  std::vector<std::string> log;
  o.log = [&](const std::string& line) { log.push_back(line); };
  const TrackResult r = runTrack(o);
  EXPECT_EQ(r.frames, 5u);
  EXPECT_EQ(r.unreadable, 1u);
  EXPECT_EQ(r.detected + r.not_detected, 4u);
  bool logged = false;
  for (const std::string& line : log) logged = logged || line.rfind("frame 3: unreadable: ", 0) == 0;
  EXPECT_TRUE(logged);

  std::ifstream csv(r.track_csv);
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.substr(0, 9), "frame,t,f");
  EXPECT_NE(line.find(",range_true_m,bearing_true_rad,range_err_m,bearing_err_rad"), std::string::npos);
  std::vector<std::string> t;
  while (std::getline(csv, line)) {
    std::stringstream row(line);
    std::string frame, time;
    std::getline(row, frame, ',');
    std::getline(row, time, ',');
    t.push_back(time);
  }
  EXPECT_EQ(t, (std::vector<std::string>{"0", "0.5", "1.25", "1.5", "2"}));

  std::ifstream in(r.summary_json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["input_kind"], "rosbag");
  EXPECT_EQ(j["time_source"], "bag");
  EXPECT_EQ(j["camera_source"], "rosbag");
  EXPECT_EQ(j["camera_name"], "/robot1/camera/camera_info");

  // A bag's frames carry their stamps: --fps and --timestamps are errors, before anything is written.
  o.output_dir = (dir / "out2").string();
  o.fps = 30.0;
  EXPECT_EQ(errorOf([&] { runTrack(o); }), path + ": --fps: the frames carry their own stamps (bag)");
  EXPECT_FALSE(std::filesystem::exists(o.output_dir));
}
