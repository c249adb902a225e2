#pragma once
// How the sensor turns scene radiance into 8-bit grey, in the order a camera applies it:
//   linear radiance -> exposure gain -> vignetting -> Gaussian noise -> saturation -> encoding -> 8 bit.
// Radiance is in units where a white (albedo 1) surface under unit irradiance reads 255 at exposure 1.
// The noise is added to the linear signal, so after an sRGB-like curve its spread is larger in the
// shadows than in the highlights, by the curve's slope. Everything after the gain is a look-up table
// on the linear signal quantized to 1/16 of a grey level.

#include <visp3/core/vpImage.h>

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "platoon/camera/camera_model.hpp"
#include "platoon/camera/camera_response.hpp"
#include "platoon/core/types.hpp"
#include "platoon/render/render_options.hpp"

namespace platoon {

class SensorResponse {
 public:
  SensorResponse(const SensorResponseSpec& spec, const CameraModel& camera, unsigned long long seed);
  /// `radiance`: width x height linear values, row-major. A new frame: fresh noise.
  void apply(const std::vector<float>& radiance, vpImage<unsigned char>& I) {
    beginFrame();
    apply(radiance, I, {});
  }
  /// Draws the noise of a new frame.
  void beginFrame();
  /// The pixels of `window` of the current frame only (empty: all of them); the rest of I is left
  /// as it was (I is sized to the camera). Every pixel gets the same value whatever the window.
  void apply(const std::vector<float>& radiance, vpImage<unsigned char>& I, const PixelWindow& window) const;
  /// The encoding curve on its own: linear level in [0, 1] -> encoded level in [0, 1].
  double encode(double linear) const;
  const SensorResponseSpec& spec() const { return spec_; }

 private:
  SensorResponseSpec spec_;
  unsigned width_, height_;
  std::vector<float> gain_;                                 // exposure x vignetting x 16 x 255, per pixel
  std::vector<std::uint8_t> encode_;                        // linear sixteenths of a grey level -> 8-bit output
  std::shared_ptr<const std::vector<std::int16_t>> noise_;  // N(0, 16 sigma) samples, shared by all cameras
  std::mt19937_64 rng_;
  std::size_t noise_offset_{0};  // where the current frame starts reading the noise table
};

}  // namespace platoon
