#pragma once
// What a run video (run_video.hpp) is asked for, and what it is checked against.

#include <cstddef>
#include <string>
#include <vector>

namespace platoon {

struct VideoOptions {
  std::string path;                  ///< the video file, .mp4 or .avi (empty: no video)
  double fps{30.0};                  ///< video frame rate [frames/s], in (0, 240]
  double speed{1.0};                 ///< run seconds per second of video, in (0, 1000]
  std::vector<std::size_t> cameras;  ///< followers whose frames the mosaic shows; empty: all (image sensor)
  std::size_t follower{1};           ///< whose funnels the strip shows
  std::size_t stills{0};             ///< also write this many evenly spaced frames as PNG, <= 100
};

/// The run a video is made of, as far as its options are checked against it.
struct VideoContext {
  std::size_t followers{1};           ///< the followers --video-follower and --video-cameras may name
  bool image_sensor{false};           ///< there are camera frames (--video-cameras)
  double duration_s{0.0};             ///< the run's length [s]; 0: not known before it runs (no stills)
  bool force{false};                  ///< the video's files may replace files already there
  std::string created_dir;            ///< a directory the run creates before it opens the video
  std::vector<std::string> reserved;  ///< the run's own files, which the video's may not be
};

/// At most this many frames in a video (the paper's 90 s at 30 frames/s are 2 700).
constexpr std::size_t kMaxVideoFrames = 1000000;

/// The containers this machine's OpenCV writes, probed once: "mp4" and/or "avi".
const std::vector<std::string>& videoFormats();

/// The files a video writes: FILE, its frame index <stem>-frames.csv, and the stills.
std::vector<std::string> videoOutputs(const VideoOptions& options);

/// Checks the options before a run touches anything: the extension is a format videoFormats()
/// lists; the directory exists (or is context.created_dir); no file is in the way (unless force),
/// nor is one of the run's own; fps, speed and stills are in range, the frames at most
/// kMaxVideoFrames, and stills ask for a run of known length; the followers named exist
/// (1..followers; cameras only with the image sensor).
/// @throws ConfigError naming the option ("--video", "--video-fps", ...).
void checkVideoOptions(const VideoOptions& options, const VideoContext& context);

}  // namespace platoon
