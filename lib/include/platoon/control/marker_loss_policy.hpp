#pragma once
// What a follower does when it cannot see its predecessor (no measurement, or an invalid one):
//   - for up to hold_s seconds after the last good measurement it keeps its last command, which
//     rides through a missed detection or two at camera rate;
//   - after that it stops (v = omega = 0) and waits;
//   - as soon as the predecessor is seen again it resumes the PPC law. The funnel keeps its own
//     clock (time since start), so the follower re-enters the funnel it would have had.
// A follower that has never seen its predecessor stays stopped.

#include <cstdint>
#include <limits>

#include "platoon/core/types.hpp"

namespace platoon {

struct MarkerLossParams {
  double hold_s{0.5};  ///< how long the last command is held after losing the marker [s], >= 0
};

enum class FollowerMode : std::uint8_t {
  tracking,   ///< predecessor visible, PPC command applied
  lost_hold,  ///< predecessor lost less than hold_s ago, last command held
  lost_stop,  ///< predecessor lost longer than hold_s, stopped
};

const char* toString(FollowerMode mode);

class MarkerLossPolicy {
 public:
  explicit MarkerLossPolicy(const MarkerLossParams& params = {}) : params_(params) {}

  /// @param seen        a valid measurement was available at time t
  /// @param ppc_command the PPC command computed from it (ignored when !seen)
  /// @param t           time [s]
  /// @return the command to apply; mode() tells which branch produced it
  Command apply(bool seen, const Command& ppc_command, double t) {  // inline: once per follower-step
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
  FollowerMode mode() const { return mode_; }

 private:
  MarkerLossParams params_;
  Command last_{};
  double last_seen_{-std::numeric_limits<double>::infinity()};
  FollowerMode mode_{FollowerMode::lost_stop};
};

}  // namespace platoon
