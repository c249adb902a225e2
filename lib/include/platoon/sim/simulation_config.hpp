#pragma once
// What a closed-loop run simulates (platoon_simulation.hpp runs it): the platoon, its timing, the
// followers' initial states, their PPC law and marker-loss policy. A plain struct, for the scenario
// file and the simulator alike.

#include <cstddef>
#include <vector>

#include "platoon/control/marker_loss_policy.hpp"
#include "platoon/control/ppc_controller.hpp"
#include "platoon/core/types.hpp"

namespace platoon {

/// Initial state of follower i relative to vehicle i-1 (Assumption A1 is stated on d and beta).
struct RelativeState {
  double d{1.0};      ///< range [m]
  double beta{0.0};   ///< bearing [rad]
  double gamma{0.0};  ///< heading offset phi_i - phi_{i-1} [rad]
};

struct SimulationConfig {
  std::size_t followers{7};            ///< N
  double duration_s{60.0};             ///< simulated time [s]
  double control_rate_hz{30.0};        ///< camera and control rate [Hz]
  int leader_substeps{10};             ///< integration sub-steps of the leader per control period
                                       ///< where its command varies (one arc where it is constant)
  Pose2 leader_start{};                ///< leader pose at t = 0
  std::vector<RelativeState> initial;  ///< one per follower
  PpcSpec spec{};
  PpcGains gains{};
  MarkerLossParams marker_loss{};
};

}  // namespace platoon
