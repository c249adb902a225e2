#include "platoon/perception/sphere_tracker.hpp"


#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpSphere.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

namespace platoon {
namespace {

double sample(const vpImage<unsigned char>& I, double u, double v) {
  const double uc = std::clamp(u, 0.0, I.getWidth() - 1.001), vc = std::clamp(v, 0.0, I.getHeight() - 1.001);
  const int u0 = static_cast<int>(uc), v0 = static_cast<int>(vc);
  const double a = uc - u0, b = vc - v0;
  const unsigned char* r0 = I[v0] + u0;
  const unsigned char* r1 = I[v0 + 1] + u0;
  return (1 - b) * ((1 - a) * r0[0] + a * r0[1]) + b * ((1 - a) * r1[0] + a * r1[1]);
}

struct Blob {
  double u{0}, v{0}, radius{0};
  double reach{0};  // from the centroid to the farthest bounding-box corner [px]
  bool touches_border{false};
};

struct EllipseFit {
  bool ok{false};
  cv::RotatedRect box;
  double a{0}, b{0};    // semi-axes [px], a >= b
  double ca{1}, sa{0};  // major-axis direction
  double rms{0};        // over `scored`
  std::vector<double> residuals;  // radial distance of each scored point to the ellipse [px]
};

// Fits `points` (cv::fitEllipseDirect) and scores `scored` (default: the same points).
EllipseFit fitEllipse(const std::vector<cv::Point2f>& points, const std::vector<cv::Point2f>* scored = nullptr) {
  EllipseFit f;
  if (points.size() < 5) return f;
  f.box = cv::fitEllipseDirect(points);
  f.a = 0.5 * std::max(f.box.size.width, f.box.size.height);
  f.b = 0.5 * std::min(f.box.size.width, f.box.size.height);
  if (!(f.a > 1.0 && f.b > 0.5 && f.a < 1e4)) return f;
  const double ang = (f.box.size.width >= f.box.size.height ? f.box.angle : f.box.angle + 90.0) * kPi / 180.0;
  f.ca = std::cos(ang), f.sa = std::sin(ang);
  double ss = 0.0;
  const std::vector<cv::Point2f>& pts = scored ? *scored : points;
  for (const cv::Point2f& p : pts) {
    const double x = (p.x - f.box.center.x) * f.ca + (p.y - f.box.center.y) * f.sa;
    const double y = -(p.x - f.box.center.x) * f.sa + (p.y - f.box.center.y) * f.ca;
    const double rho = std::hypot(x, y);
    const double r_el = rho > 0.0 ? 1.0 / std::sqrt(std::pow(x / rho / f.a, 2) + std::pow(y / rho / f.b, 2)) : f.a;
    f.residuals.push_back(std::abs(rho - r_el));
    ss += (rho - r_el) * (rho - r_el);
  }
  f.rms = std::sqrt(ss / static_cast<double>(pts.size()));
  f.ok = true;
  return f;
}

}  // namespace

SphereTracker::SphereTracker(const CameraModel& camera, const CameraMount& mount, const MarkerSpec& marker,
                             const TrackerOptions& options)
    : camera_(camera), mount_(mount), marker_(marker), opt_(options) {}

MarkerMeasurement SphereTracker::track(const vpImage<unsigned char>& I) {
  const int W = static_cast<int>(I.getWidth()), H = static_cast<int>(I.getHeight());
  MarkerMeasurement m;
  if (have_last_) {
    const double half = 2.0 * last_radius_ + 30.0;
    m = trackIn(I, std::max(0, static_cast<int>(last_u_ - half)), std::max(0, static_cast<int>(last_v_ - half)),
                std::min(W - 1, static_cast<int>(last_u_ + half)), std::min(H - 1, static_cast<int>(last_v_ + half)));
  }
  if (!m.valid()) m = trackIn(I, 0, 0, W - 1, H - 1);  // (re-)acquire on the whole image
  have_last_ = m.valid();
  return m;
}

MarkerMeasurement SphereTracker::trackIn(const vpImage<unsigned char>& I, int left, int top, int right, int bottom) {
  MarkerMeasurement out;
  const int W = static_cast<int>(I.getWidth()), H = static_cast<int>(I.getHeight());
  const cv::Mat full(H, W, CV_8UC1, const_cast<unsigned char*>(I.bitmap));
  const cv::Rect rect(left, top, right - left + 1, bottom - top + 1);
  const cv::Mat roi = full(rect);

  // 1. Bright blobs.
  cv::Mat bin, labels, stats, centroids;
  cv::threshold(roi, bin, 0, 255, cv::THRESH_BINARY | cv::THRESH_OTSU);
  // Otsu always splits something: on a frame of noise alone the two classes barely differ.
  if (cv::mean(roi, bin)[0] - cv::mean(roi, ~bin)[0] < opt_.min_contrast) return out;  // not_found
  const int n = cv::connectedComponentsWithStats(bin, labels, stats, centroids, 8, CV_32S);
  Blob best;
  double best_area = 0.0;
  for (int k = 1; k < n; ++k) {
    const double area = stats.at<int>(k, cv::CC_STAT_AREA);
    const int bw = stats.at<int>(k, cv::CC_STAT_WIDTH), bh = stats.at<int>(k, cv::CC_STAT_HEIGHT);
    if (area < opt_.min_area_px || area <= best_area) continue;
    const double fill = area / (static_cast<double>(bw) * bh);
    // Loose: spheres further ahead may merge into the blob; the outline fit judges the shape.
    if (fill < 0.3 || std::max(bw, bh) > 4 * std::min(bw, bh)) continue;
    const int bx = left + stats.at<int>(k, cv::CC_STAT_LEFT), by = top + stats.at<int>(k, cv::CC_STAT_TOP);
    best_area = area;
    best.u = left + centroids.at<double>(k, 0);
    best.v = top + centroids.at<double>(k, 1);
    best.radius = std::sqrt(area / kPi);
    best.reach = std::max(std::hypot(best.u - bx, best.v - by), std::hypot(bx + bw - best.u, by + bh - best.v)) + 1.0;
    const int mgn = opt_.border_margin_px;
    best.touches_border = bx <= mgn || by <= mgn || bx + bw - 1 >= W - 1 - mgn || by + bh - 1 >= H - 1 - mgn;
  }
  if (best_area == 0.0) return out;  // not_found
  out.u = best.u, out.v = best.v;
  if (best.touches_border) {
    out.status = TrackStatus::cut_by_border;
    return out;
  }

  // 2. Sub-pixel outline along rays.
  const int rays = std::clamp(static_cast<int>(2.0 * kPi * best.radius), 32, 180);
  std::vector<cv::Point2f> edge;
  const double step = 0.2;
  for (int k = 0; k < rays; ++k) {
    const double th = 2.0 * kPi * k / rays, du = std::cos(th), dv = std::sin(th);
    auto prof = [&](double r) { return sample(I, best.u + r * du, best.v + r * dv); };
    // The blob may be only the lit part of the sphere (Otsu can fall inside its shaded side), so
    // look well beyond it: background past r_out, edge = outermost crossing of a low level.
    const double r_out = best.reach + 4.0;
    double bg = 0.0;
    for (double r = r_out; r <= r_out + 1.0 + 1e-9; r += 0.5) bg += prof(r) / 3.0;
    double peak = bg;
    for (double r = 0.0; r < r_out; r += 1.0) peak = std::max(peak, prof(r));
    const double low = bg + 0.25 * (peak - bg);
    double e = -1.0;
    for (double r = r_out; r > step; r -= step)
      if (prof(r - step) >= low && prof(r) < low) {
        e = r - step * (low - prof(r)) / (prof(r - step) - prof(r));
        break;
      }
    if (e < 0.0 || !(peak - bg > 10.0)) continue;
    // Limb brightness: the inside profile extrapolated linearly to the edge from 1.5 and 2.5 px in
    // (clear of the edge pixel's own blur, which reaches about 1 px in). A shaded sphere darkens
    // towards its limb; taking the inside level as is would put the edge too far in.
    const double i1 = prof(e - 1.5), i2 = prof(std::max(0.0, e - 2.5));
    const double limb = std::clamp(i1 - 1.5 * std::max(0.0, i2 - i1), bg + 0.3 * (i1 - bg), i1);
    if (!(limb - bg > 5.0)) continue;
    // Edge = where the covered fraction integrates to: r_a + integral of min(1, (I - bg)/(limb - bg)).
    // Exact for a box-filtered edge, unlike a level crossing on interpolated pixels.
    const double ra = e - 2.0, rb = e + 2.5;
    double covered = 0.0;
    for (double r = ra + 0.5 * step; r < rb; r += step)
      covered += step * std::clamp((prof(r) - bg) / (limb - bg), 0.0, 1.0);
    e = ra + covered;
    edge.emplace_back(static_cast<float>(best.u + e * du), static_cast<float>(best.v + e * dv));
  }
  if (static_cast<int>(edge.size()) < rays * 3 / 4) {
    out.status = TrackStatus::implausible_shape;
    return out;
  }

  // 3. Ellipse fit. A sphere further ahead that peeks out behind the predecessor's merges into the
  //    same blob and bends part of the outline; then a RANSAC over 5-point fits finds the dominant
  //    ellipse and the fit is redone on its inliers.
  const std::size_t all_points = edge.size();
  EllipseFit fit = fitEllipse(edge);
  // A clean outline in sigma = 2 noise fits to about 0.1-0.2 px; a bump from a merged sphere shows
  // as a larger residual long before it is rejected, and would bias the fit: look for consensus.
  if (!(fit.rms < 0.3)) {
    std::mt19937 rng(12345);  // deterministic: the same frame gives the same answer
    std::uniform_int_distribution<std::size_t> pick(0, edge.size() - 1);
    std::vector<cv::Point2f> consensus;
    // Adaptive RANSAC: stop once a clean 5-point sample was drawn with probability 0.999 given the
    // best inlier ratio w so far, N = log(0.001) / log(1 - w^5), and at 60 draws at most.
    double needed = 60.0;
    for (int it = 0; it < 60 && it < needed; ++it) {
      std::vector<cv::Point2f> five;
      for (int k = 0; k < 5; ++k) five.push_back(edge[pick(rng)]);
      const EllipseFit trial = fitEllipse(five, &edge);
      if (!trial.ok) continue;
      std::vector<cv::Point2f> inliers;
      for (std::size_t k = 0; k < edge.size(); ++k)
        if (trial.residuals[k] < 0.35) inliers.push_back(edge[k]);
      if (inliers.size() > consensus.size()) {
        consensus.swap(inliers);
        const double w5 = std::pow(static_cast<double>(consensus.size()) / static_cast<double>(edge.size()), 5.0);
        needed = w5 >= 1.0 ? 0.0 : std::log(0.001) / std::log(1.0 - w5);
      }
    }
    if (consensus.size() >= all_points / 2) {
      edge.swap(consensus);
      fit = fitEllipse(edge);
    }
  }
  if (!fit.ok || !(fit.rms < opt_.max_fit_rms_px) || edge.size() < all_points / 2) {
    out.status = TrackStatus::implausible_shape;
    return out;
  }
  const cv::RotatedRect& el = fit.box;
  const double a = fit.a, bmin = fit.b, ca = fit.ca, sa = fit.sa, rms = fit.rms;

  // 4. The cone through the major-axis ends.
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  vpPixelMeterConversion::convertPoint(camera_.cam, el.center.x + a * ca, el.center.y + a * sa, x1, y1);
  vpPixelMeterConversion::convertPoint(camera_.cam, el.center.x - a * ca, el.center.y - a * sa, x2, y2);
  const double n1 = std::sqrt(x1 * x1 + y1 * y1 + 1.0), n2 = std::sqrt(x2 * x2 + y2 * y2 + 1.0);
  const double cos2a = std::clamp((x1 * x2 + y1 * y2 + 1.0) / (n1 * n2), -1.0, 1.0);
  const double half_angle = 0.5 * std::acos(cos2a);
  if (!(half_angle > 0.0)) {
    out.status = TrackStatus::implausible_shape;
    return out;
  }
  const double D = marker_.sphere_radius_m / std::sin(half_angle);
  double ax = x1 / n1 + x2 / n2, ay = y1 / n1 + y2 / n2, az = 1.0 / n1 + 1.0 / n2;
  const double an = std::sqrt(ax * ax + ay * ay + az * az);
  ax *= D / an, ay *= D / an, az *= D / an;

  // The sphere this predicts must have the minor axis we saw.
  vpSphere predicted(ax, ay, az, marker_.sphere_radius_m);
  predicted.track(vpHomogeneousMatrix());
  vpImagePoint pc;
  double n20 = 0, n11 = 0, n02 = 0;
  vpMeterPixelConversion::convertEllipse(camera_.cam, predicted, pc, n20, n11, n02);
  const double tr = n20 + n02, det = n20 * n02 - n11 * n11;
  const double minor_pred = 2.0 * std::sqrt(std::max(0.0, 0.5 * tr - std::sqrt(std::max(0.0, 0.25 * tr * tr - det))));
  if (std::abs(bmin - minor_pred) > std::max(0.5, opt_.max_minor_axis_error * minor_pred)) {
    out.status = TrackStatus::implausible_shape;
    return out;
  }

  out.marker_x = ax, out.marker_y = ay, out.marker_z = az;
  out.u = pc.get_u(), out.v = pc.get_v();
  if (!(std::hypot(ax, az) < camera_.range_m)) {
    out.status = TrackStatus::out_of_range;
    return out;
  }
  const RangeBearing rb = predecessorFromMarkerCentre(ax, ay, az, mount_, marker_);
  out.status = TrackStatus::ok;
  out.range = rb.range;
  out.bearing = rb.bearing;
  out.quality = std::clamp(1.0 - rms / opt_.max_fit_rms_px, 0.0, 1.0) * static_cast<double>(edge.size()) / rays;
  last_u_ = el.center.x, last_v_ = el.center.y, last_radius_ = a;
  return out;
}

}  // namespace platoon
