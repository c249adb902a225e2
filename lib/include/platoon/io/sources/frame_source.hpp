#pragma once
// Where platoon-track's frames come from, one at a time: ImageSequence (image files, a video) here,
// a rosbag topic in ros/ (the library never sees ROS). A source may know more about its frames than
// their pixels: their time, the camera that took them, the true range and bearing of the marker.

#include <visp3/core/vpImage.h>

#include <cstddef>
#include <optional>
#include <string>

#include "platoon/camera/camera_file.hpp"
#include "platoon/core/types.hpp"

namespace platoon {

enum class FrameStatus { ok, unreadable, missing, wrong_size, wrong_depth };
const char* toString(FrameStatus status);

struct SequenceFrame {
  std::size_t index{0};  ///< frame number (the pattern's index, or the position in the list)
  std::string file;      ///< file name (empty for a video or a bag)
  FrameStatus status{FrameStatus::ok};
  std::string reason;                 ///< why not ok
  vpImage<unsigned char> image;       ///< grey, valid when ok
  std::optional<double> stamp;        ///< the source's own time of the frame [s] since its first frame, if it has one
  std::optional<RangeBearing> truth;  ///< true (d, beta) of the predecessor at this frame, if the source knows it
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// Next frame; false at the end. A frame that cannot be decoded comes back with its status.
  virtual bool next(SequenceFrame& frame) = 0;
  virtual std::size_t size() const = 0;         ///< number of frames (0 if unknown)
  virtual const std::string& kind() const = 0;  ///< summary.json's input_kind ("pattern", "rosbag", ...)
  /// The camera the footage carries (a bag's CameraInfo), used when no camera file is given.
  /// @throws ConfigError naming the source and field if it carries an unusable one.
  virtual std::optional<CameraFile> camera(double range_m) const {
    static_cast<void>(range_m);
    return std::nullopt;
  }
  /// Where the frames' stamps come from (summary.json's time_source, e.g. "bag"); empty if they have
  /// none. A stamped source stamps every frame.
  virtual std::string timeSource() const { return {}; }
  /// Whether frames may carry truth (track.csv then has the ground-truth columns).
  virtual bool hasTruth() const { return false; }
};

/// Marks an ok `frame` whose image is not width x height `wrong_size` (0 = any), with the reason.
void checkFrameSize(SequenceFrame& frame, unsigned width, unsigned height);

}  // namespace platoon
