#pragma once
// What the POV-Ray validation set and its camera-convention test share: the mapping from our world
// frame to POV-Ray's coordinates, and the camera statement. Nothing here comes from our renderer.
//
// Our world frame: x, y on the floor, z up (right-handed). POV-Ray's is left-handed with y up, so a
// world point (x, y, z) is written <x, z, y>: swapping two axes is the reflection that turns one
// handedness into the other, and the scene is then seen unmirrored (camera_convention_test checks it).
//
// The camera: `right` = the image's +u direction, `up` = -v, `direction` = the optical axis, with
// `angle` = the horizontal angle of view, so POV-Ray scales `direction` to 0.5 |right| / tan(angle/2).
// For 640x480 and 90 deg that is px = py = 320; camera_convention_test measures the principal point
// (u0, v0) = (319.5, 239.5) in ViSP's pixel convention.

#include <cmath>
#include <cstdio>
#include <string>

namespace povset {

struct Vec3 {
  double x{0}, y{0}, z{0};  ///< world frame [m]
};

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

/// A world point or vector in POV-Ray syntax.
inline std::string pov(const Vec3& w) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "<%.17g, %.17g, %.17g>", w.x, w.z, w.y);
  return buf;
}

/// POV-Ray `matrix` placing an object whose local POV axes x, y, z are the world vectors ex, ey, ez
/// and whose local origin is the world point t.
inline std::string povMatrix(const Vec3& ex, const Vec3& ey, const Vec3& ez, const Vec3& t) {
  auto row = [](const Vec3& v) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.17g, %.17g, %.17g", v.x, v.z, v.y);
    return std::string(buf);
  };
  return "matrix <" + row(ex) + ", " + row(ey) + ", " + row(ez) + ", " + row(t) + ">";
}

/// The pinhole the set is rendered with and the intrinsics it has in ViSP's convention.
struct PovCamera {
  int width{640}, height{480};  ///< [px]
  double hfov_deg{90.0};        ///< POV-Ray `angle`
  double px() const { return 0.5 * width / std::tan(0.5 * hfov_deg * std::acos(-1.0) / 180.0); }
  double py() const { return px(); }  ///< square pixels: |up| = |right| height / width
  double u0() const { return 0.5 * width - 0.5; }
  double v0() const { return 0.5 * height - 0.5; }
};

/// A level camera at world `position` looking along world heading `heading` [rad, CCW from x].
/// Its frame (ViSP): x right, y down, z forward.
struct CameraPose {
  Vec3 position;
  double heading{0};
  Vec3 right() const { return {std::sin(heading), -std::cos(heading), 0}; }
  Vec3 down() const { return {0, 0, -1}; }
  Vec3 forward() const { return {std::cos(heading), std::sin(heading), 0}; }
  /// World point -> camera frame (X, Y, Z) [m].
  Vec3 toCamera(const Vec3& w) const {
    const Vec3 d = w - position;
    return {dot(d, right()), dot(d, down()), dot(d, forward())};
  }
};

inline std::string povCameraStatement(const PovCamera& cam, const CameraPose& pose) {
  const double aspect = static_cast<double>(cam.width) / cam.height;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "camera {\n  perspective\n  location %s\n  right %s\n  up %s\n  direction %s\n  angle %.17g\n}\n",
                pov(pose.position).c_str(), pov(aspect * pose.right()).c_str(), pov(Vec3{0, 0, 1}).c_str(),
                pov(pose.forward()).c_str(), cam.hfov_deg);
  return buf;
}

/// An AprilTag plate in its local POV frame (x right and y up as its viewer sees it, z into the
/// plate, centre at the origin): the tag bitmap `png` (whole bitmap, white border included) spans
/// plate_m x plate_m on the face z = 0, one bitmap pixel per texel (no `interpolate`: nearest texel),
/// not tiled. The bitmap's black and white become the albedos `black` and `white` (image_pattern
/// reads the bitmap as a pattern, so no file gamma is involved).
inline std::string povTagPlate(const std::string& png, double plate_m, double thickness_m, double black, double white,
                               const std::string& finish) {
  char buf[640];
  std::snprintf(buf, sizeof buf,
                "box {\n  <-0.5, -0.5, 0>, <0.5, 0.5, %.17g>\n"
                "  texture {\n    pigment {\n      image_pattern { png \"%s\" once map_type 0 }\n"
                "      color_map { [0 rgb %.17g] [1 rgb %.17g] }\n      translate <-0.5, -0.5, 0>\n    }\n"
                "    finish { %s }\n  }\n  scale %.17g\n}\n",
                thickness_m / plate_m, png.c_str(), black, white, finish.c_str(), plate_m);
  return buf;
}

/// The POV-Ray options the set is rendered with, after `+I<scene> +O<png>`: size, anti-aliasing
/// (adaptive, method 2, depth 5, no jitter), 16-bit grey PNG, sRGB-encoded, quiet. A camera pixel
/// integrates the light over its area; depth 5 is close to that limit (apriltag frame 14: mean
/// 0.017 and at most 6 grey levels off its depth-6 render), where depth 3 was not (0.15 and 34: its
/// edge pixels biased a plate's corners by up to 0.19 px).
inline std::string povRenderOptions(const PovCamera& cam) {
  return "+W" + std::to_string(cam.width) + " +H" + std::to_string(cam.height) +
         " +A0.05 +AM2 +R5 -J +FN Grayscale_Output=true File_Gamma=sRGB -D -V -GA";
}

}  // namespace povset
