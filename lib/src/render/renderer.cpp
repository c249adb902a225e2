#include "platoon/render/renderer.hpp"

#include <apriltag.h>
#include <common/image_u8.h>
#include <tag16h5.h>
#include <tag25h9.h>
#include <tag36h11.h>
#include <tagStandard41h12.h>
#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "platoon/core/config_error.hpp"

namespace platoon {
namespace {

struct PixelBox {
  int left{0}, top{0}, right{-1}, bottom{-1};  // inclusive
  bool empty() const { return right < left || bottom < top; }
};

// Pixel bounding box of camera-frame points (all in front), grown by one pixel, clipped to the image.
PixelBox boxOf(const std::vector<vpColVector>& pts, const vpCameraParameters& cam, unsigned w, unsigned h) {
  double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
  for (const vpColVector& p : pts) {
    double u = 0, v = 0;
    vpMeterPixelConversion::convertPoint(cam, p[0] / p[2], p[1] / p[2], u, v);
    umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
  }
  PixelBox b;
  b.left = std::max(0, static_cast<int>(std::floor(umin)) - 1);
  b.top = std::max(0, static_cast<int>(std::floor(vmin)) - 1);
  b.right = std::min(static_cast<int>(w) - 1, static_cast<int>(std::ceil(umax)) + 1);
  b.bottom = std::min(static_cast<int>(h) - 1, static_cast<int>(std::ceil(vmax)) + 1);
  return b;
}

// Sub-pixel sample offsets in (-0.5, 0.5)^2: a rank-1 lattice of N = s^2 points (k, g k mod N) / N with g
// near the golden ratio of N. Unlike an s x s grid, every sample has its own x and its own y, so an
// axis-aligned edge is resolved to 1/N of a pixel instead of 1/s.
std::vector<std::pair<double, double>> samplePattern(int s) {
  const int n = std::max(1, s) * std::max(1, s);
  int g = static_cast<int>(std::lround(0.6180339887 * n));
  while (g > 1 && std::gcd(g, n) != 1) --g;
  std::vector<std::pair<double, double>> pts;
  for (int k = 0; k < n; ++k)
    pts.emplace_back((k + 0.5) / n - 0.5, (static_cast<double>((k * g) % n) + 0.5) / n - 0.5);
  return pts;
}

unsigned char toGrey(double v) { return static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L)); }

apriltag_family_t* createFamily(const std::string& f) {
  if (f == "36h11") return tag36h11_create();
  if (f == "25h9") return tag25h9_create();
  if (f == "16h5") return tag16h5_create();
  if (f == "standard41h12") return tagStandard41h12_create();
  return nullptr;
}

void destroyFamily(const std::string& f, apriltag_family_t* fam) {
  if (f == "36h11") tag36h11_destroy(fam);
  else if (f == "25h9") tag25h9_destroy(fam);
  else if (f == "16h5") tag16h5_destroy(fam);
  else if (f == "standard41h12") tagStandard41h12_destroy(fam);
}

// 2^20 pre-drawn N(0, sigma) samples, one table per sigma shared by every camera (each reads it from
// its own seeded random offset every frame). Rounding first is exact: pixel values are integers.
std::shared_ptr<const std::vector<std::int16_t>> noiseTable(double sigma) {
  static std::mutex mutex;
  static std::map<double, std::shared_ptr<const std::vector<std::int16_t>>> tables;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& t = tables[sigma];
  if (!t) {
    std::mt19937_64 rng(0x5eed);
    std::normal_distribution<double> n(0.0, sigma);
    auto v = std::make_shared<std::vector<std::int16_t>>(1u << 20);
    for (std::int16_t& x : *v) x = static_cast<std::int16_t>(std::clamp(std::lround(n(rng)), -255L, 255L));
    t = v;
  }
  return t;
}

}  // namespace

