#include "platoon/calib/calibration.hpp"

#include <visp3/core/vpPixelMeterConversion.h>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "platoon/core/config_error.hpp"
#include "platoon/core/stats.hpp"

namespace platoon {
namespace {

ModelFit reprojection(const std::vector<std::vector<cv::Point3f>>& obj, const std::vector<CalibrationView>& views,
                      const std::vector<cv::Mat>& rvecs, const std::vector<cv::Mat>& tvecs, const cv::Mat& K,
                      const cv::Mat& D) {
  ModelFit f;
  double ss = 0.0;
  std::size_t n = 0;
  for (std::size_t v = 0; v < views.size(); ++v) {
    std::vector<cv::Point2f> proj;
    cv::projectPoints(obj[v], rvecs[v], tvecs[v], K, D, proj);
    double s = 0.0;
    for (std::size_t k = 0; k < proj.size(); ++k) {
      const cv::Point2f d = proj[k] - views[v].points[k];
      s += d.x * d.x + d.y * d.y;
    }
    f.per_view_rms_px.push_back(std::sqrt(s / static_cast<double>(proj.size())));
    ss += s;
    n += proj.size();
  }
  f.rms_px = std::sqrt(ss / static_cast<double>(n));
  return f;
}

}  // namespace

const char* toString(PatternType t) {
  switch (t) {
    case PatternType::chessboard: return "chessboard";
    case PatternType::circles: return "circles";
    case PatternType::acircles: return "acircles";
  }
  return "unknown";
}

bool parsePatternType(const std::string& name, PatternType& type) {
  for (PatternType t : {PatternType::chessboard, PatternType::circles, PatternType::acircles})
    if (name == toString(t)) {
      type = t;
      return true;
    }
  return false;
}

void validateTarget(const CalibrationTarget& t) {
  const auto side = [](int n) { return n >= 2 && n <= kMaxBoardSide; };
  if (!side(t.board.width) || !side(t.board.height))
    throw ConfigError("--board", "needs 2.." + std::to_string(kMaxBoardSide) + " points a side (got " +
                                     std::to_string(t.board.width) + "x" + std::to_string(t.board.height) + ")");
  if (!(t.square_m > 0.0 && std::isfinite(t.square_m)))
    throw ConfigError("--square", "must be > 0 (got " + std::to_string(t.square_m) + ")");
}

std::vector<cv::Point2f> detectTarget(const cv::Mat& grey, const CalibrationTarget& target) {
  std::vector<cv::Point2f> pts;
  bool found = false;
  if (target.pattern == PatternType::chessboard) {
    found = cv::findChessboardCorners(
        grey, target.board, pts, cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE | cv::CALIB_CB_FAST_CHECK);
    if (found)
      cv::cornerSubPix(grey, pts, cv::Size(5, 5), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-4));
  } else {
    const int flags =
        target.pattern == PatternType::circles ? cv::CALIB_CB_SYMMETRIC_GRID : cv::CALIB_CB_ASYMMETRIC_GRID;
    found = cv::findCirclesGrid(grey, target.board, pts, flags);
  }
  if (!found) pts.clear();
  return pts;
}

std::vector<cv::Point3f> targetPoints(const CalibrationTarget& t) {
  std::vector<cv::Point3f> p;
  for (int r = 0; r < t.board.height; ++r)
    for (int c = 0; c < t.board.width; ++c) {
      const double x = t.pattern == PatternType::acircles ? (2 * c + r % 2) * t.square_m : c * t.square_m;
      p.emplace_back(static_cast<float>(x), static_cast<float>(r * t.square_m), 0.0f);
    }
  return p;
}

std::pair<double, double> angleOfView(const vpCameraParameters& cam, cv::Size s) {
  // Rays through the middle of each image border, undistorted by the model (kdu) when it has one.
  double xl = 0, xr = 0, yt = 0, yb = 0, dummy = 0;
  vpPixelMeterConversion::convertPoint(cam, -0.5, cam.get_v0(), xl, dummy);
  vpPixelMeterConversion::convertPoint(cam, s.width - 0.5, cam.get_v0(), xr, dummy);
  vpPixelMeterConversion::convertPoint(cam, cam.get_u0(), -0.5, dummy, yt);
  vpPixelMeterConversion::convertPoint(cam, cam.get_u0(), s.height - 0.5, dummy, yb);
  return {std::atan(xr) - std::atan(xl), std::atan(yb) - std::atan(yt)};
}

