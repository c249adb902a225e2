// The closed loop on the shipped scenarios, judged on the true states.
#include "platoon/sim/platoon_simulation.hpp"

#include <algorithm>
#include <cmath>

#include "platoon/core/config_error.hpp"
#include "platoon/io/formats/scenario.hpp"
#include "platoon/kinematics/unicycle.hpp"
#include "platoon/sim/ideal_sensor.hpp"
#include "platoon/sim/run_metrics.hpp"
#include "test_helpers.hpp"

using namespace platoon;

namespace {

RunMetrics run(const Scenario& sc) {
  PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc),
                        std::make_shared<IdealSensor>(sc.camera, sc.sensor_noise, sc.seed));
  RunMetricsAccumulator acc(sim.controller(), sc.sim.followers, defaultSteadyStateStart(sim.controller()));
  const PpcSpec& p = sc.sim.spec;
  while (!sim.done()) {
    const PlatoonStep& s = sim.step();
    for (const FollowerStep& f : s.followers) {  // the constraints at every step, directly
      EXPECT_GT(f.truth.range, p.d_col);
      EXPECT_LT(f.truth.range, p.d_con);
      EXPECT_LT(std::abs(f.truth.bearing), p.beta_con);
    }
    acc.add(s);
  }
  return acc.metrics();
}

std::string scenarioPath(const std::string& name) { return std::string(PLATOON_DATA_DIR) + "/scenarios/" + name; }

}  // namespace

TEST(PaperScenario, ShippedGainsKeepEveryGuarantee) {
  const Scenario sc = loadScenario(scenarioPath("paper.yaml"));
  ASSERT_EQ(sc.sim.followers, 7u);
  ASSERT_GE(sc.sim.duration_s, 60.0);
  const RunMetrics m = run(sc);
  EXPECT_EQ(m.funnel_violations, 0u);
  EXPECT_EQ(m.collisions, 0u);
  EXPECT_EQ(m.connectivity_breaks, 0u);
  EXPECT_EQ(m.nan_commands, 0u);
  EXPECT_EQ(m.frames_marker_lost, 0u);
  // After the transient the errors stay well within the paper's steady-state specification (0.0625 m,
  // 1.15 deg). The bounds guard the measured figures, docs/paper.md "Gains": 0.0256 m and
  // 0.256 deg (measured 0.025593 m, 0.256239 deg), so an error twice as large fails.
  EXPECT_LE(m.steady_state_max_abs_e_d_m, 0.045);
  EXPECT_LE(m.steady_state_max_abs_e_beta_rad, deg2rad(0.45));
  EXPECT_GT(m.steady_state_from_s, 10.0);
  // docs/paper.md's other figures of this run: |beta| within 8.4 deg (measured 8.378 deg, the constraint
  // is 45 deg) and a peak |omega| of 0.089 rad/s (measured 0.08863; chattering would multiply it).
  EXPECT_LE(m.max_abs_bearing_rad, deg2rad(15.0));
  EXPECT_LE(m.max_abs_omega, 0.16);
}

TEST(PaperScenario, PaperGainsCannotFollowARealisticLeader) {
  // The finding behind paper-gains.yaml: with k_d = 0.005 a follower's speed is capped at
  // k_d eps_d(clamped xi) ~ 0.07 m/s, far below the leader's 0.3 m/s, so the platoon breaks up.
  const Scenario sc = loadScenario(scenarioPath("paper-gains.yaml"));
  EXPECT_DOUBLE_EQ(sc.sim.gains.k_d, 0.005);
  EXPECT_DOUBLE_EQ(sc.sim.gains.k_beta, 0.001);
  PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), std::make_shared<IdealSensor>(sc.camera));
  RunMetricsAccumulator acc(sim.controller(), sc.sim.followers, 12.0);
  while (!sim.done()) acc.add(sim.step());
  const RunMetrics& m = acc.metrics();
  EXPECT_GT(m.funnel_violations, 0u);
  EXPECT_GT(m.connectivity_breaks, 0u);
  EXPECT_LT(m.max_abs_v, 0.1);
  EXPECT_EQ(m.nan_commands, 0u);
}

TEST(ClosedLoop, BearingSignEndToEnd) {
  // Leader parked 0.75 m ahead and 20 deg to the LEFT: beta > 0, omega > 0, the follower turns
  // left (phi grows) and the bearing shrinks inside its funnel.
  Scenario sc = loadScenario(scenarioPath("paper.yaml"), {"followers=1", "duration_s=8"});
  sc.leader.segments = {{SegmentType::straight, 8.0, 0.0, 0.0}};
  sc.sim.initial = {RelativeState{0.75, deg2rad(20), 0.0}};
  PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), std::make_shared<IdealSensor>(sc.camera));
  const PlatoonStep& first = sim.step();
  EXPECT_GT(first.followers[0].measured.bearing, 0.0);
  EXPECT_GT(first.followers[0].command.omega, 0.0);
  const double phi0 = first.followers[0].pose.phi;
  while (!sim.done()) sim.step();
  const Pose2 end = sim.poses()[1];
  EXPECT_GT(end.phi, phi0 + deg2rad(10));
  const double beta_end = rangeBearing(end, sim.poses()[0]).bearing;
  EXPECT_GT(beta_end, 0.0);  // approached from the left, no overshoot
  EXPECT_LT(beta_end, sim.controller().funnelBeta().upper(8.0));
}