void renderSphere(vpImage<unsigned char>& I, const vpCameraParameters& cam, double X, double Y, double Z, double R,
                  const RenderOptions& opt) {
  if (!(Z - R > 1e-3)) return;  // touching or behind the camera: not drawn
  std::vector<vpColVector> corners;
  for (int k = 0; k < 8; ++k) {
    vpColVector p(3);
    p[0] = X + ((k & 1) ? R : -R), p[1] = Y + ((k & 2) ? R : -R), p[2] = Z + ((k & 4) ? R : -R);
    corners.push_back(p);
  }
  const PixelBox box = boxOf(corners, cam, I.getWidth(), I.getHeight());
  if (box.empty()) return;

  const auto pattern = samplePattern(opt.supersampling);
  const int n = static_cast<int>(pattern.size());
  double L[3] = {opt.light_x, opt.light_y, opt.light_z};
  const double ln = std::sqrt(L[0] * L[0] + L[1] * L[1] + L[2] * L[2]);
  for (double& c : L) c /= ln;
  const double cc = X * X + Y * Y + Z * Z - R * R;
  const double px = cam.get_px(), py = cam.get_py(), u0 = cam.get_u0(), v0 = cam.get_v0();
  const double full = 255.0 * opt.sphere_albedo;

  // Shade of the ray through image point (u, v), or -1 when it misses the sphere.
  auto shade = [&](double u, double v) -> double {
    const double x = (u - u0) / px, y = (v - v0) / py;
    // |t d - C|^2 = R^2 with d = (x, y, 1): nearest root.
    const double dd = x * x + y * y + 1.0;
    const double dc = x * X + y * Y + Z;
    const double disc = dc * dc - dd * cc;
    if (disc < 0.0) return -1.0;
    const double t = (dc - std::sqrt(disc)) / dd;
    const double nx = (t * x - X) / R, ny = (t * y - Y) / R, nz = (t - Z) / R;
    const double lambert = std::max(0.0, nx * L[0] + ny * L[1] + nz * L[2]);
    return full * (opt.ambient + (1.0 - opt.ambient) * lambert);
  };
  // Whether the pixel corners of the rows above and below the current row see the sphere; each
  // corner is shared by four pixels, so it is evaluated once.
  const int cols = box.right - box.left + 2;
  std::vector<char> above(static_cast<std::size_t>(cols)), below(static_cast<std::size_t>(cols));
  for (int k = 0; k < cols; ++k) above[k] = shade(box.left - 0.5 + k, box.top - 0.5) >= 0.0;
  for (int v = box.top; v <= box.bottom; ++v) {
    for (int k = 0; k < cols; ++k) below[k] = shade(box.left - 0.5 + k, v + 0.5) >= 0.0;
    for (int u = box.left; u <= box.right; ++u) {
      // A pixel whose four corners see the sphere holds no edge (the silhouette is convex) and its
      // shading is smooth across it: one sample at its centre is the box-filter value to second order.
      const int k = u - box.left;
      if (above[k] && above[k + 1] && below[k] && below[k + 1]) {
        I[v][u] = toGrey(shade(u, v));
        continue;
      }
      double sum = 0.0;
      int hits = 0;
      for (const auto& [ox, oy] : pattern) {
        const double g = shade(u + ox, v + oy);
        if (g < 0.0) continue;
        sum += g;
        ++hits;
      }
      if (hits == 0) continue;
      I[v][u] = toGrey((sum + (n - hits) * I[v][u]) / n);
    }
    above.swap(below);
  }
}

AprilTagBitmap aprilTagTexture(const std::string& family, int id, int pixels_per_module) {
  apriltag_family_t* fam = createFamily(family);
  if (!fam) throw ConfigError("marker.tag_family", "unknown AprilTag family '" + family + "' (36h11, 25h9, 16h5, standard41h12)");
  if (id < 0 || static_cast<uint32_t>(id) >= fam->ncodes) {
    const uint32_t n = fam->ncodes;
    destroyFamily(family, fam);
    throw ConfigError("marker.tag_id", "id " + std::to_string(id) + " not in family " + family + " (0.." +
                                           std::to_string(n - 1) + ")");
  }
  image_u8_t* bits = apriltag_to_image(fam, static_cast<uint32_t>(id));
  const unsigned n = static_cast<unsigned>(bits->width);
  const unsigned k = static_cast<unsigned>(std::max(1, pixels_per_module));
  AprilTagBitmap out;
  out.total_width = fam->total_width;
  out.width_at_border = fam->width_at_border;
  out.texture.resize(n * k, n * k);
  for (unsigned r = 0; r < n * k; ++r)
    for (unsigned c = 0; c < n * k; ++c) out.texture[r][c] = bits->buf[(r / k) * static_cast<unsigned>(bits->stride) + c / k];
  image_u8_destroy(bits);
  destroyFamily(family, fam);
  return out;
}

