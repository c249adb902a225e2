#include "platoon/render/scene.hpp"

#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace platoon {

const char* toString(SceneType type) { return type == SceneType::room ? "room" : "void"; }

const char* toString(FloorPattern p) {
  return p == FloorPattern::uniform ? "uniform" : p == FloorPattern::checker ? "checker" : "image";
}

SceneTextures::SceneTextures(const SceneSpec& spec) {
  if (spec.type != SceneType::room) return;
  if (spec.floor.pattern == FloorPattern::image) floor = loadGreyTexture(spec.floor.texture, "render.floor.texture");
  if (!spec.walls.texture.empty()) walls = loadGreyTexture(spec.walls.texture, "render.walls.texture");
  if (spec.door.enabled && !spec.door.texture.empty()) door = loadGreyTexture(spec.door.texture, "render.door.texture");
  if (spec.painting.enabled && !spec.painting.texture.empty())
    painting = loadGreyTexture(spec.painting.texture, "render.painting.texture");
}

const AprilTagBitmap& SceneTextures::tag(TagFamily family, int id) const {
  const auto key = std::make_pair(family, id);
  auto it = tags_.find(key);
  if (it == tags_.end()) it = tags_.emplace(key, aprilTagTexture(family, id, 1)).first;
  return it->second;
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNear = 1e-3;  // nearest depth drawn [m]
constexpr std::uint32_t kCellBits = 22;
constexpr std::uint32_t kSmooth = 1u << 31;  // id flag: a bilinear texture (radiance varies within the patch)

}  // namespace

// A convex primitive in its own frame l (box, cylinder along l z, rectangle in the l z = 0 plane
// seen from l z < 0, sphere centred on l), with what shading it needs.
struct Scene::Primitive {
  enum class Kind : std::uint8_t { sphere, rect, box, cylinder };
  Kind kind{Kind::box};
  double M[9]{};            // l from c rotation (row-major): a camera-frame direction d is M d in l
  double o[3]{};            // camera centre in l
  double a{0}, b{0}, c{0};  // half extents (cylinder and sphere: radius a)
  float albedo{0};
  float e[6]{};         // irradiance of the flat faces: box -x +x -y +y -z +z; rect e[0]; cylinder caps e[4] e[5]
  float light[4][3]{};  // unit light directions in l times their intensity (curved surfaces)
  int lights{0};
  float ambient{0};
  const AprilTagBitmap* tag{nullptr};
  float tag_black{0}, tag_white{0};
  double texels_per_m{0};   // tag: modules per metre across the plate (a square: both ways)
  double zmin{0}, zmax{0};  // depth range of its bounding box
  bool inside_room{true};
  std::uint32_t id{0};

  // Ray parameter of the nearest hit in front of the camera, kInf when it misses.
  double intersect(const double d[3]) const {
    switch (kind) {
      case Kind::sphere: {
        const double dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        const double od = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
        const double oo = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - a * a;
        const double disc = od * od - dd * oo;
        if (disc < 0.0) return kInf;
        const double t = (-od - std::sqrt(disc)) / dd;
        return t > kNear ? t : kInf;
      }
      case Kind::rect: {
        if (!(d[2] > 0.0)) return kInf;
        const double t = -o[2] / d[2];
        if (!(t > kNear)) return kInf;
        const double x = o[0] + t * d[0], y = o[1] + t * d[1];
        return x >= -a && x < a && y >= -b && y < b ? t : kInf;
      }
      case Kind::box: {
        double tn = -kInf, tf = kInf;
        const double ext[3] = {a, b, c};
        for (int i = 0; i < 3; ++i) {
          if (std::abs(d[i]) < 1e-15) {
            if (std::abs(o[i]) > ext[i]) return kInf;
            continue;
          }
          const double t1 = (-ext[i] - o[i]) / d[i], t2 = (ext[i] - o[i]) / d[i];
          tn = std::max(tn, std::min(t1, t2));
          tf = std::min(tf, std::max(t1, t2));
        }
        return tn <= tf && tn > kNear ? tn : kInf;
      }
      case Kind::cylinder: {
        const double A = d[0] * d[0] + d[1] * d[1];
        const double B = o[0] * d[0] + o[1] * d[1];
        const double C = o[0] * o[0] + o[1] * o[1] - a * a;
        if (A > 1e-15) {
          const double disc = B * B - A * C;
          if (disc < 0.0) return kInf;
          const double t = (-B - std::sqrt(disc)) / A;
          if (t > kNear && std::abs(o[2] + t * d[2]) <= c) return t;
        }
        // Entering through a cap: the one on the camera's side.
        if (std::abs(o[2]) <= c || std::abs(d[2]) < 1e-15) return kInf;
        const double t = ((o[2] > 0 ? c : -c) - o[2]) / d[2];
        if (!(t > kNear)) return kInf;
        const double x = o[0] + t * d[0], y = o[1] + t * d[1];
        return x * x + y * y <= a * a ? t : kInf;
      }
    }
    return kInf;
  }

