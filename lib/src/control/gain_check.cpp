#include "platoon/control/gain_check.hpp"

namespace platoon {

LoopGainReport analyzeLoopGains(const PpcController& c, double control_period_s, double edge_fraction) {
  const Funnel& fd = c.funnelD();
  const Funnel& fb = c.funnelBeta();
  const double sum_d = 1.0 / fd.m_lower + 1.0 / fd.m_upper;
  const double sum_b = 1.0 / fb.m_lower + 1.0 / fb.m_upper;
  const double rho_d = fd.rho.limit();
  const double rho_b = fb.rho.limit();

  LoopGainReport r;
  r.distance_gain = c.gains().k_d * sum_d / rho_d;
  r.bearing_gain = c.gains().k_beta * sum_b * sum_b / (rho_b * rho_b);
  r.distance_gain_per_step = r.distance_gain * control_period_s;
  r.bearing_gain_per_step = r.bearing_gain * control_period_s;

  const double xi_d = edge_fraction * fd.m_upper;
  const double xi_b = edge_fraction * fb.m_upper;
  r.max_follow_speed = c.gains().k_d * transformedError(xi_d, fd.m_lower, fd.m_upper);
  r.max_follow_turn_rate = c.gains().k_beta * transformedErrorDerivative(xi_b, fb.m_lower, fb.m_upper) *
                           transformedError(xi_b, fb.m_lower, fb.m_upper) / rho_b;
  return r;
}

}  // namespace platoon
