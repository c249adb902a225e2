#include "platoon/render/renderer.hpp"

#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>

#include <algorithm>
#include <cmath>
#include <limits>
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

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

vpColVector point(double x, double y, double z) {
  vpColVector p(4);
  p[0] = x, p[1] = y, p[2] = z, p[3] = 1.0;
  return p;
}

// Corners of what a vehicle shows, in its body frame (homogeneous): its body with the wheels (if the
// scene draws bodies), and a cube around the marker (its radius, or the tag plate's half side).
std::vector<vpColVector> vehicleHull(const SceneSpec& scene, const MarkerSpec& marker) {
  std::vector<vpColVector> pts;
  auto add = [&](double x, double y, double z) { pts.push_back(point(x, y, z)); };
  const BodySpec& b = scene.bodies;
  const double half_width = 0.5 * b.width_m + b.wheel_width_m, top = b.clearance_m + b.height_m;
  if (scene.type == SceneType::room && b.enabled)
    for (int k = 0; k < 8; ++k)
      add((k & 1 ? 0.5 : -0.5) * b.length_m, (k & 2 ? 1.0 : -1.0) * half_width, k & 4 ? top : 0.0);
  const vpHomogeneousMatrix m = bMo(marker);
  const double e = marker.type == MarkerType::sphere ? marker.sphere_radius_m
                                                     : 0.5 * aprilTagPlateRatio(marker.tag_family) * marker.tag_size_m;
  for (int k = 0; k < 8; ++k) add(m[0][3] + (k & 1 ? e : -e), m[1][3] + (k & 2 ? e : -e), m[2][3] + (k & 4 ? e : -e));
  return pts;
}

}  // namespace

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
      radiance_(static_cast<std::size_t>(camera.width) * camera.height, 0.0f),
      hull_(vehicleHull(options.scene, marker)) {}

namespace {

// The largest image motion [px] over an exposure, from wMc0 at its start to wMc1 at its end, of
// what each tile (Scene::kTile) of `window` may show.
class TileMotion {
 public:
  TileMotion(const CameraModel& camera, const ViewBounds& view, const SceneSpec& scene, const vpHomogeneousMatrix& wMc0,
             const vpHomogeneousMatrix& wMc1, const PixelWindow& window)
      : cam_(camera.cam),
        view_(view),
        scene_(scene),
        wMc0_(wMc0),
        cMw0_(wMc0.inverse()),
        cMw1_(wMc1.inverse()),
        W_(static_cast<int>(camera.width)),
        H_(static_cast<int>(camera.height)),
        tiles_u_(Scene::tilesOver(W_)),
        tu0_(window.left / kTile),
        tu1_((window.right - 1) / kTile),
        tv0_(window.top / kTile),
        tv1_((window.bottom - 1) / kTile),
        worst_(static_cast<std::size_t>(tiles_u_) * Scene::tilesOver(H_), 0.0) {}

  // A vehicle (hull: body-frame corners, at wMb0 and wMb1): the largest motion of its visible
  // corners, over every tile its image sweeps (the pixel box of its corners at both ends; all tiles
  // if some lie behind the camera).
  void vehicle(const std::vector<vpColVector>& hull, const vpHomogeneousMatrix& wMb0, const vpHomogeneousMatrix& wMb1) {
    double motion = 0.0, umin = kInfinity, umax = -kInfinity, vmin = kInfinity, vmax = -kInfinity;
    bool behind = false;
    for (const vpColVector& p : hull) {
      double u0 = 0, v0 = 0, u1 = 0, v1 = 0;
      const vpColVector w0 = wMb0 * p, w1 = wMb1 * p;
      bool seen = false;
      if (!track(w0, w1, u0, v0, u1, v1, seen)) {
        behind = true;
        continue;
      }
      umin = std::min({umin, u0, u1}), umax = std::max({umax, u0, u1});
      vmin = std::min({vmin, v0, v1}), vmax = std::max({vmax, v0, v1});
      if (seen) motion = std::max(motion, std::hypot(u1 - u0, v1 - v0));
    }
    if (!(motion > 0.0)) return;
    const double margin = cam_.get_projModel() == vpCameraParameters::perspectiveProjWithDistortion ? 5.0 : 2.0;
    if (behind)
      raise(0, 0, W_ - 1, H_ - 1, motion);
    else if (umax + margin >= 0 && vmax + margin >= 0 && umin - margin < W_ && vmin - margin < H_)
      raise(static_cast<int>(std::max(0.0, umin - margin)), static_cast<int>(std::max(0.0, vmin - margin)),
            static_cast<int>(std::min(W_ - 1.0, umax + margin)), static_cast<int>(std::min(H_ - 1.0, vmax + margin)),
            motion);
  }

