// Seeded property test of the paper's theorem in the sampled loop: random initial states that
// satisfy Assumption A1 and random bounded leader maneuvers keep every follower inside its funnel,
// with finite commands.
//
// Sampling domain, a subset of A1 (docs/paper.md "Where the guarantee holds in a sampled loop"): initial
// d in [0.35, 1.35] m (|e_d(0)| <= 0.6 m), |beta| <= 30 deg, |gamma| <= 30 deg; 1-7 followers; 3-5
// leader segments of 5-20 s, cruise speed 0-0.4 m/s, |omega_0| <= 0.1 rad/s; the shipped gains and
// motor limits of paper.yaml. Closer to the A1 boundary the sampled, saturated loop can fail: the
// funnel shrinks by l T = 1.7 % per step at t = 0, and a follower limited to v_max cannot close a
// gap on a predecessor that is itself catching up at v_max (the paper's remark on input limits).
#include <random>

#include "platoon/io/formats/scenario.hpp"
#include "platoon/sim/ideal_sensor.hpp"
#include "platoon/sim/run_metrics.hpp"
#include "test_helpers.hpp"

using namespace platoon;

namespace {

struct Domain {
  double d_min{0.35};
  double d_max{1.35};
  double beta_max_deg{30.0};
  double gamma_max_deg{30.0};
  double v_max{0.4};
  double omega_max{0.1};
};

Scenario randomScenario(std::mt19937_64& rng, const Domain& dom) {
  Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml");
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };

  sc.sim.followers = 1 + static_cast<std::size_t>(u(rng) * 7.0);
  sc.sim.initial.clear();
  for (std::size_t i = 0; i < sc.sim.followers; ++i)
    sc.sim.initial.push_back(RelativeState{in(dom.d_min, dom.d_max), deg2rad(in(-dom.beta_max_deg, dom.beta_max_deg)),
                                           deg2rad(in(-dom.gamma_max_deg, dom.gamma_max_deg))});
  sc.leader.segments.clear();
  const int n = 3 + static_cast<int>(u(rng) * 3.0);
  double total = 0.0;
  for (int k = 0; k < n; ++k) {
    const SegmentType type = static_cast<SegmentType>(static_cast<int>(u(rng) * 3.0));
    const ManeuverSegment s{type, in(5.0, 20.0), in(0.0, dom.v_max), in(-dom.omega_max, dom.omega_max)};
    total += s.duration_s;
    sc.leader.segments.push_back(s);
  }
  sc.sim.duration_s = std::round(total) + 5.0;
  return sc;
}

}  // namespace

TEST(FunnelProperty, RandomA1StatesAndManeuversKeepTheFunnel) {
  std::mt19937_64 rng(20151001);
  const Domain dom;
  for (int trial = 0; trial < 200; ++trial) {
    const Scenario sc = randomScenario(rng, dom);
    PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), std::make_shared<IdealSensor>(sc.camera));
    RunMetricsAccumulator acc(sim.controller(), sc.sim.followers, defaultSteadyStateStart(sim.controller()));
    while (!sim.done()) acc.add(sim.step());
    const RunMetrics& m = acc.metrics();
    EXPECT_EQ(m.funnel_violations, 0u) << "trial " << trial << " first violation at t = " << m.first_violation_t << "\n"
                                       << toYaml(sc);
    EXPECT_EQ(m.nan_commands, 0u) << "trial " << trial;
    EXPECT_EQ(m.collisions, 0u) << "trial " << trial;
  }
}
