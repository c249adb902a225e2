#pragma once
// Printable calibration targets and markers, as 8-bit images at a given DPI: print at 100 % scale
// (no "fit to page") and the stated sizes hold; measure a square after printing anyway.

#include <opencv2/core.hpp>

#include <string>

#include "platoon/calib/calibration.hpp"
#include "platoon/camera/mounting.hpp"

namespace platoon {

constexpr int kMaxPatternSidePx = 30000;  ///< widest pattern image: A0 (1.19 m) at 600 dpi fits

/// Chessboard with target.board inner corners ((W+1) x (H+1) squares of target.square_m), or a
/// circle grid (dark circles of diameter square_m / 2 on white), with a white margin [m].
/// @throws ConfigError for a bad target (validateTarget) or an image wider than kMaxPatternSidePx.
cv::Mat makeTargetImage(const CalibrationTarget& target, double dpi, double margin_m = 0.01);

/// An AprilTag whose black square is `tag_size_m`, with its white border, a white margin and a
/// caption (family, id, size). @throws ConfigError for an id outside the family, a size <= 0, or an
/// image wider than kMaxPatternSidePx.
cv::Mat makeAprilTagImage(TagFamily family, int id, double tag_size_m, double dpi, double margin_m = 0.01);

}  // namespace platoon
