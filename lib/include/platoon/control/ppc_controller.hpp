#pragma once
// The decentralized prescribed performance control law of one follower (paper Section III.A):
//
//   xi_j  = e_j / rho_j(t)                                          (eqs. ksid, ksib)
//   eps_j = ln((1 + xi_j / Ml_j) / (1 - xi_j / Mu_j))               (eqs. epsilon_d, epsilon_beta)
//   r_j   = (1/Ml_j + 1/Mu_j) / ((1 + xi_j / Ml_j)(1 - xi_j / Mu_j)) (eqs. r_beta, r_d)
//   v     = k_d eps_d                                               (eq. v_des)
//   omega = k_beta r_beta eps_beta / rho_beta(t)                    (eq. wmega_des)
//
// with e_d = d - d_des and e_beta = beta. The guarantee holds in continuous time; at a sampled
// rate a measurement may land on or outside the funnel. Then xi is clamped strictly inside
// (-Ml, Mu) before the logarithm, the sample is flagged, and the output stays finite.
//
// Sampled-data guard (optional, bearing_step_period_s = T > 0): near the funnel edge the barrier's
// local gain k_beta r^2 / rho_beta^2 grows without bound, so in a loop that holds omega for T
// seconds a single noisy sample would rotate the bearing across the whole funnel. The guard caps
// |omega| at |beta| / T, the turn that brings beta to zero in one period. Where the linearized
// loop gain g_beta T is below 1 (the interior of the funnel, see gain_check.hpp) the law already
// satisfies this cap, so the guard changes nothing there; as T -> 0 it vanishes.

#include <cstdint>

#include "platoon/control/performance_function.hpp"
#include "platoon/core/types.hpp"

namespace platoon {

/// Constraint and performance specification (paper Section IV names), SI units.
struct PpcSpec {
  double d_des{0.75};                  ///< desired distance [m]
  double d_col{0.0375};                ///< collision distance [m], d must stay above it
  double d_con{2.0};                   ///< connectivity distance [m] (<= camera range), d must stay below it
  double beta_con{deg2rad(45)};        ///< connectivity bearing [rad] (<= AoV/2), |beta| must stay below it
  double rho_inf_d{0.0625};            ///< steady-state bound of e_d [m]
  double rho_inf_beta{deg2rad(1.15)};  ///< steady-state bound of e_beta [rad]
  double l_d{0.5};                     ///< funnel rate of e_d [1/s]
  double l_beta{0.5};                  ///< funnel rate of e_beta [1/s]
};

/// Gains and actuator limits.
struct PpcGains {
  double k_d{0.3};        ///< distance gain k_d [m/s] (default: the shipped gain, see docs/paper.md "Gains")
  double k_beta{0.0015};  ///< bearing gain k_beta [rad/s] (default: the shipped gain)
  double v_max{0.0};      ///< |v| limit [m/s]; 0 = no saturation
  double omega_max{0.0};  ///< |omega| limit [rad/s]; 0 = no saturation
  /// xi is clamped to [-(1-m) Ml, (1-m) Mu] before the log; m in (0, 1) bounds |eps| and r.
  double xi_margin{1e-6};
  /// Sampled-data guard period T [s]: |omega| <= |beta| / T. 0 = off (the paper's law as is).
  double bearing_step_period_s{0.0};
};

/// Outcome of one control step, in order of severity.
enum class ControlStatus : std::uint8_t {
  ok = 0,               ///< both errors strictly inside their funnels
  outside_funnel_d,     ///< e_d on or outside its funnel: xi_d clamped
  outside_funnel_beta,  ///< e_beta on or outside its funnel: xi_beta clamped
  outside_funnel_both,  ///< both clamped
  invalid_measurement,  ///< NaN/inf or non-positive range: zero command
};

const char* toString(ControlStatus status);

/// Everything one step computed, for logging and tests.
struct PpcOutput {
  Command command;  ///< (v [m/s], omega [rad/s]) after saturation
  ControlStatus status{ControlStatus::ok};
  bool v_saturated{false};         ///< |k_d eps_d| exceeded v_max
  bool omega_saturated{false};     ///< |omega| exceeded omega_max
  bool omega_step_limited{false};  ///< the sampled-data guard capped |omega| at |beta| / T
  double e_d{0.0};                 ///< distance error d - d_des [m]
  double e_beta{0.0};              ///< bearing error beta [rad]
  double rho_d{1.0};               ///< rho_d(t) [-]
  double rho_beta{1.0};            ///< rho_beta(t) [-]
  double xi_d{0.0};                ///< normalized error after clamping [m]
  double xi_beta{0.0};             ///< normalized error after clamping [rad]
  double eps_d{0.0};               ///< transformed error [-]
  double eps_beta{0.0};            ///< transformed error [-]
  double r_beta{0.0};              ///< r_beta(xi_beta) [1/rad]
};

/// Both performance functions at one sample time (eq. PP_rho). Every follower of a platoon has the
/// same specification, so a step evaluates them once for all of its followers.
struct PerformanceAt {
  double t{0.0};         ///< time since the funnel started [s]
  double rho_d{1.0};     ///< rho_d(t) [-]
  double rho_beta{1.0};  ///< rho_beta(t) [-]
};

/// Transformed error eps(xi) = ln((1 + xi/Ml) / (1 - xi/Mu)); requires -Ml < xi < Mu.
double transformedError(double xi, double m_lower, double m_upper);
/// r(xi) = d eps / d xi = (1/Ml + 1/Mu) / ((1 + xi/Ml)(1 - xi/Mu)); requires -Ml < xi < Mu.
double transformedErrorDerivative(double xi, double m_lower, double m_upper);

/// PPC law of one follower. Stateless: the output depends only on (d, beta, t), where t is the
/// time since the funnel started [s].
class PpcController {
 public:
  /// @throws ConfigError if the specification or gains are inconsistent (see validate()).
  PpcController(const PpcSpec& spec, const PpcGains& gains);

  PpcOutput compute(double d, double beta, double t) const;
  /// The same, with the sampled-data guard's period T for this step: the time until the next
  /// sample [s], where it is not the gains' bearing_step_period_s (recorded footage at its own frame
  /// rate, irregular timestamps). Used only when the guard is on; T <= 0 leaves omega uncapped.
  PpcOutput compute(double d, double beta, double t, double step_period_s) const;
  /// The same with the performance functions already evaluated: `rho` from performanceAt() of a
  /// controller with this specification.
  PpcOutput compute(double d, double beta, const PerformanceAt& rho, double step_period_s) const;

  PerformanceAt performanceAt(double t) const;

  const Funnel& funnelD() const { return funnel_d_; }
  const Funnel& funnelBeta() const { return funnel_beta_; }
  const PpcSpec& spec() const { return spec_; }
  const PpcGains& gains() const { return gains_; }

  /// Checks d_col < d_des < d_con, 0 < beta_con < pi/2, rho_inf within (0, max(Ml, Mu)),
  /// positive rates and gains, non-negative limits. @throws ConfigError naming the field.
  static void validate(const PpcSpec& spec, const PpcGains& gains);

 private:
  PpcSpec spec_;
  PpcGains gains_;
  Funnel funnel_d_;
  Funnel funnel_beta_;
  /// 1/Ml and 1/Mu of a funnel: eps and r take them (multiplications, not divisions, on every step).
  struct InverseMargins {
    double lower;
    double upper;
  };
  InverseMargins inverse_d_;
  InverseMargins inverse_beta_;
};

}  // namespace platoon
