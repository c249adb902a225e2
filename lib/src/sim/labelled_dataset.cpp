#include "platoon/sim/labelled_dataset.hpp"

#include <opencv2/imgcodecs.hpp>
#include <visp3/detection/vpDetectorAprilTag.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "platoon/core/config_error.hpp"

namespace platoon {
namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    cell.erase(0, cell.find_first_not_of(" \t\r"));
    cell.erase(cell.find_last_not_of(" \t\r") + 1);
    out.push_back(cell);
  }
  return out;
}

/// One CSV row, cells looked up by column name.
class Row {
 public:
  Row(const std::map<std::string, std::size_t>& columns, std::vector<std::string> cells, std::string where)
      : columns_(columns), cells_(std::move(cells)), where_(std::move(where)) {}
  const std::string& text(const std::string& column) const {
    const auto it = columns_.find(column);
    if (it == columns_.end()) throw ConfigError(column, "missing column", where_);
    if (it->second >= cells_.size()) throw ConfigError(column, "missing value", where_);
    return cells_[it->second];
  }
  double number(const std::string& column) const {
    const std::string& t = text(column);
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || !std::isfinite(v)) throw ConfigError(column, "not a number: '" + t + "'", where_);
    return v;
  }

 private:
  const std::map<std::string, std::size_t>& columns_;
  std::vector<std::string> cells_;
  std::string where_;
};

/// Adds seeded Gaussian noise, rounding and saturating to [0, 255].
void addNoise(vpImage<unsigned char>& I, double sigma, unsigned seed) {
  if (!(sigma > 0)) return;
  std::mt19937 gen(seed);
  std::normal_distribution<double> n(0.0, sigma);
  for (unsigned int k = 0; k < I.getSize(); ++k)
    I.bitmap[k] = static_cast<unsigned char>(std::clamp(std::lround(I.bitmap[k] + n(gen)), 0L, 255L));
}

/// vpDetectorAprilTag as shipped (see DatasetDetector::visp_tag_defaults).
class VispDefaultTagTracker final : public MarkerTracker {
 public:
  VispDefaultTagTracker(const CameraModel& camera, const CameraMount& mount, const MarkerSpec& marker, int tag_id)
      : camera_(camera), mount_(mount), marker_(marker), tag_id_(tag_id) {
    if (marker.tag_family != "36h11")
      throw ConfigError("tag_family", "the vpDetectorAprilTag baseline runs on 36h11 only, not '" + marker.tag_family + "'");
  }
  MarkerMeasurement track(const vpImage<unsigned char>& I) override {
    vpDetectorAprilTag detector;  // TAG_36h11, HOMOGRAPHY_VIRTUAL_VS, default decimation and blur
    std::vector<vpHomogeneousMatrix> poses;
    detector.detect(I, marker_.tag_size_m, camera_.cam, poses);
    MarkerMeasurement m;
    const std::string wanted = "36h11 id: " + std::to_string(tag_id_);
    for (std::size_t k = 0; k < detector.getNbObjects() && k < poses.size(); ++k) {
      if (detector.getMessage(k) != wanted) continue;
      // ViSP's tag frame (y up, z towards the viewer) to ours (y down, z into the plate).
      const vpHomogeneousMatrix cMo = poses[k] * vpHomogeneousMatrix(0, 0, 0, kPi, 0, 0);
      const RangeBearing rb = predecessorFromMarker(cMo, mount_, marker_);
      m.status = TrackStatus::ok;
      m.range = rb.range, m.bearing = rb.bearing, m.quality = 1.0;
      m.u = detector.getCog(k).get_u(), m.v = detector.getCog(k).get_v();
      m.marker_x = cMo[0][3], m.marker_y = cMo[1][3], m.marker_z = cMo[2][3];
      break;
    }
    return m;
  }
  std::string name() const override { return "vpDetectorAprilTag defaults"; }

 private:
  CameraModel camera_;
  CameraMount mount_;
  MarkerSpec marker_;
  int tag_id_;
};

}  // namespace

