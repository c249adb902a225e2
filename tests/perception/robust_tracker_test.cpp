// Trackers on frames that look like a camera's: sRGB-encoded, with distractors as bright as the
// marker (doors, floor tiles, lamps, rings), the mast under the sphere, the image border. Scenes
// are drawn in linear intensity (OpenCV shapes, our sphere and tag renderers), then encoded with
// the sRGB curve and given sensor noise, as a camera would.
#include <visp3/io/vpImageIo.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <opencv2/imgproc.hpp>
#include <random>

#include "platoon/camera/camera_response.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/core/stats.hpp"
#include "platoon/io/formats/scenario.hpp"
#include "platoon/kinematics/unicycle.hpp"
#include "platoon/perception/apriltag_tracker.hpp"
#include "platoon/perception/sphere_tracker.hpp"
#include "platoon/render/renderer.hpp"
#include "test_helpers.hpp"

using namespace platoon;
namespace fs = std::filesystem;

namespace {

MarkerSpec sphereSpec() {
  MarkerSpec m;
  m.type = MarkerType::sphere;
  return m;
}

// A linear 640x480 scene: grey 60 background, then `draw` (OpenCV on the same pixels).
struct DrawnScene {
  vpImage<unsigned char> I{480, 640, 60};
  cv::Mat view() { return cv::Mat(480, 640, CV_8UC1, I.bitmap); }
  void sphere(const Pose2& carrier) {
    const MarkerSpec m = sphereSpec();
    const vpHomogeneousMatrix cMo = markerInCamera(Pose2{}, carrier, CameraMount{}, m);
    // Our renderer draws the sphere in the void (linear, no noise), then it replaces the grey of I.
    RenderOptions ro = voidTestPattern();
    ro.response.noise_sigma = 0.0;
    vpImage<unsigned char> S;
    SceneRenderer(defaultCamera(), ro).render(S, {MarkerInView{cMo, m, 0}});
    const unsigned char grey = S[0][0];
    for (unsigned k = 0; k < I.getSize(); ++k)
      if (S.bitmap[k] != grey) I.bitmap[k] = S.bitmap[k];
  }
  // sRGB encoding and sensor noise (sigma 2 grey levels), as a camera writes the frame.
  vpImage<unsigned char> encoded(unsigned seed = 1) const {
    const CameraResponse srgb = CameraResponse::srgb();
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 2.0);
    vpImage<unsigned char> out(I.getHeight(), I.getWidth());
    for (unsigned k = 0; k < I.getSize(); ++k)
      out.bitmap[k] =
          static_cast<unsigned char>(std::clamp(std::lround(srgb.encode(I.bitmap[k]) + noise(rng)), 0L, 255L));
    return out;
  }
};

MarkerMeasurement trackSphere(const vpImage<unsigned char>& I) {
  SphereTracker t(defaultCamera(), CameraMount{}, sphereSpec(), TrackerOptions{});
  return t.track(I);
}

// The sphere at 1 m, 8 deg to the left: on the image near (275, 240), radius about 16 px.
const Pose2 kSphere{std::cos(deg2rad(8)), std::sin(deg2rad(8)), 0.0};

void expectSphereAtKSphere(const MarkerMeasurement& r) {
  ASSERT_EQ(r.status, TrackStatus::ok);
  EXPECT_NEAR(r.range, 1.0, 0.01);
  EXPECT_NEAR(r.bearing, deg2rad(8), deg2rad(0.1));
}

}  // namespace

