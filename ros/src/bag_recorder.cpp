#include "platoon_ros/bag_recorder.hpp"

#include <rosbag/exceptions.h>

#include <cstdio>
#include <filesystem>

#include "platoon/core/config_error.hpp"
#include "platoon/io/output/output_dir.hpp"
#include "platoon_ros/conversions.hpp"

namespace fs = std::filesystem;

namespace platoon {
namespace {

std_msgs::Header header(double t, const std::string& frame_id, std::size_t seq) {
  std_msgs::Header h;
  h.stamp = rosmsg::simStamp(t);
  h.frame_id = frame_id;
  h.seq = static_cast<std::uint32_t>(seq);
  return h;
}

}  // namespace

void BagRecorder::check(const std::string& path, bool force) {
  try {
    checkOutputFile(path, force);
  } catch (const ConfigError& e) {
    throw ConfigError("--record-bag", e.reason(), e.source());
  }
}

BagRecorder::BagRecorder(const std::string& path, const CameraModel& camera, bool force)
    : path_(path), part_(path + ".part"), camera_(camera) {
  check(path, force);
  rosmsg::toCameraInfo(camera, std_msgs::Header{});  // refuses a camera CameraInfo cannot describe, before writing
  try {
    bag_.open(part_, rosbag::bagmode::Write);
    bag_.setCompression(rosbag::compression::LZ4);
  } catch (const rosbag::BagException& e) {
    throw ConfigError("--record-bag", std::string("cannot write: ") + e.what(), part_);
  }
}

BagRecorder::~BagRecorder() {
  if (finished_) return;
  try {
    bag_.close();
  } catch (const rosbag::BagException&) {  // the partial bag goes anyway
  }
  std::remove(part_.c_str());
}

template <typename Message>
void BagRecorder::write(const std::string& topic, const ros::Time& t, const Message& msg) {
  try {
    bag_.write(topic, t, msg);
  } catch (const rosbag::BagException& e) {
    throw ConfigError("", std::string("write error: ") + e.what(), part_);
  }
}

void BagRecorder::frame(const ImageSensor::FrameInfo& info, const vpImage<unsigned char>& I) {
  const std_msgs::Header h = header(info.t, rosmsg::cameraFrameId(info.follower), info.frame);
  const std::string ns = rosmsg::robotNamespace(info.follower) + "/camera/";
  write(ns + "image_raw", h.stamp, rosmsg::toImageMsg(I, h));
  write(ns + "camera_info", h.stamp, rosmsg::toCameraInfo(camera_, h));
}

void BagRecorder::step(const PlatoonStep& step) {
  const std_msgs::Header h = header(step.t, "world", step.index);
  write(rosmsg::robotNamespace(0) + "/ground_truth", h.stamp, rosmsg::toPoseMsg(step.leader, h));
  for (const FollowerStep& f : step.followers) {
    write(rosmsg::robotNamespace(f.follower) + "/ground_truth", h.stamp, rosmsg::toPoseMsg(f.pose, h));
    write(rosmsg::robotNamespace(f.follower) + "/cmd_vel", h.stamp, rosmsg::toTwist(f.command));
  }
}

void BagRecorder::finish() {
  try {
    bag_.close();
  } catch (const rosbag::BagException& e) {
    throw ConfigError("", std::string("write error: ") + e.what(), part_);
  }
  std::error_code ec;
  fs::rename(part_, path_, ec);
  if (ec) throw ConfigError("", "cannot rename into place: " + ec.message(), part_);
  finished_ = true;
}

}  // namespace platoon
