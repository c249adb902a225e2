#pragma once
// Whether a camera sees the whole marker: the ground truth's "fully in view" for the accuracy grids,
// the labelled datasets and the image sensor.

#include <visp3/core/vpHomogeneousMatrix.h>

#include "platoon/camera/camera_model.hpp"
#include "platoon/camera/mounting.hpp"

namespace platoon {

/// Whether the marker is wholly on the image (2 px margin), within range, and for a tag, facing the
/// camera within 70 deg.
bool markerFullyInView(const CameraModel& camera, const vpHomogeneousMatrix& cMo, const MarkerSpec& marker);

}  // namespace platoon
