#pragma once
// What a follower's camera sees: 8-bit grey images at the camera resolution, ViSP pixel convention
// (the centre of the top-left pixel is (0, 0)); no lens distortion. Every pixel is the mean of s^2
// samples spread over it (a box filter, rank-1 lattice pattern), so edges are anti-aliased and a
// rendered edge sits where the geometry puts it, to about 1/(2 s^2) of a pixel.

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "platoon/camera/camera_model.hpp"
#include "platoon/camera/mounting.hpp"

namespace platoon {

/// Look of the scene and the sensor.
struct RenderOptions {
  int supersampling{3};          ///< s: s^2 samples per pixel, >= 1 (3: edges to ~0.06 px)
  double background{60.0};       ///< background grey level [0, 255]
  bool ground{false};            ///< draw a checkered floor below the horizon (needs camera height > 0)
  double ground_square_m{0.5};   ///< floor checker size [m]
  double camera_height_m{0.0};   ///< height of the camera above the floor [m] (for the floor)
  double noise_sigma{2.0};       ///< Gaussian sensor noise [grey levels], 0 = none
  double blur_sigma{0.0};        ///< Gaussian blur [px], 0 = none
  double sphere_albedo{0.95};    ///< sphere reflectance: 255 * albedo at full light
  double ambient{0.5};           ///< ambient fraction of the sphere's lighting [0, 1]
  double light_x{-0.3}, light_y{-0.6}, light_z{-1.0};  ///< direction towards the light, camera frame
  unsigned long long seed{1};    ///< noise seed
};

/// One marker in the camera frame.
struct MarkerInView {
  vpHomogeneousMatrix cMo;  ///< marker pose in the camera frame
  MarkerSpec spec;          ///< its type and size
  int tag_id{0};            ///< AprilTag id (the carrier's vehicle index)
};

/// Draws a sphere of radius R [m] centred at (X, Y, Z) in the camera frame over `I`, blending its
/// anti-aliased edge with what is already there. Exact per-sample ray-sphere intersection.
void renderSphere(vpImage<unsigned char>& I, const vpCameraParameters& cam, double X, double Y, double Z, double R,
                  const RenderOptions& opt);

/// An AprilTag bitmap from the system AprilTag library, with its white border.
struct AprilTagBitmap {
  vpImage<unsigned char> texture;  ///< pixels_per_module texels per module, 0 = black, 255 = white
  int total_width{0};              ///< modules across the whole bitmap (10 for 36h11)
  int width_at_border{0};          ///< modules across the black square, the "tag size" (8 for 36h11)
  /// Side of the whole bitmap for a given tag size (black-square edge) [m].
  double plateSize(double tag_size_m) const { return tag_size_m * total_width / width_at_border; }
};

/// The bitmap of `id` in `family` ("36h11", "25h9", "16h5", "standard41h12").
/// @throws ConfigError for an unknown family or an id outside it.
AprilTagBitmap aprilTagTexture(const std::string& family, int id, int pixels_per_module = 8);

/// Side of the whole bitmap (white border included) over the black square's, for `family`
/// (1.25 for 36h11). Cached. @throws ConfigError for an unknown family.
double aprilTagPlateRatio(const std::string& family);

/// Draws a planar texture: a square of side `size_m` centred on the o frame origin in its x-y plane,
/// texel (0, 0) at o (-size/2, -size/2), seen from the side its o z points away from. Exact
/// per-sample ray-plane intersection, supersampled like the sphere. (vpImageSimulator was measured
/// and not used: it drops the last row and column of its region and maps a W-texel texture onto
/// W - 1 texel widths, which shifts edges by up to 0.1 px even at 8x supersampling.)
void renderTexturedSquare(vpImage<unsigned char>& I, const vpCameraParameters& cam, const vpHomogeneousMatrix& cMo,
                          double size_m, const vpImage<unsigned char>& texture, const RenderOptions& opt);

/// The same for a rectangle width_m x height_m (texture columns along o x, rows along o y).
void renderTexturedRect(vpImage<unsigned char>& I, const vpCameraParameters& cam, const vpHomogeneousMatrix& cMo,
                        double width_m, double height_m, const vpImage<unsigned char>& texture, const RenderOptions& opt);

/// The whole frame of one camera: background (and floor), markers far to near, noise, blur.
class SceneRenderer {
 public:
  SceneRenderer(const CameraModel& camera, const RenderOptions& options);
  void render(vpImage<unsigned char>& I, std::vector<MarkerInView> markers);
  const RenderOptions& options() const { return opt_; }

 private:
  const AprilTagBitmap& tagBitmap(const std::string& family, int id);
  void addNoise(vpImage<unsigned char>& I);

  CameraModel camera_;
  RenderOptions opt_;
  vpImage<unsigned char> background_;
  std::vector<std::pair<std::pair<std::string, int>, AprilTagBitmap>> textures_;
  std::shared_ptr<const std::vector<std::int16_t>> noise_;  // N(0, sigma) samples, rounded; shared, read
                                                            // from this camera's own random offset per frame
  std::mt19937_64 rng_;
};

}  // namespace platoon
