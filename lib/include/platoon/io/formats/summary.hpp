#pragma once
// summary.json: the run's headline numbers (see RunMetrics for definitions). Angles in degrees here,
// as the key names say, because people read this file.

#include <string>

#include "platoon/control/gain_check.hpp"
#include "platoon/io/formats/scenario.hpp"
#include "platoon/sim/run_metrics.hpp"

namespace platoon {

struct RunTiming {
  double wall_time_s{0.0};       ///< simulation loop including logging [s]
  double real_time_factor{0.0};  ///< simulated seconds per wall second
  double render_ms_median{0.0};  ///< image sensor: per frame [ms]
  double track_ms_median{0.0};   ///< image sensor: per frame [ms]
};

std::string summaryJson(const Scenario& scenario, const RunMetrics& metrics, const LoopGainReport& gains,
                        const RunTiming& timing);

}  // namespace platoon
