#pragma once
// Sample positions inside a pixel, shared by the plane drawer and the scene renderer.

#include <algorithm>
#include <numeric>
#include <utility>
#include <vector>

namespace platoon {

// Sub-pixel sample offsets in (-0.5, 0.5)^2: a rank-1 lattice of N = s^2 points (k, g k mod N) / N with g
// near the golden ratio of N. Unlike an s x s grid, every sample has its own x and its own y, so an
// axis-aligned edge is resolved to 1/N of a pixel instead of 1/s.
inline std::vector<std::pair<double, double>> samplePattern(int s) {
  const int n = std::max(1, s) * std::max(1, s);
  int g = static_cast<int>(0.6180339887 * n + 0.5);
  while (g > 1 && std::gcd(g, n) != 1) --g;
  std::vector<std::pair<double, double>> pts;
  for (int k = 0; k < n; ++k) pts.emplace_back((k + 0.5) / n - 0.5, (static_cast<double>((k * g) % n) + 0.5) / n - 0.5);
  return pts;
}

}  // namespace platoon
