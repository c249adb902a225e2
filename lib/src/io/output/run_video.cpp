#include "platoon/io/output/run_video.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "platoon/core/config_error.hpp"
#include "platoon/core/silenced_output.hpp"
#include "platoon/io/output/output_dir.hpp"

namespace fs = std::filesystem;

namespace platoon {
namespace {

const cv::Size kFrameSize(1280, 720);
constexpr int kStripHeight = 180;

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext.empty() ? ext : ext.substr(1);
}

int fourccOf(const std::string& format) {
  return format == "mp4" ? cv::VideoWriter::fourcc('m', 'p', '4', 'v') : cv::VideoWriter::fourcc('M', 'J', 'P', 'G');
}

// OpenCV's FFmpeg backend reports on stderr; our own errors say what failed.
std::unique_ptr<cv::VideoWriter> openWriter(const std::string& path, const std::string& format, double fps,
                                            cv::Size size) {
  const SilencedOutput quiet(StdStream::err);
  auto w = std::make_unique<cv::VideoWriter>(path, cv::CAP_FFMPEG, fourccOf(format), fps, size);
  if (!w->isOpened()) w = std::make_unique<cv::VideoWriter>(path, fourccOf(format), fps, size);
  return w->isOpened() ? std::move(w) : nullptr;
}

fs::path stemPath(const std::string& video, const std::string& suffix) {
  const fs::path p(video);
  return p.parent_path() / (p.stem().string() + suffix);
}

std::string stillPath(const std::string& video, std::size_t k) {
  char s[32];
  std::snprintf(s, sizeof s, "-still-%zu.png", k);
  return stemPath(video, s).string();
}

std::vector<std::size_t> evenlySpaced(std::size_t n, std::size_t frames) {
  std::vector<std::size_t> out;
  if (frames == 0) return out;
  for (std::size_t k = 0; k < n; ++k)
    out.push_back(n == 1 ? frames / 2
                         : static_cast<std::size_t>(
                               std::lround(static_cast<double>(k * (frames - 1)) / static_cast<double>(n - 1))));
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// An absolute, normal path without a trailing separator, for comparing paths.
fs::path normalPath(const fs::path& p) {
  std::error_code ec;
  fs::path n = fs::absolute(p, ec).lexically_normal();
  return n.has_filename() || !n.has_parent_path() ? n : n.parent_path();
}

// The extent the top view spans: the platoon as it starts, one camera range, and a margin.
double topViewSpan(const Scenario& sc) {
  double length = 0.0;
  for (const RelativeState& r : sc.sim.initial) length += r.d;
  return std::max(4.0, length + sc.camera.range_m + 1.0);
}

}  // namespace

const std::vector<std::string>& videoFormats() {
  static const std::vector<std::string> formats = [] {
    std::vector<std::string> out;
    std::error_code ec;
    const fs::path dir = fs::temp_directory_path(ec);
    for (const std::string format : {"mp4", "avi"}) {
      const std::string probe = (dir / ("platoon-video-probe-" + std::to_string(::getpid()) + "." + format)).string();
      if (auto w = openWriter(probe, format, 30.0, cv::Size(64, 48))) {
        w->write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(0, 0, 0)));
        w->release();
        if (fs::file_size(probe, ec) > 0 && !ec) out.push_back(format);
      }
      fs::remove(probe, ec);
    }
    return out;
  }();
  return formats;
}

std::vector<std::string> videoOutputs(const VideoOptions& o) {
  std::vector<std::string> out{o.path, stemPath(o.path, "-frames.csv").string()};
  for (std::size_t k = 1; k <= o.stills; ++k) out.push_back(stillPath(o.path, k));
  return out;
}

