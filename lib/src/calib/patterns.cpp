#include "platoon/calib/patterns.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "platoon/core/config_error.hpp"
#include "platoon/render/textures.hpp"

namespace platoon {
namespace {

int px(double metres, double dpi) { return static_cast<int>(std::lround(metres / 0.0254 * dpi)); }

// Checked before anything is allocated, in metres so that no pixel count can overflow.
void requirePrintable(double width_m, double height_m, double dpi, const std::string& size_field) {
  if (!(dpi > 0.0 && std::isfinite(dpi))) throw ConfigError("--dpi", "must be > 0");
  const double side_m = kMaxPatternSidePx * 0.0254 / dpi;
  if (!(width_m <= side_m && height_m <= side_m))
    throw ConfigError(size_field, "the pattern would be wider than " + std::to_string(kMaxPatternSidePx) +
                                      " px at this --dpi (a side of at most " + std::to_string(side_m) + " m)");
}

}  // namespace

cv::Mat makeTargetImage(const CalibrationTarget& t, double dpi, double margin_m) {
  validateTarget(t);
  requirePrintable(2 * margin_m + (t.board.width + 1) * t.square_m, 2 * margin_m + (t.board.height + 1) * t.square_m,
                   dpi, "--square");
  const int m = px(margin_m, dpi), s = px(t.square_m, dpi);
  if (t.pattern == PatternType::chessboard) {
    // Square edges at rounded cumulative positions: the printed board has its stated size exactly.
    const int cols = t.board.width + 1, rows = t.board.height + 1;
    auto edge = [&](int k) { return px(margin_m + k * t.square_m, dpi); };
    cv::Mat img(px(2 * margin_m + rows * t.square_m, dpi), px(2 * margin_m + cols * t.square_m, dpi), CV_8UC1,
                cv::Scalar(255));
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c)
        if ((r + c) % 2 == 0) img(cv::Rect(edge(c), edge(r), edge(c + 1) - edge(c), edge(r + 1) - edge(r))).setTo(0);
    return img;
  }
  const auto pts = targetPoints(t);
  double w = 0, h = 0;
  for (const auto& p : pts) w = std::max(w, static_cast<double>(p.x)), h = std::max(h, static_cast<double>(p.y));
  const int radius = std::max(1, s / 4);
  cv::Mat img(px(h, dpi) + 2 * (m + radius), px(w, dpi) + 2 * (m + radius), CV_8UC1, cv::Scalar(255));
  for (const auto& p : pts)
    cv::circle(img, cv::Point(m + radius + px(p.x, dpi), m + radius + px(p.y, dpi)), radius, cv::Scalar(0), cv::FILLED,
               cv::LINE_AA);
  return img;
}

cv::Mat makeAprilTagImage(TagFamily family, int id, double tag_size_m, double dpi, double margin_m) {
  if (!(tag_size_m > 0.0)) throw ConfigError("--tag-size", "must be > 0");
  AprilTagBitmap probe;
  try {
    probe = aprilTagTexture(family, id, 1);
  } catch (const ConfigError& e) {  // reported under the scenario's key: give the option's
    throw ConfigError("--tag-id", e.reason());
  }
  const double side_m = probe.plateSize(tag_size_m) + 2 * margin_m;  // the caption adds a few mm below
  requirePrintable(side_m, side_m, dpi, "--tag-size");
  const int module = std::max(1, px(tag_size_m / probe.width_at_border, dpi));
  const AprilTagBitmap tag = aprilTagTexture(family, id, module);
  const int m = px(margin_m, dpi), caption = std::max(24, px(0.008, dpi));
  const int side = static_cast<int>(tag.texture.getWidth());
  cv::Mat img(side + 2 * m + caption, side + 2 * m, CV_8UC1, cv::Scalar(255));
  for (int r = 0; r < side; ++r)
    for (int c = 0; c < side; ++c) img.at<unsigned char>(m + r, m + c) = tag.texture[r][c];
  char text[128];
  std::snprintf(text, sizeof text, "tag%s id %d, black square %.1f mm", toString(family), id,
                1000.0 * module * probe.width_at_border * 0.0254 / dpi);
  const double scale = caption / 40.0;
  cv::putText(img, text, cv::Point(m, side + m + static_cast<int>(caption * 0.75)), cv::FONT_HERSHEY_SIMPLEX, scale,
              cv::Scalar(0), std::max(1, static_cast<int>(scale * 1.5)));
  return img;
}

}  // namespace platoon
