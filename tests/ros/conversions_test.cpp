#include "platoon_ros/conversions.hpp"

#include <gtest/gtest.h>
#include <sensor_msgs/image_encodings.h>

#include <cmath>
#include <functional>
#include <limits>

#include "platoon/core/config_error.hpp"

using namespace platoon;
using namespace platoon::rosmsg;
namespace enc = sensor_msgs::image_encodings;

namespace {
// The field a ConfigError from `f` names, or "(no error)".
std::string errorField(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "(no error)";
}

sensor_msgs::Image image(const std::string& encoding, unsigned width, unsigned height, unsigned channels,
                         std::vector<std::uint8_t> data) {
  sensor_msgs::Image m;
  m.encoding = encoding;
  m.width = width;
  m.height = height;
  m.step = width * channels;
  m.data = std::move(data);
  return m;
}
}  // namespace

TEST(RosImage, Mono8IsCopiedAsIs) {
  vpImage<unsigned char> I;
  toGrey(image(enc::MONO8, 2, 2, 1, {0, 50, 200, 255}), I);
  ASSERT_EQ(I.getWidth(), 2u);
  ASSERT_EQ(I.getHeight(), 2u);
  EXPECT_EQ(I[0][1], 50);
  EXPECT_EQ(I[1][0], 200);
  EXPECT_EQ(I[1][1], 255);
}

TEST(RosImage, ColourBecomesLuma) {
  // Y = 0.299 R + 0.587 G + 0.114 B = 0.299 * 30 + 0.587 * 20 + 0.114 * 10 = 21.85 -> 22.
  vpImage<unsigned char> bgr, rgb;
  toGrey(image(enc::BGR8, 1, 1, 3, {10, 20, 30}), bgr);
  toGrey(image(enc::RGB8, 1, 1, 3, {30, 20, 10}), rgb);
  EXPECT_EQ(bgr[0][0], 22);
  EXPECT_EQ(rgb[0][0], 22);
}

TEST(RosImage, UniformBayerDebayersToItsLevel) {
  vpImage<unsigned char> I;
  toGrey(image(enc::BAYER_RGGB8, 4, 4, 1, std::vector<std::uint8_t>(16, 100)), I);
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) EXPECT_EQ(I[r][c], 100) << r << "," << c;
}

TEST(RosImage, RefusesWhatItCannotRead) {
  vpImage<unsigned char> I;
  EXPECT_EQ(errorField([&] { toGrey(image(enc::MONO16, 2, 1, 2, {0, 0, 0, 0}), I); }), "encoding");
  sensor_msgs::Image truncated = image(enc::BGR8, 4, 4, 3, std::vector<std::uint8_t>(40));
  EXPECT_EQ(errorField([&] { toGrey(truncated, I); }), "data");
  truncated.step = 8;  // fewer bytes per row than 4 bgr8 pixels
  EXPECT_EQ(errorField([&] { toGrey(truncated, I); }), "step");
}

TEST(RosCameraInfo, RoundTripsTheDefaultCamera) {
  const CameraModel cam = defaultCamera();
  const CameraFile back = fromCameraInfo(toCameraInfo(cam, std_msgs::Header{}), 2.0);
  EXPECT_EQ(back.pinhole.width, 640u);
  EXPECT_EQ(back.pinhole.height, 480u);
  EXPECT_DOUBLE_EQ(back.pinhole.cam.get_px(), cam.cam.get_px());
  EXPECT_DOUBLE_EQ(back.pinhole.cam.get_py(), cam.cam.get_py());
  EXPECT_DOUBLE_EQ(back.pinhole.cam.get_u0(), cam.cam.get_u0());
  EXPECT_DOUBLE_EQ(back.pinhole.cam.get_v0(), cam.cam.get_v0());
  EXPECT_FALSE(back.distorted);
}

TEST(RosCameraInfo, PlumbBobIsUndistortedUnknownModelsAreRefused) {
  sensor_msgs::CameraInfo info = toCameraInfo(defaultCamera(), std_msgs::Header{});
  info.D = {-0.2, 0.05, 0.0, 0.0, 0.0};
  const CameraFile c = fromCameraInfo(info, 2.0);
  EXPECT_TRUE(c.distorted);
  EXPECT_DOUBLE_EQ(c.D.at<double>(0, 0), -0.2);
  info.distortion_model = "equidistant";
  EXPECT_EQ(errorField([&] { fromCameraInfo(info, 2.0); }), "distortion_model");
  info.K[0] = 0.0;
  EXPECT_EQ(errorField([&] { fromCameraInfo(info, 2.0); }), "K");
}

TEST(RosPose, HeadingRoundTrips) {
  for (double phi : {0.0, 0.7, -2.5, 3.1}) {
    const Pose2 back = fromPoseMsg(toPoseMsg(Pose2{1.5, -2.0, phi}, std_msgs::Header{}));
    EXPECT_DOUBLE_EQ(back.x, 1.5);
    EXPECT_DOUBLE_EQ(back.y, -2.0);
    EXPECT_NEAR(back.phi, phi, 1e-15);
  }
}

