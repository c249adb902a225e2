#include "platoon/control/ppc_controller.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "platoon/core/config_error.hpp"

namespace platoon {
namespace {

void require(bool ok, const char* field, const std::string& what, double value) {
  if (ok) return;
  std::ostringstream msg;
  msg << what << " (got " << value << ")";
  throw ConfigError(field, msg.str());
}

// Clamps xi to [-(1-m) Ml, (1-m) Mu]; returns true when xi was on or beyond the funnel edge.
bool clampInside(double& xi, double m_lower, double m_upper, double margin) {
  const bool outside = !(xi > -m_lower && xi < m_upper);
  xi = std::clamp(xi, -(1.0 - margin) * m_lower, (1.0 - margin) * m_upper);
  return outside;
}

double saturate(double value, double limit, bool& saturated) {
  saturated = limit > 0.0 && std::abs(value) > limit;
  return saturated ? std::copysign(limit, value) : value;
}

}  // namespace

const char* toString(ControlStatus status) {
  switch (status) {
    case ControlStatus::ok: return "ok";
    case ControlStatus::outside_funnel_d: return "outside_funnel_d";
    case ControlStatus::outside_funnel_beta: return "outside_funnel_beta";
    case ControlStatus::outside_funnel_both: return "outside_funnel_both";
    case ControlStatus::invalid_measurement: return "invalid_measurement";
  }
  return "unknown";
}

namespace {
// eps for xi >= 0, given 1/Ml and 1/Mu: (1 + a) / (1 - b) = 1 + (a + b) / (1 - b), one log1p with full
// relative precision near xi = 0, where eps is nearly linear; 1 - b is exact near the upper edge
// (b >= 1/2).
double epsOfNonNegative(double xi, double inv_lower, double inv_upper) {
  const double a = xi * inv_lower, b = xi * inv_upper;
  return std::log1p((a + b) / (1.0 - b));
}

// eps(-xi; Ml, Mu) = -eps(xi; Mu, Ml): a negative error is the non-negative one of the swapped
// margins, so eps is exactly odd when Ml = Mu (one log1p instead of two). Within half of each
// margin its error is at most 4.6e-16 relative (4.2e-16 dividing by the margins instead of
// multiplying by their inverses), against log1p in long double over 8e6 draws of four margins.
double eps(double xi, double inv_lower, double inv_upper) {
  return xi < 0.0 ? -epsOfNonNegative(-xi, inv_upper, inv_lower) : epsOfNonNegative(xi, inv_lower, inv_upper);
}

double epsDerivative(double xi, double inv_lower, double inv_upper) {
  return (inv_lower + inv_upper) / ((1.0 + xi * inv_lower) * (1.0 - xi * inv_upper));
}
}  // namespace

double transformedError(double xi, double m_lower, double m_upper) { return eps(xi, 1.0 / m_lower, 1.0 / m_upper); }

double transformedErrorDerivative(double xi, double m_lower, double m_upper) {
  return epsDerivative(xi, 1.0 / m_lower, 1.0 / m_upper);
}

void PpcController::validate(const PpcSpec& s, const PpcGains& g) {
  require(std::isfinite(s.d_col) && s.d_col > 0.0, "d_col", "must be > 0", s.d_col);
  require(std::isfinite(s.d_des) && s.d_des > s.d_col, "d_des", "must be > d_col", s.d_des);
  require(std::isfinite(s.d_con) && s.d_con > s.d_des, "d_con", "must be > d_des", s.d_con);
  require(std::isfinite(s.beta_con) && s.beta_con > 0.0 && s.beta_con < kPi / 2, "beta_con", "must be in (0, 90) deg",
          rad2deg(s.beta_con));
  const double m_max_d = std::max(s.d_des - s.d_col, s.d_con - s.d_des);
  require(std::isfinite(s.rho_inf_d) && s.rho_inf_d > 0.0 && s.rho_inf_d < m_max_d, "rho_inf_d",
          "must be in (0, max(d_des - d_col, d_con - d_des))", s.rho_inf_d);
  require(std::isfinite(s.rho_inf_beta) && s.rho_inf_beta > 0.0 && s.rho_inf_beta < s.beta_con, "rho_inf_beta",
          "must be in (0, beta_con)", rad2deg(s.rho_inf_beta));
  require(std::isfinite(s.l_d) && s.l_d > 0.0, "l_d", "must be > 0", s.l_d);
  require(std::isfinite(s.l_beta) && s.l_beta > 0.0, "l_beta", "must be > 0", s.l_beta);
  require(std::isfinite(g.k_d) && g.k_d > 0.0, "k_d", "must be > 0", g.k_d);
  require(std::isfinite(g.k_beta) && g.k_beta > 0.0, "k_beta", "must be > 0", g.k_beta);
  require(std::isfinite(g.v_max) && g.v_max >= 0.0, "v_max", "must be >= 0 (0 = no limit)", g.v_max);
  require(std::isfinite(g.omega_max) && g.omega_max >= 0.0, "omega_max", "must be >= 0 (0 = no limit)", g.omega_max);
  require(g.xi_margin > 0.0 && g.xi_margin < 1.0, "xi_margin", "must be in (0, 1)", g.xi_margin);
  require(std::isfinite(g.bearing_step_period_s) && g.bearing_step_period_s >= 0.0, "bearing_step_period_s",
          "must be >= 0 (0 = off)", g.bearing_step_period_s);
}

PpcController::PpcController(const PpcSpec& spec, const PpcGains& gains)
    : spec_((validate(spec, gains), spec)),
      gains_(gains),
      funnel_d_(Funnel::fromMargins(spec.d_des - spec.d_col, spec.d_con - spec.d_des, spec.rho_inf_d, spec.l_d)),
      funnel_beta_(Funnel::fromMargins(spec.beta_con, spec.beta_con, spec.rho_inf_beta, spec.l_beta)),
      inverse_d_{1.0 / funnel_d_.m_lower, 1.0 / funnel_d_.m_upper},
      inverse_beta_{1.0 / funnel_beta_.m_lower, 1.0 / funnel_beta_.m_upper} {}

PpcOutput PpcController::compute(double d, double beta, double t) const {
  return compute(d, beta, t, gains_.bearing_step_period_s);
}

PpcOutput PpcController::compute(double d, double beta, double t, double step_period_s) const {
  return compute(d, beta, performanceAt(t), step_period_s);
}

PerformanceAt PpcController::performanceAt(double t) const {
  return PerformanceAt{t, funnel_d_.rho(t), funnel_beta_.rho(t)};
}

PpcOutput PpcController::compute(double d, double beta, const PerformanceAt& rho, double step_period_s) const {
  PpcOutput out;
  if (!std::isfinite(d) || !std::isfinite(beta) || !std::isfinite(rho.t) || d <= 0.0) {
    out.status = ControlStatus::invalid_measurement;  // zero command: never act on garbage
    return out;
  }
  out.e_d = d - spec_.d_des;
  out.e_beta = beta;
  out.rho_d = rho.rho_d;
  out.rho_beta = rho.rho_beta;

  out.xi_d = out.e_d / out.rho_d;
  out.xi_beta = out.e_beta / out.rho_beta;
  const bool out_d = clampInside(out.xi_d, funnel_d_.m_lower, funnel_d_.m_upper, gains_.xi_margin);
  const bool out_beta = clampInside(out.xi_beta, funnel_beta_.m_lower, funnel_beta_.m_upper, gains_.xi_margin);
  out.status = out_d && out_beta ? ControlStatus::outside_funnel_both
               : out_d           ? ControlStatus::outside_funnel_d
               : out_beta        ? ControlStatus::outside_funnel_beta
                                 : ControlStatus::ok;

  out.eps_d = eps(out.xi_d, inverse_d_.lower, inverse_d_.upper);
  out.eps_beta = eps(out.xi_beta, inverse_beta_.lower, inverse_beta_.upper);
  out.r_beta = epsDerivative(out.xi_beta, inverse_beta_.lower, inverse_beta_.upper);

  const double v = gains_.k_d * out.eps_d;                                  // eq. (v_des)
  double omega = gains_.k_beta * out.r_beta * out.eps_beta / out.rho_beta;  // eq. (wmega_des)
  if (gains_.bearing_step_period_s > 0.0 && step_period_s > 0.0) {
    const double one_step = std::abs(beta) / step_period_s;
    out.omega_step_limited = std::abs(omega) > one_step;
    if (out.omega_step_limited) omega = std::copysign(one_step, omega);
  }
  out.command.v = saturate(v, gains_.v_max, out.v_saturated);
  out.command.omega = saturate(omega, gains_.omega_max, out.omega_saturated);
  return out;
}

}  // namespace platoon