TEST(ClosedLoop, PredecessorOutOfViewStopsTheFollower) {
  // A predecessor beyond the camera range is never seen: the follower must stay put, finite.
  Scenario sc = loadScenario(scenarioPath("paper.yaml"), {"followers=1", "duration_s=2"});
  sc.sim.initial = {RelativeState{2.5, 0.0, 0.0}};
  PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), std::make_shared<IdealSensor>(sc.camera));
  const Pose2 start = sim.poses()[1];
  while (!sim.done()) {
    const FollowerStep& f = sim.step().followers[0];
    EXPECT_FALSE(f.measured.visible);
    EXPECT_EQ(f.mode, FollowerMode::lost_stop);
  }
  EXPECT_POSE_NEAR(sim.poses()[1], start, 0.0);
}

TEST(ClosedLoop, FollowersMoveContinuouslyOnArcsBetweenSamples) {
  // Every step of the paper run: each follower ends its period on the arc of its command from where
  // it started, as integrateUnicycle (heading from phi) has it, with the loop's carried heading.
  Scenario sc = loadScenario(scenarioPath("paper.yaml"), {"followers=2"});
  PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), std::make_shared<IdealSensor>(sc.camera));
  while (!sim.done()) {
    const PlatoonStep s = sim.step();
    for (std::size_t i = 1; i <= 2; ++i)
      EXPECT_POSE_NEAR(sim.poses()[i],
                       integrateUnicycle(s.followers[i - 1].pose, s.followers[i - 1].command, sim.period()), 1e-13);
  }
}

TEST(ClosedLoop, TheLeaderFollowsItsManeuverInMidpointSubSteps) {
  // The paper maneuver (90 s, cruises, turns and an S-curve): the leader where 10 midpoint sub-steps
  // of at() per period, each from phi's own heading, put it, though the loop moves it in one arc where
  // the command is constant and steps the midpoints' trigonometry.
  Scenario sc = loadScenario(scenarioPath("paper.yaml"), {"followers=1"});
  const LeaderManeuver maneuver = makeLeaderManeuver(sc);
  PlatoonSimulation sim(sc.sim, maneuver, std::make_shared<IdealSensor>(sc.camera));
  Pose2 leader = sim.poses()[0];
  double worst = 0.0;
  while (!sim.done()) {
    const double t = sim.step().t, h = sim.period() / 10;
    for (int j = 0; j < 10; ++j) leader = integrateUnicycle(leader, maneuver.at(t + (j + 0.5) * h), h);
    worst = std::max({worst, std::abs(sim.poses()[0].x - leader.x), std::abs(sim.poses()[0].y - leader.y),
                      std::abs(wrapAngle(sim.poses()[0].phi - leader.phi))});
  }
  // Rounding only: 3.9e-12 m after 27 000 sub-steps; integrating one period with a wrong command
  // would move it by some 1e-5 m or more.
  EXPECT_LT(worst, 1e-10);
  EXPECT_GT(std::hypot(leader.x, leader.y), 20.0);  // it went somewhere: 0.3 m/s for most of 90 s
}

TEST(SimulationConfig, RejectsMismatchedInitialStates) {
  SimulationConfig c;
  c.followers = 3;
  c.initial.resize(2);
  EXPECT_THROW(PlatoonSimulation(c, LeaderManeuver({}, 1.0), std::make_shared<IdealSensor>(FieldOfView{})),
               ConfigError);
}

TEST(Ownership, SimulationSensorAndMetricsControllerMayBeTemporaries) {
  // The simulation shares its sensor and the accumulator copies its controller, so both may be
  // built from temporaries (a stored reference to either would be a use after free under ASan).
  const Scenario sc = loadScenario(scenarioPath("paper.yaml"), {"followers=2", "duration_s=2"});
  PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), std::make_shared<IdealSensor>(sc.camera));
  RunMetricsAccumulator from_temporary(PpcController(sc.sim.spec, sc.sim.gains), 2, 1.0);
  RunMetricsAccumulator from_sim(sim.controller(), 2, 1.0);
  while (!sim.done()) {
    const PlatoonStep& s = sim.step();
    EXPECT_TRUE(s.followers[0].measured.visible);
    from_temporary.add(s);
    from_sim.add(s);
  }
  const RunMetrics a = from_temporary.metrics(), b = from_sim.metrics();
  EXPECT_EQ(a.funnel_violations, b.funnel_violations);
  EXPECT_GT(a.steady_state_max_abs_e_d_m, 0.0);
  EXPECT_EQ(a.steady_state_max_abs_e_d_m, b.steady_state_max_abs_e_d_m);
  EXPECT_EQ(a.steady_state_max_abs_e_beta_rad, b.steady_state_max_abs_e_beta_rad);
  EXPECT_THROW(PlatoonSimulation(sc.sim, makeLeaderManeuver(sc), std::shared_ptr<Sensor>()), std::invalid_argument);
  EXPECT_THROW(PlatoonSimulation(sc.sim, makeLeaderManeuver(sc), std::unique_ptr<FollowerFleet>()),
               std::invalid_argument);
}
