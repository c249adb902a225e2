#pragma once
// AprilTag tracker on ViSP's vpDetectorAprilTag. Two corrections to what the detector returns:
//   - its corners are in the AprilTag library's pixel convention (pixel centres at +0.5), half a
//     pixel off ViSP's; the pose is computed with the principal point moved by +0.5 px to match;
//   - its tag frame has y up and z towards the viewer; ours (mounting.hpp) has y down and z into the
//     plate, so cMo = cMo_visp Rx(pi).
// Speed: after a detection, the next frame is searched in a window around the last corners, grown
// by a quarter of the tag's image size and at least 12 px (trackWindow). Without a track (acquire):
// a coarse whole-frame look for the tag's quad (4x decimation, no pose), then its window; the whole
// frame if that fails, and at full resolution if the decimated search of the whole frame found
// nothing. Each of those searches runs on the frame as encoded, then on log intensity if it found no
// tag or only corners that no square fits (see trackIn).
// Corners: gamma encoding, blur and uneven light move the detector's corners (on encoded values a
// blurred edge shifts towards its dark side: the black square shrinks, the tag reads too far). So
// each of the 4 black-square edges is located again: profiles across it, in linear intensity (the
// camera response inverted), each put where the black coverage integrates to between the local
// black and white levels (exact for a blurred step); a line through each edge's points; corners
// where the lines meet. Around the detector's corners (which may be a module off) the profiles
// keep to the middle 70 % of each edge; then once more around the corners found so, up to 1.5 px
// of them: the longer stretch fixes each edge's direction better, and with it the plate's yaw.
// The pose is then refined from those corners by virtual visual servoing (vpPose), from both of
// the detector's planar solutions.
// Level plate: the plate stands vertical on its vehicle and the camera is level, so the plate's
// pose has 4 unknowns (X, Y, Z, yaw), not 6. It is fitted again so (Gauss-Newton from the free
// pose) and kept where it reprojects the corners within 0.25 px rms of the free pose. Fewer
// unknowns, less of the corners' error in the range and yaw. The height stays free: fixed at the
// mounts' value it would turn a camera pitch of 0.05 deg into 1 % of range at 2 m. A camera pitched
// by 2 deg costs about 0.6 % of range. The bearing error is the plate's yaw error times the
// distance from the plate to the predecessor's reference point: the yaw of a 0.16 m plate at 2 m
// rests on the perspective of its edges (a trapezoid of a fraction of a pixel).
// Planar pose flips: the detector also returns the second planar solution and both residuals. When
// the two are close (ratio < 3), the solution whose plate is nearer to vertical wins: the marker
// stands on a vehicle on the ground, so its normal is horizontal. Corners that no square's image
// fits (pose residual above about 1.5 px rms) give pose_ambiguous, not a value.

#include <visp3/detection/vpDetectorAprilTag.h>

#include <array>
#include <memory>

#include "platoon/camera/camera_response.hpp"
#include "platoon/perception/marker_tracker.hpp"

class vpPose;

namespace platoon {

class AprilTagTracker final : public MarkerTracker {
 public:
  AprilTagTracker(const CameraModel& camera, const CameraMount& mount, const MarkerSpec& marker,
                  const TrackerOptions& options);
  PixelWindow window() const override;
  std::optional<MarkerMeasurement> trackWindow(const vpImage<unsigned char>& I) override;
  MarkerMeasurement acquire(const vpImage<unsigned char>& I) override;
  void reset() override { have_last_ = false; }
  ~AprilTagTracker() override;
  std::string name() const override { return "apriltag"; }

 private:
  /// The window searched around a tag whose corners span [left, right] x [top, bottom] [px]: grown
  /// by a quarter of its size, at least 12 px (the white ring, and the motion to the next frame).
  PixelWindow windowAround(double left, double top, double right, double bottom) const;
  /// Quads of the whole frame at kCoarseDecimate, without a pose: the window around the
  /// predecessor's tag, if it is there and at least kCoarseMinSizePx wide (I is not modified).
  bool locateCoarsely(const vpImage<unsigned char>& I, PixelWindow& around);
  static constexpr double kCoarseDecimate = 4.0;
  static constexpr double kEdgeReachPx = 6.0;       // how far beyond the corners refineCorners reads
  static constexpr double kCoarseMinSizePx = 40.0;  // the coarse look's window for tags at least this wide

  /// Detects in window w of I, reading nothing outside it; corners in full-image coordinates. On the
  /// frame's encoded values first; where that gives no tag or corners no square fits, once more on
  /// log intensity (logTone in the .cpp: a plate in shade beside a bright wall).
  MarkerMeasurement trackIn(const vpImage<unsigned char>& I, const PixelWindow& w);
  enum class DetectorInput { encoded, log_intensity };
  MarkerMeasurement detectIn(const vpImage<unsigned char>& I, const PixelWindow& w, DetectorInput input);

  /// Keeps the bounding box of corners c [px] for the next frame's window.
  void rememberCorners(const std::array<vpImagePoint, 4>& c);
  /// Adds refined corners c (full image, ViSP convention) to `pose`, each matched to the tag corner
  /// that the `detected` pose projects nearest to it (with the detector's camera `cam` on the window
  /// at (left, top)).
  void addTagCorners(vpPose& pose, const std::array<vpImagePoint, 4>& c, const vpHomogeneousMatrix& detected,
                     const vpCameraParameters& cam, int left, int top) const;
  /// The measurement of the tag from its planar solutions: the more vertical of two close ones,
  /// pose_ambiguous for corners no square's image fits, out_of_range beyond the gate. `out` holds
  /// the tag's image centre.
  struct PlanarSolutions;
  MarkerMeasurement measurementOf(const PlanarSolutions& s, MarkerMeasurement out) const;

  /// Refines `corners` (ViSP convention, full image) in place from the pixels of `bounds`; false if
  /// an edge cannot be located.
  bool refineCorners(const vpImage<unsigned char>& I, const PixelWindow& bounds,
                     std::array<vpImagePoint, 4>& corners) const;

  CameraModel camera_;
  CameraResponse response_;
  std::array<unsigned char, 256> log_tone_{};  // encoded value -> log of linear intensity (logTone)
  int border_modules_{0};                      // modules across the black square (0: no corner refinement)
  vpCameraParameters detector_cam_;            // principal point + 0.5 px
  CameraMount mount_;
  MarkerSpec marker_;
  TrackerOptions opt_;
  vpDetectorAprilTag detector_;
  struct CoarseLocator;
  std::unique_ptr<CoarseLocator> coarse_;
  vpImage<unsigned char> window_;
  bool have_last_{false};
  double last_left_{0}, last_top_{0}, last_right_{0}, last_bottom_{0};  // last corners' bounding box [px]
};

}  // namespace platoon
