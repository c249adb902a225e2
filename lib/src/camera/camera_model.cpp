#include "platoon/camera/camera_model.hpp"

#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpXmlParserCamera.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "platoon/core/config_error.hpp"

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

CameraModel defaultCamera() {
  CameraModel c;
  c.cam.initPersProjWithoutDistortion(320.0, 320.0, 320.0, 240.0);
  return c;
}

CameraModel loadCameraXml(const std::string& path, const std::string& name, bool with_distortion, double range_m) {
  const std::string field = "camera '" + name + "'";
  if (!std::ifstream(path)) throw ConfigError("", "cannot open camera file", path);
  vpXmlParserCamera parser;
  CameraModel c;
  c.range_m = range_m;
  const auto model = with_distortion ? vpCameraParameters::perspectiveProjWithDistortion
                                     : vpCameraParameters::perspectiveProjWithoutDistortion;
  int status = vpXmlParserCamera::SEQUENCE_ERROR;
  {
    // vpXmlParserCamera reports on std::cout; keep that out of our machine-readable output.
    std::ostringstream chatter;
    std::streambuf* saved = std::cout.rdbuf(chatter.rdbuf());
    try {
      status = parser.parse(c.cam, path, name, model);
    } catch (...) {
      std::cout.rdbuf(saved);
      throw ConfigError(field, "not a readable ViSP camera file", path);
    }
    std::cout.rdbuf(saved);
  }
  if (status != vpXmlParserCamera::SEQUENCE_OK)
    throw ConfigError(field, std::string("not found with model ") +
                                 (with_distortion ? "perspectiveProjWithDistortion" : "perspectiveProjWithoutDistortion"),
                      path);
  c.width = parser.getWidth();
  c.height = parser.getHeight();
  if (c.width == 0 || c.height == 0) throw ConfigError(field, "image_width and image_height are required", path);
  if (!(c.cam.get_px() > 0.0 && c.cam.get_py() > 0.0)) throw ConfigError(field, "px and py must be > 0", path);
  return c;
}

}  // namespace platoon