TEST(CameraResponse, RoundTripAndKnownValues) {
  for (const char* spec : {"srgb", "linear", "2.2"}) {
    const CameraResponse r = CameraResponse::parse(spec);
    for (int e = 0; e < 256; ++e) {
      EXPECT_NEAR(r.encode(r.toLinear(static_cast<unsigned char>(e))), e, 1e-3) << spec << " " << e;
      if (e > 0) {
        EXPECT_GT(r.toLinear(static_cast<unsigned char>(e)), r.toLinear(static_cast<unsigned char>(e - 1))) << spec;
      }
    }
    EXPECT_DOUBLE_EQ(r.toLinear(0), 0.0);
    EXPECT_NEAR(r.toLinear(255), 255.0, 1e-3);
  }
  // sRGB: 128 encodes 21.6 % of full scale (IEC 61966-2-1), below 0.04045 the curve is linear / 12.92.
  EXPECT_NEAR(CameraResponse::srgb().toLinear(128), 255.0 * std::pow((128 / 255.0 + 0.055) / 1.055, 2.4), 1e-3);
  EXPECT_NEAR(CameraResponse::srgb().toLinear(10), 10.0 / 12.92, 1e-4);
  EXPECT_NEAR(CameraResponse::parse("2.2").toLinear(128), 255.0 * std::pow(128 / 255.0, 2.2), 1e-3);
  for (const char* bad : {"", "abc", "0", "-1", "2.2x", "sRGB"}) {
    try {
      CameraResponse::parse(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.field(), "tracker.response");
    }
  }
}

TEST(SphereTracker, IgnoresAWhitePanelAsBrightAsTheSphere) {
  DrawnScene s;
  cv::rectangle(s.view(), cv::Rect(250, 120, 90, 200), cv::Scalar(240), cv::FILLED);
  EXPECT_EQ(trackSphere(s.encoded()).status, TrackStatus::implausible_shape);
}

TEST(SphereTracker, IgnoresABrightCheckerFloor) {
  DrawnScene s;
  for (int y = 260; y < 480; y += 40)
    for (int x = (y / 40) % 2 * 40; x < 640; x += 80)
      cv::rectangle(s.view(), cv::Rect(x, y, 40, 40), cv::Scalar(230), cv::FILLED);
  const MarkerMeasurement r = trackSphere(s.encoded());
  EXPECT_EQ(r.status, TrackStatus::implausible_shape);
}

TEST(SphereTracker, IgnoresARingAndALamp) {
  // A ring (dark inside) and a flat saturated disc, both the size of a sphere at 1 m.
  DrawnScene ring;
  cv::circle(ring.view(), cv::Point(320, 240), 16, cv::Scalar(235), cv::FILLED, cv::LINE_AA);
  cv::circle(ring.view(), cv::Point(320, 240), 9, cv::Scalar(60), cv::FILLED, cv::LINE_AA);
  EXPECT_EQ(trackSphere(ring.encoded()).status, TrackStatus::implausible_shape);
  DrawnScene lamp;
  cv::circle(lamp.view(), cv::Point(320, 240), 16, cv::Scalar(255), cv::FILLED, cv::LINE_AA);
  EXPECT_EQ(trackSphere(lamp.encoded()).status, TrackStatus::implausible_shape);
}

TEST(SphereTracker, AHalfDiscAtTheBorderIsNoMeasurement) {
  DrawnScene flat;  // a flat half-disc on the left border: not a sphere
  cv::circle(flat.view(), cv::Point(0, 240), 20, cv::Scalar(235), cv::FILLED, cv::LINE_AA);
  EXPECT_EQ(trackSphere(flat.encoded()).status, TrackStatus::implausible_shape);
  DrawnScene cut;  // a real sphere cut by the left border: a verified outline touching it
  cut.sphere(Pose2{0.5 * std::cos(deg2rad(44)), 0.5 * std::sin(deg2rad(44)), 0.0});
  EXPECT_EQ(trackSphere(cut.encoded()).status, TrackStatus::cut_by_border);
}

TEST(SphereTracker, FindsTheSphereNextToADoor) {
  DrawnScene s;
  cv::rectangle(s.view(), cv::Rect(150, 60, 100, 330), cv::Scalar(240), cv::FILLED);  // ends 9 px left of the sphere
  s.sphere(kSphere);
  expectSphereAtKSphere(trackSphere(s.encoded()));
}

