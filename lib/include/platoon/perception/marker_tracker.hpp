#pragma once
// A tracker turns one image into a measurement of the predecessor: range and bearing of its
// reference point in the follower's body frame (mounting undone, see camera/mounting.hpp), or a
// reason why there is none. It never returns a wrong value when it can tell: a marker cut by the
// image border, beyond the camera range, or of implausible shape is reported as not visible.

#include <visp3/core/vpImage.h>

#include <cstdint>
#include <memory>
#include <string>

#include "platoon/camera/camera_model.hpp"
#include "platoon/camera/mounting.hpp"

namespace platoon {

enum class TrackStatus : std::uint8_t {
  ok,                 ///< measurement valid
  not_found,          ///< no candidate in the image
  cut_by_border,      ///< the marker touches the image border
  out_of_range,       ///< found, but beyond the camera range
  implausible_shape,  ///< a blob whose outline does not fit a sphere's image
  pose_ambiguous,     ///< tag pose flip could not be resolved
};
const char* toString(TrackStatus status);

struct MarkerMeasurement {
  TrackStatus status{TrackStatus::not_found};
  double range{0.0};    ///< d [m], predecessor reference point, follower body frame
  double bearing{0.0};  ///< beta [rad], > 0 to the left
  double quality{0.0};  ///< [0, 1], 1 = clean fit
  double u{0.0}, v{0.0};///< image location of the marker centre [px]
  double marker_x{0.0}, marker_y{0.0}, marker_z{0.0};  ///< marker centre, camera frame [m]
  bool valid() const { return status == TrackStatus::ok; }
};

class MarkerTracker {
 public:
  virtual ~MarkerTracker() = default;
  virtual MarkerMeasurement track(const vpImage<unsigned char>& I) = 0;
  /// Forgets what earlier frames taught it (a tracking window), as after a cut in the footage.
  virtual void reset() {}
  virtual std::string name() const = 0;
};

struct TrackerOptions {
  // AprilTag
  int tag_id{0};                    ///< the predecessor's id (other ids are ignored)
  std::string pose_method{"vvs"};   ///< homography | vvs | ortho_iteration
  double quad_decimate{2.0};        ///< >= 1; 2 keeps noisy 640x480 frames near 2 ms
  double quad_sigma{0.8};           ///< Gaussian blur before quad detection [px]
  // Sphere
  double min_area_px{12.0};         ///< smallest blob considered [px^2]
  double min_contrast{20.0};        ///< bright class minus dark class, below which nothing is there [grey levels]
  double max_fit_rms_px{0.6};       ///< outline fit residual above which the blob is rejected [px]
  double max_minor_axis_error{0.1}; ///< relative misfit of the minor axis against a sphere's image
  int border_margin_px{2};          ///< a marker closer than this to the border is "cut"
};

/// Makes the tracker for the marker type. @throws ConfigError on bad options (family, method).
std::unique_ptr<MarkerTracker> makeTracker(const CameraModel& camera, const CameraMount& mount,
                                           const MarkerSpec& marker, const TrackerOptions& options);

}  // namespace platoon
