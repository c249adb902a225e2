#pragma once
// What the renderer maps onto surfaces: AprilTag bitmaps from the system AprilTag library, and grey
// image files (any format ViSP reads: PNG, JPEG, PGM) used as tiled reflectance maps.

#include <visp3/core/vpImage.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "platoon/camera/mounting.hpp"

namespace platoon {

/// An AprilTag bitmap from the system AprilTag library, with its white border.
struct AprilTagBitmap {
  vpImage<unsigned char> texture;  ///< pixels_per_module texels per module, 0 = black, 255 = white
  int total_width{0};              ///< modules across the whole bitmap (10 for 36h11)
  int width_at_border{0};          ///< modules across the black square, the "tag size" (8 for 36h11)
  /// Side of the whole bitmap for a given tag size (black-square edge) [m].
  double plateSize(double tag_size_m) const { return tag_size_m * total_width / width_at_border; }
};

/// The bitmap of `id` in `family`. @throws ConfigError (marker.tag_id) for an id outside it.
AprilTagBitmap aprilTagTexture(TagFamily family, int id, int pixels_per_module = 8);

/// How many codes (ids 0..n-1) `family` holds: 30 for 16h5, 587 for 36h11.
int aprilTagCodes(TagFamily family);

/// Side of the whole bitmap (white border included) over the black square's, for `family`
/// (1.25 for 36h11). Cached.
double aprilTagPlateRatio(TagFamily family);

/// A grey reflectance map, texel values in [0, 1] (8-bit grey / 255), row-major.
struct GreyTexture {
  int width{0}, height{0};
  double inv_width{0}, inv_height{0};  ///< 1 / width, 1 / height
  std::vector<float> texels;
  /// Bilinear value at (s, t) in texel units (texel (c, r) has its centre at (c + 0.5, r + 0.5)),
  /// repeated in both directions, so a texture tiles a plane without seams.
  float tiled(double s, double t) const {
    s -= 0.5, t -= 0.5;
    const double x = s - width * floorOf(s * inv_width), y = t - height * floorOf(t * inv_height);  // in [0, size)
    const int c0 = std::min(width - 1, static_cast<int>(x)), r0 = std::min(height - 1, static_cast<int>(y));
    const int c1 = c0 + 1 == width ? 0 : c0 + 1, r1 = r0 + 1 == height ? 0 : r0 + 1;
    const float a = static_cast<float>(x - c0), b = static_cast<float>(y - r0);
    const float* row0 = texels.data() + static_cast<std::size_t>(r0) * width;
    const float* row1 = texels.data() + static_cast<std::size_t>(r1) * width;
    return (1 - b) * ((1 - a) * row0[c0] + a * row0[c1]) + b * ((1 - a) * row1[c0] + a * row1[c1]);
  }
  /// floor(v) as a whole number, without the libm call (|v| < 2^62).
  static double floorOf(double v) {
    const double i = static_cast<double>(static_cast<long long>(v));
    return v < i ? i - 1.0 : i;
  }
};

/// The image file at `path` as a grey texture (colour is converted), cached by path and shared.
/// @throws ConfigError naming `key` if the file is missing or cannot be decoded.
std::shared_ptr<const GreyTexture> loadGreyTexture(const std::string& path, const std::string& key);

}  // namespace platoon
