#pragma once
// Small value types shared by every module. SI units throughout; angles in radians.
// Frames and signs (docs/conventions.md "Frames", "Signs"): world z up, heading phi counter-clockwise
// from world x, body frame x forward / y left, bearing beta > 0 when the predecessor is to the LEFT.

#include <cmath>

namespace platoon {

/// Planar pose of a vehicle's reference point (wheel-axle midpoint) in the world frame.
struct Pose2 {
  double x{0.0};    ///< [m]
  double y{0.0};    ///< [m]
  double phi{0.0};  ///< heading [rad], counter-clockwise from world x
};

/// Unicycle command (paper eq. 1): forward speed and turn rate.
struct Command {
  double v{0.0};      ///< linear velocity [m/s], > 0 forward
  double omega{0.0};  ///< angular velocity [rad/s], > 0 turns left
};

/// Range and bearing of the predecessor's reference point in the follower's body frame.
struct RangeBearing {
  double range{0.0};    ///< d [m], planar distance between reference points
  double bearing{0.0};  ///< beta [rad], atan2(p_y, p_x) of the predecessor in the body frame
};

/// What a sensor reports about the predecessor at one sample.
struct Measurement {
  bool visible{false};  ///< false: predecessor not seen (out of view, out of range, not found)
  double range{0.0};    ///< d [m]; meaningful only when visible
  double bearing{0.0};  ///< beta [rad]; meaningful only when visible
};

/// A rectangle of image pixels, columns [left, right) and rows [top, bottom) (the pixel (u, v) has
/// its centre at (u, v), ViSP's convention). A camera reads out only such a window while its
/// tracker follows a marker (ROI readout).
struct PixelWindow {
  int left{0}, top{0}, right{0}, bottom{0};
  bool empty() const { return right <= left || bottom <= top; }
  long area() const { return empty() ? 0 : static_cast<long>(right - left) * (bottom - top); }
  /// The box [u_min, u_max] x [v_min, v_max] [px] lies inside this window, or beyond one of its
  /// edges that is the border of the width x height image (where there was nothing more to read).
  bool holds(double u_min, double v_min, double u_max, double v_max, int width, int height) const {
    return (u_min >= left || left <= 0) && (v_min >= top || top <= 0) && (u_max <= right - 1 || right >= width) &&
           (v_max <= bottom - 1 || bottom >= height);
  }
  /// This window within a width x height image; an empty window stands for the whole image.
  PixelWindow within(int width, int height) const {
    if (empty()) return PixelWindow{0, 0, width, height};
    return PixelWindow{left < 0 ? 0 : left, top < 0 ? 0 : top, right > width ? width : right,
                       bottom > height ? height : bottom};
  }
};

constexpr double kPi = 3.14159265358979323846;

constexpr double deg2rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad2deg(double rad) { return rad * 180.0 / kPi; }

/// Wraps an angle to (-pi, pi].
inline double wrapAngle(double a) {
  // remainder(a, 2 pi) returns a itself on (-pi, pi], where nearly every heading already is.
  if (a > -kPi && a <= kPi) return a;
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

inline bool isFinite(double a) { return std::isfinite(a); }

}  // namespace platoon
