#pragma once
// Bilinear sampling of an 8-bit image in linear intensity (the camera response inverted through a
// 256-entry table), for the trackers' edge models. Internal to perception/.

#include <visp3/core/vpImage.h>

#include <algorithm>
#include <array>

namespace platoon {

struct LinearImage {
  const vpImage<unsigned char>& I;
  const std::array<float, 256>& lut;  ///< CameraResponse::table()

  /// (u, v) lies within the pixel centres, [0, W-1] x [0, H-1].
  bool inside(double u, double v) const {
    return u >= 0.0 && v >= 0.0 && u <= I.getWidth() - 1.0 && v <= I.getHeight() - 1.0;
  }
  /// Linear intensity [0, 255] at (u, v) (ViSP convention), clamped to the image.
  double operator()(double u, double v) const {
    const double uc = std::clamp(u, 0.0, I.getWidth() - 1.001), vc = std::clamp(v, 0.0, I.getHeight() - 1.001);
    const int u0 = static_cast<int>(uc), v0 = static_cast<int>(vc);
    const double a = uc - u0, b = vc - v0;
    const unsigned char* r0 = I[v0] + u0;
    const unsigned char* r1 = I[v0 + 1] + u0;
    return (1 - b) * ((1 - a) * lut[r0[0]] + a * lut[r0[1]]) + b * ((1 - a) * lut[r1[0]] + a * lut[r1[1]]);
  }
};

}  // namespace platoon
