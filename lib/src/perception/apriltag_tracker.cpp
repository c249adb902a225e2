#include "platoon/perception/apriltag_tracker.hpp"

#include <visp3/core/vpMeterPixelConversion.h>

#include <algorithm>
#include <cmath>

#include "platoon/core/config_error.hpp"
#include "platoon/perception/sphere_tracker.hpp"

namespace platoon {
namespace {

vpDetectorAprilTag::vpAprilTagFamily family(const std::string& f) {
  if (f == "36h11") return vpDetectorAprilTag::TAG_36h11;
  if (f == "25h9") return vpDetectorAprilTag::TAG_25h9;
  if (f == "16h5") return vpDetectorAprilTag::TAG_16h5;
  if (f == "standard41h12") return vpDetectorAprilTag::TAG_STANDARD41h12;
  throw ConfigError("marker.tag_family", "unknown AprilTag family '" + f + "' (36h11, 25h9, 16h5, standard41h12)");
}

vpDetectorAprilTag::vpPoseEstimationMethod poseMethod(const std::string& m) {
  if (m == "homography") return vpDetectorAprilTag::HOMOGRAPHY;
  if (m == "vvs") return vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS;
  if (m == "ortho_iteration") return vpDetectorAprilTag::HOMOGRAPHY_ORTHOGONAL_ITERATION;
  throw ConfigError("tracker.pose_method", "unknown pose method '" + m + "' (homography, vvs, ortho_iteration)");
}

// ViSP's tag frame (y up, z towards the viewer) to ours (y down, z into the plate).
vpHomogeneousMatrix toPlatoonFrame(const vpHomogeneousMatrix& cMo_visp) {
  return cMo_visp * vpHomogeneousMatrix(0, 0, 0, kPi, 0, 0);
}

// The same camera with its principal point moved by (du, dv) pixels.
vpCameraParameters shifted(const vpCameraParameters& c, double du, double dv) {
  vpCameraParameters s;
  if (c.get_projModel() == vpCameraParameters::perspectiveProjWithDistortion)
    s.initPersProjWithDistortion(c.get_px(), c.get_py(), c.get_u0() + du, c.get_v0() + dv, c.get_kud(), c.get_kdu());
  else
    s.initPersProjWithoutDistortion(c.get_px(), c.get_py(), c.get_u0() + du, c.get_v0() + dv);
  return s;
}

// |camera-frame y of the plate normal|: 0 for a vertical plate seen by a level camera.
double tilt(const vpHomogeneousMatrix& cMo) { return std::abs(cMo[1][2]); }

}  // namespace

const char* toString(TrackStatus s) {
  switch (s) {
    case TrackStatus::ok: return "ok";
    case TrackStatus::not_found: return "not_found";
    case TrackStatus::cut_by_border: return "cut_by_border";
    case TrackStatus::out_of_range: return "out_of_range";
    case TrackStatus::implausible_shape: return "implausible_shape";
    case TrackStatus::pose_ambiguous: return "pose_ambiguous";
  }
  return "unknown";
}

AprilTagTracker::AprilTagTracker(const CameraModel& camera, const CameraMount& mount, const MarkerSpec& marker,
                                 const TrackerOptions& options)
    : camera_(camera), mount_(mount), marker_(marker), opt_(options),
      detector_(family(marker.tag_family), poseMethod(options.pose_method)) {
  if (!(options.quad_decimate >= 1.0)) throw ConfigError("tracker.quad_decimate", "must be >= 1");
  if (!(options.quad_sigma >= 0.0)) throw ConfigError("tracker.quad_sigma", "must be >= 0");
  detector_.setAprilTagQuadDecimate(static_cast<float>(options.quad_decimate));
  detector_.setAprilTagQuadSigma(static_cast<float>(options.quad_sigma));
  detector_.setAprilTagNbThreads(1);
  detector_cam_ = shifted(camera.cam, 0.5, 0.5);  // AprilTag's pixel centres are at +0.5
}

MarkerMeasurement AprilTagTracker::track(const vpImage<unsigned char>& I) {
  const int W = static_cast<int>(I.getWidth()), H = static_cast<int>(I.getHeight());
  MarkerMeasurement m;
  if (have_last_) {
    const double grow = std::max(24.0, 0.5 * std::max(last_right_ - last_left_, last_bottom_ - last_top_));
    m = trackIn(I, std::max(0, static_cast<int>(last_left_ - grow)), std::max(0, static_cast<int>(last_top_ - grow)),
                std::min(W, static_cast<int>(last_right_ + grow) + 1), std::min(H, static_cast<int>(last_bottom_ + grow) + 1));
  }
  if (!m.valid()) m = trackIn(I, 0, 0, W, H);
  have_last_ = m.valid();
  return m;
}

MarkerMeasurement AprilTagTracker::trackIn(const vpImage<unsigned char>& I, int left, int top, int right, int bottom) {
  MarkerMeasurement out;
  const bool whole = left == 0 && top == 0 && right == static_cast<int>(I.getWidth()) &&
                     bottom == static_cast<int>(I.getHeight());
  // detect() takes a non-const image in ViSP 3.5: always hand it our own copy (or crop).
  window_.resize(static_cast<unsigned>(bottom - top), static_cast<unsigned>(right - left));
  for (int r = top; r < bottom; ++r) std::copy(I[r] + left, I[r] + right, window_[r - top]);
  const vpCameraParameters cam = whole ? detector_cam_ : shifted(detector_cam_, -left, -top);  // window coordinates
  std::vector<vpHomogeneousMatrix> poses, poses2;
  std::vector<double> err, err2;
  detector_.detect(window_, marker_.tag_size_m, cam, poses, &poses2, &err, &err2);
  const std::vector<int> ids = detector_.getTagsId();
  const auto corners = detector_.getTagsCorners();
  for (std::size_t i = 0; i < ids.size() && i < poses.size(); ++i) {
    if (ids[i] != opt_.tag_id) continue;
    double cu = 0, cv = 0;
    bool cut = false;
    const double m = opt_.border_margin_px;
    double l = 1e9, t = 1e9, r = -1e9, b = -1e9;
    for (const vpImagePoint& p : corners[i]) {
      const double u = p.get_u() - 0.5 + left, v = p.get_v() - 0.5 + top;  // ViSP convention, full image
      cu += 0.25 * u, cv += 0.25 * v;
      l = std::min(l, u), t = std::min(t, v), r = std::max(r, u), b = std::max(b, v);
      cut = cut || u < m || v < m || u > I.getWidth() - 1.0 - m || v > I.getHeight() - 1.0 - m;
    }
    out.u = cu, out.v = cv;
    if (cut) {
      out.status = TrackStatus::cut_by_border;
      return out;
    }
    last_left_ = l, last_top_ = t, last_right_ = r, last_bottom_ = b;
    vpHomogeneousMatrix cMo = toPlatoonFrame(poses[i]);
    const double e1 = err[i], e2 = i < err2.size() ? err2[i] : INFINITY;
    if (std::isfinite(e2) && i < poses2.size()) {
      const vpHomogeneousMatrix alt = toPlatoonFrame(poses2[i]);
      // Close residuals: the plate stands vertical on its vehicle, take the more vertical one.
      if (e2 < 3.0 * e1 && tilt(alt) < tilt(cMo)) cMo = alt;
    }
    out.marker_x = cMo[0][3], out.marker_y = cMo[1][3], out.marker_z = cMo[2][3];
    if (!(std::hypot(cMo[0][3], cMo[2][3]) < camera_.range_m)) {
      out.status = TrackStatus::out_of_range;
      return out;
    }
    const RangeBearing rb = predecessorFromMarker(cMo, mount_, marker_);
    out.status = TrackStatus::ok;
    out.range = rb.range;
    out.bearing = rb.bearing;
    out.quality = 1.0 / (1.0 + 1e5 * e1);  // e1: ViSP's residual, ~1e-7 for a clean detection
    return out;
  }
  return out;  // not_found
}

std::unique_ptr<MarkerTracker> makeTracker(const CameraModel& camera, const CameraMount& mount,
                                           const MarkerSpec& marker, const TrackerOptions& options) {
  if (marker.type == MarkerType::apriltag) return std::make_unique<AprilTagTracker>(camera, mount, marker, options);
  return std::make_unique<SphereTracker>(camera, mount, marker, options);
}

}  // namespace platoon
