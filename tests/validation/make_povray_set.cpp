// make_povray_set: the independent validation set, as POV-Ray scenes with their ground truth.
//
//   make_povray_set scenes OUTDIR [SEED]   writes OUTDIR/sphere/ and OUTDIR/apriltag/: one .pov per
//                                          frame, room.inc, tag bitmaps, ground_truth.csv, camera.xml,
//                                          README.txt
//   make_povray_set grey8 IN.png OUT.png   POV-Ray's 16-bit grey PNG -> 8-bit grey (rounded), as a
//                                          camera quantizes once
//   make_povray_set options                prints the povray options the set is rendered with
//
// tests/validation/render_povray_set.sh runs both around povray. Nothing here uses our renderer, our
// mounting code or our trackers: the scene, the camera and the truth come from the geometry below.
//
// The scene: an 8 m x 6 m room (checkered floor, walls with paintings and white doors, a ceiling),
// ambient light and two point lights with shadows. The follower's camera looks across the room from a
// random place; in front of it the predecessor, a dark robot (box body, two wheels, a caster), carries
// the marker: a white sphere on a mast above its reference point, or an AprilTag plate on its rear face.
// Up to two more robots with markers stand further ahead, some right behind the predecessor so that it
// hides part of them.

#include <apriltag/apriltag.h>
#include <apriltag/common/image_u8.h>
#include <apriltag/tag36h11.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "povray_scene.hpp"