std::unique_ptr<MarkerTracker> makeVispDefaultTagTracker(const CameraModel& camera, const CameraMount& mount,
                                                         const MarkerSpec& marker, int tag_id) {
  return std::make_unique<VispDefaultTagTracker>(camera, mount, marker, tag_id);
}

LabelledDataset loadLabelledDataset(const std::string& dir, const std::string& camera_name, double range_m) {
  namespace fs = std::filesystem;
  LabelledDataset set;
  set.camera = loadCameraXml((fs::path(dir) / "camera.xml").string(), camera_name, false, range_m);
  const std::string csv = (fs::path(dir) / "ground_truth.csv").string();
  std::ifstream in(csv);
  if (!in) throw ConfigError("", "cannot open the ground truth", csv);
  std::string line;
  if (!std::getline(in, line)) throw ConfigError("", "empty file (a header row is needed)", csv);
  std::map<std::string, std::size_t> columns;
  const auto header = splitCsv(line);
  for (std::size_t k = 0; k < header.size(); ++k) columns[header[k]] = k;
  for (int n = 2; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const Row row(columns, splitCsv(line), csv + ": line " + std::to_string(n));
    LabelledFrame f;
    f.image_path = (fs::path(dir) / row.text("file")).string();
    f.range_m = row.number("range_m");
    f.bearing_rad = row.number("bearing_rad");
    f.yaw_rad = row.number("marker_yaw_rad");
    f.camera_mount.forward_m = row.number("camera_forward_m");
    f.camera_mount.height_m = row.number("camera_height_m");
    if (!parseMarkerType(row.text("marker"), f.marker.type))
      throw ConfigError("marker", "unknown marker '" + row.text("marker") + "' (sphere, apriltag)",
                        csv + ": line " + std::to_string(n));
    f.marker.forward_m = row.number("marker_forward_m");
    f.marker.height_m = row.number("marker_height_m");
    f.marker.sphere_radius_m = row.number("sphere_radius_m");
    f.marker.tag_size_m = row.number("tag_size_m");
    f.marker.tag_family = row.text("tag_family");
    f.tag_id = static_cast<int>(row.number("tag_id"));
    f.fully_in_view = row.number("fully_in_view") != 0.0;
    set.frames.push_back(f);
  }
  return set;
}

std::vector<AccuracySample> runOnDataset(const LabelledDataset& set, DatasetDetector detector,
                                         const TrackerOptions& options, double noise_sigma, unsigned seed) {
  std::vector<AccuracySample> out;
  vpImage<unsigned char> I;
  for (std::size_t k = 0; k < set.frames.size(); ++k) {
    const LabelledFrame& f = set.frames[k];
    const cv::Mat img = cv::imread(f.image_path, cv::IMREAD_GRAYSCALE);
    if (img.empty()) throw ConfigError("", "cannot read the image", f.image_path);
    if (img.cols != static_cast<int>(set.camera.width) || img.rows != static_cast<int>(set.camera.height))
      throw ConfigError("", "image is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) + ", the camera " +
                                std::to_string(set.camera.width) + "x" + std::to_string(set.camera.height),
                        f.image_path);
    I.resize(set.camera.height, set.camera.width);
    for (int r = 0; r < img.rows; ++r) std::copy_n(img.ptr<unsigned char>(r), img.cols, I[r]);
    addNoise(I, noise_sigma, seed + static_cast<unsigned>(k));
    std::unique_ptr<MarkerTracker> tracker;
    if (detector == DatasetDetector::platoon) {
      TrackerOptions opt = options;
      opt.tag_id = f.tag_id;
      tracker = makeTracker(set.camera, f.camera_mount, f.marker, opt);
    } else {
      if (f.marker.type != MarkerType::apriltag)
        throw ConfigError("marker", "the vpDetectorAprilTag baseline needs AprilTag frames", f.image_path);
      tracker = makeVispDefaultTagTracker(set.camera, f.camera_mount, f.marker, f.tag_id);
    }
    AccuracySample s;
    s.range_m = f.range_m, s.bearing_rad = f.bearing_rad, s.yaw_rad = f.yaw_rad;
    s.fully_in_view = f.fully_in_view;
    s.measured = tracker->track(I);
    out.push_back(s);
  }
  return out;
}

}  // namespace platoon
