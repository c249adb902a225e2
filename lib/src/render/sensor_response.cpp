#include "platoon/render/sensor_response.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

namespace platoon {
namespace {

constexpr int kSteps = 16;           // quantization of the linear signal: 1/16 grey level
constexpr int kFull = 255 * kSteps;  // saturation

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

double SensorResponse::encode(double x) const { return spec_.curve.encode(255.0 * x) / 255.0; }

void SensorResponse::beginFrame() {
  if (noise_) noise_offset_ = static_cast<std::size_t>(rng_()) & (noise_->size() - 1);
}

void SensorResponse::apply(const std::vector<float>& radiance, vpImage<unsigned char>& I,
                           const PixelWindow& window) const {
  I.resize(height_, width_);  // keeps the pixels when the size is the same
  const int W = static_cast<int>(width_), H = static_cast<int>(height_);
  const PixelWindow w = window.within(W, H);
  // Pre-drawn samples read from the frame's random offset (pixel i gets sample offset + i, modulo
  // the table): the same distribution at memcpy speed, and the same value in any window.
  const std::size_t mask = noise_ ? noise_->size() - 1 : 0;
  const std::int16_t* z = noise_ ? noise_->data() : nullptr;
  for (int v = w.top; v < w.bottom; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * width_;
    unsigned char* out = I.bitmap + row;
    const float* g = gain_.data() + row;
    const float* L = radiance.data() + row;
    for (int u = w.left; u < w.right; ++u) {
      int q = static_cast<int>(L[u] * g[u] + 0.5f);
      if (z) q += z[(noise_offset_ + row + static_cast<std::size_t>(u)) & mask];
      out[u] = encode_[q < 0 ? 0 : (q > kFull ? kFull : q)];
    }
  }
}

}  // namespace platoon
