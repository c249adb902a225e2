// Where POV-Ray puts its optical axis, its focal length and its axes, in ViSP's pixel convention
// (centre of the top-left pixel = (0, 0)), measured on small renders made at test time.
//
// Targets are emissive discs facing the camera (parallel to the image plane): the image of such a
// disc is an exact circle centred on the projection of the disc's centre, so its centroid is that
// projection (a sphere off axis images to an ellipse whose centroid is not). Without anti-aliasing
// every pixel is one ray through its centre, so the rendered mask must equal the mask predicted by
// casting ViSP-convention rays, pixel for pixel (a half-pixel offset would flip a whole rim); with
// the set's anti-aliasing and linear output the intensity centroid is the sub-pixel centre.

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "platoon/camera/mounting.hpp"
#include "povray_scene.hpp"
#include "temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using povset::Vec3;

const povset::PovCamera kCam{};
// A camera away from the world origin, not along a world axis: the world-to-POV mapping is exercised too.
const povset::CameraPose kPose{{0.7, -0.4, 0.3}, 0.6};
const char* kEmissive = "ambient 0 diffuse 0 emission 1";

/// The renders' directory for the whole test program, removed when it ends (kept if a test failed).
platoon::test::TempDir& workTempDir() {
  static platoon::test::TempDir dir("povray-convention");
  return dir;
}
fs::path workDir() { return workTempDir().path(); }

/// Renders `objects` seen from kPose; returns the linear intensity in [0, 1], row-major.
cv::Mat render(const std::string& name, const std::string& objects, bool antialias) {
  const fs::path dir = workDir();
  const fs::path scene = dir / (name + ".pov"), png = dir / (name + ".png");
  {
    std::ofstream out(scene);
    out << "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }\nbackground { rgb 0 }\n"
        << povset::povCameraStatement(kCam, kPose) << objects;
  }
  std::string options = povset::povRenderOptions(kCam);
  options.replace(options.find("File_Gamma=sRGB"), 15, "File_Gamma=1.0");  // linear: intensity = coverage
  if (!antialias) options.replace(options.find("+A0.05"), 6, "-A");
  const std::string cmd = std::string(PLATOON_POVRAY) + " +I" + scene.string() + " +O" + png.string() + " " + options +
                          " +L" + dir.string() + " >" + (dir / (name + ".log")).string() + " 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  cv::Mat img = cv::imread(png.string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(img.type(), CV_16UC1);
  cv::Mat out;
  img.convertTo(out, CV_64F, 1.0 / 65535.0);
  return out;
}

struct Disc {
  Vec3 centre_cam;  ///< camera frame [m]
  double radius_m;
  double u() const { return kCam.u0() + kCam.px() * centre_cam.x / centre_cam.z; }
  double v() const { return kCam.v0() + kCam.py() * centre_cam.y / centre_cam.z; }
  double radiusPx() const { return kCam.px() * radius_m / centre_cam.z; }
  std::string pov() const {
    const Vec3 w =
        kPose.position + centre_cam.x * kPose.right() + centre_cam.y * kPose.down() + centre_cam.z * kPose.forward();
    return "disc { " + povset::pov(w) + ", " + povset::pov(-1.0 * kPose.forward()) + ", " + std::to_string(radius_m) +
           " pigment { rgb 1 } finish { " + kEmissive + " } }\n";
  }
};

/// Discs at image positions off the pixel lattice, on axis and towards every corner, 12 px radius.
std::vector<Disc> discs() {
  const double targets[][3] = {{319.5, 239.5, 1.0}, {100.3, 239.5, 1.5}, {545.27, 80.61, 0.8},
                               {33.4, 420.85, 2.0}, {600.1, 30.2, 1.2},  {250.77, 300.13, 0.6}};
  std::vector<Disc> out;
  for (const auto& t : targets) {
    const double Z = t[2];
    out.push_back({{(t[0] - kCam.u0()) / kCam.px() * Z, (t[1] - kCam.v0()) / kCam.py() * Z, Z}, 12.0 * Z / kCam.px()});
  }
  return out;
}

/// Intensity-weighted centroid in a window of half-size `half` [px] around (u, v).
void centroid(const cv::Mat& I, double u, double v, int half, double& cu, double& cv_, double& mass) {
  double s = 0, su = 0, sv = 0;
  for (int r = std::max(0, int(v) - half); r <= std::min(I.rows - 1, int(v) + half); ++r)
    for (int c = std::max(0, int(u) - half); c <= std::min(I.cols - 1, int(u) + half); ++c) {
      const double w = I.at<double>(r, c);
      s += w, su += w * c, sv += w * r;
    }
  mass = s, cu = s > 0 ? su / s : -1, cv_ = s > 0 ? sv / s : -1;
}