namespace {

namespace fs = std::filesystem;
using povset::Vec3;

const double kPi = std::acos(-1.0);
double deg(double d) { return d * kPi / 180.0; }

// Robot geometry, body frame (x forward, y left, z up; origin = reference point, on the floor) [m].
const double kBodyRear = -0.25, kBodyFront = 0.15, kBodyHalfWidth = 0.15, kBodyBottom = 0.04, kBodyTop = 0.24;
const double kWheelRadius = 0.08;
// Mounts.
const double kCameraForward = 0.12, kCameraHeight = 0.30;
const double kSphereRadius = 0.05, kSphereHeight = 0.45;
const double kTagSize = 0.16, kPlateSize = 0.20, kPlateThickness = 0.004;
const double kPlateForward = kBodyRear - 0.012, kPlateHeight = 0.26;  // the plate's face, behind the rear face
// Room (world frame, origin at its centre).
const double kRoomHalfX = 4.0, kRoomHalfY = 3.0, kRoomHeight = 2.6;
// What "fully in view" means (the same definition as platoon-accuracy's grid). The range margin keeps
// frames away from the trackers' range gate: a marker at 1.997 m measured a few mm long by an accurate
// tracker is out_of_range, which is right and must not count as a miss.
const double kRange = 2.0, kInRangeFraction = 0.98, kMarginPx = 2.0, kMaxFacingDeg = 70.0;

const povset::PovCamera kCam{};

/// Uniform in [a, b) from the raw mt19937 stream (std::uniform_real_distribution is not the same
/// across standard libraries; the set must be).
double uniform(std::mt19937& g, double a, double b) { return a + (b - a) * (static_cast<double>(g()) / 4294967296.0); }

struct Pose {
  double x{0}, y{0}, phi{0};
  Vec3 at(double forward, double left, double up) const {
    return {x + forward * std::cos(phi) - left * std::sin(phi), y + forward * std::sin(phi) + left * std::cos(phi), up};
  }
  Vec3 ahead() const { return {std::cos(phi), std::sin(phi), 0}; }
  Vec3 left() const { return {-std::sin(phi), std::cos(phi), 0}; }
};

enum class Marker { sphere, apriltag };

struct Vehicle {
  Pose pose;
  int tag_id{0};
};

struct Frame {
  std::string file;
  Pose follower;
  Vehicle predecessor;
  std::vector<Vehicle> others;
};

bool onImage(double u, double v) {
  return u >= kMarginPx - 0.5 && v >= kMarginPx - 0.5 && u <= kCam.width - 0.5 - kMarginPx &&
         v <= kCam.height - 0.5 - kMarginPx;
}

bool project(const Vec3& c, double& u, double& v) {
  if (!(c.z > 0.01)) return false;
  u = kCam.u0() + kCam.px() * c.x / c.z, v = kCam.v0() + kCam.py() * c.y / c.z;
  return true;
}

povset::CameraPose cameraOf(const Pose& follower) {
  return {follower.at(kCameraForward, 0, kCameraHeight), follower.phi};
}

/// The marker's whole image on the frame (2 px margin), its centre within range, a plate facing the
/// camera within 70 deg.
bool fullyInView(Marker type, const Pose& follower, const Pose& carrier) {
  const povset::CameraPose cam = cameraOf(follower);
  if (type == Marker::sphere) {
    const Vec3 centre = cam.toCamera(carrier.at(0, 0, kSphereHeight));
    if (!(std::hypot(centre.x, centre.z) < kInRangeFraction * kRange) || !(centre.z > 2 * kSphereRadius)) return false;
    // The outline: the cone of half-angle a = asin(R / D) around the centre's direction.
    const double D = povset::norm(centre), a = std::asin(kSphereRadius / D);
    const Vec3 w = (1.0 / D) * centre;
    Vec3 e1{w.z, 0, -w.x};
    e1 = (1.0 / povset::norm(e1)) * e1;
    const Vec3 e2{w.y * e1.z - w.z * e1.y, w.z * e1.x - w.x * e1.z, w.x * e1.y - w.y * e1.x};
    for (int k = 0; k < 720; ++k) {
      const double t = 2 * kPi * k / 720;
      const Vec3 ray = std::cos(a) * w + std::sin(a) * (std::cos(t) * e1 + std::sin(t) * e2);
      double u = 0, v = 0;
      if (!project(ray, u, v) || !onImage(u, v)) return false;
    }
    return true;
  }
  const Vec3 face = carrier.at(kPlateForward, 0, kPlateHeight);
  const Vec3 centre = cam.toCamera(face);
  if (!(std::hypot(centre.x, centre.z) < kInRangeFraction * kRange)) return false;
  const Vec3 to_camera = cam.position - face;
  if (povset::dot(-1.0 * carrier.ahead(), to_camera) / povset::norm(to_camera) < std::cos(deg(kMaxFacingDeg)))
    return false;
  const double h = 0.5 * kPlateSize;
  for (int k = 0; k < 4; ++k) {
    const double side = (k & 1) ? h : -h, up = (k & 2) ? h : -h;
    double u = 0, v = 0;
    if (!project(cam.toCamera(face + side * carrier.left() + Vec3{0, 0, up}), u, v) || !onImage(u, v)) return false;
  }
  return true;
}

std::string roomInclude(Marker type) {
  std::string s;
  s += "// Shared by every frame of the set: room, lights, robots. Coordinates: POV-Ray's (y up); a world\n";
  s += "// point (x, y, z up) is <x, z, y>. Pigments are linear albedos (assumed_gamma 1).\n";
  s += "#version 3.7;\n";
  s += "global_settings { assumed_gamma 1.0 max_trace_level 5 }\n";
  s += "#default { finish { ambient 0.12 diffuse 0.75 } }\n";
  s += "light_source { <1.5, 2.4, 1.0> rgb 0.55 }\n";
  s += "light_source { <-2.2, 2.4, -1.3> rgb 0.40 }\n";
  // Floor: 0.5 m checker, the pattern's cube boundary moved off the plane y = 0.
  s += "plane { y, 0 pigment { checker rgb 0.10, rgb 0.55 scale 0.5 translate <0, 0.1, 0> } finish { specular 0.15 "
       "roughness 0.02 } }\n";
  s += "plane { y, " + std::to_string(kRoomHeight) + " pigment { rgb 0.6 } }\n";
  const std::string plaster = "pigment { rgb 0.45 }";
  s += "plane { x, -" + std::to_string(kRoomHalfX) + " " + plaster + " }\n";
  s += "plane { -x, -" + std::to_string(kRoomHalfX) + " " + plaster + " }\n";
  s += "plane { z, -" + std::to_string(kRoomHalfY) + " " + plaster + " }\n";
  s += "plane { -z, -" + std::to_string(kRoomHalfY) + " " + plaster + " }\n";
  // White doors (as bright as the marker) and paintings, 1 cm in front of the walls; white skirting.
  const std::string door = "pigment { rgb 0.95 } finish { ambient 0.3 diffuse 0.75 }";
  s += "box { <1.0, 0, 2.99>, <1.9, 2.05, 3.0> " + door + " }\n";
  s += "box { <-3.99, 0, -1.5>, <-4.0, 2.05, -0.6> " + door + " }\n";
  s += "box { <3.99, 0, 0.4>, <4.0, 2.05, 1.3> " + door + " }\n";
  s += "box { <-2.5, 0, -2.99>, <-1.6, 2.05, -3.0> " + door + " }\n";
  const std::string frame_pig = "pigment { rgb 0.05 }";
  const std::string painting1 =
      "pigment { granite turbulence 0.4 color_map { [0 rgb 0.05] [0.3 rgb 0.7] [0.5 rgb 0.25] [0.7 rgb 0.9] [1 rgb "
      "0.15] } scale 0.5 }";
  const std::string painting2 =
      "pigment { marble turbulence 1.2 color_map { [0 rgb 0.9] [0.4 rgb 0.2] [0.7 rgb 0.6] [1 rgb 0.95] } scale 0.3 }";
  const std::string painting3 = "pigment { wrinkles color_map { [0 rgb 0.1] [0.5 rgb 0.8] [1 rgb 0.3] } scale 0.15 }";
  s += "box { <-1.55, 0.95, 2.97>, <-0.25, 1.95, 3.0> " + frame_pig + " }\n";
  s += "box { <-1.5, 1.0, 2.96>, <-0.3, 1.9, 2.97> " + painting1 + " }\n";
  s += "box { <3.97, 0.35, -2.05>, <4.0, 1.05, -0.85> " + frame_pig + " }\n";
  s += "box { <3.96, 0.4, -2.0>, <3.97, 1.0, -0.9> " + painting2 + " }\n";
  s += "box { <-3.97, 0.5, 0.8>, <-4.0, 1.6, 2.2> " + frame_pig + " }\n";
  s += "box { <-3.96, 0.55, 0.85>, <-3.97, 1.55, 2.15> " + painting3 + " }\n";
  s += "box { <0.5, 0.2, -2.96>, <2.5, 1.2, -2.97> " + painting1 + " rotate <0, 0, 0> }\n";
  s += "box { <-4, 0, -3>, <4, 0.08, -2.985> pigment { rgb 0.9 } }\n";
  s += "box { <-4, 0, 2.985>, <4, 0.08, 3> pigment { rgb 0.9 } }\n";
  // Robot, in its local POV frame <forward, up, left> (body x, z, y), reference point at the origin.
  auto b = [](double x, double y, double z) { return povset::pov(Vec3{x, y, z}); };
  s += "#declare Robot_Body = union {\n";
  s += "  box { " + b(kBodyRear, -kBodyHalfWidth, kBodyBottom) + ", " + b(kBodyFront, kBodyHalfWidth, kBodyTop) +
       " pigment { rgb 0.05 } finish { specular 0.3 roughness 0.03 } }\n";
  s += "  cylinder { " + b(0, kBodyHalfWidth + 0.005, kWheelRadius) + ", " + b(0, kBodyHalfWidth + 0.04, kWheelRadius) +
       ", " + std::to_string(kWheelRadius) + " pigment { rgb 0.03 } }\n";
  s += "  cylinder { " + b(0, -kBodyHalfWidth - 0.005, kWheelRadius) + ", " +
       b(0, -kBodyHalfWidth - 0.04, kWheelRadius) + ", " + std::to_string(kWheelRadius) + " pigment { rgb 0.03 } }\n";
  s += "  sphere { " + b(-0.2, 0, 0.025) + ", 0.025 pigment { rgb 0.2 } }\n";
  s += "}\n";
  if (type == Marker::sphere) {
    s += "#declare Robot = union {\n  object { Robot_Body }\n";
    s += "  cylinder { " + b(0, 0, kBodyTop) + ", " + b(0, 0, kSphereHeight - kSphereRadius) +
         ", 0.008 pigment { rgb 0.3 } finish { specular 0.5 roughness 0.01 } }\n";
    s += "  sphere { " + b(0, 0, kSphereHeight) + ", " + std::to_string(kSphereRadius) + " pigment { rgb 0.85 } }\n";
    s += "}\n";
  } else {
    // Plate local axes in the robot's frame: x = -body y, y = body z, z = body x (into the plate).
    s += "#macro Robot(TagFile)\n  union {\n    object { Robot_Body }\n";
    s += "    box { " + b(kBodyRear - 0.001, -0.02, kBodyTop - 0.01) + ", " +
         b(kPlateForward + kPlateThickness, 0.02, kPlateHeight) + " pigment { rgb 0.1 } }\n";
    s += "    object {\n" +
         povset::povTagPlate("TAGFILE", kPlateSize, kPlateThickness, 0.04, 0.85, "ambient 0.12 diffuse 0.75");
    s += "      " + povset::povMatrix({0, -1, 0}, {0, 0, 1}, {1, 0, 0}, {kPlateForward, 0, kPlateHeight}) + "\n    }\n";
    s += "  }\n#end\n";
    const std::string quoted = "\"TAGFILE\"";
    s.replace(s.find(quoted), quoted.size(), "TagFile");
  }
  return s;
}

std::string tagFile(int id) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "tag36h11_%05d.png", id);
  return buf;
}

