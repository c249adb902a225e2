#include "platoon/camera/mounting.hpp"

#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpTranslationVector.h>

#include <array>
#include <cmath>
#include <optional>

#include "platoon/core/config_error.hpp"
#include "platoon/core/enum_names.hpp"

namespace platoon {
namespace {

// Columns: the camera (or marker) axes x, y, z expressed in the body frame.
vpRotationMatrix bodyFromOptical() {
  vpRotationMatrix R;
  R[0][0] = 0;
  R[0][1] = 0;
  R[0][2] = 1;
  R[1][0] = -1;
  R[1][1] = 0;
  R[1][2] = 0;
  R[2][0] = 0;
  R[2][1] = -1;
  R[2][2] = 0;
  return R;
}

constexpr std::array<EnumName<MarkerType>, 2> kMarkerTypes{
    {{MarkerType::sphere, "sphere"}, {MarkerType::apriltag, "apriltag"}}};

constexpr std::array<EnumName<TagFamily>, 4> kTagFamilies{{{TagFamily::tag36h11, "36h11"},
                                                           {TagFamily::tag25h9, "25h9"},
                                                           {TagFamily::tag16h5, "16h5"},
                                                           {TagFamily::tagStandard41h12, "standard41h12"}}};

}  // namespace

const char* toString(MarkerType type) { return nameIn(kMarkerTypes, type); }

bool parseMarkerType(const std::string& name, MarkerType& type) {
  const std::optional<MarkerType> t = valueIn(kMarkerTypes, name);
  if (t) type = *t;
  return t.has_value();
}

const char* toString(TagFamily family) { return nameIn(kTagFamilies, family); }

TagFamily parseTagFamily(const std::string& name, const std::string& key) {
  if (const std::optional<TagFamily> f = valueIn(kTagFamilies, name)) return *f;
  throw ConfigError(key, "unknown AprilTag family '" + name + "' (" + listOf(kTagFamilies) + ")");
}

vpHomogeneousMatrix wMb(const Pose2& p) {
  const vpRotationMatrix R(vpRzyxVector(p.phi, 0.0, 0.0));
  return vpHomogeneousMatrix(vpTranslationVector(p.x, p.y, 0.0), R);
}

vpHomogeneousMatrix bMc(const CameraMount& m) {
  return vpHomogeneousMatrix(vpTranslationVector(m.forward_m, 0.0, m.height_m), bodyFromOptical());
}

vpHomogeneousMatrix bMo(const MarkerSpec& m) {
  return vpHomogeneousMatrix(vpTranslationVector(m.forward_m, 0.0, m.height_m), bodyFromOptical());
}

vpHomogeneousMatrix markerInCamera(const Pose2& follower, const Pose2& carrier, const CameraMount& camera,
                                   const MarkerSpec& marker) {
  return (wMb(follower) * bMc(camera)).inverse() * wMb(carrier) * bMo(marker);
}

RangeBearing predecessorFromMarker(const vpHomogeneousMatrix& cMo, const CameraMount& camera,
                                   const MarkerSpec& marker) {
  // Predecessor body in the follower body: bMp = bMc cMo (bMo)^-1.
  const vpHomogeneousMatrix bMp = bMc(camera) * cMo * bMo(marker).inverse();
  return RangeBearing{std::hypot(bMp[0][3], bMp[1][3]), std::atan2(bMp[1][3], bMp[0][3])};
}

RangeBearing predecessorFromMarkerCentre(double X, double Y, double Z, const CameraMount& camera,
                                         const MarkerSpec& marker) {
  // Orientation unknown: take the carrier as aligned with the follower (exact when forward_m = 0).
  vpHomogeneousMatrix cMo;
  cMo.buildFrom(vpTranslationVector(X, Y, Z), vpRotationMatrix());
  return predecessorFromMarker(cMo, camera, marker);
}

vpHomogeneousMatrix tagPoseFromVisp(const vpHomogeneousMatrix& cMo_visp) {
  return cMo_visp * vpHomogeneousMatrix(0, 0, 0, kPi, 0, 0);
}

}  // namespace platoon
