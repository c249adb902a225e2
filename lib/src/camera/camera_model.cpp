#include "platoon/camera/camera_model.hpp"

#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpXmlParserCamera.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "platoon/core/config_error.hpp"
#include "platoon/core/silenced_output.hpp"

namespace platoon {

double CameraModel::horizontalAov() const {
  const double left = (-0.5 - cam.get_u0()) / cam.get_px();
  const double right = (static_cast<double>(width) - 0.5 - cam.get_u0()) / cam.get_px();
  return std::atan(right) - std::atan(left);
}

bool CameraModel::inImage(double u, double v) const {
  return u >= -0.5 && v >= -0.5 && u < static_cast<double>(width) - 0.5 && v < static_cast<double>(height) - 0.5;
}

bool CameraModel::sees(double X, double Y, double Z) const {
  if (!(Z > 0.0) || !(std::hypot(X, Z) < range_m)) return false;
  double u = 0.0, v = 0.0;
  vpMeterPixelConversion::convertPoint(cam, X / Z, Y / Z, u, v);
  return inImage(u, v);
}

ViewBounds viewBounds(const CameraModel& camera, double widen) {
  ViewBounds b{INFINITY, -INFINITY, INFINITY, -INFINITY};
  const double W = camera.width - 0.5, H = camera.height - 0.5;
  auto add = [&](double u, double v) {
    double x = 0, y = 0;
    vpPixelMeterConversion::convertPoint(camera.cam, u, v, x, y);
    b.x_min = std::min(b.x_min, x), b.x_max = std::max(b.x_max, x);
    b.y_min = std::min(b.y_min, y), b.y_max = std::max(b.y_max, y);
  };
  for (int k = 0; k <= 32; ++k) {  // along the four borders (distortion bends them)
    const double s = k / 32.0;
    add(-0.5 + s * (W + 0.5), -0.5), add(-0.5 + s * (W + 0.5), H);
    add(-0.5, -0.5 + s * (H + 0.5)), add(W, -0.5 + s * (H + 0.5));
  }
  const double wx = widen * (b.x_max - b.x_min), wy = widen * (b.y_max - b.y_min);
  return ViewBounds{b.x_min - wx, b.x_max + wx, b.y_min - wy, b.y_max + wy};
}

bool ViewBounds::excludes(double X, double Y, double Z, double margin) const {
  // Distances to the four side planes x = s z (positive inside) and to the camera's plane.
  auto inside = [](double x, double z, double s, double sign) { return sign * (s * z - x) / std::sqrt(1.0 + s * s); };
  return Z < -margin || inside(X, Z, x_min, -1.0) < -margin || inside(X, Z, x_max, 1.0) < -margin ||
         inside(Y, Z, y_min, -1.0) < -margin || inside(Y, Z, y_max, 1.0) < -margin;
}

CameraModel defaultCamera() {
  CameraModel c;
  c.cam.initPersProjWithoutDistortion(320.0, 320.0, 320.0, 240.0);
  return c;
}

namespace {

struct XmlCamera {
  std::string name;   ///< "" for a camera without one
  std::string block;  ///< the element's text, from <camera to </camera>
};

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r\n"), last = s.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

// Each <camera> element with its <name>, in file order. A minimal reading, enough to choose a
// camera and see its models; vpXmlParserCamera then reads the chosen one.
std::vector<XmlCamera> xmlCameras(std::string text) {
  for (auto c = text.find("<!--"); c != std::string::npos; c = text.find("<!--", c)) {
    const auto end = text.find("-->", c);
    text.erase(c, end == std::string::npos ? std::string::npos : end + 3 - c);
  }
  std::vector<XmlCamera> cameras;
  for (auto open = text.find("<camera"); open != std::string::npos; open = text.find("<camera", open + 1)) {
    const char after = open + 7 < text.size() ? text[open + 7] : '\0';
    if (after != '>' && !std::isspace(static_cast<unsigned char>(after))) continue;  // <camera_...>
    const auto close = text.find("</camera>", open);
    XmlCamera c;
    c.block = text.substr(open, close == std::string::npos ? std::string::npos : close - open);
    const auto b = c.block.find("<name>"), e = c.block.find("</name>");
    if (b != std::string::npos && e != std::string::npos && e > b) c.name = trimmed(c.block.substr(b + 6, e - b - 6));
    cameras.push_back(c);
  }
  return cameras;
}

std::vector<XmlCamera> readXmlCameras(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("", "cannot open camera file", path);
  std::ostringstream text;
  text << in.rdbuf();
  return xmlCameras(text.str());
}

std::string quotedList(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s;
}

}  // namespace

std::string selectCameraInXml(const std::string& path, const std::string& name) {
  std::vector<std::string> names;
  for (const XmlCamera& c : readXmlCameras(path)) names.push_back(c.name);
  if (names.empty()) throw ConfigError("", "no <camera> element: not a ViSP camera file", path);
  if (name.empty()) {
    if (names.size() == 1) return names.front();
    throw ConfigError(
        "camera", std::to_string(names.size()) + " cameras in the file (" + quotedList(names) + "): name one", path);
  }
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw ConfigError("camera '" + name + "'", "not found; the file holds " + quotedList(names), path);
  return name;
}

bool xmlCameraHasDistortionModel(const std::string& path, const std::string& name) {
  for (const XmlCamera& c : readXmlCameras(path)) {
    if (c.name != name) continue;
    for (auto t = c.block.find("<type>"); t != std::string::npos; t = c.block.find("<type>", t + 1)) {
      const auto end = c.block.find("</type>", t);
      if (end != std::string::npos && trimmed(c.block.substr(t + 6, end - t - 6)) == "perspectiveProjWithDistortion")
        return true;
    }
    return false;
  }
  return false;
}

CameraModel loadCameraXml(const std::string& path, const std::string& name, bool with_distortion, double range_m,
                          std::string* chosen_name) {
  const std::string chosen = selectCameraInXml(path, name);
  if (chosen_name) *chosen_name = chosen;
  const std::string field = "camera '" + chosen + "'";
  vpXmlParserCamera parser;
  CameraModel c;
  c.range_m = range_m;
  const auto model = with_distortion ? vpCameraParameters::perspectiveProjWithDistortion
                                     : vpCameraParameters::perspectiveProjWithoutDistortion;
  int status = vpXmlParserCamera::SEQUENCE_ERROR;
  try {
    const SilencedOutput quiet(StdStream::out);  // vpXmlParserCamera reports on stdout
    status = parser.parse(c.cam, path, chosen, model);
  } catch (const vpException& e) {  // ViSP's XML reader throws on malformed XML
    throw ConfigError(field, "not a readable ViSP camera file: " + e.getStringMessage(), path);
  }
  if (status != vpXmlParserCamera::SEQUENCE_OK)
    throw ConfigError(field,
                      std::string("not found with model ") +
                          (with_distortion ? "perspectiveProjWithDistortion" : "perspectiveProjWithoutDistortion"),
                      path);
  c.width = parser.getWidth();
  c.height = parser.getHeight();
  if (c.width == 0 || c.height == 0) throw ConfigError(field, "image_width and image_height are required", path);
  if (c.width > kMaxImageSide || c.height > kMaxImageSide)
    throw ConfigError(field, "image_width and image_height must be at most " + std::to_string(kMaxImageSide), path);
  if (!(c.cam.get_px() > 0.0 && c.cam.get_py() > 0.0)) throw ConfigError(field, "px and py must be > 0", path);
  // ViSP reads "nan" and "inf" as numbers.
  if (!(std::isfinite(c.cam.get_px()) && std::isfinite(c.cam.get_py()) && std::isfinite(c.cam.get_u0()) &&
        std::isfinite(c.cam.get_v0()) && std::isfinite(c.cam.get_kud()) && std::isfinite(c.cam.get_kdu())))
    throw ConfigError(field, "px, py, u0, v0, kud and kdu must be finite", path);
  return c;
}

}  // namespace platoon
