#include "platoon/io/output/run_view.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace platoon {
namespace {

const cv::Scalar kBackground(38, 38, 38), kGrid(58, 58, 58), kTrail(150, 150, 150), kView(110, 110, 110),
    kDesired(200, 200, 0), kText(235, 235, 235), kFunnel(80, 80, 230), kCursor(0, 200, 255);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Point toPoint(const cv::Point2d& p) {
  return {static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))};
}

void text(cv::Mat& frame, const std::string& s, cv::Point at, double scale, const cv::Scalar& colour) {
  cv::putText(frame, s, at, kFont, scale, colour, 1, cv::LINE_AA);
}

// The four corners of a body of length l and width w centred on pose p: front left, rear left,
// rear right, front right.
std::vector<cv::Point> bodyCorners(const TopViewMapping& m, const Pose2& p, double l, double w) {
  const double c = std::cos(p.phi), s = std::sin(p.phi);
  std::vector<cv::Point> out;
  for (const auto& [a, b] : {std::pair{0.5, 0.5}, {-0.5, 0.5}, {-0.5, -0.5}, {0.5, -0.5}})
    out.push_back(toPoint(m.toPixel(p.x + a * l * c - b * w * s, p.y + a * l * s + b * w * c)));
  return out;
}

// Points of the arc of radius r around (x, y) from heading phi - half to phi + half.
std::vector<cv::Point> arc(const TopViewMapping& m, double x, double y, double phi, double half, double r) {
  std::vector<cv::Point> out;
  const int n = 24;
  for (int k = 0; k <= n; ++k) {
    const double a = phi - half + 2.0 * half * k / n;
    out.push_back(toPoint(m.toPixel(x + r * std::cos(a), y + r * std::sin(a))));
  }
  return out;
}

// A round number of metres near a quarter of the view, for the scale bar.
double scaleBarLength(double span_m) {
  for (double l : {0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0})
    if (l >= 0.2 * span_m) return l;
  return 100.0;
}

// `image` resized to `size`: halved by area averaging while it stays at least twice as large (fast
// and alias-free at integer factors), then interpolated (OpenCV's area resize at a non-integer
// factor costs ten times more).
cv::Mat shrink(const cv::Mat& image, cv::Size size) {
  cv::Mat out = image;
  while (out.cols >= 2 * size.width && out.rows >= 2 * size.height) {
    cv::Mat half;
    cv::resize(out, half, cv::Size(out.cols / 2, out.rows / 2), 0.0, 0.0, cv::INTER_AREA);
    out = half;
  }
  if (out.size() != size) {
    cv::Mat sized;
    cv::resize(out, sized, size, 0.0, 0.0, cv::INTER_LINEAR);
    out = sized;
  } else if (out.data == image.data) {
    out = image.clone();
  }
  return out;
}

}  // namespace

const char* toString(FollowerState state) {
  switch (state) {
    case FollowerState::inside: return "inside";
    case FollowerState::near_bound: return "near_bound";
    case FollowerState::outside: return "outside";
    case FollowerState::lost: return "lost";
  }
  return "?";
}

FollowerState followerState(const FollowerStep& f, const PpcController& law, double t) {
  if (f.mode != FollowerMode::tracking) return FollowerState::lost;
  const double e_d = f.truth.range - law.spec().d_des, e_beta = f.truth.bearing;
  const FunnelBounds d = law.funnelD().at(t), beta = law.funnelBeta().at(t);
  if (!d.contains(e_d) || !beta.contains(e_beta)) return FollowerState::outside;
  const auto near = [](const FunnelBounds& b, double e) { return e > 0.9 * b.upper || e < 0.9 * b.lower; };
  return near(d, e_d) || near(beta, e_beta) ? FollowerState::near_bound : FollowerState::inside;
}

cv::Scalar stateColour(FollowerState state) {
  switch (state) {
    case FollowerState::inside: return {70, 190, 70};
    case FollowerState::near_bound: return {0, 170, 255};
    case FollowerState::outside: return {40, 40, 235};
    case FollowerState::lost: return {200, 90, 200};
  }
  return {255, 255, 255};
}

cv::Scalar leaderColour() { return {230, 150, 40}; }

TopView::TopView(const TopViewConfig& config) : config_(config) {}

