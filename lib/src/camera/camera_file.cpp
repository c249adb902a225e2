#include "platoon/camera/camera_file.hpp"

#include <visp3/core/vpImageTools.h>

#include <filesystem>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "platoon/core/config_error.hpp"

namespace platoon {

CameraFile loadCameraFile(const std::string& path, const std::string& name, double range_m) {
  CameraFile c;
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".xml") {
    c.format = "visp-xml";
    // The distortion model when the camera has one: a broken one is an error, not the plain model.
    c.name = selectCameraInXml(path, name);
    const bool distortion_model = xmlCameraHasDistortionModel(path, c.name);
    c.pinhole = loadCameraXml(path, c.name, distortion_model, range_m);
    c.visp = c.pinhole.cam;
    c.distorted = distortion_model && (c.visp.get_kud() != 0.0 || c.visp.get_kdu() != 0.0);
    c.pinhole.cam.initPersProjWithoutDistortion(c.visp.get_px(), c.visp.get_py(), c.visp.get_u0(), c.visp.get_v0());
    return c;
  }
  if (ext != ".yml" && ext != ".yaml") throw ConfigError("", "camera file must be ViSP .xml or OpenCV .yml/.yaml", path);
  c.format = "opencv-yaml";
  if (!std::filesystem::exists(path)) throw ConfigError("", "cannot open camera file", path);
  cv::FileStorage fs;
  try {
    fs.open(path, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw ConfigError("", "not an OpenCV calibration file (it needs the %YAML:1.0 header; OpenCV: " + e.err + ")", path);
  }
  if (!fs.isOpened()) throw ConfigError("", "cannot read camera file", path);
  // OpenCV reads a key of the wrong kind as 0 or an empty matrix, and throws on a malformed matrix:
  // check the kind first, and report either under the key's name.
  auto need = [&](const char* key) {
    const cv::FileNode n = fs[key];
    if (n.empty()) throw ConfigError(key, "missing", path);
    return n;
  };
  auto whole = [&](const char* key) {
    const cv::FileNode n = need(key);
    if (!n.isInt()) throw ConfigError(key, "expected a whole number", path);
    return static_cast<int>(n);
  };
  auto matrix = [&](const char* key, cv::Mat& m) {
    const cv::FileNode n = need(key);
    if (!n.isMap()) throw ConfigError(key, "expected an opencv-matrix (rows, cols, dt, data)", path);
    try {
      n >> m;
    } catch (const cv::Exception& e) {
      throw ConfigError(key, "malformed matrix (" + e.err + ")", path);
    }
  };
  const int w = whole("image_width"), h = whole("image_height");
  matrix("camera_matrix", c.K);
  matrix("distortion_coefficients", c.D);
  if (w <= 0 || h <= 0) throw ConfigError("image_width", "image size must be > 0", path);
  if (static_cast<unsigned>(w) > kMaxImageSide || static_cast<unsigned>(h) > kMaxImageSide)
    throw ConfigError("image_width", "image size must be at most " + std::to_string(kMaxImageSide), path);
  if (c.K.rows != 3 || c.K.cols != 3 || c.K.channels() != 1) throw ConfigError("camera_matrix", "must be 3x3", path);
  const std::size_t nd = c.D.total();
  if (c.D.channels() != 1 || (c.D.rows != 1 && c.D.cols != 1) || !(nd == 4 || nd == 5 || nd == 8 || nd == 12 || nd == 14))
    throw ConfigError("distortion_coefficients", "must be a vector of 4, 5, 8, 12 or 14 numbers", path);
  c.K.convertTo(c.K, CV_64F);
  c.D.convertTo(c.D, CV_64F);
  if (!cv::checkRange(c.K)) throw ConfigError("camera_matrix", "must be finite", path);
  if (!cv::checkRange(c.D)) throw ConfigError("distortion_coefficients", "must be finite", path);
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

Undistorter::Undistorter(const CameraFile& camera)
    : distorted_(camera.distorted), opencv_(camera.format == "opencv-yaml") {
  if (!distorted_) return;
  const auto w = camera.pinhole.width, h = camera.pinhole.height;
  if (opencv_)
    cv::initUndistortRectifyMap(camera.K, camera.D, cv::noArray(), camera.K,
                                cv::Size(static_cast<int>(w), static_cast<int>(h)), CV_16SC2, map1_, map2_);
  else
    vpImageTools::initUndistortMap(camera.visp, w, h, mapU_, mapV_, mapDu_, mapDv_);
}

void Undistorter::apply(const vpImage<unsigned char>& in, vpImage<unsigned char>& out) const {
  if (!distorted_) {
    out = in;
    return;
  }
  if (opencv_) {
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
