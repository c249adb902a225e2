#include "platoon_ros/conversions.hpp"

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>
#include <opencv2/imgproc.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <initializer_list>
#include <regex>

#include "platoon/core/config_error.hpp"

namespace platoon::rosmsg {

namespace enc = sensor_msgs::image_encodings;

namespace {

std::string exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

diagnostic_msgs::KeyValue kv(const std::string& key, const std::string& value) {
  diagnostic_msgs::KeyValue k;
  k.key = key;
  k.value = value;
  return k;
}

const diagnostic_msgs::DiagnosticStatus& statusNamed(const diagnostic_msgs::DiagnosticArray& msg, const char* name) {
  for (const auto& s : msg.status)
    if (s.name == name) return s;
  throw ConfigError("status", std::string("no '") + name + "' status in the DiagnosticArray");
}

const std::string& value(const diagnostic_msgs::DiagnosticStatus& s, const char* key) {
  for (const auto& k : s.values)
    if (k.key == key) return k.value;
  throw ConfigError(key, "missing from " + s.name);
}

double number(const diagnostic_msgs::DiagnosticStatus& s, const char* key) {
  const std::string& text = value(s, key);
  double v = 0.0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(v))
    throw ConfigError(key, s.name + ": not a finite number: '" + text + "'");
  return v;
}

bool flag(const diagnostic_msgs::DiagnosticStatus& s, const char* key) {
  const std::string& text = value(s, key);
  if (text != "0" && text != "1") throw ConfigError(key, s.name + ": must be 0 or 1 (got '" + text + "')");
  return text == "1";
}

template <typename Enum>
Enum enumNamed(const diagnostic_msgs::DiagnosticStatus& s, const char* key, std::initializer_list<Enum> all) {
  const std::string& text = value(s, key);
  for (Enum e : all)
    if (text == toString(e)) return e;
  throw ConfigError(key, s.name + ": unknown value '" + text + "'");
}

}  // namespace

::ros::Time simStamp(double t) { return ::ros::Time(kSimClockStart + t); }

std::string robotNamespace(std::size_t i) { return "/robot" + std::to_string(i); }

std::string cameraFrameId(std::size_t i) { return robotNamespace(i).substr(1) + "/camera"; }

std::optional<std::size_t> robotIndexOf(const std::string& name) {
  static const std::regex robot("(^|/)robot([0-9]{1,9})(/|$)");
  std::smatch m;
  if (!std::regex_search(name, m, robot)) return std::nullopt;
  return static_cast<std::size_t>(std::stoul(m[2].str()));
}

void toGrey(const sensor_msgs::Image& msg, vpImage<unsigned char>& grey) {
  const std::string& e = msg.encoding;
  const bool bayer = e == enc::BAYER_RGGB8 || e == enc::BAYER_BGGR8 || e == enc::BAYER_GBRG8 || e == enc::BAYER_GRBG8;
  if (!(e == enc::MONO8 || e == enc::BGR8 || e == enc::RGB8 || e == enc::BGRA8 || e == enc::RGBA8 || bayer))
    throw ConfigError("encoding", "'" + e + "' is not handled (mono8, bgr8, rgb8, bgra8, rgba8, bayer_*8)");
  if (msg.width == 0 || msg.height == 0 || msg.width > kMaxImageSide || msg.height > kMaxImageSide)
    throw ConfigError("width", "image of " + std::to_string(msg.width) + "x" + std::to_string(msg.height) + " px");
  // cv_bridge trusts step and the data's size: a truncated message must not be read past its end.
  const std::size_t channels = (e == enc::BGR8 || e == enc::RGB8) ? 3 : (e == enc::BGRA8 || e == enc::RGBA8) ? 4 : 1;
  if (msg.step < msg.width * channels)
    throw ConfigError(
        "step", std::to_string(msg.step) + " bytes per row, " + e + " needs " + std::to_string(msg.width * channels));
  if (msg.data.size() < static_cast<std::size_t>(msg.step) * msg.height)
    throw ConfigError("data", std::to_string(msg.data.size()) + " bytes, " + std::to_string(msg.height) + " rows of " +
                                  std::to_string(msg.step) + " need " +
                                  std::to_string(static_cast<std::size_t>(msg.step) * msg.height));
  cv_bridge::CvImageConstPtr cv;
  try {
    cv = cv_bridge::toCvShare(msg, nullptr, enc::MONO8);  // Debayers and converts colour to grey
  } catch (const cv_bridge::Exception& ex) {
    throw ConfigError("data", std::string("cannot decode: ") + ex.what());
  }
  const cv::Mat& m = cv->image;
  grey.resize(static_cast<unsigned>(m.rows), static_cast<unsigned>(m.cols));
  for (int r = 0; r < m.rows; ++r)
    std::memcpy(grey[static_cast<unsigned>(r)], m.ptr<unsigned char>(r), static_cast<std::size_t>(m.cols));
}