double aprilTagPlateRatio(const std::string& family) {
  static std::mutex mutex;
  static std::map<std::string, double> ratios;
  const std::lock_guard<std::mutex> lock(mutex);
  auto it = ratios.find(family);
  if (it == ratios.end()) it = ratios.emplace(family, aprilTagTexture(family, 0, 1).plateSize(1.0)).first;
  return it->second;
}

void renderTexturedSquare(vpImage<unsigned char>& I, const vpCameraParameters& cam, const vpHomogeneousMatrix& cMo,
                          double size_m, const vpImage<unsigned char>& texture, const RenderOptions& opt) {
  renderTexturedRect(I, cam, cMo, size_m, size_m, texture, opt);
}

void renderTexturedRect(vpImage<unsigned char>& I, const vpCameraParameters& cam, const vpHomogeneousMatrix& cMo,
                        double width_m, double height_m, const vpImage<unsigned char>& texture, const RenderOptions& opt) {
  const double hw = 0.5 * width_m, hh = 0.5 * height_m;
  std::vector<vpColVector> corners;
  for (int k = 0; k < 4; ++k) {
    vpColVector o(4);
    o[0] = (k == 1 || k == 2) ? hw : -hw, o[1] = (k >= 2) ? hh : -hh, o[2] = 0.0, o[3] = 1.0;
    const vpColVector c = cMo * o;
    if (!(c[2] > 1e-3)) return;  // crosses or is behind the camera plane: not drawn
    vpColVector p(3);
    p[0] = c[0], p[1] = c[1], p[2] = c[2];
    corners.push_back(p);
  }
  // Plane n . P = n . T with n = o z in the camera frame; only its front (o z away from us) is drawn.
  const double nx = cMo[0][2], ny = cMo[1][2], nz = cMo[2][2];
  const double tx = cMo[0][3], ty = cMo[1][3], tz = cMo[2][3];
  const double nT = nx * tx + ny * ty + nz * tz;
  if (!(nT > 0.0)) return;
  const PixelBox box = boxOf(corners, cam, I.getWidth(), I.getHeight());
  if (box.empty()) return;

  // Texel (r, c) covers o x in [c, c + 1) size / W - size / 2, and likewise o y for rows.
  const double texels_per_m_u = texture.getWidth() / width_m, texels_per_m_v = texture.getHeight() / height_m;
  const auto pattern = samplePattern(opt.supersampling);
  const int n = static_cast<int>(pattern.size());
  const double px = cam.get_px(), py = cam.get_py(), u0 = cam.get_u0(), v0 = cam.get_v0();
  const int W = static_cast<int>(texture.getWidth()), H = static_cast<int>(texture.getHeight());
  // Texel hit by the ray through image point (u, v), or -1 when it misses the square.
  auto texel = [&](double u, double v) -> int {
    const double x = (u - u0) / px, y = (v - v0) / py;
    const double t = nT / (nx * x + ny * y + nz);  // ray (x, y, 1) meets the plane
    if (!(t > 0.0)) return -1;
    const double dx = t * x - tx, dy = t * y - ty, dz = t - tz;  // P - T, camera frame
    const double ox = cMo[0][0] * dx + cMo[1][0] * dy + cMo[2][0] * dz;  // R^T (P - T)
    const double oy = cMo[0][1] * dx + cMo[1][1] * dy + cMo[2][1] * dz;
    if (!(ox >= -hw && ox < hw && oy >= -hh && oy < hh)) return -1;
    const int c = std::min(W - 1, static_cast<int>((ox + hw) * texels_per_m_u));
    const int r = std::min(H - 1, static_cast<int>((oy + hh) * texels_per_m_v));
    return r * W + c;
  };
  // Texels at the pixel corners of the rows above and below (each corner evaluated once).
  const int cols = box.right - box.left + 2;
  std::vector<int> above(static_cast<std::size_t>(cols)), below(static_cast<std::size_t>(cols));
  for (int k = 0; k < cols; ++k) above[k] = texel(box.left - 0.5 + k, box.top - 0.5);
  for (int v = box.top; v <= box.bottom; ++v) {
    for (int k = 0; k < cols; ++k) below[k] = texel(box.left - 0.5 + k, v + 0.5);
    for (int u = box.left; u <= box.right; ++u) {
      // A pixel whose four corners hit the same texel lies wholly in it (a convex footprint in a
      // convex texel): no need to supersample it.
      const int c = u - box.left, k = above[c];
      if (k >= 0 && k == above[c + 1] && k == below[c] && k == below[c + 1]) {
        I[v][u] = texture.bitmap[k];
        continue;
      }
      double sum = 0.0;
      int hits = 0;
      for (const auto& [sx, sy] : pattern) {
        const int q = texel(u + sx, v + sy);
        if (q < 0) continue;
        sum += texture.bitmap[q];
        ++hits;
      }
      if (hits == 0) continue;
      I[v][u] = toGrey((sum + (n - hits) * I[v][u]) / n);
    }
    above.swap(below);
  }
}

