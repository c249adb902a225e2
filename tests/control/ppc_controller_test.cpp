// The PPC law of one follower (paper eqs. ksid-epsilon_beta):
//   xi = e / rho,  eps = ln((1 + xi/Ml) / (1 - xi/Mu)),  r = (1/Ml + 1/Mu) / ((1 + xi/Ml)(1 - xi/Mu))
//   v = k_d eps_d,  omega = k_beta r_beta eps_beta / rho_beta
// Expected values below were computed by hand (independently of this code) for the paper's
// constraints with k_d = 0.3, k_beta = 0.0015.
#include "platoon/control/ppc_controller.hpp"

#include <random>

#include "platoon/core/config_error.hpp"
#include "test_helpers.hpp"

using namespace platoon;

namespace {

PpcGains paperScenarioGains() {
  PpcGains g;
  g.k_d = 0.3;
  g.k_beta = 0.0015;
  return g;
}

const PpcController kPpc(PpcSpec{}, paperScenarioGains());
constexpr double kMl = 0.7125, kMu = 1.25, kMb = kPi / 4;

}  // namespace

TEST(TransformedError, ZeroAtZero) { EXPECT_EQ(transformedError(0.0, kMl, kMu), 0.0); }

TEST(TransformedError, DerivativeAtZeroIsSumOfInverseMargins) {
  EXPECT_DOUBLE_EQ(transformedErrorDerivative(0.0, kMl, kMu), 1.0 / kMl + 1.0 / kMu);
}

TEST(TransformedError, HandComputedValue) { EXPECT_NEAR(transformedError(0.25, kMl, kMu), 0.523897705333343, 1e-14); }

TEST(TransformedError, DerivativeMatchesFiniteDifference) {
  const double h = 1e-7;
  for (double xi : {-0.6, -0.2, 0.0, 0.4, 1.1}) {
    const double fd = (transformedError(xi + h, kMl, kMu) - transformedError(xi - h, kMl, kMu)) / (2 * h);
    EXPECT_NEAR(transformedErrorDerivative(xi, kMl, kMu), fd, 1e-6 * std::abs(fd)) << "xi = " << xi;
  }
}

TEST(TransformedError, OddWhenMarginsAreEqual) {
  // Exactly: a negative error is computed as the positive one of the swapped margins.
  for (double xi : {1e-9, 0.01, 0.1234567, 0.3, 0.5, 0.7, 0.78}) {
    EXPECT_EQ(transformedError(-xi, kMb, kMb), -transformedError(xi, kMb, kMb)) << xi;
    EXPECT_DOUBLE_EQ(transformedErrorDerivative(-xi, kMb, kMb), transformedErrorDerivative(xi, kMb, kMb));
  }
}

TEST(PpcController, CommandsAtTimeZero) {
  // d = 1 m, beta = 5 deg, t = 0: rho = 1, xi = e.
  const PpcOutput out = kPpc.compute(1.0, deg2rad(5.0), 0.0);
  EXPECT_EQ(out.status, ControlStatus::ok);
  EXPECT_DOUBLE_EQ(out.e_d, 0.25);
  EXPECT_NEAR(out.eps_d, 0.523897705333343, 1e-14);
  EXPECT_NEAR(out.command.v, 0.157169311600003, 1e-14);
  EXPECT_NEAR(out.eps_beta, 0.22314355131421, 1e-13);  // ln(1.25)
  EXPECT_NEAR(out.r_beta, 2.5783100780887, 1e-12);
  EXPECT_NEAR(out.command.omega, 0.000862999900820897, 1e-15);
}