void TopView::add(const PlatoonStep& step) {
  t_ = step.t;
  poses_.resize(step.followers.size() + 1);
  poses_[0] = step.leader;
  for (const FollowerStep& f : step.followers) poses_[f.follower] = f.pose;
  trails_.resize(poses_.size());
  double x_min = poses_[0].x, x_max = x_min, y_min = poses_[0].y, y_max = y_min;
  for (std::size_t k = 0; k < poses_.size(); ++k) {
    if (!std::isfinite(poses_[k].x) || !std::isfinite(poses_[k].y)) continue;  // a diverged run: not drawn
    trails_[k].push_back({step.t, poses_[k].x, poses_[k].y});
    while (trails_[k].front().t < step.t - config_.trail_s) trails_[k].pop_front();
    x_min = std::min(x_min, poses_[k].x), x_max = std::max(x_max, poses_[k].x);
    y_min = std::min(y_min, poses_[k].y), y_max = std::max(y_max, poses_[k].y);
  }
  if (!std::isfinite(x_min + x_max + y_min + y_max)) x_min = x_max = y_min = y_max = 0.0;
  const cv::Rect& r = config_.region;
  mapping_ = TopViewMapping{0.5 * (x_min + x_max), 0.5 * (y_min + y_max), std::min(r.width, r.height) / config_.span_m,
                            r.x + 0.5 * r.width, r.y + 0.5 * r.height};
}

void TopView::draw(cv::Mat& frame, const std::vector<FollowerState>& states) const {
  const cv::Rect& r = config_.region;
  cv::Mat f = frame(r);  // drawing is clipped to the region
  f.setTo(kBackground);
  TopViewMapping m = mapping_;
  m.origin_u_px -= r.x, m.origin_v_px -= r.y;
  // A 1 m grid fixed to the world, so that motion shows even when the view follows the platoon.
  const double half_w = 0.5 * r.width / m.px_per_m, half_h = 0.5 * r.height / m.px_per_m;
  for (double x = std::ceil(m.centre_x_m - half_w); x <= m.centre_x_m + half_w; x += 1.0)
    cv::line(f, toPoint(m.toPixel(x, m.centre_y_m - half_h)), toPoint(m.toPixel(x, m.centre_y_m + half_h)), kGrid);
  for (double y = std::ceil(m.centre_y_m - half_h); y <= m.centre_y_m + half_h; y += 1.0)
    cv::line(f, toPoint(m.toPixel(m.centre_x_m - half_w, y)), toPoint(m.toPixel(m.centre_x_m + half_w, y)), kGrid);

  for (const auto& trail : trails_) {
    std::vector<cv::Point> line;
    for (const TrailPoint& p : trail) line.push_back(toPoint(m.toPixel(p.x, p.y)));
    cv::polylines(f, line, false, kTrail, 1, cv::LINE_AA);
  }
  const double half_aov = 0.5 * config_.camera.horizontalAov(), range = config_.camera.range_m;
  for (std::size_t i = 1; i < poses_.size(); ++i) {
    const Pose2& p = poses_[i];
    const double cx = p.x + config_.mount.forward_m * std::cos(p.phi),
                 cy = p.y + config_.mount.forward_m * std::sin(p.phi);
    std::vector<cv::Point> wedge = arc(m, cx, cy, p.phi, half_aov, range);
    wedge.insert(wedge.begin(), toPoint(m.toPixel(cx, cy)));
    cv::polylines(f, wedge, true, kView, 1, cv::LINE_AA);
    cv::polylines(f, arc(m, p.x, p.y, p.phi, half_aov, config_.d_des), false, kDesired, 1, cv::LINE_AA);
  }
  for (std::size_t k = 0; k < poses_.size(); ++k) {
    const FollowerState state = k > 0 && k <= states.size() ? states[k - 1] : FollowerState::inside;
    const std::vector<cv::Point> body = bodyCorners(m, poses_[k], config_.body_length_m, config_.body_width_m);
    cv::fillConvexPoly(f, body, k == 0 ? leaderColour() : stateColour(state), cv::LINE_8);
    cv::line(f, body[0], body[3], kText, 1);  // the front face
    const double label = 0.5 * std::hypot(config_.body_length_m, config_.body_width_m) + 0.06;
    text(f, std::to_string(k), toPoint(m.toPixel(poses_[k].x + label, poses_[k].y + label)), 0.45, kText);
  }

  char s[64];
  std::snprintf(s, sizeof s, "t = %.2f s", t_);
  text(f, s, {10, 22}, 0.6, kText);
  const double bar = scaleBarLength(config_.span_m);
  const cv::Point b0(12, r.height - 14), b1(b0.x + static_cast<int>(std::lround(bar * m.px_per_m)), b0.y);
  cv::line(f, b0, b1, kText, 2);
  std::snprintf(s, sizeof s, "%g m", bar);
  text(f, s, {b0.x, b0.y - 6}, 0.45, kText);
  int y = 22;
  for (const FollowerState st :
       {FollowerState::inside, FollowerState::near_bound, FollowerState::outside, FollowerState::lost}) {
    cv::rectangle(f, cv::Rect(r.width - 120, y - 9, 10, 10), stateColour(st), cv::FILLED);
    text(f, toString(st), {r.width - 104, y}, 0.4, kText);
    y += 16;
  }
}

