#include "platoon/kinematics/unicycle.hpp"

#include <cmath>

namespace platoon {

namespace {

// sin(x) / x and cos(x) of the arc's half turn. For |x| <= 1/8 (every follower at up to 7.5 rad/s and
// 30 Hz) from their Taylor series to x^10, whose first term left out is at most 3.1e-20 (x^12 / 12!):
// as exact as libm's, and no division or 0/0 at x = 0. The terms are summed in pairs (powers x^2,
// x^4, x^8 first), smallest first, for a shorter chain of dependent operations than Horner's.
struct HalfTurn {
  double sinc;
  double cos;
};

HalfTurn halfTurn(double x) {
  if (!(std::abs(x) <= 0.125)) return HalfTurn{std::sin(x) / x, std::cos(x)};  // NaN too
  const double x2 = x * x;
  const double x4 = x2 * x2;
  const double x8 = x4 * x4;
  const double sinc =
      1.0 + (x2 * (-1.0 / 6) + (x4 * (1.0 / 120 - x2 * (1.0 / 5040)) + x8 * (1.0 / 362880 - x2 * (1.0 / 39916800))));
  const double cos =
      1.0 + (x2 * (-1.0 / 2) + (x4 * (1.0 / 24 - x2 * (1.0 / 720)) + x8 * (1.0 / 40320 - x2 * (1.0 / 3628800))));
  return HalfTurn{sinc, cos};
}

}  // namespace

Heading headingOf(double phi) { return Heading{std::cos(phi), std::sin(phi)}; }

Pose2 integrateUnicycle(const Pose2& p, const Command& c, double dt) {
  Pose2 next = p;
  Heading heading = headingOf(p.phi);
  advanceUnicycle(next, heading, c, dt);
  return next;
}

void advanceUnicycle(Pose2& p, Heading& heading, const Command& c, double dt) {
  const double dphi = c.omega * dt;
  // Chord of the arc: length v dt sinc(dphi/2), direction phi + dphi/2 (the heading turned by half the
  // arc's angle). Exact for constant (v, omega).
  const double half = 0.5 * dphi;
  const HalfTurn h = halfTurn(half);
  const double sin_half = half * h.sinc;
  const double chord = c.v * dt * h.sinc;
  const double cos_mid = heading.cos_phi * h.cos - heading.sin_phi * sin_half;
  const double sin_mid = heading.sin_phi * h.cos + heading.cos_phi * sin_half;
  p = Pose2{p.x + chord * cos_mid, p.y + chord * sin_mid, wrapAngle(p.phi + dphi)};
  // The heading turned by the other half; one Newton step towards unit length (1.5 - n^2 / 2 ~ 1/n)
  // keeps rounding from growing its norm.
  const double cos_end = cos_mid * h.cos - sin_mid * sin_half;
  const double sin_end = sin_mid * h.cos + cos_mid * sin_half;
  const double unit = 1.5 - 0.5 * (cos_end * cos_end + sin_end * sin_end);
  heading = Heading{unit * cos_end, unit * sin_end};
}

RangeBearing rangeBearing(const Pose2& f, const Pose2& pred) { return rangeBearing(f, headingOf(f.phi), pred); }

RangeBearing rangeBearing(const Pose2& f, const Heading& heading, const Pose2& pred) {
  const double dx = pred.x - f.x;
  const double dy = pred.y - f.y;
  const double px = heading.cos_phi * dx + heading.sin_phi * dy;  // R(-phi) applied to the world offset
  const double py = -heading.sin_phi * dx + heading.cos_phi * dy;
  // sqrt rather than hypot: vehicle offsets are metres, nowhere near overflow or underflow of the squares.
  return RangeBearing{std::sqrt(px * px + py * py), std::atan2(py, px)};
}

Pose2 poseBehind(const Pose2& pred, const RangeBearing& rb, double gamma) {
  const double phi = wrapAngle(pred.phi + gamma);
  const double a = phi + rb.bearing;  // world direction from follower to predecessor
  return Pose2{pred.x - rb.range * std::cos(a), pred.y - rb.range * std::sin(a), phi};
}

}  // namespace platoon
