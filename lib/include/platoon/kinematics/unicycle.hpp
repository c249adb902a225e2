#pragma once
// Unicycle kinematics (paper eq. 1): x' = v cos(phi), y' = v sin(phi), phi' = omega.

#include "platoon/core/types.hpp"

namespace platoon {

/// cos and sin of a vehicle's heading phi, evaluated once for the several uses of one step.
struct Heading {
  double cos_phi{1.0};
  double sin_phi{0.0};
};
Heading headingOf(double phi);

/// Exact solution of the unicycle over dt [s] for a constant command (an arc, or a straight line
/// when omega = 0). The heading is wrapped to (-pi, pi].
Pose2 integrateUnicycle(const Pose2& pose, const Command& command, double dt);

/// integrateUnicycle in place for a vehicle stepped again and again (the simulation's vehicles and
/// the leader's sub-steps), with its heading's cos and sin carried along: the step turns them by the
/// arc's angle, from the half turn it already has, so that no step evaluates trigonometry of phi.
/// Start with heading = headingOf(pose.phi). They are renormalised every step and stay within
/// 2e-12 of headingOf(pose.phi) over a million steps (rounding only; tests/kinematics).
void advanceUnicycle(Pose2& pose, Heading& heading, const Command& command, double dt);

/// Range d and bearing beta of `predecessor` seen from `follower` (docs/conventions.md "Signs"):
/// p = R(-phi_i) (p_{i-1} - p_i), d = |p|, beta = atan2(p_y, p_x).
RangeBearing rangeBearing(const Pose2& follower, const Pose2& predecessor);
/// The same, given heading = headingOf(follower.phi) (or a heading carried by advanceUnicycle).
RangeBearing rangeBearing(const Pose2& follower, const Heading& heading, const Pose2& predecessor);

/// Inverse of rangeBearing: the follower pose that sees `predecessor` at (d, beta) with
/// gamma = phi_follower - phi_predecessor [rad].
Pose2 poseBehind(const Pose2& predecessor, const RangeBearing& rb, double gamma);

}  // namespace platoon
