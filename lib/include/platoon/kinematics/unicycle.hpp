#pragma once
// Unicycle kinematics (paper eq. 1): x' = v cos(phi), y' = v sin(phi), phi' = omega.

#include <limits>

#include "platoon/core/types.hpp"

namespace platoon {

/// Exact solution of the unicycle over dt [s] for a constant command (an arc, or a straight line
/// when omega = 0). The heading is wrapped to (-pi, pi].
Pose2 integrateUnicycle(const Pose2& pose, const Command& command, double dt);

/// integrateUnicycle for one vehicle stepped again and again (the leader's sub-steps). It remembers
/// its last trigonometry: on a straight run the chord keeps its heading, in a steady turn the arc
/// keeps its angle, and their sin and cos are not evaluated again. The poses are integrateUnicycle's,
/// bit for bit.
class UnicycleIntegrator {
 public:
  Pose2 step(const Pose2& pose, const Command& command, double dt);

 private:
  static constexpr double kNone = std::numeric_limits<double>::quiet_NaN();  // equal to nothing
  double half_turn_{kNone};                                                  // omega dt / 2 of the last step [rad]
  double chord_factor_{1.0};                                                 // sin(half_turn) / half_turn [-]
  double chord_heading_{kNone};  // phi + omega dt / 2 of the last step [rad]
  double cos_heading_{1.0};
  double sin_heading_{0.0};
};

/// Range d and bearing beta of `predecessor` seen from `follower` (docs/conventions.md "Signs"):
/// p = R(-phi_i) (p_{i-1} - p_i), d = |p|, beta = atan2(p_y, p_x).
RangeBearing rangeBearing(const Pose2& follower, const Pose2& predecessor);

/// Inverse of rangeBearing: the follower pose that sees `predecessor` at (d, beta) with
/// gamma = phi_follower - phi_predecessor [rad].
Pose2 poseBehind(const Pose2& predecessor, const RangeBearing& rb, double gamma);

}  // namespace platoon