  // A tag whose hits h0..h3 are modules of one colour, as are all the modules between them:
  // a pixel whose corners they are sees that colour alone. (A projective map takes the pixel to
  // the convex quadrilateral of its corners' hits, within their modules' rows and columns; through
  // a lens's distortion its sides bow by a small fraction of a pixel.)
  bool uniformModules(std::uint32_t h0, std::uint32_t h1, std::uint32_t h2, std::uint32_t h3) const {
    if (!tag) return false;
    const int W = static_cast<int>(tag->texture.getWidth());
    constexpr std::uint32_t kCell = (1u << kCellBits) - 1;
    int r0 = W, r1 = -1, c0 = W, c1 = -1;
    for (const std::uint32_t hit : {h0, h1, h2, h3}) {
      const int cell = static_cast<int>(hit & kCell), row = cell / W, col = cell % W;
      r0 = std::min(r0, row), r1 = std::max(r1, row), c0 = std::min(c0, col), c1 = std::max(c1, col);
    }
    const unsigned char colour = tag->texture[r0][c0];
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col)
        if (tag->texture[row][col] != colour) return false;
    return true;
  }

  // Where the camera ray (x, y, 1) meets it, as Scene::trace computes it; false if it misses.
  bool hitAlong(double x, double y, RayHit& hit) const {
    double d[3];
    for (int r = 0; r < 3; ++r) d[r] = M[3 * r] * x + M[3 * r + 1] * y + M[3 * r + 2] * 1.0;
    const double t = intersect(d);
    if (!(t < kInf)) return false;
    hit = shade(d, t);
    return true;
  }

  float lambert(double nx, double ny, double nz) const {
    float E = ambient;
    for (int k = 0; k < lights; ++k)
      E += std::max(0.0f, static_cast<float>(nx * light[k][0] + ny * light[k][1] + nz * light[k][2]));
    return E;
  }

  // Surface patch and radiance at ray parameter t.
  RayHit shade(const double d[3], double t) const {
    const double p[3] = {o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]};
    switch (kind) {
      case Kind::sphere: return {id, albedo * lambert(p[0] / a, p[1] / a, p[2] / a)};
      case Kind::rect: {
        if (!tag) return {id, albedo * e[0]};
        const int W = static_cast<int>(tag->texture.getWidth()), H = static_cast<int>(tag->texture.getHeight());
        const int col = std::min(W - 1, static_cast<int>((p[0] + a) * texels_per_m));
        const int row = std::min(H - 1, static_cast<int>((p[1] + b) * texels_per_m));
        const unsigned char texel = tag->texture[row][col];
        const float level = texel == 0     ? tag_black
                            : texel == 255 ? tag_white
                                           : tag_black + (tag_white - tag_black) * (texel / 255.0f);
        return {id | static_cast<std::uint32_t>(row * W + col), level * e[0]};
      }
      case Kind::box: {
        // The face entered: the axis whose slab bound the entry, on the camera's side.
        const double ext[3] = {a, b, c};
        int axis = 0;
        double best = -1.0;
        for (int i = 0; i < 3; ++i) {
          const double r = std::abs(p[i]) / ext[i];
          if (r > best) best = r, axis = i;
        }
        const int face = 2 * axis + (p[axis] > 0 ? 1 : 0);
        return {id | static_cast<std::uint32_t>(face), albedo * e[face]};
      }
      case Kind::cylinder: {
        if (std::abs(p[2]) < c * (1 - 1e-9)) return {id, albedo * lambert(p[0] / a, p[1] / a, 0.0)};
        const int cap = p[2] > 0 ? 5 : 4;
        return {id | static_cast<std::uint32_t>(cap), albedo * e[cap]};
      }
    }
    return {id, 0.0f};
  }
};

Scene::~Scene() = default;

namespace {

struct Builder {
  const SceneSpec& spec;
  std::vector<std::array<double, 4>> lights_c;  // unit direction in c, intensity