SceneRenderer::SceneRenderer(const CameraModel& camera, const RenderOptions& options)
    : camera_(camera), opt_(options), background_(camera.height, camera.width, toGrey(options.background)),
      rng_(options.seed) {
  if (opt_.ground && opt_.camera_height_m > 0.0) {
    // A checkered floor fixed to the camera (clutter for the trackers, not a world model).
    for (unsigned v = 0; v < camera.height; ++v) {
      double x = 0, y = 0;
      vpPixelMeterConversion::convertPoint(camera.cam, 0.0, v, x, y);
      if (y <= 1e-3) continue;
      const double depth = opt_.camera_height_m / y;
      for (unsigned u = 0; u < camera.width; ++u) {
        vpPixelMeterConversion::convertPoint(camera.cam, u, v, x, y);
        const long cx = std::lround(std::floor(x * depth / opt_.ground_square_m));
        const long cz = std::lround(std::floor(depth / opt_.ground_square_m));
        background_[v][u] = toGrey(opt_.background + (((cx + cz) & 1) ? 25.0 : -15.0));
      }
    }
  }
  if (opt_.noise_sigma > 0.0) noise_ = noiseTable(opt_.noise_sigma);
}

const AprilTagBitmap& SceneRenderer::tagBitmap(const std::string& family, int id) {
  for (const auto& t : textures_)
    if (t.first.first == family && t.first.second == id) return t.second;
  textures_.emplace_back(std::make_pair(family, id), aprilTagTexture(family, id, 1));  // one texel per module
  return textures_.back().second;
}

void SceneRenderer::addNoise(vpImage<unsigned char>& I) {
  // Pre-drawn samples from a random offset each frame: the same distribution, at memcpy speed.
  const std::vector<std::int16_t>& noise = *noise_;
  std::size_t k = static_cast<std::size_t>(rng_()) & (noise.size() - 1);
  unsigned char* p = I.bitmap;
  const std::size_t n = static_cast<std::size_t>(I.getWidth()) * I.getHeight();
  for (std::size_t i = 0; i < n;) {
    const std::size_t chunk = std::min(n - i, noise.size() - k);  // contiguous: vectorizes
    const std::int16_t* z = noise.data() + k;
    for (std::size_t j = 0; j < chunk; ++j) {
      const int v = p[i + j] + z[j];
      p[i + j] = static_cast<unsigned char>(v < 0 ? 0 : (v > 255 ? 255 : v));
    }
    i += chunk;
    k = 0;
  }
}

