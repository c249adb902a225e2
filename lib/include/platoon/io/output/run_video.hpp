#pragma once
// A video of a run, written while it runs (platoon-sim --video, platoon-track --video):
//   FILE             .mp4 (MPEG-4 part 2) or .avi (Motion JPEG), whichever this machine's OpenCV
//                    writes (videoFormats()); 1280 x 720
//   <stem>-frames.csv  one row per video frame: its time and, for a simulation, where the top view
//                    put the world (TopViewMapping), so that a frame can be matched to log.csv
//   <stem>-still-<k>.png   with stills > 0: that many evenly spaced frames
// Video frame k shows the run at time k * speed / fps: the last control step (or footage frame) at
// or before it. Nothing appears under these names before finish(), which renames them into place
// last: a run that fails leaves none.

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "platoon/io/formats/scenario.hpp"
#include "platoon/io/output/run_view.hpp"
#include "platoon/io/output/video_options.hpp"
#include "platoon/sim/image_sensor.hpp"
#include "platoon/sim/platoon_simulation.hpp"

namespace platoon {

/// Which video frames fall into a stretch of run time.
class VideoTimeline {
 public:
  /// fps and speed > 0 (checkVideoOptions); otherwise the timeline has no frames.
  VideoTimeline(double fps, double speed);
  /// How many frames from the next one on have their time before t_end [s]; they are then taken.
  std::size_t take(double t_end);
  std::size_t next() const { return next_; }                                        ///< the next frame's index
  double timeOf(std::size_t k) const { return static_cast<double>(k) * frame_s_; }  ///< [s]
  /// Frames whose time is below duration_s [s].
  std::size_t framesBefore(double duration_s) const;

 private:
  double frame_s_;
  std::size_t next_{0};
};

/// Encodes frames on a thread of its own into a temporary file, renamed to `path` by commit().
class VideoFile {
 public:
  /// @throws ConfigError if OpenCV cannot open a writer for `path`.
  VideoFile(const std::string& path, double fps, cv::Size size);
  ~VideoFile();  ///< without commit(): the temporary file is removed
  VideoFile(const VideoFile&) = delete;
  VideoFile& operator=(const VideoFile&) = delete;
  /// Queues `frame` (copied) to be written `repeat` times. @throws what the encoder threw.
  void write(const cv::Mat& frame, std::size_t repeat = 1);
  /// Writes what is queued and closes the file. @throws ConfigError if nothing could be written.
  void close();
  /// Renames the closed file to its path. @throws ConfigError.
  void commit();

 private:
  void encode();
  void stop();
  std::string path_, part_;
  struct Job {
    cv::Mat frame;
    std::size_t repeat;
  };
  std::unique_ptr<cv::VideoWriter> writer_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<Job> queue_;
  bool closing_{false};
  std::exception_ptr error_;
  std::thread worker_;
};

/// The frames of a video, with their index file and stills (both written by finish()).
class VideoRecording {
 public:
  /// @param mapping_columns whether the index has the top view's mapping columns
  /// @throws ConfigError as checkVideoOptions, or if the video cannot be opened.
  VideoRecording(const VideoOptions& options, const VideoContext& context, bool mapping_columns);
  /// Writes `frame` as the timeline's frames that fall before t_end [s]; returns how many.
  std::size_t write(const cv::Mat& frame, double t_end, const TopViewMapping* mapping = nullptr);
  /// Frames left before t_end [s], without taking them.
  bool due(double t_end) const;
  void finish();

 private:
  VideoOptions options_;
  VideoTimeline timeline_;
  std::vector<std::size_t> still_frames_;                                   // increasing
  std::vector<std::pair<std::size_t, std::vector<unsigned char>>> stills_;  // PNG-encoded
  std::string index_;                                                       // the CSV's text
  std::optional<VideoFile> file_;
};

/// A platoon-sim run as video: the platoon from above, the followers' camera frames (image sensor)
/// and one follower's funnels.
class RunVideo {
 public:
  /// @param sim the loop the video shows (its law, period and length)
  /// @throws ConfigError as checkVideoOptions, or if the video cannot be opened.
  RunVideo(const VideoOptions& options, const VideoContext& context, const Scenario& scenario,
           const PlatoonSimulation& sim);
  /// After every control step, in order; `camera` is the image sensor (null for the ideal one).
  void add(const PlatoonStep& step, const ImageSensor* camera);
  /// Writes what is left and renames the files into place.
  void finish();

 private:
  const PpcController& law_;
  double period_s_, duration_s_;
  std::vector<std::size_t> cameras_;
  std::size_t follower_;
  TopView top_;
  std::optional<FunnelStrip> strip_;
  std::vector<cv::Rect> tiles_;
  std::vector<FollowerState> states_;
  cv::Mat frame_;
  VideoRecording recording_;
};

/// A platoon-track replay as video: the footage with the tracker's result, the measurement and,
/// with a controller, the commanded (v, omega) and the funnel strip of the measured errors.
class TrackVideo {
 public:
  /// @param context its duration_s: the footage's length if known before it is read (the strip's
  ///        time axis, the stills' spacing), else 0 (the axis spans 60 s, no stills)
  /// @param law the controller's law, or null without --controller (no strip)
  /// @throws ConfigError as checkVideoOptions (follower and cameras are not used), or if the video cannot be opened.
  TrackVideo(const VideoOptions& options, const VideoContext& context, const PpcController* law);
  /// One footage frame at t [s] (increasing), as the tracker saw it; `command` null without a controller.
  void add(double t, const vpImage<unsigned char>& image, const MarkerMeasurement& measured, const Command* command);
  /// Writes the last frame and renames the files into place.
  void finish();

 private:
  void flush(double t_end);  // the composed frame, as the frames before t_end [s]
  const PpcController* law_;
  std::optional<FunnelStrip> strip_;
  cv::Mat frame_;
  bool composed_{false};
  double t_{0.0}, frame_s_, duration_s_;
  VideoRecording recording_;
};

}  // namespace platoon
