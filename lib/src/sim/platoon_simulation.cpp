#include "platoon/sim/platoon_simulation.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "platoon/core/config_error.hpp"
#include "platoon/kinematics/unicycle.hpp"

namespace platoon {

std::vector<Pose2> initialPoses(const Pose2& leader, const std::vector<RelativeState>& initial) {
  std::vector<Pose2> poses{leader};
  for (const RelativeState& s : initial) poses.push_back(poseBehind(poses.back(), RangeBearing{s.d, s.beta}, s.gamma));
  return poses;
}

namespace {
const SimulationConfig& checked(const SimulationConfig& c) {
  if (c.followers < 1) throw ConfigError("followers", "must be >= 1");
  if (c.initial.size() != c.followers) {
    std::ostringstream msg;
    msg << c.initial.size() << " relative states for " << c.followers << " followers";
    throw ConfigError("initial", msg.str());
  }
  if (!(std::isfinite(c.duration_s) && c.duration_s > 0.0)) throw ConfigError("duration_s", "must be > 0");
  if (!(std::isfinite(c.control_rate_hz) && c.control_rate_hz > 0.0))
    throw ConfigError("control_rate_hz", "must be > 0");
  if (c.leader_substeps < 1) throw ConfigError("leader.substeps", "must be >= 1");
  return c;
}
}  // namespace

PlatoonSimulation::PlatoonSimulation(const SimulationConfig& config, LeaderManeuver maneuver,
                                     std::shared_ptr<Sensor> sensor)
    : PlatoonSimulation(config, std::move(maneuver),
                        std::make_unique<OnboardFleet>(std::move(sensor), checked(config).followers, config.spec,
                                                       config.gains, config.marker_loss)) {}

PlatoonSimulation::PlatoonSimulation(const SimulationConfig& config, LeaderManeuver maneuver,
                                     std::unique_ptr<FollowerFleet> fleet)
    : config_(checked(config)),
      maneuver_(std::move(maneuver)),
      fleet_(std::move(fleet)),
      controller_(config.spec, config.gains),
      poses_(initialPoses(config.leader_start, config.initial)),
      commands_(poses_.size()),
      headings_(poses_.size()),
      leader_midpoints_(static_cast<std::size_t>(config_.leader_substeps)),
      period_(1.0 / config.control_rate_hz),
      steps_(static_cast<std::size_t>(std::llround(config.duration_s * config.control_rate_hz))) {
  if (!fleet_) throw std::invalid_argument("PlatoonSimulation: no followers");
  for (std::size_t i = 0; i < poses_.size(); ++i) headings_[i] = headingOf(poses_[i].phi);
  current_.followers.resize(config.followers);
}

const PlatoonStep& PlatoonSimulation::step() {
  const double t = static_cast<double>(k_) * period_;
  current_.index = k_;
  current_.t = t;
  current_.leader = poses_[0];
  current_.leader_command = maneuver_.at(t);

  // All followers sample at t_k before anyone moves, while each still applies its last command.
  commands_[0] = current_.leader_command;
  for (std::size_t i = 1; i < poses_.size(); ++i)
    commands_[i] = k_ == 0 ? Command{} : current_.followers[i - 1].command;
  for (std::size_t i = 1; i < poses_.size(); ++i) {
    FollowerStep& f = current_.followers[i - 1];
    f.follower = i;
    f.pose = poses_[i];
    f.truth = rangeBearing(poses_[i], headings_[i], poses_[i - 1]);
  }
  fleet_->decide(poses_, commands_, t, current_.followers);

  // The leader's command varies within a period: midpoint sub-steps, unless it stays the same, when
  // one arc is exact.
  if (maneuver_.constantOver(t, t + period_))
    advanceUnicycle(poses_[0], headings_[0], current_.leader_command, period_);
  else {
    const double h = period_ / config_.leader_substeps;
    maneuver_.midpoints(t, h, leader_midpoints_.size(), leader_midpoints_.data());
    for (const Command& c : leader_midpoints_) advanceUnicycle(poses_[0], headings_[0], c, h);
  }
  for (std::size_t i = 1; i < poses_.size(); ++i)
    advanceUnicycle(poses_[i], headings_[i], current_.followers[i - 1].command, period_);

  ++k_;
  return current_;
}

}  // namespace platoon