TEST(PpcController, CommandsLaterInTheFunnel) {
  // t = 2 s: rho_beta = 0.384033633230394, rho_d = 0.39948546911287.
  const PpcOutput a = kPpc.compute(0.75, deg2rad(5.0), 2.0);
  EXPECT_NEAR(a.rho_beta, 0.384033633230394, 1e-14);
  EXPECT_NEAR(a.xi_beta, 0.22723651016098, 1e-13);
  EXPECT_NEAR(a.command.omega, 0.00646590189585092, 1e-15);
  EXPECT_NEAR(a.command.v, 0.0, 1e-16);  // e_d = 0

  const PpcOutput b = kPpc.compute(0.65, 0.0, 2.0);  // e_d = -0.1: too close, back off
  EXPECT_NEAR(b.command.v, -0.184609800891131, 1e-13);
  EXPECT_EQ(b.command.omega, 0.0);
}

TEST(PpcController, SignsFollowTheConventions) {
  // Too far -> forward; predecessor to the left (beta > 0) -> turn left (omega > 0).
  EXPECT_GT(kPpc.compute(1.0, 0.0, 0.0).command.v, 0.0);
  EXPECT_LT(kPpc.compute(0.5, 0.0, 0.0).command.v, 0.0);
  EXPECT_GT(kPpc.compute(0.75, 0.1, 0.0).command.omega, 0.0);
  EXPECT_LT(kPpc.compute(0.75, -0.1, 0.0).command.omega, 0.0);
}

TEST(PpcController, OmegaIsOddInBeta) {
  for (double t : {0.0, 1.0, 5.0, 30.0}) {
    for (double beta : {0.001, 0.01, 0.1, 0.5}) {
      const double pos = kPpc.compute(0.8, beta, t).command.omega;
      const double neg = kPpc.compute(0.8, -beta, t).command.omega;
      EXPECT_DOUBLE_EQ(neg, -pos) << "t = " << t << ", beta = " << beta;
    }
  }
}

TEST(PpcController, AtTheFunnelEdgeOutputIsFiniteFlaggedAndPushesBack) {
  const double t = 3.0;
  const Funnel& fd = kPpc.funnelD();
  const Funnel& fb = kPpc.funnelBeta();
  const double d_des = kPpc.spec().d_des;

  // Exactly on the edges at t = 0 (rho = 1): d = d_con, d = d_col, beta = beta_con.
  const PpcSpec& spec = kPpc.spec();
  const PpcOutput at_con = kPpc.compute(spec.d_con, 0.0, 0.0);
  EXPECT_EQ(at_con.status, ControlStatus::outside_funnel_d);
  EXPECT_FINITE(at_con.command.v);
  EXPECT_GT(at_con.command.v, 0.0);
  const PpcOutput at_col = kPpc.compute(spec.d_col, 0.0, 0.0);
  EXPECT_EQ(at_col.status, ControlStatus::outside_funnel_d);
  EXPECT_FINITE(at_col.command.v);
  EXPECT_LT(at_col.command.v, 0.0);
  const PpcOutput at_con_beta = kPpc.compute(d_des, -spec.beta_con, 0.0);
  EXPECT_EQ(at_con_beta.status, ControlStatus::outside_funnel_beta);
  EXPECT_FINITE(at_con_beta.command.omega);
  EXPECT_LT(at_con_beta.command.omega, 0.0);

  // On and beyond the edges later in the funnel.
  const PpcOutput up = kPpc.compute(d_des + 1.0001 * fd.upper(t), 0.0, t);
  EXPECT_EQ(up.status, ControlStatus::outside_funnel_d);
  EXPECT_FINITE(up.command.v);
  EXPECT_GT(up.command.v, 0.0);

  const PpcOutput far = kPpc.compute(d_des + 3.0 * fd.upper(t), 0.0, t);  // well beyond it
  EXPECT_EQ(far.status, ControlStatus::outside_funnel_d);
  EXPECT_FINITE(far.command.v);
  EXPECT_DOUBLE_EQ(far.command.v, up.command.v);  // clamped to the same xi

  const PpcOutput low = kPpc.compute(d_des + 2.0 * fd.lower(t), 0.0, t);
  EXPECT_EQ(low.status, ControlStatus::outside_funnel_d);
  EXPECT_FINITE(low.command.v);
  EXPECT_LT(low.command.v, 0.0);

  const PpcOutput left = kPpc.compute(d_des, 1.0001 * fb.upper(t), t);
  EXPECT_EQ(left.status, ControlStatus::outside_funnel_beta);
  EXPECT_FINITE(left.command.omega);
  EXPECT_GT(left.command.omega, 0.0);

  const PpcOutput right = kPpc.compute(d_des, -5.0 * fb.upper(t), t);
  EXPECT_EQ(right.status, ControlStatus::outside_funnel_beta);
  EXPECT_LT(right.command.omega, 0.0);

  const PpcOutput both = kPpc.compute(d_des + 2.0 * fd.upper(t), 2.0 * fb.upper(t), t);
  EXPECT_EQ(both.status, ControlStatus::outside_funnel_both);
}

