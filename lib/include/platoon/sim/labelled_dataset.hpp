#pragma once
// Tracker accuracy on a labelled set of frames that someone else rendered or recorded: a directory
// with the images, a ViSP camera file and a ground-truth CSV (one row per frame). Each frame is
// tracked on its own (a fresh tracker, no tracking window), with sensor noise added at load time,
// and compared with the truth as on platoon-accuracy's grid (AccuracySample, summarize()).
//
// DIR/ground_truth.csv: a header row, then one row per frame; columns found by name, SI units, angles in rad:
//   file                                  image, relative to DIR
//   marker                                sphere | apriltag
//   range_m, bearing_rad                  true d and beta of the predecessor's reference point in the
//                                         follower's body frame (beta > 0 = left)
//   camera_forward_m, camera_height_m     CameraMount
//   marker_forward_m, marker_height_m     MarkerSpec mount
//   sphere_radius_m, tag_family, tag_size_m, tag_id   the marker (tag_size_m = black square)
//   marker_yaw_rad                        predecessor heading minus follower heading
//   fully_in_view                         1 or 0: the marker wholly on the image, within range
// DIR/camera.xml: a ViSP camera file (vpXmlParserCamera) holding the camera `camera_name`.

#include <memory>
#include <string>
#include <vector>

#include "platoon/perception/marker_tracker.hpp"
#include "platoon/sim/accuracy_grid.hpp"

namespace platoon {

struct LabelledFrame {
  std::string image_path;  ///< DIR/file
  double range_m{0};       ///< true d [m]
  double bearing_rad{0};   ///< true beta [rad], > 0 to the left
  double yaw_rad{0};       ///< predecessor heading minus follower heading [rad]
  CameraMount camera_mount;
  MarkerSpec marker;
  int tag_id{0};           ///< the predecessor's tag id
  bool fully_in_view{false};
};

struct LabelledDataset {
  CameraModel camera;
  std::vector<LabelledFrame> frames;
};

/// Reads DIR/ground_truth.csv and DIR/camera.xml. @throws ConfigError "file: line N: column: reason"
/// for a missing file or column, a bad number, an unknown marker type.
LabelledDataset loadLabelledDataset(const std::string& dir, const std::string& camera_name, double range_m = 2.0);

/// Which detector to run on the set.
enum class DatasetDetector {
  platoon,            ///< the project's tracker for the frame's marker (makeTracker)
  visp_tag_defaults,  ///< vpDetectorAprilTag as shipped: default quad_decimate and quad_sigma,
                      ///< HOMOGRAPHY_VIRTUAL_VS, the pose straight from the raw detection (no +0.5 px
                      ///< correction, no flip check, no range gate); AprilTag frames only
};

/// A vpDetectorAprilTag with its defaults behind the MarkerTracker interface (the baseline above).
std::unique_ptr<MarkerTracker> makeVispDefaultTagTracker(const CameraModel& camera, const CameraMount& mount,
                                                         const MarkerSpec& marker, int tag_id);

/// Tracks every frame (visp_tag_defaults: the AprilTag frames only) with a fresh tracker after adding
/// Gaussian noise of `noise_sigma` grey levels, drawn from `seed` and the frame's index.
/// @throws ConfigError when an image cannot be read or its size is not the camera's.
std::vector<AccuracySample> runOnDataset(const LabelledDataset& set, DatasetDetector detector,
                                         const TrackerOptions& options, double noise_sigma, unsigned seed);

}  // namespace platoon
