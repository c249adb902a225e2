#pragma once
// The followers' side of one control step: at t_k every follower i measures its predecessor and
// decides the command it applies over [t_k, t_k + T). The closed loop (PlatoonSimulation) owns the
// world (poses, the leader, integration); a fleet owns the followers' sensing and control.
//   - OnboardFleet: each follower's sensor and FollowerController in this process (platoon-sim).
//   - The ROS simulator node's fleet: each follower is a node, reached over its topics.

#include <memory>
#include <vector>

#include "platoon/control/follower_controller.hpp"
#include "platoon/sim/sensor.hpp"

namespace platoon {

struct FollowerStep;

class FollowerFleet {
 public:
  virtual ~FollowerFleet() = default;
  /// Fills measured, ppc, mode and command of steps[i - 1] for every follower i; follower, pose and
  /// truth are already set. commands[i]: what vehicle i applies at t (its last command).
  virtual void decide(const std::vector<Pose2>& poses, const std::vector<Command>& commands, double t,
                      std::vector<FollowerStep>& steps) = 0;
};

/// Every follower with its own sensor view (all of them measured first, concurrently if the sensor
/// can) and its own FollowerController.
class OnboardFleet final : public FollowerFleet {
 public:
  /// @param sensor never null; @throws ConfigError for an inconsistent PPC specification
  OnboardFleet(std::shared_ptr<Sensor> sensor, std::size_t followers, const PpcSpec& spec, const PpcGains& gains,
               const MarkerLossParams& marker_loss);
  void decide(const std::vector<Pose2>& poses, const std::vector<Command>& commands, double t,
              std::vector<FollowerStep>& steps) override;

 private:
  std::shared_ptr<Sensor> sensor_;
  std::vector<FollowerController> controllers_;  // [i - 1] for follower i
  std::vector<RangeBearing> truth_;              // [i - 1] for follower i, this step
  std::vector<Measurement> measured_;            // [i - 1] for follower i, this step
};

}  // namespace platoon
