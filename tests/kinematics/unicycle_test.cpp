#include "platoon/kinematics/unicycle.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <vector>

#include "test_helpers.hpp"

using namespace platoon;

TEST(Unicycle, StraightLine) {
  const Pose2 p = integrateUnicycle(Pose2{1.0, 2.0, kPi / 2}, Command{0.5, 0.0}, 4.0);
  EXPECT_POSE_NEAR(p, (Pose2{1.0, 4.0, kPi / 2}), 1e-12);
}

TEST(Unicycle, QuarterCircleEndsOnTheArc) {
  // v = 1, omega = pi/2 for 1 s: radius R = 2/pi, a left quarter turn from the origin ends at (R, R).
  const double R = 2.0 / kPi;
  const Pose2 p = integrateUnicycle(Pose2{}, Command{1.0, kPi / 2}, 1.0);
  EXPECT_POSE_NEAR(p, (Pose2{R, R, kPi / 2}), 1e-12);
}

TEST(Unicycle, TurnInPlace) {
  const Pose2 p = integrateUnicycle(Pose2{3.0, -1.0, 0.0}, Command{0.0, -1.0}, 0.5);
  EXPECT_POSE_NEAR(p, (Pose2{3.0, -1.0, -0.5}), 1e-15);
}

TEST(Unicycle, ExactForAnyStepSplit) {
  // An exact integrator gives the same end pose whether the arc is taken in 1 step or 1000.
  const Command c{0.7, -0.9};
  Pose2 fine{0.2, 0.3, 0.4};
  for (int i = 0; i < 1000; ++i) fine = integrateUnicycle(fine, c, 0.003);
  EXPECT_POSE_NEAR(integrateUnicycle(Pose2{0.2, 0.3, 0.4}, c, 3.0), fine, 1e-11);
}

TEST(Unicycle, ArcMatchesTheCircleOnBothSidesOfTheSeriesRange) {
  // Half turns just inside and outside |omega dt / 2| <= 1/8 (Taylor series there, libm beyond): the
  // end pose on the circle of radius v / omega, from libm's sin and cos of the end heading.
  const double v = 0.8, phi = 2.9, dt = 1.0 / 30;
  for (double half : {1e-7, 0.01, 0.1249, 0.125, 0.1251, -0.125, -0.05}) {
    SCOPED_TRACE(half);
    const double omega = 2.0 * half / dt;
    const Pose2 p = integrateUnicycle(Pose2{0.5, -0.25, phi}, Command{v, omega}, dt);
    const double r = v / omega;
    const Pose2 circle{0.5 + r * (std::sin(phi + omega * dt) - std::sin(phi)),
                       -0.25 - r * (std::cos(phi + omega * dt) - std::cos(phi)), wrapAngle(phi + omega * dt)};
    EXPECT_POSE_NEAR(p, circle, 1e-15 + 1e-16 / std::abs(half));
  }
}

TEST(Unicycle, TinyTurnRateMatchesStraightLimit) {
  const Pose2 a = integrateUnicycle(Pose2{}, Command{1.0, 1e-9}, 1.0);
  EXPECT_POSE_NEAR(a, (Pose2{1.0, 0.5e-9, 1e-9}), 1e-15);
}

TEST(RangeBearing, PredecessorToTheLeftHasPositiveBearing) {
  const RangeBearing rb = rangeBearing(Pose2{0, 0, 0}, Pose2{1.0, 1.0, 0});
  EXPECT_DOUBLE_EQ(rb.range, std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(rb.bearing, kPi / 4);
  EXPECT_LT(rangeBearing(Pose2{0, 0, 0}, Pose2{1.0, -1.0, 0}).bearing, 0.0);
}

TEST(RangeBearing, MeasuredInTheFollowerBodyFrame) {
  // Follower heading +90 deg (world y): a predecessor straight up the y axis is dead ahead.
  const RangeBearing rb = rangeBearing(Pose2{2.0, 1.0, kPi / 2}, Pose2{2.0, 3.0, 0.3});
  EXPECT_NEAR(rb.range, 2.0, 1e-15);
  EXPECT_NEAR(rb.bearing, 0.0, 1e-15);
}

TEST(RangeBearing, PoseBehindIsItsInverse) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 100; ++i) {
    const Pose2 pred{5 * u(rng), 5 * u(rng), 3 * u(rng)};
    const RangeBearing want{1.0 + u(rng) * 0.9, 1.5 * u(rng)};
    const double gamma = u(rng);
    const Pose2 f = poseBehind(pred, want, gamma);
    const RangeBearing got = rangeBearing(f, pred);
    EXPECT_NEAR(got.range, want.range, 1e-12);
    EXPECT_NEAR(got.bearing, want.bearing, 1e-12);
    EXPECT_NEAR(wrapAngle(f.phi - pred.phi - gamma), 0.0, 1e-12);
  }
}

