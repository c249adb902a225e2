// rho_j(t) = (1 - rho_inf / max(Ml, Mu)) exp(-l t) + rho_inf / max(Ml, Mu)   (paper eq. PP_rho)
#include "platoon/control/performance_function.hpp"

#include "test_helpers.hpp"

using platoon::Funnel;
using platoon::PerformanceFunction;

namespace {
// The paper's distance funnel: Ml = 0.75 - 0.0375, Mu = 2 - 0.75, rho_inf = 0.0625, l = 0.5.
const Funnel kFunnelD = Funnel::fromMargins(0.7125, 1.25, 0.0625, 0.5);
}  // namespace

TEST(PerformanceFunction, StartsAtOne) { EXPECT_DOUBLE_EQ(kFunnelD.rho(0.0), 1.0); }

TEST(PerformanceFunction, LimitIsRhoInfOverMaxMargin) {
  EXPECT_DOUBLE_EQ(kFunnelD.rho.limit(), 0.0625 / 1.25);  // 0.05, as in the paper
  EXPECT_NEAR(kFunnelD.rho(1e3), 0.05, 1e-15);
}

TEST(PerformanceFunction, HandComputedValue) {
  EXPECT_NEAR(kFunnelD.rho(2.0), 0.39948546911287, 1e-13);  // 0.95 e^-1 + 0.05
}

TEST(PerformanceFunction, DerivativeMatchesFiniteDifference) {
  const double h = 1e-6;
  for (double t : {0.1, 1.0, 3.0, 10.0}) {
    const double fd = (kFunnelD.rho(t + h) - kFunnelD.rho(t - h)) / (2 * h);
    EXPECT_NEAR(kFunnelD.rho.derivative(t), fd, 1e-8) << "t = " << t;
  }
}

TEST(PerformanceFunction, StrictlyDecreasingAndPositive) {
  double prev = kFunnelD.rho(0.0);
  for (double t = 0.1; t < 40.0; t += 0.1) {
    const double r = kFunnelD.rho(t);
    EXPECT_LT(r, prev);
    EXPECT_GT(r, 0.0);
    prev = r;
  }
}

TEST(PerformanceFunction, NegativeTimeIsTimeZero) { EXPECT_DOUBLE_EQ(kFunnelD.rho(-5.0), 1.0); }

TEST(PerformanceFunction, SettlingTime) {
  const PerformanceFunction& rho = kFunnelD.rho;
  const double t = rho.settlingTime(0.1);
  EXPECT_NEAR(t, 2.0 * std::log(0.95 / 0.005), 1e-12);  // (1 - 0.05) e^{-0.5 t} = 0.1 * 0.05
  EXPECT_NEAR(rho(t) - rho.limit(), 0.1 * rho.limit(), 1e-15);
}

TEST(Funnel, BoundsAreMarginsTimesRho) {
  EXPECT_DOUBLE_EQ(kFunnelD.lower(0.0), -0.7125);
  EXPECT_DOUBLE_EQ(kFunnelD.upper(0.0), 1.25);
  EXPECT_NEAR(kFunnelD.upper(1e3), 0.0625, 1e-15);  // steady-state bound on e_d
  EXPECT_NEAR(kFunnelD.lower(1e3), -0.035625, 1e-15);
}

TEST(Funnel, ContainsIsStrict) {
  EXPECT_TRUE(kFunnelD.contains(0.0, 0.0));
  EXPECT_FALSE(kFunnelD.contains(1.25, 0.0));
  EXPECT_FALSE(kFunnelD.contains(-0.7125, 0.0));
  EXPECT_TRUE(kFunnelD.contains(1.2499, 0.0));
  EXPECT_FALSE(kFunnelD.contains(std::nan(""), 0.0));
}

TEST(Funnel, AtGivesBothBoundsOfOneInstant) {
  // 0.95 e^-1 + 0.05 = 0.39948546911287 (HandComputedValue) times Ml = 0.7125 and Mu = 1.25.
  const platoon::FunnelBounds b = kFunnelD.at(2.0);
  EXPECT_NEAR(b.lower, -0.7125 * 0.39948546911287, 1e-13);
  EXPECT_NEAR(b.upper, 1.25 * 0.39948546911287, 1e-13);
  for (double t : {0.0, 0.5, 2.0, 7.0, 1e3}) {
    EXPECT_EQ(kFunnelD.at(t).lower, kFunnelD.lower(t)) << "t = " << t;
    EXPECT_EQ(kFunnelD.at(t).upper, kFunnelD.upper(t)) << "t = " << t;
  }
  EXPECT_TRUE(b.contains(0.0));
  EXPECT_FALSE(b.contains(b.upper));
  EXPECT_FALSE(b.contains(b.lower));
  EXPECT_FALSE(b.contains(std::nan("")));
}
