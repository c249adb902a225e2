#include "platoon/io/formats/scenario.hpp"

#include <filesystem>
#include <fstream>

#include "platoon/core/config_error.hpp"
#include "temp_dir.hpp"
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

TEST(Scenario, SensorNamesReadBack) {
  EXPECT_EQ(sensorTypeNames(), (std::vector<std::string>{"ideal", "image"}));
  for (const SensorType s : {SensorType::ideal, SensorType::image})
    EXPECT_EQ(parseSensorType(toString(s), "sensor"), s);
  const Scenario sc = parseScenario(
      "sensor: image\nmarker: {type: apriltag, tag_family: 16h5}\n"
      "tracker: {pose_method: ortho_iteration}\nleader: {segments: [{type: straight, duration_s: 1}]}\n",
      "test.yaml");
  EXPECT_EQ(sc.sensor, SensorType::image);
  EXPECT_EQ(sc.marker.tag_family, TagFamily::tag16h5);
  EXPECT_EQ(sc.tracker.pose_method, PoseMethod::ortho_iteration);
  const std::string yaml = toYaml(sc);
  for (const char* written : {"sensor: image", "tag_family: 16h5", "pose_method: ortho_iteration"})
    EXPECT_NE(yaml.find(written), std::string::npos) << written;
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

TEST(Scenario, PaperFileRendersTheRoomWithTheLabRobot) {
  const Scenario sc = loadScenario(kPaper);
  const SceneSpec& s = sc.render.scene;
  EXPECT_EQ(s.type, SceneType::room);
  EXPECT_EQ(sc.render.response.curve.spec(), "srgb");
  EXPECT_EQ(s.lights.size(), 2u);
  EXPECT_DOUBLE_EQ(sc.render.exposure_s, 0.003);
  // Texture paths are relative to the scenario file, resolved to absolute ones that exist.
  EXPECT_EQ(s.walls.texture, std::string(PLATOON_SOURCE_DIR) + "/data/textures/brick.png");
  EXPECT_EQ(s.painting.texture, std::string(PLATOON_SOURCE_DIR) + "/data/textures/painting.png");
  // Each marker on its own mount: the sphere above the reference point, the plate on the rear face.
  EXPECT_DOUBLE_EQ(sc.marker.forward_m, 0.0);
  EXPECT_DOUBLE_EQ(sc.marker.height_m, 0.40);
  const Scenario tag = loadScenario(kPaper, {"marker.type=apriltag"});
  EXPECT_DOUBLE_EQ(tag.marker.forward_m, -0.152);
  EXPECT_LT(tag.marker.forward_m, -0.5 * s.bodies.length_m);  // just behind the rear face
  EXPECT_DOUBLE_EQ(tag.marker.height_m, 0.14);
  // Unset keys keep their documented defaults.
  const Scenario minimal = parseScenario(kMinimal, "test.yaml");
  EXPECT_EQ(minimal.render.scene.type, SceneType::room);
  EXPECT_TRUE(minimal.render.scene.walls.texture.empty());
  EXPECT_DOUBLE_EQ(minimal.render.response.vignetting, 0.25);
  const Scenario linear = parseScenario(kMinimal, "test.yaml", {"render.gamma=linear", "render.scene=void"});
  EXPECT_TRUE(linear.render.response.curve.isLinear());
  EXPECT_EQ(linear.render.scene.type, SceneType::grey_void);
}

TEST(Scenario, RenderKeysSurviveTheResolvedCopy) {
  const Scenario a = loadScenario(kPaper, {"render.gamma=2.2", "render.floor.pattern=image",
                                           "render.floor.texture=../textures/painting.png", "marker.type=apriltag"});
  const Scenario b = parseScenario(toYaml(a), "/tmp/elsewhere/copy.yaml");  // absolute paths: found from anywhere
  const SceneSpec &x = a.render.scene, &y = b.render.scene;
  EXPECT_EQ(y.type, x.type);
  EXPECT_EQ(b.render.response.curve.spec(), "2.2");
  EXPECT_EQ(y.floor.pattern, FloorPattern::image);
  EXPECT_EQ(y.floor.texture, x.floor.texture);
  EXPECT_EQ(y.walls.texture, x.walls.texture);
  ASSERT_EQ(y.lights.size(), x.lights.size());
  EXPECT_DOUBLE_EQ(y.lights[1].intensity, x.lights[1].intensity);
  EXPECT_DOUBLE_EQ(y.painting.offset_m, x.painting.offset_m);
  EXPECT_DOUBLE_EQ(y.bodies.wheel_radius_m, x.bodies.wheel_radius_m);
  EXPECT_DOUBLE_EQ(b.marker.forward_m, a.marker.forward_m);
  EXPECT_DOUBLE_EQ(b.sphere_height_m, a.sphere_height_m);
  EXPECT_DOUBLE_EQ(b.render.exposure_s, a.render.exposure_s);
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
      {{"sensor=lidar"}, "test.yaml: sensor: unknown sensor 'lidar' (available: ideal, image)"},
      {{"sensor=Image"}, "test.yaml: sensor: unknown sensor 'Image' (available: ideal, image)"},
      {{"marker.tag_family=99h1"},
       "test.yaml: marker.tag_family: unknown AprilTag family '99h1' (36h11, 25h9, 16h5, standard41h12)"},
      {{"tracker.pose_method=dlt"},
       "test.yaml: tracker.pose_method: unknown pose method 'dlt' (homography, vvs, ortho_iteration)"},
      {{"leader.segments.0.type=zigzag"}, "test.yaml: leader.segments[0].type: expected straight, turn or s_curve"},
      {{"leader.segments.0.duration_s=0"}, "test.yaml: leader.segments[0].duration_s: must be > 0"},
      {{"leader.segments.3.v=1"}, "test.yaml: leader.segments.3.v: list index 3 out of range"},
      {{"bearing_step_limit=maybe"}, "test.yaml: bearing_step_limit: expected true or false"},
      {{"steady_state_from_s=100"}, "test.yaml: steady_state_from_s: must be < duration_s"},
      {{"no-equals-sign"}, "test.yaml: --set: expected key=value"},
      {{"render.scene=forest"}, "test.yaml: render.scene: expected room or void (got 'forest')"},
      {{"render.exposure_s=-0.001"}, "test.yaml: render.exposure_s: must be in [0, 1 / control_rate_hz]"},
      {{"render.exposure_s=0.1"}, "test.yaml: render.exposure_s: must be in [0, 1 / control_rate_hz]"},
      {{"render.gamma=0"},
       "test.yaml: render.gamma: '0' is not a camera response (srgb, linear, or a gamma in (0, 10))"},
      {{"render.gamma=-2.2"}, "test.yaml: render.gamma: '-2.2' is not a camera response"},
      {{"render.gamma=bright"}, "test.yaml: render.gamma: 'bright' is not a camera response"},
      {{"render.exposure=0"}, "test.yaml: render.exposure: must be > 0"},
      {{"render.vignetting=1"}, "test.yaml: render.vignetting: must be in [0, 1)"},
      {{"render.walls.texture=no-such.png"}, "test.yaml: render.walls.texture: cannot read texture"},
      {{"render.painting.texture=no-such.png"}, "test.yaml: render.painting.texture: cannot read texture"},
      {{"render.floor.pattern=image"}, "test.yaml: render.floor.texture: required for render.floor.pattern: image"},
      {{"render.floor.pattern=stripes"}, "test.yaml: render.floor.pattern: expected uniform, checker or image"},
      {{"render.floor.square_m=0"}, "test.yaml: render.floor.square_m: must be > 0"},
      {{"render.floor.albedo_b=1.5"}, "test.yaml: render.floor.albedo_b: must be in [0, 1]"},
      {{"render.walls.distance_m=1.5"}, "test.yaml: render.walls.distance_m: must be >= camera.range_m = 2"},
      {{"render.lights=[{x: 0, y: 0, z: 0}]"}, "test.yaml: render.lights[0]: direction (x, y, z) must not be zero"},
      {{"render.lights=[{x: 0, y: 0, z: 1, intensity: -1}]"}, "test.yaml: render.lights[0].intensity: must be >= 0"},
      {{"render.lights=[{x: 0, y: 0, z: 1, colour: 3}]"}, "test.yaml: render.lights[0].colour: unknown key"},
      {{"render.bodies.length_m=-0.3"}, "test.yaml: render.bodies.length_m: must be > 0"},
      {{"render.bodies.enabled=maybe"}, "test.yaml: render.bodies.enabled: expected true or false"},
      {{"render.door.albedo=2"}, "test.yaml: render.door.albedo: must be in [0, 1]"},
      {{"render.ground=true"}, "test.yaml: render.ground: unknown key"},
      {{"marker.forward_m=-0.1"}, "test.yaml: marker.forward_m: unknown key"},
      // --set into a plain value (was YAML::BadSubscript, an abort), empty keys, bad list indices.
      {{"followers.x=1"}, "test.yaml: followers.x: followers is a value, not a map or a list: it has no key 'x'"},
      {{"leader.segments.0.v.w=1"}, "test.yaml: leader.segments.0.v.w: leader.segments.0.v is a value"},
      {{"a..b=1"}, "test.yaml: a..b: --set: empty key between dots"},
      {{"k_d.=1"}, "test.yaml: k_d.: --set: empty key between dots"},
      {{"leader.segments.x.v=1"}, "test.yaml: leader.segments.x.v: 'x' is not a list index"},
      {{"leader.segments.-1.v=1"}, "test.yaml: leader.segments.-1.v: '-1' is not a list index"},
      {{"leader.segments.99999999999999999999.v=1"}, "'99999999999999999999' is not a list index"},
      {{"k_d="}, "test.yaml: k_d: has no value"},
      // Whole numbers: range-checked before they are narrowed (2^32 + 1 must not wrap to 1).
      {{"leader.substeps=4294967297"}, "test.yaml: leader.substeps: must be in 1..1000"},
      {{"followers=4294967297"}, "test.yaml: followers: must be in 1..1000"},
      {{"followers=99999999999999999999999"}, "test.yaml: followers: must be in 1..1000"},
      {{"followers=1e2"}, "test.yaml: followers: expected a whole number"},
      {{"followers=3.0"}, "test.yaml: followers: expected a whole number"},
      {{"followers=0x3"}, "test.yaml: followers: expected a whole number"},
      {{"render.supersampling=4294967300"}, "test.yaml: render.supersampling: must be in 1..16"},
      {{"tracker.max_candidates=4294967297"}, "test.yaml: tracker.max_candidates: must be in 1..1000"},
      {{"seed=-1"}, "test.yaml: seed: must be in 0..9223372036854775807"},
      {{"seed=18446744073709551617"}, "test.yaml: seed: must be in 0..9223372036854775807"},
      // Numbers are read in full.
      {{"k_d=0.3x"}, "test.yaml: k_d: expected a number"},
      {{"k_d=0x10"}, "test.yaml: k_d: expected a number"},
      {{"k_d=.inf"}, "test.yaml: k_d: expected a number"},
      {{"k_d=inf"}, "test.yaml: k_d: must be finite"},
      {{"k_d=1e999"}, "test.yaml: k_d: expected a number"},
      {{"render.gamma=0x1p1"}, "test.yaml: render.gamma: '0x1p1' is not a camera response"},
      {{"render.gamma=2.2x"}, "test.yaml: render.gamma: '2.2x' is not a camera response"},
      // Flags are true or false, nothing else (True, yes and ture are errors, not false).
      {{"camera.distortion=True"}, "test.yaml: camera.distortion: expected true or false"},
      {{"camera.distortion=yes"}, "test.yaml: camera.distortion: expected true or false"},
      {{"camera.distortion=ture"}, "test.yaml: camera.distortion: expected true or false"},
      {{"camera.distortion=1"}, "test.yaml: camera.distortion: expected true or false"},
      {{"render.door.enabled=True"}, "test.yaml: render.door.enabled: expected true or false"},
      {{"tracker.refine_corners=no"}, "test.yaml: tracker.refine_corners: expected true or false"},
      {{"bearing_step_limit=[true]"}, "test.yaml: bearing_step_limit: expected true or false"},
      // The name goes into figure titles: one line.
      {{"name=\"two\\nlines\""}, "test.yaml: name: must be one line without control characters"},
      // Vehicle k carries tag id k: a family must hold an id for every vehicle that is seen.
      {{"followers=31", "marker.tag_family=16h5", "sensor=image", "marker.type=apriltag"},
       "test.yaml: marker.tag_family: 16h5 has 30 codes, too few for 31 followers (tag ids 0..30)"},
  };
  for (const Case& c : cases) {
    const std::string msg = errorOf(kMinimal, c.overrides);
    ASSERT_FALSE(msg.empty()) << "override " << c.overrides[0] << " was accepted";
    EXPECT_NE(msg.find(c.expected), std::string::npos) << "override " << c.overrides[0] << " gave: '" << msg << "'";
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

TEST(Scenario, CameraFileWithOneCameraNeedsNoName) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string one = (dir / "platoon-scenario-one-camera.xml").string();
  const std::string two = (dir / "platoon-scenario-two-cameras.xml").string();
  writeCameraXml(one, {{"Camera", 310.0}});  // wider than beta_con = 45 deg needs
  writeCameraXml(two, {{"left", 310.0}, {"right", 250.0}});
  const Scenario sc = parseScenario(std::string(kMinimal) + "camera: {file: " + one + "}\n", "test.yaml");
  EXPECT_EQ(sc.camera_name, "Camera");
  EXPECT_DOUBLE_EQ(sc.camera_model.cam.get_px(), 310.0);
  const Scenario right =
      parseScenario(std::string(kMinimal) + "camera: {file: " + two + ", name: right}\n", "test.yaml");
  EXPECT_DOUBLE_EQ(right.camera_model.cam.get_px(), 250.0);
  const std::string msg = errorOf(std::string(kMinimal) + "camera: {file: " + two + "}\n");
  EXPECT_NE(msg.find("test.yaml: camera.file: " + two + ": camera: 2 cameras in the file ('left', 'right')"),
            std::string::npos)
      << msg;
  std::filesystem::remove(one);
  std::filesystem::remove(two);
}

TEST(Scenario, MalformedYamlAndMissingParts) {
  EXPECT_NE(errorOf("followers: [1, 2\n").find("test.yaml: YAML syntax error at line"), std::string::npos);
  EXPECT_NE(errorOf("followers: 3\n").find("test.yaml: leader.segments: required"), std::string::npos);
  EXPECT_NE(errorOf("- a\n- b\n").find("expected a map"), std::string::npos);
  EXPECT_NE(errorOf(std::string(kMinimal) + "k_d: 0.3\nk_d: 0.4\n").find("test.yaml: k_d: duplicate key"),
            std::string::npos);
  // A list or a map as a key (yaml-cpp threw TypedBadConversion, an abort).
  EXPECT_EQ(errorOf(std::string(kMinimal) + "[a, b]: 1\n"),
            "test.yaml: line 6: a key must be a plain name, not a list or a map");
  EXPECT_EQ(errorOf(std::string(kMinimal) + "render: {{x: 1}: 2}\n"),
            "test.yaml: render: line 6: a key must be a plain name, not a list or a map");
  EXPECT_EQ(errorOf(std::string(kMinimal) + "k_d:\n"),
            "test.yaml: k_d: has no value (leave the key out for the default)");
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
  for (const auto& [yaml, key] :
       std::vector<std::pair<std::string, std::string>>{{"tracker: {response: 0}", "tracker.response"},
                                                        {"tracker: {response: gamma}", "tracker.response"},
                                                        {"tracker: {refine_corners: maybe}", "tracker.refine_corners"},
                                                        {"tracker: {min_range_m: 0.01}", "tracker.min_range_m"},
                                                        {"tracker: {min_contrast: 0}", "tracker.min_contrast"},
                                                        {"tracker: {max_candidates: 0}", "tracker.max_candidates"}}) {
    EXPECT_NE(errorOf(std::string(kMinimal) + yaml + "\n").find("test.yaml: " + key + ":"), std::string::npos) << yaml;
  }
}

TEST(Scenario, ResolvedCopyIsExactBitForBit) {
  // Values that do not survive 15 digits or a degrees round trip: an AoV whose px is irrational,
  // angles in degrees with no short radian form, a gain with 17 significant digits.
  const Scenario a =
      loadScenario(kPaper, {"camera.aov_deg=83.3", "beta_con_deg=41.1", "initial.beta_deg=[3.7, -1.1, 0.1]",
                            "k_d=0.30000000000000004", "leader.phi_deg=12.345", "followers=3"});
  const std::string yaml = toYaml(a);
  const Scenario b = parseScenario(yaml, "/tmp/elsewhere/copy.yaml");
  EXPECT_EQ(b.camera_model.cam.get_px(), a.camera_model.cam.get_px());
  EXPECT_EQ(b.camera.aov_rad, a.camera.aov_rad);
  EXPECT_EQ(b.sim.spec.beta_con, a.sim.spec.beta_con);
  EXPECT_EQ(b.sim.gains.k_d, 0.30000000000000004);
  EXPECT_EQ(b.sim.leader_start.phi, a.sim.leader_start.phi);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(b.sim.initial[i].beta, a.sim.initial[i].beta) << i;
  EXPECT_EQ(toYaml(b), yaml);  // a fixed point: the copy of the copy is the copy
  // The paper's 90 deg camera is written as 90, not as the 89.99993 deg its borders span.
  EXPECT_NE(toYaml(loadScenario(kPaper)).find("aov_deg: 90,"), std::string::npos);
}

TEST(Scenario, CameraFileRelativeToTheScenarioIsWrittenAbsolute) {
  const test::TempDir dir("scenario-camera");
  writeCameraXml((dir / "cam.xml").string(), {{"Camera", 300.0}});
  std::ofstream((dir / "s.yaml").string()) << kMinimal << "camera: {file: cam.xml}\n";
  const Scenario a = loadScenario((dir / "s.yaml").string());
  EXPECT_EQ(a.camera_file, (dir / "cam.xml").string());
  const Scenario b = parseScenario(toYaml(a), "/tmp/elsewhere/copy.yaml");  // not next to cam.xml
  EXPECT_EQ(b.camera_file, a.camera_file);
  EXPECT_EQ(b.camera_model.cam.get_px(), 300.0);
}
