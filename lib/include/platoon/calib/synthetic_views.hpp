#pragma once
// Synthetic calibration views: a chessboard rendered as a textured plane (render/) by a known pinhole
// camera, then resampled through radial distortion u = u0 + px x (1 + k1 r^2) (ViSP's kud model,
// OpenCV's k1). For testing the calibration, and for trying the workflow without a camera.

#include <visp3/core/vpHomogeneousMatrix.h>
#include <opencv2/core.hpp>

#include <vector>

#include "platoon/calib/calibration.hpp"

namespace platoon {

struct SyntheticCamera {
  double px{400.0}, py{402.0}, u0{322.3}, v0{238.6};
  double k1{-0.12};
  cv::Size size{640, 480};
};

/// 15 board poses that cover the image with tilts up to 30 deg, 0.5-0.75 m away.
std::vector<vpHomogeneousMatrix> syntheticBoardPoses();

/// One grey view of the chessboard `target` (with a one-square white border) at pose cMo
/// (the board frame's origin at its centre, x along its columns).
cv::Mat renderChessboardView(const CalibrationTarget& target, const SyntheticCamera& camera,
                             const vpHomogeneousMatrix& cMo);

/// Where the inner corner (column c, row r) of the board lands in the distorted image [px].
cv::Point2d trueCornerPixel(const CalibrationTarget& target, const SyntheticCamera& camera,
                            const vpHomogeneousMatrix& cMo, int c, int r);

}  // namespace platoon