  Scene::Primitive make(Scene::Primitive::Kind kind, const vpHomogeneousMatrix& cMl, double a, double b, double c,
                        double albedo) const {
    Scene::Primitive p;
    p.kind = kind;
    p.a = a, p.b = b, p.c = c;
    p.albedo = static_cast<float>(albedo);
    p.ambient = static_cast<float>(spec.ambient);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) p.M[3 * i + j] = cMl[j][i];
    for (int i = 0; i < 3; ++i)
      p.o[i] = -(p.M[3 * i] * cMl[0][3] + p.M[3 * i + 1] * cMl[1][3] + p.M[3 * i + 2] * cMl[2][3]);
    p.lights = static_cast<int>(std::min<std::size_t>(4, lights_c.size()));
    for (int k = 0; k < p.lights; ++k)
      for (int i = 0; i < 3; ++i)
        p.light[k][i] =
            static_cast<float>(lights_c[k][3] * (p.M[3 * i] * lights_c[k][0] + p.M[3 * i + 1] * lights_c[k][1] +
                                                 p.M[3 * i + 2] * lights_c[k][2]));
    // Flat faces: -x +x -y +y -z +z; a rectangle is seen from l z < 0, its normal is -z.
    for (int f = 0; f < 6; ++f) {
      double n[3] = {0, 0, 0};
      n[f / 2] = f % 2 ? 1.0 : -1.0;
      p.e[f] = p.lambert(n[0], n[1], n[2]);
    }
    if (kind == Scene::Primitive::Kind::rect) p.e[0] = p.e[4];
    return p;
  }
};

}  // namespace

Scene::Scene(const SceneSpec& spec, const SceneTextures& textures, const CameraModel& camera, const MarkerSpec& marker,
             const vpHomogeneousMatrix& wMc, const std::vector<VehicleInWorld>& vehicles,
             const std::vector<MarkerInView>& markers)
    : spec_(spec),
      tex_(textures),
      camera_(camera),
      distorted_(camera.cam.get_projModel() == vpCameraParameters::perspectiveProjWithDistortion),
      width_(static_cast<int>(camera.width)),
      height_(static_cast<int>(camera.height)),
      background_(static_cast<float>(spec.background / 255.0)),
      inv_square_(1.0 / spec.floor.square_m),
      inv_floor_tile_(1.0 / spec.floor.tile_m),
      inv_wall_tile_(1.0 / spec.walls.tile_m),
      u0_(camera.cam.get_u0()),
      v0_(camera.cam.get_v0()),
      inv_px_(1.0 / camera.cam.get_px()),
      inv_py_(1.0 / camera.cam.get_py()) {
  const vpHomogeneousMatrix cMw = wMc.inverse();
  Builder B{spec, {}};
  for (const Light& L : spec.lights) {
    const double n = std::sqrt(L.x * L.x + L.y * L.y + L.z * L.z);
    if (!(n > 0.0)) continue;
    std::array<double, 4> l{};
    for (int i = 0; i < 3; ++i) l[i] = (cMw[i][0] * L.x + cMw[i][1] * L.y + cMw[i][2] * L.z) / n;
    l[3] = L.intensity;
    B.lights_c.push_back(l);
  }
  for (int i = 0; i < 3; ++i) {
    cw_[i] = wMc[i][3];
    for (int j = 0; j < 3; ++j) wRc_[3 * i + j] = wMc[i][j];
  }
  auto flat = [&](double nx, double ny, double nz) {
    double E = spec.ambient;
    for (const Light& L : spec.lights) {
      const double n = std::sqrt(L.x * L.x + L.y * L.y + L.z * L.z);
      if (n > 0.0) E += L.intensity * std::max(0.0, (nx * L.x + ny * L.y + nz * L.z) / n);
    }
    return static_cast<float>(E);
  };
  e_floor_ = flat(0, 0, 1), e_ceiling_ = flat(0, 0, -1);
  e_wall_[0] = flat(-1, 0, 0), e_wall_[1] = flat(1, 0, 0), e_wall_[2] = flat(0, -1, 0), e_wall_[3] = flat(0, 1, 0);

  using Kind = Primitive::Kind;
  auto addMarker = [&](const vpHomogeneousMatrix& cMo, const MarkerSpec& m, int tag_id) {
    if (m.type == MarkerType::sphere) {
      vpHomogeneousMatrix cMs;  // the sphere's frame: camera axes, so its shading uses camera-frame lights
      cMs[0][3] = cMo[0][3], cMs[1][3] = cMo[1][3], cMs[2][3] = cMo[2][3];
      const double R = m.sphere_radius_m;
      prims_.push_back(B.make(Kind::sphere, cMs, R, R, R, spec.sphere_albedo));
    } else {
      const AprilTagBitmap& tag = tex_.tag(m.tag_family, tag_id);
      const double h = 0.5 * tag.plateSize(m.tag_size_m);
      Primitive p = B.make(Kind::rect, cMo, h, h, 0.0, 1.0);
      p.tag = &tag;
      p.tag_black = static_cast<float>(spec.tag_black), p.tag_white = static_cast<float>(spec.tag_white);
      p.texels_per_m = tag.texture.getWidth() / (2.0 * h);
      prims_.push_back(p);
    }
  };
  const BodySpec& body = spec.bodies;
  for (const VehicleInWorld& v : vehicles) {
    const vpHomogeneousMatrix cMb = cMw * wMb(v.pose);
    if (spec.type == SceneType::room && body.enabled) {
      const double top = body.clearance_m + body.height_m;
      prims_.push_back(B.make(Kind::box,
                              cMb * vpHomogeneousMatrix(0, 0, body.clearance_m + 0.5 * body.height_m, 0, 0, 0),
                              0.5 * body.length_m, 0.5 * body.width_m, 0.5 * body.height_m, body.albedo));
      vpRotationMatrix bRw;  // wheel frame: its z (the axle) along body y
      bRw[0][0] = 0, bRw[0][1] = 1, bRw[0][2] = 0;
      bRw[1][0] = 0, bRw[1][1] = 0, bRw[1][2] = 1;
      bRw[2][0] = 1, bRw[2][1] = 0, bRw[2][2] = 0;
      const double r = body.wheel_radius_m;
      for (double sx : {-1.0, 1.0})
        for (double sy : {-1.0, 1.0}) {
          const vpTranslationVector t(sx * (0.5 * body.length_m - r),
                                      sy * (0.5 * body.width_m + 0.5 * body.wheel_width_m), r);
          prims_.push_back(B.make(Kind::cylinder, cMb * vpHomogeneousMatrix(t, bRw), r, r, 0.5 * body.wheel_width_m,
                                  body.wheel_albedo));
        }
      const double mast_top = marker.height_m - marker.sphere_radius_m;
      if (marker.type == MarkerType::sphere && mast_top > top)
        prims_.push_back(B.make(Kind::cylinder,
                                cMb * vpHomogeneousMatrix(marker.forward_m, 0, 0.5 * (top + mast_top), 0, 0, 0),
                                body.mast_radius_m, body.mast_radius_m, 0.5 * (mast_top - top), body.mast_albedo));
    }
    addMarker(cMb * bMo(marker), marker, v.tag_id);
  }
  for (const MarkerInView& m : markers) addMarker(m.cMo, m.spec, m.tag_id);
  for (std::size_t i = 0; i < prims_.size(); ++i) prims_[i].id = static_cast<std::uint32_t>(i + 1) << kCellBits;
  bin();
  markPanelCorners();
}