sensor_msgs::Image toImageMsg(const vpImage<unsigned char>& grey, const std_msgs::Header& header) {
  sensor_msgs::Image msg;
  msg.header = header;
  msg.height = grey.getHeight();
  msg.width = grey.getWidth();
  msg.encoding = enc::MONO8;
  msg.is_bigendian = 0;
  msg.step = grey.getWidth();
  msg.data.assign(grey.bitmap, grey.bitmap + grey.getSize());
  return msg;
}

CameraFile fromCameraInfo(const sensor_msgs::CameraInfo& info, double range_m, bool rectified) {
  if (info.width == 0 || info.height == 0 || info.width > kMaxImageSide || info.height > kMaxImageSide)
    throw ConfigError("width",
                      "CameraInfo of " + std::to_string(info.width) + "x" + std::to_string(info.height) + " px");
  const char* matrix = rectified ? "P" : "K";
  const double fx = rectified ? info.P[0] : info.K[0], fy = rectified ? info.P[5] : info.K[4];
  const double cx = rectified ? info.P[2] : info.K[2], cy = rectified ? info.P[6] : info.K[5];
  for (double v : {fx, fy, cx, cy})
    if (!std::isfinite(v)) throw ConfigError(matrix, "holds a value that is not finite");
  if (!(fx > 0.0 && fy > 0.0))
    throw ConfigError(matrix, "needs fx > 0 and fy > 0 (got " + exact(fx) + ", " + exact(fy) + ")");
  CameraFile c;
  c.format = CameraFileFormat::opencv_yaml;  // K and D in OpenCV's model: undistorted as an OpenCV file is
  c.pinhole.width = info.width;
  c.pinhole.height = info.height;
  c.pinhole.range_m = range_m;
  c.pinhole.cam.initPersProjWithoutDistortion(fx, fy, cx, cy);
  c.K = (cv::Mat_<double>(3, 3) << fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0);
  if (rectified) return c;  // P describes the rectified image: nothing to undo
  bool any = false;
  for (double v : info.D) {
    if (!std::isfinite(v)) throw ConfigError("D", "holds a value that is not finite");
    any = any || v != 0.0;
  }
  if (any) {
    if (info.distortion_model != "plumb_bob" && info.distortion_model != "rational_polynomial")
      throw ConfigError("distortion_model",
                        "'" + info.distortion_model + "' is not handled (plumb_bob, rational_polynomial)");
    c.D = cv::Mat(info.D, true).reshape(1, 1);
    c.distorted = true;
  }
  return c;
}

sensor_msgs::CameraInfo toCameraInfo(const CameraModel& camera, const std_msgs::Header& header) {
  const vpCameraParameters& cam = camera.cam;
  if (cam.get_projModel() == vpCameraParameters::perspectiveProjWithDistortion &&
      (cam.get_kud() != 0.0 || cam.get_kdu() != 0.0))
    throw ConfigError("camera.distortion",
                      "ViSP's kud/kdu distortion has no sensor_msgs/CameraInfo model: "
                      "use the camera without it");
  sensor_msgs::CameraInfo info;
  info.header = header;
  info.width = camera.width;
  info.height = camera.height;
  info.distortion_model = "plumb_bob";
  info.D = {0.0, 0.0, 0.0, 0.0, 0.0};
  const double px = camera.cam.get_px(), py = camera.cam.get_py(), u0 = camera.cam.get_u0(), v0 = camera.cam.get_v0();
  info.K = {px, 0.0, u0, 0.0, py, v0, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {px, 0.0, u0, 0.0, 0.0, py, v0, 0.0, 0.0, 0.0, 1.0, 0.0};
  return info;
}

geometry_msgs::PoseStamped toPoseMsg(const Pose2& pose, const std_msgs::Header& header) {
  geometry_msgs::PoseStamped msg;
  msg.header = header;
  msg.pose.position.x = pose.x;
  msg.pose.position.y = pose.y;
  msg.pose.orientation.z = std::sin(0.5 * pose.phi);  // a rotation of phi about the world z axis
  msg.pose.orientation.w = std::cos(0.5 * pose.phi);
  return msg;
}

Pose2 fromPoseMsg(const geometry_msgs::PoseStamped& msg) {
  const auto& q = msg.pose.orientation;
  // Heading of the body x axis projected on the floor (exact for a rotation about z).
  const double phi = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
  const Pose2 p{msg.pose.position.x, msg.pose.position.y, phi};
  if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.phi)))
    throw ConfigError("pose", "position or orientation is not finite");
  return p;
}

