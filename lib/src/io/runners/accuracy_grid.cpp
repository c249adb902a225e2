#include "platoon/io/runners/accuracy_grid.hpp"
#include "platoon/core/stats.hpp"

#include <algorithm>
#include <cmath>

#include "platoon/kinematics/unicycle.hpp"

namespace platoon {

std::vector<AccuracySample> runAccuracyGrid(const CameraModel& camera, const MarkerSpec& marker,
                                            const RenderOptions& render, const TrackerOptions& tracker_opt,
                                            const AccuracyGridSpec& grid) {
  std::vector<AccuracySample> out;
  const CameraMount& mount = grid.camera_mount;
  SceneRenderer scene(camera, render, mount, marker);
  const std::vector<double> yaws = marker.type == MarkerType::apriltag ? grid.yaws_deg : std::vector<double>{0.0};
  vpImage<unsigned char> I;
  const Pose2 follower{};
  auto tracker = makeTracker(camera, mount, marker, tracker_opt);
  for (double r : grid.ranges_m)
    for (double b : grid.bearings_deg)
      for (double y : yaws)
        for (int f = 0; f < grid.frames_per_point; ++f) {
          // Predecessor at (r, b) with heading such that the marker's yaw to the follower is y.
          const Pose2 pred{r * std::cos(deg2rad(b)), r * std::sin(deg2rad(b)), deg2rad(y)};
          const vpHomogeneousMatrix cMo = markerInCamera(follower, pred, mount, marker);
          scene.render(I, VehicleState{follower, Command{}, tracker_opt.tag_id + 1},
                       {VehicleState{pred, Command{}, tracker_opt.tag_id}});
          tracker->reset();  // each frame on its own: no tracking window
          AccuracySample s;
          const RangeBearing truth = rangeBearing(follower, pred);
          s.range_m = truth.range, s.bearing_rad = truth.bearing, s.yaw_rad = deg2rad(y);
          s.fully_in_view = markerFullyInView(camera, cMo, marker);
          s.measured = tracker->track(I);
          out.push_back(s);
        }
  return out;
}

AccuracyStats summarize(const std::vector<AccuracySample>& samples) {
  AccuracyStats st;
  std::vector<double> re, be;
  for (const AccuracySample& s : samples) {
    ++st.samples;
    if (s.fully_in_view) ++st.in_view;
    if (!s.measured.valid()) continue;
    const double rerr = 100.0 * std::abs(s.measured.range - s.range_m) / s.range_m;
    const double berr = rad2deg(std::abs(wrapAngle(s.measured.bearing - s.bearing_rad)));
    st.max_range_err_pct_any = std::max(st.max_range_err_pct_any, rerr);
    if (rerr > 10.0) ++st.gross_errors;
    if (!s.fully_in_view) {
      ++st.valid_not_in_view;
      continue;
    }
    ++st.valid_in_view;
    if (rerr > 10.0) ++st.gross_errors_in_view;
    re.push_back(rerr), be.push_back(berr);
    st.range_err_max_pct = std::max(st.range_err_max_pct, rerr);
    st.bearing_err_max_deg = std::max(st.bearing_err_max_deg, berr);
  }
  st.range_err_median_pct = median(re);
  st.bearing_err_median_deg = median(be);
  return st;
}

}  // namespace platoon
