#pragma once
// Scenario files (YAML). Keys are the paper's symbols; a key holds SI units unless its name says
// otherwise (`_deg`). Every key is optional except `leader.segments`; defaults are the paper's
// values (Section IV). Unknown keys are errors, so a typo never silently falls back to a default.
// data/scenarios/paper.yaml documents every key.

#include <string>
#include <vector>

#include "platoon/camera/camera_model.hpp"
#include "platoon/camera/mounting.hpp"
#include "platoon/core/field_of_view.hpp"
#include "platoon/kinematics/leader_maneuver.hpp"
#include "platoon/perception/tracker_options.hpp"
#include "platoon/render/render_options.hpp"
#include "platoon/sim/ideal_sensor.hpp"
#include "platoon/sim/simulation_config.hpp"

namespace platoon {

/// What measures the predecessor: the geometry itself ("ideal", with noise) or rendered images
/// tracked by the marker tracker ("image").
enum class SensorType { ideal, image };
const char* toString(SensorType sensor);
/// @throws ConfigError(key, "unknown sensor 'name' (available: ideal, image)").
SensorType parseSensorType(const std::string& name, const std::string& key);
/// The names parseSensorType accepts, in order (for a command line's choices).
std::vector<std::string> sensorTypeNames();

struct LeaderSpec {
  std::vector<ManeuverSegment> segments;
  double ramp_s{2.0};       ///< blend time between segments [s]
  double start_speed{0.0};  ///< v_0 before the first segment [m/s]
};

struct Scenario {
  std::string source;    ///< where it was read from (for messages)
  std::string name;      ///< label for plots and summaries
  SimulationConfig sim;  ///< platoon, PPC and timing
  LeaderSpec leader;
  SensorType sensor{SensorType::ideal};
  FieldOfView camera;                       ///< range and AoV of camera_model (what the ideal sensor uses)
  CameraModel camera_model;                 ///< intrinsics: calib file or 640 x 480 at camera.aov_deg
  std::string camera_file;                  ///< ViSP camera XML as an absolute path, empty = built from camera.aov_deg
  std::string camera_name{"camera-90deg"};  ///< camera.name, else camera_file's only camera; the recorder writes it
  bool camera_distortion{false};            ///< use the file's perspectiveProjWithDistortion model
  CameraMount camera_mount;
  MarkerSpec marker;            ///< the chosen marker, on its own mount (below)
  double sphere_height_m{0.0};  ///< sphere centre above the carrier's reference point [m]
  double tag_forward_m{0.0};    ///< tag plate centre along the carrier's body x [m] (< 0: behind)
  double tag_height_m{0.0};     ///< tag plate centre above the carrier's reference point [m]
  RenderOptions render;         ///< image sensor only
  TrackerOptions tracker;       ///< image sensor only
  RangeBearingNoise sensor_noise;
  unsigned long long seed{1};
  double steady_state_from_s{-1.0};  ///< < 0: computed from the funnels (defaultSteadyStateStart)
};

/// Reads and validates a scenario file. Each override is "dotted.key=value" (value in YAML syntax,
/// e.g. "k_d=0.3", "initial.d=[0.9, 1.0]", "leader.segments.0.v=0.2") and is applied before
/// validation. @throws ConfigError "file: key: reason" on any problem.
Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides = {});

/// Same, from YAML text; `source` names it in messages.
Scenario parseScenario(const std::string& yaml_text, const std::string& source,
                       const std::vector<std::string>& overrides = {});

/// The resolved scenario as YAML (every key explicit, lists expanded, numbers exact, paths absolute);
/// parses back to the same values, bit for bit.
std::string toYaml(const Scenario& scenario);

LeaderManeuver makeLeaderManeuver(const Scenario& scenario);

}  // namespace platoon
