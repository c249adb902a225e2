#pragma once
// A sensor turns the true vehicle states into what one follower's camera reports about its
// predecessor. The ideal sensor is geometric; the image sensor (render -> track) implements the
// same interface, so the closed loop does not know which one it runs.

#include <cstddef>
#include <string>
#include <vector>

#include "platoon/core/types.hpp"

namespace platoon {

class Sensor {
 public:
  virtual ~Sensor() = default;
  /// Measurement of vehicle `follower - 1` by vehicle `follower` (1 <= follower < poses.size()).
  /// @param poses all vehicle poses at time t, poses[0] is the leader; vehicles further ahead may
  ///              matter to an image sensor (they can appear in the picture)
  /// @param commands the (v, omega) each vehicle applies at time t, same indexing (an image sensor
  ///              integrates its exposure along them)
  /// @param t     time [s]
  virtual Measurement measure(const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                              std::size_t follower, double t) = 0;
  /// Every follower's measurement at t: out[i - 1] = measure(poses, commands, i, t), called for
  /// i = 1..N in turn (N = poses.size() - 1). An image sensor takes them concurrently, with the same
  /// values: its cameras share no state.
  /// @param truth truth[i - 1] = rangeBearing(poses[i], poses[i - 1]) up to rounding (the closed loop
  ///              computes it from its carried headings, within 2e-12 of headingOf(phi)), which it has
  ///              for its log already: a geometric sensor measures from it instead of computing it again
  virtual void measureAll(const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                          [[maybe_unused]] const std::vector<RangeBearing>& truth, double t,
                          std::vector<Measurement>& out) {
    out.resize(poses.size() - 1);
    for (std::size_t i = 1; i < poses.size(); ++i) out[i - 1] = measure(poses, commands, i, t);
  }
  /// Short name for logs and summaries ("ideal", "image").
  virtual std::string name() const = 0;
};

/// Per-frame costs of an image sensor [ms] (empty for sensors without images).
struct SensorTiming {
  std::vector<double> render_ms;
  std::vector<double> track_ms;
};

}  // namespace platoon