std::vector<cv::Rect> mosaicRegions(const cv::Rect& area, std::size_t n) {
  std::vector<cv::Rect> out;
  if (n == 0) return out;
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  const int rows = static_cast<int>((n + cols - 1) / cols);
  const int w = std::min(area.width / cols, area.height / rows * 4 / 3), h = w * 3 / 4;
  const int x0 = area.x + (area.width - cols * w) / 2, y0 = area.y + (area.height - rows * h) / 2;
  for (std::size_t k = 0; k < n; ++k)
    out.emplace_back(x0 + static_cast<int>(k % cols) * w, y0 + static_cast<int>(k / cols) * h, w, h);
  return out;
}

void drawCamera(cv::Mat& frame, const cv::Rect& region, const CameraTile& tile) {
  const vpImage<unsigned char>& I = *tile.image;
  const cv::Mat grey(static_cast<int>(I.getHeight()), static_cast<int>(I.getWidth()), CV_8UC1,
                     const_cast<unsigned char*>(I.bitmap));
  cv::Mat small = shrink(grey, region.size());
  const double sx = static_cast<double>(region.width) / grey.cols, sy = static_cast<double>(region.height) / grey.rows;
  const PixelWindow read = tile.read.within(grey.cols, grey.rows);
  const bool whole = read.left == 0 && read.top == 0 && read.right == grey.cols && read.bottom == grey.rows;
  cv::Rect fresh;
  if (!whole) {  // what this frame did not read is the last whole frame's: dimmed
    fresh = cv::Rect(cv::Point(static_cast<int>(read.left * sx), static_cast<int>(read.top * sy)),
                     cv::Point(static_cast<int>(std::ceil(read.right * sx)),
                               static_cast<int>(std::ceil(read.bottom * sy)))) &
            cv::Rect(0, 0, region.width, region.height);
    cv::Mat keep = small(fresh).clone();
    small.convertTo(small, -1, 0.45);
    keep.copyTo(small(fresh));
  }
  cv::Mat out = frame(region);
  cv::cvtColor(small, out, cv::COLOR_GRAY2BGR);
  if (!whole) cv::rectangle(out, fresh, cv::Scalar(0, 200, 255), 1);

  const MarkerMeasurement& m = tile.measured;
  const cv::Scalar colour = m.valid() ? cv::Scalar(0, 220, 0) : cv::Scalar(0, 0, 255);
  const ImageOutline& o = m.outline;
  if (o.shape == ImageOutline::Shape::ellipse) {
    cv::ellipse(out,
                cv::RotatedRect(
                    cv::Point2f(static_cast<float>(o.u * sx), static_cast<float>(o.v * sy)),
                    cv::Size2f(static_cast<float>(2 * o.semi_major * sx), static_cast<float>(2 * o.semi_minor * sy)),
                    static_cast<float>(rad2deg(o.angle))),
                colour, 1, cv::LINE_AA);
  } else if (o.shape == ImageOutline::Shape::quad) {
    std::vector<cv::Point> quad;
    for (const auto& c : o.corners) quad.push_back(toPoint({c[0] * sx, c[1] * sy}));
    cv::polylines(out, quad, true, colour, 1, cv::LINE_AA);
  }
  char s[96];
  const std::string who = tile.follower > 0 ? std::to_string(tile.follower) + ": " : "";
  if (m.status == TrackStatus::ok || m.status == TrackStatus::out_of_range)
    std::snprintf(s, sizeof s, "%s%s d %.3f m b %+.2f deg", who.c_str(), toString(m.status), m.range,
                  rad2deg(m.bearing));
  else
    std::snprintf(s, sizeof s, "%s%s", who.c_str(), toString(m.status));
  const double scale = std::clamp(region.width / 560.0, 0.32, 0.6);
  cv::rectangle(out, cv::Rect(0, 0, region.width, static_cast<int>(30 * scale) + 4), cv::Scalar(0, 0, 0), cv::FILLED);
  text(out, s, {4, static_cast<int>(24 * scale)}, scale, m.valid() ? kText : cv::Scalar(120, 120, 255));
  if (!tile.caption.empty()) text(out, tile.caption, {4, region.height - 6}, scale, cv::Scalar(0, 200, 255));
}

