#pragma once
// Where the camera sits on a follower and the marker on its predecessor, and the one place where a
// marker pose in the camera frame becomes (d, beta) of the predecessor's reference point.
//
// Frames (ViSP names): w world (z up); b vehicle body (x forward, y left, z up, origin at the
// reference point); c camera (x right, y down, z along the optical axis); o marker. The camera is
// level and looks along body x, so body x = camera z, body y = -camera x, body z = -camera y. The
// marker frame has the same axes as a camera looking forward from behind: for an AprilTag on the
// predecessor's rear, o z points forward into the plate, o x to the viewer's right, o y down, so a
// follower right behind its predecessor sees the tag with cRo = identity.

#include <visp3/core/vpHomogeneousMatrix.h>

#include <string>

#include "platoon/core/types.hpp"

namespace platoon {

/// Camera pose on the follower.
struct CameraMount {
  double forward_m{0.0};  ///< along body x from the reference point [m]
  double height_m{0.0};   ///< above the reference point [m]
};

enum class MarkerType { sphere, apriltag };
const char* toString(MarkerType type);
bool parseMarkerType(const std::string& name, MarkerType& type);

/// The AprilTag families the renderer draws and the tracker detects ("36h11", "25h9", "16h5",
/// "standard41h12").
enum class TagFamily { tag36h11, tag25h9, tag16h5, tagStandard41h12 };
const char* toString(TagFamily family);
/// @throws ConfigError(key, "unknown AprilTag family 'name' (36h11, 25h9, 16h5, standard41h12)").
TagFamily parseTagFamily(const std::string& name, const std::string& key);

/// The marker every vehicle carries for its follower.
struct MarkerSpec {
  MarkerType type{MarkerType::sphere};
  double sphere_radius_m{0.05};  ///< sphere radius R [m]
  double tag_size_m{0.16};       ///< AprilTag black-square edge [m] (not the printed sheet)
  TagFamily tag_family{TagFamily::tag36h11};
  double forward_m{0.0};  ///< marker centre along the carrier's body x [m] (< 0: behind); 0 for a sphere
  double height_m{0.0};   ///< marker centre above the carrier's reference point [m]
};

vpHomogeneousMatrix wMb(const Pose2& pose);         ///< body frame in the world
vpHomogeneousMatrix bMc(const CameraMount& mount);  ///< camera frame on the follower
vpHomogeneousMatrix bMo(const MarkerSpec& marker);  ///< marker frame on its carrier

/// Marker of `carrier` seen by the camera of `follower`: cMo = (wMb bMc)^-1 wMb' bMo.
vpHomogeneousMatrix markerInCamera(const Pose2& follower, const Pose2& carrier, const CameraMount& camera,
                                   const MarkerSpec& marker);

/// An AprilTag pose as ViSP reports it (tag frame y up, z towards the viewer) in our marker frame
/// (y down, z into the plate): a half turn about the tag's x axis.
vpHomogeneousMatrix tagPoseFromVisp(const vpHomogeneousMatrix& cMo_visp);

/// Range and bearing of the predecessor's reference point in the follower's body frame, from the
/// marker pose cMo with both mounts undone. For a sphere only the translation of cMo is known; its
/// marker must then sit straight above the reference point (forward_m = 0).
RangeBearing predecessorFromMarker(const vpHomogeneousMatrix& cMo, const CameraMount& camera, const MarkerSpec& marker);

/// Same for a marker known only by its centre in the camera frame [m] (a sphere).
RangeBearing predecessorFromMarkerCentre(double X, double Y, double Z, const CameraMount& camera,
                                         const MarkerSpec& marker);

}  // namespace platoon
