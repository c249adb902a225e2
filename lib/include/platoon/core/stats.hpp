#pragma once
#include <algorithm>
#include <cstddef>
#include <vector>

namespace platoon {

/// The k-th smallest of v (k < v.size(), from 0); reorders v.
inline double kthSmallest(std::vector<double>& v, std::size_t k) {
  const auto at = v.begin() + static_cast<std::ptrdiff_t>(k);
  std::nth_element(v.begin(), at, v.end());
  return *at;
}

/// Median (upper median for an even count); 0 for no values.
inline double median(std::vector<double> v) { return v.empty() ? 0.0 : kthSmallest(v, v.size() / 2); }

/// Magnitudes (>= 0) collected for their median and maximum. Zeros, every error of an exact sensor,
/// are counted rather than stored: they are the smallest, so they only shift the median's rank.
class Magnitudes {
 public:
  void reserve(std::size_t n) { nonzero_.reserve(n); }
  void add(double magnitude) {
    if (magnitude == 0.0)
      ++zeros_;
    else
      nonzero_.push_back(magnitude);
  }
  /// median() of all that were added, 0 for none (it reorders the stored ones).
  double median() {
    const std::size_t rank = (zeros_ + nonzero_.size()) / 2;
    if (rank < zeros_ || nonzero_.empty()) return 0.0;  // a zero's rank, or none at all
    return kthSmallest(nonzero_, rank - zeros_);
  }
  double max() const { return nonzero_.empty() ? 0.0 : *std::max_element(nonzero_.begin(), nonzero_.end()); }

 private:
  std::vector<double> nonzero_;
  std::size_t zeros_{0};
};

}  // namespace platoon
