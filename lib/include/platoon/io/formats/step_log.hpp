#pragma once
// log.csv: one row per vehicle per control step. The leader is follower 0 (pose and command only).
// Columns (SI units, angles in rad):
//   t, follower, x, y, phi           time [s], vehicle index, world pose [m, m, rad]
//   d, beta                          TRUE range [m] and bearing [rad] to the predecessor
//   d_meas, beta_meas                what the sensor reported (empty when not visible)
//   e_d, e_beta                      TRUE errors d - d_des [m], beta [rad]
//   e_d_lower, e_d_upper             funnel -Ml_d rho_d(t), Mu_d rho_d(t) [m]
//   e_beta_lower, e_beta_upper       funnel -Ml_beta rho_beta(t), Mu_beta rho_beta(t) [rad]
//   v, omega                         applied command [m/s, rad/s]
//   visible                          1 if the sensor saw the predecessor
//   status                           ok | outside_funnel_d | outside_funnel_beta | outside_funnel_both |
//                                    invalid_measurement | lost_hold | lost_stop | leader

#include <ostream>
#include <vector>

#include "platoon/sim/platoon_simulation.hpp"

namespace platoon {

class StepLogWriter {
 public:
  /// @param out        the caller's stream (it must outlive the writer)
  /// @param controller  its funnels and d_des fill the funnel columns (copied: it may be a temporary)
  StepLogWriter(std::ostream& out, const PpcController& controller);
  /// Flushes what is pending.
  ~StepLogWriter();
  StepLogWriter(const StepLogWriter&) = delete;
  StepLogWriter& operator=(const StepLogWriter&) = delete;

  /// Adds the step's rows: the leader's, then one per follower. They reach the stream in blocks of
  /// 64 KiB, and at flush().
  void write(const PlatoonStep& step);
  /// Hands every pending row to the stream (call it before closing or checking the stream).
  void flush();

 private:
  std::ostream& out_;
  PpcController controller_;
  std::vector<char> buf_;   // rows not yet handed to out_ (reused)
  std::size_t pending_{0};  // their size [bytes]
};

/// Status column text: the loss mode when not tracking, the PPC status otherwise.
const char* statusText(const FollowerStep& step);

}  // namespace platoon
