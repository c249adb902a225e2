#include "platoon/io/scenario.hpp"

#include <fstream>

#include "platoon/core/config_error.hpp"
#include "test_helpers.hpp"

using namespace platoon;

namespace {

const std::string kPaper = std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml";

// A small valid scenario; tests append or override keys.
const char* kMinimal = R"(
followers: 2
leader:
  segments:
    - {type: straight, duration_s: 5, v: 0.2}
)";

// Parses and returns the error message ("" if it parsed).
std::string errorOf(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    parseScenario(yaml, "test.yaml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Scenario, PaperFileHoldsThePaperParameters) {
  const Scenario sc = loadScenario(kPaper);
  const PpcSpec& p = sc.sim.spec;
  EXPECT_EQ(sc.sim.followers, 7u);
  EXPECT_DOUBLE_EQ(p.d_des, 0.75);
  EXPECT_DOUBLE_EQ(p.d_col, 0.0375);
  EXPECT_DOUBLE_EQ(p.d_con, 2.0);
  EXPECT_NEAR(p.beta_con, deg2rad(45), 1e-15);
  EXPECT_DOUBLE_EQ(p.rho_inf_d, 0.0625);
  EXPECT_NEAR(p.rho_inf_beta, deg2rad(1.15), 1e-15);
  EXPECT_DOUBLE_EQ(p.l_d, 0.5);
  EXPECT_DOUBLE_EQ(p.l_beta, 0.5);
  EXPECT_DOUBLE_EQ(sc.camera.range_m, 2.0);
  // From the image borders of the 640 px, px = 320, u0 = 320 camera: 89.99993 deg.
  EXPECT_NEAR(sc.camera.aov_rad, std::atan(320.5 / 320.0) + std::atan(319.5 / 320.0), 1e-15);
  EXPECT_DOUBLE_EQ(sc.sim.control_rate_hz, 30.0);
  EXPECT_GE(sc.sim.duration_s, 60.0);
}

TEST(Scenario, DefaultsAreThePaperValues) {
  const Scenario sc = parseScenario(kMinimal, "min.yaml");
  const PpcSpec defaults;
  EXPECT_DOUBLE_EQ(sc.sim.spec.d_des, defaults.d_des);
  EXPECT_EQ(sc.sim.initial.size(), 2u);
  EXPECT_DOUBLE_EQ(sc.sim.initial[1].d, defaults.d_des);
  EXPECT_DOUBLE_EQ(sc.sim.gains.bearing_step_period_s, 1.0 / 30.0);
}

TEST(Scenario, ResolvedCopyParsesBackToTheSameValues) {
  const Scenario a = loadScenario(kPaper, {"sensor_noise.range_sigma_m=0.003", "initial.beta_deg=2"});
  const Scenario b = parseScenario(toYaml(a), "copy.yaml");
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.sim.followers, a.sim.followers);
  EXPECT_EQ(b.seed, a.seed);
  EXPECT_DOUBLE_EQ(b.sim.gains.k_d, a.sim.gains.k_d);
  EXPECT_DOUBLE_EQ(b.sim.gains.bearing_step_period_s, a.sim.gains.bearing_step_period_s);
  EXPECT_NEAR(b.sim.spec.beta_con, a.sim.spec.beta_con, 1e-15);
  EXPECT_NEAR(b.sim.spec.rho_inf_beta, a.sim.spec.rho_inf_beta, 1e-15);
  EXPECT_DOUBLE_EQ(b.sensor_noise.range_sigma_m, 0.003);
  ASSERT_EQ(b.sim.initial.size(), a.sim.initial.size());
  for (std::size_t i = 0; i < a.sim.initial.size(); ++i) {
    EXPECT_DOUBLE_EQ(b.sim.initial[i].d, a.sim.initial[i].d);
    EXPECT_NEAR(b.sim.initial[i].beta, deg2rad(2), 1e-15);
    EXPECT_NEAR(b.sim.initial[i].gamma, a.sim.initial[i].gamma, 1e-15);
  }
  ASSERT_EQ(b.leader.segments.size(), a.leader.segments.size());
  for (std::size_t i = 0; i < a.leader.segments.size(); ++i) {
    EXPECT_EQ(b.leader.segments[i].type, a.leader.segments[i].type);
    EXPECT_DOUBLE_EQ(b.leader.segments[i].duration_s, a.leader.segments[i].duration_s);
    EXPECT_DOUBLE_EQ(b.leader.segments[i].omega, a.leader.segments[i].omega);
  }
}

TEST(Scenario, OverridesReachNestedKeysAndListEntries) {
  const Scenario sc = loadScenario(kPaper, {"k_d=0.4", "leader.segments.1.v=0.2", "followers=3", "camera.range_m=2.5"});
  EXPECT_DOUBLE_EQ(sc.sim.gains.k_d, 0.4);
  EXPECT_DOUBLE_EQ(sc.leader.segments[1].v, 0.2);
  EXPECT_EQ(sc.sim.followers, 3u);
  EXPECT_EQ(sc.sim.initial.size(), 3u);  // a longer list is cut to the followers
  EXPECT_DOUBLE_EQ(sc.camera.range_m, 2.5);
}