void Scene::bin() {
  const CameraModel& camera = camera_;
  const int W = width_, H = height_;
  tiles_u_ = tilesOver(W);
  const int tiles_v = tilesOver(H);
  tiles_.assign(static_cast<std::size_t>(tiles_u_) * tiles_v, {});
  thin_.assign(static_cast<std::size_t>(W) * H, 0);
  const bool distorted = distorted_;
  const double D = spec_.walls.distance_m, Hroom = spec_.walls.height_m;
  for (std::size_t i = 0; i < prims_.size(); ++i) {
    Primitive& p = prims_[i];
    // Bounding box corners in the camera frame: P_c = M^T (P_l - o).
    double umin = kInf, umax = -kInf, vmin = kInf, vmax = -kInf, zmin = kInf, zmax = -kInf;
    int behind = 0;
    bool inside = true;
    for (int k = 0; k < 8; ++k) {
      const double l[3] = {((k & 1) ? p.a : -p.a) - p.o[0], ((k & 2) ? p.b : -p.b) - p.o[1],
                           ((k & 4) ? p.c : -p.c) - p.o[2]};
      double P[3];
      for (int r = 0; r < 3; ++r) P[r] = p.M[r] * l[0] + p.M[3 + r] * l[1] + p.M[6 + r] * l[2];
      zmin = std::min(zmin, P[2]), zmax = std::max(zmax, P[2]);
      for (int r = 0; r < 3 && inside; ++r) {
        const double w =
            wRc_[3 * r] * P[0] + wRc_[3 * r + 1] * P[1] + wRc_[3 * r + 2] * P[2];  // relative to the camera
        inside = r < 2 ? std::abs(w) < D : (w + cw_[2] > -1e-9 && w + cw_[2] < Hroom);
      }
      if (P[2] < kNear) {
        ++behind;
        continue;
      }
      double u = 0, v = 0;
      vpMeterPixelConversion::convertPoint(camera.cam, P[0] / P[2], P[1] / P[2], u, v);
      umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    }
    p.zmin = std::max(0.0, zmin), p.zmax = zmax;
    p.inside_room = spec_.type != SceneType::room || inside;
    if (behind == 8) continue;
    const double margin = distorted ? 4.0 : 1.0;  // the distortion models each way are inverse to first order only
    int left = 0, top = 0, right = W - 1, bottom = H - 1;
    if (behind == 0) {
      left = std::max(0, static_cast<int>(std::floor(umin - margin)));
      top = std::max(0, static_cast<int>(std::floor(vmin - margin)));
      right = std::min(W - 1, static_cast<int>(std::ceil(umax + margin)));
      bottom = std::min(H - 1, static_cast<int>(std::ceil(vmax + margin)));
      if (right < left || bottom < top) continue;
      if (umax - umin < 3.0 || vmax - vmin < 3.0)  // may fall between pixel corners
        for (int v = top; v <= bottom; ++v) std::fill(&thin_[v * W + left], &thin_[v * W + right] + 1, 1);
    }
    for (int tv = top / kTile; tv <= bottom / kTile; ++tv)
      for (int tu = left / kTile; tu <= right / kTile; ++tu)
        tiles_[tv * tiles_u_ + tu].push_back(static_cast<std::uint16_t>(i));
  }
  // Nearest first; then, in each tile, a primitive whose silhouette holds the whole tile (all four
  // tile corners hit it: silhouettes are convex) hides every primitive wholly behind it.
  for (int tv = 0; tv < tiles_v; ++tv)
    for (int tu = 0; tu < tiles_u_; ++tu) {
      Tile& t = tiles_[tv * tiles_u_ + tu];
      std::sort(t.begin(), t.end(), [&](std::uint16_t x, std::uint16_t y) { return prims_[x].zmin < prims_[y].zmin; });
      if (distorted || t.size() < 2) continue;
      const double us[2] = {tu * kTile - 0.5, std::min(W, (tu + 1) * kTile) - 0.5};
      const double vs[2] = {tv * kTile - 0.5, std::min(H, (tv + 1) * kTile) - 0.5};
      double hidden_beyond = kInf;
      for (std::uint16_t idx : t) {
        const Primitive& p = prims_[idx];
        if (p.zmin > hidden_beyond) break;
        bool covers = true;
        for (int k = 0; k < 4 && covers; ++k) {
          double x = 0, y = 0;
          vpPixelMeterConversion::convertPoint(camera.cam, us[k & 1], vs[k >> 1], x, y);
          const double dc[3] = {x, y, 1.0};
          double d[3];
          for (int r = 0; r < 3; ++r) d[r] = p.M[3 * r] * dc[0] + p.M[3 * r + 1] * dc[1] + p.M[3 * r + 2] * dc[2];
          covers = p.intersect(d) < kInf;
        }
        if (covers) hidden_beyond = std::min(hidden_beyond, p.zmax);
      }
      t.erase(std::remove_if(t.begin(), t.end(), [&](std::uint16_t idx) { return prims_[idx].zmin > hidden_beyond; }),
              t.end());
    }
}

