#pragma once
// A tracker turns one image into a measurement of the predecessor: range and bearing of its
// reference point in the follower's body frame (mounting undone, see camera/mounting.hpp), or a
// reason why there is none. It never returns a wrong value when it can tell: a marker cut by the
// image border, beyond the camera range, or of implausible shape is reported as not visible.

#include <visp3/core/vpImage.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "platoon/camera/camera_model.hpp"
#include "platoon/camera/mounting.hpp"
#include "platoon/perception/tracker_options.hpp"

namespace platoon {

enum class TrackStatus : std::uint8_t {
  ok,                 ///< measurement valid
  not_found,          ///< no candidate in the image
  cut_by_border,      ///< the marker touches the image border
  out_of_range,       ///< found and measured (range, bearing, quality filled), but beyond the camera range
  implausible_shape,  ///< a blob whose outline does not fit a sphere's image
  pose_ambiguous,     ///< tag pose flip could not be resolved, or its corners fit no square's image
};
const char* toString(TrackStatus status);

/// Where a tracker saw its marker in the image, for overlays.
struct ImageOutline {
  enum class Shape : std::uint8_t { none, ellipse, quad };
  Shape shape{Shape::none};
  double u{0.0}, v{0.0};                           ///< ellipse: centre [px]
  double semi_major{0.0}, semi_minor{0.0};         ///< ellipse: semi-axes [px]
  double angle{0.0};                               ///< ellipse: major axis from the u axis towards +v [rad]
  std::array<std::array<double, 2>, 4> corners{};  ///< quad: the tag's corners (u, v) [px], in order around it
};

/// A measurement is one only when valid() (status ok). With out_of_range, range, bearing and quality
/// are filled too (a replay shows where the marker was), but no controller may act on them.
struct MarkerMeasurement {
  TrackStatus status{TrackStatus::not_found};
  double range{0.0};      ///< d [m], predecessor reference point, follower body frame (ok, out_of_range)
  double bearing{0.0};    ///< beta [rad], > 0 to the left (ok, out_of_range)
  double quality{0.0};    ///< [0, 1], 1 = clean fit
  double u{0.0}, v{0.0};  ///< image location of the marker centre [px]
  double marker_x{0.0}, marker_y{0.0}, marker_z{0.0};  ///< marker centre, camera frame [m]
  ImageOutline outline;  ///< the fitted outline or the tag's corners (ok, out_of_range, and refused fits)
  bool valid() const { return status == TrackStatus::ok; }
};

/// Tracking a marker from frame to frame: after a detection, the next frame is searched first in a
/// window around it (window(), trackWindow()); where that fails, or without a track, the whole frame
/// is searched (acquire()). track() does both on a whole frame. A camera with ROI readout renders
/// the window alone for trackWindow(), and the whole frame only when acquire() needs it: the
/// measurement is the same as track()'s, as trackWindow() reads no pixel outside window().
class MarkerTracker {
 public:
  virtual ~MarkerTracker() = default;
  /// The measurement in a whole frame I.
  MarkerMeasurement track(const vpImage<unsigned char>& I) {
    if (const std::optional<MarkerMeasurement> m = trackWindow(I)) return *m;
    return acquire(I);
  }
  /// The pixels trackWindow() reads in the next frame (within the camera's image); empty when
  /// there is no track to follow.
  virtual PixelWindow window() const { return {}; }
  /// The tracking step alone, reading window() of I only. nullopt: the marker was not found there
  /// (or there is no track), the same frame must be searched whole with acquire().
  virtual std::optional<MarkerMeasurement> trackWindow(const vpImage<unsigned char>& /*I*/) { return std::nullopt; }
  /// Searches the whole frame I, after trackWindow() returned nullopt on it.
  virtual MarkerMeasurement acquire(const vpImage<unsigned char>& I) = 0;
  /// Forgets what earlier frames taught it (a tracking window), as after a cut in the footage.
  virtual void reset() {}
  virtual std::string name() const = 0;
};

/// Makes the tracker for the marker type. @throws ConfigError on bad options (family, method).
std::unique_ptr<MarkerTracker> makeTracker(const CameraModel& camera, const CameraMount& mount,
                                           const MarkerSpec& marker, const TrackerOptions& options);

}  // namespace platoon
