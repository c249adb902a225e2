// platoon_follower: one follower of the platoon as a ROS node, in its vehicle's namespace
// (/robot1, /robot2, ...). It runs the same tracker, PPC law, sampled-data guard and marker-loss
// policy as platoon-sim's followers, from the same scenario file, on its own camera only:
//   in:  camera/image_raw + camera/camera_info (image_transport::subscribeCamera)
//   out: cmd_vel (geometry_msgs/Twist), measurement and funnel (diagnostic_msgs/DiagnosticArray,
//        stamped with the image's header)
// Private parameters:
//   ~scenario     scenario YAML (default: the shipped paper.yaml)
//   ~index        this vehicle's place i >= 1 (default: N of a robotN namespace); an AprilTag
//                 tracker looks for tag id i - 1, its predecessor's
//   ~camera_file  ViSP .xml or OpenCV .yml camera file instead of the CameraInfo; ~camera_name
//   ~rectified    the images are rectified (an image_rect topic): the CameraInfo's P, no undistortion
//   ~set          list of "key=value" scenario overrides, as platoon-sim --set
//   any other     a scenario key: ~k_d, ~tracker/quad_decimate (tracker.quad_decimate), ...
// Watchdog: no image for marker_loss.hold_s stops the vehicle (zero Twist) until images resume.
// It starts with the first image (before it, the vehicle has never been commanded). On SIGINT the
// node publishes a zero Twist before it leaves, so a base without a timeout of its own stops.
// Time is ros::Time, so /use_sim_time makes it follow the simulator's or a bag's /clock.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/Twist.h>
#include <image_transport/image_transport.h>
#include <ros/ros.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app_main.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/io/formats/scenario.hpp"
#include "platoon_ros/conversions.hpp"
#include "platoon_ros/parameters.hpp"

namespace {

using namespace platoon;

class FollowerNode {
 public:
  FollowerNode(::ros::NodeHandle& nh, ::ros::NodeHandle& pnh)
      : scenario_(rosmsg::loadScenarioFromParameters(pnh,
                                                     {"scenario", "index", "camera_file", "camera_name", "rectified"},
                                                     app::dataDir() + "/scenarios/paper.yaml")),
        index_(rosmsg::vehicleIndex(pnh)),
        follower_(scenario_.sim.spec, scenario_.sim.gains, scenario_.sim.marker_loss),
        it_(nh) {
    std::string camera_file, camera_name;
    pnh.param<std::string>("camera_file", camera_file, "");
    pnh.param<std::string>("camera_name", camera_name, "");
    pnh.param("rectified", rectified_, false);
    if (!camera_file.empty()) useCamera(loadCameraFile(camera_file, camera_name, scenario_.camera.range_m));
    cmd_pub_ = nh.advertise<geometry_msgs::Twist>("cmd_vel", 10);
    measurement_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("measurement", 10);
    funnel_pub_ = nh.advertise<diagnostic_msgs::DiagnosticArray>("funnel", 10);
    // Queue of 1: a controller acts on the newest frame; lockstep sends one frame at a time anyway.
    camera_sub_ = it_.subscribeCamera("camera/image_raw", 1, &FollowerNode::onImage, this);
    watchdog_ = nh.createTimer(::ros::Duration(0.1), &FollowerNode::onWatchdog, this);
    ROS_INFO("platoon_follower: vehicle %zu, %s tracker, scenario %s", index_, toString(scenario_.marker.type),
             scenario_.source.c_str());
  }

  ~FollowerNode() {
    // On stdout, not through rosconsole: this runs after ros::shutdown(), when rosconsole is gone.
    if (latency_ms_.empty()) return;
    std::printf(
        "platoon_follower: vehicle %zu, %zu frames; image in -> cmd_vel out %.3f ms median, %.3f ms p99; "
        "tracker %.3f ms median\n",
        index_, latency_ms_.size(), rosmsg::percentile(latency_ms_, 50.0), rosmsg::percentile(latency_ms_, 99.0),
        rosmsg::percentile(track_ms_, 50.0));
    std::fflush(stdout);
  }

  /// Stops the vehicle: a zero Twist (on SIGINT, before the node leaves).
  void stop() { cmd_pub_.publish(rosmsg::toTwist(Command{})); }

 private:
  static constexpr std::size_t kMaxSamples = 1000000;  // latency samples kept (8 MB each series)

  // All or nothing: a camera the tracker refuses leaves the node as it was.
  void useCamera(const CameraFile& camera) {
    TrackerOptions options = scenario_.tracker;
    options.tag_id = static_cast<int>(index_ - 1);
    std::unique_ptr<MarkerTracker> tracker =
        platoon::makeTracker(camera.pinhole, scenario_.camera_mount, scenario_.marker, options);
    undistort_.emplace(camera);
    tracker_ = std::move(tracker);
    camera_.emplace(camera);
  }

