#pragma once
// Between ROS messages and the library's types. Every function here is pure (no node, no master).
//   - sensor_msgs/Image -> grey vpImage: mono8, bgr8, rgb8, bgra8, rgba8 and the 8-bit bayer_*
//     encodings; anything else (16-bit, float, YUV) is refused by name.
//   - sensor_msgs/CameraInfo <-> CameraFile: K gives px, py, u0, v0 (ROS and ViSP both put the centre
//     of the top-left pixel at (0, 0)); a plumb_bob D is undistorted as an OpenCV file's is.
//   - The follower's measurement and funnel state as diagnostic_msgs/DiagnosticArray: standard
//     messages, so `rostopic echo` and rosbag need no custom package. Values are text with 17
//     significant digits: the simulator node reads them back bit for bit.

#include <diagnostic_msgs/DiagnosticArray.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/Twist.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <visp3/core/vpImage.h>

#include <optional>
#include <string>

#include "platoon/camera/camera_file.hpp"
#include "platoon/control/follower_controller.hpp"
#include "platoon/perception/marker_tracker.hpp"

namespace platoon::rosmsg {

/// ROS time of simulated time t: t = 0 is 1 s, because ROS reads a zero stamp or clock as "unset".
constexpr double kSimClockStart = 1.0;  ///< [s]
::ros::Time simStamp(double t);

/// Vehicle i's namespace, "/robotI" (i = 0 the leader), and its camera's frame_id, "robotI/camera".
std::string robotNamespace(std::size_t i);
std::string cameraFrameId(std::size_t i);
/// I of a name in a robotI namespace ("/robot3/camera/image_raw", "/robot3/platoon_follower"), if any.
std::optional<std::size_t> robotIndexOf(const std::string& name);

/// @throws ConfigError naming the field ("encoding", "step", "data") if the image cannot be read.
void toGrey(const sensor_msgs::Image& msg, vpImage<unsigned char>& grey);
sensor_msgs::Image toImageMsg(const vpImage<unsigned char>& grey, const std_msgs::Header& header);

/// @param rectified the images are already rectified (an image_rect topic): the camera is P's
/// pinhole and D is ignored; otherwise K's, with D undone on every frame.
/// @throws ConfigError naming the field (K, P, D, width, distortion_model) of an unusable CameraInfo.
CameraFile fromCameraInfo(const sensor_msgs::CameraInfo& info, double range_m, bool rectified = false);
/// @throws ConfigError for a camera with ViSP's kud/kdu distortion, which CameraInfo cannot carry.
sensor_msgs::CameraInfo toCameraInfo(const CameraModel& camera, const std_msgs::Header& header);

geometry_msgs::PoseStamped toPoseMsg(const Pose2& pose, const std_msgs::Header& header);
Pose2 fromPoseMsg(const geometry_msgs::PoseStamped& msg);
geometry_msgs::Twist toTwist(const Command& command);
/// @throws ConfigError if linear.x or angular.z is not finite.
Command fromTwist(const geometry_msgs::Twist& msg);

/// The tracker's measurement: status "platoon/measurement", message = the TrackStatus, values
/// range_m, bearing_rad, quality, u, v, valid.
diagnostic_msgs::DiagnosticArray measurementMsg(const MarkerMeasurement& m, const std_msgs::Header& header);
/// The funnel state at funnel time t: status "platoon/funnel", message = the mode or control status,
/// values t_funnel_s, mode, control_status, e_d, e_d_lower, e_d_upper, e_beta, e_beta_lower,
/// e_beta_upper, v, omega, v_saturated, omega_saturated, omega_step_limited. Level OK inside the
/// funnel, WARN when clamped or holding, ERROR when stopped.
diagnostic_msgs::DiagnosticArray funnelMsg(const FollowerDecision& d, const PpcController& law, double t,
                                           const std_msgs::Header& header);

/// What the simulator node reads back from a follower's two messages.
struct ReportedStep {
  Measurement measured;
  FollowerDecision decision;  ///< ppc.status and flags, mode, command as reported
};
/// @throws ConfigError naming the missing or malformed value.
void readMeasurement(const diagnostic_msgs::DiagnosticArray& msg, ReportedStep& out);
void readFunnel(const diagnostic_msgs::DiagnosticArray& msg, ReportedStep& out);

}  // namespace platoon::rosmsg
