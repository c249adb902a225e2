#pragma once
// platoon-track: a recorded sequence through a tracker (and optionally the follower's controller).
// Outputs in the results directory:
//   track.csv     frame,t,file,status,detected,range_m,bearing_rad,quality,e_d,e_beta,v,omega
//                 (+ e_d_lower,e_d_upper,e_beta_lower,e_beta_upper with a controller;
//                  + range_true_m,bearing_true_rad,range_err_m,bearing_err_rad with ground truth),
//                 one row per input frame, flushed row by row so an interrupted run leaves a valid file;
//                 range_m and bearing_rad are also given for a marker measured beyond the range gate
//                 (status out_of_range, detected 0)
//   summary.json  counts, range/bearing statistics of the detections, tracker ms (median, p95),
//                 frames per second, ground-truth errors
//   overlay/      annotated frames (with overlay)
//   figures.gp, fig_range_bearing.png (+ fig_funnels.png with a controller)
// Frames: from TrackOptions::open_source when set (a rosbag topic: ros/), else an ImageSequence.
// Time: the source's stamps when it has them (a bag's header stamps, t = 0 at the first frame),
// else from a timestamps CSV (frame,t: a row for every frame, t strictly increasing with the
// frame), else frame / fps, else frame / 30 Hz.
// Camera: the camera file, else the one the source carries (a bag's CameraInfo).
// Ground truth: the ground-truth file, else the source's (a bag's poses).
// Controller: the sampled-data guard (bearing_step_limit) caps omega over the footage's own interval
// to the next frame, whatever the scenario's control_rate_hz.

#include <functional>
#include <memory>
#include <string>

#include "platoon/camera/mounting.hpp"
#include "platoon/io/output/video_options.hpp"
#include "platoon/io/sources/frame_source.hpp"
#include "platoon/perception/tracker_options.hpp"

namespace platoon {

struct TrackOptions {
  std::string input;  ///< printf pattern, directory or video (or what open_source reads)
  /// Opens another frame source than image files and videos (a rosbag: ros/), if set; runTrack
  /// calls it once, before it reads any other input. @throws ConfigError.
  std::function<std::unique_ptr<FrameSource>()> open_source;
  std::string camera_file;  ///< ViSP .xml or OpenCV .yml/.yaml (empty: the source's camera)
  std::string camera_name;  ///< camera in a ViSP file (empty: the file's only camera)
  double range_m{2.0};      ///< the camera's range gate D [m], > 0
  MarkerSpec marker;
  CameraMount mount;
  TrackerOptions tracker;         ///< tracker.tag_id: the predecessor's id
  double fps{0.0};                ///< > 0: t = frame / fps
  std::string timestamps_file;    ///< CSV frame,t
  std::string controller_file;    ///< scenario YAML: run its PPC law and marker-loss policy
  std::string ground_truth_file;  ///< CSV with frame, range_m, bearing_rad [, visible]
  std::string output_dir;
  bool overlay{false};
  VideoOptions video;  ///< a video of the replay (path empty: none); follower and cameras unused
  bool plots{true};
  bool force{false};
  /// Called for each frame that is not ok or not detected (reason) and every ~100 frames (progress).
  std::function<void(const std::string&)> log;
};

struct TrackResult {
  std::size_t frames{0}, detected{0}, not_detected{0}, unreadable{0}, missing{0}, wrong_size{0}, wrong_depth{0};
  std::size_t beyond_range{0};  ///< of not_detected: measured beyond the range gate (out_of_range)
  double frames_per_second{0.0};
  double tracker_ms_median{0.0}, tracker_ms_p95{0.0};
  double range_error_median_pct{0.0}, range_error_max_pct{0.0};
  double bearing_error_median_deg{0.0}, bearing_error_max_deg{0.0};
  std::size_t compared{0};  ///< frames with ground truth visible and a detection
  std::string summary_json, track_csv;
};

/// Runs it. @throws ConfigError (nothing written) on a bad input, camera (none given and none in the
/// source), range, timestamps, ground truth or controller file, --fps or --timestamps for a stamped source, footage
/// whose first decodable frame does not fit the camera (size, 8-bit) or in which nothing decodes, or an output
/// directory that is not empty without force; also for a video frame without a timestamp, found as it is read (the
/// partial outputs removed).
TrackResult runTrack(const TrackOptions& options);

}  // namespace platoon
