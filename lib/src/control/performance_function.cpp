#include "platoon/control/performance_function.hpp"

#include <algorithm>
#include <cmath>

namespace platoon {

PerformanceFunction::PerformanceFunction(double rho_inf, double m_max, double l) : limit_(rho_inf / m_max), l_(l) {}

double PerformanceFunction::operator()(double t) const {
  return (1.0 - limit_) * std::exp(-l_ * std::max(t, 0.0)) + limit_;
}

double PerformanceFunction::derivative(double t) const {
  return -l_ * (1.0 - limit_) * std::exp(-l_ * std::max(t, 0.0));
}

double PerformanceFunction::settlingTime(double fraction) const {
  // (1 - limit) exp(-l t) = fraction * limit
  const double ratio = (1.0 - limit_) / (fraction * limit_);
  return ratio <= 1.0 ? 0.0 : std::log(ratio) / l_;
}

Funnel Funnel::fromMargins(double m_lower, double m_upper, double rho_inf, double l) {
  return Funnel{m_lower, m_upper, PerformanceFunction(rho_inf, std::max(m_lower, m_upper), l)};
}

}  // namespace platoon
