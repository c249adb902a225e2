#pragma once
// The camera in the loop: for follower i, render what its camera sees (its predecessor's marker and
// those of the vehicles further ahead, which may appear too), run its own tracker on the frame, and
// report the tracker's (d, beta). Each follower has its own renderer (own noise seed) and tracker
// (own tracking window); an AprilTag tracker looks for its predecessor's id (vehicle index i - 1).

#include <functional>
#include <memory>

#include "platoon/perception/marker_tracker.hpp"
#include "platoon/render/renderer.hpp"
#include "platoon/sim/sensor.hpp"

namespace platoon {

struct ImageSensorConfig {
  CameraModel camera;
  CameraMount mount;
  MarkerSpec marker;
  RenderOptions render;
  TrackerOptions tracker;
};

class ImageSensor final : public Sensor {
 public:
  /// What the hook gets with every rendered frame.
  struct FrameInfo {
    std::size_t follower{0};   ///< i
    std::size_t frame{0};      ///< index of this camera's frame, from 0
    double t{0.0};             ///< [s]
    RangeBearing truth;        ///< true (d, beta) of the predecessor
    bool fully_in_view{false}; ///< the predecessor's marker is wholly on the image and within range
    MarkerMeasurement measured;
  };
  using FrameHook = std::function<void(const FrameInfo&, const vpImage<unsigned char>&)>;

  ImageSensor(const ImageSensorConfig& config, std::size_t followers);
  /// Renders and tracks follower `follower`'s frame at t (the frame hook sees both).
  Measurement measure(const std::vector<Pose2>& poses, const std::vector<Command>& commands, std::size_t follower,
                      double t) override;
  /// Only renders it: what follower `follower`'s camera sees at t (valid until the next call), for a
  /// tracker that runs elsewhere (the ROS simulator node). Same arguments as measure().
  const vpImage<unsigned char>& render(const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                                       std::size_t follower);
  std::string name() const override { return "image"; }

  void setFrameHook(FrameHook hook) { hook_ = std::move(hook); }
  const SensorTiming& timing() const { return timing_; }
  const ImageSensorConfig& config() const { return config_; }

 private:
  struct Camera {
    std::unique_ptr<SceneRenderer> renderer;
    std::unique_ptr<MarkerTracker> tracker;
    std::size_t frames{0};
  };
  ImageSensorConfig config_;
  std::vector<Camera> cameras_;  // [i - 1] for follower i
  vpImage<unsigned char> frame_;
  SensorTiming timing_;
  FrameHook hook_;
};

}  // namespace platoon
