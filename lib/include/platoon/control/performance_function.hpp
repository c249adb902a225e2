#pragma once
// Prescribed performance (paper Section III, eqs. PP_inequalities, PP_rho, Md_Mbeta):
//
//   rho_j(t) = (1 - rho_inf_j / max(Ml_j, Mu_j)) exp(-l_j t) + rho_inf_j / max(Ml_j, Mu_j),   rho_j(0) = 1
//   funnel:    -Ml_j rho_j(t) < e_j(t) < Mu_j rho_j(t)
//
// with Ml_d = d_des - d_col, Mu_d = d_con - d_des and Ml_beta = Mu_beta = beta_con.

namespace platoon {

/// Performance function rho(t): smooth, positive, decreasing from 1 to rho_inf / max(Ml, Mu).
class PerformanceFunction {
 public:
  /// @param rho_inf   steady-state bound rho_inf_j, in the error's unit [m] or [rad]; > 0
  /// @param m_max     max(Ml_j, Mu_j) in the same unit; rho_inf < m_max
  /// @param l         convergence rate l_j [1/s]; > 0
  PerformanceFunction(double rho_inf, double m_max, double l);

  double operator()(double t) const;       ///< rho(t) [-]; t < 0 is treated as t = 0
  double derivative(double t) const;       ///< d rho / dt [1/s]
  double limit() const { return limit_; }  ///< rho(inf) = rho_inf / max(Ml, Mu) [-]
  double rate() const { return l_; }       ///< l [1/s]

  /// First time [s] at which rho(t) - rho(inf) <= fraction * rho(inf) (the transient is over).
  double settlingTime(double fraction) const;

 private:
  double limit_;
  double l_;
};

/// A funnel at one instant t, for checking many errors against the same t.
struct FunnelBounds {
  double lower;  ///< -Ml rho(t) [m] or [rad]
  double upper;  ///< Mu rho(t) [m] or [rad]
  /// Strictly inside: lower < e < upper. NaN is never inside.
  bool contains(double e) const { return e > lower && e < upper; }
};

/// Funnel of one error signal: the performance function and the two constraint margins.
struct Funnel {
  double m_lower;           ///< Ml [m] or [rad], > 0: the error may go down to -Ml rho(t)
  double m_upper;           ///< Mu [m] or [rad], > 0: the error may go up to Mu rho(t)
  PerformanceFunction rho;  ///< rho(t)

  /// Builds the funnel of the paper from Ml, Mu, rho_inf and l (rho uses max(Ml, Mu)).
  static Funnel fromMargins(double m_lower, double m_upper, double rho_inf, double l);

  double lower(double t) const { return -m_lower * rho(t); }  ///< -Ml rho(t)
  double upper(double t) const { return m_upper * rho(t); }   ///< Mu rho(t)
  /// Both bounds from one evaluation of rho(t).
  FunnelBounds at(double t) const {
    const double r = rho(t);
    return FunnelBounds{-m_lower * r, m_upper * r};
  }
  /// Strictly inside: -Ml rho(t) < e < Mu rho(t). NaN is never inside.
  bool contains(double e, double t) const { return at(t).contains(e); }
};

}  // namespace platoon
