#include "platoon/render/textured_plane.hpp"

#include <visp3/core/vpMeterPixelConversion.h>

#include <algorithm>
#include <cmath>

#include "sampling.hpp"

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

unsigned char toGrey(double v) { return static_cast<unsigned char>(std::clamp(std::lround(v), 0L, 255L)); }

}  // namespace

void renderTexturedSquare(vpImage<unsigned char>& I, const vpCameraParameters& cam, const vpHomogeneousMatrix& cMo,
                          double size_m, const vpImage<unsigned char>& texture, int supersampling) {
  renderTexturedRect(I, cam, cMo, size_m, size_m, texture, supersampling);
}

void renderTexturedRect(vpImage<unsigned char>& I, const vpCameraParameters& cam, const vpHomogeneousMatrix& cMo,
                        double width_m, double height_m, const vpImage<unsigned char>& texture, int supersampling) {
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
  const auto pattern = samplePattern(supersampling);
  const int n = static_cast<int>(pattern.size());
  const double px = cam.get_px(), py = cam.get_py(), u0 = cam.get_u0(), v0 = cam.get_v0();
  const int W = static_cast<int>(texture.getWidth()), H = static_cast<int>(texture.getHeight());
  // Texel hit by the ray through image point (u, v), or -1 when it misses the square.
  auto texel = [&](double u, double v) -> int {
    const double x = (u - u0) / px, y = (v - v0) / py;
    const double t = nT / (nx * x + ny * y + nz);  // ray (x, y, 1) meets the plane
    if (!(t > 0.0)) return -1;
    const double dx = t * x - tx, dy = t * y - ty, dz = t - tz;          // P - T, camera frame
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

}  // namespace platoon
