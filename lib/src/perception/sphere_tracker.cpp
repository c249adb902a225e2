#include "platoon/perception/sphere_tracker.hpp"

#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpSphere.h>

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "platoon/core/config_error.hpp"
#include "linear_image.hpp"

namespace platoon {
namespace {

constexpr int kDecimation = 4;         // candidate search on 4x4 blocks
constexpr int kPreselect = 20;          // blobs looked at cheaply per tracker.max_candidates
constexpr int kVerified = 20;           // round blobs verified per tracker.max_candidates
constexpr double kSurroundFloor = 4.0;  // added to the surround's deviation: noise and fine texture [grey levels]
constexpr double kMaxRoughness = 0.06;  // interior residual to smooth shading, relative to its brightness
constexpr double kMinRadialGradient = 24.0;  // Sobel response of an outline point [grey levels x 8 / px]
constexpr int kCircleCandidates = 4;    // gradient circles looked at per tracker.max_candidates
constexpr double kRowSlackPx = 16.0;    // image rows a candidate may lie off the sphere's expected row [px]

struct EllipseFit {
  bool ok{false};
  cv::RotatedRect box;
  double a{0}, b{0};    // semi-axes [px], a >= b
  double ca{1}, sa{0};  // major-axis direction
  double rms{0};        // over `scored`
  std::vector<double> residuals;  // signed radial distance of each scored point to the ellipse [px], > 0 outside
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
    f.residuals.push_back(rho - r_el);
    ss += (rho - r_el) * (rho - r_el);
  }
  f.rms = std::sqrt(ss / static_cast<double>(pts.size()));
  f.ok = true;
  return f;
}

// The dominant ellipse of an outline that a merged sphere or the mast bends in places: RANSAC over
// 5-point fits, then the fit redone on the consensus. Leaves `edge` as is if no consensus of half.
EllipseFit robustFit(std::vector<cv::Point2f>& edge) {
  EllipseFit fit = fitEllipse(edge);
  // A clean outline in sigma = 2 noise fits to about 0.1-0.2 px; a bump shows as a larger residual
  // long before the fit is rejected, and would bias it.
  if (fit.ok && fit.rms < 0.3) return fit;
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
      if (std::abs(trial.residuals[k]) < 0.35) inliers.push_back(edge[k]);
    if (inliers.size() > consensus.size()) {
      consensus.swap(inliers);
      const double w5 = std::pow(static_cast<double>(consensus.size()) / static_cast<double>(edge.size()), 5.0);
      needed = w5 >= 1.0 ? 0.0 : std::log(0.001) / std::log(1.0 - w5);
    }
  }
  if (consensus.size() < edge.size() / 2) return fit;
  edge.swap(consensus);
  return fitEllipse(edge);
}

struct Outline {
  std::vector<cv::Point2f> edge;
  int rays{0}, border_rays{0};     // rays cast; rays that reached the border before an edge
};