std::string vehicleStatement(Marker type, const Vehicle& v) {
  const std::string m = povset::povMatrix(v.pose.ahead(), {0, 0, 1}, v.pose.left(), {v.pose.x, v.pose.y, 0});
  if (type == Marker::sphere) return "object { Robot " + m + " }\n";
  return "object { Robot(\"" + tagFile(v.tag_id) + "\") " + m + " }\n";
}

bool insideRoom(const Pose& p) { return std::abs(p.x) < kRoomHalfX - 0.5 && std::abs(p.y) < kRoomHalfY - 0.5; }

/// One frame: the follower across the room, the predecessor's marker at a random distance and
/// bearing from the camera, yawed, and others further ahead.
Frame sampleFrame(Marker type, std::mt19937& g, int index) {
  Frame f;
  char name[32];
  std::snprintf(name, sizeof name, "frame_%04d.png", index);
  f.file = name;
  const double heading = uniform(g, -kPi, kPi);
  f.follower = {-2.0 * std::cos(heading) + uniform(g, -0.4, 0.4), -1.5 * std::sin(heading) + uniform(g, -0.4, 0.4),
                heading};
  const double dist = uniform(g, 0.4, 2.15), bearing = deg(uniform(g, -42, 42)), yaw = deg(uniform(g, -30, 30));
  const povset::CameraPose cam = cameraOf(f.follower);
  const Vec3 marker_xy =
      cam.position + dist * std::cos(bearing) * f.follower.ahead() + dist * std::sin(bearing) * f.follower.left();
  Pose pred{0, 0, heading + yaw};
  const double offset = type == Marker::sphere ? 0.0 : kPlateForward;  // marker along the carrier's x
  pred.x = marker_xy.x - offset * std::cos(pred.phi), pred.y = marker_xy.y - offset * std::sin(pred.phi);
  f.predecessor = {pred, 0};
  const int n_others = static_cast<int>(uniform(g, 0, 3));
  for (int k = 0; k < n_others; ++k) {
    // Further ahead; every other frame, nearly on the predecessor's line of sight (partly hidden).
    const double extra = uniform(g, 0.6, 1.6);
    const double sight = uniform(g, 0, 1) < 0.5 ? bearing + deg(uniform(g, -6, 6)) : deg(uniform(g, -45, 45));
    const double r = dist + extra;
    Vehicle o;
    o.pose = {cam.position.x + r * std::cos(heading + sight), cam.position.y + r * std::sin(heading + sight),
              heading + deg(uniform(g, -40, 40))};
    o.tag_id = 1 + k;
    bool clear = insideRoom(o.pose) && std::hypot(o.pose.x - pred.x, o.pose.y - pred.y) > 0.6;
    for (const Vehicle& p : f.others) clear = clear && std::hypot(o.pose.x - p.pose.x, o.pose.y - p.pose.y) > 0.6;
    if (clear) f.others.push_back(o);
  }
  return f;
}

