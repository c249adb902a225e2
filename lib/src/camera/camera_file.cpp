#include "platoon/camera/camera_file.hpp"

#include <visp3/core/vpImageTools.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <type_traits>

#include "platoon/core/config_error.hpp"

namespace platoon {

CameraFile loadCameraFile(const std::string& path, const std::string& name, double range_m) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".xml") return loadCameraFileAs(path, CameraFileFormat::visp_xml, name, range_m);
  if (ext != ".yml" && ext != ".yaml") throw ConfigError("", "camera file must be ViSP .xml or OpenCV .yml/.yaml", path);
  return loadCameraFileAs(path, CameraFileFormat::opencv_yaml, name, range_m);
}

CameraFile loadCameraFileAs(const std::string& path, CameraFileFormat format, const std::string& name, double range_m) {
  CameraFile c;
  if (format == CameraFileFormat::visp_xml) {
    c.format = "visp-xml";
    try {
      c.pinhole = loadCameraXml(path, name, true, range_m, &c.name);  // the distortion model, if present
      c.visp = c.pinhole.cam;
      c.distorted = c.visp.get_kud() != 0.0 || c.visp.get_kdu() != 0.0;
      c.pinhole.cam.initPersProjWithoutDistortion(c.visp.get_px(), c.visp.get_py(), c.visp.get_u0(), c.visp.get_v0());
    } catch (const ConfigError&) {
      if (c.name.empty()) throw;  // no such camera: the plain model is no better
      c.pinhole = loadCameraXml(path, c.name, false, range_m);  // only the plain model
      c.visp = c.pinhole.cam;
    }
    return c;
  }
  c.format = "opencv-yaml";
  if (!std::filesystem::exists(path)) throw ConfigError("", "cannot open camera file", path);
  {
    // OpenCV 4.6's YAML parser never returns on some texts with a NUL byte; no calibration file has one.
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find('\0') != std::string::npos)
      throw ConfigError("", "not an OpenCV calibration file (it holds binary data)", path);
  }
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const std::exception&) {  // cv::Exception, or std::length_error on some damaged files
    throw ConfigError("", "not an OpenCV calibration file (it needs the %YAML:1.0 header)", path);
  }
  if (!fs.isOpened()) throw ConfigError("", "cannot read camera file", path);
  // cv::FileNode throws cv::Exception on a lookup in a file whose top level is not a map, a value
  // of another type, or a matrix whose data do not fit its size; and it allocates rows x cols
  // before it checks the data, so a matrix's size is checked first.
  auto read = [&](const char* key, auto& value) {
    try {
      const cv::FileNode n = fs[key];
      if (n.empty()) throw ConfigError(key, "missing", path);
      if constexpr (std::is_same_v<std::decay_t<decltype(value)>, cv::Mat>) {
        const bool sized = n.isMap() && n["rows"].isInt() && n["cols"].isInt() && static_cast<int>(n["rows"]) >= 1 &&
                           static_cast<int>(n["cols"]) >= 1 &&
                           static_cast<double>(static_cast<int>(n["rows"])) * static_cast<int>(n["cols"]) <= 14.0;
        if (!sized) throw ConfigError(key, "must be an opencv-matrix of at most 14 values", path);
      }
      n >> value;
    } catch (const cv::Exception&) {
      throw ConfigError(key, "malformed value", path);
    }
  };
  int w = 0, h = 0;
  read("image_width", w);
  read("image_height", h);
  read("camera_matrix", c.K);
  read("distortion_coefficients", c.D);
  if (w <= 0 || h <= 0) throw ConfigError("image_width", "image size must be > 0", path);
  if (c.K.rows != 3 || c.K.cols != 3 || c.K.channels() != 1) throw ConfigError("camera_matrix", "must be 3x3", path);
  const std::size_t n_d = c.D.total();
  if (c.D.channels() != 1 || !(n_d == 4 || n_d == 5 || n_d == 8 || n_d == 12 || n_d == 14))
    throw ConfigError("distortion_coefficients", "must hold 4, 5, 8, 12 or 14 coefficients (k1 k2 p1 p2 [k3 ...])", path);
  c.K.convertTo(c.K, CV_64F);
  c.D.convertTo(c.D, CV_64F);
  if (!cv::checkRange(c.K)) throw ConfigError("camera_matrix", "values must be finite", path);
  if (!cv::checkRange(c.D)) throw ConfigError("distortion_coefficients", "values must be finite", path);
  const double fx = c.K.at<double>(0, 0), fy = c.K.at<double>(1, 1);
  if (!(fx > 0 && fy > 0)) throw ConfigError("camera_matrix", "fx and fy must be > 0", path);
  c.pinhole.width = static_cast<unsigned>(w);
  c.pinhole.height = static_cast<unsigned>(h);
  c.pinhole.range_m = range_m;
  c.pinhole.cam.initPersProjWithoutDistortion(fx, fy, c.K.at<double>(0, 2), c.K.at<double>(1, 2));
  c.visp = c.pinhole.cam;
  c.distorted = cv::countNonZero(c.D != 0.0) > 0;
  return c;
}

Undistorter::Undistorter(const CameraFile& camera) : camera_(camera) {
  if (!camera.distorted) return;
  const auto w = camera.pinhole.width, h = camera.pinhole.height;
  if (camera.format == "opencv-yaml")
    cv::initUndistortRectifyMap(camera.K, camera.D, cv::noArray(), camera.K,
                                cv::Size(static_cast<int>(w), static_cast<int>(h)), CV_16SC2, map1_, map2_);
  else
    vpImageTools::initUndistortMap(camera.visp, w, h, mapU_, mapV_, mapDu_, mapDv_);
}

void Undistorter::apply(const vpImage<unsigned char>& in, vpImage<unsigned char>& out) const {
  if (!camera_.distorted) {
    out = in;
    return;
  }
  if (camera_.format == "opencv-yaml") {
    out.resize(in.getHeight(), in.getWidth());
    const cv::Mat src(static_cast<int>(in.getHeight()), static_cast<int>(in.getWidth()), CV_8UC1,
                      const_cast<unsigned char*>(in.bitmap));
    cv::Mat dst(static_cast<int>(out.getHeight()), static_cast<int>(out.getWidth()), CV_8UC1, out.bitmap);
    cv::remap(src, dst, map1_, map2_, cv::INTER_LINEAR);
  } else {
    vpImageTools::remap(in, mapU_, mapV_, mapDu_, mapDv_, out);
  }
}

}  // namespace platoon