geometry_msgs::Twist toTwist(const Command& command) {
  geometry_msgs::Twist t;
  t.linear.x = command.v;
  t.angular.z = command.omega;
  return t;
}

Command fromTwist(const geometry_msgs::Twist& msg) {
  if (!(std::isfinite(msg.linear.x) && std::isfinite(msg.angular.z)))
    throw ConfigError("cmd_vel", "linear.x or angular.z is not finite");
  return Command{msg.linear.x, msg.angular.z};
}

diagnostic_msgs::DiagnosticArray measurementMsg(const MarkerMeasurement& m, const std_msgs::Header& header) {
  diagnostic_msgs::DiagnosticArray msg;
  msg.header = header;
  diagnostic_msgs::DiagnosticStatus s;
  s.level = m.valid() ? diagnostic_msgs::DiagnosticStatus::OK : diagnostic_msgs::DiagnosticStatus::WARN;
  s.name = "platoon/measurement";
  s.hardware_id = header.frame_id;
  s.message = toString(m.status);
  s.values = {kv("valid", m.valid() ? "1" : "0"), kv("range_m", exact(m.range)), kv("bearing_rad", exact(m.bearing)),
              kv("quality", exact(m.quality)),    kv("u", exact(m.u)),           kv("v", exact(m.v))};
  msg.status.push_back(std::move(s));
  return msg;
}

diagnostic_msgs::DiagnosticArray funnelMsg(const FollowerDecision& d, const PpcController& law, double t,
                                           const std_msgs::Header& header) {
  diagnostic_msgs::DiagnosticArray msg;
  msg.header = header;
  diagnostic_msgs::DiagnosticStatus s;
  const bool tracking = d.mode == FollowerMode::tracking;
  s.level = d.mode == FollowerMode::lost_stop                ? diagnostic_msgs::DiagnosticStatus::ERROR
            : !tracking || d.ppc.status != ControlStatus::ok ? diagnostic_msgs::DiagnosticStatus::WARN
                                                             : diagnostic_msgs::DiagnosticStatus::OK;
  s.name = "platoon/funnel";
  s.hardware_id = header.frame_id;
  s.message = tracking ? toString(d.ppc.status) : toString(d.mode);
  s.values = {kv("t_funnel_s", exact(t)),
              kv("mode", toString(d.mode)),
              kv("control_status", toString(d.ppc.status)),
              kv("e_d", exact(d.ppc.e_d)),
              kv("e_d_lower", exact(law.funnelD().lower(t))),
              kv("e_d_upper", exact(law.funnelD().upper(t))),
              kv("e_beta", exact(d.ppc.e_beta)),
              kv("e_beta_lower", exact(law.funnelBeta().lower(t))),
              kv("e_beta_upper", exact(law.funnelBeta().upper(t))),
              kv("v", exact(d.command.v)),
              kv("omega", exact(d.command.omega)),
              kv("v_saturated", d.ppc.v_saturated ? "1" : "0"),
              kv("omega_saturated", d.ppc.omega_saturated ? "1" : "0"),
              kv("omega_step_limited", d.ppc.omega_step_limited ? "1" : "0")};
  msg.status.push_back(std::move(s));
  return msg;
}

void readMeasurement(const diagnostic_msgs::DiagnosticArray& msg, ReportedStep& out) {
  const auto& s = statusNamed(msg, "platoon/measurement");
  out.measured.visible = flag(s, "valid");
  out.measured.range = out.measured.visible ? number(s, "range_m") : 0.0;
  out.measured.bearing = out.measured.visible ? number(s, "bearing_rad") : 0.0;
}

void readFunnel(const diagnostic_msgs::DiagnosticArray& msg, ReportedStep& out) {
  const auto& s = statusNamed(msg, "platoon/funnel");
  FollowerDecision& d = out.decision;
  d.mode = enumNamed(s, "mode", {FollowerMode::tracking, FollowerMode::lost_hold, FollowerMode::lost_stop});
  d.ppc.status = enumNamed(s, "control_status",
                           {ControlStatus::ok, ControlStatus::outside_funnel_d, ControlStatus::outside_funnel_beta,
                            ControlStatus::outside_funnel_both, ControlStatus::invalid_measurement});
  d.ppc.e_d = number(s, "e_d");
  d.ppc.e_beta = number(s, "e_beta");
  d.command = Command{number(s, "v"), number(s, "omega")};
  d.ppc.v_saturated = flag(s, "v_saturated");
  d.ppc.omega_saturated = flag(s, "omega_saturated");
  d.ppc.omega_step_limited = flag(s, "omega_step_limited");
}

}  // namespace platoon::rosmsg