TEST(PpcController, JustInsideTheEdgeIsOk) {
  const double t = 3.0;
  const PpcOutput out = kPpc.compute(0.75 + 0.999 * kPpc.funnelD().upper(t), 0.0, t);
  EXPECT_EQ(out.status, ControlStatus::ok);
  EXPECT_GT(out.eps_d, 3.0);
}

TEST(PpcController, InvalidMeasurementGivesZeroCommand) {
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  for (auto [d, beta, t] : {std::tuple{nan, 0.0, 0.0},
                            {0.8, nan, 0.0},
                            {inf, 0.0, 0.0},
                            {0.8, -inf, 0.0},
                            {0.0, 0.0, 0.0},
                            {-1.0, 0.0, 0.0},
                            {0.8, 0.0, nan}}) {
    const PpcOutput out = kPpc.compute(d, beta, t);
    EXPECT_EQ(out.status, ControlStatus::invalid_measurement);
    EXPECT_EQ(out.command.v, 0.0);
    EXPECT_EQ(out.command.omega, 0.0);
  }
}

TEST(PpcController, PerformanceAtIsBothRhoAtOneTime) {
  const PerformanceAt at = kPpc.performanceAt(2.0);
  EXPECT_EQ(at.t, 2.0);
  EXPECT_NEAR(at.rho_d, 0.39948546911287, 1e-13);  // 0.95 e^-1 + 0.05
  // rho_inf_beta / beta_con = 1.15 / 45: (1 - 1.15/45) e^-1 + 1.15/45
  EXPECT_NEAR(at.rho_beta, (1.0 - 1.15 / 45.0) * std::exp(-1.0) + 1.15 / 45.0, 1e-15);
}

TEST(PpcController, ComputeWithPerformanceAtIsComputeAtThatTime) {
  PpcGains g = paperScenarioGains();
  g.bearing_step_period_s = 1.0 / 30.0;
  const PpcController guarded(PpcSpec{}, g);
  for (double t : {0.0, 1.3, 30.0})
    for (auto [d, beta] : {std::pair{0.9, 0.1}, {0.75, 0.0195}, {1.9, -0.7}, {0.0, 0.0}}) {
      const PpcOutput a = guarded.compute(d, beta, t);
      const PpcOutput b = guarded.compute(d, beta, guarded.performanceAt(t), g.bearing_step_period_s);
      EXPECT_EQ(a.status, b.status);
      EXPECT_EQ(a.omega_step_limited, b.omega_step_limited);
      EXPECT_EQ(a.rho_d, b.rho_d);
      EXPECT_EQ(a.rho_beta, b.rho_beta);
      EXPECT_EQ(a.command.v, b.command.v);
      EXPECT_EQ(a.command.omega, b.command.omega);
    }
  const PerformanceAt never{std::nan(""), 1.0, 1.0};
  EXPECT_EQ(kPpc.compute(0.8, 0.0, never, 0.0).status, ControlStatus::invalid_measurement);
}

