#include "platoon/kinematics/unicycle.hpp"

#include <random>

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
