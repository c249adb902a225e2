#include "platoon/kinematics/leader_maneuver.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "platoon/core/config_error.hpp"

namespace platoon {
namespace {

// Half-cosine blend from 0 to 1 over [0, width], 0.5 (1 - cos(pi tau / width)): smooth at both ends.
// cos_of_angle() gives that cosine; it is asked for only inside the ramp.
template <class Cos>
double blend(double tau, double width, Cos cos_of_angle) {
  if (width <= 0.0 || tau >= width) return 1.0;
  if (tau <= 0.0) return 0.0;
  return 0.5 * (1.0 - cos_of_angle());
}

// The command tau [s] into segment s. trig gives cos(pi tau / ramp), cos(pi (T - tau) / ramp) and
// sin(2 pi tau / T) (T: the segment's duration), each asked for only where it is used.
template <class Trig>
Command segmentCommand(const ManeuverSegment& s, double v_prev, double ramp, double tau, const Trig& trig) {
  const double dv = s.v - v_prev;
  const double rise =
      dv != 0.0 || s.type == SegmentType::turn ? blend(tau, ramp, [&] { return trig.cosRise(tau); }) : 1.0;
  const double v = v_prev + dv * rise;
  double omega = 0.0;
  switch (s.type) {
    case SegmentType::straight: break;
    case SegmentType::turn:
      omega = s.omega * rise * blend(s.duration_s - tau, ramp, [&] { return trig.cosFall(tau); });
      break;
    case SegmentType::s_curve: omega = s.omega * trig.sinWave(tau); break;
  }
  return Command{v, omega};
}

// The cosines and the sine evaluated at tau.
struct DirectTrig {
  double ramp, duration;
  double cosRise(double tau) const { return std::cos(kPi * tau / ramp); }
  double cosFall(double tau) const { return std::cos(kPi * (duration - tau) / ramp); }
  double sinWave(double tau) const { return std::sin(2.0 * kPi * tau / duration); }
};

// cos and sin of a0 + j da for j = 0, 1, ..., by rotation (two trigonometric calls in all).
class SteppedAngle {
 public:
  SteppedAngle() = default;
  SteppedAngle(double a0, double da) : c_(std::cos(a0)), s_(std::sin(a0)), dc_(std::cos(da)), ds_(std::sin(da)) {}
  double cos() const { return c_; }
  double sin() const { return s_; }
  void next() {
    const double c = c_ * dc_ - s_ * ds_;
    s_ = s_ * dc_ + c_ * ds_;
    c_ = c;
  }

 private:
  double c_{1.0}, s_{0.0}, dc_{1.0}, ds_{0.0};
};

// The same at tau0 + j h, stepped (a rotation's rounding grows by about one unit in the last place
// per step). Only the angles the segment uses are set up: `ramps` if its speed or rate blends in.
class SteppedTrig {
 public:
  SteppedTrig(const ManeuverSegment& s, bool ramps, double ramp, double tau0, double h) {
    if (ramps && ramp > 0.0) {
      rise_ = SteppedAngle(kPi * tau0 / ramp, kPi * h / ramp);
      if (s.type == SegmentType::turn) fall_ = SteppedAngle(kPi * (s.duration_s - tau0) / ramp, -kPi * h / ramp);
    }
    if (s.type == SegmentType::s_curve)
      wave_ = SteppedAngle(2.0 * kPi * tau0 / s.duration_s, 2.0 * kPi * h / s.duration_s);
  }
  double cosRise(double) const { return rise_.cos(); }
  double cosFall(double) const { return fall_.cos(); }
  double sinWave(double) const { return wave_.sin(); }
  void next() {
    rise_.next();
    fall_.next();
    wave_.next();
  }

 private:
  SteppedAngle rise_, fall_, wave_;
};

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

std::size_t LeaderManeuver::segmentAt(double t) const {
  const auto it = std::upper_bound(start_times_.begin(), start_times_.end(), t);
  return static_cast<std::size_t>(std::distance(start_times_.begin(), it)) - 1;
}

double LeaderManeuver::rampOf(std::size_t i) const { return std::min(ramp_s_, 0.5 * segments_[i].duration_s); }

double LeaderManeuver::speedBefore(std::size_t i) const { return i == 0 ? start_speed_ : segments_[i - 1].v; }

Command LeaderManeuver::at(double t) const {
  if (segments_.empty()) return Command{start_speed_, 0.0};
  if (t >= duration()) return Command{segments_.back().v, 0.0};
  const std::size_t i = segmentAt(std::max(t, 0.0));
  const ManeuverSegment& s = segments_[i];
  const double ramp = rampOf(i);
  return segmentCommand(s, speedBefore(i), ramp, std::max(t, 0.0) - start_times_[i], DirectTrig{ramp, s.duration_s});
}

void LeaderManeuver::midpoints(double t0, double h, std::size_t n, Command* out) const {
  const auto sample = [&](std::size_t j) { return t0 + (static_cast<double>(j) + 0.5) * h; };
  if (n == 0) return;
  const double first = sample(0), last = sample(n - 1);
  const bool inside = !segments_.empty() && first >= 0.0 && last < duration();
  const std::size_t i = inside ? segmentAt(first) : 0;
  if (!inside || !(last < start_times_[i] + segments_[i].duration_s)) {
    for (std::size_t j = 0; j < n; ++j) out[j] = at(sample(j));  // several segments, or none
    return;
  }
  const ManeuverSegment& s = segments_[i];
  const double ramp = rampOf(i), v_prev = speedBefore(i);
  SteppedTrig trig(s, s.v != v_prev || s.type == SegmentType::turn, ramp, first - start_times_[i], h);
  for (std::size_t j = 0; j < n; ++j, trig.next())
    out[j] = segmentCommand(s, v_prev, ramp, sample(j) - start_times_[i], trig);
}

bool LeaderManeuver::constantOver(double t0, double t1) const {
  if (segments_.empty() || t0 >= duration()) return true;
  if (!(t0 >= 0.0 && t1 >= t0)) return false;
  const std::size_t i = segmentAt(t0);
  const ManeuverSegment& s = segments_[i];
  const double tau0 = t0 - start_times_[i], tau1 = t1 - start_times_[i];
  if (tau1 > s.duration_s) return false;  // into the next segment
  const double ramp = rampOf(i);
  switch (s.type) {
    case SegmentType::straight: return s.v == speedBefore(i) || tau0 >= ramp;
    case SegmentType::turn: return tau0 >= ramp && s.duration_s - tau1 >= ramp;  // the blends at 1
    case SegmentType::s_curve: return false;
  }
  return false;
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
