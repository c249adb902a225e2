#pragma once
// Camera calibration from views of a planar target.
//
//   detection   chessboard: cv::findChessboardCorners + cornerSubPix; circles: cv::findCirclesGrid
//               (symmetric, or asymmetric with "acircles"). `board` counts inner corners (chessboard)
//               or circles (grids), as OpenCV does: a 9x6 chessboard has 10 x 7 squares.
//   OpenCV      cv::calibrateCamera, full model k1 k2 p1 p2 k3.
//   ViSP        perspectiveProjWithoutDistortion: cv::calibrateCamera with every distortion term
//               fixed at 0 (px, py, u0, v0). perspectiveProjWithDistortion: ViSP projects with
//               u = u0 + px x (1 + kud r^2), r^2 = x^2 + y^2, which is OpenCV's model with only k1,
//               so kud = k1 of a calibration with k2 = k3 = p1 = p2 = 0; kdu (distorted to
//               undistorted, x = x_d (1 + kdu r_d^2)) is the least-squares inverse of that over the
//               image (a linear fit).
// At least kMinViews usable views are needed.

#include <visp3/core/vpCameraParameters.h>
#include <opencv2/core.hpp>

#include <string>
#include <vector>

namespace platoon {

enum class PatternType { chessboard, circles, acircles };
const char* toString(PatternType type);
bool parsePatternType(const std::string& name, PatternType& type);

constexpr int kMinViews = 5;

struct CalibrationTarget {
  PatternType pattern{PatternType::chessboard};
  cv::Size board{9, 6};    ///< inner corners (chessboard) or circles, columns x rows
  double square_m{0.025};  ///< square side or circle spacing [m], > 0
};

constexpr int kMaxBoardSide = 200;  ///< most inner corners or circles along one side of a target

/// @throws ConfigError (field --board or --square) unless the board has 2..kMaxBoardSide points a
/// side and square_m is a finite value > 0.
void validateTarget(const CalibrationTarget& target);

/// Image points of the target in one view; empty when not found.
std::vector<cv::Point2f> detectTarget(const cv::Mat& grey, const CalibrationTarget& target);

/// The target's points in its own plane (z = 0) [m], in detection order.
std::vector<cv::Point3f> targetPoints(const CalibrationTarget& target);

struct ModelFit {
  double rms_px{0.0};                   ///< RMS reprojection error over all points [px]
  std::vector<double> per_view_rms_px;  ///< per view [px]
};

struct CalibrationResult {
  cv::Size image_size;
  std::vector<std::string> view_names;      ///< the views used
  std::vector<std::string> rejected_views;  ///< where the target was not found
  cv::Mat K, D;                             ///< OpenCV: 3x3 and 1x5 (k1 k2 p1 p2 k3)
  int flags{0};                             ///< OpenCV calibration flags
  ModelFit opencv;
  vpCameraParameters visp_plain, visp_distorted;
  ModelFit visp_plain_fit, visp_distorted_fit;
  std::vector<cv::Mat> rvecs, tvecs;  ///< board poses of the distorted ViSP model's fit
  std::vector<bool> outlier_views;    ///< OpenCV per-view error above 3x the median
};

struct CalibrationView {
  std::string name;
  std::vector<cv::Point2f> points;
};

/// @throws ConfigError with fewer than kMinViews views.
CalibrationResult calibrate(const std::vector<CalibrationView>& views, cv::Size image_size,
                            const CalibrationTarget& target, bool fix_aspect_ratio);

/// Horizontal and vertical angle of view [rad]: between the rays through the middles of opposite
/// image borders, undistorted by the camera's model when it has distortion.
std::pair<double, double> angleOfView(const vpCameraParameters& cam, cv::Size image_size);

}  // namespace platoon
