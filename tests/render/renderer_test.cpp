// The renderer against ViSP's own projections: vpSphere + convertEllipse for the sphere's outline,
// convertPoint for points and edges of planes (markers and the floor), in the void and with the
// room behind. Uniform shading (ambient light only), no noise and a linear response, so a pixel's
// value is exactly a mix of the surfaces' radiances weighted by their coverage.
#include "platoon/render/renderer.hpp"

#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpSphere.h>

#include <cstring>
#include <type_traits>

#include "platoon/core/config_error.hpp"
#include "platoon/io/formats/scenario.hpp"
#include "platoon/kinematics/unicycle.hpp"
#include "test_helpers.hpp"

using namespace platoon;

namespace {

// Void or room, linear, noiseless, uniformly lit (a surface of albedo a reads 255 a), 64 samples per
// edge pixel.
RenderOptions flat(SceneType scene = SceneType::grey_void) {
  RenderOptions o = voidTestPattern();
  o.scene.type = scene;
  o.scene.background = 0.0;
  o.scene.ambient = 1.0;
  o.scene.lights.clear();
  o.scene.sphere_albedo = 1.0;
  o.scene.door.enabled = false;  // nothing in the room as bright as the markers
  o.scene.walls.albedo = 0.3;
  o.scene.floor.pattern = FloorPattern::uniform;
  o.scene.floor.albedo_a = 0.2;
  o.response.noise_sigma = 0.0;
  o.exposure_s = 0.0;
  o.supersampling = 8;
  return o;
}

double bilinear(const vpImage<double>& I, double u, double v) {
  const int u0 = static_cast<int>(std::floor(u)), v0 = static_cast<int>(std::floor(v));
  const double a = u - u0, b = v - v0;
  auto at = [&](int uu, int vv) { return I[vv][uu]; };
  return (1 - a) * (1 - b) * at(u0, v0) + a * (1 - b) * at(u0 + 1, v0) + (1 - a) * b * at(u0, v0 + 1) +
         a * b * at(u0 + 1, v0 + 1);
}

// Distance along the ray from (uc, vc) in direction (du, dv) where the image falls through `level`.
double crossing(const vpImage<double>& I, double uc, double vc, double du, double dv, double level, double r_max) {
  double prev = bilinear(I, uc, vc);
  for (double r = 0.01; r < r_max; r += 0.01) {
    const double val = bilinear(I, uc + r * du, vc + r * dv);
    if ((prev - level) * (val - level) <= 0.0 && prev != val) return r - 0.01 * (val - level) / (val - prev);
    prev = val;
  }
  return -1.0;
}

// Coverage of a marker of radiance `level` [grey] over what is behind it: (with - without) / (level - without).
vpImage<double> coverage(const vpImage<unsigned char>& with, const vpImage<unsigned char>& without, double level) {
  vpImage<double> c(with.getHeight(), with.getWidth(), 0.0);
  for (unsigned i = 0; i < with.getSize(); ++i)
    c.bitmap[i] = (with.bitmap[i] - without.bitmap[i]) / (level - without.bitmap[i]);
  return c;
}

vpImage<unsigned char> render(const RenderOptions& o, const std::vector<MarkerInView>& markers,
                              const CameraModel& camera = defaultCamera()) {
  SceneRenderer scene(camera, o, CameraMount{0.0, 0.2});
  vpImage<unsigned char> I;
  scene.render(I, markers);
  return I;
}

MarkerSpec sphereOf(double R) {
  MarkerSpec m;
  m.sphere_radius_m = R;
  return m;
}

}  // namespace

class SphereOutline : public ::testing::TestWithParam<SceneType> {};

