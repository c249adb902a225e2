#pragma once
// Camera files as users have them: a ViSP camera XML (vpXmlParserCamera, with or without the kud/kdu
// distortion model) or an OpenCV calibration YAML (camera_matrix, distortion_coefficients with
// k1 k2 p1 p2 [k3], image_width, image_height). A frame from a camera with distortion is undistorted
// once per frame with maps computed once per sequence; trackers then see an ideal pinhole camera.

#include <visp3/core/vpArray2D.h>
#include <visp3/core/vpImage.h>
#include <opencv2/core.hpp>
#include <opencv2/core/persistence.hpp>

#include <functional>
#include <string>

#include "platoon/camera/camera_model.hpp"

namespace platoon {

/// The two camera file formats: "visp-xml" (vpXmlParserCamera) and "opencv-yaml".
enum class CameraFileFormat { visp_xml, opencv_yaml };
const char* toString(CameraFileFormat format);
/// @throws ConfigError(key, "unknown camera file format 'name' (visp-xml, opencv-yaml)").
CameraFileFormat parseCameraFileFormat(const std::string& name, const std::string& key);

struct CameraFile {
  CameraModel pinhole;      ///< intrinsics without distortion: what trackers use after undistortion
  vpCameraParameters visp;  ///< as read, for a ViSP file (may carry kud, kdu)
  cv::Mat K, D;             ///< as read, for an OpenCV file (D empty for ViSP)
  bool distorted{false};    ///< frames need undistortion
  CameraFileFormat format{CameraFileFormat::visp_xml};
  std::string name;  ///< the camera's name in a ViSP file (empty for OpenCV)
};

/// Loads by extension (.xml: ViSP, .yml/.yaml: OpenCV). For a ViSP file `name` selects the camera
/// (empty: the file's only camera, see selectCameraInXml), with its distortion model when present.
/// @throws ConfigError "file: field: reason".
CameraFile loadCameraFile(const std::string& path, const std::string& name, double range_m = 2.0);

/// Same, in the given format whatever the file's name (a descriptor path such as /proc/self/fd/N).
CameraFile loadCameraFileAs(const std::string& path, CameraFileFormat format, const std::string& name,
                            double range_m = 2.0);

/// Keeps what it needs of `camera` (its maps, the model): `camera` may be a temporary.
class Undistorter {
 public:
  explicit Undistorter(const CameraFile& camera);
  /// Undistorts `in` into `out` (a copy when there is no distortion).
  void apply(const vpImage<unsigned char>& in, vpImage<unsigned char>& out) const;

 private:
  bool distorted_;
  bool opencv_;                 // OpenCV model (else ViSP's)
  cv::Mat map1_, map2_;         // OpenCV model
  vpArray2D<int> mapU_, mapV_;  // ViSP model
  vpArray2D<float> mapDu_, mapDv_;
};

/// Writes a ViSP camera XML with both models, perspectiveProjWithoutDistortion (`plain`) and
/// perspectiveProjWithDistortion (`distorted`), keeping vpXmlParserCamera's console output out of
/// ours. `info` is an XML fragment (stored as additional_information). Atomic: a file already at
/// `path` is replaced only once the new one is complete. @throws ConfigError.
void saveCameraXml(const std::string& path, const vpCameraParameters& plain, const vpCameraParameters& distorted,
                   unsigned width, unsigned height, const std::string& name, const std::string& info = "");

/// A camera whose distortion model is its intrinsics with its kud, kdu (or 0).
void saveCameraXml(const std::string& path, const CameraModel& camera, const std::string& name,
                   const std::string& info = "");

/// Writes an OpenCV calibration YAML (image_width, image_height, camera_matrix,
/// distortion_coefficients, as loadCameraFile reads them); `extra` adds fields of its own. Atomic as
/// saveCameraXml. @throws ConfigError.
void saveOpenCvCameraYaml(const std::string& path, const cv::Mat& K, const cv::Mat& D, cv::Size image_size,
                          const std::function<void(cv::FileStorage&)>& extra = {});

}  // namespace platoon
