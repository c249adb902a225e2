#include "platoon/kinematics/leader_maneuver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "platoon/core/config_error.hpp"

namespace platoon {
namespace {

// Half-cosine blend from 0 to 1 over [0, width]: smooth at both ends.
double blend(double tau, double width) {
  if (width <= 0.0 || tau >= width) return 1.0;
  if (tau <= 0.0) return 0.0;
  return 0.5 * (1.0 - std::cos(kPi * tau / width));
}

}  // namespace

const char* toString(SegmentType type) {
  switch (type) {
    case SegmentType::straight: return "straight";
    case SegmentType::turn: return "turn";
    case SegmentType::s_curve: return "s_curve";
  }
  return "unknown";
}

bool parseSegmentType(const std::string& name, SegmentType& type) {
  for (SegmentType t : {SegmentType::straight, SegmentType::turn, SegmentType::s_curve}) {
    if (name == toString(t)) {
      type = t;
      return true;
    }
  }
  return false;
}

LeaderManeuver::LeaderManeuver(std::vector<ManeuverSegment> segments, double ramp_s, double start_speed)
    : segments_(std::move(segments)), ramp_s_(ramp_s), start_speed_(start_speed) {
  if (!(std::isfinite(ramp_s) && ramp_s >= 0.0)) throw ConfigError("leader.ramp_s", "must be >= 0");
  if (!std::isfinite(start_speed)) throw ConfigError("leader.start_speed", "must be finite");
  double t = 0.0;
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    const ManeuverSegment& s = segments_[i];
    std::ostringstream where;
    where << "leader.segments[" << i << "]";
    if (!(std::isfinite(s.duration_s) && s.duration_s > 0.0))
      throw ConfigError(where.str() + ".duration_s", "must be > 0");
    if (!std::isfinite(s.v)) throw ConfigError(where.str() + ".v", "must be finite");
    if (!std::isfinite(s.omega)) throw ConfigError(where.str() + ".omega", "must be finite");
    start_times_.push_back(t);
    t += s.duration_s;
  }
}

double LeaderManeuver::duration() const {
  return segments_.empty() ? 0.0 : start_times_.back() + segments_.back().duration_s;
}

Command LeaderManeuver::at(double t) const {
  if (segments_.empty()) return Command{start_speed_, 0.0};
  if (t >= duration()) return Command{segments_.back().v, 0.0};
  const auto it = std::upper_bound(start_times_.begin(), start_times_.end(), std::max(t, 0.0));
  const std::size_t i = static_cast<std::size_t>(std::distance(start_times_.begin(), it)) - 1;
  const ManeuverSegment& s = segments_[i];
  const double tau = std::max(t, 0.0) - start_times_[i];

  const double v_prev = i == 0 ? start_speed_ : segments_[i - 1].v;
  const double ramp = std::min(ramp_s_, 0.5 * s.duration_s);
  const double dv = s.v - v_prev;
  const double rise = dv != 0.0 || s.type == SegmentType::turn ? blend(tau, ramp) : 1.0;  // only if used
  const double v = v_prev + dv * rise;

  double omega = 0.0;
  switch (s.type) {
    case SegmentType::straight: break;
    case SegmentType::turn: omega = s.omega * rise * blend(s.duration_s - tau, ramp); break;
    case SegmentType::s_curve: omega = s.omega * std::sin(2.0 * kPi * tau / s.duration_s); break;
  }
  return Command{v, omega};
}

double LeaderManeuver::maxSpeed() const {
  double m = std::abs(start_speed_);
  for (const auto& s : segments_) m = std::max(m, std::abs(s.v));
  return m;
}

double LeaderManeuver::maxTurnRate() const {
  double m = 0.0;
  for (const auto& s : segments_)
    if (s.type != SegmentType::straight) m = std::max(m, std::abs(s.omega));
  return m;
}

}  // namespace platoon