/// A file to write, or a one-line error naming it.
std::ofstream openForWriting(const fs::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
  return out;
}

/// Closes `out` and checks that everything reached the file.
void finish(std::ofstream& out, const fs::path& path) {
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": write error");
}

void writeCameraXml(const fs::path& path) {
  std::ofstream out = openForWriting(path);
  out << "<?xml version=\"1.0\"?>\n<root>\n  <camera>\n    <name>povray</name>\n    <image_width>" << kCam.width
      << "</image_width>\n    <image_height>" << kCam.height << "</image_height>\n    <model>\n"
      << "      <type>perspectiveProjWithoutDistortion</type>\n      <px>" << kCam.px() << "</px>\n      <py>"
      << kCam.py() << "</py>\n      <u0>" << kCam.u0() << "</u0>\n      <v0>" << kCam.v0() << "</v0>\n"
      << "    </model>\n  </camera>\n</root>\n";
  finish(out, path);
}

const char* kReadme = R"(POV-Ray validation set (independent of platoon's renderer)

Made by tests/validation/make_povray_set.cpp and tests/validation/render_povray_set.sh.
frame_NNNN.png  8-bit grey, 640x480, sRGB-encoded, anti-aliased, noise-free (add sensor noise at
                load time: platoon-accuracy --dataset adds sigma = 2 grey levels, seeded)