// Step 2: the sphere's outline along rays from (u, v), searched between r_in and r_out [px]: the
// first strong edge; with a `prior` ellipse centred at (u, v), the strongest edge near it instead
// (the terminator of a sphere lit from the side, or its highlight, lies further in).
Outline castRays(const LinearImage& L, double u, double v, double radius, double r_in, double r_out,
                 const EllipseFit* prior, int rays = 0) {
  Outline o;
  o.rays = rays > 0 ? rays : std::clamp(static_cast<int>(2.0 * kPi * radius), 32, 120);
  const double coarse = std::clamp(radius / 20.0, 0.5, 1.0), step = 0.2;
  std::vector<double> p;
  for (int k = 0; k < o.rays; ++k) {
    const double th = 2.0 * kPi * k / o.rays, du = std::cos(th), dv = std::sin(th);
    auto prof = [&](double r) { return L(u + r * du, v + r * dv); };
    // Coarse profile up to the border; the first strong edge (at least half the ray's strongest)
    // is this sphere's: a door or a sphere further ahead lies beyond it. Either sign: the shaded
    // limb may be darker than a white wall behind it.
    p.clear();
    double reach = r_out + 3.5;
    for (double r = r_in; r <= r_out + 3.5; r += coarse) {
      if (!L.inside(u + r * du, v + r * dv)) {
        reach = r;
        break;
      }
      p.push_back(prof(r));
    }
    double step_max = 0.0;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) step_max = std::max(step_max, std::abs(p[i - 1] - p[i + 1]));
    double e = -1.0;
    if (prior) {
      const double c = std::cos(th) * prior->ca + std::sin(th) * prior->sa, sn = -std::cos(th) * prior->sa + std::sin(th) * prior->ca;
      const double expected = 1.0 / std::sqrt(std::pow(c / prior->a, 2) + std::pow(sn / prior->b, 2));
      const double window = 0.2 * prior->a + 2.0;
      double best = 4.0;
      for (std::size_t i = 1; i + 1 < p.size(); ++i) {
        const double r = r_in + coarse * static_cast<double>(i), here = std::abs(p[i - 1] - p[i + 1]);
        if (std::abs(r - expected) <= window && here > best) best = here, e = r;
      }
    } else {
      for (std::size_t i = 1; i + 1 < p.size() && step_max > 4.0; ++i) {
        const double here = std::abs(p[i - 1] - p[i + 1]);
        const double prev = i >= 2 ? std::abs(p[i - 2] - p[i]) : 0.0, next = i + 2 < p.size() ? std::abs(p[i] - p[i + 2]) : 0.0;
        if (here >= 0.5 * step_max && here >= prev && here >= next) {
          e = r_in + coarse * static_cast<double>(i);
          break;
        }
      }
    }
    if (e < 0.0 || e > r_out || e + 3.5 > reach) {
      if (reach < r_out + 3.5 && (e < 0.0 || e + 3.5 > reach)) ++o.border_rays;
      continue;
    }
    const double bg = (prof(e + 2.5) + prof(e + 3.0) + prof(e + 3.5)) / 3.0;
    // Limb brightness: the inside profile extrapolated linearly to the edge from 1.5 and 2.5 px in
    // (clear of the edge pixel's own blur, which reaches about 1 px in). A shaded sphere darkens
    // towards its limb; taking the inside level as is would put the edge too far in.
    const double i1 = prof(std::max(0.0, e - 1.5)), i2 = prof(std::max(0.0, e - 2.5));
    const double darker = i1 - 1.5 * std::max(0.0, i2 - i1);
    const double limb = i1 > bg ? std::clamp(darker, bg + 0.3 * (i1 - bg), i1) : std::max(0.0, darker);
    if (!(std::abs(limb - bg) > 4.0)) continue;
    // Edge = where the covered fraction integrates to: r_a + integral of min(1, (I - bg)/(limb - bg)).
    const double ra = std::max(0.0, e - 2.0), rb = e + 2.5;
    double covered = 0.0;
    for (double r = ra + 0.5 * step; r < rb; r += step)
      covered += step * std::clamp((prof(r) - bg) / (limb - bg), 0.0, 1.0);
    const double edge = ra + covered;
    o.edge.emplace_back(static_cast<float>(u + edge * du), static_cast<float>(v + edge * dv));
  }
  return o;
}

// Image radius of a sphere of radius R at distance D seen on the optical axis [px].
double imageRadius(double px, double R, double D) { return px * std::tan(std::asin(std::min(0.99, R / D))); }

}  // namespace

SphereTracker::SphereTracker(const CameraModel& camera, const CameraMount& mount, const MarkerSpec& marker,
                             const TrackerOptions& options)
    : camera_(camera), mount_(mount), marker_(marker), opt_(options), response_(CameraResponse::parse(options.response)) {
  if (!(options.min_range_m > marker.sphere_radius_m && options.min_range_m < camera.range_m))
    throw ConfigError("tracker.min_range_m", "must be greater than the sphere radius and less than the camera range");
  if (options.max_candidates < 1) throw ConfigError("tracker.max_candidates", "must be >= 1");
  // Off the optical axis the image grows (about 1 / cos^2 of the angle): 1.5x at 35 deg.
  min_radius_px_ = 0.8 * imageRadius(camera.cam.get_px(), marker.sphere_radius_m, 1.5 * camera.range_m);
  max_radius_px_ = 1.5 * imageRadius(camera.cam.get_px(), marker.sphere_radius_m, options.min_range_m);
}

