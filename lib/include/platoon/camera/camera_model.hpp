#pragma once
// A follower's camera: ViSP intrinsics (vpCameraParameters, ViSP pixel convention: the centre of the
// top-left pixel is (0, 0)), the image size, and the range up to which the marker is detectable.

#include <visp3/core/vpCameraParameters.h>

#include <string>

namespace platoon {

constexpr unsigned kMaxImageSide = 32768;  ///< widest and tallest image a camera file may declare [px]

struct CameraModel {
  vpCameraParameters cam;    ///< intrinsics (with or without distortion)
  unsigned int width{640};   ///< [px]
  unsigned int height{480};  ///< [px]
  double range_m{2.0};       ///< detection range D [m]

  /// Horizontal angle of view [rad], from the image borders (u = -0.5 and u = width - 0.5).
  double horizontalAov() const;
  /// Pixel (u, v) lies on the image: -0.5 <= u < width - 0.5, same for v.
  bool inImage(double u, double v) const;
  /// A camera-frame point [m] is in front, projects onto the image, and is within range
  /// (planar range hypot(X, Z), as the paper's d).
  bool sees(double X, double Y, double Z) const;
};

/// What a camera can see, in normalized coordinates (x / z, y / z in the camera frame): the extremes
/// over its image border, through its lens distortion if any.
struct ViewBounds {
  double x_min{0}, x_max{0}, y_min{0}, y_max{0};
  /// A point of the camera frame lies wholly outside the view pyramid, by more than `margin` [m].
  bool excludes(double X, double Y, double Z, double margin) const;
};
/// The camera's view bounds, widened by `widen` of their extent on each side.
ViewBounds viewBounds(const CameraModel& camera, double widen);

/// The default camera: 640x480, 90 deg horizontal AoV, px = py = 320, u0 = 320, v0 = 240, 2 m
/// (identical to calib/camera-90deg.xml).
CameraModel defaultCamera();

/// The camera to read from a ViSP camera XML file: `name` when given (it must be in the file), else
/// the file's only camera, whatever its name (ViSP's own default is "Camera").
/// @throws ConfigError "file: ...: reason" listing the names found, if `name` is not in the file or
/// is empty while the file holds several cameras; or if the file cannot be read or holds none.
std::string selectCameraInXml(const std::string& path, const std::string& name);

/// Whether camera `name` (as selectCameraInXml returns it) has a perspectiveProjWithDistortion model
/// in the file. @throws ConfigError if the file cannot be opened.
bool xmlCameraHasDistortionModel(const std::string& path, const std::string& name);

/// Loads camera `name` (chosen as selectCameraInXml does) from a ViSP camera XML file
/// (vpXmlParserCamera). ViSP's own console output is suppressed. @throws ConfigError
/// "file: camera 'name': reason" if the file, the camera or the model is missing or unreadable, or
/// the image size is not given or larger than kMaxImageSide. `chosen_name`, when given, receives the selected camera's
/// name as soon as it is known (before the model is parsed), so a caller need not select it again.
CameraModel loadCameraXml(const std::string& path, const std::string& name, bool with_distortion = false,
                          double range_m = 2.0, std::string* chosen_name = nullptr);

}  // namespace platoon