TEST_P(SphereOutline, MatchesVpSphereEllipse) {
  const CameraModel camera = defaultCamera();
  const RenderOptions opt = flat(GetParam());
  // Centred, off-axis (a real ellipse), near and far; all above the room's floor (0.2 m down).
  for (auto [X, Y, Z] : {std::tuple{0.0, 0.0, 0.6}, {0.35, -0.12, 0.8}, {-0.6, 0.12, 1.0}, {0.5, 0.1, 1.9}}) {
    const double R = 0.05;
    const vpImage<unsigned char> I = render(opt, {MarkerInView{vpHomogeneousMatrix(X, Y, Z, 0, 0, 0), sphereOf(R), 0}});
    const vpImage<double> C = coverage(I, render(opt, {}), 255.0);

    vpSphere sphere(X, Y, Z, R);
    sphere.track(vpHomogeneousMatrix());
    vpImagePoint c;
    double n20 = 0, n11 = 0, n02 = 0;
    vpMeterPixelConversion::convertEllipse(camera.cam, sphere, c, n20, n11, n02);
    // Boundary: (p - c)^T S^-1 (p - c) = 4, S = [n20 n11; n11 n02] (normalized centred moments).
    const double det = n20 * n02 - n11 * n11;
    double worst = 0.0;
    for (int k = 0; k < 72; ++k) {
      const double th = 2 * kPi * k / 72, du = std::cos(th), dv = std::sin(th);
      const double q = (n02 * du * du - 2 * n11 * du * dv + n20 * dv * dv) / det;
      const double r_true = 2.0 / std::sqrt(q);
      const double r_img = crossing(C, c.get_u(), c.get_v(), du, dv, 0.5, 3 * r_true);
      ASSERT_GT(r_img, 0.0);
      worst = std::max(worst, std::abs(r_img - r_true));
    }
    EXPECT_LT(worst, 0.2) << "sphere at (" << X << ", " << Y << ", " << Z << ")";
  }
}

std::string sceneName(const ::testing::TestParamInfo<SceneType>& info) { return toString(info.param); }

INSTANTIATE_TEST_SUITE_P(Scenes, SphereOutline, ::testing::Values(SceneType::grey_void, SceneType::room), sceneName);

TEST(SphereShading, FollowsTheLight) {
  RenderOptions opt = flat();
  opt.scene.ambient = 0.2;
  opt.scene.lights = {Light{0.0, 1.0, 0.0, 0.8}};  // world +y: the image's left for a camera facing world x
  const vpImage<unsigned char> I =
      render(opt, {MarkerInView{vpHomogeneousMatrix(0, 0, 0.5, 0, 0, 0), sphereOf(0.05), 0}});
  // Image radius ~ 32 px: the left limb is lit, the right one gets ambient light only.
  EXPECT_GT(I[240][300], I[240][340] + 100);
  EXPECT_NEAR(I[240][340], 0.2 * 255, 3.0);
}

class PlateEdges : public ::testing::TestWithParam<SceneType> {};

TEST_P(PlateEdges, LandOnTheirProjection) {
  // A tilted tag: the outer edges of its white border (o x = +-plate / 2) are straight lines in the
  // image; on each row the coverage integral across an edge (sum of coverage over a window inside
  // the 1-module border) gives the edge's column, which must match convertPoint to 0.05 px.
  const CameraModel camera = defaultCamera();
  const RenderOptions opt = flat(GetParam());
  MarkerSpec tag;
  tag.type = MarkerType::apriltag;
  const double side = tag.tag_size_m * aprilTagPlateRatio(tag.tag_family);
  const vpHomogeneousMatrix cMo(0.05, -0.03, 0.8, 0.0, vpMath::rad(25), vpMath::rad(3));
  const vpImage<unsigned char> I = render(opt, {MarkerInView{cMo, tag, 0}});
  const vpImage<double> C = coverage(I, render(opt, {}), 255.0 * opt.scene.tag_white);
  auto project = [&](double ox, double oy, double& u, double& v) {
    vpColVector o(4);
    o[0] = ox, o[1] = oy, o[2] = 0, o[3] = 1;
    const vpColVector c = cMo * o;
    vpMeterPixelConversion::convertPoint(camera.cam, c[0] / c[2], c[1] / c[2], u, v);
  };
  int rows = 0;
  for (double sign : {-1.0, 1.0}) {
    double ua = 0, va = 0, ub = 0, vb = 0;
    project(sign * 0.5 * side, -0.06, ua, va);
    project(sign * 0.5 * side, 0.06, ub, vb);
    for (int v = static_cast<int>(std::ceil(va)); v <= static_cast<int>(std::floor(vb)); v += 3) {
      const double edge = ua + (ub - ua) * (v - va) / (vb - va);  // projected edge column on row v
      const int lo = static_cast<int>(std::lround(edge)) - 3, hi = lo + 6;
      double inside = 0.0;  // plate pixel-widths in [lo - 0.5, hi + 0.5]
      for (int u = lo; u <= hi; ++u) inside += C[v][u];
      const double measured = sign < 0 ? hi + 0.5 - inside : lo - 0.5 + inside;
      EXPECT_NEAR(measured, edge, 0.05) << "edge o x = " << sign * 0.5 * side << ", row " << v;
      ++rows;
    }
  }
  EXPECT_GT(rows, 20);
}