class PovrayCamera : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string objects;
    for (const Disc& d : discs()) objects += d.pov();
    aliased_ = new cv::Mat(render("discs_noaa", objects, false));
    antialiased_ = new cv::Mat(render("discs_aa", objects, true));
  }
  static void TearDownTestSuite() {
    delete aliased_;
    delete antialiased_;
    if (::testing::Test::HasFailure()) workTempDir().keep();
  }
  static cv::Mat* aliased_;
  static cv::Mat* antialiased_;
};
cv::Mat* PovrayCamera::aliased_ = nullptr;
cv::Mat* PovrayCamera::antialiased_ = nullptr;

TEST_F(PovrayCamera, EveryPixelIsTheRayThroughItsCentreInVispConvention) {
  const cv::Mat& I = *aliased_;
  ASSERT_EQ(I.cols, kCam.width);
  ASSERT_EQ(I.rows, kCam.height);
  int lit = 0, mismatched = 0;
  for (int r = 0; r < I.rows; ++r)
    for (int c = 0; c < I.cols; ++c) {
      // ViSP ray through pixel centre (c, r), on each disc's plane Z = const.
      const double x = (c - kCam.u0()) / kCam.px(), y = (r - kCam.v0()) / kCam.py();
      bool inside = false, near_rim = false;
      for (const Disc& d : discs()) {
        const double rho = std::hypot(x * d.centre_cam.z - d.centre_cam.x, y * d.centre_cam.z - d.centre_cam.y);
        inside = inside || rho < d.radius_m;
        near_rim = near_rim || std::abs(rho - d.radius_m) * kCam.px() / d.centre_cam.z < 0.02;
      }
      const bool rendered = I.at<double>(r, c) > 0.5;
      lit += rendered;
      if (rendered != inside && !near_rim) ++mismatched;
    }
  EXPECT_EQ(mismatched, 0);
  EXPECT_GT(lit, 6 * 400);  // six discs of ~450 px each
}

// Without anti-aliasing a disc's centroid is quantized by the pixel lattice (up to ~0.1 px at 12 px
// radius): it must be the centroid of the pixels whose ViSP-convention centre ray hits the disc.
TEST_F(PovrayCamera, DiscCentroidsAreTheVispProjectionWithoutAntialiasing) {
  for (const Disc& d : discs()) {
    double cu = 0, cv_ = 0, mass = 0;
    centroid(*aliased_, d.u(), d.v(), 20, cu, cv_, mass);
    double n = 0, su = 0, sv = 0;
    for (int r = int(d.v()) - 20; r <= int(d.v()) + 20; ++r)
      for (int c = int(d.u()) - 20; c <= int(d.u()) + 20; ++c) {
        const double x = (c - kCam.u0()) / kCam.px() * d.centre_cam.z, y = (r - kCam.v0()) / kCam.py() * d.centre_cam.z;
        if (std::hypot(x - d.centre_cam.x, y - d.centre_cam.y) < d.radius_m) n += 1, su += c, sv += r;
      }
    EXPECT_NEAR(mass, n, 2.0) << d.u() << ", " << d.v();
    EXPECT_NEAR(cu, su / n, 0.05);
    EXPECT_NEAR(cv_, sv / n, 0.05);
  }
}

TEST_F(PovrayCamera, DiscCentroidsAreTheVispProjectionWithTheSetsAntialiasing) {
  for (const Disc& d : discs()) {
    double cu = 0, cv_ = 0, mass = 0;
    centroid(*antialiased_, d.u(), d.v(), 20, cu, cv_, mass);
    EXPECT_NEAR(mass, M_PI * d.radiusPx() * d.radiusPx(), 0.01 * mass) << d.u() << ", " << d.v();
    EXPECT_NEAR(cu, d.u(), 0.05);
    EXPECT_NEAR(cv_, d.v(), 0.05);
  }
}

