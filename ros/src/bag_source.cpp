#include "platoon_ros/bag_source.hpp"

#include <geometry_msgs/PoseStamped.h>
#include <rosbag/exceptions.h>
#include <sensor_msgs/Image.h>

#include <algorithm>
#include <filesystem>
#include <map>

#include "platoon/core/config_error.hpp"
#include "platoon/kinematics/unicycle.hpp"
#include "platoon_ros/conversions.hpp"

namespace platoon {
namespace {

constexpr const char* kImageType = "sensor_msgs/Image";

void openBag(rosbag::Bag& bag, const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) throw ConfigError("", "no such file", file);
  try {
    bag.open(file, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw ConfigError("", std::string("cannot open as a rosbag: ") + e.what(), file);
  }
}

// topic -> message type, for every connection in the bag.
std::map<std::string, std::string> topicTypes(rosbag::Bag& bag) {
  std::map<std::string, std::string> types;
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) types[c->topic] = c->datatype;
  return types;
}

std::string imageTopicList(const std::map<std::string, std::string>& types) {
  std::string list;
  for (const auto& [topic, type] : types)
    if (type == kImageType) list += (list.empty() ? "" : ", ") + topic;
  return list.empty() ? "the bag holds no " + std::string(kImageType) + " topic" : "its image topics: " + list;
}

// A header's stamp, or the bag's record time when the header's is unset (0).
ros::Time stampOf(const std_msgs::Header& header, const rosbag::MessageInstance& m) {
  return header.stamp.isZero() ? m.getTime() : header.stamp;
}

// The pose nearest in time to t (track not empty).
const Pose2& nearest(const std::vector<std::pair<ros::Time, Pose2>>& track, const ros::Time& t) {
  const auto after =
      std::lower_bound(track.begin(), track.end(), t,
                       [](const std::pair<ros::Time, Pose2>& p, const ros::Time& s) { return p.first < s; });
  if (after == track.begin()) return after->second;
  const auto before = std::prev(after);
  if (after == track.end() || (t - before->first) <= (after->first - t)) return before->second;
  return after->second;
}

}  // namespace

std::vector<std::string> bagImageTopics(const std::string& bag_file) {
  rosbag::Bag bag;
  openBag(bag, bag_file);
  std::vector<std::string> topics;
  for (const auto& [topic, type] : topicTypes(bag))
    if (type == kImageType) topics.push_back(topic);
  return topics;
}

BagFrameSource::BagFrameSource(const std::string& bag_file, const std::string& image_topic) : file_(bag_file) {
  openBag(bag_, file_);
  const std::map<std::string, std::string> types = topicTypes(bag_);
  const auto it = types.find(image_topic);
  if (it == types.end())
    throw ConfigError("--topic", "'" + image_topic + "' is not in the bag; " + imageTopicList(types), file_);
  if (it->second != kImageType)
    throw ConfigError(
        "--topic", "'" + image_topic + "' is a " + it->second + ", not a " + kImageType + "; " + imageTopicList(types),
        file_);
  view_ = std::make_unique<rosbag::View>(bag_, rosbag::TopicQuery(image_topic));
  size_ = view_->size();
  it_ = view_->begin();

  const std::string ns = image_topic.substr(0, image_topic.rfind('/'));
  const std::string info_topic = ns + "/camera_info";
  const auto info = types.find(info_topic);
  if (info != types.end() && info->second == "sensor_msgs/CameraInfo") {
    rosbag::View infos(bag_, rosbag::TopicQuery(info_topic));
    for (const rosbag::MessageInstance& m : infos) {
      if (const auto msg = m.instantiate<sensor_msgs::CameraInfo>()) {
        info_ = *msg;
        info_topic_ = info_topic;
        break;
      }
    }
  }

  // Ground truth: the robotI namespace's and robot(I-1)'s poses.
  const std::optional<std::size_t> index = rosmsg::robotIndexOf(image_topic);
  if (!index || *index == 0) return;
  const std::size_t i = *index;
  const std::string own = rosmsg::robotNamespace(i) + "/ground_truth";
  const std::string ahead = rosmsg::robotNamespace(i - 1) + "/ground_truth";
  auto isPose = [&](const std::string& topic) {
    const auto t = types.find(topic);
    return t != types.end() && t->second == "geometry_msgs/PoseStamped";
  };
  if (!isPose(own) || !isPose(ahead)) return;
  auto load = [&](const std::string& topic) {
    Track track;
    rosbag::View poses(bag_, rosbag::TopicQuery(topic));
    for (const rosbag::MessageInstance& m : poses) {
      const auto msg = m.instantiate<geometry_msgs::PoseStamped>();
      if (!msg) continue;
      try {
        track.emplace_back(stampOf(msg->header, m), rosmsg::fromPoseMsg(*msg));
      } catch (const ConfigError& e) {
        throw ConfigError(topic, e.field() + ": " + e.reason() + " at " + std::to_string(m.getTime().toSec()) + " s",
                          file_);
      }
    }
    std::stable_sort(track.begin(), track.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    return track;
  };
  Track follower = load(own), predecessor = load(ahead);
  if (follower.empty() || predecessor.empty()) return;
  follower_ = std::move(follower);
  predecessor_ = std::move(predecessor);
  truth_topics_ = {own, ahead};
}

std::optional<CameraFile> BagFrameSource::camera(double range_m) const {
  if (!info_) return std::nullopt;
  try {
    CameraFile c = rosmsg::fromCameraInfo(*info_, range_m);
    c.name = info_topic_;
    return c;
  } catch (const ConfigError& e) {
    throw ConfigError(info_topic_ + "." + e.field(), e.reason(), file_);
  }
}

bool BagFrameSource::next(SequenceFrame& f) {
  try {
    if (it_ == view_->end()) return false;
    const rosbag::MessageInstance& m = *it_;
    f.index = pos_++;
    f.file.clear();
    f.reason.clear();
    f.truth.reset();
    ros::Time stamp = m.getTime();
    try {
      const auto msg = m.instantiate<sensor_msgs::Image>();
      if (!msg) throw ConfigError("", "not a " + std::string(kImageType));
      stamp = stampOf(msg->header, m);
      rosmsg::toGrey(*msg, f.image);
      f.status = FrameStatus::ok;
    } catch (const ConfigError& e) {
      f.status = FrameStatus::unreadable;
      f.reason = "cannot convert the image message: " + std::string(e.what());
    } catch (const ros::Exception& e) {  // a message that does not deserialize
      f.status = FrameStatus::unreadable;
      f.reason = "cannot read the image message: " + std::string(e.what());
    }
    if (!first_) first_ = stamp;
    f.stamp = (stamp - *first_).toSec();
    if (!follower_.empty()) f.truth = rangeBearing(nearest(follower_, stamp), nearest(predecessor_, stamp));
    ++it_;
  } catch (const rosbag::BagException& e) {
    throw ConfigError("", std::string("cannot read the bag: ") + e.what(), file_);
  }
  return true;
}

}  // namespace platoon
