#include "platoon/io/formats/summary.hpp"
#include "platoon/version.hpp"

#include <nlohmann/json.hpp>

namespace platoon {

std::string summaryJson(const Scenario& sc, const RunMetrics& m, const LoopGainReport& g, const RunTiming& timing) {
  using json = nlohmann::ordered_json;
  json j;
  j["platoon_version"] = kVersion;
  j["scenario"] = sc.name;
  j["scenario_file"] = sc.source;
  j["followers"] = sc.sim.followers;
  j["duration_s"] = sc.sim.duration_s;
  j["control_rate_hz"] = sc.sim.control_rate_hz;
  j["sensor"] = toString(sc.sensor);
  j["marker"] = sc.sensor == SensorType::image ? toString(sc.marker.type) : "none";
  j["seed"] = sc.seed;
  j["k_d"] = sc.sim.gains.k_d;
  j["k_beta"] = sc.sim.gains.k_beta;
  j["steps"] = m.steps;
  j["follower_steps"] = m.follower_steps;
  j["funnel_violations"] = m.funnel_violations;
  j["first_violation_t_s"] = m.first_violation_t;
  j["collisions"] = m.collisions;
  j["connectivity_breaks"] = m.connectivity_breaks;
  j["min_distance_m"] = m.min_distance_m;
  j["max_distance_m"] = m.max_distance_m;
  j["max_abs_bearing_deg"] = rad2deg(m.max_abs_bearing_rad);
  j["steady_state_from_s"] = m.steady_state_from_s;
  j["steady_state_max_abs_e_d_m"] = m.steady_state_max_abs_e_d_m;
  j["steady_state_max_abs_e_beta_deg"] = rad2deg(m.steady_state_max_abs_e_beta_rad);
  j["max_abs_v"] = m.max_abs_v;
  j["max_abs_omega"] = m.max_abs_omega;
  j["frames_marker_lost"] = m.frames_marker_lost;
  j["clamped_samples"] = m.clamped_samples;
  j["saturated_commands"] = m.saturated_commands;
  j["step_limited_commands"] = m.step_limited_commands;
  j["nan_commands"] = m.nan_commands;
  j["range_error_median_m"] = m.range_error_median_m;
  j["range_error_max_m"] = m.range_error_max_m;
  j["bearing_error_median_deg"] = rad2deg(m.bearing_error_median_rad);
  j["bearing_error_max_deg"] = rad2deg(m.bearing_error_max_rad);
  j["render_ms_median"] = timing.render_ms_median;
  j["track_ms_median"] = timing.track_ms_median;
  j["wall_time_s"] = timing.wall_time_s;
  j["real_time_factor"] = timing.real_time_factor;
  j["loop_gain_check"] = {{"distance_gain_per_step", g.distance_gain_per_step},
                          {"bearing_gain_per_step", g.bearing_gain_per_step},
                          {"max_follow_speed_m_s", g.max_follow_speed},
                          {"max_follow_turn_rate_rad_s", g.max_follow_turn_rate}};
  json per = json::array();
  for (std::size_t i = 0; i < m.per_follower.size(); ++i) {
    const FollowerMetrics& f = m.per_follower[i];
    per.push_back({{"follower", i + 1},
                   {"funnel_violations", f.funnel_violations},
                   {"min_distance_m", f.min_distance_m},
                   {"max_distance_m", f.max_distance_m},
                   {"max_abs_bearing_deg", rad2deg(f.max_abs_bearing_rad)},
                   {"steady_state_max_abs_e_d_m", f.steady_state_max_abs_e_d_m},
                   {"steady_state_max_abs_e_beta_deg", rad2deg(f.steady_state_max_abs_e_beta_rad)}});
  }
  j["per_follower"] = per;
  return j.dump(2) + "\n";
}

}  // namespace platoon
