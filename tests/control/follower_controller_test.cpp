#include "platoon/control/follower_controller.hpp"

#include <cmath>
#include <limits>

#include "test_helpers.hpp"

using namespace platoon;

namespace {
PpcGains paperScenarioGains() {  // the defaults are the shipped gains (k_d = 0.3, k_beta = 0.0015)
  return PpcGains{};
}
PpcGains guardedGains() {
  PpcGains g = paperScenarioGains();
  g.bearing_step_period_s = 1.0 / 30.0;
  return g;
}
}  // namespace

TEST(FollowerController, SeenMeasurementGivesThePpcLaw) {
  FollowerController follower(PpcSpec{}, paperScenarioGains(), MarkerLossParams{0.5});
  const FollowerDecision d = follower.decide(Measurement{true, 0.9, 0.1}, 2.0);
  const PpcOutput law = PpcController(PpcSpec{}, paperScenarioGains()).compute(0.9, 0.1, 2.0);
  EXPECT_EQ(d.mode, FollowerMode::tracking);
  EXPECT_EQ(d.ppc.status, law.status);
  EXPECT_DOUBLE_EQ(d.command.v, law.command.v);
  EXPECT_DOUBLE_EQ(d.command.omega, law.command.omega);
  EXPECT_GT(d.command.v, 0.0);  // 0.9 m is farther than d_des: it speeds up
}

TEST(FollowerController, SharedPerformanceAtDecidesAsTheTime) {
  // A platoon step evaluates rho_d(t), rho_beta(t) once for all its followers.
  FollowerController by_time(PpcSpec{}, guardedGains(), MarkerLossParams{0.5});
  FollowerController by_rho(PpcSpec{}, guardedGains(), MarkerLossParams{0.5});
  for (auto [m, t] : {std::pair{Measurement{true, 0.9, 0.1}, 2.0},
                      {Measurement{}, 2.4},
                      {Measurement{}, 2.6},
                      {Measurement{true, 0.75, 0.0195}, 30.0}}) {
    const FollowerDecision a = by_time.decide(m, t);
    const FollowerDecision b = by_rho.decide(m, by_rho.law().performanceAt(t));
    EXPECT_EQ(a.mode, b.mode) << "t = " << t;
    EXPECT_EQ(a.ppc.rho_beta, b.ppc.rho_beta) << "t = " << t;
    EXPECT_EQ(a.command.v, b.command.v) << "t = " << t;
    EXPECT_EQ(a.command.omega, b.command.omega) << "t = " << t;
  }
}

TEST(FollowerController, LostMarkerHoldsThenStops) {
  FollowerController follower(PpcSpec{}, paperScenarioGains(), MarkerLossParams{0.5});
  const Command seen = follower.decide(Measurement{true, 0.9, 0.1}, 2.0).command;
  const FollowerDecision held = follower.decide(Measurement{}, 2.4);
  EXPECT_EQ(held.mode, FollowerMode::lost_hold);
  EXPECT_EQ(held.command.v, seen.v);
  EXPECT_EQ(held.command.omega, seen.omega);
  const FollowerDecision stopped = follower.decide(Measurement{}, 2.6);
  EXPECT_EQ(stopped.mode, FollowerMode::lost_stop);
  EXPECT_EQ(stopped.command.v, 0.0);
  EXPECT_EQ(stopped.command.omega, 0.0);
}

TEST(FollowerController, InvalidMeasurementCountsAsNotSeen) {
  FollowerController follower(PpcSpec{}, paperScenarioGains(), MarkerLossParams{0.0});
  const FollowerDecision d = follower.decide(Measurement{true, std::numeric_limits<double>::quiet_NaN(), 0.0}, 1.0);
  EXPECT_EQ(d.ppc.status, ControlStatus::invalid_measurement);
  EXPECT_EQ(d.mode, FollowerMode::lost_stop);
  EXPECT_EQ(d.command.v, 0.0);
  EXPECT_EQ(d.command.omega, 0.0);
}

TEST(FollowerController, GuardTakesTheGivenPeriod) {
  // A frame interval twice the gains' period halves the cap |omega| <= |beta| / T.
  FollowerController at_rate(PpcSpec{}, guardedGains(), MarkerLossParams{});
  FollowerController slower(PpcSpec{}, guardedGains(), MarkerLossParams{});
  const double t = 30.0;
  const double beta = 0.98 * at_rate.law().funnelBeta().upper(t);
  const FollowerDecision a = at_rate.decide(Measurement{true, 0.75, beta}, t);
  const FollowerDecision b = slower.decide(Measurement{true, 0.75, beta}, t, 2.0 / 30.0);
  ASSERT_TRUE(a.ppc.omega_step_limited);
  ASSERT_TRUE(b.ppc.omega_step_limited);
  EXPECT_NEAR(a.command.omega, beta * 30.0, 1e-12);
  EXPECT_NEAR(b.command.omega, beta * 15.0, 1e-12);
}