TEST(SphereTracker, FindsTheSphereWhoseLimbRunsAlongTheDoorsEdge) {
  // The paper scenario's room at the frame where seed 3's loop lost follower 1's predecessor for
  // one frame (t = 19.23 s, 0.77 m), with that frame's noise (follower 1's camera: seed 3 + 7919,
  // frame 577): the door's edge runs down the sphere's right limb, which is as bright as the door
  // there, so a quarter of the outline's rays find no edge. Half of them on the sphere's cone is
  // what verifies it; a closed outline needs two thirds with an edge (it needed three quarters).
  const Scenario sc =
      loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml", {"marker.type=sphere", "seed=3"});
  const VehicleState self{Pose2{4.53023262, 0.136401022, 0.20563727}, Command{0.304961772, 0.0546357688}, 1};
  const VehicleState ahead{Pose2{5.28622365, 0.296769369, 0.344}, Command{0.3, 0.06}, 0};
  const RangeBearing truth = rangeBearing(self.pose, ahead.pose);
  TrackerOptions options = sc.tracker;
  options.response = sc.render.response.curve.spec();
  RenderOptions r = sc.render;
  r.seed = sc.render.seed + 7919;
  SceneRenderer camera(sc.camera_model, r, sc.camera_mount, sc.marker);
  for (int frame = 0; frame < 577; ++frame) camera.beginFrame();
  vpImage<unsigned char> I;
  camera.render(I, self, {ahead});
  const MarkerMeasurement m = SphereTracker(sc.camera_model, sc.camera_mount, sc.marker, options).track(I);
  ASSERT_EQ(m.status, TrackStatus::ok);
  EXPECT_NEAR(m.range, truth.range, 0.01 * truth.range);
  EXPECT_NEAR(m.bearing, truth.bearing, deg2rad(0.1));
}

TEST(SphereTracker, FindsTheSphereOnItsMastAboveTheBody) {
  DrawnScene s;
  cv::rectangle(s.view(), cv::Rect(200, 300, 150, 110), cv::Scalar(25), cv::FILLED);  // dark body
  cv::rectangle(s.view(), cv::Rect(272, 240, 6, 60), cv::Scalar(120), cv::FILLED);    // mast, into the sphere
  cv::rectangle(s.view(), cv::Rect(0, 400, 640, 80), cv::Scalar(150), cv::FILLED);    // floor
  s.sphere(kSphere);
  expectSphereAtKSphere(trackSphere(s.encoded()));
}

TEST(Trackers, BeyondTheRangeGateIsMeasuredButNotValid) {
  for (MarkerType type : {MarkerType::sphere, MarkerType::apriltag}) {
    MarkerSpec m;
    m.type = type;
    SceneRenderer scene(defaultCamera(), voidTestPattern());
    vpImage<unsigned char> I;
    const Pose2 far{2.3 * std::cos(deg2rad(5)), 2.3 * std::sin(deg2rad(5)), 0.0};
    scene.render(I, {MarkerInView{markerInCamera(Pose2{}, far, CameraMount{}, m), m, 0}});
    TrackerOptions opt;
    opt.response = "linear";  // our void renderer's frames
    auto tracker = makeTracker(defaultCamera(), CameraMount{}, m, opt);
    if (type == MarkerType::sphere) {
      // A sphere is measured beyond the gate when it was tracked there from inside (from 1.8 m,
      // 6 cm a frame: the tracker refuses jumps no vehicle makes in a frame); found fresh out
      // there, it is not reported (clutter imitates small far spheres).
      EXPECT_EQ(tracker->track(I).status, TrackStatus::not_found);
      for (int k = 0; k < 9; ++k) {
        const double d = 1.8 + 0.06 * k;
        vpImage<unsigned char> nearer;
        const Pose2 at{d * std::cos(deg2rad(5)), d * std::sin(deg2rad(5)), 0.0};
        scene.render(nearer, {MarkerInView{markerInCamera(Pose2{}, at, CameraMount{}, m), m, 0}});
        const TrackStatus s = tracker->track(nearer).status;
        ASSERT_TRUE(k == 0 ? s == TrackStatus::ok : s == TrackStatus::ok || s == TrackStatus::out_of_range) << d;
      }
    }
    const MarkerMeasurement r = tracker->track(I);
    EXPECT_EQ(r.status, TrackStatus::out_of_range) << toString(type);
    EXPECT_FALSE(r.valid());
    EXPECT_NEAR(r.range, 2.3, 0.05) << toString(type);
    EXPECT_NEAR(r.bearing, deg2rad(5), deg2rad(0.3)) << toString(type);
    EXPECT_GT(r.quality, 0.0) << toString(type);
  }
}

