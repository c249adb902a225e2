// One follower's prescribed performance control on two simulated unicycles (paper Section III.A).
//
//   unicycle:  x' = v cos(phi),  y' = v sin(phi),  phi' = omega                       (eq. 1)
//   errors:    e_d = d - d_des,  e_beta = beta       (d, beta: the leader seen from the follower)
//   funnel:    -Ml rho(t) < e(t) < Mu rho(t),  rho(t) = (1 - rho_inf/M) exp(-l t) + rho_inf/M
//   law:       xi = e / rho,  eps = ln((1 + xi/Ml) / (1 - xi/Mu)),
//              v = k_d eps_d,  omega = k_beta r_beta eps_beta / rho_beta
//
// The leader drives a slow arc; the follower starts 1.2 m behind it and 10 deg off its axis, and
// measures (d, beta) exactly at 30 Hz. Exit status 1 if an error ever leaves its funnel.
#include <platoon/control/ppc_controller.hpp>
#include <platoon/kinematics/unicycle.hpp>

#include <cstdio>

int main() {
  using namespace platoon;
  const PpcController ppc(PpcSpec{}, PpcGains{});
  Pose2 leader{};
  Pose2 follower = poseBehind(leader, RangeBearing{1.2, deg2rad(10.0)}, 0.0);
  const double dt = 1.0 / 30.0;
  bool inside = true;
  for (int k = 0; k <= 30 * 30; ++k) {
    const double t = k * dt;
    const RangeBearing seen = rangeBearing(follower, leader);
    const PpcOutput out = ppc.compute(seen.range, seen.bearing, t);
    inside = inside && out.status == ControlStatus::ok;
    if (k % 90 == 0)
      std::printf("t = %4.1f s   e_d = %+.4f m (rho_d %.3f)   e_beta = %+.3f deg (rho_beta %.3f)   v = %.3f m/s\n", t,
                  out.e_d, out.rho_d, rad2deg(out.e_beta), out.rho_beta, out.command.v);
    leader = integrateUnicycle(leader, Command{0.15, 0.05}, dt);
    follower = integrateUnicycle(follower, out.command, dt);
  }
  std::printf(inside ? "both errors stayed inside their funnels\n" : "an error left its funnel\n");
  return inside ? 0 : 1;
}