TEST(RosTwist, NanCommandIsRefused) {
  geometry_msgs::Twist t = toTwist(Command{0.3, -0.1});
  EXPECT_EQ(fromTwist(t).v, 0.3);
  EXPECT_EQ(fromTwist(t).omega, -0.1);
  t.angular.z = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fromTwist(t), ConfigError);
}

TEST(RosDiagnostics, TheSimulatorReadsBackExactlyWhatTheFollowerDecided) {
  FollowerController follower(PpcSpec{}, PpcGains{}, MarkerLossParams{});
  const double t = 1.0 / 3.0;
  const FollowerDecision d = follower.decide(Measurement{true, 0.9137, -0.0123}, t);
  MarkerMeasurement m;
  m.status = TrackStatus::ok;
  m.range = 0.9137;
  m.bearing = -0.0123;
  ReportedStep r;
  readMeasurement(measurementMsg(m, std_msgs::Header{}), r);
  const diagnostic_msgs::DiagnosticArray funnel = funnelMsg(d, follower.law(), t, std_msgs::Header{});
  readFunnel(funnel, r);
  EXPECT_TRUE(r.measured.visible);
  EXPECT_EQ(r.measured.range, 0.9137);
  EXPECT_EQ(r.measured.bearing, -0.0123);
  EXPECT_EQ(r.decision.mode, FollowerMode::tracking);
  EXPECT_EQ(r.decision.ppc.status, d.ppc.status);
  EXPECT_EQ(r.decision.ppc.e_d, d.ppc.e_d);  // bit for bit: 17 significant digits
  EXPECT_EQ(r.decision.command.v, d.command.v);
  EXPECT_EQ(r.decision.command.omega, d.command.omega);
  EXPECT_EQ(funnel.status.at(0).level, diagnostic_msgs::DiagnosticStatus::OK);

  const FollowerDecision lost = follower.decide(Measurement{}, 5.0);  // > hold_s later: stopped
  readFunnel(funnelMsg(lost, follower.law(), 5.0, std_msgs::Header{}), r);
  EXPECT_EQ(r.decision.mode, FollowerMode::lost_stop);
  EXPECT_EQ(funnelMsg(lost, follower.law(), 5.0, std_msgs::Header{}).status.at(0).level,
            diagnostic_msgs::DiagnosticStatus::ERROR);
}

TEST(RosDiagnostics, MalformedValuesNameTheKey) {
  MarkerMeasurement m;
  m.status = TrackStatus::ok;
  diagnostic_msgs::DiagnosticArray msg = measurementMsg(m, std_msgs::Header{});
  for (auto& kv : msg.status[0].values)
    if (kv.key == "range_m") kv.value = "nan";
  ReportedStep r;
  EXPECT_EQ(errorField([&] { readMeasurement(msg, r); }), "range_m");
}

TEST(RosCameraInfo, RectifiedImagesTakeP) {
  sensor_msgs::CameraInfo info = toCameraInfo(defaultCamera(), std_msgs::Header{});
  info.D = {-0.2, 0.05, 0.0, 0.0, 0.0};
  info.P = {300.0, 0.0, 310.0, 0.0, 0.0, 305.0, 235.0, 0.0, 0.0, 0.0, 1.0, 0.0};
  const CameraFile rect = fromCameraInfo(info, 2.0, true);
  EXPECT_FALSE(rect.distorted);  // already undistorted: D is not applied again
  EXPECT_DOUBLE_EQ(rect.pinhole.cam.get_px(), 300.0);
  EXPECT_DOUBLE_EQ(rect.pinhole.cam.get_py(), 305.0);
  EXPECT_DOUBLE_EQ(rect.pinhole.cam.get_u0(), 310.0);
  EXPECT_DOUBLE_EQ(rect.pinhole.cam.get_v0(), 235.0);
}

TEST(RosCameraInfo, VispDistortionCannotBeSent) {
  CameraModel cam = defaultCamera();
  cam.cam.initPersProjWithDistortion(320.0, 320.0, 319.5, 239.5, -0.1, 0.1);
  EXPECT_EQ(errorField([&] { toCameraInfo(cam, std_msgs::Header{}); }), "camera.distortion");
}

TEST(RosNames, RobotNamespaces) {
  EXPECT_EQ(robotNamespace(3), "/robot3");
  EXPECT_EQ(cameraFrameId(3), "robot3/camera");
  EXPECT_EQ(robotIndexOf("/robot12/camera/image_raw"), std::optional<std::size_t>(12));
  EXPECT_EQ(robotIndexOf("/robot2"), std::optional<std::size_t>(2));
  EXPECT_EQ(robotIndexOf("robot0/ground_truth"), std::optional<std::size_t>(0));
  EXPECT_FALSE(robotIndexOf("/myrobot3/camera"));
  EXPECT_FALSE(robotIndexOf("/robot/camera"));
}
