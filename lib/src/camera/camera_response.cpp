#include "platoon/camera/camera_response.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "platoon/core/config_error.hpp"

namespace platoon {
namespace {

// sRGB transfer function on [0, 1] (IEC 61966-2-1).
double srgbDecode(double e) { return e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4); }
double srgbEncode(double l) { return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055; }

}  // namespace

CameraResponse CameraResponse::parse(const std::string& spec, const std::string& key) {
  CameraResponse r;
  r.spec_ = spec;
  if (spec == "linear") {
    r.kind_ = Kind::linear;
  } else if (spec == "srgb") {
    r.kind_ = Kind::srgb;
  } else {
    double g = 0.0;  // a plain decimal, read in full (no space, no hexadecimal, no trailing text)
    const auto [end, ec] = std::from_chars(spec.data(), spec.data() + spec.size(), g);
    if (ec != std::errc() || end != spec.data() + spec.size() || !(g > 0.0 && g < 10.0))
      throw ConfigError(key, "'" + spec + "' is not a camera response (srgb, linear, or a gamma in (0, 10))");
    r.kind_ = Kind::gamma;
    r.gamma_ = g;
  }
  for (int e = 0; e < 256; ++e) {
    const double x = e / 255.0;
    const double l = r.kind_ == Kind::linear ? x : r.kind_ == Kind::srgb ? srgbDecode(x) : std::pow(x, r.gamma_);
    r.lut_[static_cast<std::size_t>(e)] = static_cast<float>(255.0 * l);
  }
  return r;
}

double CameraResponse::encode(double linear) const {
  const double l = std::clamp(linear / 255.0, 0.0, 1.0);
  const double e = kind_ == Kind::linear ? l : kind_ == Kind::srgb ? srgbEncode(l) : std::pow(l, 1.0 / gamma_);
  return 255.0 * e;
}

}  // namespace platoon
