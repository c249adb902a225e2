// The sphere tracker on one image, with its overlay.
//
// A sphere of radius R whose centre is at distance D from the camera images as an ellipse; the
// tracker fits that outline, and the camera model turns it back into the centre's position:
// its direction from the ellipse's centre, its distance from the ellipse's size (a sphere seen
// under the half-angle alpha has sin(alpha) = R / D). Range d and bearing beta follow as
// d = |p|, beta = atan2(p_y, p_x) of the predecessor's reference point in the follower's body frame,
// once the mounts are undone: the camera sits CAMERA_FORWARD_M ahead of and CAMERA_HEIGHT_M above
// the follower's reference point, the sphere's centre MARKER_HEIGHT_M above the predecessor's.
//
// Usage: sphere_on_image IMAGE CAMERA_FILE OVERLAY_PNG [RADIUS_M CAMERA_FORWARD_M CAMERA_HEIGHT_M MARKER_HEIGHT_M]
//   (defaults 0.05 0 0 0); writes OVERLAY_PNG: the image with the fitted outline (green: valid,
//   red: refused) and its centre
#include <platoon/camera/camera_file.hpp>
#include <platoon/core/config_error.hpp>
#include <platoon/perception/marker_tracker.hpp>

#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpImageDraw.h>
#include <visp3/io/vpImageIo.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  using namespace platoon;
  if (argc < 4) {
    std::fprintf(
        stderr, "usage: %s IMAGE CAMERA_FILE OVERLAY_PNG [RADIUS_M CAMERA_FORWARD_M CAMERA_HEIGHT_M MARKER_HEIGHT_M]\n",
        argv[0]);
    return 2;
  }
  try {
    const CameraFile camera = loadCameraFile(argv[2], "");
    vpImage<unsigned char> raw, I;
    vpImageIo::read(raw, argv[1]);
    Undistorter(camera).apply(raw, I);
    MarkerSpec marker;
    marker.type = MarkerType::sphere;
    const auto arg = [&](int k, double otherwise) { return argc > k ? std::atof(argv[k]) : otherwise; };
    marker.sphere_radius_m = arg(4, 0.05);
    const CameraMount mount{arg(5, 0.0), arg(6, 0.0)};
    marker.height_m = arg(7, 0.0);
    const auto tracker = makeTracker(camera.pinhole, mount, marker, TrackerOptions{});
    const MarkerMeasurement m = tracker->track(I);
    std::printf("%s: %s  d = %.4f m  beta = %+.3f deg  image centre (%.1f, %.1f) px  fit quality %.2f\n", argv[1],
                toString(m.status), m.range, rad2deg(m.bearing), m.u, m.v, m.quality);

    vpImage<vpRGBa> overlay;
    vpImageConvert::convert(I, overlay);
    const ImageOutline& o = m.outline;  // the ellipse the tracker fitted to the sphere's outline
    if (o.shape == ImageOutline::Shape::ellipse) {
      const vpColor colour = m.valid() ? vpColor::green : vpColor::red;
      vpImageDraw::drawEllipse(overlay, vpImagePoint(o.v, o.u), o.semi_major, o.semi_minor, o.angle, false, colour, 0.0,
                               2.0 * M_PI, 2);
      vpImageDraw::drawCross(overlay, vpImagePoint(o.v, o.u), 9, colour, 1);
    }
    vpImageIo::write(overlay, argv[3]);
    return m.valid() ? 0 : 1;
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "%s: error: %s\n", argv[0], e.what());
    return 2;
  } catch (const vpException& e) {
    std::fprintf(stderr, "%s: error: %s\n", argv[0], e.getStringMessage().c_str());
    return 2;
  }
}
