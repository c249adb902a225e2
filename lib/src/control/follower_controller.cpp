#include "platoon/control/follower_controller.hpp"

namespace platoon {

FollowerController::FollowerController(const PpcSpec& spec, const PpcGains& gains, const MarkerLossParams& marker_loss)
    : law_(spec, gains), loss_(marker_loss) {}

FollowerDecision FollowerController::decide(const Measurement& measured, double t, double step_period_s) {
  return decide(measured, law_.performanceAt(t), step_period_s);
}

FollowerDecision FollowerController::decide(const Measurement& measured, const PerformanceAt& rho,
                                            double step_period_s) {
  // The law's output is built in place (no copy of PpcOutput on the way).
  FollowerDecision d{measured.visible
                         ? law_.compute(measured.range, measured.bearing, rho,
                                        step_period_s > 0.0 ? step_period_s : law_.gains().bearing_step_period_s)
                         : PpcOutput{}};
  const bool seen = measured.visible && d.ppc.status != ControlStatus::invalid_measurement;
  d.command = loss_.apply(seen, d.ppc.command, rho.t);
  d.mode = loss_.mode();
  return d;
}

}  // namespace platoon
