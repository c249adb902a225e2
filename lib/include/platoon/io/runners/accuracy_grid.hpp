#pragma once
// Tracker accuracy against ground truth on rendered frames: the predecessor is placed at each
// (range, bearing, marker yaw) of a grid in front of a follower at the origin, rendered with noise,
// tracked, and the estimate compared with the true (d, beta). "Fully in view" means the marker's
// whole image lies on the frame (its projected outline, with a 2 px margin) and within range.
// The render options choose the world: the grey void (markers only), or the room, where the
// predecessor's body stands on the floor in front of the walls.

#include <vector>

#include "platoon/perception/marker_tracker.hpp"
#include "platoon/render/marker_visibility.hpp"
#include "platoon/render/renderer.hpp"

namespace platoon {

struct AccuracyGridSpec {
  std::vector<double> ranges_m{0.3, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 1.95};
  std::vector<double> bearings_deg{-40, -30, -20, -10, 0, 10, 20, 30, 40};
  std::vector<double> yaws_deg{-30, -15, 0, 15, 30};  ///< marker yaw relative to the follower (tags)
  int frames_per_point{2};                            ///< independent noise draws per grid point
  CameraMount camera_mount{};                         ///< the follower's camera (the marker's mount is in its spec)
};

struct AccuracySample {
  double range_m{0}, bearing_rad{0}, yaw_rad{0};  ///< truth
  bool fully_in_view{false};
  MarkerMeasurement measured;
};

struct AccuracyStats {
  std::size_t samples{0}, in_view{0}, valid_in_view{0}, valid_not_in_view{0};
  std::size_t gross_errors{0};                           ///< valid measurements (anywhere) with range off by > 10 %
  std::size_t gross_errors_in_view{0};                   ///< the same, over the fully-in-view samples
  double range_err_median_pct{0}, range_err_max_pct{0};  ///< over valid, fully-in-view samples
  double bearing_err_median_deg{0}, bearing_err_max_deg{0};
  double max_range_err_pct_any{0};  ///< over every valid sample
};

std::vector<AccuracySample> runAccuracyGrid(const CameraModel& camera, const MarkerSpec& marker,
                                            const RenderOptions& render, const TrackerOptions& tracker,
                                            const AccuracyGridSpec& grid);

AccuracyStats summarize(const std::vector<AccuracySample>& samples);

}  // namespace platoon
