#pragma once
// Both trackers on one frame, as platoon-track runs them (its default marker, mounts and tracker
// options), with a camera of the frame's size and a 90 deg horizontal angle of view. Each frame is
// tracked twice: the second call starts from what the first found (the tracking window). A
// measurement with NaN or inf, or a valid one without a positive range, is a crash.

#include <visp3/core/vpImage.h>

#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <utility>

#include "platoon/io/runners/track_run.hpp"
#include "platoon/perception/marker_tracker.hpp"

namespace platoon::fuzz {

inline void checkMeasurement(const MarkerMeasurement& m) {
  // No NaN or inf out of a public function; a valid range is positive.
  if (!std::isfinite(m.range) || !std::isfinite(m.bearing) || !std::isfinite(m.quality) || !std::isfinite(m.u) ||
      !std::isfinite(m.v) || (m.valid() && !(m.range > 0.0)))
    __builtin_trap();
}

inline void trackWithEach(const vpImage<unsigned char>& I) {
  // Building an AprilTag detector costs more than tracking a small frame: the trackers of the last
  // few frame sizes are kept, and reset before each frame.
  using Pair = std::array<std::unique_ptr<MarkerTracker>, 2>;
  static std::map<std::pair<unsigned, unsigned>, Pair> cache;
  const std::pair<unsigned, unsigned> size{I.getWidth(), I.getHeight()};
  if (!cache.count(size)) {
    if (cache.size() >= 16) cache.clear();
    const TrackOptions defaults;
    CameraModel camera;
    camera.width = size.first;
    camera.height = size.second;
    const double half_width = 0.5 * camera.width;
    camera.cam.initPersProjWithoutDistortion(half_width, half_width, half_width, 0.5 * camera.height);
    camera.range_m = defaults.range_m;
    Pair& trackers = cache[size];
    for (std::size_t k = 0; k < trackers.size(); ++k) {
      MarkerSpec marker = defaults.marker;
      marker.type = k == 0 ? MarkerType::apriltag : MarkerType::sphere;
      trackers[k] = makeTracker(camera, defaults.mount, marker, defaults.tracker);
    }
  }
  for (auto& tracker : cache.at(size)) {
    tracker->reset();
    checkMeasurement(tracker->track(I));
    checkMeasurement(tracker->track(I));
  }
}

}  // namespace platoon::fuzz