// The tag's range bias on camera-like frames: rendered linear, blurred (sigma 0.5 px), encoded
// with the sRGB curve, noise sigma 2. Without the edge model the black square shrinks and the tag
// reads too far (0.87 % median); with it the bias is 0.046 % median and 0.53 % max up to 2 m (as
// this test prints them), bounded at about twice the median and under the 0.8 % target at most.
TEST(AprilTagTracker, NoRangeBiasOnSrgbBlurredFrames) {
  MarkerSpec m;
  m.type = MarkerType::apriltag;
  RenderOptions ro = voidTestPattern();
  ro.response.noise_sigma = 0.0;
  ro.blur_sigma = 0.5;
  ro.supersampling = 8;  // ground truth edges to ~0.02 px
  SceneRenderer scene(defaultCamera(), ro);
  auto bias = [&](bool refine, std::size_t& found) {
    TrackerOptions opt;
    opt.refine_corners = refine;
    std::vector<double> errs;
    unsigned seed = 1;
    found = 0;
    for (double r : {0.5, 1.0, 1.5, 1.95})
      for (double b : {-25.0, 0.0, 20.0})
        for (double y : {-20.0, 0.0, 30.0}) {
          const Pose2 pred{r * std::cos(deg2rad(b)), r * std::sin(deg2rad(b)), deg2rad(y)};
          DrawnScene s;
          scene.render(s.I, {MarkerInView{markerInCamera(Pose2{}, pred, CameraMount{}, m), m, 0}});
          AprilTagTracker t(defaultCamera(), CameraMount{}, m, opt);
          const MarkerMeasurement z = t.track(s.encoded(seed++));
          if (!z.valid()) continue;
          ++found;
          errs.push_back(100.0 * std::abs(z.range - r) / r);
        }
    return errs;
  };
  std::size_t found = 0, found_raw = 0;
  const std::vector<double> refined = bias(true, found), raw = bias(false, found_raw);
  ASSERT_GE(found, 30u);  // of 36: the detector itself misses a few plates yawed away at 1.95 m
  std::cout << "refined: median " << median(refined) << " %, max " << *std::max_element(refined.begin(), refined.end())
            << " %; detector corners: median " << median(raw) << " %\n";
  EXPECT_LT(median(refined), 0.09);
  EXPECT_LT(*std::max_element(refined.begin(), refined.end()), 0.8);
  EXPECT_GT(median(raw), 0.5);  // the bias the edge model removes
}

// Real camera footage without any marker (ViSP's visp-images-data: a cube on a cluttered desk,
// paintings): neither tracker may report a measurement, nor a marker beyond the range gate.
TEST(Trackers, ReportNothingOnRealFootageWithoutMarkers) {
  const std::string root = "/usr/share/visp-images-data/ViSP-images";
  std::vector<std::string> files;
  for (int k = 0; k <= 200; k += 8) {
    char name[64];
    std::snprintf(name, sizeof name, "/mbt/cube/image%04d.pgm", k);
    files.push_back(root + name);
  }
  files.push_back(root + "/Klimt/Klimt.pgm");
  std::size_t read = 0;
  for (const std::string& f : files) {
    if (!fs::exists(f)) continue;
    vpImage<unsigned char> I;
    vpImageIo::read(I, f);
    ++read;
    for (MarkerType type : {MarkerType::sphere, MarkerType::apriltag}) {
      CameraModel cam = defaultCamera();  // a 90 deg camera of the image's size
      cam.width = I.getWidth(), cam.height = I.getHeight();
      cam.cam.initPersProjWithoutDistortion(0.5 * I.getWidth(), 0.5 * I.getWidth(), 0.5 * I.getWidth() - 0.5,
                                            0.5 * I.getHeight() - 0.5);
      MarkerSpec m;
      m.type = type;
      auto tracker = makeTracker(cam, CameraMount{}, m, TrackerOptions{});
      const MarkerMeasurement r = tracker->track(I);
      EXPECT_FALSE(r.valid() || r.status == TrackStatus::out_of_range)
          << f << " " << toString(type) << ": " << toString(r.status);
    }
  }
  if (read == 0) GTEST_SKIP() << "visp-images-data is not installed";
  EXPECT_GE(read, 20u);
}

