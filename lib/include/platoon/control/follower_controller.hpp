#pragma once
// Everything one follower runs on board between its tracker and its wheels: the PPC law (with the
// sampled-data guard) and the marker-loss policy. platoon-sim's followers, platoon-track's
// --controller and the ROS follower node all go through it, so the three cannot drift apart.

#include "platoon/control/marker_loss_policy.hpp"
#include "platoon/control/ppc_controller.hpp"

namespace platoon {

/// What a follower decided at one sample.
struct FollowerDecision {
  PpcOutput ppc{};  ///< the law's evaluation (default-constructed when nothing was measured)
  FollowerMode mode{FollowerMode::lost_stop};
  Command command{};  ///< what to apply until the next sample
};

class FollowerController {
 public:
  /// @throws ConfigError if the PPC specification or gains are inconsistent.
  FollowerController(const PpcSpec& spec, const PpcGains& gains, const MarkerLossParams& marker_loss);

  /// One sample at funnel time t [s]. A measurement that is not visible, or that the law refuses
  /// (invalid_measurement), counts as not seen. step_period_s: the time to the next sample [s] for
  /// the sampled-data guard, <= 0 for the gains' own bearing_step_period_s.
  FollowerDecision decide(const Measurement& measured, double t, double step_period_s = 0.0);
  /// The same with the performance functions at the sample time already evaluated (law().performanceAt(t),
  /// shared by the followers of one step).
  FollowerDecision decide(const Measurement& measured, const PerformanceAt& rho, double step_period_s = 0.0);

  const PpcController& law() const { return law_; }

 private:
  PpcController law_;
  MarkerLossPolicy loss_;
};

}  // namespace platoon