INSTANTIATE_TEST_SUITE_P(Scenes, PlateEdges, ::testing::Values(SceneType::grey_void, SceneType::room), sceneName);

TEST(Floor, CheckerEdgesLieOnTheGroundPlane) {
  // Camera 0.2 m up at the world origin, level, facing world x. The checker edge at world x = X
  // (a square boundary) is the image row v0 + py h / X; along a column that sees the middle of a
  // square in world y, the coverage integral across the edge gives its row to 0.05 px.
  const CameraModel camera = defaultCamera();
  RenderOptions opt = flat(SceneType::room);
  opt.scene.floor.pattern = FloorPattern::checker;
  opt.scene.floor.square_m = 0.25;
  opt.scene.floor.albedo_a = 0.3, opt.scene.floor.albedo_b = 0.6;
  opt.scene.walls.distance_m = 8.0;
  const vpImage<unsigned char> I = render(opt, {});
  const double h = 0.2, f = opt.scene.floor.square_m;
  for (int k = 2; k <= 6; ++k) {
    const double X = k * f, Y = 0.5 * f;  // Y: middle of the squares on the left of the axis
    double u = 0, v = 0;
    vpMeterPixelConversion::convertPoint(camera.cam, -Y / X, h / X, u, v);
    const int col = static_cast<int>(std::lround(u));
    // Far square (k, 0) above the edge, near square (k - 1, 0) below; albedo_a where ix + iy is even.
    const double far = 255.0 * (k % 2 ? opt.scene.floor.albedo_b : opt.scene.floor.albedo_a);
    const double near = 255.0 * (k % 2 ? opt.scene.floor.albedo_a : opt.scene.floor.albedo_b);
    const int lo = static_cast<int>(std::lround(v)) - 2, hi = lo + 4;
    double far_rows = 0.0;
    for (int r = lo; r <= hi; ++r) far_rows += (I[r][col] - near) / (far - near);
    EXPECT_NEAR(lo - 0.5 + far_rows, v, 0.05) << "edge at world x = " << X;
  }
}

TEST(Bodies, ANearerBodyHidesTheMarkerBehindIt) {
  // The tag plates sit on the rear faces at the camera's height: the nearer vehicle hides the
  // further one's plate (the camera is below the body tops), which the further one alone shows.
  RenderOptions opt = flat(SceneType::room);
  MarkerSpec tag;
  tag.type = MarkerType::apriltag;
  tag.forward_m = -0.152, tag.height_m = 0.14;
  const CameraMount mount{0.15, 0.2};
  SceneRenderer scene(defaultCamera(), opt, mount, tag);
  const VehicleState self{Pose2{}, Command{}, 2};
  const VehicleState near{Pose2{0.75, 0.0, 0.0}, Command{}, 1}, far{Pose2{1.5, 0.0, 0.0}, Command{}, 0};
  vpImage<unsigned char> both, near_only, far_only;
  scene.render(both, self, {far, near});
  scene.render(near_only, self, {near});
  scene.render(far_only, self, {far});
  // Columns and rows of the further plate's image (its centre, 12 px around).
  const vpHomogeneousMatrix cMo = markerInCamera(self.pose, far.pose, mount, tag);
  double u = 0, v = 0;
  vpMeterPixelConversion::convertPoint(defaultCamera().cam, cMo[0][3] / cMo[2][3], cMo[1][3] / cMo[2][3], u, v);
  int differs_alone = 0;
  for (int dv = -12; dv <= 12; ++dv)
    for (int du = -12; du <= 12; ++du) {
      const int r = static_cast<int>(v) + dv, c = static_cast<int>(u) + du;
      ASSERT_EQ(both[r][c], near_only[r][c]) << "pixel (" << c << ", " << r << ")";
      differs_alone += far_only[r][c] != near_only[r][c];
    }
  EXPECT_GT(differs_alone, 150);  // the further plate shows when nothing hides it (where its modules
                                  // differ from the nearer plate's, which is there otherwise)
}

