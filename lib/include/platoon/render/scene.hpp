#pragma once
// The world a follower's camera looks at, and the nearest surface along a ray through it.
//
// Frames (ViSP names): w world (x, y on the floor, z up, floor at z = 0 = the height of every
// vehicle's reference point), b a vehicle's body (x forward, y left, z up), c the camera (x right,
// y down, z along the optical axis), o a marker. A ray through the camera centre has direction
// (x, y, 1) in c (normalized image coordinates), so its parameter t is the depth z of what it hits.
//
// The room scene holds, nearest first along each ray:
//   - the vehicles ahead of the camera: a dark box body on four wheels, the sphere on a mast above it
//     or the AprilTag plate on its rear face;
//   - a floor fixed to the world (uniform, checker, or a tiled image);
//   - four walls and a ceiling: a backdrop at walls.distance_m from the camera along world x and y
//     that travels with the camera (it does not turn with it), so a long run never leaves the room.
//     Every wall carries a bright door panel and a textured "painting".
// Every surface is Lambertian under an ambient term plus directional lights given in the world frame.
// The void scene holds the markers only, in front of a uniform unlit background.

#include <visp3/core/vpHomogeneousMatrix.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "platoon/camera/camera_model.hpp"
#include "platoon/camera/mounting.hpp"
#include "platoon/render/render_options.hpp"
#include "platoon/render/textures.hpp"

namespace platoon {

/// A vehicle ahead of the camera, in the world.
struct VehicleInWorld {
  Pose2 pose;     ///< its reference point
  int tag_id{0};  ///< id of its AprilTag (its vehicle index)
};

/// A marker given directly in the camera frame (no carrier, no body).
struct MarkerInView {
  vpHomogeneousMatrix cMo;  ///< marker pose in the camera frame
  MarkerSpec spec;          ///< its type and size
  int tag_id{0};            ///< AprilTag id (the carrier's vehicle index)
};

/// What a ray hits: which surface patch (two rays with the same id hit the same primitive and, for
/// piecewise-constant textures, the same texel) and its radiance.
struct RayHit {
  std::uint32_t id{0};
  float radiance{0.0f};
};

/// The tiles Scene::cast draws: those whose entry in `counts` (one per tile, row-major) is `value`;
/// all of them when `counts` is null.
struct TileSelection {
  const std::vector<std::uint8_t>* counts{nullptr};
  int value{0};
};

/// The textures a scene needs, loaded once per renderer.
class SceneTextures {
 public:
  /// Loads every texture `spec` names. @throws ConfigError naming the key (render.floor.texture, ...).
  explicit SceneTextures(const SceneSpec& spec);
  std::shared_ptr<const GreyTexture> floor, walls, door, painting;  ///< null: uniform
  /// The bitmap of tag `id` (one texel per module), made on first use.
  const AprilTagBitmap& tag(TagFamily family, int id) const;

 private:
  mutable std::map<std::pair<TagFamily, int>, AprilTagBitmap> tags_;  // a node map: references stay valid
};

/// One instant of the world seen from one camera: the primitives in the camera frame, binned by
/// their pixel boxes in tiles of kTile x kTile pixels. It copies the spec and the camera, and refers
/// to the textures (large, shared by every frame), which must outlive it: a temporary is refused.
class Scene {
 public:
  static constexpr int kTile = 16;
  /// Tiles across `pixels` pixels (the last one may be partial).
  static constexpr int tilesOver(int pixels) { return (pixels + kTile - 1) / kTile; }
  struct Primitive;
  using Tile = std::vector<std::uint16_t>;  // indices of the primitives that may cover it, nearest first

