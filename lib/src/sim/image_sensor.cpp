#include "platoon/sim/image_sensor.hpp"

#include <visp3/core/vpPixelMeterConversion.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "platoon/kinematics/unicycle.hpp"
#include "platoon/render/marker_visibility.hpp"

namespace platoon {

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

Measurement measurementOf(const MarkerMeasurement& m) {
  return m.valid() ? Measurement{true, m.range, m.bearing} : Measurement{};
}
}  // namespace

ImageSensor::ImageSensor(const ImageSensorConfig& config, std::size_t followers)
    : config_(config), cameras_(followers), pool_(config.threads) {
  // The bounding sphere: the body box with its wheels, the mast and the marker (a tag plate's
  // half-diagonal), 5 cm wider for the motion during an exposure. What lies wholly outside the
  // renderer's widened view or beyond its walls changes nothing in a frame, motion blur included.
  const BodySpec& body = config.render.scene.bodies;
  const MarkerSpec& marker = config.marker;
  const double e = marker.type == MarkerType::sphere ? marker.sphere_radius_m
                                                     : 0.75 * marker.tag_size_m * aprilTagPlateRatio(marker.tag_family);
  culling_.z = 0.5 * std::max(body.clearance_m + body.height_m, marker.height_m + e);
  const double dx = std::max(0.5 * body.length_m, std::abs(marker.forward_m) + e);
  const double dy = std::max(0.5 * body.width_m + body.wheel_width_m, e);
  culling_.radius = std::sqrt(dx * dx + dy * dy + culling_.z * culling_.z) + 0.05;
  culling_.view = viewBounds(config.camera, kViewWidening);
  // The cameras on the pool: an AprilTag tracker's detector builds its code tables (some 60 ms).
  pool_.run(followers, [&](std::size_t k) {
    const std::size_t i = k + 1;
    RenderOptions r = config.render;
    r.seed = config.render.seed + 7919 * i;  // independent noise per camera
    TrackerOptions t = config.tracker;
    t.tag_id = static_cast<int>(i - 1);
    t.response = r.response.curve.spec();  // the simulated camera's response is known
    Camera& c = cameras_[i - 1];
    c.renderer = std::make_unique<SceneRenderer>(config.camera, r, config.mount, config.marker);
    c.tracker = makeTracker(config.camera, config.mount, config.marker, t);
    c.frame.resize(config.camera.height, config.camera.width, 0);
  });
}

void ImageSensor::cull(const std::vector<Pose2>& poses, const std::vector<Command>& commands, std::size_t follower) {
  Camera& cam = cameras_[follower - 1];
  cam.ahead.clear();
  const SceneSpec& scene = config_.render.scene;
  const Culling& c = culling_;
  const vpHomogeneousMatrix wMc = wMb(poses[follower]) * bMc(config_.mount);
  const vpHomogeneousMatrix cMw = wMc.inverse();
  for (std::size_t k = 0; k < follower; ++k) {
    const Pose2& p = poses[k];
    // Wholly behind one of the room's walls, which stand distance_m from the camera along world x and y.
    if (scene.type == SceneType::room && (std::abs(p.x - wMc[0][3]) - c.radius > scene.walls.distance_m ||
                                          std::abs(p.y - wMc[1][3]) - c.radius > scene.walls.distance_m))
      continue;
    // Wholly outside the view pyramid.
    const double X = cMw[0][0] * p.x + cMw[0][1] * p.y + cMw[0][2] * c.z + cMw[0][3];
    const double Y = cMw[1][0] * p.x + cMw[1][1] * p.y + cMw[1][2] * c.z + cMw[1][3];
    const double Z = cMw[2][0] * p.x + cMw[2][1] * p.y + cMw[2][2] * c.z + cMw[2][3];
    if (c.view.excludes(X, Y, Z, c.radius)) continue;
    cam.ahead.push_back(VehicleState{p, commands[k], static_cast<int>(k)});
  }
  cam.vehicles += static_cast<double>(cam.ahead.size());
}

void ImageSensor::renderWindow(Camera& cam, const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                               std::size_t follower, const PixelWindow& window) {
  cam.renderer->renderWindow(cam.frame, VehicleState{poses[follower], commands[follower], static_cast<int>(follower)},
                             cam.ahead, window);
  const bool whole = window.empty() || config_.render.blur_sigma > 0.0;  // optical blur: whole frames
  cam.pixels +=
      static_cast<double>(whole ? static_cast<long>(config_.camera.width) * config_.camera.height : window.area());
}

