#pragma once
// The camera response: how a sensor's linear intensity becomes the 8-bit value in the image.
// Real cameras and ray tracers encode with an sRGB-like curve; on encoded values a blurred edge is
// shifted towards its dark side. Edge models (coverage of a pixel by a surface) hold in linear
// intensity, so trackers invert the response first: one 256-entry table per camera.

#include <array>
#include <string>

namespace platoon {

class CameraResponse {
 public:
  /// "srgb" (IEC 61966-2-1 curve), "linear" (identity), or a gamma number g > 0 as text
  /// ("2.2": encoded = 255 (linear / 255)^(1/g)). @throws ConfigError naming `key` otherwise.
  static CameraResponse parse(const std::string& spec, const std::string& key = "tracker.response");
  static CameraResponse linear() { return parse("linear"); }
  static CameraResponse srgb() { return parse("srgb"); }

  /// Linear intensity [0, 255] of an encoded value.
  double toLinear(unsigned char encoded) const { return lut_[encoded]; }
  /// The table itself, for inner loops [0, 255] per entry.
  const std::array<float, 256>& table() const { return lut_; }
  /// Encoded value [0, 255] (not rounded) of a linear intensity [0, 255], clamped to that range.
  double encode(double linear) const;
  bool isLinear() const { return kind_ == Kind::linear; }
  /// The text parse() accepts for this response.
  const std::string& spec() const { return spec_; }

 private:
  enum class Kind { linear, srgb, gamma };
  Kind kind_{Kind::linear};
  double gamma_{1.0};
  std::string spec_{"linear"};
  std::array<float, 256> lut_{};
};

}  // namespace platoon