TEST(PpcController, SaturationLimitsAndFlags) {
  PpcGains g = paperScenarioGains();
  g.v_max = 0.1;
  g.omega_max = 0.2;
  const PpcController c(PpcSpec{}, g);
  const PpcOutput out = c.compute(1.9, -0.7, 5.0);  // far outside both funnels
  EXPECT_DOUBLE_EQ(out.command.v, 0.1);
  EXPECT_DOUBLE_EQ(out.command.omega, -0.2);
  EXPECT_TRUE(out.v_saturated);
  EXPECT_TRUE(out.omega_saturated);
  const PpcOutput calm = c.compute(0.76, 0.001, 0.0);
  EXPECT_FALSE(calm.v_saturated);
  EXPECT_FALSE(calm.omega_saturated);
}

TEST(PpcController, SampledDataGuardCapsTurnToOneStep) {
  PpcGains g = paperScenarioGains();
  g.bearing_step_period_s = 1.0 / 30.0;
  const PpcController guarded(PpcSpec{}, g);
  const double t = 30.0;  // steady state: the bearing funnel is +-1.15 deg
  const double beta = 0.98 * guarded.funnelBeta().upper(t);
  const PpcOutput near_edge = guarded.compute(0.75, beta, t);
  const PpcOutput raw = kPpc.compute(0.75, beta, t);
  EXPECT_GT(raw.command.omega * g.bearing_step_period_s, beta);  // unguarded: overshoots in one step
  EXPECT_TRUE(near_edge.omega_step_limited);
  EXPECT_NEAR(near_edge.command.omega, beta / g.bearing_step_period_s, 1e-12);

  // In the interior (g_beta T < 1 there) the guard leaves the paper's law untouched.
  const PpcOutput interior = guarded.compute(0.8, 0.2 * beta, t);
  EXPECT_FALSE(interior.omega_step_limited);
  EXPECT_DOUBLE_EQ(interior.command.omega, kPpc.compute(0.8, 0.2 * beta, t).command.omega);
}

TEST(PpcController, NeverNonFiniteOverWideRandomInputs) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> d(-1.0, 50.0), beta(-7.0, 7.0), t(-1.0, 1e6);
  PpcGains g = paperScenarioGains();
  g.bearing_step_period_s = 1.0 / 30.0;
  const PpcController guarded(PpcSpec{}, g);
  for (int i = 0; i < 20000; ++i) {
    for (const PpcController* c : {&kPpc, &guarded}) {
      const PpcOutput out = c->compute(d(rng), beta(rng), t(rng));
      ASSERT_TRUE(std::isfinite(out.command.v) && std::isfinite(out.command.omega));
    }
  }
}

TEST(PpcController, ValidationNamesTheField) {
  auto field_of = [](PpcSpec s, PpcGains g) {
    try {
      PpcController c(s, g);
    } catch (const ConfigError& e) {
      return e.field();
    }
    return std::string("none");
  };
  const PpcSpec spec;
  const PpcGains gains = paperScenarioGains();
  EXPECT_EQ(field_of(spec, gains), "none");
  PpcSpec s = spec;
  s.d_des = 2.5;
  EXPECT_EQ(field_of(s, gains), "d_con");  // d_des beyond d_con
  s = spec;
  s.d_des = 0.03;
  EXPECT_EQ(field_of(s, gains), "d_des");
  s = spec;
  s.beta_con = deg2rad(95);
  EXPECT_EQ(field_of(s, gains), "beta_con");
  s = spec;
  s.rho_inf_d = 2.0;
  EXPECT_EQ(field_of(s, gains), "rho_inf_d");
  PpcGains g = gains;
  g.k_d = -0.1;
  EXPECT_EQ(field_of(spec, g), "k_d");
  g = gains;
  g.k_beta = 0.0;
  EXPECT_EQ(field_of(spec, g), "k_beta");
  g = gains;
  g.omega_max = -1.0;
  EXPECT_EQ(field_of(spec, g), "omega_max");
}
