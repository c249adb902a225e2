#include "platoon/camera/camera_file.hpp"

#include <visp3/core/vpImageTools.h>
#include <visp3/core/vpXmlParserCamera.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "platoon/core/config_error.hpp"
#include "platoon/core/enum_names.hpp"
#include "platoon/core/silenced_output.hpp"

namespace platoon {
namespace {

constexpr std::array<EnumName<CameraFileFormat>, 2> kCameraFileFormats{
    {{CameraFileFormat::visp_xml, "visp-xml"}, {CameraFileFormat::opencv_yaml, "opencv-yaml"}}};

}  // namespace

const char* toString(CameraFileFormat format) { return nameIn(kCameraFileFormats, format); }

CameraFileFormat parseCameraFileFormat(const std::string& name, const std::string& key) {
  if (const std::optional<CameraFileFormat> f = valueIn(kCameraFileFormats, name)) return *f;
  throw ConfigError(key, "unknown camera file format '" + name + "' (" + listOf(kCameraFileFormats) + ")");
}

CameraFile loadCameraFile(const std::string& path, const std::string& name, double range_m) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".xml") return loadCameraFileAs(path, CameraFileFormat::visp_xml, name, range_m);
  if (ext != ".yml" && ext != ".yaml")
    throw ConfigError("", "camera file must be ViSP .xml or OpenCV .yml/.yaml", path);
  return loadCameraFileAs(path, CameraFileFormat::opencv_yaml, name, range_m);
}

CameraFile loadCameraFileAs(const std::string& path, CameraFileFormat format, const std::string& name, double range_m) {
  CameraFile c;
  if (format == CameraFileFormat::visp_xml) {
    c.format = CameraFileFormat::visp_xml;
    // The distortion model when the camera has one: a broken one is an error, not the plain model.
    c.name = selectCameraInXml(path, name);
    const bool distortion_model = xmlCameraHasDistortionModel(path, c.name);
    c.pinhole = loadCameraXml(path, c.name, distortion_model, range_m);
    c.visp = c.pinhole.cam;
    c.distorted = distortion_model && (c.visp.get_kud() != 0.0 || c.visp.get_kdu() != 0.0);
    c.pinhole.cam.initPersProjWithoutDistortion(c.visp.get_px(), c.visp.get_py(), c.visp.get_u0(), c.visp.get_v0());
    return c;
  }
  c.format = CameraFileFormat::opencv_yaml;
  // Read with yaml-cpp, not cv::FileStorage: OpenCV 4.6's parser never returns on some damaged
  // files, and allocates a matrix's rows x cols before it checks its data.
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("", "cannot open camera file", path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.rfind("%YAML", 0) != 0)
    throw ConfigError("", "not an OpenCV calibration file (it needs the %YAML:1.0 header)", path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("",
                      "not an OpenCV calibration file (YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                          ": " + e.msg + ")",
                      path);
  }
  if (!root.IsMap()) throw ConfigError("", "not an OpenCV calibration file (expected a map of keys)", path);
  auto need = [&](const YAML::Node& map, const std::string& key) {
    const YAML::Node n = map[key];
    if (!n) throw ConfigError(key, "missing", path);
    return n;
  };
  auto number = [](const YAML::Node& n, double& v) {
    return n.IsScalar() && YAML::convert<double>::decode(n, v) && std::isfinite(v);
  };
  auto whole = [&](const std::string& key) {
    double v = 0.0;
    if (!number(need(root, key), v) || v != std::floor(v)) throw ConfigError(key, "expected a whole number", path);
    if (v <= 0.0) throw ConfigError(key, "image size must be > 0", path);
    if (v > kMaxImageSide) throw ConfigError(key, "image size must be at most " + std::to_string(kMaxImageSide), path);
    return static_cast<unsigned>(v);
  };
  // An opencv-matrix of at most 14 values (the longest distortion model), as OpenCV writes it.
  auto matrix = [&](const std::string& key) {
    const YAML::Node n = need(root, key);
    if (!n.IsMap()) throw ConfigError(key, "expected an opencv-matrix (rows, cols, dt, data)", path);
    double rows = 0.0, cols = 0.0;
    if (!number(need(n, "rows"), rows) || !number(need(n, "cols"), cols) || rows < 1 || cols < 1 ||
        rows != std::floor(rows) || cols != std::floor(cols) || rows * cols > 14)
      throw ConfigError(key, "malformed matrix (rows and cols: whole numbers, at most 14 values)", path);
    cv::Mat m(static_cast<int>(rows), static_cast<int>(cols), CV_64F);
    const YAML::Node data = need(n, "data");
    if (!data.IsSequence() || data.size() != m.total())
      throw ConfigError(
          key, "malformed matrix (data must hold rows x cols = " + std::to_string(m.total()) + " numbers)", path);
    for (std::size_t k = 0; k < m.total(); ++k)
      if (!number(data[k], m.at<double>(static_cast<int>(k)))) throw ConfigError(key, "must be finite", path);
    return m;
  };
  c.pinhole.width = whole("image_width");
  c.pinhole.height = whole("image_height");
  c.K = matrix("camera_matrix");
  c.D = matrix("distortion_coefficients");
  if (c.K.rows != 3 || c.K.cols != 3) throw ConfigError("camera_matrix", "must be 3x3", path);
  const std::size_t nd = c.D.total();
  if ((c.D.rows != 1 && c.D.cols != 1) || !(nd == 4 || nd == 5 || nd == 8 || nd == 12 || nd == 14))
    throw ConfigError("distortion_coefficients", "must be a vector of 4, 5, 8, 12 or 14 numbers", path);
  const double fx = c.K.at<double>(0, 0), fy = c.K.at<double>(1, 1);
  if (!(fx > 0 && fy > 0)) throw ConfigError("camera_matrix", "fx and fy must be > 0", path);
  c.pinhole.range_m = range_m;
  c.pinhole.cam.initPersProjWithoutDistortion(fx, fy, c.K.at<double>(0, 2), c.K.at<double>(1, 2));
  c.visp = c.pinhole.cam;
  c.distorted = cv::countNonZero(c.D != 0.0) > 0;
  return c;
}

