#include "platoon/sim/follower_fleet.hpp"

#include <stdexcept>

#include "platoon/sim/platoon_simulation.hpp"

namespace platoon {

OnboardFleet::OnboardFleet(std::shared_ptr<Sensor> sensor, std::size_t followers, const PpcSpec& spec,
                           const PpcGains& gains, const MarkerLossParams& marker_loss)
    : sensor_(std::move(sensor)), controllers_(followers, FollowerController(spec, gains, marker_loss)) {
  if (!sensor_) throw std::invalid_argument("OnboardFleet: no sensor");
}

void OnboardFleet::decide(const std::vector<Pose2>& poses, const std::vector<Command>& commands, double t,
                          std::vector<FollowerStep>& steps) {
  truth_.resize(steps.size());
  for (const FollowerStep& f : steps) truth_[f.follower - 1] = f.truth;
  sensor_->measureAll(poses, commands, truth_, t, measured_);
  const PerformanceAt rho = controllers_.front().law().performanceAt(t);  // one specification for all
  for (FollowerStep& f : steps) {
    f.measured = measured_[f.follower - 1];
    const FollowerDecision d = controllers_[f.follower - 1].decide(f.measured, rho);
    f.ppc = d.ppc;
    f.mode = d.mode;
    f.command = d.command;
  }
}

}  // namespace platoon
