#include "platoon/io/step_log.hpp"

#include <cstdio>

namespace platoon {

const char* statusText(const FollowerStep& s) {
  return s.mode == FollowerMode::tracking ? toString(s.ppc.status) : toString(s.mode);
}

StepLogWriter::StepLogWriter(std::ostream& out, const PpcController& controller)
    : out_(out), controller_(controller) {
  out_ << "t,follower,x,y,phi,d,beta,d_meas,beta_meas,e_d,e_beta,e_d_lower,e_d_upper,"
          "e_beta_lower,e_beta_upper,v,omega,visible,status\n";
}

void StepLogWriter::write(const PlatoonStep& step) {
  // snprintf with %.9g: enough digits for mm/urad and far faster than iostream formatting.
  char buf[512];
  const double t = step.t;
  std::snprintf(buf, sizeof buf, "%.6f,0,%.9g,%.9g,%.9g,,,,,,,,,,,%.9g,%.9g,,leader\n", t, step.leader.x,
                step.leader.y, step.leader.phi, step.leader_command.v, step.leader_command.omega);
  out_ << buf;

  const Funnel& fd = controller_.funnelD();
  const Funnel& fb = controller_.funnelBeta();
  const double d_lo = fd.lower(t), d_hi = fd.upper(t), b_lo = fb.lower(t), b_hi = fb.upper(t);
  const double d_des = controller_.spec().d_des;
  for (const FollowerStep& s : step.followers) {
    char meas[64] = ",";
    if (s.measured.visible) std::snprintf(meas, sizeof meas, "%.9g,%.9g", s.measured.range, s.measured.bearing);
    std::snprintf(buf, sizeof buf,
                  "%.6f,%zu,%.9g,%.9g,%.9g,%.9g,%.9g,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%d,%s\n", t,
                  s.follower, s.pose.x, s.pose.y, s.pose.phi, s.truth.range, s.truth.bearing, meas,
                  s.truth.range - d_des, s.truth.bearing, d_lo, d_hi, b_lo, b_hi, s.command.v, s.command.omega,
                  s.measured.visible ? 1 : 0, statusText(s));
    out_ << buf;
  }
}

}  // namespace platoon
