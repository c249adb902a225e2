#include "platoon/io/runners/calibration_run.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <sstream>

#include "platoon/camera/camera_file.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/core/types.hpp"
#include "platoon/io/output/output_dir.hpp"
#include "platoon/io/sources/image_sequence.hpp"
#include "platoon/version.hpp"

namespace fs = std::filesystem;

namespace platoon {
namespace {

// Two outputs at one path: the second would replace the first.
void requireDistinct(const std::vector<std::pair<std::string, std::string>>& outputs) {
  std::error_code ec;
  for (std::size_t k = 0; k < outputs.size(); ++k)
    for (std::size_t l = 0; l < k && !outputs[k].second.empty(); ++l)
      if (fs::weakly_canonical(outputs[k].second, ec) == fs::weakly_canonical(outputs[l].second, ec))
        throw ConfigError("", "named for two outputs, " + outputs[l].first + " and " + outputs[k].first,
                          outputs[k].second);
}

}  // namespace

void saveOpenCvCalibration(const std::string& path, const CalibrationResult& r, const CalibrationTarget& t) {
  saveOpenCvCameraYaml(path, r.K, r.D, r.image_size, [&](cv::FileStorage& fs) {
    fs << "board_width" << t.board.width << "board_height" << t.board.height;
    fs << "square_size" << t.square_m << "flags" << r.flags;
    fs << "avg_reprojection_error" << r.opencv.rms_px;
    fs << "per_view_reprojection_errors" << cv::Mat(r.opencv.per_view_rms_px).t();
  });
}

namespace {

// Every output is checked before anything is read; returns the report's path (beside the XML).
std::string checkCalibrationOutputs(const CalibrateOptions& o) {
  checkOutputFile(o.xml_out, o.force);
  const std::string report_path =
      (fs::path(o.xml_out).has_parent_path() ? fs::path(o.xml_out).parent_path() : fs::path(".")) /
      "calibration-report.json";
  if (!o.yaml_out.empty()) checkOutputFile(o.yaml_out, o.force);
  checkOutputFile(report_path, o.force);
  requireDistinct(
      {{"the camera XML (-o)", o.xml_out}, {"the report", report_path}, {"the OpenCV YAML (--yaml)", o.yaml_out}});
  return report_path;
}

// The target's corners in every image of the input (all of one size, returned in `size`); the
// images without it go to `rejected`.
std::vector<CalibrationView> detectViews(const CalibrateOptions& o, std::vector<std::string>& rejected,
                                         cv::Size& size) {
  ImageSequence seq(o.input);
  std::vector<CalibrationView> views;
  SequenceFrame f;
  std::size_t images = 0;
  std::vector<std::string> unusable;  // files that do not decode as 8-bit images
  while (seq.next(f)) {
    if (f.status != FrameStatus::ok) {
      if (f.status != FrameStatus::missing) unusable.push_back(f.file + ": " + f.reason);
      if (o.log) o.log(f.file + ": skipped (" + toString(f.status) + (f.reason.empty() ? "" : ": " + f.reason) + ")");
      continue;
    }
    ++images;
    const cv::Size s(static_cast<int>(f.image.getWidth()), static_cast<int>(f.image.getHeight()));
    if (size.area() == 0) size = s;
    if (s != size)
      throw ConfigError("",
                        "image is " + std::to_string(s.width) + "x" + std::to_string(s.height) + " but the first was " +
                            std::to_string(size.width) + "x" + std::to_string(size.height) + ": one camera, one size",
                        seq.fileOf(f.index));
    const cv::Mat grey(s, CV_8UC1, f.image.bitmap);
    auto pts = detectTarget(grey, o.target);
    if (pts.empty()) {
      rejected.push_back(f.file);
      if (o.log) o.log(f.file + ": target not found, skipped");
      continue;
    }
    views.push_back(CalibrationView{f.file, pts});
  }
  if (images == 0)
    throw ConfigError("",
                      "no readable images" + (unusable.empty() ? std::string()
                                                               : " (" + std::to_string(unusable.size()) +
                                                                     " files, the first " + unusable.front() + ")"),
                      o.input);
  if (views.empty())
    throw ConfigError("",
                      "the " + std::string(toString(o.target.pattern)) + " " + std::to_string(o.target.board.width) +
                          "x" + std::to_string(o.target.board.height) + " was found in none of " +
                          std::to_string(images) +
                          " images (check --pattern and --board: inner corners of a chessboard)",
                      o.input);
  return views;
}

// calibration-report.json: the three models, their residuals, per view and the angle of view.
nlohmann::ordered_json calibrationReport(const CalibrateOptions& o, const CalibrationResult& r, const cv::Size& size,
                                         double hfov, double vfov) {
  nlohmann::ordered_json j;
  j["platoon_version"] = kVersion;
  j["input"] = o.input;
  j["image_width"] = size.width;
  j["image_height"] = size.height;
  j["pattern"] = toString(o.target.pattern);
  j["board"] = std::to_string(o.target.board.width) + "x" + std::to_string(o.target.board.height);
  j["square_size_m"] = o.target.square_m;
  j["views_used"] = r.view_names.size();
  j["views_rejected"] = r.rejected_views;
  j["rms_px"] = {{"opencv_k1k2p1p2k3", r.opencv.rms_px},
                 {"visp_without_distortion", r.visp_plain_fit.rms_px},
                 {"visp_with_distortion", r.visp_distorted_fit.rms_px}};
  j["opencv"] = {{"fx", r.K.at<double>(0, 0)},
                 {"fy", r.K.at<double>(1, 1)},
                 {"cx", r.K.at<double>(0, 2)},
                 {"cy", r.K.at<double>(1, 2)},
                 {"distortion_k1_k2_p1_p2_k3", std::vector<double>(r.D.begin<double>(), r.D.end<double>())}};
  j["visp_without_distortion"] = {{"px", r.visp_plain.get_px()},
                                  {"py", r.visp_plain.get_py()},
                                  {"u0", r.visp_plain.get_u0()},
                                  {"v0", r.visp_plain.get_v0()}};
  j["visp_with_distortion"] = {{"px", r.visp_distorted.get_px()},   {"py", r.visp_distorted.get_py()},
                               {"u0", r.visp_distorted.get_u0()},   {"v0", r.visp_distorted.get_v0()},
                               {"kud", r.visp_distorted.get_kud()}, {"kdu", r.visp_distorted.get_kdu()}};
  nlohmann::ordered_json per = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < r.view_names.size(); ++k)
    per.push_back({{"view", r.view_names[k]},
                   {"rms_px", r.opencv.per_view_rms_px[k]},
                   {"outlier", static_cast<bool>(r.outlier_views[k])}});
  j["per_view"] = per;
  j["aov_horizontal_deg"] = rad2deg(hfov);
  j["aov_vertical_deg"] = rad2deg(vfov);
  j["beta_con_deg"] = o.beta_con_deg;
  j["beta_con_fits_half_aov"] = o.beta_con_deg <= 0.5 * rad2deg(hfov) + 1e-3;
  if (o.marker_size_m > 0.0 && o.range_m > 0.0) {
    j["marker_size_m"] = o.marker_size_m;
    j["range_m"] = o.range_m;
    j["marker_size_px_at_range"] = r.visp_plain.get_px() * o.marker_size_m / o.range_m;
  }
  return j;
}

// The same for a person: a few lines of text.
std::string calibrationSummary(const CalibrateOptions& o, const CalibrationResult& r, double hfov, double vfov,
                               bool beta_con_fits) {
  std::ostringstream t;
  char line[256];
  std::snprintf(line, sizeof line, "views               %zu used, %zu without the target\n", r.view_names.size(),
                r.rejected_views.size());
  t << line;
  std::snprintf(line, sizeof line,
                "RMS reprojection    OpenCV (k1 k2 p1 p2 k3) %.3f px, ViSP without distortion %.3f px, ViSP with "
                "kud/kdu %.3f px\n",
                r.opencv.rms_px, r.visp_plain_fit.rms_px, r.visp_distorted_fit.rms_px);
  t << line;
  std::snprintf(line, sizeof line,
                "OpenCV              fx %.2f fy %.2f cx %.2f cy %.2f  k1 %.4f k2 %.4f p1 %.5f p2 %.5f k3 %.4f\n",
                r.K.at<double>(0, 0), r.K.at<double>(1, 1), r.K.at<double>(0, 2), r.K.at<double>(1, 2),
                r.D.at<double>(0), r.D.at<double>(1), r.D.at<double>(2), r.D.at<double>(3), r.D.at<double>(4));
  t << line;
  std::snprintf(line, sizeof line, "ViSP with kud/kdu   px %.2f py %.2f u0 %.2f v0 %.2f  kud %.4f kdu %.4f\n",
                r.visp_distorted.get_px(), r.visp_distorted.get_py(), r.visp_distorted.get_u0(),
                r.visp_distorted.get_v0(), r.visp_distorted.get_kud(), r.visp_distorted.get_kdu());
  t << line;
  for (std::size_t k = 0; k < r.view_names.size(); ++k)
    if (r.outlier_views[k])
      t << "outlier view        " << r.view_names[k] << " (" << r.opencv.per_view_rms_px[k]
        << " px, > 3x the median)\n";
  std::snprintf(
      line, sizeof line,
      "angle of view       %.1f deg horizontal, %.1f deg vertical; beta_con %.1f deg %s half the AoV (%.1f deg)\n",
      rad2deg(hfov), rad2deg(vfov), o.beta_con_deg, beta_con_fits ? "fits in" : "does NOT fit in", 0.5 * rad2deg(hfov));
  t << line;
  if (o.marker_size_m > 0.0 && o.range_m > 0.0) {
    const double marker_px = r.visp_plain.get_px() * o.marker_size_m / o.range_m;
    if (marker_px > 0.0) {
      std::snprintf(line, sizeof line, "marker              %.3f m at %.2f m is %.1f px wide\n", o.marker_size_m,
                    o.range_m, marker_px);
      t << line;
    }
  }
  return t.str();
}

// The <additional_information> of the camera XML: how it was calibrated.
std::string calibrationInfo(const CalibrateOptions& o, const CalibrationResult& r) {
  std::ostringstream info;
  info << "<calibration><images>" << r.view_names.size() << "</images><pattern>" << toString(o.target.pattern) << " "
       << o.target.board.width << "x" << o.target.board.height << ", " << o.target.square_m << " m</pattern>"
       << "<rms_px_without_distortion>" << r.visp_plain_fit.rms_px << "</rms_px_without_distortion>"
       << "<rms_px_with_distortion>" << r.visp_distorted_fit.rms_px << "</rms_px_with_distortion></calibration>";
  return info.str();
}

}  // namespace