// The tracking window is a contract: trackWindow() reads no pixel outside window(), so a camera may
// read out the window alone. A tracker fed frames whose outside is scrambled measures exactly what
// one fed the whole frames measures, on the room's frames of a predecessor driving off to the side.
class TrackingWindow : public ::testing::TestWithParam<MarkerType> {};

TEST_P(TrackingWindow, TheTrackerReadsNothingOutsideIt) {
  const Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
                                   {std::string("marker.type=") + toString(GetParam())});
  SceneRenderer renderer(sc.camera_model, sc.render, sc.camera_mount, sc.marker);
  TrackerOptions opt = sc.tracker;
  opt.response = sc.render.response.curve.spec();
  opt.tag_id = 0;
  auto whole = makeTracker(sc.camera_model, sc.camera_mount, sc.marker, opt);
  auto windowed = makeTracker(sc.camera_model, sc.camera_mount, sc.marker, opt);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> grey(0, 255);
  int from_window = 0;
  const int frames = 24;
  for (int k = 0; k < frames; ++k) {
    const double s = k / (frames - 1.0);
    const Pose2 pred{0.8 + 0.7 * s, 0.25 * s * (1.0 - 0.5 * s), 0.2 * s};
    vpImage<unsigned char> I;
    renderer.render(I, VehicleState{Pose2{}, Command{}, 1}, {VehicleState{pred, Command{}, 0}});
    const MarkerMeasurement a = whole->track(I);
    const PixelWindow w = windowed->window();
    std::optional<MarkerMeasurement> b;
    if (!w.empty()) {
      // Outside the window: noise, and a decoy, the window's content again (the same marker) half an
      // image to the side.
      ASSERT_LT(w.right - w.left, 320);
      const int shift = w.left + w.right < 640 ? 320 : -320;  // decoy at u = window + shift
      auto inWindow = [&](int u, int v) { return u >= w.left && u < w.right && v >= w.top && v < w.bottom; };
      vpImage<unsigned char> scrambled = I;
      for (int v = 0; v < 480; ++v)
        for (int u = 0; u < 640; ++u)
          if (!inWindow(u, v))
            scrambled[v][u] = inWindow(u - shift, v) ? I[v][u - shift] : static_cast<unsigned char>(grey(rng));
      b = windowed->trackWindow(scrambled);
      from_window += b.has_value();
      EXPECT_LT(w.area(), 640 * 480 / 4);
    }
    if (!b) b = windowed->acquire(I);
    ASSERT_EQ(a.status, b->status) << "frame " << k;
    EXPECT_EQ(a.range, b->range) << "frame " << k;
    EXPECT_EQ(a.bearing, b->bearing) << "frame " << k;
    EXPECT_TRUE(a.valid()) << "frame " << k << ": " << toString(a.status);
  }
  EXPECT_GE(from_window, frames - 2);  // the window path is what ran
}

INSTANTIATE_TEST_SUITE_P(Markers, TrackingWindow, ::testing::Values(MarkerType::sphere, MarkerType::apriltag),
                         [](const ::testing::TestParamInfo<MarkerType>& p) { return std::string(toString(p.param)); });

TEST(SphereTracker, ASphereHalfHiddenByANearerSurfaceIsNoMeasurement) {
  // A D shape: the sphere at kSphere (image centre near u = 275) with a nearer flat surface, dark or
  // bright, over its right half or more: no sphere's image, refused (here before the D-shape test,
  // raysInside, comes to it). With less of it hidden (from 4-10 px right of the centre) a
  // small circle through the limb's arc, the saturated top's edge and the surface's edge fits half
  // the rays in 5 of 96 noise draws, 77-81 % long (docs/perception.md, "Targets not met").
  for (int level : {30, 200})
    for (int cut : {-6, 0}) {
      DrawnScene s;
      s.sphere(kSphere);
      cv::rectangle(s.view(), cv::Rect(275 + cut, 0, 640 - 275 - cut, 480), cv::Scalar(level), cv::FILLED);
      for (unsigned seed = 1; seed <= 3; ++seed)
        EXPECT_FALSE(trackSphere(s.encoded(seed)).valid()) << "level " << level << ", cut " << cut << ", seed " << seed;
    }
}