MarkerMeasurement SphereTracker::track(const vpImage<unsigned char>& I) {
  auto measured = [](const MarkerMeasurement& m) {
    return m.status == TrackStatus::ok || m.status == TrackStatus::out_of_range;
  };
  double major = 0.0;
  MarkerMeasurement m;
  if (have_last_) m = verify(I, last_, major);
  if (!measured(m)) {
    // Whole frame: the largest verified sphere is the nearest, the predecessor.
    m = MarkerMeasurement{};
    major = 0.0;
    bool outline_seen = false;
    std::vector<Candidate> verified;
    for (const Candidate& c : candidates(I)) {
      // The same sphere again, at another scale or position, or a blob around it; or one too
      // small to be nearer than the largest sphere verified so far.
      bool seen = c.radius < 0.6 * major;
      for (const Candidate& v : verified) seen = seen || std::hypot(c.u - v.u, c.v - v.v) < std::max(v.radius, c.radius);
      if (seen) continue;
      double a = 0.0;
      const MarkerMeasurement r = verify(I, c, a);
      // Beyond the gate a sphere is small and clutter imitates it (knuckles, far specks in real
      // footage): a sphere is reported out_of_range only when it was tracked there from inside.
      if (r.status == TrackStatus::out_of_range) continue;
      if (measured(r) || r.status == TrackStatus::cut_by_border) {
        verified.push_back(Candidate{r.u, r.v, a, c.score});
        if (a > major) major = a, m = r;
      } else if (major == 0.0 && r.status == TrackStatus::implausible_shape && !outline_seen) {
        outline_seen = true, m = r;
      }
    }
  }
  have_last_ = measured(m);
  if (have_last_) last_ = Candidate{m.u, m.v, major, 0.0};
  return m;
}

