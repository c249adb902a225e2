#pragma once
// Closed-loop platoon simulation, one control step at a time (the ViSP-tutorial loop:
// update poses -> measure -> compute law -> apply velocity):
//
//   at t_k = k T:  every follower i measures vehicle i-1 with its own sensor, its PPC law computes
//                  (v_i, omega_i), its marker-loss policy decides what to apply;
//   over [t_k, t_k + T): followers move exactly on the arc of their constant command (zero-order
//                  hold, as motors do between camera frames); the leader follows its continuous
//                  maneuver, integrated with `leader_substeps` midpoint sub-steps (one exact
//                  arc over a period where its command does not change).

#include <memory>
#include <vector>

#include "platoon/control/marker_loss_policy.hpp"
#include "platoon/control/ppc_controller.hpp"
#include "platoon/kinematics/leader_maneuver.hpp"
#include "platoon/kinematics/unicycle.hpp"
#include "platoon/sim/follower_fleet.hpp"
#include "platoon/sim/simulation_config.hpp"

namespace platoon {

/// One follower at one control step.
struct FollowerStep {
  std::size_t follower{0};  ///< i in 1..N
  Pose2 pose{};             ///< world pose at t_k
  RangeBearing truth{};     ///< true (d, beta) to the predecessor
  Measurement measured{};   ///< what its sensor reported
  PpcOutput ppc{};          ///< PPC evaluation (meaningful when measured.visible)
  FollowerMode mode{FollowerMode::lost_stop};
  Command command{};  ///< command applied over [t_k, t_k + T)
};

/// The whole platoon at one control step.
struct PlatoonStep {
  std::size_t index{0};      ///< k
  double t{0.0};             ///< t_k [s]
  Pose2 leader{};            ///< leader pose at t_k
  Command leader_command{};  ///< (v_0, omega_0) at t_k
  std::vector<FollowerStep> followers;
};

class PlatoonSimulation {
 public:
  /// @param sensor shared with the caller, who may keep it to read what it saw (an image sensor's
  ///               timing, its frame hook); never null
  /// @throws ConfigError if the configuration is inconsistent (sizes, rates, PPC spec).
  PlatoonSimulation(const SimulationConfig& config, LeaderManeuver maneuver, std::shared_ptr<Sensor> sensor);
  /// The same world with followers that sense and decide elsewhere (the ROS simulator node's).
  /// @param fleet never null
  PlatoonSimulation(const SimulationConfig& config, LeaderManeuver maneuver, std::unique_ptr<FollowerFleet> fleet);

  bool done() const { return k_ >= steps_; }
  /// Measures, controls and logs the step at t_k, then moves everyone to t_{k+1}.
  const PlatoonStep& step();

  std::size_t totalSteps() const { return steps_; }
  double period() const { return period_; }
  const PpcController& controller() const { return controller_; }
  const std::vector<Pose2>& poses() const { return poses_; }

 private:
  SimulationConfig config_;
  LeaderManeuver maneuver_;
  std::unique_ptr<FollowerFleet> fleet_;
  PpcController controller_;               // the followers' law, for the log's funnels
  std::vector<Pose2> poses_;               // [0] leader, [i] follower i
  std::vector<Command> commands_;          // what each applies at t_k (the followers: their last command)
  std::vector<Heading> headings_;          // cos and sin of each pose's phi, carried along (advanceUnicycle)
  std::vector<Command> leader_midpoints_;  // the leader's commands at its sub-steps' midpoints
  double period_;
  std::size_t steps_;
  std::size_t k_{0};
  PlatoonStep current_;
};

/// Places the followers one behind the other from the leader pose and the relative states.
std::vector<Pose2> initialPoses(const Pose2& leader, const std::vector<RelativeState>& initial);

}  // namespace platoon
