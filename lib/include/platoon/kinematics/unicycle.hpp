#pragma once
// Unicycle kinematics (paper eq. 1): x' = v cos(phi), y' = v sin(phi), phi' = omega.

#include "platoon/core/types.hpp"

namespace platoon {

/// Exact solution of the unicycle over dt [s] for a constant command (an arc, or a straight line
/// when omega = 0). The heading is wrapped to (-pi, pi].
Pose2 integrateUnicycle(const Pose2& pose, const Command& command, double dt);

/// Range d and bearing beta of `predecessor` seen from `follower` (CONVENTIONS.md section 2):
/// p = R(-phi_i) (p_{i-1} - p_i), d = |p|, beta = atan2(p_y, p_x).
RangeBearing rangeBearing(const Pose2& follower, const Pose2& predecessor);

/// Inverse of rangeBearing: the follower pose that sees `predecessor` at (d, beta) with
/// gamma = phi_follower - phi_predecessor [rad].
Pose2 poseBehind(const Pose2& predecessor, const RangeBearing& rb, double gamma);

}  // namespace platoon
