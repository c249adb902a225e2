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

}  // namespace platoon