CalibrateOutcome runCalibration(const CalibrateOptions& o) {
  validateTarget(o.target);
  const std::string report_path = checkCalibrationOutputs(o);
  std::vector<std::string> rejected;
  cv::Size size;
  const std::vector<CalibrationView> views = detectViews(o, rejected, size);
  CalibrationResult r;
  try {
    r = calibrate(views, size, o.target, o.fix_aspect_ratio);
  } catch (const ConfigError& e) {
    throw ConfigError("", e.reason(), o.input);
  }
  r.rejected_views = rejected;

  const auto [hfov, vfov] = angleOfView(r.visp_distorted, size);
  const nlohmann::ordered_json j = calibrationReport(o, r, size, hfov, vfov);
  const std::string text = calibrationSummary(o, r, hfov, vfov, j["beta_con_fits_half_aov"].get<bool>());
  saveCameraXml(o.xml_out, r.visp_plain, r.visp_distorted, static_cast<unsigned>(size.width),
                static_cast<unsigned>(size.height), o.camera_name, calibrationInfo(o, r));
  if (!o.yaml_out.empty()) saveOpenCvCalibration(o.yaml_out, r, o.target);
  writeTextFile(report_path, j.dump(2) + "\n");
  return CalibrateOutcome{r, text, report_path};
}

}  // namespace platoon