frame_NNNN.pov  the scene (includes room.inc); re-render with the povray options that
                `make_povray_set options` prints (povRenderOptions in tests/validation/povray_scene.hpp)
camera.xml      ViSP camera file, camera "povray": px = py = 320, u0 = 319.5, v0 = 239.5 (ViSP's
                pixel convention, measured by tests/validation/camera_convention_test.cpp)
ground_truth.csv one row per frame, SI units, angles in rad:
  file                 image file name
  marker               sphere | apriltag
  range_m, bearing_rad true d and beta of the predecessor's reference point in the follower's body
                       frame (x forward, y left; beta > 0 = to the left), planar
  camera_forward_m, camera_height_m   camera on the follower (above its reference point = floor)
  marker_forward_m, marker_height_m   marker centre on the predecessor (tag: the plate's face)
  sphere_radius_m, tag_family, tag_size_m (black square; the plate incl. white border is 10/8 of it),
  tag_id               the predecessor's tag id (the others carry 1, 2)
  marker_yaw_rad       predecessor heading minus follower heading
  marker_distance_m    horizontal distance camera -> marker centre
  fully_in_view        1 when the marker's whole outline (sphere) or plate is on the image with a
                       2 px margin, within 0.98 * 2 m of the camera (clear of the trackers'
                       range gate), and a plate faces it within 70 deg
  other_vehicles       robots further ahead in the frame (with markers; some partly hidden)
)";