TEST(AdvanceUnicycle, StepsAsIntegrateUnicycleWithItsHeadingCarriedAlong) {
  // A turn in place, then random commands at 300 Hz, every third one straight: the carried heading's
  // rounding moves the poses by far less than a nanometre from integrateUnicycle's, which evaluates
  // the heading's cos and sin from phi at every step.
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> v(-1.0, 1.0), omega(-2.0, 2.0);
  Pose2 carried{1.0, -2.0, 3.1}, reference = carried;
  Heading heading = headingOf(carried.phi);
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const Command c = k < 100 ? Command{0.0, 1.0} : Command{v(rng), k % 3 == 0 ? 0.0 : omega(rng)};
    advanceUnicycle(carried, heading, c, 1.0 / 300.0);
    reference = integrateUnicycle(reference, c, 1.0 / 300.0);
    worst = std::max({worst, std::abs(carried.x - reference.x), std::abs(carried.y - reference.y),
                      std::abs(wrapAngle(carried.phi - reference.phi))});
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(AdvanceUnicycle, TheCarriedHeadingStaysTheHeadingOfPhiOverAMillionSteps) {
  // Turn rates up to the limit of 5 rad/s in 10 s runs of one command: at the paper's 30 Hz (half
  // turns up to 0.083 rad, from their series), and at 5 Hz (up to 0.5 rad, from sin and cos).
  for (const double rate_hz : {30.0, 5.0}) {
    std::mt19937_64 rng(4);
    std::uniform_real_distribution<double> omega(-5.0, 5.0);
    Pose2 pose{};
    Heading heading = headingOf(pose.phi);
    double worst = 0.0, worst_norm = 0.0;
    Command c{0.3, 0.0};
    for (int k = 0; k < 1000000; ++k) {
      if (k % static_cast<int>(10 * rate_hz) == 0) c.omega = omega(rng);
      advanceUnicycle(pose, heading, c, 1.0 / rate_hz);
      const Heading exact = headingOf(pose.phi);
      worst = std::max({worst, std::abs(heading.cos_phi - exact.cos_phi), std::abs(heading.sin_phi - exact.sin_phi)});
      worst_norm = std::max(worst_norm, std::abs(std::hypot(heading.cos_phi, heading.sin_phi) - 1.0));
    }
    EXPECT_LT(worst, 2e-12) << rate_hz << " Hz";  // measured: 7.2e-13 (30 Hz), 1.3e-12 (5 Hz)
    EXPECT_LT(worst_norm, 1e-15) << rate_hz << " Hz";
    std::cout << rate_hz << " Hz: carried heading within " << worst << " of headingOf(phi), its norm within "
              << worst_norm << " of 1\n";
  }
}

TEST(AdvanceUnicycle, ANaNCommandGivesANaNPoseNotAWrongOne) {
  Pose2 pose{};
  Heading heading = headingOf(0.0);
  advanceUnicycle(pose, heading, Command{0.3, std::nan("")}, 0.1);
  EXPECT_TRUE(std::isnan(pose.x) && std::isnan(pose.phi) && std::isnan(heading.cos_phi));
}

TEST(Unicycle, KeepsTheSignOfAZeroHeading) {
  EXPECT_TRUE(
      std::signbit(integrateUnicycle(Pose2{-0.0, -0.0, -0.0}, Command{0.3, -0.0}, 0.1).y));  // -0 + 0.03 sin(-0)
}
