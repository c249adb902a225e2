#pragma once
// The configuration of the renderer: what is in the scene (scene.hpp draws it) and how the sensor
// turns radiance into grey levels (sensor_response.hpp). Plain structs, for the scenario file and
// the renderer alike.

#include <string>
#include <vector>

#include "platoon/camera/camera_response.hpp"

namespace platoon {

enum class SceneType { room, grey_void };
enum class FloorPattern { uniform, checker, image };
const char* toString(SceneType type);
const char* toString(FloorPattern pattern);

/// A directional light: the direction towards the light (world frame, any length) and its
/// irradiance on a surface facing it, relative to the ambient scale.
struct Light {
  double x{0.0}, y{0.0}, z{1.0};
  double intensity{0.4};
};

struct FloorSpec {
  FloorPattern pattern{FloorPattern::checker};
  double square_m{0.25};  ///< checker square side [m]
  double albedo_a{0.30};  ///< reflectance of the checker square at the world origin, or of the uniform floor [0, 1]
  double albedo_b{0.55};  ///< reflectance of the other checker squares [0, 1]
  std::string texture;    ///< image file for `image`: its grey times albedo_a
  double tile_m{1.0};     ///< side of one texture tile on the floor [m]
};

struct WallSpec {
  double distance_m{3.0};  ///< from the camera to each wall, along world x and y [m]
  double height_m{2.5};    ///< ceiling height [m]
  double albedo{0.75};     ///< reflectance, times the texture's grey [0, 1]
  std::string texture;     ///< tiled image file, empty = uniform
  double tile_m{1.0};      ///< side of one texture tile on the wall [m]
};

/// A rectangle on every wall (a door, a painting), in front of the wall's own texture.
struct PanelSpec {
  bool enabled{true};
  double width_m{0.9}, height_m{2.0};
  double bottom_m{0.0};  ///< height of its lower edge above the floor [m]
  double offset_m{0.0};  ///< centre along the wall from the wall's centre [m] (world x or y)
  double albedo{0.95};   ///< reflectance, times the texture's grey [0, 1]
  std::string texture;   ///< image file stretched over the panel, empty = uniform
};

/// A small lab robot: a box body on four wheels, centred on the reference point.
struct BodySpec {
  bool enabled{true};
  double length_m{0.30}, width_m{0.24}, height_m{0.22};  ///< body box [m]
  double clearance_m{0.03};                              ///< floor to the body's underside [m]
  double albedo{0.12};
  double wheel_radius_m{0.045}, wheel_width_m{0.03};  ///< at x = +-(length / 2 - radius), outside the body
  double wheel_albedo{0.04};
  double mast_radius_m{0.006};  ///< sphere mast, from the body top to the sphere
  double mast_albedo{0.35};
};

struct SceneSpec {
  SceneType type{SceneType::room};
  double background{60.0};  ///< void: uniform background grey level (linear, 0..255 at exposure 1)
  FloorSpec floor;
  WallSpec walls;
  PanelSpec door;
  PanelSpec painting{true, 1.2, 0.8, 1.0, -1.4, 0.8, ""};
  BodySpec bodies;
  double ambient{0.5};  ///< irradiance every surface gets whatever its orientation
  std::vector<Light> lights{{-0.3, 0.2, 1.0, 0.45}, {-1.0, -0.5, 0.5, 0.3}};
  double sphere_albedo{0.95};
  double tag_black{0.05}, tag_white{0.9};  ///< reflectance of the printed tag's black and white modules
};

struct SensorResponseSpec {
  double exposure{1.0};     ///< gain on the radiance, > 0
  double vignetting{0.25};  ///< light lost at the image corners: falloff 1 - k (r / r_corner)^2, k in [0, 1)
  double noise_sigma{2.0};  ///< Gaussian noise [grey levels of the linear signal, 0..255], 0 = none
  CameraResponse curve{CameraResponse::srgb()};  ///< encoding curve (sRGB, as real cameras; or a gamma, or linear)
};

/// Look of the scene and the sensor.
struct RenderOptions {
  SceneSpec scene;              ///< what is in the world
  SensorResponseSpec response;  ///< exposure, vignetting, noise, encoding
  int supersampling{3};         ///< s: s^2 samples per edge pixel, >= 1 (3: edges to ~0.06 px)
  double blur_sigma{0.0};       ///< optical Gaussian blur [px] (on the linear image), 0 = none
  double exposure_s{0.003};     ///< integration time [s], 0 = an instant (no motion blur)
  unsigned long long seed{1};   ///< noise seed
};

/// The grey void seen through a linear, vignetting-free response: the markers alone on a uniform
/// background, as the unit tests and the void accuracy grid use it.
RenderOptions voidTestPattern();

}  // namespace platoon