const vpImage<unsigned char>& ImageSensor::render(const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                                                  std::size_t follower) {
  Camera& cam = cameras_[follower - 1];
  const auto t0 = std::chrono::steady_clock::now();
  cull(poses, commands, follower);
  cam.renderer->beginFrame();
  renderWindow(cam, poses, commands, follower, {});
  cam.timing.render_ms.push_back(msSince(t0));
  ++cam.frames;
  return cam.frame;
}

MarkerMeasurement ImageSensor::see(const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                                   std::size_t follower) {
  Camera& cam = cameras_[follower - 1];
  double render_ms = 0.0, track_ms = 0.0;
  auto t0 = std::chrono::steady_clock::now();
  cull(poses, commands, follower);
  cam.renderer->beginFrame();
  // ROI readout while tracking: the window first, the whole frame only if the marker is not there.
  const PixelWindow window = config_.roi_readout && !hook_ ? cam.tracker->window() : PixelWindow{};
  std::optional<MarkerMeasurement> m;
  bool read_window_only = false;
  if (!window.empty()) {
    renderWindow(cam, poses, commands, follower, window);
    render_ms += msSince(t0);
    t0 = std::chrono::steady_clock::now();
    m = cam.tracker->trackWindow(cam.frame);
    read_window_only = m.has_value();
    track_ms += msSince(t0);
    t0 = std::chrono::steady_clock::now();
  }
  if (!m) {
    renderWindow(cam, poses, commands, follower, {});
    render_ms += msSince(t0);
    t0 = std::chrono::steady_clock::now();
    m = window.empty() ? cam.tracker->track(cam.frame) : cam.tracker->acquire(cam.frame);
    track_ms += msSince(t0);
  }
  cam.timing.render_ms.push_back(render_ms);
  cam.timing.track_ms.push_back(track_ms);
  ++cam.frames;
  cam.read = read_window_only && config_.render.blur_sigma <= 0.0 ? window : PixelWindow{};  // blur: whole frames
  cam.measured = *m;
  return *m;
}

Measurement ImageSensor::measure(const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                                 std::size_t follower, double t) {
  const MarkerMeasurement m = see(poses, commands, follower);
  if (hook_) {
    const Camera& cam = cameras_[follower - 1];
    const vpHomogeneousMatrix cMo = markerInCamera(poses[follower], poses[follower - 1], config_.mount, config_.marker);
    hook_(FrameInfo{follower, cam.frames - 1, t, rangeBearing(poses[follower], poses[follower - 1]),
                    markerFullyInView(config_.camera, cMo, config_.marker), m},
          cam.frame);
  }
  return measurementOf(m);
}

void ImageSensor::measureAll(const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                             const std::vector<RangeBearing>& truth, double t, std::vector<Measurement>& out) {
  out.resize(poses.size() - 1);
  if (hook_) {  // the hook runs on this thread, follower by follower
    Sensor::measureAll(poses, commands, truth, t, out);
    return;
  }
  pool_.run(out.size(), [&](std::size_t k) { out[k] = measurementOf(see(poses, commands, k + 1)); });
}

ImageSensor::LastFrame ImageSensor::lastFrame(std::size_t follower) const {
  const Camera& cam = cameras_.at(follower - 1);
  return LastFrame{cam.frame, cam.read, cam.measured};
}

SensorTiming ImageSensor::timing() const {
  SensorTiming all;
  for (const Camera& cam : cameras_) {
    all.render_ms.insert(all.render_ms.end(), cam.timing.render_ms.begin(), cam.timing.render_ms.end());
    all.track_ms.insert(all.track_ms.end(), cam.timing.track_ms.begin(), cam.timing.track_ms.end());
  }
  return all;
}

double ImageSensor::meanPixelsRendered() const {
  double pixels = 0.0, frames = 0.0;
  for (const Camera& cam : cameras_) pixels += cam.pixels, frames += static_cast<double>(cam.frames);
  return frames > 0.0 ? pixels / frames : 0.0;
}

double ImageSensor::meanVehiclesDrawn() const {
  double vehicles = 0.0, frames = 0.0;
  for (const Camera& cam : cameras_) vehicles += cam.vehicles, frames += static_cast<double>(cam.frames);
  return frames > 0.0 ? vehicles / frames : 0.0;
}

}  // namespace platoon