  // The room, at each tile corner, for the tiles that share it. Its walls travel with the camera
  // and so move by its turn alone, `turn` [rad] about its (level) y axis: f (1 + x^2) and f x y
  // per radian in u and v. The floor does not travel: where the corner sees it, its own motion.
  void room(double f, double turn) {
    for (int cv = tv0_; cv <= tv1_ + 1; ++cv)
      for (int cu = tu0_; cu <= tu1_ + 1; ++cu) {
        const double pu = std::min(cu * kTile, W_) - 0.5, pv = std::min(cv * kTile, H_) - 0.5;
        double x = 0, y = 0;
        vpPixelMeterConversion::convertPoint(cam_, pu, pv, x, y);
        double motion = f * turn * std::hypot(1.0 + x * x, x * y);
        const double d[3] = {wMc0_[0][0] * x + wMc0_[0][1] * y + wMc0_[0][2],
                             wMc0_[1][0] * x + wMc0_[1][1] * y + wMc0_[1][2],
                             wMc0_[2][0] * x + wMc0_[2][1] * y + wMc0_[2][2]};  // the ray, world axes
        if (d[2] < -1e-9) {
          const double t = wMc0_[2][3] / -d[2];
          const vpColVector w = point(wMc0_[0][3] + t * d[0], wMc0_[1][3] + t * d[1], 0.0);
          double u0 = 0, v0 = 0, u1 = 0, v1 = 0;
          bool seen = false;
          if (track(w, w, u0, v0, u1, v1, seen) && seen) motion = std::max(motion, std::hypot(u1 - u0, v1 - v0));
        }
        const int left = static_cast<int>(pu), top = static_cast<int>(pv);
        raise(left, top, left + 1, top + 1, motion);
      }
  }

  // Each sub-frame is already box-filtered over its pixels, so copies one pixel apart add up to
  // the continuous smear of a uniform motion: at least one sub-frame per pixel of the tile's largest
  // motion, rounded up to a power of two (so that a frame's scenes, one per sub-frame of each count
  // in it, number at most twice the largest count).
  std::vector<std::uint8_t> subframes() const {
    std::vector<std::uint8_t> counts(worst_.size(), 0);
    for (int tv = tv0_; tv <= tv1_; ++tv)
      for (int tu = tu0_; tu <= tu1_; ++tu) {
        const std::size_t k = static_cast<std::size_t>(tv) * tiles_u_ + tu;
        int n = 1;
        while (n < kMaxSubframes && n < worst_[k]) n *= 2;
        counts[k] = static_cast<std::uint8_t>(n);
      }
    return counts;
  }

 private:
  static constexpr int kTile = Scene::kTile;

  // The world point at w0 then w1, in pixels at both ends; false if behind the camera at either.
  // `seen`: the camera may see it, inside the widened view at either end and inside the room's
  // walls (so a vehicle culled from `ahead` changes nothing).
  bool track(const vpColVector& w0, const vpColVector& w1, double& u0, double& v0, double& u1, double& v1,
             bool& seen) const {
    const vpColVector c0 = cMw0_ * w0, c1 = cMw1_ * w1;
    if (c0[2] < 0.05 || c1[2] < 0.05) return false;
    vpMeterPixelConversion::convertPoint(cam_, c0[0] / c0[2], c0[1] / c0[2], u0, v0);
    vpMeterPixelConversion::convertPoint(cam_, c1[0] / c1[2], c1[1] / c1[2], u1, v1);
    seen = !(hidden(w0, c0) && hidden(w1, c1));
    return true;
  }
  bool hidden(const vpColVector& w, const vpColVector& c) const {
    const double D = scene_.walls.distance_m;
    return view_.excludes(c[0], c[1], c[2], 0.0) ||
           (scene_.type == SceneType::room && (std::abs(w[0] - wMc0_[0][3]) > D || std::abs(w[1] - wMc0_[1][3]) > D));
  }
  // Raises the tiles of pixels [u0, u1] x [v0, v1] within the window to `motion`.
  void raise(int u0, int v0, int u1, int v1, double motion) {
    for (int tv = std::max(v0 / kTile, tv0_); tv <= std::min(v1 / kTile, tv1_); ++tv)
      for (int tu = std::max(u0 / kTile, tu0_); tu <= std::min(u1 / kTile, tu1_); ++tu) {
        double& m = worst_[static_cast<std::size_t>(tv) * tiles_u_ + tu];
        m = std::max(m, motion);
      }
  }