int makeScenes(const fs::path& root, unsigned seed) {
  for (Marker type : {Marker::sphere, Marker::apriltag}) {
    const bool sphere = type == Marker::sphere;
    const fs::path dir = root / (sphere ? "sphere" : "apriltag");
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error(dir.string() + ": cannot create: " + ec.message());
    std::mt19937 g(seed + (sphere ? 0u : 1u));
    const int n = sphere ? 50 : 104;  // >= 40 and >= 90 fully in view, <= 5 MB of PNG
    {
      std::ofstream inc = openForWriting(dir / "room.inc");
      inc << roomInclude(type);
      finish(inc, dir / "room.inc");
    }
    if (!sphere) {
      apriltag_family_t* tf = tag36h11_create();
      for (int id = 0; id < 3; ++id) {
        image_u8_t* im = apriltag_to_image(tf, id);
        cv::Mat m(im->height, im->width, CV_8UC1);
        for (int r = 0; r < im->height; ++r)
          for (int c = 0; c < im->width; ++c) m.at<unsigned char>(r, c) = im->buf[r * im->stride + c];
        if (!cv::imwrite((dir / tagFile(id)).string(), m))
          throw std::runtime_error((dir / tagFile(id)).string() + ": cannot write");
        image_u8_destroy(im);
      }
      tag36h11_destroy(tf);
    }
    writeCameraXml(dir / "camera.xml");
    {
      std::ofstream readme = openForWriting(dir / "README.txt");
      readme << kReadme;
      finish(readme, dir / "README.txt");
    }
    std::ofstream csv = openForWriting(dir / "ground_truth.csv");
    csv << "file,marker,range_m,bearing_rad,camera_forward_m,camera_height_m,marker_forward_m,marker_height_m,"
           "sphere_radius_m,tag_family,tag_size_m,tag_id,marker_yaw_rad,marker_distance_m,fully_in_view,other_"
           "vehicles\n";
    int in_view = 0;
    for (int i = 0; i < n; ++i) {
      const Frame f = sampleFrame(type, g, i);
      const Pose& p = f.predecessor.pose;
      {
        const fs::path pov_path = dir / (f.file.substr(0, f.file.size() - 4) + ".pov");
        std::ofstream pov = openForWriting(pov_path);
        pov << "#include \"room.inc\"\n"
            << povset::povCameraStatement(kCam, cameraOf(f.follower)) << vehicleStatement(type, f.predecessor);
        for (const Vehicle& o : f.others) pov << vehicleStatement(type, o);
        finish(pov, pov_path);
      }
      // Truth: the predecessor's reference point in the follower's body frame.
      const double dx = p.x - f.follower.x, dy = p.y - f.follower.y;
      const double fx = dx * std::cos(f.follower.phi) + dy * std::sin(f.follower.phi);
      const double fy = -dx * std::sin(f.follower.phi) + dy * std::cos(f.follower.phi);
      const Vec3 marker_c =
          cameraOf(f.follower).toCamera(sphere ? p.at(0, 0, kSphereHeight) : p.at(kPlateForward, 0, kPlateHeight));
      const bool full = fullyInView(type, f.follower, p);
      in_view += full;
      char row[512];
      std::snprintf(row, sizeof row, "%s,%s,%.9f,%.9f,%.3f,%.3f,%.3f,%.3f,%.3f,36h11,%.3f,0,%.9f,%.9f,%d,%zu\n",
                    f.file.c_str(), sphere ? "sphere" : "apriltag", std::hypot(fx, fy), std::atan2(fy, fx),
                    kCameraForward, kCameraHeight, sphere ? 0.0 : kPlateForward, sphere ? kSphereHeight : kPlateHeight,
                    kSphereRadius, kTagSize, std::remainder(p.phi - f.follower.phi, 2 * kPi),
                    std::hypot(marker_c.x, marker_c.z), full ? 1 : 0, f.others.size());
      csv << row;
    }
    finish(csv, dir / "ground_truth.csv");
    std::printf("%s: %d frames, %d fully in view\n", dir.string().c_str(), n, in_view);
  }
  return 0;
}

int grey8(const std::string& in, const std::string& out) {
  const cv::Mat m = cv::imread(in, cv::IMREAD_UNCHANGED);
  if (m.empty() || m.channels() != 1) {
    std::fprintf(stderr, "make_povray_set: %s: not a grey image\n", in.c_str());
    return 1;
  }
  cv::Mat g;
  m.convertTo(g, CV_8U, m.depth() == CV_16U ? 255.0 / 65535.0 : 1.0);  // rounds, saturates
  return cv::imwrite(out, g, {cv::IMWRITE_PNG_COMPRESSION, 9}) ? 0 : 1;
}

/// A seed: a decimal integer in [0, 2^32).
bool parseSeed(const char* text, unsigned& seed) {
  if (!*text || *text == '-' || *text == '+') return false;
  char* end = nullptr;
  errno = 0;
  const unsigned long long v = std::strtoull(text, &end, 10);
  if (*end != '\0' || errno == ERANGE || v > std::numeric_limits<unsigned>::max()) return false;
  seed = static_cast<unsigned>(v);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string cmd = argc > 1 ? argv[1] : "";
  if (cmd == "scenes" && (argc == 3 || argc == 4)) {
    unsigned seed = 8;
    if (argc == 4 && !parseSeed(argv[3], seed)) {
      std::fprintf(stderr, "make_povray_set: error: SEED '%s' is not an integer in [0, 4294967295]\n", argv[3]);
      return 2;
    }
    try {
      return makeScenes(argv[2], seed);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "make_povray_set: error: %s\n", e.what());
      return 1;
    }
  }
  if (cmd == "grey8" && argc == 4) return grey8(argv[2], argv[3]);
  if (cmd == "options" && argc == 2) return std::printf("%s\n", povset::povRenderOptions(kCam).c_str()) > 0 ? 0 : 1;
  std::fprintf(stderr, "usage: make_povray_set scenes OUTDIR [SEED] | grey8 IN.png OUT.png | options\n");
  return 2;
}