TEST(SensorResponse, EncodesLinearValuesWithTheSrgbCurve) {
  SensorResponseSpec spec;
  spec.noise_sigma = 0.0, spec.vignetting = 0.0;
  CameraModel camera = defaultCamera();
  camera.width = 4, camera.height = 3;
  const SensorResponse srgb(spec, camera, 1);
  EXPECT_DOUBLE_EQ(srgb.encode(0.0), 0.0);
  EXPECT_NEAR(srgb.encode(0.0031308), 0.04045, 1e-5);  // where the linear toe meets the power law
  EXPECT_NEAR(srgb.encode(0.2140), 0.5, 1e-3);
  EXPECT_NEAR(srgb.encode(1.0), 1.0, 1e-12);
  spec.curve = CameraResponse::parse("2.2");
  EXPECT_NEAR(SensorResponse(spec, camera, 1).encode(0.5), std::pow(0.5, 1 / 2.2), 1e-12);
  // Through the whole pipeline, 8 bit: linear 0.5 -> 188 (sRGB), 186 (gamma 2.2), 128 (linear);
  // twice the saturation level stays at 255.
  for (auto [curve, expected] : {std::tuple{"srgb", 188}, {"2.2", 186}, {"linear", 128}}) {
    spec.curve = CameraResponse::parse(curve);
    SensorResponse r(spec, camera, 1);
    vpImage<unsigned char> I;
    r.apply(std::vector<float>(12, 0.5f), I);
    EXPECT_EQ(I[1][2], expected);
    r.apply(std::vector<float>(12, 2.0f), I);
    EXPECT_EQ(I[1][2], 255);
  }
}

TEST(SensorResponse, NoiseIsAddedBeforeEncoding) {
  // Sigma 2 on the linear signal: after the sRGB curve the spread is sigma times the curve's slope,
  // about 2.5 at linear 0.05 and 0.5 at 0.8.
  SensorResponseSpec spec;
  spec.noise_sigma = 2.0, spec.vignetting = 0.0;
  SensorResponse r(spec, defaultCamera(), 3);
  for (double x : {0.05, 0.8}) {
    vpImage<unsigned char> I;
    r.apply(std::vector<float>(640 * 480, static_cast<float>(x)), I);
    double m = 0, s2 = 0;
    for (unsigned i = 0; i < I.getSize(); ++i) m += I.bitmap[i];
    m /= I.getSize();
    for (unsigned i = 0; i < I.getSize(); ++i) s2 += std::pow(I.bitmap[i] - m, 2);
    const double slope = (r.encode(x + 1e-4) - r.encode(x - 1e-4)) / 2e-4;     // d(encoded) / d(linear)
    const double expected = std::sqrt(std::pow(2.0 * slope, 2) + 1.0 / 12.0);  // + 8-bit rounding
    EXPECT_NEAR(std::sqrt(s2 / I.getSize()), expected, 0.08 * expected) << "linear " << x;
  }
}

TEST(SensorResponse, VignettingDarkensTheCorners) {
  SensorResponseSpec spec;
  spec.noise_sigma = 0.0, spec.curve = CameraResponse::linear(), spec.vignetting = 0.3;
  SensorResponse r(spec, defaultCamera(), 1);
  vpImage<unsigned char> I;
  r.apply(std::vector<float>(640 * 480, 0.8f), I);
  EXPECT_EQ(I[240][320], 204);                         // the principal point: 0.8 x 255
  EXPECT_NEAR(I[0][0], 204 * (1 - 0.3 * 0.997), 1.0);  // pixel centre (0, 0) is just inside the corner
}

