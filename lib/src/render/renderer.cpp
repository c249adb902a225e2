#include "platoon/render/renderer.hpp"

#include <visp3/core/vpPixelMeterConversion.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "platoon/kinematics/unicycle.hpp"
#include "sampling.hpp"

namespace platoon {

RenderOptions voidTestPattern() {
  RenderOptions o;
  o.scene.type = SceneType::grey_void;
  o.response.curve = CameraResponse::linear();
  o.response.vignetting = 0.0;
  return o;
}

SceneRenderer::SceneRenderer(const CameraModel& camera, const RenderOptions& options, const CameraMount& mount,
                             const MarkerSpec& marker)
    : camera_(camera),
      view_(viewBounds(camera, kViewWidening)),
      opt_(options),
      mount_(mount),
      marker_(marker),
      textures_(options.scene),
      response_(options.response, camera, options.seed),
      pattern_(samplePattern(options.supersampling)),
      radiance_(static_cast<std::size_t>(camera.width) * camera.height, 0.0f) {}

int SceneRenderer::subframes(const VehicleState& self, const std::vector<VehicleState>& ahead) const {
  const double T = opt_.exposure_s;
  if (!(T > 0.0)) return 1;
  const vpHomogeneousMatrix cMw0 = (wMb(integrateUnicycle(self.pose, self.command, -0.5 * T)) * bMc(mount_)).inverse();
  const vpHomogeneousMatrix cMw1 = (wMb(integrateUnicycle(self.pose, self.command, 0.5 * T)) * bMc(mount_)).inverse();
  const double f = std::max(camera_.cam.get_px(), camera_.cam.get_py());
  double worst = 0.0;  // largest image motion over the exposure [px]
  const vpHomogeneousMatrix wMc0 = cMw0.inverse();
  // Only points the camera may see count: inside the widened view at either end of the exposure,
  // and inside the room's walls (so a vehicle culled from `ahead` changes nothing).
  auto hidden = [&](const vpColVector& w, const vpColVector& c) {
    const WallSpec& walls = opt_.scene.walls;
    return view_.excludes(c[0], c[1], c[2], 0.0) ||
           (opt_.scene.type == SceneType::room &&
            (std::abs(w[0] - wMc0[0][3]) > walls.distance_m || std::abs(w[1] - wMc0[1][3]) > walls.distance_m));
  };
  auto probe = [&](const vpColVector& w0, const vpColVector& w1) {
    const vpColVector c0 = cMw0 * w0, c1 = cMw1 * w1;
    if (c0[2] < 0.05 || c1[2] < 0.05) return;
    if (hidden(w0, c0) && hidden(w1, c1)) return;
    worst = std::max(worst, f * std::hypot(c1[0] / c1[2] - c0[0] / c0[2], c1[1] / c1[2] - c0[1] / c0[2]));
  };
  auto point = [](double x, double y, double z) {
    vpColVector p(4);
    p[0] = x, p[1] = y, p[2] = z, p[3] = 1.0;
    return p;
  };
  // The vehicles: their bodies' corners and their markers.
  const BodySpec& b = opt_.scene.bodies;
  for (const VehicleState& v : ahead) {
    const vpHomogeneousMatrix wMb0 = wMb(integrateUnicycle(v.pose, v.command, -0.5 * T));
    const vpHomogeneousMatrix wMb1 = wMb(integrateUnicycle(v.pose, v.command, 0.5 * T));
    std::vector<vpColVector> pts{point(marker_.forward_m, 0.0, marker_.height_m)};
    for (int k = 0; k < 8; ++k)
      pts.push_back(point((k & 1 ? 0.5 : -0.5) * b.length_m, (k & 2 ? 0.5 : -0.5) * b.width_m,
                          k & 4 ? b.clearance_m + b.height_m : 0.0));
    for (const vpColVector& p : pts) probe(wMb0 * p, wMb1 * p);
  }
  if (opt_.scene.type == SceneType::room) {
    // The floor where the bottom image corners see it (nearest, fastest), and the walls, which
    // travel with the camera and so move in the image by its rotation only.
    for (double u : {-0.5, camera_.width - 0.5}) {
      double x = 0, y = 0;
      vpPixelMeterConversion::convertPoint(camera_.cam, u, camera_.height - 0.5, x, y);
      const vpColVector d = wMc0 * point(x, y, 1.0) - wMc0 * point(0, 0, 0);
      if (d[2] < -1e-9) {
        const double t = wMc0[2][3] / -d[2];
        const vpColVector w = point(wMc0[0][3] + t * d[0], wMc0[1][3] + t * d[1], 0.0);
        probe(w, w);
      }
    }
    worst = std::max(worst, f * std::abs(self.command.omega) * T);
  }
  // Each sub-frame is already box-filtered over its pixels, so copies one pixel apart add up to the
  // continuous smear of a uniform motion: one sub-frame per pixel of the largest motion.
  return std::clamp(static_cast<int>(std::ceil(worst)), 1, 64);
}

void SceneRenderer::renderWindow(vpImage<unsigned char>& I, const VehicleState& self,
                                 const std::vector<VehicleState>& ahead, const PixelWindow& window) {
  const int W = static_cast<int>(camera_.width), H = static_cast<int>(camera_.height);
  const PixelWindow w = (opt_.blur_sigma > 0.0 ? PixelWindow{} : window).within(W, H);
  for (int v = w.top; v < w.bottom; ++v) {
    float* row = radiance_.data() + static_cast<std::size_t>(v) * W;
    std::fill(row + w.left, row + w.right, 0.0f);
  }
  const int n = subframes(self, ahead);
  std::vector<VehicleInWorld> vehicles(ahead.size());
  for (int j = 0; j < n; ++j) {
    const double tau = opt_.exposure_s * ((j + 0.5) / n - 0.5);  // sub-frame time from the frame's centre
    for (std::size_t k = 0; k < ahead.size(); ++k)
      vehicles[k] = VehicleInWorld{n == 1 ? ahead[k].pose : integrateUnicycle(ahead[k].pose, ahead[k].command, tau),
                                   ahead[k].tag_id};
    const Pose2 me = n == 1 ? self.pose : integrateUnicycle(self.pose, self.command, tau);
    const Scene scene(opt_.scene, textures_, camera_, marker_, wMb(me) * bMc(mount_), vehicles, {});
    scene.cast(pattern_, 1.0f / static_cast<float>(n), radiance_.data(), w);
  }
  last_subframes_ = n;
  finish(I, w);
}

void SceneRenderer::render(vpImage<unsigned char>& I, const std::vector<MarkerInView>& markers) {
  std::fill(radiance_.begin(), radiance_.end(), 0.0f);
  const Scene scene(opt_.scene, textures_, camera_, marker_, wMb(Pose2{}) * bMc(mount_), {}, markers);
  scene.cast(pattern_, 1.0f, radiance_.data());
  last_subframes_ = 1;
  beginFrame();
  finish(I, {});
}

void SceneRenderer::finish(vpImage<unsigned char>& I, const PixelWindow& window) {
  if (opt_.blur_sigma > 0.0) {
    cv::Mat view(static_cast<int>(camera_.height), static_cast<int>(camera_.width), CV_32FC1, radiance_.data());
    cv::GaussianBlur(view, view, cv::Size(0, 0), opt_.blur_sigma);
  }
  response_.apply(radiance_, I, window);
}

}  // namespace platoon
