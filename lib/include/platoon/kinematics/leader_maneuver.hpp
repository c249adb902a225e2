#pragma once
// The leader's reference motion (v_0(t), omega_0(t)): a sequence of segments, each with a cruise
// speed and a turn profile, joined smoothly so that both signals are continuous (C1) and bounded.
//
//   straight  omega_0 = 0
//   turn      omega_0 = omega * w(tau): w ramps 0 -> 1 -> 0 with half-cosines of ramp_s at both ends
//   s_curve   omega_0 = omega * sin(2 pi tau / T): turns one way, then the other, ends on the
//             starting heading
//
// The speed moves from the previous segment's speed (0 before the first: the leader starts at rest,
// unless start_speed is set) to this segment's speed with a half-cosine over the first ramp_s.
// After the last segment the leader keeps its last speed and drives straight.

#include <string>
#include <vector>

#include "platoon/core/types.hpp"

namespace platoon {

enum class SegmentType { straight, turn, s_curve };

const char* toString(SegmentType type);
/// Parses "straight", "turn" or "s_curve"; returns false on anything else.
bool parseSegmentType(const std::string& name, SegmentType& type);

struct ManeuverSegment {
  SegmentType type{SegmentType::straight};
  double duration_s{1.0};  ///< [s], > 0
  double v{0.0};           ///< cruise speed [m/s]
  double omega{0.0};       ///< peak turn rate [rad/s], > 0 turns left first
};

class LeaderManeuver {
 public:
  /// @throws ConfigError on a non-positive duration, a non-finite value or a negative ramp.
  LeaderManeuver(std::vector<ManeuverSegment> segments, double ramp_s, double start_speed = 0.0);

  Command at(double t) const;  ///< (v_0(t), omega_0(t)); t beyond the end continues straight
  /// True if at() is the same command all over [t0, t1] (0 <= t0 <= t1): a cruise, a turn's steady
  /// part, past the end. A vehicle then moves on one arc, exactly integrated in one step.
  bool constantOver(double t0, double t1) const;
  /// at(t0 + (j + 1/2) h) into out[j] for j < n, h > 0 (the leader's midpoint sub-steps of a period):
  /// when all n lie in one segment, its half-cosines and sine are stepped by rotation instead of
  /// evaluated n times, which rounds by about one unit in the last place per step (within 3e-16 of
  /// at() for 10 sub-steps, 7e-15 for 1000).
  void midpoints(double t0, double h, std::size_t n, Command* out) const;
  double duration() const;     ///< total duration of the segments [s]
  double maxSpeed() const;     ///< bound on |v_0| [m/s]
  double maxTurnRate() const;  ///< bound on |omega_0| [rad/s]
  const std::vector<ManeuverSegment>& segments() const { return segments_; }
  double rampSeconds() const { return ramp_s_; }

 private:
  std::size_t segmentAt(double t) const;    // the segment that holds t (0 <= t < duration())
  double rampOf(std::size_t i) const;       // its ramp [s]: ramp_s, at most half the segment
  double speedBefore(std::size_t i) const;  // the speed it starts from [m/s]

  std::vector<ManeuverSegment> segments_;
  std::vector<double> start_times_;
  double ramp_s_;
  double start_speed_;
};

}  // namespace platoon