std::vector<SphereTracker::Candidate> SphereTracker::candidates(const vpImage<unsigned char>& I) {
  const int W = static_cast<int>(I.getWidth()) / kDecimation, H = static_cast<int>(I.getHeight()) / kDecimation;
  std::vector<Candidate> out;
  if (W < 3 || H < 3) return out;
  decimated_.assign(static_cast<std::size_t>(W * H), 0);
  for (int y = 0; y < H * kDecimation; ++y) {
    const unsigned char* row = I[y];
    int* d = &decimated_[static_cast<std::size_t>((y / kDecimation) * W)];
    for (int x = 0; x < W; ++x, row += kDecimation) d[x] += row[0] + row[1] + row[2] + row[3];
  }
  // Integral images of the block means and of their squares.
  const int W1 = W + 1;
  integral_.assign(static_cast<std::size_t>(W1 * (H + 1)), 0.0);
  integral_sq_.assign(static_cast<std::size_t>(W1 * (H + 1)), 0.0);
  for (int y = 0; y < H; ++y) {
    double acc = 0.0, acc_sq = 0.0;
    for (int x = 0; x < W; ++x) {
      const double g = decimated_[static_cast<std::size_t>(y * W + x)] / double(kDecimation * kDecimation);
      acc += g, acc_sq += g * g;
      const std::size_t at = static_cast<std::size_t>((y + 1) * W1 + x + 1), up = static_cast<std::size_t>(y * W1 + x + 1);
      integral_[at] = integral_[up] + acc;
      integral_sq_[at] = integral_sq_[up] + acc_sq;
    }
  }
  // Sum, sum of squares and count of the blocks in [x - h, x + h] x [y - h, y + h], clipped.
  auto box = [&](int x, int y, int h, double& sum, double& sq, double& n) {
    const int x0 = std::max(0, x - h), y0 = std::max(0, y - h), x1 = std::min(W, x + h + 1), y1 = std::min(H, y + h + 1);
    const std::size_t a = static_cast<std::size_t>(y1 * W1 + x1), b = static_cast<std::size_t>(y0 * W1 + x1),
                      c = static_cast<std::size_t>(y1 * W1 + x0), d = static_cast<std::size_t>(y0 * W1 + x0);
    sum = integral_[a] - integral_[b] - integral_[c] + integral_[d];
    sq = integral_sq_[a] - integral_sq_[b] - integral_sq_[c] + integral_sq_[d];
    n = static_cast<double>((x1 - x0) * (y1 - y0));
  };
  // Scales: box half-sizes h (decimated px) whose box has about the area of the sphere's disc.
  std::vector<int> halves;
  for (double r = min_radius_px_; r < max_radius_px_ * 1.2; r *= 1.35) {
    const int h = std::max(1, static_cast<int>(std::lround(0.89 * r / kDecimation)));
    if (halves.empty() || h > halves.back()) halves.push_back(h);
  }
  // Per scale on a grid of pitch about h / 2 (a blob of half-size h needs no finer centre to start its
  // outline search), local maxima on that grid; the same blob at other scales is merged below.
  const std::size_t N = static_cast<std::size_t>(W * H);
  response_map_.resize(N);
  for (const int h : halves) {
    const int pitch = std::max(1, (h + 2) / 2);
    for (int y = 0; y < H; y += pitch)
      for (int x = 0; x < W; x += pitch) {
        float& score = response_map_[static_cast<std::size_t>(y * W + x)];
        score = 0.0f;
        double si = 0, qi = 0, ni = 0, so = 0, qo = 0, no = 0;
        box(x, y, h, si, qi, ni);
        box(x, y, 2 * h, so, qo, no);
        if (no - ni < 1.0) continue;
        // A sphere differs from its surround in brightness (lit against a dark wall) or in its
        // own variation (shaded from above against a wall of its mean brightness), or both.
        const double inner = si / ni, ring = (so - si) / (no - ni);
        const double inner_var = std::max(0.0, qi / ni - inner * inner), step = std::abs(inner - ring);
        if (step < opt_.min_contrast && inner_var < (opt_.min_contrast - step) * (opt_.min_contrast - step)) continue;
        const double contrast = step + std::sqrt(inner_var);
        // Over the surround's own variation: a blob on a quiet surround stands out, a door's
        // corner or a floor tile among its neighbours does not.
        const double ring_sd = std::sqrt(std::max(0.0, (qo - qi) / (no - ni) - ring * ring));
        score = static_cast<float>(contrast / (ring_sd + kSurroundFloor));
      }
    for (int y = 0; y < H; y += pitch)
      for (int x = 0; x < W; x += pitch) {
        const float r = response_map_[static_cast<std::size_t>(y * W + x)];
        if (!(r > 0.0f)) continue;
        bool peak = true;
        for (int dy = -pitch; dy <= pitch && peak; dy += pitch)
          for (int dx = -pitch; dx <= pitch && peak; dx += pitch) {
            const int xx = x + dx, yy = y + dy;
            if ((dx == 0 && dy == 0) || xx < 0 || yy < 0 || xx >= W || yy >= H) continue;
            const float o = response_map_[static_cast<std::size_t>(yy * W + xx)];
            peak = o < r || (o == r && (dy > 0 || (dy == 0 && dx > 0)));  // a plateau: its first point
          }
        const double cu = kDecimation * x + 0.5 * (kDecimation - 1), cv_ = kDecimation * y + 0.5 * (kDecimation - 1);
        const double radius = h * kDecimation / 0.89;
        double slack = 0.0;
        if (peak && std::abs(cv_ - markerRow(radius, slack)) <= slack) out.push_back(Candidate{cu, cv_, radius, r});
      }
  }
  std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  // The same blob at neighbouring scales or positions: keep the strongest. (Not across distant
  // scales: a door or a body around a sphere is another blob.)
  std::vector<Candidate> kept;
  for (const Candidate& c : out) {
    bool dup = false;
    for (const Candidate& k : kept)
      dup = dup || (std::hypot(c.u - k.u, c.v - k.v) < 0.5 * std::max(c.radius, k.radius) &&
                    std::max(c.radius, k.radius) < 1.6 * std::min(c.radius, k.radius));
    if (!dup) kept.push_back(c);
    if (static_cast<int>(kept.size()) >= kPreselect * opt_.max_candidates) break;
  }
  // Circles of strong radial gradient on the expected rows: a sphere in front of a door or a wall
  // as bright as it has no brightness step for the box response, but it has an outline.
  for (const Candidate& c : circleCandidates(I)) {
    bool dup = false;
    for (const Candidate& k : kept)
      dup = dup || (std::hypot(c.u - k.u, c.v - k.v) < 0.3 * std::max(c.radius, k.radius) &&
                    std::max(c.radius, k.radius) < 1.3 * std::min(c.radius, k.radius));
    if (!dup) kept.push_back(c);
  }
  // A cheap look at the outline of each (16 rays, one ellipse fit): round blobs first. A floor tile
  // or a door corner may stand out more than a sphere in front of the predecessor's body, but its
  // outline is not an ellipse.
  const LinearImage L{I, response_.table()};
  std::vector<std::pair<double, Candidate>> round;
  for (const Candidate& c : kept) {
    Outline o = castRays(L, c.u, c.v, c.radius, 0.25 * c.radius, 2.2 * c.radius + 6.0, nullptr, 16);
    if (o.edge.size() < 8) continue;
    const EllipseFit f = fitEllipse(o.edge);
    if (!f.ok) continue;
    // Residual relative to the size, over the better 3/4 of the points (the mast, a merged sphere).
    std::vector<double> r;
    for (double x : f.residuals) r.push_back(std::abs(x));
    std::sort(r.begin(), r.end());
    const double spread = r[r.size() * 3 / 4] / f.a;
    if (spread < 0.25) round.emplace_back(spread, c);
  }
  std::stable_sort(round.begin(), round.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Candidate> chosen;
  for (const auto& rc : round) {
    if (static_cast<int>(chosen.size()) >= kVerified * opt_.max_candidates) break;
    chosen.push_back(rc.second);
  }
  return chosen;
}

std::vector<SphereTracker::Candidate> SphereTracker::circleCandidates(const vpImage<unsigned char>& I) {
  const cv::Mat view(static_cast<int>(I.getHeight()), static_cast<int>(I.getWidth()), CV_8UC1,
                     const_cast<unsigned char*>(I.bitmap));
  cv::GaussianBlur(view, smoothed_, cv::Size(5, 5), 1.5);
  cv::Sobel(smoothed_, gx_, CV_16S, 1, 0);
  cv::Sobel(smoothed_, gy_, CV_16S, 0, 1);
  const int W = view.cols, H = view.rows;
  constexpr int kAngles = 24, kMinRadial = 10;  // samples on a circle; radial ones a candidate needs
  double cs[kAngles], sn[kAngles];
  for (int k = 0; k < kAngles; ++k) cs[k] = std::cos(2.0 * kPi * k / kAngles), sn[k] = std::sin(2.0 * kPi * k / kAngles);
  std::vector<Candidate> all;
  // Spheres within the range gate only: the vote fires on small arcs (knuckles, cable loops) too,
  // and a sphere beyond the gate is small enough for the box response.
  const double smallest = 0.9 * imageRadius(camera_.cam.get_px(), marker_.sphere_radius_m, camera_.range_m);
  for (double r = std::max(3.0, smallest); r <= max_radius_px_; r *= 1.1) {
    const double pitch = std::max(1.5, r / 5.0);
    double slack = 0.0;
    const double row = markerRow(r, slack);
    for (double v = std::max(r, row - slack); v <= std::min(H - 1 - r, row + slack); v += pitch)
      for (double u = r; u <= W - 1 - r; u += pitch) {
        // Samples on the circle where the gradient is strong and points along the radius (either
        // way: the limb may be darker than a white door behind it); a straight edge crosses a
        // circle at few such points.
        int radial = 0, k = 0;
        double strength = 0.0;
        for (; k < kAngles && radial + kAngles - k >= kMinRadial; ++k) {
          const int x = static_cast<int>(u + r * cs[k] + 0.5), y = static_cast<int>(v + r * sn[k] + 0.5);
          const double gx = gx_.at<short>(y, x), gy = gy_.at<short>(y, x);
          const double gr = std::abs(gx * cs[k] + gy * sn[k]), gt = std::abs(-gx * sn[k] + gy * cs[k]);
          if (gr > kMinRadialGradient && gr > 2.0 * gt) ++radial, strength += gr;
        }
        if (k == kAngles && radial >= kMinRadial) all.push_back(Candidate{u, v, r, radial + strength / (radial * 1e4)});
      }
  }
  std::sort(all.begin(), all.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  std::vector<Candidate> kept;
  for (const Candidate& c : all) {
    if (static_cast<int>(kept.size()) >= kCircleCandidates * opt_.max_candidates) break;
    bool dup = false;
    for (const Candidate& k : kept)
      dup = dup || (std::hypot(c.u - k.u, c.v - k.v) < 0.5 * std::max(c.radius, k.radius) &&
                    std::max(c.radius, k.radius) < 1.5 * std::min(c.radius, k.radius));
    if (!dup) kept.push_back(c);
  }
  return kept;
}

double SphereTracker::markerRow(double radius, double& slack) const {
  // The camera is level and the sphere's centre sits at a known height, so the centre of a sphere
  // of image radius r lies about py (h_camera - h_marker) r / (px R) below the principal point (an
  // estimate: r is coarse and grows off axis, hence the slack proportional to the offset and to r;
  // the constant covers a camera pitched by a few degrees).
  const double offset = camera_.cam.get_py() * (mount_.height_m - marker_.height_m) * radius /
                        (camera_.cam.get_px() * marker_.sphere_radius_m);
  slack = 0.5 * std::abs(offset) + radius + kRowSlackPx;
  return camera_.cam.get_v0() + offset;
}

MarkerMeasurement SphereTracker::verify(const vpImage<unsigned char>& I, const Candidate& c, double& major_px) const {
  MarkerMeasurement out;
  out.u = c.u, out.v = c.v;
  major_px = 0.0;
  const LinearImage L{I, response_.table()};
  const int W = static_cast<int>(I.getWidth()), H = static_cast<int>(I.getHeight());

  // Steps 2 and 3, up to three times: the candidate centre is coarse; the next pass starts at the
  // fitted one.
  double cu = c.u, cv_ = c.v, radius = c.radius, r_in = 0.25 * c.radius, r_out = 2.2 * c.radius + 6.0;
  Outline o;
  std::vector<cv::Point2f> found;  // every outline point of the last pass, before RANSAC
  EllipseFit fit;
  std::size_t all_points = 0;
  for (int pass = 0; pass < 3; ++pass) {
    o = castRays(L, cu, cv_, radius, r_in, r_out, pass > 0 ? &fit : nullptr);
    const int in_image = o.rays - o.border_rays;
    all_points = o.edge.size();
    found = o.edge;
    // Not a closed outline: nothing sphere-like here.
    // (Looser on the first pass, from the coarse candidate centre; a closed outline that opens up
    // from the fitted centre is not a sphere's.)
    if (in_image < o.rays / 3 || static_cast<int>(all_points) < in_image * (pass == 0 ? 2 : 3) / 4) {
      if (pass > 0) out.status = TrackStatus::implausible_shape;
      return out;
    }
    fit = robustFit(o.edge);
    if (!fit.ok || fit.a > 2.0 * max_radius_px_) return out;
    if (pass > 0 && !(fit.rms < 3.0 * opt_.max_fit_rms_px)) {  // far from an ellipse: no further pass
      out.status = TrackStatus::implausible_shape;
      return out;
    }
    const double moved = std::hypot(fit.box.center.x - cu, fit.box.center.y - cv_);
    cu = fit.box.center.x, cv_ = fit.box.center.y, radius = fit.a;
    r_in = 0.5 * fit.b, r_out = 1.25 * fit.a + 3.0;
    // The coverage integral does not need the rays to start exactly at the centre.
    if (moved < 1.0 && all_points == o.edge.size()) break;
  }
  out.u = cu, out.v = cv_;
  out.status = TrackStatus::implausible_shape;
  if (!(fit.rms < opt_.max_fit_rms_px) || o.edge.size() < all_points / 2) return out;
  // Outline points well inside the ellipse: a half-disc or a D shape, not a sphere partly hidden
  // behind by what is further away.
  std::size_t inside = 0;
  for (double r : fitEllipse(o.edge, &found).residuals) inside += r < -1.0 ? 1 : 0;
  const cv::RotatedRect& el = fit.box;
  const double a = fit.a, bmin = fit.b, ca = fit.ca, sa = fit.sa;

  // Shading, on interior samples in normalized ellipse coordinates: a lit sphere varies smoothly
  // (centre against the ring, or one side of the ring against the other); a lamp, a tile or a
  // panel is flat, a ring is dark inside.
  auto interior = [&](double rho, double th) {
    const double x = rho * a * std::cos(th), y = rho * bmin * std::sin(th);
    return L(el.center.x + x * ca - y * sa, el.center.y + x * sa + y * ca);
  };
  double centre = interior(0.0, 0.0);
  for (int k = 0; k < 6; ++k) centre += interior(0.3, kPi * k / 3.0);
  centre /= 7.0;
  double sectors[8] = {};
  for (int k = 0; k < 8; ++k) {
    for (double rho : {0.5, 0.6, 0.7})
      for (int j = 0; j < 2; ++j) sectors[k] += interior(rho, 2.0 * kPi * (k + 0.25 + 0.5 * j) / 8.0) / 6.0;
  }
  const double smax = *std::max_element(sectors, sectors + 8), smin = *std::min_element(sectors, sectors + 8);
  double smean = 0.0;
  for (double s : sectors) smean += s / 8.0;
  const double level = std::max(centre, smax);
  const double shading = std::max(std::abs(centre - smean), smax - smin);
  // A ring or a hole is darker inside than all around; a lit sphere's centre is not (it lies
  // between its lit and its shaded side, or is the brightest).
  if (centre < 0.3 * smax || centre < 0.8 * smin || shading < 0.08 * level) return out;
  if (inside > all_points / 5) return out;
  // A lit sphere's interior is smooth shading: a quadratic in the ellipse coordinates fits it to
  // about the noise; a face, a print or a textured blob leaves features behind.
  {
    cv::Mat A(0, 6, CV_64F), b(0, 1, CV_64F);
    for (double rho = 0.0; rho <= 0.71; rho += 0.1)
      for (int k = 0, n = rho > 0.0 ? std::max(6, static_cast<int>(rho * 40)) : 1; k < n; ++k) {
        const double th = 2.0 * kPi * k / n, x = rho * std::cos(th), y = rho * std::sin(th);
        const double row[6] = {1.0, x, y, x * x, x * y, y * y};
        A.push_back(cv::Mat(1, 6, CV_64F, const_cast<double*>(row)));
        b.push_back(interior(rho, th));
      }
    cv::Mat coef;
    cv::solve(A, b, coef, cv::DECOMP_SVD);
    const double rough = cv::norm(A * coef - b) / std::sqrt(static_cast<double>(A.rows));
    if (rough > kMaxRoughness * level + 2.0) return out;
  }

  // Step 4. The cone through the major-axis ends.
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  vpPixelMeterConversion::convertPoint(camera_.cam, el.center.x + a * ca, el.center.y + a * sa, x1, y1);
  vpPixelMeterConversion::convertPoint(camera_.cam, el.center.x - a * ca, el.center.y - a * sa, x2, y2);
  const double n1 = std::sqrt(x1 * x1 + y1 * y1 + 1.0), n2 = std::sqrt(x2 * x2 + y2 * y2 + 1.0);
  const double cos2a = std::clamp((x1 * x2 + y1 * y2 + 1.0) / (n1 * n2), -1.0, 1.0);
  const double half_angle = 0.5 * std::acos(cos2a);
  if (!(half_angle > 0.0)) return out;
  const double D = marker_.sphere_radius_m / std::sin(half_angle);
  // Within the sizes searched for: between min_range_m and 1.5x the range gate.
  if (!(D > 0.8 * opt_.min_range_m && D < 1.5 * camera_.range_m)) return out;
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
  if (std::abs(bmin - minor_pred) > std::max(0.5, opt_.max_minor_axis_error * minor_pred)) return out;

  // A verified outline that touches the border is a cut sphere.
  const double mgn = opt_.border_margin_px;
  const double ext_u = std::sqrt(a * a * ca * ca + bmin * bmin * sa * sa), ext_v = std::sqrt(a * a * sa * sa + bmin * bmin * ca * ca);
  if (el.center.x - ext_u < mgn || el.center.y - ext_v < mgn || el.center.x + ext_u > W - 1 - mgn ||
      el.center.y + ext_v > H - 1 - mgn) {
    major_px = a;
    out.status = TrackStatus::cut_by_border;
    return out;
  }

  major_px = a;
  out.marker_x = ax, out.marker_y = ay, out.marker_z = az;
  out.u = pc.get_u(), out.v = pc.get_v();
  const RangeBearing rb = predecessorFromMarkerCentre(ax, ay, az, mount_, marker_);
  out.range = rb.range;
  out.bearing = rb.bearing;
  out.quality = std::clamp(1.0 - fit.rms / opt_.max_fit_rms_px, 0.0, 1.0) * static_cast<double>(o.edge.size()) / o.rays;
  out.status = std::hypot(ax, az) < camera_.range_m ? TrackStatus::ok : TrackStatus::out_of_range;
  return out;
}

}  // namespace platoon
