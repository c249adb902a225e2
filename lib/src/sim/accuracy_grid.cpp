#include "platoon/core/stats.hpp"
#include "platoon/sim/accuracy_grid.hpp"

#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpSphere.h>

#include <algorithm>
#include <cmath>

#include "platoon/kinematics/unicycle.hpp"

namespace platoon {
namespace {


bool onImage(const CameraModel& c, double u, double v, double margin) {
  return u >= margin - 0.5 && v >= margin - 0.5 && u <= c.width - 0.5 - margin && v <= c.height - 0.5 - margin;
}

}  // namespace

bool markerFullyInView(const CameraModel& camera, const vpHomogeneousMatrix& cMo, const MarkerSpec& marker) {
  if (!(std::hypot(cMo[0][3], cMo[2][3]) < camera.range_m)) return false;
  const double margin = 2.0;
  if (marker.type == MarkerType::sphere) {
    const double R = marker.sphere_radius_m;
    if (!(cMo[2][3] > 2.0 * R)) return false;
    vpSphere s(cMo[0][3], cMo[1][3], cMo[2][3], R);
    s.track(vpHomogeneousMatrix());
    vpImagePoint c;
    double n20 = 0, n11 = 0, n02 = 0;
    vpMeterPixelConversion::convertEllipse(camera.cam, s, c, n20, n11, n02);
    // Extent of the ellipse (p - c)^T S^-1 (p - c) = 4 along u and v: 2 sqrt(n20), 2 sqrt(n02).
    const double du = 2.0 * std::sqrt(n20), dv = 2.0 * std::sqrt(n02);
    return onImage(camera, c.get_u() - du, c.get_v() - dv, margin) && onImage(camera, c.get_u() + du, c.get_v() + dv, margin);
  }
  // A plate seen nearly edge-on is not visible: its normal (o z, away from the viewer) must be
  // within 70 deg of the line of sight.
  const double dist = std::sqrt(cMo[0][3] * cMo[0][3] + cMo[1][3] * cMo[1][3] + cMo[2][3] * cMo[2][3]);
  if ((cMo[0][2] * cMo[0][3] + cMo[1][2] * cMo[1][3] + cMo[2][2] * cMo[2][3]) / dist < std::cos(deg2rad(70))) return false;
  const double h = 0.5 * marker.tag_size_m * aprilTagPlateRatio(marker.tag_family);  // white border included
  for (int k = 0; k < 4; ++k) {
    vpColVector o(4);
    o[0] = (k & 1) ? h : -h, o[1] = (k & 2) ? h : -h, o[2] = 0, o[3] = 1;
    const vpColVector p = cMo * o;
    if (!(p[2] > 0.05)) return false;
    double u = 0, v = 0;
    vpMeterPixelConversion::convertPoint(camera.cam, p[0] / p[2], p[1] / p[2], u, v);
    if (!onImage(camera, u, v, margin)) return false;
  }
  return true;
}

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
          scene.render(I, VehicleState{follower, Command{}, tracker_opt.tag_id + 1}, {VehicleState{pred, Command{}, tracker_opt.tag_id}});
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
