#include "platoon/render/sensor_response.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

namespace platoon {
namespace {

constexpr int kSteps = 16;              // quantization of the linear signal: 1/16 grey level
constexpr int kFull = 255 * kSteps;     // saturation

// 2^20 pre-drawn N(0, sigma) samples [1/16 grey level], one table per sigma shared by every camera
// (each reads it from its own seeded random offset every frame).
std::shared_ptr<const std::vector<std::int16_t>> noiseTable(double sigma) {
  static std::mutex mutex;
  static std::map<double, std::shared_ptr<const std::vector<std::int16_t>>> tables;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& t = tables[sigma];
  if (!t) {
    std::mt19937_64 rng(0x5eed);
    std::normal_distribution<double> n(0.0, sigma * kSteps);
    auto v = std::make_shared<std::vector<std::int16_t>>(1u << 20);
    const long full = kFull;
    for (std::int16_t& x : *v) x = static_cast<std::int16_t>(std::clamp(std::lround(n(rng)), -full, full));
    t = v;
  }
  return t;
}

}  // namespace

SensorResponse::SensorResponse(const SensorResponseSpec& spec, const CameraModel& camera, unsigned long long seed)
    : spec_(spec), width_(camera.width), height_(camera.height), rng_(seed) {
  const double u0 = camera.cam.get_u0(), v0 = camera.cam.get_v0();
  double rc2 = 0.0;  // squared distance from the principal point to the farthest image corner
  for (double u : {-0.5, width_ - 0.5})
    for (double v : {-0.5, height_ - 0.5}) rc2 = std::max(rc2, (u - u0) * (u - u0) + (v - v0) * (v - v0));
  gain_.resize(static_cast<std::size_t>(width_) * height_);
  for (unsigned v = 0; v < height_; ++v)
    for (unsigned u = 0; u < width_; ++u) {
      const double r2 = ((u - u0) * (u - u0) + (v - v0) * (v - v0)) / rc2;
      gain_[v * width_ + u] = static_cast<float>(spec.exposure * (1.0 - spec.vignetting * r2) * kFull);
    }
  encode_.resize(kFull + 1);
  for (int q = 0; q <= kFull; ++q)
    encode_[q] = static_cast<std::uint8_t>(std::lround(255.0 * encode(static_cast<double>(q) / kFull)));
  if (spec.noise_sigma > 0.0) noise_ = noiseTable(spec.noise_sigma);
}

double SensorResponse::encode(double x) const {
  return spec_.curve.encode(255.0 * x) / 255.0;
}

void SensorResponse::apply(const std::vector<float>& radiance, vpImage<unsigned char>& I) {
  I.resize(height_, width_);
  const std::size_t n = gain_.size();
  unsigned char* out = I.bitmap;
  const float* g = gain_.data();
  const float* L = radiance.data();
  if (!noise_) {
    for (std::size_t i = 0; i < n; ++i) {
      const int q = static_cast<int>(L[i] * g[i] + 0.5f);
      out[i] = encode_[q < 0 ? 0 : (q > kFull ? kFull : q)];
    }
    return;
  }
  // Pre-drawn samples from a random offset each frame: the same distribution, at memcpy speed.
  const std::vector<std::int16_t>& noise = *noise_;
  std::size_t k = static_cast<std::size_t>(rng_()) & (noise.size() - 1);
  for (std::size_t i = 0; i < n;) {
    const std::size_t chunk = std::min(n - i, noise.size() - k);
    const std::int16_t* z = noise.data() + k;
    for (std::size_t j = 0; j < chunk; ++j) {
      const int q = static_cast<int>(L[i + j] * g[i + j] + 0.5f) + z[j];
      out[i + j] = encode_[q < 0 ? 0 : (q > kFull ? kFull : q)];
    }
    i += chunk;
    k = 0;
  }
}

}  // namespace platoon