TEST(SceneRenderer, NoiseHasTheRequestedSpreadAndSeed) {
  const CameraModel camera = defaultCamera();
  RenderOptions opt = voidTestPattern();
  opt.response.noise_sigma = 2.0;
  SceneRenderer a(camera, opt), b(camera, opt);
  vpImage<unsigned char> Ia, Ib;
  a.render(Ia, {});
  b.render(Ib, {});
  double s2 = 0;
  for (unsigned i = 0; i < Ia.getSize(); ++i) {
    ASSERT_EQ(Ia.bitmap[i], Ib.bitmap[i]);
    s2 += std::pow(Ia.bitmap[i] - opt.scene.background, 2);
  }
  EXPECT_NEAR(std::sqrt(s2 / Ia.getSize()), std::sqrt(4.0 + 1.0 / 12.0), 0.05);  // sigma^2 + rounding
}

TEST(SceneRenderer, NearerMarkerHidesTheFarther) {
  // A big white sphere behind a tag: the tag's black border (o x = -0.07 m, u = 292) stays black.
  RenderOptions opt = flat();
  opt.scene.background = 10.0;
  MarkerSpec big;
  big.sphere_radius_m = 0.3;
  MarkerInView sphere{vpHomogeneousMatrix(0, 0, 1.8, 0, 0, 0), big, 0};
  MarkerInView tag{vpHomogeneousMatrix(0, 0, 0.8, 0, 0, 0), MarkerSpec{MarkerType::apriltag}, 1};
  const vpImage<unsigned char> I = render(opt, {tag, sphere});
  EXPECT_LT(I[240][292], 255 * opt.scene.tag_black + 3);
  EXPECT_GT(I[240][275], 200);  // the sphere beside the tag (plate spans u = 280..360)
}

TEST(MotionBlur, AMovingEdgeSpreadsByVT) {
  // The predecessor crosses the view from right to left at 1 m/s, 1 m ahead, during a 20 ms
  // exposure: its sphere's vertical edges smear into ramps f v T / Z = 6.4 px long.
  RenderOptions opt = flat();
  opt.exposure_s = 0.02;
  const MarkerSpec sphere = sphereOf(0.1);
  SceneRenderer scene(defaultCamera(), opt, CameraMount{}, sphere);
  const VehicleState self{Pose2{}, Command{}, 1};
  const VehicleState moving{Pose2{1.0, 0.0, kPi / 2}, Command{1.0, 0.0}, 0};
  vpImage<unsigned char> still, blurred;
  scene.render(still, self, {VehicleState{moving.pose, Command{}, 0}});
  EXPECT_EQ(scene.lastSubframes(), 1);
  scene.render(blurred, self, {moving});
  EXPECT_GE(scene.lastSubframes(), 7);
  // Along the centre row the covered fraction of the exposure is a linear ramp: its 25 % and 75 %
  // crossings are half a ramp apart, on each side.
  auto at = [&](const vpImage<unsigned char>& I, double level, int from, int step) {
    for (int u = from;; u += step)
      if ((I[240][u] - level) * (I[240][u + step] - level) <= 0)
        return u + step * (level - I[240][u]) / static_cast<double>(I[240][u + step] - I[240][u]);
  };
  const double lo = 0.25 * 255, hi = 0.75 * 255;
  const double left_ramp = 2.0 * (at(blurred, hi, 200, 1) - at(blurred, lo, 200, 1));
  const double right_ramp = 2.0 * (at(blurred, lo, 440, -1) - at(blurred, hi, 440, -1));
  EXPECT_NEAR(left_ramp, 6.4, 0.3);
  EXPECT_NEAR(right_ramp, 6.4, 0.3);
  // Without motion the edge is a box-filtered step: 1 to 2 px by this measure, wherever it falls.
  EXPECT_LE(2.0 * (at(still, hi, 200, 1) - at(still, lo, 200, 1)), 2.0);
}

