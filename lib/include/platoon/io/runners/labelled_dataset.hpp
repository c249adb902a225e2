#pragma once
// Tracker accuracy on a labelled set of frames that someone else rendered or recorded: a directory
// with the images, a ViSP camera file and a ground-truth CSV (one row per frame). Each frame is
// tracked on its own (a fresh tracker, no tracking window), with sensor noise added at load time,
// and compared with the truth as on platoon-accuracy's grid (AccuracySample, summarize()).
//
// DIR/ground_truth.csv: a header row, then one row per frame; columns found by name (any order,
// others ignored), SI units, angles in rad:
//   file                                  image, relative to DIR
//   marker                                sphere | apriltag
//   range_m, bearing_rad                  true d (> 0) and beta of the predecessor's reference point
//                                         in the follower's body frame (beta > 0 = left)
//   camera_forward_m, camera_height_m     CameraMount
//   marker_forward_m, marker_height_m     MarkerSpec mount
//   sphere_radius_m, tag_family, tag_size_m, tag_id   the marker (radius and tag_size_m = black
//                                         square, both > 0; tag_id a non-negative integer)
//   marker_yaw_rad                        predecessor heading minus follower heading
//   fully_in_view                         1 or 0: the marker wholly on the image, within range
// DIR/camera.xml: a ViSP camera file (vpXmlParserCamera); `camera_name` picks one camera, empty
// takes the file's only camera whatever its name.

#include <string>
#include <vector>

#include "platoon/io/runners/accuracy_grid.hpp"
#include "platoon/perception/marker_tracker.hpp"

namespace platoon {

/// One labelled frame: the image and the truth it was made with.
struct LabelledFrame {
  std::string image_path;     ///< DIR/file
  double range_m{0};          ///< true d [m], > 0
  double bearing_rad{0};      ///< true beta [rad], > 0 to the left
  double yaw_rad{0};          ///< predecessor heading minus follower heading [rad]
  CameraMount camera_mount;   ///< the follower's camera mount [m]
  MarkerSpec marker;          ///< the predecessor's marker and its mount [m]
  int tag_id{0};              ///< the predecessor's tag id (AprilTag frames)
  bool fully_in_view{false};  ///< the marker wholly on the image and within range: a tracker should find it
};

/// A labelled set: one camera for every frame.
struct LabelledDataset {
  CameraModel camera;                 ///< from DIR/camera.xml, range gate from loadLabelledDataset's range_m
  std::vector<LabelledFrame> frames;  ///< in the CSV's order
};

/// Reads DIR/ground_truth.csv and DIR/camera.xml (camera range gate `range_m` [m]).
/// @throws ConfigError "FILE: line N, COLUMN: reason" for a bad cell (not a number, an unknown
/// marker type, range_m, sphere_radius_m or tag_size_m not > 0, tag_id not a non-negative integer),
/// "FILE: COLUMN: column missing from the header", or a missing file.
LabelledDataset loadLabelledDataset(const std::string& dir, const std::string& camera_name, double range_m = 2.0);

/// Which detector to run on the set.
enum class DatasetDetector {
  platoon,            ///< the project's tracker for the frame's marker (makeTracker)
  visp_tag_defaults,  ///< vpDetectorAprilTag as shipped: default quad_decimate and quad_sigma,
                      ///< HOMOGRAPHY_VIRTUAL_VS, the pose straight from the raw detection (no +0.5 px
                      ///< correction, no flip check, no range gate); AprilTag frames only, sphere
                      ///< frames are skipped
};

/// The frames a detector ran on and what it measured there.
struct DatasetRun {
  std::vector<std::size_t> frame;       ///< index into LabelledDataset::frames, per sample
  std::vector<AccuracySample> samples;  ///< truth and measurement, per frame run
};

/// Reads every image first (so a bad image fails before any tracking), then tracks each frame the
/// detector applies to with a fresh tracker after adding Gaussian noise of `noise_sigma` grey
/// levels, drawn from std::seed_seq{seed, frame index}.
/// @throws ConfigError when an image cannot be read or its size is not the camera's.
DatasetRun runOnDataset(const LabelledDataset& set, DatasetDetector detector, const TrackerOptions& options,
                        double noise_sigma, unsigned seed);

}  // namespace platoon