Undistorter::Undistorter(const CameraFile& camera)
    : distorted_(camera.distorted), opencv_(camera.format == CameraFileFormat::opencv_yaml) {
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

void saveCameraXml(const std::string& path, const vpCameraParameters& plain, const vpCameraParameters& distorted,
                   unsigned width, unsigned height, const std::string& name, const std::string& info) {
  // vpXmlParserCamera appends to an existing file (and refuses a model already there): it writes a
  // fresh temporary file, renamed over `path` once both models are in.
  const std::string part = path + ".part";
  std::error_code ec;
  std::filesystem::remove(part, ec);
  vpXmlParserCamera parser;
  int a = vpXmlParserCamera::SEQUENCE_ERROR, b = a;
  {
    const SilencedOutput quiet(StdStream::out);  // vpXmlParserCamera reports on stdout
    a = parser.save(plain, part, name, width, height, info);
    b = parser.save(distorted, part, name, width, height);
  }
  if (a == vpXmlParserCamera::SEQUENCE_OK && b == vpXmlParserCamera::SEQUENCE_OK)
    std::filesystem::rename(part, path, ec);
  if (a != vpXmlParserCamera::SEQUENCE_OK || b != vpXmlParserCamera::SEQUENCE_OK || ec) {
    std::filesystem::remove(part, ec);
    throw ConfigError("", "cannot write camera file", path);
  }
}

void saveCameraXml(const std::string& path, const CameraModel& camera, const std::string& name,
                   const std::string& info) {
  const vpCameraParameters& c = camera.cam;
  vpCameraParameters plain, distorted;
  plain.initPersProjWithoutDistortion(c.get_px(), c.get_py(), c.get_u0(), c.get_v0());
  const bool has = c.get_projModel() == vpCameraParameters::perspectiveProjWithDistortion;
  distorted.initPersProjWithDistortion(c.get_px(), c.get_py(), c.get_u0(), c.get_v0(), has ? c.get_kud() : 0.0,
                                       has ? c.get_kdu() : 0.0);
  saveCameraXml(path, plain, distorted, camera.width, camera.height, name, info);
}

void saveOpenCvCameraYaml(const std::string& path, const cv::Mat& K, const cv::Mat& D, cv::Size image_size,
                          const std::function<void(cv::FileStorage&)>& extra) {
  const std::string part = path + ".part";
  {
    cv::FileStorage fs(part, cv::FileStorage::WRITE | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) throw ConfigError("", "cannot write", path);
    fs << "image_width" << image_size.width << "image_height" << image_size.height;
    fs << "camera_matrix" << K << "distortion_coefficients" << D;
    if (extra) extra(fs);
  }
  std::error_code ec;
  std::filesystem::rename(part, path, ec);
  if (ec) throw ConfigError("", "cannot write: " + ec.message(), path);
}

}  // namespace platoon
