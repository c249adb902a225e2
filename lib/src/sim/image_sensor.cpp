#include "platoon/sim/image_sensor.hpp"

#include <chrono>

#include "platoon/kinematics/unicycle.hpp"
#include "platoon/sim/accuracy_grid.hpp"

namespace platoon {

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

ImageSensor::ImageSensor(const ImageSensorConfig& config, std::size_t followers) : config_(config) {
  for (std::size_t i = 1; i <= followers; ++i) {
    RenderOptions r = config.render;
    r.seed = config.render.seed + 7919 * i;  // independent noise per camera
    TrackerOptions t = config.tracker;
    t.tag_id = static_cast<int>(i - 1);
    t.response = r.response.curve.spec();  // the simulated camera's response is known
    Camera c;
    c.renderer = std::make_unique<SceneRenderer>(config.camera, r, config.mount, config.marker);
    c.tracker = makeTracker(config.camera, config.mount, config.marker, t);
    cameras_.push_back(std::move(c));
  }
}

const vpImage<unsigned char>& ImageSensor::render(const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                                                  std::size_t follower) {
  Camera& cam = cameras_[follower - 1];
  std::vector<VehicleState> ahead;
  for (std::size_t k = 0; k < follower; ++k) ahead.push_back(VehicleState{poses[k], commands[k], static_cast<int>(k)});
  const auto t0 = std::chrono::steady_clock::now();
  cam.renderer->render(frame_, VehicleState{poses[follower], commands[follower], static_cast<int>(follower)}, ahead);
  timing_.render_ms.push_back(msSince(t0));
  return frame_;
}

Measurement ImageSensor::measure(const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                                 std::size_t follower, double t) {
  Camera& cam = cameras_[follower - 1];
  render(poses, commands, follower);
  const auto t0 = std::chrono::steady_clock::now();
  const MarkerMeasurement m = cam.tracker->track(frame_);
  timing_.track_ms.push_back(msSince(t0));
  if (hook_) {
    const vpHomogeneousMatrix cMo = markerInCamera(poses[follower], poses[follower - 1], config_.mount, config_.marker);
    hook_(FrameInfo{follower, cam.frames, t, rangeBearing(poses[follower], poses[follower - 1]),
                    markerFullyInView(config_.camera, cMo, config_.marker), m},
          frame_);
  }
  ++cam.frames;
  if (!m.valid()) return Measurement{};
  return Measurement{true, m.range, m.bearing};
}

}  // namespace platoon