TEST(Scenario, ErrorsNameTheFileAndTheKey) {
  struct Case {
    std::vector<std::string> overrides;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {{"d_des=2.5"}, "test.yaml: d_con: must be > d_des"},
      {{"d_des=0.01"}, "test.yaml: d_des: must be > d_col"},
      {{"beta_con_deg=50"}, "test.yaml: beta_con_deg: must be <= camera.aov_deg / 2 = 45"},
      {{"d_con=2.5"}, "test.yaml: d_con: must be <= camera.range_m = 2"},
      {{"k_d=-0.1"}, "test.yaml: k_d: must be > 0"},
      {{"k_beta=0"}, "test.yaml: k_beta: must be > 0"},
      {{"l_beta=-1"}, "test.yaml: l_beta: must be > 0"},
      {{"rho_inf_beta_deg=50"}, "test.yaml: rho_inf_beta_deg: must be in (0, beta_con)"},
      {{"initial.d=[0.7, 2.2]"}, "test.yaml: initial.d[1]: follower 2 starts at d = 2.2 m"},
      {{"initial.d=0.02"}, "Assumption A1"},
      {{"initial.beta_deg=[0, -46]"}, "test.yaml: initial.beta_deg[1]: follower 2 starts at beta = -46 deg"},
      {{"initial.d=[0.7]"}, "test.yaml: initial.d: has 1 entries but there are 2 followers"},
      {{"kd=0.3"}, "test.yaml: kd: unknown key"},
      {{"camera.fov_deg=90"}, "test.yaml: camera.fov_deg: unknown key"},
      {{"k_d=fast"}, "test.yaml: k_d: expected a number"},
      {{"followers=2.5"}, "test.yaml: followers: expected a whole number"},
      {{"followers=0"}, "test.yaml: followers: must be in 1..1000"},
      {{"sensor=lidar"}, "test.yaml: sensor: unknown sensor 'lidar'"},
      {{"leader.segments.0.type=zigzag"}, "test.yaml: leader.segments[0].type: expected straight, turn or s_curve"},
      {{"leader.segments.0.duration_s=0"}, "test.yaml: leader.segments[0].duration_s: must be > 0"},
      {{"leader.segments.3.v=1"}, "test.yaml: leader.segments.3.v: list index 3 out of range"},
      {{"bearing_step_limit=maybe"}, "test.yaml: bearing_step_limit: expected true or false"},
      {{"steady_state_from_s=100"}, "test.yaml: steady_state_from_s: must be < duration_s"},
      {{"no-equals-sign"}, "test.yaml: --set: expected key=value"},
  };
  for (const Case& c : cases) {
    const std::string msg = errorOf(kMinimal, c.overrides);
    EXPECT_NE(msg.find(c.expected), std::string::npos) << "override " << c.overrides[0] << " gave: '" << msg << "'";
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

TEST(Scenario, MalformedYamlAndMissingParts) {
  EXPECT_NE(errorOf("followers: [1, 2\n").find("test.yaml: YAML syntax error at line"), std::string::npos);
  EXPECT_NE(errorOf("followers: 3\n").find("test.yaml: leader.segments: required"), std::string::npos);
  EXPECT_NE(errorOf("- a\n- b\n").find("expected a map"), std::string::npos);
  EXPECT_NE(errorOf(std::string(kMinimal) + "k_d: 0.3\nk_d: 0.4\n").find("test.yaml: k_d: duplicate key"),
            std::string::npos);
  try {
    loadScenario("/nonexistent/dir/s.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/dir/s.yaml: cannot open scenario file");
  }
}

TEST(Scenario, TrackerKeysParseValidateAndRoundTrip) {
  const Scenario a = parseScenario(std::string(kMinimal) +
                                       "tracker: {response: 2.2, refine_corners: false, min_range_m: 0.3, "
                                       "min_contrast: 12, max_candidates: 4}\n",
                                   "test.yaml");
  EXPECT_EQ(a.tracker.response, "2.2");
  EXPECT_FALSE(a.tracker.refine_corners);
  EXPECT_DOUBLE_EQ(a.tracker.min_range_m, 0.3);
  EXPECT_DOUBLE_EQ(a.tracker.min_contrast, 12.0);
  EXPECT_EQ(a.tracker.max_candidates, 4);
  const Scenario b = parseScenario(toYaml(a), "copy.yaml");
  EXPECT_EQ(b.tracker.response, "2.2");
  EXPECT_FALSE(b.tracker.refine_corners);
  EXPECT_DOUBLE_EQ(b.tracker.min_range_m, 0.3);
  EXPECT_DOUBLE_EQ(b.tracker.min_contrast, 12.0);
  EXPECT_EQ(b.tracker.max_candidates, 4);
  EXPECT_EQ(loadScenario(kPaper).tracker.response, "srgb");
  for (const auto& [yaml, key] : std::vector<std::pair<std::string, std::string>>{
           {"tracker: {response: 0}", "tracker.response"},
           {"tracker: {response: gamma}", "tracker.response"},
           {"tracker: {refine_corners: maybe}", "tracker.refine_corners"},
           {"tracker: {min_range_m: 0.01}", "tracker.min_range_m"},
           {"tracker: {min_contrast: 0}", "tracker.min_contrast"},
           {"tracker: {max_candidates: 0}", "tracker.max_candidates"}}) {
    EXPECT_NE(errorOf(std::string(kMinimal) + yaml + "\n").find("test.yaml: " + key + ":"), std::string::npos) << yaml;
  }
}
