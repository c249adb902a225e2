// The renderer against ViSP's own projections: vpSphere + convertEllipse for the sphere's outline,
// convertPoint for points and edges of textured planes. Uniform shading and no noise, so a pixel's
// value is exactly its coverage and the 50 % level marks the true edge.
#include "platoon/render/renderer.hpp"

#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpSphere.h>

#include "platoon/core/config_error.hpp"
#include "test_helpers.hpp"

using namespace platoon;

namespace {

RenderOptions flat() {
  RenderOptions o;
  o.background = 0.0;
  o.noise_sigma = 0.0;
  o.ambient = 1.0;         // uniform: value = 255 * albedo * coverage
  o.sphere_albedo = 1.0;
  o.supersampling = 8;
  return o;
}

double bilinear(const vpImage<unsigned char>& I, double u, double v) {
  const int u0 = static_cast<int>(std::floor(u)), v0 = static_cast<int>(std::floor(v));
  const double a = u - u0, b = v - v0;
  auto at = [&](int uu, int vv) { return static_cast<double>(I[vv][uu]); };
  return (1 - a) * (1 - b) * at(u0, v0) + a * (1 - b) * at(u0 + 1, v0) + (1 - a) * b * at(u0, v0 + 1) +
         a * b * at(u0 + 1, v0 + 1);
}

// Distance along the ray from (uc, vc) in direction (du, dv) where the image falls through `level`.
double crossing(const vpImage<unsigned char>& I, double uc, double vc, double du, double dv, double level, double r_max) {
  double prev = bilinear(I, uc, vc);
  for (double r = 0.01; r < r_max; r += 0.01) {
    const double val = bilinear(I, uc + r * du, vc + r * dv);
    if ((prev - level) * (val - level) <= 0.0 && prev != val) return r - 0.01 * (val - level) / (val - prev);
    prev = val;
  }
  return -1.0;
}

}  // namespace

TEST(SphereRenderer, OutlineMatchesVpSphereEllipse) {
  const CameraModel camera = defaultCamera();
  const RenderOptions opt = flat();
  // Centred, off-axis (a real ellipse), near and far.
  for (auto [X, Y, Z] : {std::tuple{0.0, 0.0, 0.6}, {0.35, -0.12, 0.8}, {-0.6, 0.2, 1.0}, {0.5, 0.1, 1.9}}) {
    const double R = 0.05;
    vpImage<unsigned char> I(camera.height, camera.width, 0);
    renderSphere(I, camera.cam, X, Y, Z, R, opt);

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
      const double r_img = crossing(I, c.get_u(), c.get_v(), du, dv, 127.5, 3 * r_true);
      ASSERT_GT(r_img, 0.0);
      worst = std::max(worst, std::abs(r_img - r_true));
    }
    EXPECT_LT(worst, 0.2) << "sphere at (" << X << ", " << Y << ", " << Z << ")";
  }
}

TEST(SphereRenderer, ShadingFollowsTheLight) {
  const CameraModel camera = defaultCamera();
  RenderOptions opt = flat();
  opt.ambient = 0.2;
  opt.light_x = -1.0, opt.light_y = 0.0, opt.light_z = 0.0;  // light from the image's left (-x)
  vpImage<unsigned char> I(camera.height, camera.width, 0);
  renderSphere(I, camera.cam, 0.0, 0.0, 0.5, 0.05, opt);
  // Image radius ~ 32 px: the left limb is lit, the right one gets ambient light only.
  EXPECT_GT(I[240][300], I[240][340] + 100);
  EXPECT_NEAR(I[240][340], 0.2 * 255, 3.0);
}

TEST(TexturedSquare, PointLandsWhereConvertPointPutsIt) {
  // A fronto-parallel white square: the centroid of its coverage is the projection of its centre.
  const CameraModel camera = defaultCamera();
  const vpImage<unsigned char> white(4, 4, 255);
  for (auto [X, Y, Z] : {std::tuple{0.0, 0.0, 1.0}, {0.13, -0.07, 0.9}, {-0.4, 0.21, 1.5}}) {
    vpImage<unsigned char> I(camera.height, camera.width, 0);
    vpHomogeneousMatrix cMo;
    cMo.buildFrom(vpTranslationVector(X, Y, Z), vpRotationMatrix());
    renderTexturedSquare(I, camera.cam, cMo, 0.03, white, flat());
    double m = 0, mu = 0, mv = 0;
    for (unsigned v = 0; v < I.getHeight(); ++v)
      for (unsigned u = 0; u < I.getWidth(); ++u) m += I[v][u], mu += u * I[v][u], mv += v * I[v][u];
    double u = 0, v = 0;
    vpMeterPixelConversion::convertPoint(camera.cam, X / Z, Y / Z, u, v);
    EXPECT_NEAR(mu / m, u, 0.05);
    EXPECT_NEAR(mv / m, v, 0.05);
    EXPECT_NEAR(m / 255.0, std::pow(0.03 * 320 / Z, 2), 0.02 * std::pow(0.03 * 320 / Z, 2));  // area [px^2]
  }
}