void checkVideoOptions(const VideoOptions& o, const VideoContext& c) {
  const std::vector<std::string>& formats = videoFormats();
  const std::string ext = lowerExtension(o.path);
  if (std::find(formats.begin(), formats.end(), ext) == formats.end()) {
    std::string list;
    for (const std::string& f : formats) list += (list.empty() ? "." : ", .") + f;
    throw ConfigError(
        "--video", "must end in " + (list.empty() ? std::string("(none: this OpenCV writes no video)") : list), o.path);
  }
  if (!(o.fps > 0.0 && o.fps <= 240.0)) throw ConfigError("--video-fps", "must be in (0, 240]");
  if (!(o.speed > 0.0 && o.speed <= 1000.0)) throw ConfigError("--video-speed", "must be in (0, 1000]");
  const std::size_t frames = VideoTimeline(o.fps, o.speed).framesBefore(std::min(c.duration_s, 1e9));
  if (frames > kMaxVideoFrames)
    throw ConfigError("--video-speed", "gives " + std::to_string(frames) + " frames for this run, more than " +
                                           std::to_string(kMaxVideoFrames) + ": raise it or lower --video-fps");
  if (o.stills > 100) throw ConfigError("--video-stills", "must be at most 100");
  if (o.stills > 0 && !(c.duration_s > 0.0))
    throw ConfigError("--video-stills",
                      "needs a run of known length (footage: a frame count with --fps or --timestamps)");
  if (o.follower < 1 || o.follower > c.followers)
    throw ConfigError("--video-follower",
                      "no follower " + std::to_string(o.follower) + " (1.." + std::to_string(c.followers) + ")");
  if (!o.cameras.empty() && !c.image_sensor)
    throw ConfigError("--video-cameras", "needs the image sensor (--sensor image)");
  for (std::size_t i : o.cameras)
    if (i < 1 || i > c.followers)
      throw ConfigError("--video-cameras",
                        "no follower " + std::to_string(i) + " (1.." + std::to_string(c.followers) + ")");
  std::error_code ec;
  const fs::path dir = normalPath(fs::path(o.path).parent_path());
  const bool created = !c.created_dir.empty() && dir == normalPath(c.created_dir) && !fs::exists(dir, ec);
  for (const std::string& f : videoOutputs(o)) {
    for (const std::string& r : c.reserved)
      if (normalPath(f) == normalPath(r)) throw ConfigError("--video", "is one of the run's own files", f);
    if (!created) try {
        checkOutputFile(f, c.force);
      } catch (const ConfigError& e) {
        throw ConfigError("--video", e.reason(), e.source());
      }
  }
}

VideoTimeline::VideoTimeline(double fps, double speed) : frame_s_(fps > 0.0 && speed > 0.0 ? speed / fps : 0.0) {}

std::size_t VideoTimeline::take(double t_end) {
  const std::size_t end = std::max(next_, framesBefore(t_end));
  const std::size_t n = end - next_;
  next_ = end;
  return n;
}

// The frames k with k * frame_s < duration_s (1e-9 s of slack for the steps' rounding).
std::size_t VideoTimeline::framesBefore(double duration_s) const {
  if (!(frame_s_ > 0.0 && std::isfinite(frame_s_)) || !(duration_s > 1e-9)) return 0;
  const double n = std::ceil((duration_s - 1e-9) / frame_s_);
  return n < 1e15 ? static_cast<std::size_t>(n) : static_cast<std::size_t>(1e15);
}

VideoFile::VideoFile(const std::string& path, double fps, cv::Size size)
    : path_(path), part_(stemPath(path, ".part." + lowerExtension(path)).string()) {
  writer_ = openWriter(part_, lowerExtension(path), fps, size);
  if (!writer_) throw ConfigError("--video", "OpenCV cannot write this video", path);
  worker_ = std::thread([this] { encode(); });
}

VideoFile::~VideoFile() {
  {  // without close(): what is queued is dropped, the temporary file removed
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.clear();
  }
  stop();
  writer_.reset();
  std::error_code ec;
  fs::remove(part_, ec);  // nothing after commit(): renamed
}

void VideoFile::stop() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void VideoFile::encode() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [this] { return closing_ || !queue_.empty(); });
      if (queue_.empty()) return;
      job = std::move(queue_.front());
      queue_.pop_front();
    }
    changed_.notify_all();
    try {
      for (std::size_t k = 0; k < job.repeat; ++k) writer_->write(job.frame);
    } catch (...) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        error_ = std::current_exception();
        queue_.clear();
      }
      changed_.notify_all();  // a write() waiting for room
      return;
    }
  }
}

