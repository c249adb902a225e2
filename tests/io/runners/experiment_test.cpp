// A whole platoon-sim run into a directory: every promised file, with consistent content.
#include "platoon/io/runners/experiment.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "platoon/core/config_error.hpp"
#include "platoon/io/formats/step_log.hpp"
#include "platoon/sim/ideal_sensor.hpp"
#include "test_helpers.hpp"

namespace fs = std::filesystem;
using namespace platoon;

namespace {

const std::string kPaper = std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml";

fs::path tempDir(const std::string& tag) {
  fs::path p = fs::temp_directory_path() / ("platoon-exp-" + std::to_string(::getpid()) + "-" + tag);
  fs::remove_all(p);
  return p;
}

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

}  // namespace

TEST(Experiment, WritesLogSummaryScenarioAndFigures) {
  const fs::path dir = tempDir("full");
  const Scenario sc = loadScenario(kPaper, {"followers=3", "duration_s=20"});
  ExperimentOptions opt;
  opt.output_dir = dir.string();
  int progress_calls = 0;
  opt.progress = [&](double f, double) {
    EXPECT_GE(f, 0.0);
    EXPECT_LE(f, 1.0);
    ++progress_calls;
  };
  const ExperimentResult res = runExperiment(sc, opt);
  EXPECT_GT(progress_calls, 10);

  const auto log = lines(dir / "log.csv");
  ASSERT_FALSE(log.empty());
  EXPECT_EQ(log[0],
            "t,follower,x,y,phi,d,beta,d_meas,beta_meas,e_d,e_beta,e_d_lower,e_d_upper,e_beta_lower,e_beta_upper,"
            "v,omega,visible,status");
  EXPECT_EQ(log.size(), 1u + 600u * 4u);  // header + 20 s * 30 Hz * (leader + 3 followers)
  EXPECT_EQ(log[1].substr(0, 4), "0,0,");
  EXPECT_NE(log[2].find(",1,ok"), std::string::npos);

  std::ifstream js(dir / "summary.json");
  const auto j = nlohmann::json::parse(js);
  for (const char* key :
       {"followers", "duration_s", "control_rate_hz", "sensor", "funnel_violations", "collisions",
        "connectivity_breaks", "min_distance_m", "max_distance_m", "max_abs_bearing_deg", "steady_state_from_s",
        "steady_state_max_abs_e_d_m", "steady_state_max_abs_e_beta_deg", "max_abs_v", "max_abs_omega",
        "frames_marker_lost", "nan_commands", "wall_time_s", "real_time_factor"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["followers"], 3);
  EXPECT_EQ(j["sensor"], "ideal");
  EXPECT_EQ(j["funnel_violations"], res.metrics.funnel_violations);
  EXPECT_DOUBLE_EQ(j["min_distance_m"].get<double>(), res.metrics.min_distance_m);
  EXPECT_EQ(j["per_follower"].size(), 3u);

  const Scenario copy = loadScenario((dir / "scenario.yaml").string());
  EXPECT_EQ(copy.sim.followers, 3u);
  EXPECT_DOUBLE_EQ(copy.sim.duration_s, 20.0);

  if (res.plots.ok) {
    for (const char* png :
         {"fig_distance_errors.png", "fig_heading_errors.png", "fig_distances.png", "fig_trajectories.png"}) {
      std::ifstream f(dir / png, std::ios::binary);
      char magic[8] = {};
      f.read(magic, 8);
      EXPECT_EQ(std::string(magic + 1, 3), "PNG") << png;
      EXPECT_GT(fs::file_size(dir / png), 10000u) << png;
    }
  } else {
    ADD_FAILURE() << "figures not drawn: " << res.plots.message;
  }
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_NE(e.path().extension(), ".part") << e.path();
  fs::remove_all(dir);
}

TEST(Experiment, NeverOverwritesWithoutForce) {
  const fs::path dir = tempDir("again");
  const Scenario sc = loadScenario(kPaper, {"followers=1", "duration_s=1"});
  ExperimentOptions opt;
  opt.output_dir = dir.string();
  opt.plots = false;
  runExperiment(sc, opt);
  const auto before = fs::last_write_time(dir / "log.csv");
  EXPECT_THROW(runExperiment(sc, opt), ConfigError);
  EXPECT_EQ(fs::last_write_time(dir / "log.csv"), before);
  opt.force = true;
  EXPECT_NO_THROW(runExperiment(sc, opt));
  fs::remove_all(dir);
}

namespace {

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Runs `sc`, then the scenario.yaml it wrote: both runs must log the same bytes.
void expectRerunIsIdentical(const Scenario& sc, const std::string& tag) {
  const fs::path first = tempDir(tag + "-1"), second = tempDir(tag + "-2");
  ExperimentOptions opt;
  opt.plots = false;
  opt.output_dir = first.string();
  runExperiment(sc, opt);
  opt.output_dir = second.string();
  runExperiment(loadScenario((first / "scenario.yaml").string()), opt);
  const std::string log = bytes(first / "log.csv");
  EXPECT_GT(log.size(), 1000u);
  EXPECT_TRUE(log == bytes(second / "log.csv")) << tag << ": the re-run logged other values";
  EXPECT_EQ(bytes(second / "scenario.yaml"), bytes(first / "scenario.yaml"));
  fs::remove_all(first);
  fs::remove_all(second);
}

}  // namespace

TEST(Experiment, RerunningTheWrittenScenarioGivesTheSameLog) {
  // An AoV whose px is irrational and angles without a short radian form, and a camera file given
  // relative to a scenario that is not next to the results.
  expectRerunIsIdentical(
      loadScenario(kPaper, {"followers=3", "duration_s=10", "camera.aov_deg=83.3", "beta_con_deg=41.1",
                            "initial.beta_deg=[3.7, -1.1, 0.1]", "sensor_noise.range_sigma_m=0.003",
                            "sensor_noise.bearing_sigma_deg=0.3"}),
      "rerun-ideal");
  const fs::path dir = tempDir("rerun-scenario");
  fs::create_directories(dir);
  writeCameraXml((dir / "cam.xml").string(), {{"Camera", 301.7}});
  std::ofstream(dir / "s.yaml") << "followers: 2\nduration_s: 5\ncamera: {file: cam.xml}\n"
                                   "leader: {segments: [{type: turn, duration_s: 5, v: 0.2, omega: 0.1}]}\n";
  expectRerunIsIdentical(loadScenario((dir / "s.yaml").string()), "rerun-file");
  fs::remove_all(dir);
}

TEST(Experiment, RerunningTheWrittenScenarioGivesTheSameImageSensorLog) {
  expectRerunIsIdentical(loadScenario(kPaper, {"followers=1", "duration_s=0.5", "sensor=image"}), "rerun-image");
}

TEST(Experiment, ScenarioNameStaysTextInTheFigures) {
  // A quote in the name must not end gnuplot's string, or the rest would run as gnuplot commands
  // (system() included).
  const fs::path dir = tempDir("name");
  const Scenario sc = loadScenario(
      kPaper, {"followers=1", "duration_s=1", "name=it's' ; system('touch pwned') ; x=' `touch pwned2` @x e_d^2 {z}"});
  ExperimentOptions opt;
  opt.output_dir = dir.string();
  const ExperimentResult res = runExperiment(sc, opt);
  EXPECT_TRUE(res.plots.ok) << res.plots.message << "\n" << bytes(dir / "figures.log");
  EXPECT_FALSE(fs::exists(dir / "pwned"));
  EXPECT_FALSE(fs::exists(dir / "pwned2"));
  EXPECT_NE(bytes(dir / "figures.gp")
                .find("(it''s'' ; system(''touch pwned'') ; x='' `touch pwned2` \\@x e\\_d\\^2 \\{z\\})'"),
            std::string::npos);
  fs::remove_all(dir);
}

TEST(Experiment, ARecordingDirectoryItCannotUseIsRefusedBeforeTheResultsAreTouched) {
  const fs::path dir = tempDir("record-refused"), record = tempDir("record-refused-frames");
  const Scenario sc = loadScenario(kPaper, {"followers=1", "duration_s=0.1", "sensor=image", "render.scene=void"});
  ExperimentOptions opt;
  opt.output_dir = dir.string();
  opt.plots = false;
  runExperiment(sc, opt);
  const auto before = fs::last_write_time(dir / "log.csv");
  fs::create_directories(record);
  std::ofstream(record / "notes.txt") << "the user's";
  opt.force = true;
  opt.record_dir = record.string();
  try {
    runExperiment(sc, opt);
    ADD_FAILURE() << "a recording directory holding another file was accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find((record / "notes.txt").string() + ": not part of a recording"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(fs::last_write_time(dir / "log.csv"), before);
  EXPECT_TRUE(fs::exists(record / "notes.txt"));

  // An earlier recording is replaced with --force; camera.xml is written anew, not appended to.
  fs::remove(record / "notes.txt");
  runExperiment(sc, opt);
  runExperiment(sc, opt);
  const auto xml = lines(record / "camera.xml");
  EXPECT_EQ(std::count_if(xml.begin(), xml.end(),
                          [](const std::string& l) { return l.find("<type>perspectiveProj") != std::string::npos; }),
            2);
  EXPECT_FALSE(fs::exists(record / "camera.xml.part"));
  EXPECT_TRUE(fs::exists(record / "follower-1" / "image-000000.png"));
  fs::remove_all(dir);
  fs::remove_all(record);
}

TEST(StepLog, AWriterFromATemporaryControllerKeepsItsOwnCopy) {
  // The funnel columns come from the writer's copy of the controller (under ASan a stored reference
  // to the temporary would be a use after scope); the log is the one of the simulation's controller.
  const Scenario sc = loadScenario(kPaper, {"followers=2", "duration_s=1"});
  PlatoonSimulation sim(sc.sim, makeLeaderManeuver(sc), std::make_shared<IdealSensor>(sc.camera));
  std::ostringstream from_temporary, from_sim;
  StepLogWriter a(from_temporary, PpcController(sc.sim.spec, sc.sim.gains)), b(from_sim, sim.controller());
  while (!sim.done()) {
    const PlatoonStep& s = sim.step();
    a.write(s);
    b.write(s);
  }
  a.flush();
  b.flush();
  EXPECT_GT(from_sim.str().size(), 1000u);
  EXPECT_EQ(from_temporary.str(), from_sim.str());
}
