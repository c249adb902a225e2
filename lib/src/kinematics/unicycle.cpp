#include "platoon/kinematics/unicycle.hpp"

#include <cmath>

namespace platoon {

Pose2 integrateUnicycle(const Pose2& p, const Command& c, double dt) {
  const double dphi = c.omega * dt;
  // Chord of the arc: length v dt sinc(dphi/2), direction phi + dphi/2. Exact for constant (v, omega);
  // the series branch avoids 0/0 for straight motion.
  const double half = 0.5 * dphi;
  const double sinc = std::abs(half) < 1e-6 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  const double chord = c.v * dt * sinc;
  const double mid = p.phi + half;
  return Pose2{p.x + chord * std::cos(mid), p.y + chord * std::sin(mid), wrapAngle(p.phi + dphi)};
}

RangeBearing rangeBearing(const Pose2& f, const Pose2& pred) {
  const double dx = pred.x - f.x;
  const double dy = pred.y - f.y;
  const double c = std::cos(f.phi);
  const double s = std::sin(f.phi);
  const double px = c * dx + s * dy;   // R(-phi) applied to the world offset
  const double py = -s * dx + c * dy;
  return RangeBearing{std::hypot(px, py), std::atan2(py, px)};
}

Pose2 poseBehind(const Pose2& pred, const RangeBearing& rb, double gamma) {
  const double phi = wrapAngle(pred.phi + gamma);
  const double a = phi + rb.bearing;  // world direction from follower to predecessor
  return Pose2{pred.x - rb.range * std::cos(a), pred.y - rb.range * std::sin(a), phi};
}

}  // namespace platoon
