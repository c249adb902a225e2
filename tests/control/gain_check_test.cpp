// Linearized discrete-time loop gains (gain_check.hpp), checked against hand calculation and
// against the simulated response of the bearing loop alone.
#include "platoon/control/gain_check.hpp"

#include "test_helpers.hpp"

using namespace platoon;

TEST(GainCheck, HandComputedForPaperGains) {
  PpcGains g;
  g.k_d = 0.005;
  g.k_beta = 0.001;
  const PpcController c(PpcSpec{}, g);
  const LoopGainReport r = analyzeLoopGains(c, 1.0 / 30.0);
  const double sum_d = 1.0 / 0.7125 + 1.0 / 1.25;
  EXPECT_NEAR(r.distance_gain, 0.005 * sum_d / 0.05, 1e-12);
  const double sum_b = 2.0 / (kPi / 4), rho_b = 1.15 / 45.0;
  EXPECT_NEAR(r.bearing_gain, 0.001 * sum_b * sum_b / (rho_b * rho_b), 1e-9);
  EXPECT_NEAR(r.bearing_gain_per_step, r.bearing_gain / 30.0, 1e-12);
  // k_d eps_d at 90 % of Mu: ln((1 + 1.125/0.7125) / 0.1) = 3.2500
  EXPECT_NEAR(r.max_follow_speed, 0.005 * std::log((1.0 + 1.125 / 0.7125) / 0.1), 1e-12);
  EXPECT_LT(r.max_follow_speed, 0.02);  // the paper's k_d cannot follow a realistic leader
}

TEST(GainCheck, BearingLoopGainPredictsSampledStability) {
  // Pure bearing loop at steady state: beta[k+1] = beta[k] - omega(beta[k]) T. Near zero it
  // contracts by |1 - g T| per step, so it converges iff g T < 2.
  const double T = 1.0 / 30.0, t = 100.0;
  for (double k_beta : {0.0015, 0.005, 0.0075}) {
    PpcGains g;
    g.k_beta = k_beta;
    const PpcController c(PpcSpec{}, g);
    const double gT = analyzeLoopGains(c, T).bearing_gain_per_step;
    double beta = 1e-4;
    for (int k = 0; k < 200; ++k) beta -= c.compute(0.75, beta, t).command.omega * T;
    if (gT < 2.0)
      EXPECT_LT(std::abs(beta), 1e-6) << "k_beta " << k_beta << " gT " << gT;
    else
      EXPECT_GT(std::abs(beta), 1e-4) << "k_beta " << k_beta << " gT " << gT;
  }
}
