#pragma once
// Discrete-time sanity check of the PPC gains. The paper's guarantee is continuous-time; a loop
// sampled every T seconds behaves like x[k+1] = (1 - g T) x[k] near xi = 0, so g T must stay well
// below 1. Linearizing the law at xi = 0 with rho at its limit rho(inf):
//
//   distance loop: g_d    = k_d    (1/Ml_d + 1/Mu_d)            / rho_d(inf)      [1/s]
//   bearing loop:  g_beta = k_beta (1/Ml_beta + 1/Mu_beta)^2    / rho_beta(inf)^2 [1/s]
//
// A proportional law also needs a non-zero error to move: the follower can only match a
// predecessor speed v if k_d eps_d(xi) = v for some xi inside the funnel. `max_follow_speed` is
// that speed with xi at `edge_fraction` of the way to the upper edge.

#include "platoon/control/ppc_controller.hpp"

namespace platoon {

struct LoopGainReport {
  double distance_gain{0.0};           ///< g_d [1/s]
  double bearing_gain{0.0};            ///< g_beta [1/s]
  double distance_gain_per_step{0.0};  ///< g_d T [-]; should stay well below 1
  double bearing_gain_per_step{0.0};   ///< g_beta T [-]; should stay well below 1
  double max_follow_speed{0.0};        ///< k_d eps_d(edge_fraction Mu_d) [m/s]
  double max_follow_turn_rate{0.0};    ///< k_beta r eps / rho(inf) at edge_fraction Mu_beta [rad/s]
};

LoopGainReport analyzeLoopGains(const PpcController& controller, double control_period_s, double edge_fraction = 0.9);

}  // namespace platoon
