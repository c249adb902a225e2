#pragma once
// What a follower's camera sees: 8-bit grey images at the camera resolution, ViSP pixel convention
// (the centre of the top-left pixel is (0, 0)), through the camera's own model (with its lens
// distortion when it has one: each pixel shows the ray vpPixelMeterConversion gives for it).
//
// Per frame: the scene (scene.hpp) is ray cast into linear radiance; a pixel whose four corners hit
// the same surface patch (same primitive, same texel of a piecewise-constant texture) holds no edge
// and gets the mean of its corners (a tag's modules: also where all the modules under it have one
// colour); any other pixel is the mean of s^2 samples spread over it (a box filter, rank-1 lattice
// pattern), so a rendered edge sits where the geometry puts it, to about 1/(2 s^2) of a pixel.
// Motion blur: the exposure is integrated over sub-frames, the camera and the vehicles moving on the
// arcs of their current commands. Each 16 px tile takes as many as keep the image of every point it
// may show within one pixel from one sub-frame to the next: the vehicles whose image sweeps it, the
// floor at its corners, the room's turn with the camera (each sub-frame is box-filtered over its
// pixels, so copies a pixel apart add up to the continuous smear). A tile's count depends on the
// tile alone, so a window reads what the whole frame holds there. Then optical blur and the camera
// response.

#include <visp3/core/vpImage.h>

#include <vector>

#include "platoon/camera/camera_model.hpp"
#include "platoon/camera/mounting.hpp"
#include "platoon/core/types.hpp"
#include "platoon/render/scene.hpp"
#include "platoon/render/sensor_response.hpp"

namespace platoon {

/// The camera's view widened by this share on each side (viewBounds): what a frame looks at. A
/// vehicle wholly outside it may be left out of `ahead` (culled) without changing the frame's
/// motion-blur sub-frames, which only count points inside it.
constexpr double kViewWidening = 0.05;

/// Sub-frames of motion blur a tile integrates at most.
constexpr int kMaxSubframes = 64;

/// A vehicle at the frame's time: where it is and how it moves during the exposure.
struct VehicleState {
  Pose2 pose;
  Command command;  ///< (v, omega) it applies now
  int tag_id{0};    ///< its AprilTag id (vehicle index)
};

/// The frames of one camera (its own noise stream).
class SceneRenderer {
 public:
  /// @throws ConfigError if a texture of the scene cannot be read.
  SceneRenderer(const CameraModel& camera, const RenderOptions& options, const CameraMount& mount = {},
                const MarkerSpec& marker = {});
  /// A new frame of the camera on `self`, with the vehicles ahead (their bodies and `marker`s); the
  /// exposure is centred on the current time.
  void render(vpImage<unsigned char>& I, const VehicleState& self, const std::vector<VehicleState>& ahead) {
    beginFrame();
    renderWindow(I, self, ahead, {});
  }
  /// Starts a new frame (draws its sensor noise) for renderWindow().
  void beginFrame() { response_.beginFrame(); }
  /// ROI readout: the pixels of `window` (empty: all) of the current frame, each as render() gives
  /// it; the rest of I is left as it was. Optical blur needs every pixel's neighbours, so with
  /// blur_sigma > 0 the whole frame is rendered.
  void renderWindow(vpImage<unsigned char>& I, const VehicleState& self, const std::vector<VehicleState>& ahead,
                    const PixelWindow& window);
  /// Markers given in the camera frame, the camera on its mount at the world origin facing world x,
  /// nothing moving.
  void render(vpImage<unsigned char>& I, const std::vector<MarkerInView>& markers);

  const RenderOptions& options() const { return opt_; }
  const SensorResponse& response() const { return response_; }
  /// Sub-frames the last render integrated, in its tiles of most motion.
  int lastSubframes() const { return last_subframes_; }

 private:
  /// Sub-frames of each tile (Scene::kTile, row-major) that `window` meets, 0 for the others.
  std::vector<std::uint8_t> subframes(const VehicleState& self, const std::vector<VehicleState>& ahead,
                                      const PixelWindow& window) const;
  void finish(vpImage<unsigned char>& I, const PixelWindow& window);

  CameraModel camera_;
  ViewBounds view_;  // widened by kViewWidening
  RenderOptions opt_;
  CameraMount mount_;
  MarkerSpec marker_;
  SceneTextures textures_;
  SensorResponse response_;
  std::vector<std::pair<double, double>> pattern_;
  std::vector<float> radiance_;
  std::vector<vpColVector> hull_;  // vehicleHull of the bodies and marker
  int last_subframes_{1};
};

}  // namespace platoon
