#pragma once
// platoon-calibrate: views of a target -> camera files and a report.
//   camera.xml              ViSP: perspectiveProjWithoutDistortion and perspectiveProjWithDistortion,
//                           image size, views, pattern and reprojection errors as additional info
//   camera.yml (--yaml)     OpenCV: image_width, image_height, board_width, board_height,
//                           square_size, flags, camera_matrix, distortion_coefficients,
//                           avg_reprojection_error, per_view_reprojection_errors
//   calibration-report.json next to camera.xml: RMS per model, per-view errors with outliers
//                           (> 3x the median), AoV, and the feasibility of the paper's constraints

#include <functional>
#include <string>

#include "platoon/calib/calibration.hpp"

namespace platoon {

struct CalibrateOptions {
  std::string input;  ///< printf pattern or directory of images
  CalibrationTarget target;
  std::string xml_out{"camera.xml"};
  std::string yaml_out;  ///< empty = no OpenCV file
  std::string camera_name{"camera"};
  bool fix_aspect_ratio{false};
  double marker_size_m{0.0};  ///< > 0 with range_m: marker size in pixels at that range
  double range_m{0.0};
  double beta_con_deg{45.0};  ///< the paper's connectivity bearing, checked against AoV / 2
  bool force{false};
  std::function<void(const std::string&)> log;  ///< skipped views, progress
};

struct CalibrateOutcome {
  CalibrationResult result;
  std::string report_text;  ///< what the app prints
  std::string report_json;  ///< path written
};

/// @throws ConfigError (exit 2, nothing written) for: no images, mixed image sizes, too few views
/// with the target, a non-positive square, outputs that exist (without force) or cannot be written.
CalibrateOutcome runCalibration(const CalibrateOptions& options);

/// Writes the OpenCV calibration YAML (cv::FileStorage, with its %YAML:1.0 header).
void saveOpenCvCalibration(const std::string& path, const CalibrationResult& r, const CalibrationTarget& t);

}  // namespace platoon