  void onImage(const sensor_msgs::ImageConstPtr& image, const sensor_msgs::CameraInfoConstPtr& info) {
    const auto received = std::chrono::steady_clock::now();
    const ::ros::Time stamp = image->header.stamp;
    MarkerMeasurement m;
    std::chrono::steady_clock::time_point tracked_from, tracked;
    try {
      if (!camera_) useCamera(rosmsg::fromCameraInfo(*info, scenario_.camera.range_m, rectified_));
      rosmsg::toGrey(*image, raw_);
      if (raw_.getWidth() != camera_->pinhole.width || raw_.getHeight() != camera_->pinhole.height)
        throw ConfigError("image", std::to_string(raw_.getWidth()) + "x" + std::to_string(raw_.getHeight()) +
                                       " px, the camera is " + std::to_string(camera_->pinhole.width) + "x" +
                                       std::to_string(camera_->pinhole.height));
      undistort_->apply(raw_, frame_);
      tracked_from = std::chrono::steady_clock::now();
      m = tracker_->track(frame_);
      tracked = std::chrono::steady_clock::now();
    } catch (const std::exception& e) {
      // One bad frame is logged and skipped; the watchdog stops the vehicle if none is good.
      ROS_WARN_THROTTLE(1.0, "platoon_follower: frame at %.3f s skipped: %s", stamp.toSec(), e.what());
      return;
    }

    if (!first_stamp_) first_stamp_ = stamp;
    const double t = (stamp - *first_stamp_).toSec();  // the funnel starts at the first frame
    // The guard caps omega over the time to the next frame: the camera's last interval predicts it.
    const double period = last_stamp_ && stamp > *last_stamp_ ? (stamp - *last_stamp_).toSec() : 0.0;
    last_stamp_ = stamp;
    last_image_time_ = ::ros::Time::now();
    stopped_announced_ = false;
    const FollowerDecision d =
        follower_.decide(m.valid() ? Measurement{true, m.range, m.bearing} : Measurement{}, t, period);
    publish(d, m, image->header, t);
    if (latency_ms_.size() < kMaxSamples) {
      latency_ms_.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - received).count());
      track_ms_.push_back(std::chrono::duration<double, std::milli>(tracked - tracked_from).count());
    }
  }

  void publish(const FollowerDecision& d, const MarkerMeasurement& m, const std_msgs::Header& header, double t) {
    cmd_pub_.publish(rosmsg::toTwist(d.command));
    measurement_pub_.publish(rosmsg::measurementMsg(m, header));
    funnel_pub_.publish(rosmsg::funnelMsg(d, follower_.law(), t, header));
  }

  void onWatchdog(const ::ros::TimerEvent&) {
    if (!first_stamp_) return;  // never started: nothing to stop, and the simulator's lockstep counts commands
    const ::ros::Time now = ::ros::Time::now();
    if ((now - last_image_time_).toSec() <= scenario_.sim.marker_loss.hold_s) return;
    std_msgs::Header header;
    header.stamp = now;
    const double t = (now - *first_stamp_).toSec();
    const FollowerDecision d = follower_.decide(Measurement{}, t);
    if (!stopped_announced_)
      ROS_WARN("platoon_follower: no image for %.2f s: stopping", (now - last_image_time_).toSec());
    stopped_announced_ = true;
    publish(d, MarkerMeasurement{}, header, t);
  }

  Scenario scenario_;
  std::size_t index_;
  bool rectified_{false};
  FollowerController follower_;
  std::optional<CameraFile> camera_;
  std::optional<Undistorter> undistort_;
  std::unique_ptr<MarkerTracker> tracker_;
  vpImage<unsigned char> raw_, frame_;
  std::optional<::ros::Time> first_stamp_, last_stamp_;
  ::ros::Time last_image_time_;
  bool stopped_announced_{false};
  std::vector<double> latency_ms_, track_ms_;

  image_transport::ImageTransport it_;
  image_transport::CameraSubscriber camera_sub_;
  ::ros::Publisher cmd_pub_, measurement_pub_, funnel_pub_;
  ::ros::Timer watchdog_;
};

volatile std::sig_atomic_t g_interrupted = 0;
void onSigint(int) { g_interrupted = 1; }

}  // namespace

int main(int argc, char** argv) {
  // Our own SIGINT handling: the node stops its vehicle before roscpp shuts down.
  ::ros::init(argc, argv, "platoon_follower", ::ros::init_options::NoSigintHandler);
  std::signal(SIGINT, onSigint);
  return platoon::app::runMain("platoon_follower", [] {
    ::ros::NodeHandle nh, pnh("~");
    FollowerNode node(nh, pnh);
    ::ros::AsyncSpinner spinner(1);  // one thread: the callbacks never run concurrently
    spinner.start();
    while (::ros::ok() && !g_interrupted) ::ros::WallDuration(0.05).sleep();
    spinner.stop();
    node.stop();
    ::ros::WallDuration(0.2).sleep();  // for the zero Twist to leave before the connections close
    ::ros::shutdown();
    return 0;
  });
}
