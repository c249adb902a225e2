// False positives on real footage: a cluttered camera sequence without any white sphere or AprilTag
// (ViSP's model-based-tracker sequence mbt/cube: a desk with a textured cube, a cardboard tube, a
// phone, a hand; plus the Solvay 1927 photograph and the Klimt painting). Neither tracker may report
// a measurement on any frame (ok, or out_of_range: a marker found beyond the range is a detection
// too), neither per frame with a fresh tracker nor with one tracker run over the whole sequence in
// order (its tracking window in play), and the AprilTag detector may not decode any tag of any id.
// A positive control shows these checks can fail: the same trackers, with the same settings, must
// find a sphere drawn into some of the same frames and an AprilTag pasted in from the POV-Ray set.
// The list is data/validation/real-negatives.txt (paths relative to visp-images-data's ViSP-images).

#include <gtest/gtest.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/detection/vpDetectorAprilTag.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "platoon/camera/camera_response.hpp"
#include "platoon/io/formats/grey_image.hpp"
#include "platoon/io/runners/labelled_dataset.hpp"
#include "platoon/perception/marker_tracker.hpp"
#include "platoon/render/renderer.hpp"

namespace {

namespace fs = std::filesystem;
const std::string kImages = "/usr/share/visp-images-data/ViSP-images/";

std::vector<std::string> negatives() {
  std::ifstream in(std::string(PLATOON_DATA_DIR) + "/validation/real-negatives.txt");
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') out.push_back(line);
  return out;
}

/// Every frame of mbt/cube, in order.
std::vector<std::string> cubeSequence() {
  std::vector<std::string> out;
  static const std::regex frame(R"(image\d{4}\.pgm)");
  for (const auto& e : fs::directory_iterator(kImages + "mbt/cube"))
    if (std::regex_match(e.path().filename().string(), frame)) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

/// A pinhole with a 90 deg horizontal angle of view for an image of this size (at 640x480 the
/// POV-Ray set's camera: px = py = 320, u0 = 319.5, v0 = 239.5).
platoon::CameraModel cameraFor(const vpImage<unsigned char>& I) {
  platoon::CameraModel c;
  c.width = I.getWidth(), c.height = I.getHeight();
  c.cam.initPersProjWithoutDistortion(0.5 * c.width, 0.5 * c.width, 0.5 * c.width - 0.5, 0.5 * c.height - 0.5);
  return c;
}

vpImage<unsigned char> readFrame(const std::string& path) {
  vpImage<unsigned char> I;
  const cv::Mat img = platoon::readGreyImage(path);
  if (!img.empty()) platoon::toVispImage(img, I);
  return I;
}

// The trackers' settings, the same for the negatives and the positive control.
const platoon::TrackerOptions kOptions{};
platoon::MarkerSpec sphereSpec() { return {}; }  // R = 0.05 m on the reference point
platoon::MarkerSpec tagSpec() {
  platoon::MarkerSpec tag;
  tag.type = platoon::MarkerType::apriltag;  // 36h11, 0.16 m, id 0
  return tag;
}

/// A measurement, valid or beyond the range: either way the tracker claims a marker.
bool claimsAMarker(const platoon::MarkerMeasurement& m) {
  return m.valid() || m.status == platoon::TrackStatus::out_of_range;
}

/// Tags of any id vpDetectorAprilTag decodes, as shipped and with the tracker's decimation.
std::vector<std::string> decodedTags(const vpImage<unsigned char>& I) {
  std::vector<std::string> out;
  for (float decimate : {1.0f, 2.0f}) {
    vpDetectorAprilTag detector;
    detector.setAprilTagQuadDecimate(decimate);
    detector.detect(I);
    for (std::size_t k = 0; k < detector.getNbObjects(); ++k) out.push_back(detector.getMessage(k));
  }
  return out;
}

TEST(RealNegatives, TheListIsThereAndReadable) {
  const auto files = negatives();
  ASSERT_GE(files.size(), 50u);
  for (const auto& f : files) EXPECT_GT(readFrame(kImages + f).getSize(), 0u) << f;
  EXPECT_GE(cubeSequence().size(), 200u);
}

TEST(RealNegatives, NoTrackerReportsAMeasurementOnMarkerFreeFootage) {
  int frames = 0, sphere_claims = 0, tag_claims = 0, tags_decoded = 0;
  for (const auto& f : negatives()) {
    const vpImage<unsigned char> I = readFrame(kImages + f);
    if (I.getSize() == 0) continue;
    ++frames;
    const platoon::CameraModel cam = cameraFor(I);
    const auto ms = platoon::makeTracker(cam, {}, sphereSpec(), kOptions)->track(I);
    if (claimsAMarker(ms)) {
      ++sphere_claims;
      ADD_FAILURE() << "sphere tracker: " << f << ": " << platoon::toString(ms.status) << ", d = " << ms.range
                    << " m at (" << ms.u << ", " << ms.v << ")";
    }
    const auto mt = platoon::makeTracker(cam, {}, tagSpec(), kOptions)->track(I);
    if (claimsAMarker(mt)) {
      ++tag_claims;
      ADD_FAILURE() << "apriltag tracker: " << f << ": " << platoon::toString(mt.status) << ", d = " << mt.range
                    << " m";
    }
    for (const auto& msg : decodedTags(I)) ++tags_decoded, ADD_FAILURE() << f << ": " << msg;
  }
  EXPECT_GE(frames, 50);
  EXPECT_EQ(sphere_claims, 0) << "of " << frames << " frames";
  EXPECT_EQ(tag_claims, 0) << "of " << frames << " frames";
  EXPECT_EQ(tags_decoded, 0) << "of " << frames << " frames";
}

// One tracker of each kind over the whole sequence in order, as platoon-track runs them: a
// tracking window that follows a false candidate from frame to frame must not turn it into a
// measurement either.
TEST(RealNegatives, NoMeasurementFromOneTrackerOverTheWholeSequence) {
  const auto files = cubeSequence();
  ASSERT_FALSE(files.empty());
  const vpImage<unsigned char> first = readFrame(files.front());
  const platoon::CameraModel cam = cameraFor(first);
  auto sphere = platoon::makeTracker(cam, {}, sphereSpec(), kOptions);
  auto tag = platoon::makeTracker(cam, {}, tagSpec(), kOptions);
  int sphere_claims = 0, tag_claims = 0;
  for (const auto& f : files) {
    const vpImage<unsigned char> I = readFrame(f);
    ASSERT_EQ(I.getWidth(), cam.width) << f;
    const auto ms = sphere->track(I);
    if (claimsAMarker(ms))
      ++sphere_claims, ADD_FAILURE() << "sphere tracker: " << f << ": " << platoon::toString(ms.status);
    const auto mt = tag->track(I);
    if (claimsAMarker(mt))
      ++tag_claims, ADD_FAILURE() << "apriltag tracker: " << f << ": " << platoon::toString(mt.status);
  }
  EXPECT_EQ(sphere_claims, 0) << "of " << files.size() << " frames";
  EXPECT_EQ(tag_claims, 0) << "of " << files.size() << " frames";
}

// Real frames the positive control draws into.
const char* const kControlFrames[] = {"mbt/cube/image0000.pgm", "mbt/cube/image0100.pgm", "mbt/cube/image0200.pgm"};

// Positive control, sphere: our renderer draws the sphere in the void twice, on black and on white,
// which gives its linear radiance S0 and its coverage alpha per pixel; it is composited over the
// real frame in linear intensity (the frame taken as sRGB, as the trackers assume by default), at a
// place and distance the tracker is specified for. The same tracker as above must measure it.
TEST(RealNegatives, PositiveControlFindsASphereDrawnIntoTheSameFrames) {
  struct Place {
    double X, Y, Z;
  };  // sphere centre in the camera frame [m]
  const Place places[] = {{0.15, 0.05, 1.0}, {-0.35, -0.08, 1.4}, {0.30, 0.10, 0.8}};
  platoon::RenderOptions opt = platoon::voidTestPattern();
  opt.response.noise_sigma = 0;  // the real frame brings its own
  const platoon::CameraResponse srgb = platoon::CameraResponse::srgb();
  for (std::size_t k = 0; k < std::size(kControlFrames); ++k) {
    vpImage<unsigned char> I = readFrame(kImages + kControlFrames[k]);
    ASSERT_EQ(I.getWidth(), 640u);
    const platoon::CameraModel cam = cameraFor(I);
    const Place& p = places[k];
    vpHomogeneousMatrix cMo;
    cMo[0][3] = p.X, cMo[1][3] = p.Y, cMo[2][3] = p.Z;
    vpImage<unsigned char> on_black, on_white;
    opt.scene.background = 0.0;
    platoon::SceneRenderer(cam, opt).render(on_black, {platoon::MarkerInView{cMo, sphereSpec(), 0}});
    opt.scene.background = 255.0;
    platoon::SceneRenderer(cam, opt).render(on_white, {platoon::MarkerInView{cMo, sphereSpec(), 0}});
    for (unsigned i = 0; i < I.getSize(); ++i) {
      const double uncovered = (on_white.bitmap[i] - on_black.bitmap[i]) / 255.0;
      const double lin = on_black.bitmap[i] + uncovered * srgb.toLinear(I.bitmap[i]);
      I.bitmap[i] = static_cast<unsigned char>(std::lround(srgb.encode(lin)));
    }
    const auto m = platoon::makeTracker(cam, {}, sphereSpec(), kOptions)->track(I);
    EXPECT_TRUE(m.valid()) << kControlFrames[k] << ": " << platoon::toString(m.status);
    if (!m.valid()) continue;
    // Mounts at the reference point: d = horizontal distance, beta = atan2(-X, Z).
    EXPECT_NEAR(m.range, std::hypot(p.X, p.Z), 0.03 * std::hypot(p.X, p.Z)) << kControlFrames[k];
    EXPECT_NEAR(m.bearing, std::atan2(-p.X, p.Z), 0.01) << kControlFrames[k];
  }
}

// Positive control, AprilTag: the plate of an easy POV-Ray set frame (fully in view, 0.6-1.4 m,
// nearly facing the camera, no other robot) cut out and pasted at the same pixels into a real frame.
// Both cameras are the same pinhole, so the set's truth still holds.
TEST(RealNegatives, PositiveControlFindsATagPastedIntoTheSameFrames) {
  const auto set = platoon::loadLabelledDataset(std::string(PLATOON_DATA_DIR) + "/validation/povray/apriltag", "");
  std::size_t used = 0;
  for (const auto& f : set.frames) {
    if (used == std::size(kControlFrames)) break;
    if (!f.fully_in_view || f.range_m < 0.6 || f.range_m > 1.4 || std::abs(f.yaw_rad) > 0.35) continue;
    vpImage<unsigned char> I = readFrame(kImages + kControlFrames[used]);
    const vpImage<unsigned char> src = readFrame(f.image_path);
    ASSERT_EQ(I.getWidth(), src.getWidth());
    ASSERT_EQ(I.getHeight(), src.getHeight());
    // The plate's image (white border included) from the truth, plus a margin.
    const platoon::Pose2 pred{f.range_m * std::cos(f.bearing_rad), f.range_m * std::sin(f.bearing_rad), f.yaw_rad};
    const vpHomogeneousMatrix cMo = platoon::markerInCamera({}, pred, f.camera_mount, f.marker);
    const double h = 0.5 * 1.25 * f.marker.tag_size_m;
    double u_min = 1e9, u_max = -1e9, v_min = 1e9, v_max = -1e9;
    for (int c = 0; c < 4; ++c) {
      const vpColVector q = cMo * vpColVector{(c & 1) ? h : -h, (c & 2) ? h : -h, 0.0, 1.0};
      double u = 0, v = 0;
      vpMeterPixelConversion::convertPoint(set.camera.cam, q[0] / q[2], q[1] / q[2], u, v);
      u_min = std::min(u_min, u), u_max = std::max(u_max, u), v_min = std::min(v_min, v), v_max = std::max(v_max, v);
    }
    const int margin = 6;
    const int r0 = std::max(0, static_cast<int>(v_min) - margin),
              r1 = std::min<int>(I.getHeight() - 1, static_cast<int>(v_max) + margin);
    const int c0 = std::max(0, static_cast<int>(u_min) - margin),
              c1 = std::min<int>(I.getWidth() - 1, static_cast<int>(u_max) + margin);
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c) I[r][c] = src[r][c];
    const std::string what = std::string(kControlFrames[used]) + " + " + f.image_path;
    ++used;
    platoon::TrackerOptions opt = kOptions;
    opt.tag_id = f.tag_id;
    const auto m = platoon::makeTracker(set.camera, f.camera_mount, f.marker, opt)->track(I);
    EXPECT_TRUE(m.valid()) << what << ": " << platoon::toString(m.status);
    if (m.valid()) {
      EXPECT_NEAR(m.range, f.range_m, 0.03 * f.range_m) << what;
      EXPECT_NEAR(m.bearing, f.bearing_rad, 0.01) << what;
    }
    // The raw detector's check above can fail too: it decodes the pasted tag (at least undecimated).
    const auto tags = decodedTags(I);
    EXPECT_GE(std::count(tags.begin(), tags.end(), "36h11 id: 0"), 1) << what;
  }
  EXPECT_EQ(used, std::size(kControlFrames));
}

}  // namespace
