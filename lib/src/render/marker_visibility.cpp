#include "platoon/render/marker_visibility.hpp"

#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpSphere.h>

#include <cmath>

#include "platoon/core/types.hpp"
#include "platoon/render/textures.hpp"

namespace platoon {
namespace {

bool onImage(const CameraModel& c, double u, double v, double margin) {
  return u >= margin - 0.5 && v >= margin - 0.5 && u <= c.width - 0.5 - margin && v <= c.height - 0.5 - margin;
}

}  // namespace

bool markerFullyInView(const CameraModel& camera, const vpHomogeneousMatrix& cMo, const MarkerSpec& marker) {
  if (!(std::hypot(cMo[0][3], cMo[2][3]) < camera.range_m)) return false;
  const double margin = 2.0;
  if (marker.type == MarkerType::sphere) {
    const double R = marker.sphere_radius_m;
    if (!(cMo[2][3] > 2.0 * R)) return false;
    vpSphere s(cMo[0][3], cMo[1][3], cMo[2][3], R);
    s.track(vpHomogeneousMatrix());
    vpImagePoint c;
    double n20 = 0, n11 = 0, n02 = 0;
    vpMeterPixelConversion::convertEllipse(camera.cam, s, c, n20, n11, n02);
    // Extent of the ellipse (p - c)^T S^-1 (p - c) = 4 along u and v: 2 sqrt(n20), 2 sqrt(n02).
    const double du = 2.0 * std::sqrt(n20), dv = 2.0 * std::sqrt(n02);
    return onImage(camera, c.get_u() - du, c.get_v() - dv, margin) &&
           onImage(camera, c.get_u() + du, c.get_v() + dv, margin);
  }
  // A plate seen nearly edge-on is not visible: its normal (o z, away from the viewer) must be
  // within 70 deg of the line of sight.
  const double dist = std::sqrt(cMo[0][3] * cMo[0][3] + cMo[1][3] * cMo[1][3] + cMo[2][3] * cMo[2][3]);
  if ((cMo[0][2] * cMo[0][3] + cMo[1][2] * cMo[1][3] + cMo[2][2] * cMo[2][3]) / dist < std::cos(deg2rad(70)))
    return false;
  const double h = 0.5 * marker.tag_size_m * aprilTagPlateRatio(marker.tag_family);  // white border included
  for (int k = 0; k < 4; ++k) {
    vpColVector o(4);
    o[0] = (k & 1) ? h : -h, o[1] = (k & 2) ? h : -h, o[2] = 0, o[3] = 1;
    const vpColVector p = cMo * o;
    if (!(p[2] > 0.05)) return false;
    double u = 0, v = 0;
    vpMeterPixelConversion::convertPoint(camera.cam, p[0] / p[2], p[1] / p[2], u, v);
    if (!onImage(camera, u, v, margin)) return false;
  }
  return true;
}

}  // namespace platoon
