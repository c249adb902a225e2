// The paper's error dynamics (eq. error_dynamics), with gamma = phi_i - phi_{i-1}:
//   de_d/dt    = -v_i cos(beta) + v_{i-1} cos(gamma + beta)
//   de_beta/dt = -omega_i + v_i sin(beta) / d - v_{i-1} sin(gamma + beta) / d
// checked against central finite differences of the simulated kinematics. This pins down the sign
// of beta (positive to the left) and of gamma used everywhere else.
#include <random>

#include "platoon/kinematics/unicycle.hpp"
#include "test_helpers.hpp"

using namespace platoon;

TEST(ErrorDynamics, MatchFiniteDifferencesOfTheKinematics) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double h = 1e-5;
  for (int trial = 0; trial < 200; ++trial) {
    const Pose2 pred{u(rng), u(rng), kPi * u(rng)};
    const RangeBearing rb{1.2 + u(rng), 0.7 * u(rng)};
    const double gamma0 = 0.8 * u(rng);
    const Pose2 self = poseBehind(pred, rb, gamma0);
    const Command ci{0.5 * u(rng), u(rng)};  // follower i
    const Command cp{0.5 * u(rng), u(rng)};  // predecessor i-1

    auto at = [&](double dt) { return rangeBearing(integrateUnicycle(self, ci, dt), integrateUnicycle(pred, cp, dt)); };
    const RangeBearing plus = at(h), minus = at(-h);
    const double dd_fd = (plus.range - minus.range) / (2 * h);
    const double db_fd = wrapAngle(plus.bearing - minus.bearing) / (2 * h);

    const double d = rb.range, beta = rb.bearing, gamma = wrapAngle(self.phi - pred.phi);
    const double dd = -ci.v * std::cos(beta) + cp.v * std::cos(gamma + beta);
    const double db = -ci.omega + ci.v * std::sin(beta) / d - cp.v * std::sin(gamma + beta) / d;
    EXPECT_NEAR(dd, dd_fd, 1e-7) << "trial " << trial;
    EXPECT_NEAR(db, db_fd, 1e-7) << "trial " << trial;
  }
}