TEST(LensDistortion, APointLandsWhereTheDistortionModelPutsIt) {
  // A small sphere off-axis seen through a distorted camera: its image's centroid is where
  // vpMeterPixelConversion (kud) puts its centre, with kdu the exact inverse at that point, and
  // pixels off where a pinhole would put it.
  CameraModel camera = defaultCamera();
  const double X = 0.5, Y = 0.3, Z = 1.0, kud = -0.08;
  vpCameraParameters probe;
  probe.initPersProjWithDistortion(320, 320, 320, 240, kud, 0.0);
  double u = 0, v = 0;
  vpMeterPixelConversion::convertPoint(probe, X / Z, Y / Z, u, v);
  const double rd2 = std::pow((u - 320) / 320, 2) + std::pow((v - 240) / 320, 2);
  const double kdu = (X / Z * 320 / (u - 320) - 1.0) / rd2;
  camera.cam.initPersProjWithDistortion(320, 320, 320, 240, kud, kdu);
  const vpImage<unsigned char> I =
      render(flat(), {MarkerInView{vpHomogeneousMatrix(X, Y, Z, 0, 0, 0), sphereOf(0.01), 0}}, camera);
  double m = 0, mu = 0, mv = 0;
  for (unsigned r = 0; r < I.getHeight(); ++r)
    for (unsigned c = 0; c < I.getWidth(); ++c) m += I[r][c], mu += c * I[r][c], mv += r * I[r][c];
  ASSERT_GT(m, 0.0);
  EXPECT_NEAR(mu / m, u, 0.05);
  EXPECT_NEAR(mv / m, v, 0.05);
  EXPECT_GT(std::abs(u - (320 + 320 * X / Z)), 3.0);  // the distortion moved it by several pixels
}

TEST(AprilTagTexture, BitmapHasTheFamilyLayout) {
  const AprilTagBitmap tag = aprilTagTexture(TagFamily::tag36h11, 3, 8);
  EXPECT_EQ(tag.total_width, 10);
  EXPECT_EQ(tag.width_at_border, 8);
  EXPECT_EQ(tag.texture.getWidth(), 80u);
  EXPECT_DOUBLE_EQ(tag.plateSize(0.16), 0.2);
  EXPECT_EQ(tag.texture[2][2], 255);  // white border
  EXPECT_EQ(tag.texture[12][12], 0);  // black border
  EXPECT_THROW(aprilTagTexture(TagFamily::tag36h11, 100000), ConfigError);
  EXPECT_EQ(aprilTagCodes(TagFamily::tag16h5), 30);
  EXPECT_EQ(aprilTagCodes(TagFamily::tag36h11), 587);
}

TEST(GreyTexture, TilesBilinearlyAndReportsUnreadableFiles) {
  const auto brick = loadGreyTexture(std::string(PLATOON_DATA_DIR) + "/textures/brick.png", "render.walls.texture");
  ASSERT_EQ(brick->width, 256);
  const float a = brick->tiled(10.5, 20.5), b = brick->tiled(10.5 + 256, 20.5 - 512);  // whole tiles apart
  EXPECT_FLOAT_EQ(a, b);
  EXPECT_FLOAT_EQ(a, brick->texels[20 * 256 + 10]);  // at a texel centre: that texel
  try {
    loadGreyTexture("/nonexistent/wall.png", "render.walls.texture");
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "render.walls.texture");
  }
}

// A scene refers to the renderer's textures (large, shared by every frame): a temporary is refused
// at compile time, and the spec and camera are copied.
static_assert(std::is_constructible_v<Scene, const SceneSpec&, const SceneTextures&, const CameraModel&,
                                      const MarkerSpec&, const vpHomogeneousMatrix&, const std::vector<VehicleInWorld>&,
                                      const std::vector<MarkerInView>&>);
static_assert(!std::is_constructible_v<Scene, const SceneSpec&, SceneTextures&&, const CameraModel&, const MarkerSpec&,
                                       const vpHomogeneousMatrix&, const std::vector<VehicleInWorld>&,
                                       const std::vector<MarkerInView>&>);

