#pragma once
#include <cmath>

#include "platoon/core/types.hpp"

namespace platoon {

/// What a forward-looking camera can see, in the planar model of the paper.
struct FieldOfView {
  double range_m{2.0};          ///< detection range D [m]
  double aov_rad{deg2rad(90)};  ///< horizontal angle of view AoV [rad]

  /// Strictly inside: d < D and |beta| < AoV / 2.
  bool contains(const RangeBearing& rb) const { return rb.range < range_m && std::abs(rb.bearing) < 0.5 * aov_rad; }
};

}  // namespace platoon