FunnelStrip::FunnelStrip(const cv::Rect& region, const PpcController& law, double duration_s, const std::string& title)
    : region_(region), duration_s_(duration_s > 0.0 ? duration_s : 1.0), strip_(region.size(), CV_8UC3, kBackground) {
  const int half = region.width / 2, top = 22, bottom = 16, left = 52, right = 10;
  const Funnel& fd = law.funnelD();
  const Funnel& fb = law.funnelBeta();
  d_ = Panel{cv::Rect(left, top, half - left - right, region.height - top - bottom), -fd.m_lower, fd.m_upper};
  beta_ = Panel{cv::Rect(half + left, top, half - left - right, region.height - top - bottom), -rad2deg(fb.m_lower),
                rad2deg(fb.m_upper)};
  for (const Panel* p : {&d_, &beta_}) {
    cv::rectangle(strip_, p->box, kGrid, 1);
    cv::line(strip_, toPoint(toPixel(*p, 0.0, 0.0)), toPoint(toPixel(*p, duration_s_, 0.0)), kGrid);
    char s[32];
    std::snprintf(s, sizeof s, "%+.2f", p->upper);
    text(strip_, s, {p->box.x - 50, p->box.y + 10}, 0.38, kText);
    std::snprintf(s, sizeof s, "%+.2f", p->lower);
    text(strip_, s, {p->box.x - 50, p->box.y + p->box.height}, 0.38, kText);
    std::snprintf(s, sizeof s, "%.0f s", duration_s_);
    text(strip_, s, {p->box.x + p->box.width - 30, p->box.y + p->box.height + 13}, 0.38, kText);
  }
  // The funnels over the whole run: Mu rho(t) above, -Ml rho(t) below.
  std::vector<cv::Point> du, dl, bu, bl;
  const int n = 200;
  for (int k = 0; k <= n; ++k) {
    const double t = duration_s_ * k / n;
    const FunnelBounds d = fd.at(t), b = fb.at(t);
    du.push_back(toPoint(toPixel(d_, t, d.upper))), dl.push_back(toPoint(toPixel(d_, t, d.lower)));
    bu.push_back(toPoint(toPixel(beta_, t, rad2deg(b.upper)))),
        bl.push_back(toPoint(toPixel(beta_, t, rad2deg(b.lower))));
  }
  for (const auto* line : {&du, &dl, &bu, &bl}) cv::polylines(strip_, *line, false, kFunnel, 1, cv::LINE_AA);
  text(strip_, title + ": e_d [m]", {d_.box.x, 15}, 0.45, kText);
  text(strip_, title + ": e_beta [deg]", {beta_.box.x, 15}, 0.45, kText);
}

cv::Point2d FunnelStrip::toPixel(const Panel& p, double t, double e) const {
  const double x = p.box.x + p.box.width * std::clamp(t / duration_s_, 0.0, 1.0);
  const double y = p.box.y + p.box.height * (1.0 - (std::clamp(e, p.lower, p.upper) - p.lower) / (p.upper - p.lower));
  return {x, y};
}

void FunnelStrip::add(double t, double e_d, double e_beta) {
  const double b = rad2deg(e_beta);
  const bool finite = std::isfinite(e_d) && std::isfinite(b);
  if (finite && have_last_) {
    cv::line(strip_, toPoint(toPixel(d_, last_t_, last_e_d_)), toPoint(toPixel(d_, t, e_d)), kText, 1, cv::LINE_AA);
    cv::line(strip_, toPoint(toPixel(beta_, last_t_, last_e_beta_)), toPoint(toPixel(beta_, t, b)), kText, 1,
             cv::LINE_AA);
  }
  have_last_ = finite;
  last_t_ = t, last_e_d_ = e_d, last_e_beta_ = b;
}

void FunnelStrip::draw(cv::Mat& frame, double t) const {
  cv::Mat out = frame(region_);
  strip_.copyTo(out);
  for (const Panel* p : {&d_, &beta_}) {
    const int x = static_cast<int>(std::lround(toPixel(*p, t, 0.0).x));
    cv::line(out, {x, p->box.y}, {x, p->box.y + p->box.height}, kCursor, 1);
  }
}

}  // namespace platoon