CalibrationResult calibrate(const std::vector<CalibrationView>& views, cv::Size size, const CalibrationTarget& target,
                            bool fix_aspect_ratio) {
  if (static_cast<int>(views.size()) < kMinViews)
    throw ConfigError("", "only " + std::to_string(views.size()) + " usable views; at least " +
                              std::to_string(kMinViews) + " are needed (10-20 recommended)");
  CalibrationResult r;
  r.image_size = size;
  for (const auto& v : views) r.view_names.push_back(v.name);
  const std::vector<std::vector<cv::Point3f>> obj(views.size(), targetPoints(target));
  std::vector<std::vector<cv::Point2f>> img;
  for (const auto& v : views) img.push_back(v.points);
  const cv::TermCriteria crit(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12);
  const int aspect = fix_aspect_ratio ? cv::CALIB_FIX_ASPECT_RATIO : 0;
  auto initialK = [&]() {
    cv::Mat K = cv::Mat::eye(3, 3, CV_64F);
    K.at<double>(0, 2) = 0.5 * (size.width - 1), K.at<double>(1, 2) = 0.5 * (size.height - 1);
    K.at<double>(0, 0) = K.at<double>(1, 1) = 0.5 * size.width;
    return K;
  };

  // OpenCV, full model.
  r.K = initialK();
  r.D = cv::Mat::zeros(1, 5, CV_64F);
  r.flags = aspect;
  std::vector<cv::Mat> rv, tv;
  cv::calibrateCamera(obj, img, size, r.K, r.D, rv, tv, r.flags | cv::CALIB_USE_INTRINSIC_GUESS, crit);
  r.opencv = reprojection(obj, views, rv, tv, r.K, r.D);

  // ViSP without distortion.
  cv::Mat K0 = initialK(), D0 = cv::Mat::zeros(1, 5, CV_64F);
  cv::calibrateCamera(obj, img, size, K0, D0, rv, tv,
                      aspect | cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3 |
                          cv::CALIB_ZERO_TANGENT_DIST,
                      crit);
  r.visp_plain.initPersProjWithoutDistortion(K0.at<double>(0, 0), K0.at<double>(1, 1), K0.at<double>(0, 2),
                                             K0.at<double>(1, 2));
  r.visp_plain_fit = reprojection(obj, views, rv, tv, K0, D0);

  // ViSP with kud = k1 (k2 = k3 = p1 = p2 = 0), kdu its least-squares inverse.
  cv::Mat K1 = initialK(), D1 = cv::Mat::zeros(1, 5, CV_64F);
  cv::calibrateCamera(
      obj, img, size, K1, D1, r.rvecs, r.tvecs,
      aspect | cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST, crit);
  const double px = K1.at<double>(0, 0), py = K1.at<double>(1, 1), u0 = K1.at<double>(0, 2), v0 = K1.at<double>(1, 2);
  const double kud = D1.at<double>(0, 0);
  double num = 0.0, den = 0.0;
  for (int v = 0; v < size.height; v += 8)
    for (int u = 0; u < size.width; u += 8) {
      const double x = (u - u0) / px, y = (v - v0) / py;  // undistorted normalized coordinates
      const double g = 1.0 + kud * (x * x + y * y);
      const double xd = x * g, yd = y * g, rd2 = xd * xd + yd * yd;
      // x - xd = kdu * xd * rd2 (and the same for y): linear in kdu.
      num += (x - xd) * xd * rd2 + (y - yd) * yd * rd2;
      den += (xd * rd2) * (xd * rd2) + (yd * rd2) * (yd * rd2);
    }
  const double kdu = den > 0.0 ? num / den : 0.0;
  r.visp_distorted.initPersProjWithDistortion(px, py, u0, v0, kud, kdu);
  r.visp_distorted_fit = reprojection(obj, views, r.rvecs, r.tvecs, K1, D1);

  const double med = median(r.opencv.per_view_rms_px);
  for (double e : r.opencv.per_view_rms_px) r.outlier_views.push_back(e > 3.0 * med);
  return r;
}

}  // namespace platoon