inline RayHit Scene::traceRoom(double x, double y, TexturedPatch* patch) const {
  if (spec_.type != SceneType::room) return {0, background_};
  const double d[3] = {wRc_[0] * x + wRc_[1] * y + wRc_[2], wRc_[3] * x + wRc_[4] * y + wRc_[5],
                       wRc_[6] * x + wRc_[7] * y + wRc_[8]};
  const WallSpec& w = spec_.walls;
  const double D = w.distance_m, cz = cw_[2];
  const double ax = std::abs(d[0]), ay = std::abs(d[1]), am = std::max(ax, ay);
  constexpr std::uint32_t kWall = 1u << 21;
  // The face the ray leaves the room by: the least of D / |dx|, D / |dy|, cz / -dz, (H - cz) / dz.
  if (d[2] < 0.0 && -d[2] * D >= am * cz) {
    const double t = cz / -d[2];
    const FloorSpec& f = spec_.floor;
    const double X = cw_[0] + t * d[0], Y = cw_[1] + t * d[1];
    switch (f.pattern) {
      case FloorPattern::uniform: return {0, static_cast<float>(f.albedo_a) * e_floor_};
      case FloorPattern::checker: {
        const auto ix = static_cast<long long>(GreyTexture::floorOf(X * inv_square_));
        const auto iy = static_cast<long long>(GreyTexture::floorOf(Y * inv_square_));
        const double albedo = ((ix + iy) & 1) ? f.albedo_b : f.albedo_a;
        return {static_cast<std::uint32_t>(((ix & 0x3FF) << 10) | (iy & 0x3FF)), static_cast<float>(albedo) * e_floor_};
      }
      case FloorPattern::image: {
        const GreyTexture& tex = *tex_.floor;
        const TexturedPatch p{&tex, X * inv_floor_tile_ * tex.width, Y * inv_floor_tile_ * tex.height,
                              static_cast<float>(f.albedo_a) * e_floor_};
        if (patch) *patch = p;
        return {kSmooth, p.radiance()};
      }
    }
  }
  if (d[2] > 0.0 && d[2] * D >= am * (w.height_m - cz))
    return {kWall | 0x100u, static_cast<float>(w.albedo) * e_ceiling_};
  // A wall: s along it from its centre, z above the floor.
  const bool xwall = ax >= ay;
  const double t = D / am;
  const int face = xwall ? (d[0] > 0 ? 0 : 1) : (d[1] > 0 ? 2 : 3);
  const double s = t * (xwall ? d[1] : d[0]), z = cz + t * d[2];
  const float E = e_wall_[face];
  const std::uint32_t id = kWall | static_cast<std::uint32_t>(face << 4);
  auto panel = [&](const PanelSpec& p, const std::shared_ptr<const GreyTexture>& tex, std::uint32_t k, RayHit& hit) {
    if (!p.enabled || std::abs(s - p.offset_m) >= 0.5 * p.width_m || z < p.bottom_m || z >= p.bottom_m + p.height_m)
      return false;
    const float scale = static_cast<float>(p.albedo) * E;
    if (!tex) {
      hit = {id | k, scale};
      return true;
    }
    const TexturedPatch tp{tex.get(), (s - p.offset_m + 0.5 * p.width_m) / p.width_m * tex->width,
                           (p.bottom_m + p.height_m - z) / p.height_m * tex->height, scale};
    if (patch) *patch = tp;
    hit = {id | k | kSmooth, tp.radiance()};
    return true;
  };
  RayHit hit;
  if (panel(spec_.door, tex_.door, 1, hit) || panel(spec_.painting, tex_.painting, 2, hit)) return hit;
  const float scale = static_cast<float>(w.albedo) * E;
  if (!tex_.walls) return {id, scale};
  const TexturedPatch tp{tex_.walls.get(), s * inv_wall_tile_ * tex_.walls->width,
                         (w.height_m - z) * inv_wall_tile_ * tex_.walls->height, scale};
  if (patch) *patch = tp;
  return {id | kSmooth, tp.radiance()};
}

