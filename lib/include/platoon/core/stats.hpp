#pragma once
#include <algorithm>
#include <vector>

namespace platoon {

/// Median (upper median for an even count); 0 for no values. Reorders v (no copy).
inline double medianInPlace(std::vector<double>& v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

/// Median of a copy of v.
inline double median(std::vector<double> v) { return medianInPlace(v); }

}  // namespace platoon