// World to image through our own frames: a point to the follower's left (body y > 0) appears left of
// the principal point and gives a positive bearing through predecessorFromMarkerCentre; a point above
// the camera appears above it.
TEST(PovrayWorld, HandednessAndBearingSignMatchOurFrames) {
  const double bearing = 30.0 * M_PI / 180.0, dist = 1.2, rise = 0.15;
  const Vec3 body_left{-std::sin(kPose.heading), std::cos(kPose.heading), 0};
  const Vec3 target = kPose.position + dist * std::cos(bearing) * kPose.forward() +
                      dist * std::sin(bearing) * body_left + Vec3{0, 0, rise};
  const double radius = 0.02;
  const std::string disc = "disc { " + povset::pov(target) + ", " + povset::pov(-1.0 * kPose.forward()) + ", " +
                           std::to_string(radius) + " pigment { rgb 1 } finish { " + kEmissive + " } }\n";
  const cv::Mat I = render("world", disc, true);
  // Find the disc anywhere on the image.
  double cu = 0, cv_ = 0, mass = 0;
  centroid(I, kCam.width / 2.0, kCam.height / 2.0, kCam.width, cu, cv_, mass);
  ASSERT_GT(mass, 10.0);
  EXPECT_LT(cu, kCam.u0() - 100.0);
  EXPECT_LT(cv_, kCam.v0() - 20.0);
  const Vec3 c = kPose.toCamera(target);
  EXPECT_NEAR(cu, kCam.u0() + kCam.px() * c.x / c.z, 0.05);
  EXPECT_NEAR(cv_, kCam.v0() + kCam.py() * c.y / c.z, 0.05);
  // Back through our frames: the measured pixel, at the true depth, is a marker at bearing +30 deg.
  const double Z = c.z;
  const platoon::RangeBearing rb =
      platoon::predecessorFromMarkerCentre((cu - kCam.u0()) / kCam.px() * Z, (cv_ - kCam.v0()) / kCam.py() * Z, Z,
                                           platoon::CameraMount{}, platoon::MarkerSpec{});
  EXPECT_NEAR(rb.bearing, bearing, 0.05 / kCam.px());
  EXPECT_NEAR(rb.range, dist, 1e-3);
}

// The tag bitmap on the plate: each bitmap pixel is one texel with sharp, exactly placed edges
// (no interpolation, no half-texel shift, not mirrored), on a plate yawed by 25 deg.
TEST(PovrayWorld, TagPlateImageMapIsExactAndUnmirrored) {
  const fs::path dir = workDir();
  // A 4x4 bitmap, asymmetric so that a mirror or a flip shows: black except three white texels.
  const int n = 4;
  cv::Mat bitmap(n, n, CV_8UC1, cv::Scalar(0));
  bitmap.at<unsigned char>(0, 0) = bitmap.at<unsigned char>(0, 1) = bitmap.at<unsigned char>(2, 3) = 255;
  const fs::path png = dir / "bitmap.png";
  ASSERT_TRUE(cv::imwrite(png.string(), bitmap));
  const double plate = 0.2, yaw = 25.0 * M_PI / 180.0;
  // Plate centre 0.6 m ahead, its local axes: x right (as seen), y up, z into the plate, yawed about up.
  const Vec3 centre = kPose.position + 0.6 * kPose.forward() + Vec3{0, 0, 0.02};
  const Vec3 ex = std::cos(yaw) * kPose.right() + std::sin(yaw) * kPose.forward();
  const Vec3 ez = -std::sin(yaw) * kPose.right() + std::cos(yaw) * kPose.forward();
  const Vec3 ey{0, 0, 1};
  const std::string object = "object {\n" + povset::povTagPlate(png.string(), plate, 0.004, 0.0, 1.0, kEmissive) +
                             "  " + povset::povMatrix(ex, ey, ez, centre) + "\n}\n";
  const cv::Mat I = render("plate", object, false);
  int on_plate = 0, mismatched = 0;
  for (int r = 0; r < I.rows; ++r)
    for (int c = 0; c < I.cols; ++c) {
      // ViSP ray through the pixel centre, in world coordinates, meets the plane z_local = 0.
      const double x = (c - kCam.u0()) / kCam.px(), y = (r - kCam.v0()) / kCam.py();
      const Vec3 ray = x * kPose.right() + y * kPose.down() + kPose.forward();
      const double t = dot(centre - kPose.position, ez) / dot(ray, ez);
      const Vec3 hit = kPose.position + t * ray - centre;
      const double s = (dot(hit, ex) / plate + 0.5) * n, q = (0.5 - dot(hit, ey) / plate) * n;  // texel coords
      if (s < 0 || q < 0 || s >= n || q >= n) continue;
      // Distance to the nearest texel edge, roughly in image pixels.
      const double texel_px = kCam.px() * plate / n / t;
      const double edge = std::min({s - std::floor(s), std::ceil(s) - s, q - std::floor(q), std::ceil(q) - q});
      if (edge * texel_px < 0.05) continue;
      ++on_plate;
      const bool white = bitmap.at<unsigned char>(int(q), int(s)) > 0;
      if (white != (I.at<double>(r, c) > 0.5)) ++mismatched;
    }
  EXPECT_GT(on_plate, 10000);
  EXPECT_EQ(mismatched, 0);
}

}  // namespace
