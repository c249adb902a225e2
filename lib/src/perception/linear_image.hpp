#pragma once
// Bilinear sampling of an 8-bit image in linear intensity (the camera response inverted through a
// 256-entry table), for the trackers' edge models. Internal to perception/.
// Samples come from within `bounds` only (the whole image by default): a tracker that follows a
// marker in a window reads nothing else, so a camera may read out that window alone.

#include <visp3/core/vpImage.h>

#include <algorithm>
#include <array>

#include "platoon/core/types.hpp"

namespace platoon {

class LinearImage {
 public:
  /// @param lut    CameraResponse::table()
  /// @param bounds the pixels that may be read, clipped to I; empty: the whole image
  LinearImage(const vpImage<unsigned char>& I, const std::array<float, 256>& lut, PixelWindow bounds = {})
      : I_(I), lut_(lut) {
    const PixelWindow b = bounds.within(static_cast<int>(I.getWidth()), static_cast<int>(I.getHeight()));
    lo_u_ = b.left, lo_v_ = b.top, hi_u_ = b.right - 1.0, hi_v_ = b.bottom - 1.0;
    usable_ = b.right - b.left >= 2 && b.bottom - b.top >= 2;  // bilinear reads need 2 x 2 pixels
  }

  /// (u, v) lies within the bounds' pixel centres (never, for bounds under 2 x 2 pixels).
  bool inside(double u, double v) const { return usable_ && u >= lo_u_ && v >= lo_v_ && u <= hi_u_ && v <= hi_v_; }
  /// Linear intensity [0, 255] at (u, v) (ViSP convention), clamped to the bounds; 0 for bounds
  /// under 2 x 2 pixels.
  double operator()(double u, double v) const {
    if (!usable_) return 0.0;
    const double uc = std::clamp(u, lo_u_, hi_u_ - 0.001), vc = std::clamp(v, lo_v_, hi_v_ - 0.001);
    const int u0 = static_cast<int>(uc), v0 = static_cast<int>(vc);
    const double a = uc - u0, b = vc - v0;
    const unsigned char* r0 = I_[v0] + u0;
    const unsigned char* r1 = I_[v0 + 1] + u0;
    return (1 - b) * ((1 - a) * lut_[r0[0]] + a * lut_[r0[1]]) + b * ((1 - a) * lut_[r1[0]] + a * lut_[r1[1]]);
  }

 private:
  const vpImage<unsigned char>& I_;
  const std::array<float, 256>& lut_;
  double lo_u_{0}, lo_v_{0}, hi_u_{0}, hi_v_{0};
  bool usable_{false};
};

}  // namespace platoon