  /// @param wMc      camera pose in the world
  /// @param vehicles the vehicles ahead (their bodies and markers are drawn)
  /// @param markers  extra markers in the camera frame
  Scene(const SceneSpec& spec, const SceneTextures& textures, const CameraModel& camera, const MarkerSpec& marker,
        const vpHomogeneousMatrix& wMc, const std::vector<VehicleInWorld>& vehicles,
        const std::vector<MarkerInView>& markers);
  Scene(const SceneSpec&, SceneTextures&&, const CameraModel&, const MarkerSpec&, const vpHomogeneousMatrix&,
        const std::vector<VehicleInWorld>&, const std::vector<MarkerInView>&) = delete;
  ~Scene();

  /// Adds `weight` x the box-filtered radiance of every pixel to `radiance` (row-major): a pixel
  /// whose four corners hit the same surface patch (or modules of a tag that, with every module
  /// between them, have one colour) gets the mean of its corners, any other pixel
  /// (an edge, or a primitive too thin for the corner test) the mean of its `pattern` samples
  /// (offsets from its centre [px]). A tile that only the room covers, with its four corners on the
  /// same convex patch, holds no edge at all: it is filled (flat shading) or sampled at pixel
  /// centres (smooth texture) without the corner test. Only the pixels of `window` (empty: all) are
  /// cast, each to the value it has in the whole frame; and of those, only the tiles `only` selects.
  void cast(const std::vector<std::pair<double, double>>& pattern, float weight, float* radiance,
            const PixelWindow& window = {}, const TileSelection& only = {}) const;

 private:
  const Tile& tileAt(int u, int v) const { return tiles_[(v / kTile) * tiles_u_ + u / kTile]; }
  bool thinAt(int u, int v) const { return thin_[static_cast<std::size_t>(v) * width_ + u] != 0; }
  RayHit trace(const Tile& tile, double x, double y) const;  // ray (x, y, 1)
  /// The primitive that four hits share (patches of one primitive), or null.
  const Primitive* onePrimitive(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const;
  /// Where a ray meets a textured surface: texel coordinates and the radiance per unit texture value.
  struct TexturedPatch {
    const GreyTexture* texture{nullptr};
    double s{0}, t{0};
    float scale{0};
    float radiance() const { return scale * texture->tiled(s, t); }
  };
  RayHit traceRoom(double x, double y, TexturedPatch* patch = nullptr) const;
  /// A tile [left, right) x [top, bottom) [px] and its pixels [u0, u1) x [v0, v1) in the cast window.
  struct TileSpan {
    int left{0}, top{0}, right{0}, bottom{0}, u0{0}, u1{0}, v0{0}, v1{0};
  };
  void rayThrough(double u, double v, double& x, double& y) const;  // normalized ray through pixel (u, v)
  RayHit hitAt(const Tile& tile, double u, double v) const;         // what the ray through pixel (u, v) hits
  /// cast() of a tile only the room covers, when its four corners see one convex patch (no edge in
  /// it); false, and nothing added, otherwise.
  bool castRoomTile(const Tile& tile, const TileSpan& span, float weight, float* radiance) const;
  /// cast() of a tile pixel by pixel: the corner test, then the samples of the pixels it fails for;
  /// `grid` holds (kTile + 1)^2 hits.
  void castTilePixels(const Tile& tile, const TileSpan& span, const std::vector<std::pair<double, double>>& pattern,
                      float weight, float* radiance, std::vector<RayHit>& grid) const;
  void bin();
  void markPanelCorners();

  SceneSpec spec_;
  const SceneTextures& tex_;
  CameraModel camera_;
  bool distorted_{false};
  std::vector<Primitive> prims_;
  std::vector<Tile> tiles_;
  std::vector<std::uint8_t> thin_;
  int tiles_u_{0}, width_{0}, height_{0};
  // Room, in the world frame: camera centre, camera axes, irradiance of each face.
  double cw_[3]{}, wRc_[9]{};
  float e_floor_{0}, e_wall_[4]{}, e_ceiling_{0}, background_{0};
  double inv_square_{0}, inv_floor_tile_{0}, inv_wall_tile_{0};
  double u0_{0}, v0_{0}, inv_px_{0}, inv_py_{0};
  std::vector<std::uint8_t> panel_tiles_;
};

}  // namespace platoon