TEST(MotionBlur, OnlyTheTilesAMovingVehicleSweepsIntegrateSubFrames) {
  // Two predecessors 1 m ahead: one crossing the view at 1 m/s on the left (its smear needs 7
  // sub-frames or more), one parked on the right. The parked one's tiles integrate one sub-frame:
  // they read exactly as in a still frame.
  RenderOptions opt = flat();
  opt.exposure_s = 0.02;
  const MarkerSpec sphere = sphereOf(0.1);
  SceneRenderer scene(defaultCamera(), opt, CameraMount{}, sphere);
  const VehicleState self{Pose2{}, Command{}, 2};
  const VehicleState moving{Pose2{1.0, 0.3, kPi / 2}, Command{1.0, 0.0}, 0};
  const VehicleState parked{Pose2{1.0, -0.3, 0.0}, Command{}, 1};
  vpImage<unsigned char> still, blurred;
  scene.render(still, self, {VehicleState{moving.pose, Command{}, 0}, parked});
  scene.render(blurred, self, {moving, parked});
  EXPECT_GE(scene.lastSubframes(), 7);
  // The parked sphere's image: centre near u = 320 + 320 x 0.3 = 416, radius about 31 px.
  const PixelWindow around{368, 176, 464, 304};
  scene.beginFrame();
  scene.renderWindow(blurred, self, {moving, parked}, around);
  EXPECT_EQ(scene.lastSubframes(), 1);
  int lit = 0, differ = 0;
  for (int v = around.top; v < around.bottom; ++v)
    for (int u = around.left; u < around.right; ++u) lit += still[v][u] > 128, differ += blurred[v][u] != still[v][u];
  EXPECT_GT(lit, 2000);  // the sphere is in the window
  EXPECT_EQ(differ, 0);
  // Where the moving one is, the frame is not the still one.
  differ = 0;
  for (int v = 176; v < 304; ++v)
    for (int u = 150; u < 300; ++u) differ += blurred[v][u] != still[v][u];
  EXPECT_GT(differ, 100);
}

// ROI readout: a window of a frame holds exactly the whole frame's pixels there (room, sRGB,
// vignetting, noise, motion blur: the shipped scenario's camera), and nothing outside it is touched.
class RoiReadout : public ::testing::TestWithParam<MarkerType> {};

TEST_P(RoiReadout, WindowPixelsEqualTheWholeFrame) {
  const Scenario sc = loadScenario(std::string(PLATOON_DATA_DIR) + "/scenarios/paper.yaml",
                                   {std::string("marker.type=") + toString(GetParam())});
  ASSERT_GT(sc.render.response.noise_sigma, 0.0);
  ASSERT_GT(sc.render.exposure_s, 0.0);
  const Command moving{0.3, 0.2};
  const VehicleState self{Pose2{0.0, 0.0, 0.0}, moving, 2};
  const std::vector<VehicleState> ahead{{Pose2{1.5, 0.05, 0.0}, moving, 0}, {Pose2{0.75, 0.02, 0.05}, moving, 1}};
  SceneRenderer whole(sc.camera_model, sc.render, sc.camera_mount, sc.marker);
  SceneRenderer part(sc.camera_model, sc.render, sc.camera_mount, sc.marker);  // same seed
  vpImage<unsigned char> A, B(480, 640, 7);
  // Windows off the 16 px tiles, at the image border, and across the marker.
  const std::vector<PixelWindow> windows{{300, 180, 353, 261}, {0, 0, 37, 21}, {600, 440, 700, 500}, {1, 2, 639, 479}};
  for (const PixelWindow& w : windows) {
    whole.render(A, self, ahead);  // a new frame for both
    part.beginFrame();
    B = 7;
    part.renderWindow(B, self, ahead, w);
    ASSERT_GT(whole.lastSubframes(), 1);
    std::size_t mismatches = 0, touched_outside = 0;
    for (int v = 0; v < 480; ++v)
      for (int u = 0; u < 640; ++u) {
        const bool in = u >= w.left && u < w.right && v >= w.top && v < w.bottom;
        if (in)
          mismatches += A[v][u] != B[v][u];
        else
          touched_outside += B[v][u] != 7;
      }
    EXPECT_EQ(mismatches, 0u) << "window " << w.left << "," << w.top << " - " << w.right << "," << w.bottom;
    EXPECT_EQ(touched_outside, 0u);
    // The rest of the same frame afterwards: the whole frame again, same noise.
    part.renderWindow(B, self, ahead, {});
    EXPECT_EQ(std::memcmp(A.bitmap, B.bitmap, A.getSize()), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(Markers, RoiReadout, ::testing::Values(MarkerType::sphere, MarkerType::apriltag),
                         [](const ::testing::TestParamInfo<MarkerType>& p) { return std::string(toString(p.param)); });
