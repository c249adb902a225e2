#pragma once
// What a run achieved, judged on the TRUE states (not the measurements): the paper's guarantees
// are about the real distances and bearings.
//
//   funnel violation    e_d or e_beta on or outside its funnel at a control step
//   collision           d <= d_col
//   connectivity break  d >= d_con or |beta| >= beta_con
// Counts are in follower-steps.

#include <cstddef>
#include <vector>

#include "platoon/core/stats.hpp"
#include "platoon/sim/platoon_simulation.hpp"

namespace platoon {

struct FollowerMetrics {
  std::size_t funnel_violations{0};
  double min_distance_m{0.0};
  double max_distance_m{0.0};
  double max_abs_bearing_rad{0.0};
  double steady_state_max_abs_e_d_m{0.0};
  double steady_state_max_abs_e_beta_rad{0.0};
};

struct RunMetrics {
  std::size_t steps{0};  ///< control steps
  std::size_t follower_steps{0};
  std::size_t funnel_violations{0};
  std::size_t collisions{0};
  std::size_t connectivity_breaks{0};
  std::size_t frames_marker_lost{0};     ///< follower-steps without a valid measurement
  std::size_t clamped_samples{0};        ///< follower-steps where the PPC clamped xi (measured outside)
  std::size_t saturated_commands{0};     ///< follower-steps where v or omega hit its limit
  std::size_t step_limited_commands{0};  ///< follower-steps where the sampled-data guard capped omega
  std::size_t nan_commands{0};           ///< follower-steps with a non-finite command
  double first_violation_t{-1.0};        ///< [s], -1 if none
  double min_distance_m{0.0};
  double max_distance_m{0.0};
  double max_abs_bearing_rad{0.0};
  double steady_state_from_s{0.0};
  double steady_state_max_abs_e_d_m{0.0};
  double steady_state_max_abs_e_beta_rad{0.0};
  double max_abs_v{0.0};      ///< followers [m/s]
  double max_abs_omega{0.0};  ///< followers [rad/s]
  // Measured against true (d, beta), over the follower-steps with a measurement.
  double range_error_median_m{0.0};
  double range_error_max_m{0.0};
  double bearing_error_median_rad{0.0};
  double bearing_error_max_rad{0.0};
  std::vector<FollowerMetrics> per_follower;
};

class RunMetricsAccumulator {
 public:
  /// @param controller its funnels and spec judge the run (copied: it may be a temporary)
  /// @param steady_state_from_s errors are "steady state" from this time on [s]
  RunMetricsAccumulator(const PpcController& controller, std::size_t followers, double steady_state_from_s);
  /// Room for this many follower-steps' errors, so that add() does not grow its storage (a run
  /// knows its length: PlatoonSimulation::totalSteps() times the followers).
  void reserve(std::size_t follower_steps);
  void add(const PlatoonStep& step);
  /// The metrics so far (medians are computed here; it reorders the stored errors, not copies them).
  const RunMetrics& metrics();

 private:
  PpcController controller_;
  RunMetrics m_;
  Magnitudes range_errors_, bearing_errors_;
};

/// Default start of the steady state: when both funnels are within 10 % of their final width.
double defaultSteadyStateStart(const PpcController& controller);

}  // namespace platoon
