#pragma once
// A rosbag's camera topic as platoon-track's frame source (rosbag C++ API: no master, no node).
//   - frames: the sensor_msgs/Image messages of the topic, in the bag's order, numbered from 0;
//     stamp = header.stamp (the bag's record time if the header's is 0, "unset") minus the first
//     frame's. A message toGrey cannot convert (16UC1, a short data array) is an `unreadable` frame.
//   - camera: the first sensor_msgs/CameraInfo on the topic's sibling `camera_info`
//     (/robot1/camera/image_raw -> /robot1/camera/camera_info), if the bag holds one.
//   - ground truth: for a topic in a robotI namespace, when the bag holds /robotI/ground_truth and
//     /robot(I-1)/ground_truth (geometry_msgs/PoseStamped, as platoon-sim --record-bag writes them),
//     each frame's (d, beta) = rangeBearing(follower, predecessor) of the two poses nearest in time
//     (header stamps) to the frame's.

#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/CameraInfo.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "platoon/io/sources/frame_source.hpp"

namespace platoon {

/// The sensor_msgs/Image topics of a bag, sorted. @throws ConfigError naming the file if it does not open.
std::vector<std::string> bagImageTopics(const std::string& bag_file);

class BagFrameSource final : public FrameSource {
 public:
  /// @throws ConfigError naming the file if it does not open as a bag, or naming --topic if the topic
  /// is not in it or is not a sensor_msgs/Image (the message lists the bag's image topics).
  BagFrameSource(const std::string& bag_file, const std::string& image_topic);

  bool next(SequenceFrame& frame) override;
  std::size_t size() const override { return size_; }
  const std::string& kind() const override { return kind_; }
  /// The bag's CameraInfo. @throws ConfigError naming the bag and the CameraInfo's field.
  std::optional<CameraFile> camera(double range_m) const override;
  std::string timeSource() const override { return "bag"; }
  bool hasTruth() const override { return !follower_.empty(); }

  const std::string& cameraInfoTopic() const { return info_topic_; }
  /// The ground-truth topics of the follower and its predecessor (empty if the bag has none).
  const std::pair<std::string, std::string>& truthTopics() const { return truth_topics_; }

 private:
  using Track = std::vector<std::pair<ros::Time, Pose2>>;  // sorted by stamp
  std::string file_, kind_{"rosbag"}, info_topic_;
  std::pair<std::string, std::string> truth_topics_;
  rosbag::Bag bag_;
  std::unique_ptr<rosbag::View> view_;
  rosbag::View::iterator it_;
  std::size_t size_{0}, pos_{0};
  std::optional<sensor_msgs::CameraInfo> info_;
  Track follower_, predecessor_;
  std::optional<ros::Time> first_;
};

}  // namespace platoon