namespace {

// Projected outline of a marker: the plate's 4 corners (tag) or the bounding box's (sphere, which
// is inside the image of its bounding cube). Empty when any point is not in front of the camera.
std::vector<cv::Point2d> outline(const MarkerInView& m, const vpCameraParameters& cam, double plate_m) {
  std::vector<cv::Point2d> pts;
  if (m.spec.type == MarkerType::apriltag) {
    const double h = 0.5 * plate_m;
    for (int k = 0; k < 4; ++k) {
      vpColVector o(4);
      o[0] = (k == 1 || k == 2) ? h : -h, o[1] = (k >= 2) ? h : -h, o[2] = 0.0, o[3] = 1.0;
      const vpColVector c = m.cMo * o;
      if (!(c[2] > 1e-3)) return {};
      double u = 0, v = 0;
      vpMeterPixelConversion::convertPoint(cam, c[0] / c[2], c[1] / c[2], u, v);
      pts.emplace_back(u, v);
    }
    return pts;
  }
  const double R = m.spec.sphere_radius_m, X = m.cMo[0][3], Y = m.cMo[1][3], Z = m.cMo[2][3];
  if (!(Z - R > 1e-3)) return {};
  double umin = 1e9, umax = -1e9, vmin = 1e9, vmax = -1e9;
  for (int k = 0; k < 8; ++k) {
    double u = 0, v = 0;
    const double z = Z + ((k & 4) ? R : -R);
    vpMeterPixelConversion::convertPoint(cam, (X + ((k & 1) ? R : -R)) / z, (Y + ((k & 2) ? R : -R)) / z, u, v);
    umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
  }
  return {{umin, vmin}, {umax, vmin}, {umax, vmax}, {umin, vmax}};
}

// All points strictly inside the convex quad q (either winding).
bool insideConvex(const std::vector<cv::Point2d>& pts, const std::vector<cv::Point2d>& q) {
  for (const cv::Point2d& p : pts) {
    int sign = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const cv::Point2d a = q[i], b = q[(i + 1) % q.size()];
      const double cr = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
      const int s = cr > 1e-9 ? 1 : cr < -1e-9 ? -1 : 0;
      if (s == 0 || (sign != 0 && s != sign)) return false;
      sign = s;
    }
  }
  return true;
}

}  // namespace

void SceneRenderer::render(vpImage<unsigned char>& I, std::vector<MarkerInView> markers) {
  I = background_;
  std::sort(markers.begin(), markers.end(),
            [](const MarkerInView& a, const MarkerInView& b) { return a.cMo[2][3] > b.cMo[2][3]; });  // far first
  // Occlusion culling: a marker wholly behind a nearer tag's opaque plate is not drawn (in a platoon
  // most of the tags further ahead are).
  std::vector<std::vector<cv::Point2d>> outlines;
  for (const MarkerInView& m : markers)
    outlines.push_back(outline(m, camera_.cam,
                               m.spec.type == MarkerType::apriltag ? tagBitmap(m.spec.tag_family, m.tag_id).plateSize(m.spec.tag_size_m) : 0.0));
  for (std::size_t i = 0; i < markers.size(); ++i) {
    const MarkerInView& m = markers[i];
    bool hidden = false;
    for (std::size_t j = i + 1; j < markers.size() && !hidden && !outlines[i].empty(); ++j)
      hidden = markers[j].spec.type == MarkerType::apriltag && outlines[j].size() == 4 && insideConvex(outlines[i], outlines[j]);
    if (hidden) continue;
    if (m.spec.type == MarkerType::sphere) {
      renderSphere(I, camera_.cam, m.cMo[0][3], m.cMo[1][3], m.cMo[2][3], m.spec.sphere_radius_m, opt_);
    } else {
      const AprilTagBitmap& tag = tagBitmap(m.spec.tag_family, m.tag_id);
      renderTexturedSquare(I, camera_.cam, m.cMo, tag.plateSize(m.spec.tag_size_m), tag.texture, opt_);
    }
  }
  if (opt_.blur_sigma > 0.0) {
    cv::Mat view(static_cast<int>(I.getHeight()), static_cast<int>(I.getWidth()), CV_8UC1, I.bitmap);
    cv::GaussianBlur(view, view, cv::Size(0, 0), opt_.blur_sigma);
  }
  if (noise_) addNoise(I);
}

}  // namespace platoon
