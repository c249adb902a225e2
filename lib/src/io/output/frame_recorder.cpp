#include "platoon/io/output/frame_recorder.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "platoon/camera/camera_file.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/core/silenced_output.hpp"
#include "platoon/io/formats/grey_image.hpp"
#include "platoon/io/output/output_dir.hpp"

namespace fs = std::filesystem;

namespace platoon {

namespace {

bool isRecordingEntry(const std::string& name) {
  const std::string prefix = "follower-";
  return name == "camera.xml" || name == "marker.yaml" ||
         (name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0 &&
          name.find_first_not_of("0123456789", prefix.size()) == std::string::npos);
}

}  // namespace

void FrameRecorder::check(const std::string& dir, bool force) {
  checkOutputDir(dir, force);
  std::error_code ec;
  if (!force || !fs::is_directory(dir, ec)) return;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (!isRecordingEntry(e.path().filename().string()))
      throw ConfigError("",
                        "not part of a recording: --force replaces a recording only in a directory that holds "
                        "nothing else",
                        e.path().string());
}

FrameRecorder::FrameRecorder(const std::string& dir, const Scenario& sc, bool force, const std::string& format)
    : dir_(dir), format_(format) {
  if (format != "png" && format != "jpg")
    throw ConfigError("--record-format", "expected png or jpg (got '" + format + "')");
  check(dir, force);
  std::error_code ec;
  std::vector<fs::path> earlier;  // check() made sure it is all an earlier recording
  if (force && fs::is_directory(dir, ec))
    for (const auto& e : fs::directory_iterator(dir, ec)) earlier.push_back(e.path());
  for (const fs::path& p : earlier) fs::remove_all(p, ec);
  prepareOutputDir(dir, false, {});
  saveCameraXml(dir + "/camera.xml", sc.camera_model, sc.camera_name, "<source>platoon-sim --record</source>");
  std::ostringstream marker;
  marker << "# The marker on every vehicle and the camera mount of every follower (platoon-sim --record).\n"
         << "marker: {type: " << toString(sc.marker.type) << ", sphere_radius_m: " << sc.marker.sphere_radius_m
         << ", tag_size_m: " << sc.marker.tag_size_m << ", tag_family: " << toString(sc.marker.tag_family)
         << ", forward_m: " << sc.marker.forward_m << ", height_m: " << sc.marker.height_m << "}\n"
         << "camera_mount: {forward_m: " << sc.camera_mount.forward_m << ", height_m: " << sc.camera_mount.height_m
         << "}\n"
         << "# AprilTag ids: vehicle k carries id k (the leader 0); follower i looks for id i - 1.\n";
  writeTextFile(dir + "/marker.yaml", marker.str());
  for (std::size_t i = 1; i <= sc.sim.followers; ++i) {
    const std::string sub = dir + "/follower-" + std::to_string(i);
    fs::create_directories(sub, ec);
    if (ec) throw ConfigError("", "cannot create directory: " + ec.message(), sub);
    auto f = std::make_unique<std::ofstream>(sub + "/ground_truth.csv");
    if (!*f) throw ConfigError("", "cannot open for writing", sub + "/ground_truth.csv");
    *f << "frame,t,range_m,bearing_rad,visible\n";
    truth_.push_back(std::move(f));
  }
}

void FrameRecorder::record(const ImageSensor::FrameInfo& info, const vpImage<unsigned char>& I) {
  char name[64];
  std::snprintf(name, sizeof name, "/follower-%zu/image-%06zu.%s", info.follower, info.frame, format_.c_str());
  const cv::Mat view(static_cast<int>(I.getHeight()), static_cast<int>(I.getWidth()), CV_8UC1,
                     const_cast<unsigned char*>(I.bitmap));
  writeImageFile(dir_ + name, view);
  std::ofstream& f = *truth_[info.follower - 1];
  char row[160];
  std::snprintf(row, sizeof row, "%zu,%.6f,%.9g,%.9g,%d\n", info.frame, info.t, info.truth.range, info.truth.bearing,
                info.fully_in_view ? 1 : 0);
  f << row;
}

void FrameRecorder::finish() {
  for (auto& f : truth_) {
    f->flush();
    if (!*f) throw ConfigError("", "write error in ground_truth.csv", dir_);
  }
}

}  // namespace platoon
