#pragma once
#include <gtest/gtest.h>

#include <cmath>

#include "platoon/core/types.hpp"

// Shared assertions, so tests read like the equations they check.
#define EXPECT_FINITE(x) EXPECT_TRUE(std::isfinite(x)) << #x " = " << (x)
#define EXPECT_POSE_NEAR(a, b, tol)                                           \
  do {                                                                        \
    EXPECT_NEAR((a).x, (b).x, tol);                                           \
    EXPECT_NEAR((a).y, (b).y, tol);                                           \
    EXPECT_NEAR(platoon::wrapAngle((a).phi - (b).phi), 0.0, tol) << "phi";    \
  } while (0)
