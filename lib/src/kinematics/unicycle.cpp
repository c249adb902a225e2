#include "platoon/kinematics/unicycle.hpp"

#include <cmath>

namespace platoon {

namespace {
// The same value, the sign of zero included (sin(-0) = -0); NaN is never the same.
bool same(double a, double b) { return a == b && std::signbit(a) == std::signbit(b); }
}  // namespace

Pose2 integrateUnicycle(const Pose2& p, const Command& c, double dt) { return UnicycleIntegrator().step(p, c, dt); }

Pose2 UnicycleIntegrator::step(const Pose2& p, const Command& c, double dt) {
  const double dphi = c.omega * dt;
  // Chord of the arc: length v dt sinc(dphi/2), direction phi + dphi/2. Exact for constant (v, omega);
  // the series branch avoids 0/0 for straight motion.
  const double half = 0.5 * dphi;
  if (!same(half, half_turn_)) {
    half_turn_ = half;
    chord_factor_ = std::abs(half) < 1e-6 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  }
  const double chord = c.v * dt * chord_factor_;
  const double mid = p.phi + half;
  if (!same(mid, chord_heading_)) {
    chord_heading_ = mid;
    cos_heading_ = std::cos(mid);
    sin_heading_ = std::sin(mid);
  }
  return Pose2{p.x + chord * cos_heading_, p.y + chord * sin_heading_, wrapAngle(p.phi + dphi)};
}

RangeBearing rangeBearing(const Pose2& f, const Pose2& pred) {
  const double dx = pred.x - f.x;
  const double dy = pred.y - f.y;
  const double c = std::cos(f.phi);
  const double s = std::sin(f.phi);
  const double px = c * dx + s * dy;  // R(-phi) applied to the world offset
  const double py = -s * dx + c * dy;
  return RangeBearing{std::hypot(px, py), std::atan2(py, px)};
}

Pose2 poseBehind(const Pose2& pred, const RangeBearing& rb, double gamma) {
  const double phi = wrapAngle(pred.phi + gamma);
  const double a = phi + rb.bearing;  // world direction from follower to predecessor
  return Pose2{pred.x - rb.range * std::cos(a), pred.y - rb.range * std::sin(a), phi};
}

}  // namespace platoon
