#include "platoon/sim/run_metrics.hpp"
#include "platoon/core/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace platoon {

double defaultSteadyStateStart(const PpcController& c) {
  return std::max(c.funnelD().rho.settlingTime(0.1), c.funnelBeta().rho.settlingTime(0.1));
}

RunMetricsAccumulator::RunMetricsAccumulator(const PpcController& controller, std::size_t followers,
                                             double steady_state_from_s)
    : controller_(controller) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  m_.steady_state_from_s = steady_state_from_s;
  m_.min_distance_m = inf;
  FollowerMetrics f;
  f.min_distance_m = inf;
  m_.per_follower.assign(followers, f);
}

void RunMetricsAccumulator::reserve(std::size_t follower_steps) {
  range_errors_.reserve(follower_steps);
  bearing_errors_.reserve(follower_steps);
}

void RunMetricsAccumulator::add(const PlatoonStep& step) {
  const PpcSpec& spec = controller_.spec();
  const bool steady = step.t >= m_.steady_state_from_s;
  const FunnelBounds funnel_d = controller_.funnelD().at(step.t);  // the same for every follower
  const FunnelBounds funnel_beta = controller_.funnelBeta().at(step.t);
  ++m_.steps;
  for (const FollowerStep& s : step.followers) {
    FollowerMetrics& f = m_.per_follower[s.follower - 1];
    ++m_.follower_steps;
    const double d = s.truth.range;
    const double beta = s.truth.bearing;
    const double e_d = d - spec.d_des;

    const bool inside = funnel_d.contains(e_d) && funnel_beta.contains(beta);
    if (!inside) {
      ++m_.funnel_violations;
      ++f.funnel_violations;
      if (m_.first_violation_t < 0.0) m_.first_violation_t = step.t;
    }
    if (!(d > spec.d_col)) ++m_.collisions;
    if (!(d < spec.d_con && std::abs(beta) < spec.beta_con)) ++m_.connectivity_breaks;
    if (s.mode != FollowerMode::tracking) ++m_.frames_marker_lost;
    if (s.mode == FollowerMode::tracking && s.ppc.status != ControlStatus::ok) ++m_.clamped_samples;
    if (s.mode == FollowerMode::tracking && (s.ppc.v_saturated || s.ppc.omega_saturated)) ++m_.saturated_commands;
    if (s.mode == FollowerMode::tracking && s.ppc.omega_step_limited) ++m_.step_limited_commands;
    if (!std::isfinite(s.command.v) || !std::isfinite(s.command.omega)) ++m_.nan_commands;

    if (s.measured.visible) {
      range_errors_.add(std::abs(s.measured.range - d));
      bearing_errors_.add(std::abs(wrapAngle(s.measured.bearing - beta)));
    }
    f.min_distance_m = std::min(f.min_distance_m, d);
    f.max_distance_m = std::max(f.max_distance_m, d);
    f.max_abs_bearing_rad = std::max(f.max_abs_bearing_rad, std::abs(beta));
    if (steady) {
      f.steady_state_max_abs_e_d_m = std::max(f.steady_state_max_abs_e_d_m, std::abs(e_d));
      f.steady_state_max_abs_e_beta_rad = std::max(f.steady_state_max_abs_e_beta_rad, std::abs(beta));
    }
    m_.min_distance_m = std::min(m_.min_distance_m, d);
    m_.max_distance_m = std::max(m_.max_distance_m, d);
    m_.max_abs_bearing_rad = std::max(m_.max_abs_bearing_rad, std::abs(beta));
    m_.steady_state_max_abs_e_d_m = std::max(m_.steady_state_max_abs_e_d_m, f.steady_state_max_abs_e_d_m);
    m_.steady_state_max_abs_e_beta_rad =
        std::max(m_.steady_state_max_abs_e_beta_rad, f.steady_state_max_abs_e_beta_rad);
    m_.max_abs_v = std::max(m_.max_abs_v, std::abs(s.command.v));
    m_.max_abs_omega = std::max(m_.max_abs_omega, std::abs(s.command.omega));
  }
}

}  // namespace platoon

namespace platoon {

const RunMetrics& RunMetricsAccumulator::metrics() {
  m_.range_error_median_m = range_errors_.median();
  m_.bearing_error_median_rad = bearing_errors_.median();
  m_.range_error_max_m = range_errors_.max();
  m_.bearing_error_max_rad = bearing_errors_.max();
  return m_;
}

}  // namespace platoon