RayHit Scene::trace(const Tile& tile, double x, double y) const {
  if (tile.empty()) return traceRoom(x, y);
  const double dc[3] = {x, y, 1.0};
  double best = kInf;
  const Primitive* hit = nullptr;
  double dl[3], best_d[3] = {0, 0, 0};
  for (std::uint16_t idx : tile) {
    const Primitive& p = prims_[idx];
    if (p.zmin > best) break;  // sorted by nearest depth: nothing further can be nearer
    for (int r = 0; r < 3; ++r) dl[r] = p.M[3 * r] * dc[0] + p.M[3 * r + 1] * dc[1] + p.M[3 * r + 2] * dc[2];
    const double t = p.intersect(dl);
    if (t < best) best = t, hit = &p, std::copy(dl, dl + 3, best_d);
  }
  if (!hit) return traceRoom(x, y);
  if (!hit->inside_room && spec_.type == SceneType::room) {
    // It reaches beyond the walls: the wall may be nearer along this ray.
    const double d[3] = {wRc_[0] * x + wRc_[1] * y + wRc_[2], wRc_[3] * x + wRc_[4] * y + wRc_[5],
                         wRc_[6] * x + wRc_[7] * y + wRc_[8]};
    const WallSpec& w = spec_.walls;
    double t_room = std::min(std::abs(d[0]) > 1e-15 ? w.distance_m / std::abs(d[0]) : kInf,
                             std::abs(d[1]) > 1e-15 ? w.distance_m / std::abs(d[1]) : kInf);
    if (d[2] < -1e-15) t_room = std::min(t_room, cw_[2] / -d[2]);
    if (d[2] > 1e-15) t_room = std::min(t_room, (w.height_m - cw_[2]) / d[2]);
    if (t_room < best) return traceRoom(x, y);
  }
  return hit->shade(best_d, best);
}

const Scene::Primitive* Scene::onePrimitive(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
  // A primitive's hits carry its index + 1 above kCellBits (the room's: 0, or the kSmooth flag).
  const std::uint32_t p = a >> kCellBits;
  if (p == 0 || (a & kSmooth) || p > prims_.size() || (b >> kCellBits) != p || (c >> kCellBits) != p ||
      (d >> kCellBits) != p)
    return nullptr;
  return &prims_[p - 1];
}

