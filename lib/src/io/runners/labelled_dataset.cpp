#include "platoon/io/runners/labelled_dataset.hpp"

#include <visp3/detection/vpDetectorAprilTag.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>

#include "platoon/core/config_error.hpp"
#include "platoon/io/formats/csv_table.hpp"
#include "platoon/io/formats/grey_image.hpp"

namespace platoon {
namespace {

/// Adds seeded Gaussian noise, rounding and saturating to [0, 255].
void addNoise(vpImage<unsigned char>& I, double sigma, std::seed_seq& seed) {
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
    if (marker.tag_family != TagFamily::tag36h11)
      throw ConfigError("tag_family", "the vpDetectorAprilTag baseline runs on 36h11 only, not '" +
                                          std::string(toString(marker.tag_family)) + "'");
  }
  MarkerMeasurement acquire(const vpImage<unsigned char>& I) override {
    vpDetectorAprilTag detector;  // TAG_36h11, HOMOGRAPHY_VIRTUAL_VS, default decimation and blur
    std::vector<vpHomogeneousMatrix> poses;
    detector.detect(I, marker_.tag_size_m, camera_.cam, poses);
    MarkerMeasurement m;
    const std::string wanted = "36h11 id: " + std::to_string(tag_id_);
    for (std::size_t k = 0; k < detector.getNbObjects() && k < poses.size(); ++k) {
      if (detector.getMessage(k) != wanted) continue;
      const vpHomogeneousMatrix cMo = tagPoseFromVisp(poses[k]);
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

double positive(const CsvTable::Row& row, const std::string& column) {
  const double v = row.number(column);
  if (!(v > 0)) throw row.error(column, "must be > 0 (got " + row.text(column) + ")");
  return v;
}

}  // namespace

LabelledDataset loadLabelledDataset(const std::string& dir, const std::string& camera_name, double range_m) {
  namespace fs = std::filesystem;
  LabelledDataset set;
  set.camera = loadCameraXml((fs::path(dir) / "camera.xml").string(), camera_name, false, range_m);
  const CsvTable table(
      (fs::path(dir) / "ground_truth.csv").string(),
      {"file", "marker", "range_m", "bearing_rad", "camera_forward_m", "camera_height_m", "marker_forward_m",
       "marker_height_m", "sphere_radius_m", "tag_family", "tag_size_m", "tag_id", "marker_yaw_rad", "fully_in_view"});
  for (const CsvTable::Row& row : table.rows()) {
    LabelledFrame f;
    f.image_path = (fs::path(dir) / row.text("file")).string();
    f.range_m = positive(row, "range_m");
    f.bearing_rad = row.number("bearing_rad");
    f.yaw_rad = row.number("marker_yaw_rad");
    f.camera_mount.forward_m = row.number("camera_forward_m");
    f.camera_mount.height_m = row.number("camera_height_m");
    if (!parseMarkerType(row.text("marker"), f.marker.type))
      throw row.error("marker", "unknown marker '" + row.text("marker") + "' (sphere, apriltag)");
    f.marker.forward_m = row.number("marker_forward_m");
    f.marker.height_m = row.number("marker_height_m");
    f.marker.sphere_radius_m = positive(row, "sphere_radius_m");
    f.marker.tag_size_m = positive(row, "tag_size_m");
    try {
      f.marker.tag_family = parseTagFamily(row.text("tag_family"), "tag_family");
    } catch (const ConfigError& e) {
      throw row.error("tag_family", e.reason());
    }
    f.tag_id = static_cast<int>(row.integer("tag_id"));
    f.fully_in_view = row.number("fully_in_view") != 0.0;
    set.frames.push_back(f);
  }
  return set;
}

DatasetRun runOnDataset(const LabelledDataset& set, DatasetDetector detector, const TrackerOptions& options,
                        double noise_sigma, unsigned seed) {
  DatasetRun run;
  for (std::size_t k = 0; k < set.frames.size(); ++k)
    if (detector == DatasetDetector::platoon || set.frames[k].marker.type == MarkerType::apriltag)
      run.frame.push_back(k);
  std::vector<vpImage<unsigned char>> images(run.frame.size());
  for (std::size_t i = 0; i < run.frame.size(); ++i) {
    const LabelledFrame& f = set.frames[run.frame[i]];
    ImageFault fault = ImageFault::none;
    const cv::Mat img = readGreyImage(f.image_path, fault);
    if (fault == ImageFault::not_8_bit)
      throw ConfigError("", "more than 8 bits per sample, frames must be 8-bit", f.image_path);
    if (img.empty()) throw ConfigError("", "cannot read the image", f.image_path);
    if (img.cols != static_cast<int>(set.camera.width) || img.rows != static_cast<int>(set.camera.height))
      throw ConfigError("",
                        "image is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) + ", the camera " +
                            std::to_string(set.camera.width) + "x" + std::to_string(set.camera.height),
                        f.image_path);
    toVispImage(img, images[i]);
  }
  for (std::size_t i = 0; i < run.frame.size(); ++i) {
    const std::size_t k = run.frame[i];
    const LabelledFrame& f = set.frames[k];
    std::seed_seq noise_seed{seed, static_cast<unsigned>(k)};
    addNoise(images[i], noise_sigma, noise_seed);
    std::unique_ptr<MarkerTracker> tracker;
    if (detector == DatasetDetector::platoon) {
      TrackerOptions opt = options;
      opt.tag_id = f.tag_id;
      tracker = makeTracker(set.camera, f.camera_mount, f.marker, opt);
    } else {
      tracker = std::make_unique<VispDefaultTagTracker>(set.camera, f.camera_mount, f.marker, f.tag_id);
    }
    AccuracySample s;
    s.range_m = f.range_m, s.bearing_rad = f.bearing_rad, s.yaw_rad = f.yaw_rad;
    s.fully_in_view = f.fully_in_view;
    s.measured = tracker->track(images[i]);
    run.samples.push_back(s);
  }
  return run;
}

}  // namespace platoon
