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
    const int W = static_cast<int>(I.getWidth()), H = static_cast<int>(I.getHeight());
    if (bounds.empty()) bounds = PixelWindow{0, 0, W, H};
    lo_u_ = std::max(0, bounds.left), lo_v_ = std::max(0, bounds.top);
    hi_u_ = std::min(W, bounds.right) - 1.0, hi_v_ = std::min(H, bounds.bottom) - 1.0;
  }

  /// (u, v) lies within the bounds' pixel centres.
  bool inside(double u, double v) const { return u >= lo_u_ && v >= lo_v_ && u <= hi_u_ && v <= hi_v_; }
  /// Linear intensity [0, 255] at (u, v) (ViSP convention), clamped to the bounds.
  double operator()(double u, double v) const {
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
};

}  // namespace platoon
