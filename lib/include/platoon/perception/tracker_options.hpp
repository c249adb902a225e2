#pragma once
// The trackers' settings (marker_tracker.hpp, sphere_tracker.hpp, apriltag_tracker.hpp): a plain
// struct, for the scenario file and the trackers alike.

#include <string>

namespace platoon {

/// How the AprilTag tracker's detector turns corners into a pose (vpDetectorAprilTag's
/// HOMOGRAPHY, HOMOGRAPHY_VIRTUAL_VS, HOMOGRAPHY_ORTHOGONAL_ITERATION): "homography", "vvs",
/// "ortho_iteration".
enum class PoseMethod { homography, vvs, ortho_iteration };
const char* toString(PoseMethod method);
/// @throws ConfigError(key, "unknown pose method 'name' (homography, vvs, ortho_iteration)").
PoseMethod parsePoseMethod(const std::string& name, const std::string& key);

struct TrackerOptions {
  /// Camera response of the frames: "srgb" (real cameras, ray tracers), "linear", or a gamma number
  /// ("2.2"). Both trackers invert it before locating edges (camera/camera_response.hpp).
  std::string response{"srgb"};
  // AprilTag
  int tag_id{0};  ///< the predecessor's id (other ids are ignored)
  PoseMethod pose_method{PoseMethod::vvs};
  double quad_decimate{2.0};  ///< >= 1; 2 keeps noisy 640x480 frames near 2 ms
  double quad_sigma{0.8};     ///< Gaussian blur before quad detection [px]
  bool refine_corners{true};  ///< re-locate the tag's 4 edges with a linear-intensity edge model
  // Sphere
  double min_range_m{0.2};     ///< nearest sphere looked for [m]; with the range gate, bounds its image size
  double min_contrast{8.0};    ///< local contrast of a candidate blob below which it is ignored [grey levels]
  int max_candidates{8};       ///< sphere search breadth: 20x blobs and 4x gradient circles per whole-frame search
  double max_fit_rms_px{0.6};  ///< outline fit residual above which the blob is rejected [px]
  double max_minor_axis_error{0.1};  ///< relative misfit of the minor axis against a sphere's image
  int border_margin_px{2};           ///< a marker closer than this to the border is "cut"
};

}  // namespace platoon
