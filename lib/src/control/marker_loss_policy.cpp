#include "platoon/control/marker_loss_policy.hpp"

namespace platoon {

const char* toString(FollowerMode mode) {
  switch (mode) {
    case FollowerMode::tracking: return "tracking";
    case FollowerMode::lost_hold: return "lost_hold";
    case FollowerMode::lost_stop: return "lost_stop";
  }
  return "unknown";
}

Command MarkerLossPolicy::apply(bool seen, const Command& ppc_command, double t) {
  if (seen) {
    mode_ = FollowerMode::tracking;
    last_ = ppc_command;
    last_seen_ = t;
    return ppc_command;
  }
  if (t - last_seen_ <= params_.hold_s) {
    mode_ = FollowerMode::lost_hold;
    return last_;
  }
  mode_ = FollowerMode::lost_stop;
  return Command{};
}

}  // namespace platoon
