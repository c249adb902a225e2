#pragma once
// Records what each follower's camera saw, as test footage for platoon-track:
//   DIR/camera.xml                     the camera (ViSP XML, both models)
//   DIR/marker.yaml                    the marker and mounts
//   DIR/follower-<i>/image-%06d.png    frames (or .jpg)
//   DIR/follower-<i>/ground_truth.csv  frame,t,range_m,bearing_rad,visible (visible = the marker is
//                                      wholly on the image and within range)

#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "platoon/io/formats/scenario.hpp"
#include "platoon/sim/image_sensor.hpp"

namespace platoon {

class FrameRecorder {
 public:
  /// Whether the constructor would accept DIR, changing nothing. With force, DIR may hold an earlier
  /// recording (camera.xml, marker.yaml, follower-<i>/), which is replaced, and nothing else.
  /// @throws ConfigError naming DIR (or the entry that is not a recording's) otherwise.
  static void check(const std::string& dir, bool force);
  /// @throws ConfigError as check(), or if DIR cannot be written.
  /// @param format "png" (lossless) or "jpg" (quality 80: about 10x smaller for noisy frames)
  FrameRecorder(const std::string& dir, const Scenario& scenario, bool force, const std::string& format = "png");
  void record(const ImageSensor::FrameInfo& info, const vpImage<unsigned char>& I);
  /// Flushes the ground-truth files. @throws ConfigError on a write error.
  void finish();

 private:
  std::string dir_;
  std::string format_;
  std::vector<std::unique_ptr<std::ofstream>> truth_;  // [i - 1]
};

}  // namespace platoon
