#pragma once
// platoon-sim --record-bag: the image sensor's run as a rosbag (LZ4), with the topics a robot's bag
// would have, for every follower i:
//   /robotI/camera/image_raw    sensor_msgs/Image (mono8) at each frame's time
//   /robotI/camera/camera_info  sensor_msgs/CameraInfo, with each frame
//   /robotI/ground_truth        geometry_msgs/PoseStamped (frame "world") at every control step
//   /robotI/cmd_vel             geometry_msgs/Twist, the command applied from that step
// and /robot0/ground_truth for the leader. Stamps (and record times) are rosmsg::simStamp(t), the
// simulator node's clock: ROS time 1 s + t, since ROS reads a stamp of 0 as "unset".
// The bag is written to "<path>.part" and renamed on finish(); without finish() it is removed.

#include <rosbag/bag.h>

#include <string>

#include "platoon/camera/camera_model.hpp"
#include "platoon/sim/image_sensor.hpp"
#include "platoon/sim/platoon_simulation.hpp"

namespace platoon {

class BagRecorder {
 public:
  /// Whether the constructor would accept `path`, changing nothing: a file that exists is refused
  /// without force. @throws ConfigError naming the path.
  static void check(const std::string& path, bool force);
  /// @param camera the frames' camera (its CameraInfo); ViSP's kud/kdu distortion has no CameraInfo
  /// model and is refused. @throws ConfigError as check(), or if the bag cannot be written.
  BagRecorder(const std::string& path, const CameraModel& camera, bool force);
  ~BagRecorder();
  BagRecorder(const BagRecorder&) = delete;
  BagRecorder& operator=(const BagRecorder&) = delete;

  void frame(const ImageSensor::FrameInfo& info, const vpImage<unsigned char>& I);
  void step(const PlatoonStep& step);
  /// Closes the bag and renames it into place. @throws ConfigError on a write error.
  void finish();

 private:
  template <typename Message>
  void write(const std::string& topic, const ros::Time& t, const Message& msg);

  std::string path_, part_;
  CameraModel camera_;
  rosbag::Bag bag_;
  bool finished_{false};
};

}  // namespace platoon