  const vpCameraParameters& cam_;
  const ViewBounds& view_;
  const SceneSpec& scene_;
  vpHomogeneousMatrix wMc0_, cMw0_, cMw1_;
  int W_, H_, tiles_u_, tu0_, tu1_, tv0_, tv1_;
  std::vector<double> worst_;
};

}  // namespace

std::vector<std::uint8_t> SceneRenderer::subframes(const VehicleState& self, const std::vector<VehicleState>& ahead,
                                                   const PixelWindow& window) const {
  const double T = opt_.exposure_s;
  const vpHomogeneousMatrix wMc0 = wMb(integrateUnicycle(self.pose, self.command, -0.5 * T)) * bMc(mount_);
  const vpHomogeneousMatrix wMc1 = wMb(integrateUnicycle(self.pose, self.command, 0.5 * T)) * bMc(mount_);
  TileMotion motion(camera_, view_, opt_.scene, wMc0, wMc1, window);
  if (T > 0.0) {
    for (const VehicleState& v : ahead)
      motion.vehicle(hull_, wMb(integrateUnicycle(v.pose, v.command, -0.5 * T)),
                     wMb(integrateUnicycle(v.pose, v.command, 0.5 * T)));
    const double f = std::max(camera_.cam.get_px(), camera_.cam.get_py());
    if (opt_.scene.type == SceneType::room) motion.room(f, std::abs(self.command.omega) * T);
  }
  return motion.subframes();
}

void SceneRenderer::renderWindow(vpImage<unsigned char>& I, const VehicleState& self,
                                 const std::vector<VehicleState>& ahead, const PixelWindow& window) {
  const int W = static_cast<int>(camera_.width), H = static_cast<int>(camera_.height);
  const PixelWindow w = (opt_.blur_sigma > 0.0 ? PixelWindow{} : window).within(W, H);
  if (w.empty()) return;  // a window off the image: no pixel to read
  for (int v = w.top; v < w.bottom; ++v) {
    float* row = radiance_.data() + static_cast<std::size_t>(v) * W;
    std::fill(row + w.left, row + w.right, 0.0f);
  }
  // Each tile integrates the exposure in as many sub-frames as its own motion needs: the scene at
  // each sub-frame time of n is drawn into the tiles that need n.
  const std::vector<std::uint8_t> counts = subframes(self, ahead, w);
  std::vector<bool> used(kMaxSubframes + 1, false);
  for (std::uint8_t n : counts) used[n] = true;
  std::vector<VehicleInWorld> vehicles(ahead.size());
  last_subframes_ = 1;
  for (int n = 1; n <= kMaxSubframes; ++n) {
    if (!used[n]) continue;
    last_subframes_ = n;
    for (int j = 0; j < n; ++j) {
      const double tau = opt_.exposure_s * ((j + 0.5) / n - 0.5);  // sub-frame time from the frame's centre
      for (std::size_t k = 0; k < ahead.size(); ++k)
        vehicles[k] = VehicleInWorld{n == 1 ? ahead[k].pose : integrateUnicycle(ahead[k].pose, ahead[k].command, tau),
                                     ahead[k].tag_id};
      const Pose2 me = n == 1 ? self.pose : integrateUnicycle(self.pose, self.command, tau);
      const Scene scene(opt_.scene, textures_, camera_, marker_, wMb(me) * bMc(mount_), vehicles, {});
      scene.cast(pattern_, 1.0f / static_cast<float>(n), radiance_.data(), w, TileSelection{&counts, n});
    }
  }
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