void VideoFile::write(const cv::Mat& frame, std::size_t repeat) {
  if (repeat == 0) return;
  std::unique_lock<std::mutex> lock(mutex_);
  // Two frames in flight at most: the run waits for the encoder rather than fill memory.
  changed_.wait(lock, [this] { return queue_.size() < 2 || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(Job{frame.clone(), repeat});
  lock.unlock();
  changed_.notify_all();
}

void VideoFile::close() {
  stop();
  if (error_) std::rethrow_exception(error_);
  writer_->release();
  // cv::VideoWriter reports no write error: a file that did not grow past its header failed.
  std::error_code ec;
  const auto size = fs::file_size(part_, ec);
  if (ec || size < 1024) throw ConfigError("--video", "cannot write the video (disk full?)", path_);
}

void VideoFile::commit() {
  std::error_code ec;
  fs::rename(part_, path_, ec);
  if (ec) throw ConfigError("--video", "cannot write: " + ec.message(), path_);
}

VideoRecording::VideoRecording(const VideoOptions& options, const VideoContext& context, bool mapping_columns)
    : options_(options), timeline_(options.fps, options.speed) {
  checkVideoOptions(options, context);
  still_frames_ = evenlySpaced(options.stills, timeline_.framesBefore(context.duration_s));
  index_ = mapping_columns
               ? "frame,t_s,still,view_centre_x_m,view_centre_y_m,px_per_m,view_origin_u_px,view_origin_v_px\n"
               : "frame,t_s,still\n";
  file_.emplace(options.path, options.fps, kFrameSize);
}

bool VideoRecording::due(double t_end) const { return timeline_.timeOf(timeline_.next()) < t_end - 1e-9; }

std::size_t VideoRecording::write(const cv::Mat& frame, double t_end, const TopViewMapping* mapping) {
  const std::size_t first = timeline_.next(), n = timeline_.take(t_end);
  for (std::size_t k = first; k < first + n; ++k) {
    const auto still = std::find(still_frames_.begin(), still_frames_.end(), k);
    const std::size_t still_index =
        still == still_frames_.end() ? 0 : static_cast<std::size_t>(still - still_frames_.begin()) + 1;
    if (still_index > 0) {
      stills_.emplace_back(still_index, std::vector<unsigned char>());
      if (!cv::imencode(".png", frame, stills_.back().second))
        throw ConfigError("--video-stills", "cannot encode a still");
    }
    char row[256];
    const int len = mapping ? std::snprintf(row, sizeof row, "%zu,%.6f,%zu,%.6f,%.6f,%.6f,%.3f,%.3f\n", k,
                                            timeline_.timeOf(k), still_index, mapping->centre_x_m, mapping->centre_y_m,
                                            mapping->px_per_m, mapping->origin_u_px, mapping->origin_v_px)
                            : std::snprintf(row, sizeof row, "%zu,%.6f,%zu\n", k, timeline_.timeOf(k), still_index);
    index_.append(row, static_cast<std::size_t>(len));
  }
  file_->write(frame, n);
  return n;
}

void VideoRecording::finish() {
  file_->close();
  // Everything is written to temporary files first and renamed into place last.
  std::vector<std::pair<std::string, std::string>> parts;  // (temporary, final)
  const auto part = [&](const std::string& path, const auto& bytes) {
    const fs::path p(path);
    const std::string tmp = (p.parent_path() / (p.stem().string() + ".part" + p.extension().string())).string();
    std::ofstream out(tmp, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    out.close();
    if (!out) {
      std::error_code ec;
      for (const auto& [t, f] : parts) fs::remove(t, ec);
      fs::remove(tmp, ec);
      throw ConfigError("--video", "cannot write", path);
    }
    parts.emplace_back(tmp, path);
  };
  part(stemPath(options_.path, "-frames.csv").string(), index_);
  for (const auto& [k, png] : stills_) part(stillPath(options_.path, k), png);
  std::error_code ec;
  try {
    file_->commit();
  } catch (const ConfigError&) {
    for (const auto& [tmp, path] : parts) fs::remove(tmp, ec);
    throw;
  }
  for (const auto& [tmp, path] : parts) {
    fs::rename(tmp, path, ec);
    if (ec) throw ConfigError("--video", "cannot write: " + ec.message(), path);
  }
}

RunVideo::RunVideo(const VideoOptions& o, const VideoContext& context, const Scenario& sc, const PlatoonSimulation& sim)
    : law_(sim.controller()),
      period_s_(sim.period()),
      duration_s_(static_cast<double>(sim.totalSteps()) * sim.period()),
      follower_(o.follower),
      top_(TopViewConfig{context.image_sensor ? cv::Rect(0, 0, kFrameSize.width / 2, kFrameSize.height - kStripHeight)
                                              : cv::Rect(0, 0, kFrameSize.width, kFrameSize.height - kStripHeight),
                         topViewSpan(sc), 5.0, sc.render.scene.bodies.length_m, sc.render.scene.bodies.width_m,
                         sc.camera_model, sc.camera_mount, law_.spec().d_des}),
      frame_(kFrameSize, CV_8UC3, cv::Scalar(0, 0, 0)),
      recording_(o, context, true) {
  if (context.image_sensor) {
    cameras_ = o.cameras;
    if (cameras_.empty())
      for (std::size_t i = 1; i <= sc.sim.followers; ++i) cameras_.push_back(i);
    tiles_ = mosaicRegions(cv::Rect(kFrameSize.width / 2, 0, kFrameSize.width / 2, kFrameSize.height - kStripHeight),
                           cameras_.size());
  }
  strip_.emplace(cv::Rect(0, kFrameSize.height - kStripHeight, kFrameSize.width, kStripHeight), law_, duration_s_,
                 "follower " + std::to_string(follower_));
}

void RunVideo::add(const PlatoonStep& step, const ImageSensor* camera) {
  top_.add(step);
  const FollowerStep& f = step.followers.at(follower_ - 1);
  strip_->add(step.t, f.truth.range - law_.spec().d_des, f.truth.bearing);
  const double t_end = step.t + period_s_;
  if (!recording_.due(t_end)) return;
  states_.clear();
  for (const FollowerStep& g : step.followers) states_.push_back(followerState(g, law_, step.t));
  top_.draw(frame_, states_);
  if (camera)
    for (std::size_t j = 0; j < cameras_.size(); ++j) {
      const ImageSensor::LastFrame last = camera->lastFrame(cameras_[j]);
      drawCamera(frame_, tiles_[j], CameraTile{cameras_[j], &last.image, last.read, last.measured, ""});
    }
  strip_->draw(frame_, step.t);
  recording_.write(frame_, t_end, &top_.mapping());
}

void RunVideo::finish() { recording_.finish(); }

TrackVideo::TrackVideo(const VideoOptions& o, const VideoContext& context, const PpcController* law)
    : law_(law),
      frame_(kFrameSize, CV_8UC3, cv::Scalar(0, 0, 0)),
      frame_s_(o.speed / o.fps),
      duration_s_(context.duration_s),
      recording_(o, context, false) {
  if (law)
    strip_.emplace(cv::Rect(0, kFrameSize.height - kStripHeight, kFrameSize.width, kStripHeight), *law,
                   duration_s_ > 0.0 ? duration_s_ : 60.0, "measured");
}

void TrackVideo::flush(double t_end) {
  if (composed_) recording_.write(frame_, t_end);
}

void TrackVideo::add(double t, const vpImage<unsigned char>& image, const MarkerMeasurement& m,
                     const Command* command) {
  flush(t);  // the previous frame shows until this one
  t_ = t;
  if (strip_)  // a frame without a measurement leaves a gap
    strip_->add(t, m.valid() ? m.range - law_->spec().d_des : NAN, m.valid() ? m.bearing : NAN);
  frame_.setTo(cv::Scalar(38, 38, 38));
  const int h = strip_ ? kFrameSize.height - kStripHeight : kFrameSize.height;
  const cv::Rect camera(0, 0, h * 4 / 3, h);
  char caption[96];
  if (command)
    std::snprintf(caption, sizeof caption, "v %.3f m/s  omega %+.4f rad/s", command->v, command->omega);
  else
    caption[0] = '\0';
  drawCamera(frame_, camera, CameraTile{0, &image, {}, m, caption});
  // Beside it, the same in large type.
  std::vector<std::string> lines{toString(m.status)};
  char line[64];
  if (m.status == TrackStatus::ok || m.status == TrackStatus::out_of_range) {
    std::snprintf(line, sizeof line, "d     %.3f m", m.range), lines.emplace_back(line);
    std::snprintf(line, sizeof line, "beta  %+.2f deg", rad2deg(m.bearing)), lines.emplace_back(line);
  }
  if (command) {
    std::snprintf(line, sizeof line, "v     %.3f m/s", command->v), lines.emplace_back(line);
    std::snprintf(line, sizeof line, "omega %+.4f rad/s", command->omega), lines.emplace_back(line);
  }
  std::snprintf(line, sizeof line, "t     %.2f s", t), lines.emplace_back(line);
  for (std::size_t k = 0; k < lines.size(); ++k)
    cv::putText(frame_, lines[k], {camera.width + 24, 48 + 40 * static_cast<int>(k)}, cv::FONT_HERSHEY_SIMPLEX, 0.9,
                k == 0 && !m.valid() ? cv::Scalar(120, 120, 255) : cv::Scalar(235, 235, 235), 2, cv::LINE_AA);
  if (strip_) strip_->draw(frame_, t);
  composed_ = true;
}

void TrackVideo::finish() {
  flush(std::max(t_ + frame_s_, duration_s_));  // the last frame, once at least, and for its whole period
  recording_.finish();
}

}  // namespace platoon
