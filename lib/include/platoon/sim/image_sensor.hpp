#pragma once
// The camera in the loop: for follower i, render what its camera sees (its predecessor's marker and
// those of the vehicles further ahead, which may appear too), run its own tracker on the frame, and
// report the tracker's (d, beta). Each follower has its own renderer (own noise seed) and tracker
// (own tracking window); an AprilTag tracker looks for its predecessor's id (vehicle index i - 1).
//
// Speed, without changing a single measurement:
//   - ROI readout: while a tracker follows its marker, only its window is rendered; the whole frame
//     only when it acquires (the tracker reads nothing outside its window, and every rendered
//     pixel has the value it has in the whole frame). A frame hook always gets whole frames.
//   - Culling: a vehicle wholly outside the camera's view, or behind the room's walls, is not drawn.
//   - The followers of one step are rendered and tracked concurrently (each camera owns its
//     renderer, tracker and frame), so any thread count gives the same results.

#include <functional>
#include <memory>

#include "platoon/core/thread_pool.hpp"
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
  bool roi_readout{true};  ///< render only the tracking window while tracking (same measurements)
  unsigned threads{1};     ///< threads rendering and tracking the followers (0: the cores available)
};

class ImageSensor final : public Sensor {
 public:
  /// What the hook gets with every rendered frame.
  struct FrameInfo {
    std::size_t follower{0};    ///< i
    std::size_t frame{0};       ///< index of this camera's frame, from 0
    double t{0.0};              ///< [s]
    RangeBearing truth;         ///< true (d, beta) of the predecessor
    bool fully_in_view{false};  ///< the predecessor's marker is wholly on the image and within range
    MarkerMeasurement measured;
  };
  /// Called from the simulation's thread, follower by follower, with whole frames.
  using FrameHook = std::function<void(const FrameInfo&, const vpImage<unsigned char>&)>;

  ImageSensor(const ImageSensorConfig& config, std::size_t followers);
  /// Renders and tracks follower `follower`'s frame at t (the frame hook sees both).
  Measurement measure(const std::vector<Pose2>& poses, const std::vector<Command>& commands, std::size_t follower,
                      double t) override;
  /// Every follower's measure(), concurrently on config.threads threads.
  void measureAll(const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                  const std::vector<RangeBearing>& truth, double t, std::vector<Measurement>& out) override;
  /// Only renders it, whole: what follower `follower`'s camera sees (valid until the next call for
  /// that follower), for a tracker that runs elsewhere (the ROS simulator node). Same arguments as
  /// measure().
  const vpImage<unsigned char>& render(const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                                       std::size_t follower);
  /// What follower `follower`'s camera read out at its last frame, as it is (a run video draws it).
  /// With ROI readout only `read` holds that frame's pixels; the rest of `image` is from the
  /// camera's last whole frame. Valid until the next measure for that follower.
  struct LastFrame {
    const vpImage<unsigned char>& image;
    PixelWindow read;  ///< empty: the whole frame
    const MarkerMeasurement& measured;
  };
  LastFrame lastFrame(std::size_t follower) const;

  std::string name() const override { return "image"; }

  void setFrameHook(FrameHook hook) { hook_ = std::move(hook); }
  /// Every frame's costs so far, camera after camera.
  SensorTiming timing() const;
  const ImageSensorConfig& config() const { return config_; }
  /// Pixels rendered per frame so far, on average (ROI readout makes it smaller than the image).
  double meanPixelsRendered() const;
  /// Vehicles drawn per frame so far, on average (culling leaves out those a camera cannot see).
  double meanVehiclesDrawn() const;

 private:
  struct Camera {
    std::unique_ptr<SceneRenderer> renderer;
    std::unique_ptr<MarkerTracker> tracker;
    vpImage<unsigned char> frame;
    PixelWindow read;                 // the pixels of the last frame (empty: all)
    MarkerMeasurement measured;       // the last frame's
    std::vector<VehicleState> ahead;  // what it may see, this frame
    std::size_t frames{0};
    double pixels{0.0};    // rendered so far
    double vehicles{0.0};  // drawn so far
    SensorTiming timing;
  };
  /// What a camera may see: a sphere around everything drawn of a vehicle (centre `z` above its
  /// reference point, `radius` [m]), and the view's extremes in normalized coordinates.
  struct Culling {
    double z{0}, radius{0};
    ViewBounds view;
  };
  /// The vehicles ahead of follower `follower` that its camera may see.
  void cull(const std::vector<Pose2>& poses, const std::vector<Command>& commands, std::size_t follower);
  /// Renders `window` (empty: all) of the camera's current frame.
  void renderWindow(Camera& cam, const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                    std::size_t follower, const PixelWindow& window);
  /// Render and track, without the hook.
  MarkerMeasurement see(const std::vector<Pose2>& poses, const std::vector<Command>& commands, std::size_t follower);

  ImageSensorConfig config_;
  Culling culling_;
  std::vector<Camera> cameras_;  // [i - 1] for follower i
  ThreadPool pool_;
  FrameHook hook_;
};

}  // namespace platoon
