#include "platoon/core/types.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

using platoon::kPi;
using platoon::wrapAngle;

TEST(WrapAngle, HalfOpenIntervalEnds) {
  EXPECT_EQ(wrapAngle(kPi), kPi);
  EXPECT_EQ(wrapAngle(-kPi), kPi);
  EXPECT_EQ(wrapAngle(3.0 * kPi), kPi);
  EXPECT_EQ(wrapAngle(0.0), 0.0);
  EXPECT_NEAR(wrapAngle(1.5 * kPi), -0.5 * kPi, 1e-15);
  EXPECT_NEAR(wrapAngle(-1.5 * kPi), 0.5 * kPi, 1e-15);
  EXPECT_TRUE(std::isnan(wrapAngle(std::nan(""))));
}

TEST(WrapAngle, IsTheIeeeRemainderByTwoPi) {
  // The definition: remainder(a, 2 pi), with -pi moved to pi. Bit for bit, inside and outside (-pi, pi].
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> wide(-40.0, 40.0), near_pi(kPi - 1e-12, kPi + 1e-12);
  for (int i = 0; i < 100000; ++i) {
    for (double a : {wide(rng), near_pi(rng), -near_pi(rng)}) {
      double r = std::remainder(a, 2.0 * kPi);
      if (r <= -kPi) r += 2.0 * kPi;
      ASSERT_EQ(wrapAngle(a), r) << "a = " << a;
    }
  }
}