TEST(TexturedSquare, TexelEdgesLandOnTheirProjection) {
  // A 10 x 10 texel white border around a black 8 x 8 square (a tag's layout) on a tilted plate. The
  // inner edges at o x = +-0.4 side are straight lines in the image; on each row the coverage
  // integral across an edge (sum of white fractions over a window) gives the edge's column exactly,
  // which must match the convertPoint projection of the edge to 0.05 px.
  const CameraModel camera = defaultCamera();
  vpImage<unsigned char> tex(10, 10, 255);
  for (unsigned r = 1; r < 9; ++r)
    for (unsigned c = 1; c < 9; ++c) tex[r][c] = 0;
  const double side = 0.2;
  const vpHomogeneousMatrix cMo(0.05, -0.03, 0.8, 0.0, vpMath::rad(25), vpMath::rad(3));
  vpImage<unsigned char> I(camera.height, camera.width, 0);
  renderTexturedSquare(I, camera.cam, cMo, side, tex, flat());
  auto project = [&](double ox, double oy, double& u, double& v) {
    vpColVector o(4);
    o[0] = ox, o[1] = oy, o[2] = 0, o[3] = 1;
    const vpColVector c = cMo * o;
    vpMeterPixelConversion::convertPoint(camera.cam, c[0] / c[2], c[1] / c[2], u, v);
  };
  int rows = 0;
  for (double sign : {-1.0, 1.0}) {
    double ua = 0, va = 0, ub = 0, vb = 0;
    project(sign * 0.4 * side, -0.06, ua, va);
    project(sign * 0.4 * side, 0.06, ub, vb);
    for (int v = static_cast<int>(std::ceil(va)); v <= static_cast<int>(std::floor(vb)); v += 3) {
      const double edge = ua + (ub - ua) * (v - va) / (vb - va);  // projected edge column on row v
      const int lo = static_cast<int>(std::lround(edge)) - 3, hi = lo + 6;
      double white = 0.0;  // white pixel-widths in [lo - 0.5, hi + 0.5]
      for (int u = lo; u <= hi; ++u) white += I[v][u] / 255.0;
      // Left edge: white border on the left of it; right edge: on the right.
      const double measured = sign < 0 ? lo - 0.5 + white : hi + 0.5 - white;
      EXPECT_NEAR(measured, edge, 0.05) << "edge o x = " << sign * 0.4 * side << ", row " << v;
      ++rows;
    }
  }
  EXPECT_GT(rows, 20);
}

TEST(AprilTagTexture, BitmapHasTheFamilyLayout) {
  const AprilTagBitmap tag = aprilTagTexture("36h11", 3, 8);
  EXPECT_EQ(tag.total_width, 10);
  EXPECT_EQ(tag.width_at_border, 8);
  EXPECT_EQ(tag.texture.getWidth(), 80u);
  EXPECT_DOUBLE_EQ(tag.plateSize(0.16), 0.2);
  EXPECT_EQ(tag.texture[2][2], 255);    // white border
  EXPECT_EQ(tag.texture[12][12], 0);    // black border
  EXPECT_THROW(aprilTagTexture("99h1", 0), ConfigError);
  EXPECT_THROW(aprilTagTexture("36h11", 100000), ConfigError);
}

TEST(SceneRenderer, NoiseHasTheRequestedSpreadAndSeed) {
  const CameraModel camera = defaultCamera();
  RenderOptions opt;
  opt.noise_sigma = 2.0;
  SceneRenderer a(camera, opt), b(camera, opt);
  vpImage<unsigned char> Ia, Ib;
  a.render(Ia, {});
  b.render(Ib, {});
  double s2 = 0;
  for (unsigned i = 0; i < Ia.getSize(); ++i) {
    ASSERT_EQ(Ia.bitmap[i], Ib.bitmap[i]);
    s2 += std::pow(Ia.bitmap[i] - opt.background, 2);
  }
  EXPECT_NEAR(std::sqrt(s2 / Ia.getSize()), std::sqrt(4.0 + 1.0 / 12.0), 0.05);  // sigma^2 + rounding
}

TEST(SceneRenderer, NearerMarkerHidesTheFarther) {
  // A big white sphere behind a tag: the tag's black border (o x = -0.07 m, u = 292) stays black.
  const CameraModel camera = defaultCamera();
  RenderOptions opt = flat();
  opt.background = 10.0;
  SceneRenderer scene(camera, opt);
  MarkerSpec big;
  big.sphere_radius_m = 0.3;
  MarkerInView sphere{vpHomogeneousMatrix(0, 0, 1.8, 0, 0, 0), big, 0};
  MarkerInView tag{vpHomogeneousMatrix(0, 0, 0.8, 0, 0, 0), MarkerSpec{MarkerType::apriltag}, 1};
  vpImage<unsigned char> I;
  scene.render(I, {tag, sphere});  // given near first: the renderer must sort
  EXPECT_LT(I[240][292], 5);
  EXPECT_GT(I[240][275], 200);  // the sphere beside the tag (plate spans u = 280..360)
}