void Scene::markPanelCorners() {
  // Tiles holding a panel's corner do not take the uniform-tile path: elsewhere a panel (wider than
  // a tile) that overlaps a tile covers one of its corners.
  panel_tiles_.assign(tiles_.size(), 0);
  if (spec_.type != SceneType::room) return;
  const double D = spec_.walls.distance_m;
  for (const PanelSpec* p : {&spec_.door, &spec_.painting}) {
    if (!p->enabled) continue;
    for (int face = 0; face < 4; ++face)
      for (int k = 0; k < 4; ++k) {
        const double s = p->offset_m + ((k & 1) ? 0.5 : -0.5) * p->width_m,
                     z = p->bottom_m + ((k & 2) ? p->height_m : 0.0);
        const double sign = face % 2 ? -1.0 : 1.0;
        const double w[3] = {face < 2 ? sign * D : s, face < 2 ? s : sign * D,
                             z - cw_[2]};  // from the camera, world axes
        const double c[3] = {wRc_[0] * w[0] + wRc_[3] * w[1] + wRc_[6] * w[2],
                             wRc_[1] * w[0] + wRc_[4] * w[1] + wRc_[7] * w[2],
                             wRc_[2] * w[0] + wRc_[5] * w[1] + wRc_[8] * w[2]};
        if (!(c[2] > kNear)) continue;
        double u = 0, v = 0;
        vpMeterPixelConversion::convertPoint(camera_.cam, c[0] / c[2], c[1] / c[2], u, v);
        const int pu = static_cast<int>(std::floor(u + 0.5)), pv = static_cast<int>(std::floor(v + 0.5));
        for (int dv = -1; dv <= 1; ++dv)
          for (int du = -1; du <= 1; ++du) {
            const int qu = pu + du, qv = pv + dv;
            if (qu >= 0 && qv >= 0 && qu < width_ && qv < height_)
              panel_tiles_[(qv / kTile) * tiles_u_ + qu / kTile] = 1;
          }
      }
  }
}

// The normalized ray through pixel (u, v) (x, y on the plane z = 1 of the camera frame).
inline void Scene::rayThrough(double u, double v, double& x, double& y) const {
  if (distorted_)
    vpPixelMeterConversion::convertPoint(camera_.cam, u, v, x, y);
  else
    x = (u - u0_) * inv_px_, y = (v - v0_) * inv_py_;
}

inline RayHit Scene::hitAt(const Tile& tile, double u, double v) const {
  double x = 0, y = 0;
  rayThrough(u, v, x, y);
  return trace(tile, x, y);
}

bool Scene::castRoomTile(const Tile& tile, const TileSpan& s, float weight, float* radiance) const {
  // Only the room here: when its four corners see the same convex patch, so does the whole tile.
  const RayHit c0 = hitAt(tile, s.left - 0.5, s.top - 0.5);
  if (!(c0.id == hitAt(tile, s.right - 0.5, s.top - 0.5).id && c0.id == hitAt(tile, s.left - 0.5, s.bottom - 0.5).id &&
        c0.id == hitAt(tile, s.right - 0.5, s.bottom - 0.5).id))
    return false;
  const int W = width_;
  for (int v = s.v0; v < s.v1; ++v) {
    float* row = radiance + static_cast<std::size_t>(v) * W;
    if (!(c0.id & kSmooth))
      for (int u = s.u0; u < s.u1; ++u) row[u] += weight * c0.radiance;  // flat-shaded, untextured
  }
  if (c0.id & kSmooth) {
    // A bilinear texture: its coordinates at the pixel centres, interpolated from the tile's
    // corners (the projective map is affine to ~0.2 texel over a tile of a wall 3 m away).
    TexturedPatch p[4];
    for (int k = 0; k < 4; ++k) {
      double x = 0, y = 0;
      rayThrough(k & 1 ? s.right - 0.5 : s.left - 0.5, k & 2 ? s.bottom - 0.5 : s.top - 0.5, x, y);
      traceRoom(x, y, &p[k]);
    }
    const double iw = 1.0 / (s.right - s.left), ih = 1.0 / (s.bottom - s.top);
    for (int v = s.v0; v < s.v1; ++v) {
      float* row = radiance + static_cast<std::size_t>(v) * W;
      const double b = (v - s.top + 0.5) * ih;
      const double sl = (1 - b) * p[0].s + b * p[2].s, tl = (1 - b) * p[0].t + b * p[2].t;
      const double sr = (1 - b) * p[1].s + b * p[3].s, tr = (1 - b) * p[1].t + b * p[3].t;
      for (int u = s.u0; u < s.u1; ++u) {
        const double a = (u - s.left + 0.5) * iw;
        row[u] += weight * p[0].scale * p[0].texture->tiled((1 - a) * sl + a * sr, (1 - a) * tl + a * tr);
      }
    }
  }
  return true;
}

void Scene::castTilePixels(const Tile& tile, const TileSpan& s, const std::vector<std::pair<double, double>>& pattern,
                           float weight, float* radiance, std::vector<RayHit>& grid) const {
  const int W = width_;
  const float inv_n = 1.0f / static_cast<float>(pattern.size());
  // Hits at the pixel corners, each traced once for the four pixels that share it.
  const int cols = s.u1 - s.u0 + 1;
  for (int v = s.v0; v <= s.v1; ++v)
    for (int u = s.u0; u <= s.u1; ++u) grid[(v - s.v0) * cols + (u - s.u0)] = hitAt(tile, u - 0.5, v - 0.5);
  for (int v = s.v0; v < s.v1; ++v) {
    float* row = radiance + static_cast<std::size_t>(v) * W;
    const std::uint8_t* thin = thin_.data() + static_cast<std::size_t>(v) * W;
    const RayHit* a = &grid[(v - s.v0) * cols];
    const RayHit* b = a + cols;
    for (int u = s.u0; u < s.u1; ++u) {
      const int k = u - s.u0;
      const std::uint32_t id = a[k].id;
      float value;
      if (id == a[k + 1].id && id == b[k].id && id == b[k + 1].id && !thin[u]) {
        // No edge in the pixel (its footprint lies in one convex patch): shading is smooth across
        // it, so the mean of its corners is the box-filter value to second order.
        value = 0.25f * (a[k].radiance + a[k + 1].radiance + b[k].radiance + b[k + 1].radiance);
      } else if (const Primitive* on = onePrimitive(a[k].id, a[k + 1].id, b[k].id, b[k + 1].id); on && !thin[u]) {
        // An edge between patches of one primitive (a tag's modules, a box's faces): the primitive
        // is convex, so every sample in the pixel hits it, and no other one covers part of the
        // pixel without covering a corner (unless it is thin): its own surface, sample by sample.
        // On a tag whose modules under the pixel all have one colour, that colour.
        if (on->uniformModules(a[k].id, a[k + 1].id, b[k].id, b[k + 1].id)) {
          row[u] += weight * a[k].radiance;
          continue;
        }
        float sum = 0.0f;
        for (const auto& [ox, oy] : pattern) {
          double x = 0, y = 0;
          rayThrough(u + ox, v + oy, x, y);
          RayHit h;
          sum += on->hitAlong(x, y, h) ? h.radiance : trace(tile, x, y).radiance;  // a grazing miss: trace it
        }
        value = sum * inv_n;
      } else {
        float sum = 0.0f;
        for (const auto& [ox, oy] : pattern) sum += hitAt(tile, u + ox, v + oy).radiance;
        value = sum * inv_n;
      }
      row[u] += weight * value;
    }
  }
}

void Scene::cast(const std::vector<std::pair<double, double>>& pattern, float weight, float* radiance,
                 const PixelWindow& window, const TileSelection& only) const {
  const int W = width_, H = height_;
  // Only the tiles the window meets, and in them only its pixels: every decision below is taken per
  // tile or per pixel from the geometry alone, so a pixel gets the same value whatever the window.
  const PixelWindow win = window.within(W, H);
  const int wl = win.left, wt = win.top, wr = win.right, wb = win.bottom;
  std::vector<RayHit> grid((kTile + 1) * (kTile + 1));
  for (int tv = wt / kTile; tv * kTile < wb; ++tv)
    for (int tu = wl / kTile; tu * kTile < wr; ++tu) {
      TileSpan s;
      s.left = tu * kTile, s.top = tv * kTile, s.right = std::min(W, s.left + kTile),
      s.bottom = std::min(H, s.top + kTile);
      // This tile's pixels in the window.
      s.u0 = std::max(s.left, wl), s.u1 = std::min(s.right, wr), s.v0 = std::max(s.top, wt),
      s.v1 = std::min(s.bottom, wb);
      if (only.counts && (*only.counts)[static_cast<std::size_t>(tv * tiles_u_ + tu)] != only.value) continue;
      const Tile& tile = tiles_[tv * tiles_u_ + tu];
      if (tile.empty() && !panel_tiles_[tv * tiles_u_ + tu] && castRoomTile(tile, s, weight, radiance)) continue;
      castTilePixels(tile, s, pattern, weight, radiance, grid);
    }
}

}  // namespace platoon
