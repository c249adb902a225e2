#include "platoon/perception/sphere_tracker.hpp"

#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/core/vpSphere.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>

#include "linear_image.hpp"
#include "platoon/core/config_error.hpp"

namespace platoon {
namespace {

constexpr int kDecimation = 4;               // candidate search on 4x4 blocks
constexpr int kPreselect = 20;               // blobs looked at cheaply per tracker.max_candidates
constexpr int kVerified = 20;                // round blobs verified per tracker.max_candidates
constexpr double kSurroundFloor = 4.0;       // added to the surround's deviation: noise and fine texture [grey levels]
constexpr double kMaxRoughness = 0.06;       // interior residual to smooth shading, relative to its brightness
constexpr double kMinRadialGradient = 24.0;  // Sobel response of an outline point [grey levels x 8 / px]
constexpr int kGradientOutlines = 4;         // gradient outlines looked at per tracker.max_candidates
constexpr double kRowSlackPx = 16.0;         // image rows a candidate may lie off the sphere's expected row [px]
constexpr double kMinStep = 8.0;             // an outline step along a ray, over the noise [linear grey levels]
constexpr int kHitsPerRay = 3;               // edges kept per ray, from the inside out
constexpr double kInlierPx = 0.5;            // an edge on the fitted outline: within this of it [px]
constexpr int kMaxDraws = 200;               // RANSAC draws at most per outline
constexpr double kTexturedBackground = 0.1;  // background variation over edge contrast: coverageEdge
constexpr double kSmoothInside = 0.5;        // a gradient outline's inside over the outline, at most

struct EllipseFit {
  bool ok{false};
  cv::RotatedRect box;
  double a{0}, b{0};              // semi-axes [px], a >= b
  double ca{1}, sa{0};            // major-axis direction
  double rms{0};                  // over `scored`
  std::vector<double> residuals;  // signed radial distance of each scored point to the ellipse [px], > 0 outside
};

// Signed distance [px] of p from ellipse f along the ray from its centre, > 0 outside.
double radialResidual(const EllipseFit& f, const cv::Point2f& p) {
  const double x = (p.x - f.box.center.x) * f.ca + (p.y - f.box.center.y) * f.sa;
  const double y = -(p.x - f.box.center.x) * f.sa + (p.y - f.box.center.y) * f.ca;
  const double rho = std::hypot(x, y);
  const double r_el = rho > 0.0 ? 1.0 / std::sqrt(std::pow(x / rho / f.a, 2) + std::pow(y / rho / f.b, 2)) : f.a;
  return rho - r_el;
}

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
    const double e = radialResidual(f, p);
    f.residuals.push_back(e);
    ss += e * e;
  }
  f.rms = std::sqrt(ss / static_cast<double>(pts.size()));
  f.ok = true;
  return f;
}

struct Outline {
  std::vector<cv::Point2f> edge;               // the outline point of each ray that has one
  std::vector<std::vector<cv::Point2f>> hits;  // per such ray, its edges from the inside out (edge = one of them)
  std::vector<cv::Point2f> strongest;          // per such ray, its strongest edge
  std::vector<std::vector<float>> strength;    // per hit, its step over the ray's strongest step, (0, 1]
  int rays{0}, border_rays{0};                 // rays cast; rays that reached the border before an edge
};

// The sphere's cone: the rays m (unit vectors, camera frame) through its outline satisfy
// m . c = cos(a), c the unit direction of its centre and sin(a) = R / D. With w = c / cos(a) that is
// linear, m . w = 1: three unknowns, the sphere's image fitted as the camera model predicts it.
struct ConeFit {
  bool ok{false};
  cv::Vec3d c;                // centre direction, unit
  double cos_a{1}, sin_a{0};  // cone half-angle
  double rms{0};              // over the points fitted [px]
  double strength{1};         // mean step of the edges fitted over their rays' strongest, (0, 1]
};

struct OutlineRays {
  std::vector<cv::Vec3d> m;        // per edge, its unit ray
  std::vector<double> px_per_rad;  // per edge, image motion along its ray per radian of cone angle [px]
  std::vector<std::size_t> ray_of;
  std::vector<cv::Point2f> point;
  std::vector<double> weight;  // per edge, its step over its ray's strongest
};

ConeFit fitCone(const OutlineRays& r, const std::vector<std::size_t>& use) {
  ConeFit f;
  if (use.size() < 3) return f;
  cv::Matx33d AtA = cv::Matx33d::zeros();
  cv::Vec3d Atb(0, 0, 0);
  for (std::size_t i : use) {
    AtA += r.m[i] * r.m[i].t();
    Atb += r.m[i];
  }
  cv::Vec3d w;
  if (!cv::solve(AtA, Atb, w, cv::DECOMP_CHOLESKY)) return f;
  const double n = cv::norm(w);
  if (!(n > 1.0 && n < 1e6)) return f;
  f.c = w / n, f.cos_a = 1.0 / n, f.sin_a = std::sqrt(1.0 - f.cos_a * f.cos_a);
  if (!(f.c[2] > 0.0 && f.sin_a > 1e-6)) return f;
  double ss = 0.0;
  for (std::size_t i : use) {
    const double e = (f.cos_a - r.m[i].dot(f.c)) / f.sin_a * r.px_per_rad[i];
    ss += e * e;
  }
  f.rms = std::sqrt(ss / static_cast<double>(use.size()));
  f.ok = true;
  return f;
}

// Signed image distance [px] of edge i from the cone's outline, > 0 outside.
double coneResidual(const ConeFit& f, const OutlineRays& r, std::size_t i) {
  return (f.cos_a - r.m[i].dot(f.c)) / f.sin_a * r.px_per_rad[i];
}

// The sphere's cone through an outline whose rays may have stopped at the wrong edge (a mortar line
// or a door edge just outside a weak limb) or that a merged sphere or the mast bends in places:
// RANSAC over 3-edge cones, each ray contributing any of its edges (scored by their strength), then
// the cone refitted on the
// edge of each ray that lies on the consensus (which becomes o.edge). Rays are cast from (u, v).
// With no consensus of half the rays, the cone of every ray's first edge (its rms says so).
ConeFit robustCone(Outline& o, const vpCameraParameters& cam, double u, double v) {
  OutlineRays r;
  std::vector<std::size_t> first;
  for (std::size_t k = 0; k < o.hits.size(); ++k)
    for (std::size_t j = 0; j < o.hits[k].size(); ++j) {
      const cv::Point2f& p = o.hits[k][j];
      if (j == 0) first.push_back(r.m.size());
      double x = 0, y = 0, x2 = 0, y2 = 0;
      const double du = p.x - u, dv = p.y - v, dn = std::max(1e-9, std::hypot(du, dv));
      vpPixelMeterConversion::convertPoint(cam, p.x, p.y, x, y);
      vpPixelMeterConversion::convertPoint(cam, p.x + du / dn, p.y + dv / dn, x2, y2);
      const cv::Vec3d m = cv::normalize(cv::Vec3d(x, y, 1.0)), m2 = cv::normalize(cv::Vec3d(x2, y2, 1.0));
      r.m.push_back(m);
      r.px_per_rad.push_back(1.0 / std::max(1e-12, cv::norm(m2 - m)));
      r.ray_of.push_back(k);
      r.point.push_back(p);
      r.weight.push_back(o.strength[k][j]);
    }
  ConeFit fit = fitCone(r, first);
  // A clean outline in sigma = 2 noise fits to about 0.1-0.2 px; a bump shows as a larger residual
  // long before the fit is rejected, and would bias it.
  if (first.size() < 5 || (fit.ok && fit.rms < 0.3)) return fit;
  const std::size_t rays = o.hits.size();
  std::vector<double> best(rays);
  // Edges on cone f: per ray the one nearest to it, if within kInlierPx; returns the sum of their
  // weights (the limb is its ray's strongest edge, or nearly, where nothing brighter lies behind).
  auto consensusOf = [&](const ConeFit& f, std::vector<std::size_t>& in) {
    in.clear();
    std::fill(best.begin(), best.end(), 1e9);
    std::vector<std::size_t> pick(rays, r.m.size());
    for (std::size_t i = 0; i < r.m.size(); ++i) {
      const double e = std::abs(coneResidual(f, r, i));
      if (e < kInlierPx && e < best[r.ray_of[i]]) best[r.ray_of[i]] = e, pick[r.ray_of[i]] = i;
    }
    double score = 0.0;
    for (std::size_t i : pick)
      if (i < r.m.size()) in.push_back(i), score += r.weight[i];
    return score;
  };
  std::mt19937 rng(12345);  // deterministic: the same frame gives the same answer
  std::discrete_distribution<std::size_t> any(r.weight.begin(), r.weight.end());  // strong edges first
  std::vector<std::size_t> consensus, trial_in, three(3);
  double best_score = 0.0;
  // Adaptive RANSAC: stop once a clean 3-edge sample was drawn with probability 0.999 given the
  // best inlier ratio w so far, N = log(0.001) / log(1 - w^3), and at kMaxDraws draws at most.
  double needed = kMaxDraws;
  for (int it = 0; it < kMaxDraws && it < needed; ++it) {
    for (std::size_t& i : three) i = any(rng);
    if (r.ray_of[three[0]] == r.ray_of[three[1]] || r.ray_of[three[0]] == r.ray_of[three[2]] ||
        r.ray_of[three[1]] == r.ray_of[three[2]])
      continue;
    const ConeFit trial = fitCone(r, three);
    if (!trial.ok) continue;
    const double score = consensusOf(trial, trial_in);
    if (score > best_score) {
      best_score = score;
      consensus.swap(trial_in);
      const double w3 = std::pow(static_cast<double>(consensus.size()) / static_cast<double>(r.m.size()), 3.0);
      needed = w3 >= 1.0 ? 0.0 : std::log(0.001) / std::log(1.0 - w3);
    }
  }
  if (consensus.size() < rays / 2) return fit;
  ConeFit refit = fitCone(r, consensus);
  if (!refit.ok) return fit;
  consensusOf(refit, trial_in);  // once more on the refitted cone: edges near it may have moved in or out
  if (trial_in.size() >= rays / 2) {
    const ConeFit again = fitCone(r, trial_in);
    if (again.ok) refit = again, consensus.swap(trial_in);
  }
  o.edge.clear();
  for (std::size_t i : consensus) o.edge.push_back(r.point[i]);
  refit.strength = 0.0;
  for (std::size_t i : consensus) refit.strength += r.weight[i] / static_cast<double>(consensus.size());
  return refit;
}

// The image ellipse of the sphere of radius R on cone f (vpSphere, exact), its rms carried over.
EllipseFit ellipseOf(const ConeFit& f, const vpCameraParameters& cam, double R) {
  EllipseFit e;
  if (!f.ok) return e;
  const double D = R / f.sin_a;
  vpSphere sphere(D * f.c[0], D * f.c[1], D * f.c[2], R);
  sphere.track(vpHomogeneousMatrix());
  vpImagePoint pc;
  double n20 = 0, n11 = 0, n02 = 0;
  vpMeterPixelConversion::convertEllipse(cam, sphere, pc, n20, n11, n02);
  const double tr = n20 + n02, det = n20 * n02 - n11 * n11, disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  e.a = 2.0 * std::sqrt(std::max(0.0, 0.5 * tr + disc));
  e.b = 2.0 * std::sqrt(std::max(0.0, 0.5 * tr - disc));
  const double ang = 0.5 * std::atan2(2.0 * n11, n20 - n02);
  e.ca = std::cos(ang), e.sa = std::sin(ang);
  e.box = cv::RotatedRect(cv::Point2f(static_cast<float>(pc.get_u()), static_cast<float>(pc.get_v())),
                          cv::Size2f(static_cast<float>(2.0 * e.a), static_cast<float>(2.0 * e.b)),
                          static_cast<float>(ang * 180.0 / kPi));
  e.rms = f.rms;
  e.ok = e.a > 0.5 && e.b > 0.25 && std::isfinite(e.a);
  return e;
}

// Linear intensity along one ray from (u, v) in direction (du, dv), at distance r [px].
struct RayProfile {
  const LinearImage& L;
  double u, v, du, dv;
  double operator()(double r) const { return L(u + r * du, v + r * dv); }
  bool inside(double r) const { return L.inside(u + r * du, v + r * dv); }
};

// Samples the ray every `coarse` px from r_in to r_out + 3.5 px into p; returns how far it got
// before the image border (r_out + 3.5 if it did not meet it).
double sampleRay(const RayProfile& prof, double r_in, double r_out, double coarse, std::vector<double>& p) {
  p.clear();
  for (double r = r_in; r <= r_out + 3.5; r += coarse) {
    if (!prof.inside(r)) return r;
    p.push_back(prof(r));
  }
  return r_out + 3.5;
}

// Narrows [lo, hi] to the band around where the prior ellipse (centred at the rays' origin) crosses
// the ray at angle th.
void narrowToPrior(const EllipseFit& prior, double th, double& lo, double& hi) {
  const double c = std::cos(th) * prior.ca + std::sin(th) * prior.sa,
               sn = -std::cos(th) * prior.sa + std::sin(th) * prior.ca;
  const double expected = 1.0 / std::sqrt(std::pow(c / prior.a, 2) + std::pow(sn / prior.b, 2));
  const double window = 0.2 * prior.a + 2.0;
  lo = std::max(lo, expected - window), hi = std::min(hi, expected + window);
}

// Where the profile's gradient peaks within 1.5 px of sample distance e [px]: samples of the 1-px
// difference every 0.25 px, a parabola through the largest and its neighbours. For a blurred step in
// linear intensity the peak is the edge, whatever the levels on either side.
double gradientPeak(const RayProfile& prof, double e) {
  constexpr double kStep = 0.25;
  constexpr int kSamples = 13;  // e - 1.5 ... e + 1.5
  double g[kSamples];
  int best = 0;
  for (int k = 0; k < kSamples; ++k) {
    const double r = e - 1.5 + kStep * k;
    g[k] = std::abs(prof(r + 0.5) - prof(r - 0.5));
    if (g[k] > g[best]) best = k;
  }
  double at = e - 1.5 + kStep * best;
  if (best > 0 && best + 1 < kSamples) {
    const double curvature = g[best - 1] - 2.0 * g[best] + g[best + 1];
    if (curvature < 0.0) at += kStep * 0.5 * (g[best - 1] - g[best + 1]) / curvature;
  }
  return at;
}

// Where the limb near sample distance e lies on the ray [px], to sub-pixel accuracy: the covered
// fraction (I - background) / (limb - background) integrated across the edge; false when the limb
// does not stand out of its background. The integral takes the background's own variation for
// coverage: where the background just outside varies by more than a tenth of the edge's contrast
// (a painting, a textured wall), which over the integral's 4.5 px moves the edge by about the
// inlier band (kInlierPx), the gradient's peak, which needs no background level, is the edge
// instead. (Elsewhere coverage is the better of the two: the limb's shading slope pulls the
// gradient's peak inwards.)
bool coverageEdge(const RayProfile& prof, double e, double& edge) {
  const double step = 0.2;
  const double bg = (prof(e + 2.5) + prof(e + 3.0) + prof(e + 3.5)) / 3.0;
  // Limb brightness: the inside profile extrapolated linearly to the edge from 1.5 and 2.5 px in
  // (clear of the edge pixel's own blur, which reaches about 1 px in). A shaded sphere darkens
  // towards its limb; taking the inside level as is would put the edge too far in.
  const double i1 = prof(std::max(0.0, e - 1.5)), i2 = prof(std::max(0.0, e - 2.5));
  const double darker = i1 - 1.5 * std::max(0.0, i2 - i1);
  const double limb = i1 > bg ? std::clamp(darker, bg + 0.3 * (i1 - bg), i1) : std::max(0.0, darker);
  if (!(std::abs(limb - bg) > 4.0)) return false;
  // Edge = where the covered fraction integrates to: r_a + integral of min(1, (I - bg)/(limb - bg)).
  const double ra = std::max(0.0, e - 2.0), rb = e + 2.5;
  double covered = 0.0;
  for (double r = ra + 0.5 * step; r < rb; r += step)
    covered += step * std::clamp((prof(r) - bg) / (limb - bg), 0.0, 1.0);
  edge = ra + covered;
  double bg_min = bg, bg_max = bg;
  for (double r = e + 2.0; r <= e + 3.5; r += 0.5)
    bg_min = std::min(bg_min, prof(r)), bg_max = std::max(bg_max, prof(r));
  if (bg_max - bg_min > kTexturedBackground * std::abs(limb - bg)) edge = gradientPeak(prof, e);
  return true;
}

// The edges of one sampled ray: where its step p[i-1] - p[i+1] is strongest and searched.
struct RayEdges {
  std::vector<cv::Point2f> hits;  // from the inside out
  std::vector<float> steps;       // each hit's step over the ray's strongest searched one
  std::size_t strongest_at{0};    // the hit of the largest step
  bool cut{false};                // an edge too near the image border to be located
};

// The ray's edges in [lo, hi] (samples p every `coarse` px from r_in, `reach` where the border
// stopped them): local maxima of the step, at least kMinStep and a quarter of the strongest
// searched (with a prior ellipse: up to kHitsPerRay, whose gradient points along the ray); without
// a prior (rays from a coarse candidate centre) the first edge of at least half the strongest, as
// the sphere's own limb is where nothing brighter lies behind it.
void findEdges(const RayProfile& prof, const std::vector<double>& p, double r_in, double coarse, double lo, double hi,
               double reach, bool with_prior, RayEdges& out) {
  double step_max = 0.0;
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const double e = r_in + coarse * static_cast<double>(i);
    if (e >= lo && e <= hi) step_max = std::max(step_max, std::abs(p[i - 1] - p[i + 1]));
  }
  const double threshold = std::max(kMinStep, (with_prior ? 0.25 : 0.5) * step_max);
  const int max_hits = with_prior ? kHitsPerRay : 1;
  out.hits.clear();
  out.steps.clear();
  out.strongest_at = 0;
  out.cut = false;
  double strongest = 0.0;
  const LinearImage& L = prof.L;
  const double u = prof.u, v = prof.v, du = prof.du, dv = prof.dv;
  for (std::size_t i = 1; i + 1 < p.size() && static_cast<int>(out.hits.size()) < max_hits; ++i) {
    const double here = std::abs(p[i - 1] - p[i + 1]), e = r_in + coarse * static_cast<double>(i);
    if (e < lo || here < threshold) continue;
    if (e > hi) break;
    const double prev = i >= 2 ? std::abs(p[i - 2] - p[i]) : 0.0,
                 next = i + 2 < p.size() ? std::abs(p[i] - p[i + 2]) : 0.0;
    if (here < prev || here < next) continue;
    if (e + 3.5 > reach) {
      out.cut = true;
      break;
    }
    const double ex = u + e * du, ey = v + e * dv;
    const double tangential = std::abs(L(ex - coarse * dv, ey + coarse * du) - L(ex + coarse * dv, ey - coarse * du));
    // Within about 27 deg of the ray: a sphere's outline seen from near its centre is (its
    // normal leans by at most 15 deg at 40 deg off axis); the sides of a box corner are not.
    if (with_prior && tangential > 0.5 * here) continue;
    double edge = 0.0;
    if (!coverageEdge(prof, e, edge)) continue;
    if (here > strongest) strongest = here, out.strongest_at = out.hits.size();
    out.hits.emplace_back(static_cast<float>(u + edge * du), static_cast<float>(v + edge * dv));
    out.steps.push_back(static_cast<float>(here / step_max));
  }
}

// Step 2: the sphere's outline along rays from (u, v), searched between r_in and r_out [px]. On each
// ray, its first few edges from the inside out: a step of either sign (the shaded limb may be
// darker than a white wall behind it) that stands out of the noise, whose image gradient points
// along the ray (an outline seen from near its centre; a brick's mortar line or a door edge crossed
// at a slant does not; checked with a `prior` ellipse centred at (u, v), when the rays start near
// the centre), and then only edges near that ellipse. The first edge is the ray's outline point;
// robustCone may pick another.
Outline castRays(const LinearImage& L, double u, double v, double radius, double r_in, double r_out,
                 const EllipseFit* prior, int rays = 0) {
  Outline o;
  o.rays = rays > 0 ? rays : std::clamp(static_cast<int>(2.0 * kPi * radius), 32, 120);
  const double coarse = std::clamp(radius / 20.0, 0.5, 1.0);
  std::vector<double> p;
  RayEdges found;
  for (int k = 0; k < o.rays; ++k) {
    const double th = 2.0 * kPi * k / o.rays;
    const RayProfile prof{L, u, v, std::cos(th), std::sin(th)};
    const double reach = sampleRay(prof, r_in, r_out, coarse, p);
    double lo = r_in, hi = r_out;
    if (prior) narrowToPrior(*prior, th, lo, hi);
    findEdges(prof, p, r_in, coarse, lo, hi, reach, prior != nullptr, found);
    if (found.hits.empty()) {
      if (found.cut || reach < r_out + 3.5) ++o.border_rays;
      continue;
    }
    o.edge.push_back(found.hits.front());
    o.strongest.push_back(found.hits[found.strongest_at]);
    o.hits.push_back(found.hits);
    o.strength.push_back(found.steps);
  }
  return o;
}

// Image radius of a sphere of radius R at distance D seen on the optical axis [px].
double imageRadius(double px, double R, double D) { return px * std::tan(std::asin(std::min(0.99, R / D))); }

}  // namespace

SphereTracker::SphereTracker(const CameraModel& camera, const CameraMount& mount, const MarkerSpec& marker,
                             const TrackerOptions& options)
    : camera_(camera),
      mount_(mount),
      marker_(marker),
      opt_(options),
      response_(CameraResponse::parse(options.response)) {
  if (!(options.min_range_m > marker.sphere_radius_m && options.min_range_m < camera.range_m))
    throw ConfigError("tracker.min_range_m", "must be greater than the sphere radius and less than the camera range");
  if (options.max_candidates < 1) throw ConfigError("tracker.max_candidates", "must be >= 1");
  // Off the optical axis the image grows (about 1 / cos^2 of the angle): 1.5x at 35 deg.
  min_radius_px_ = 0.8 * imageRadius(camera.cam.get_px(), marker.sphere_radius_m, 1.5 * camera.range_m);
  max_radius_px_ = 1.5 * imageRadius(camera.cam.get_px(), marker.sphere_radius_m, options.min_range_m);
}

bool SphereTracker::consistentWithTrack(const MarkerMeasurement& m) const {
  if (lost_frames_ >= kGateFrames) return true;
  // The predecessor moves little between frames (at 30 Hz a few mm and a fraction of a degree in
  // the loop): a gate of 5 % of the range (its noise, which grows with the range) + 6 cm, and
  // 2 deg + 8 deg, per frame since the last measurement. The bearing allowance covers a follower
  // turning at 2 rad/s in footage at 15 fps (the shipped sphere footage turns 6.5 deg between
  // frames 67 and 68); a false sphere elsewhere in the room is tens of degrees off.
  const double n = lost_frames_ + 1.0;
  return std::abs(m.range - track_range_) <= 0.05 * track_range_ + 0.06 * n &&
         std::abs(m.bearing - track_bearing_) <= deg2rad(2.0) + deg2rad(8.0) * n;
}

namespace {
bool measured(const MarkerMeasurement& m) {
  return m.status == TrackStatus::ok || m.status == TrackStatus::out_of_range;
}
}  // namespace

PixelWindow SphereTracker::window() const {
  if (!have_last_) return {};
  // The tracked outline's rays reach 1.25 a + 6.5 px from a centre that may move between passes
  // and frames by 0.25 a + 5.5 px (trackWindow checks that they stayed inside).
  const double h = 1.5 * last_.radius + 12.0;
  return PixelWindow{std::max(0, static_cast<int>(std::floor(last_.u - h))),
                     std::max(0, static_cast<int>(std::floor(last_.v - h))),
                     std::min(static_cast<int>(camera_.width), static_cast<int>(std::ceil(last_.u + h)) + 1),
                     std::min(static_cast<int>(camera_.height), static_cast<int>(std::ceil(last_.v + h)) + 1)};
}

void SphereTracker::follow(const MarkerMeasurement& m, const Candidate& fitted) {
  have_last_ = true, last_ = fitted;
  track_range_ = m.range, track_bearing_ = m.bearing, lost_frames_ = 0;
}

std::optional<MarkerMeasurement> SphereTracker::trackWindow(const vpImage<unsigned char>& I) {
  if (!have_last_) return std::nullopt;
  Candidate fitted;
  const PixelWindow w = window();
  const MarkerMeasurement m = verify(I, last_, fitted, w);
  if (!measured(m) || !consistentWithTrack(m)) return std::nullopt;
  // The last pass's rays (1.25 a + 6.5 px, and a pixel for the interpolation) must have stayed in
  // the window: an outline cut by it is one-sided, search the whole frame.
  const double reach = 1.25 * fitted.radius + 7.5;
  if (!w.holds(fitted.u - reach, fitted.v - reach, fitted.u + reach, fitted.v + reach, static_cast<int>(I.getWidth()),
               static_cast<int>(I.getHeight())))
    return std::nullopt;
  follow(m, fitted);
  return m;
}

MarkerMeasurement SphereTracker::acquire(const vpImage<unsigned char>& I) {
  // Whole frame: the largest verified sphere is the nearest, the predecessor; while a track is
  // recent, the largest one where the track says the predecessor can be (another vehicle's
  // sphere, or clutter that passes for a sphere, is no measurement of it).
  MarkerMeasurement m;
  Candidate fitted;
  bool outline_seen = false, elsewhere = false;
  std::vector<Candidate> verified;
  for (const Candidate& c : candidates(I)) {
    // The same sphere again, at another scale or position, or a blob around it; or one too
    // small to be nearer than the largest sphere verified so far.
    bool seen = c.radius < 0.6 * fitted.radius;
    for (const Candidate& v : verified) seen = seen || std::hypot(c.u - v.u, c.v - v.v) < std::max(v.radius, c.radius);
    if (seen) continue;
    Candidate f;
    const MarkerMeasurement r = verify(I, c, f);
    // Beyond the gate a sphere is small and clutter imitates it (knuckles, far specks in real
    // footage): a sphere is reported out_of_range only when it was tracked there from inside.
    if (r.status == TrackStatus::out_of_range) continue;
    if (measured(r) && !consistentWithTrack(r)) {
      elsewhere = true;
      continue;
    }
    if (measured(r) || r.status == TrackStatus::cut_by_border) {
      verified.push_back(f);
      if (f.radius > fitted.radius) fitted = f, m = r;
    } else if (fitted.radius == 0.0 && r.status == TrackStatus::implausible_shape && !outline_seen) {
      outline_seen = true, m = r;
    }
  }
  if (elsewhere && !measured(m)) m = MarkerMeasurement{};  // not_found: a sphere, but not where the track is
  if (measured(m)) {
    follow(m, fitted);
  } else {
    // Keep looking where the track was, for as long as it gates the search.
    lost_frames_ = std::min(lost_frames_ + 1, kGateFrames);
    have_last_ = have_last_ && lost_frames_ < kGateFrames;
  }
  return m;
}

namespace {

// Sum, sum of squares and count of the blocks in [x - h, x + h] x [y - h, y + h] of a W x H grid,
// clipped, from its integral images S and Q ((W + 1) x (H + 1)).
inline void boxSums(const std::vector<double>& S, const std::vector<double>& Q, int W, int H, int x, int y, int h,
                    double& sum, double& sq, double& n) {
  const int W1 = W + 1;
  const int x0 = std::max(0, x - h), y0 = std::max(0, y - h), x1 = std::min(W, x + h + 1), y1 = std::min(H, y + h + 1);
  const std::size_t a = static_cast<std::size_t>(y1 * W1 + x1), b = static_cast<std::size_t>(y0 * W1 + x1),
                    c = static_cast<std::size_t>(y1 * W1 + x0), d = static_cast<std::size_t>(y0 * W1 + x0);
  sum = S[a] - S[b] - S[c] + S[d];
  sq = Q[a] - Q[b] - Q[c] + Q[d];
  n = static_cast<double>((x1 - x0) * (y1 - y0));
}

// c lies within `dist` x the larger radius of k, at a radius ratio under `ratio`.
bool sameBlob(const SphereTracker::Candidate& c, const SphereTracker::Candidate& k, double dist, double ratio) {
  return std::hypot(c.u - k.u, c.v - k.v) < dist * std::max(c.radius, k.radius) &&
         std::max(c.radius, k.radius) < ratio * std::min(c.radius, k.radius);
}

// c is sameBlob as one of `kept`.
bool nearAnother(const SphereTracker::Candidate& c, const std::vector<SphereTracker::Candidate>& kept, double dist,
                 double ratio) {
  return std::any_of(kept.begin(), kept.end(),
                     [&](const SphereTracker::Candidate& k) { return sameBlob(c, k, dist, ratio); });
}

bool strongerFirst(const SphereTracker::Candidate& a, const SphereTracker::Candidate& b) { return a.score > b.score; }

}  // namespace

void SphereTracker::blockIntegrals(const vpImage<unsigned char>& I, int W, int H) {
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
      const std::size_t at = static_cast<std::size_t>((y + 1) * W1 + x + 1),
                        up = static_cast<std::size_t>(y * W1 + x + 1);
      integral_[at] = integral_[up] + acc;
      integral_sq_[at] = integral_sq_[up] + acc_sq;
    }
  }
}

std::vector<int> SphereTracker::boxScales() const {
  // Box half-sizes h (decimated px) whose box has about the area of the sphere's disc.
  std::vector<int> halves;
  for (double r = min_radius_px_; r < max_radius_px_ * 1.2; r *= 1.35) {
    const int h = std::max(1, static_cast<int>(std::lround(0.89 * r / kDecimation)));
    if (halves.empty() || h > halves.back()) halves.push_back(h);
  }
  return halves;
}

void SphereTracker::boxResponse(int W, int H, int h, int pitch) {
  for (int y = 0; y < H; y += pitch)
    for (int x = 0; x < W; x += pitch) {
      float& score = response_map_[static_cast<std::size_t>(y * W + x)];
      score = 0.0f;
      double si = 0, qi = 0, ni = 0, so = 0, qo = 0, no = 0;
      boxSums(integral_, integral_sq_, W, H, x, y, h, si, qi, ni);
      boxSums(integral_, integral_sq_, W, H, x, y, 2 * h, so, qo, no);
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
}

void SphereTracker::responsePeaks(int W, int H, int h, int pitch, std::vector<Candidate>& out) const {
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

std::vector<SphereTracker::Candidate> SphereTracker::roundest(const vpImage<unsigned char>& I,
                                                              const std::vector<Candidate>& kept) const {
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

std::vector<SphereTracker::Candidate> SphereTracker::candidates(const vpImage<unsigned char>& I) {
  const int W = static_cast<int>(I.getWidth()) / kDecimation, H = static_cast<int>(I.getHeight()) / kDecimation;
  std::vector<Candidate> out;
  if (W < 3 || H < 3) return out;
  blockIntegrals(I, W, H);
  // Per scale on a grid of pitch about h / 2 (a blob of half-size h needs no finer centre to start its
  // outline search), local maxima on that grid; the same blob at other scales is merged below.
  response_map_.resize(static_cast<std::size_t>(W * H));
  for (const int h : boxScales()) {
    const int pitch = std::max(1, (h + 2) / 2);
    boxResponse(W, H, h, pitch);
    responsePeaks(W, H, h, pitch, out);
  }
  std::sort(out.begin(), out.end(), strongerFirst);
  // The same blob at neighbouring scales or positions: keep the strongest. (Not across distant
  // scales: a door or a body around a sphere is another blob.)
  std::vector<Candidate> kept;
  for (const Candidate& c : out) {
    if (!nearAnother(c, kept, 0.5, 1.6)) kept.push_back(c);
    if (static_cast<int>(kept.size()) >= kPreselect * opt_.max_candidates) break;
  }
  // Outlines of strong radial gradient on the expected rows: a sphere in front of a door or a wall
  // as bright as it has no brightness step for the box response, but it has an outline. Such an
  // outline replaces a blob of its size at its place: it is the closer start (its ellipse).
  const auto blobs_end = static_cast<std::ptrdiff_t>(kept.size());
  for (const Candidate& c : gradientOutlines(I)) {
    const auto blob = std::find_if(kept.begin(), kept.begin() + blobs_end,
                                   [&](const Candidate& k) { return k.minor == 0.0 && sameBlob(c, k, 0.3, 1.3); });
    if (blob != kept.begin() + blobs_end)
      *blob = c;
    else
      kept.push_back(c);
  }
  return roundest(I, kept);
}

namespace {

// The gradient vote on one outline: the ellipse centred at (u, v) with semi-axes r x stretch along
// the unit direction (ex, ey) and r across it, sampled at kVoteAngles points. `radial`: the samples
// where the Sobel gradient (gx, gy) is strong and along the outline's normal (either way: the limb
// may be darker than a white door behind it; a straight edge crosses an outline at few such points),
// counted until kMinRadial can no longer be reached; `strength`: their mean gradient; `smooth`: the
// inside has gradients under kSmoothInside x that. A sphere's inside is smooth shading, much weaker
// than its limb; in a texture (a painting, a marble print) outlines of radial gradient occur by
// chance, among gradients as strong inside. (Halfway in: clear of the limb's blurred gradient down
// to r of about 5 px; a shaded sphere's terminator there is a gentle slope.)
struct OutlineVote {
  int radial{0};
  double strength{0.0};
  bool complete{false}, smooth{false};
};
constexpr int kVoteAngles = 24, kMinRadial = 10;
OutlineVote voteOnOutline(const cv::Mat& gx, const cv::Mat& gy, double u, double v, double r, double stretch, double ex,
                          double ey) {
  static const auto table = [] {
    std::array<std::array<double, kVoteAngles>, 2> t{};
    for (int k = 0; k < kVoteAngles; ++k)
      t[0][k] = std::cos(2.0 * kPi * k / kVoteAngles), t[1][k] = std::sin(2.0 * kPi * k / kVoteAngles);
    return t;
  }();
  const auto &cs = table[0], &sn = table[1];
  const int W = gx.cols, H = gx.rows;
  // Sample k at `scale`: (u, v) + scale (cs[k] (ax, ay) + sn[k] (bx, by)); false off the image
  // (checked only where the outline's bounding circle leaves it).
  const double ax = r * stretch * ex, ay = r * stretch * ey, bx = -r * ey, by = r * ex;
  const double reach = r * stretch;  // >= every sample's distance from (u, v)
  const bool clipped = !(u >= reach && v >= reach && u + reach <= W - 1 && v + reach <= H - 1);
  auto pixel = [&](int k, double scale, int& x, int& y) {
    const double fx = u + scale * (cs[k] * ax + sn[k] * bx) + 0.5, fy = v + scale * (cs[k] * ay + sn[k] * by) + 0.5;
    if (clipped && !(fx >= 0.0 && fy >= 0.0 && fx < W && fy < H)) return false;
    x = static_cast<int>(fx), y = static_cast<int>(fy);
    return true;
  };
  OutlineVote vote;
  const double k2 = kMinRadialGradient * kMinRadialGradient, inv_stretch = 1.0 / stretch;
  int k = 0, x = 0, y = 0;
  for (; k < kVoteAngles && vote.radial + kVoteAngles - k >= kMinRadial; ++k) {
    if (!pixel(k, 1.0, x, y)) continue;
    const double g_u = gx.at<short>(y, x), g_v = gy.at<short>(y, x);
    if (g_u * g_u + g_v * g_v <= k2) continue;  // most samples: weak (this loop is most of a search's time)
    // The outline's normal (nu, nv), of length sqrt(n2), compared unnormalized.
    const double n_along = cs[k] * inv_stretch, n_across = sn[k];
    const double nu = n_along * ex - n_across * ey, nv = n_along * ey + n_across * ex;
    const double n2 = n_along * n_along + n_across * n_across;
    const double gr = std::abs(g_u * nu + g_v * nv), gt = std::abs(-g_u * nv + g_v * nu);
    if (gr * gr > k2 * n2 && gr > 2.0 * gt) ++vote.radial, vote.strength += gr / std::sqrt(n2);
  }
  vote.complete = k == kVoteAngles && vote.radial >= kMinRadial;
  if (!vote.complete) return vote;
  vote.strength /= vote.radial;
  double inner = 0.0;
  int inside = 0;
  for (int j = 0; j < kVoteAngles; j += 2) {
    if (!pixel(j, 0.5, x, y)) continue;
    const double g_u = gx.at<short>(y, x), g_v = gy.at<short>(y, x);
    inner += std::sqrt(g_u * g_u + g_v * g_v), ++inside;
  }
  vote.smooth = inside > 0 && inner / inside < kSmoothInside * vote.strength;
  return vote;
}

}  // namespace

std::vector<SphereTracker::Candidate> SphereTracker::gradientOutlines(const vpImage<unsigned char>& I) {
  const cv::Mat view(static_cast<int>(I.getHeight()), static_cast<int>(I.getWidth()), CV_8UC1,
                     const_cast<unsigned char*>(I.bitmap));
  cv::GaussianBlur(view, smoothed_, cv::Size(5, 5), 1.5);
  cv::Sobel(smoothed_, gx_, CV_16S, 1, 0);
  cv::Sobel(smoothed_, gy_, CV_16S, 0, 1);
  const int W = view.cols, H = view.rows;
  const vpCameraParameters& cam = camera_.cam;
  std::vector<Candidate> all;
  // Spheres within the range gate only: the vote fires on small arcs (knuckles, cable loops) too,
  // and a sphere beyond the gate is small enough for the box response.
  const double smallest = 0.9 * imageRadius(cam.get_px(), marker_.sphere_radius_m, camera_.range_m);
  // r is the outline's semi-axis across the direction from the principal point, px R / Z: the
  // same for every sphere at depth Z, whence its row (markerRow).
  for (double r = std::max(3.0, smallest); r <= max_radius_px_; r *= 1.1) {
    const double pitch = std::max(1.5, r / 5.0);
    double slack = 0.0;
    const double row = markerRow(r, slack);
    for (double v = std::max(r, row - slack); v <= std::min(H - 1 - r, row + slack); v += pitch)
      for (double u = r; u <= W - 1 - r; u += pitch) {
        // A sphere seen at angle theta off the optical axis images as an ellipse stretched along
        // the direction (ex, ey) from the principal point by 1 / cos(theta) (1.22 at 35 deg, 10 px
        // on a near sphere: a circle would miss its outline). Sampled in pixels, which is exact
        // for px = py (off by r |py / px - 1| otherwise, under 0.5 px for real calibrations).
        const double nx = (u - cam.get_u0()) / cam.get_px(), ny = (v - cam.get_v0()) / cam.get_py();
        const double off = std::sqrt(nx * nx + ny * ny), stretch = std::sqrt(1.0 + off * off);
        const double ex = off > 1e-9 ? nx / off : 1.0, ey = off > 1e-9 ? ny / off : 0.0;
        const OutlineVote vote = voteOnOutline(gx_, gy_, u, v, r, stretch, ex, ey);
        // The outline found is the edge search's prior (fitSphereOutline).
        if (vote.complete && vote.smooth)
          all.push_back(Candidate{u, v, r * stretch, vote.radial + vote.strength / 1e4, r, std::atan2(ey, ex)});
      }
  }
  std::sort(all.begin(), all.end(), strongerFirst);
  std::vector<Candidate> kept;
  for (const Candidate& c : all) {
    if (static_cast<int>(kept.size()) >= kGradientOutlines * opt_.max_candidates) break;
    if (!nearAnother(c, kept, 0.5, 1.5)) kept.push_back(c);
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

namespace {

// Steps 2 and 3 of verify: the outline from the candidate, its cone and the sphere's ellipse.
struct SphereOutline {
  Outline o;
  EllipseFit fit;
  ConeFit cone;
  double cu{0}, cv{0};        // centre the last rays were cast from [px]
  std::size_t all_points{0};  // outline points of the last pass, before the cone picked its edges
};

// Steps 2 and 3, up to three times: the candidate centre is coarse; the next pass starts at the
// fitted one. False when no closed outline fits a sphere's image (status: implausible_shape, or
// left not_found for nothing sphere-like).
bool fitSphereOutline(const LinearImage& L, const SphereTracker::Candidate& c, const vpCameraParameters& cam, double R,
                      double max_radius_px, double max_fit_rms_px, SphereOutline& s, TrackStatus& status) {
  double radius = c.radius, r_in = 0.25 * c.radius, r_out = 2.2 * c.radius + 6.0;
  s.cu = c.u, s.cv = c.v;
  // The candidate is an ellipse (the last frame's, or a gradient outline's): search near it from the start.
  const bool tracked = c.minor > 0.0;
  if (tracked) {
    s.fit.a = c.radius, s.fit.b = c.minor, s.fit.ca = std::cos(c.angle), s.fit.sa = std::sin(c.angle);
    r_in = 0.5 * c.minor, r_out = 1.25 * c.radius + 3.0;
  }
  for (int pass = 0; pass < 3; ++pass) {
    s.o = castRays(L, s.cu, s.cv, radius, r_in, r_out, pass > 0 || tracked ? &s.fit : nullptr);
    const int in_image = s.o.rays - s.o.border_rays;
    s.all_points = s.o.edge.size();
    // Not a closed outline: nothing sphere-like here. (Half the rays with an edge on the first
    // pass, from the coarse candidate centre; two thirds from the fitted centre: a white door or
    // wall as bright as the limb behind part of the outline takes that part's edges away, up to
    // a third of them; an outline open wider than that is not a sphere's.)
    const int closed = pass == 0 ? in_image / 2 : 2 * in_image / 3;
    if (in_image < s.o.rays / 3 || static_cast<int>(s.all_points) < closed) {
      if (pass > 0) status = TrackStatus::implausible_shape;
      return false;
    }
    s.cone = robustCone(s.o, cam, s.cu, s.cv);
    s.fit = ellipseOf(s.cone, cam, R);
    if (!s.fit.ok || s.fit.a > 2.0 * max_radius_px) return false;
    if (pass > 0 && !(s.fit.rms < 3.0 * max_fit_rms_px)) {  // far from an ellipse: no further pass
      status = TrackStatus::implausible_shape;
      return false;
    }
    const double moved = std::hypot(s.fit.box.center.x - s.cu, s.fit.box.center.y - s.cv);
    s.cu = s.fit.box.center.x, s.cv = s.fit.box.center.y, radius = s.fit.a;
    r_in = 0.5 * s.fit.b, r_out = 1.25 * s.fit.a + 3.0;
    // The coverage integral does not need the rays to start exactly at the centre.
    if (moved < 1.0 && s.all_points == s.o.edge.size()) break;
  }
  return true;
}

// Rays off the outline whose strongest edge lies well inside the ellipse: a half-disc or a D shape,
// not a sphere partly hidden behind by what is further away. A shaded sphere's terminator is
// stronger than its limb in places, but the limb is there too: where the ray crosses the ellipse,
// a step over the noise (kMinStep), even one too weak beside the terminator to be among the ray's
// edges (findEdges keeps those of a quarter of its strongest). Across a D's flat side the ellipse
// runs over the nearer surface, where no such step is.
std::size_t raysInside(const LinearImage& L, const Outline& o, const EllipseFit& fit) {
  std::size_t inside = 0;
  const double uc = fit.box.center.x, vc = fit.box.center.y;
  for (std::size_t k = 0; k < o.hits.size(); ++k) {
    bool on = false;
    for (const cv::Point2f& p : o.hits[k]) on = on || std::abs(radialResidual(fit, p)) < kInlierPx;
    const cv::Point2f& s = o.strongest[k];
    const double residual = radialResidual(fit, s);
    if (on || !(residual < -1.0)) continue;
    // The outline's step on the ray through the strongest edge, read clear of that edge's own
    // blurred image (from 1.5 px beyond it); no room for that: no limb seen.
    const double r = std::hypot(s.x - uc, s.y - vc);
    const double r_outline = r - residual, r_in = std::max(r_outline - 1.5, r + 1.5);
    bool limb = false;
    if (r > 0.5 && r_in < r_outline) {
      const RayProfile prof{L, uc, vc, (s.x - uc) / r, (s.y - vc) / r};
      limb =
          prof.inside(r_in) && prof.inside(r_outline + 1.5) && std::abs(prof(r_in) - prof(r_outline + 1.5)) >= kMinStep;
    }
    inside += limb ? 0 : 1;
  }
  return inside;
}

// Linear intensity inside ellipse `fit` at normalized ellipse coordinates (rho, th).
struct EllipseInterior {
  const LinearImage& L;
  const EllipseFit& fit;
  double operator()(double rho, double th) const {
    const double x = rho * fit.a * std::cos(th), y = rho * fit.b * std::sin(th);
    return L(fit.box.center.x + x * fit.ca - y * fit.sa, fit.box.center.y + x * fit.sa + y * fit.ca);
  }
};

// Shading, on interior samples: a lit sphere varies smoothly (centre against the ring, or one side
// of the ring against the other); a lamp, a tile or a panel is flat, a ring is dark inside. Also
// returns the interior's brightest level.
bool shadedLikeSphere(const EllipseInterior& interior, double& level) {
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
  level = std::max(centre, smax);
  const double shading = std::max(std::abs(centre - smean), smax - smin);
  // A ring or a hole is darker inside than all around; a lit sphere's centre is not (it lies
  // between its lit and its shaded side, or is the brightest).
  return !(centre < 0.3 * smax || centre < 0.8 * smin || shading < 0.08 * level);
}

// A lit sphere's interior is smooth shading: the rms residual of a quadratic in the ellipse
// coordinates fitted to it, about the noise; a face, a print or a textured blob leaves features behind.
double interiorRoughness(const EllipseInterior& interior) {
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
  return cv::norm(A * coef - b) / std::sqrt(static_cast<double>(A.rows));
}

}  // namespace

MarkerMeasurement SphereTracker::verify(const vpImage<unsigned char>& I, const Candidate& c, Candidate& fitted,
                                        const PixelWindow& bounds) const {
  MarkerMeasurement out;
  out.u = c.u, out.v = c.v;
  fitted = Candidate{};
  const LinearImage L{I, response_.table(), bounds};
  const int W = static_cast<int>(I.getWidth()), H = static_cast<int>(I.getHeight());
  SphereOutline s;
  if (!fitSphereOutline(L, c, camera_.cam, marker_.sphere_radius_m, max_radius_px_, opt_.max_fit_rms_px, s, out.status))
    return out;
  const Outline& o = s.o;
  const EllipseFit& fit = s.fit;
  out.u = s.cu, out.v = s.cv;
  out.outline.shape = ImageOutline::Shape::ellipse;
  out.outline.u = fit.box.center.x, out.outline.v = fit.box.center.y;
  out.outline.semi_major = fit.a, out.outline.semi_minor = fit.b, out.outline.angle = std::atan2(fit.sa, fit.ca);
  out.status = TrackStatus::implausible_shape;
  // A sphere found afresh must be the outline of most rays that stayed on the image: with a few
  // edges per ray, clutter (a box corner, bricks) lines up with a cone on fewer by chance. A
  // tracked one is held to the track's gate as well.
  const bool majority = 2 * static_cast<int>(o.edge.size()) >= o.rays - o.border_rays;
  if (!(fit.rms < opt_.max_fit_rms_px) || o.edge.size() < s.all_points / 2 || !majority) return out;
  const std::size_t inside = raysInside(L, o, fit);
  const EllipseInterior interior{L, fit};
  double level = 0.0;
  if (!shadedLikeSphere(interior, level)) return out;
  if (inside > s.all_points / 5) return out;
  if (interiorRoughness(interior) > kMaxRoughness * level + 2.0) return out;

  // Step 4. The sphere's centre on its cone, D = R / sin(a).
  const cv::RotatedRect& el = fit.box;
  const double a = fit.a, bmin = fit.b, ca = fit.ca, sa = fit.sa;
  const double D = marker_.sphere_radius_m / s.cone.sin_a;
  // Within the sizes searched for: between min_range_m and 1.5x the range gate.
  if (!(D > 0.8 * opt_.min_range_m && D < 1.5 * camera_.range_m)) return out;
  const double ax = D * s.cone.c[0], ay = D * s.cone.c[1], az = D * s.cone.c[2];
  // The outline itself, fitted freely, must have the minor axis of the sphere's image.
  const EllipseFit free_fit = fitEllipse(o.edge);
  if (!free_fit.ok || std::abs(free_fit.b - bmin) > std::max(0.5, opt_.max_minor_axis_error * bmin)) return out;
  const vpImagePoint pc(el.center.y, el.center.x);

  // A verified outline that touches the border is a cut sphere.
  const double mgn = opt_.border_margin_px;
  const double ext_u = std::sqrt(a * a * ca * ca + bmin * bmin * sa * sa),
               ext_v = std::sqrt(a * a * sa * sa + bmin * bmin * ca * ca);
  if (el.center.x - ext_u < mgn || el.center.y - ext_v < mgn || el.center.x + ext_u > W - 1 - mgn ||
      el.center.y + ext_v > H - 1 - mgn) {
    fitted = Candidate{el.center.x, el.center.y, a, c.score, bmin, std::atan2(sa, ca)};
    out.status = TrackStatus::cut_by_border;
    return out;
  }

  fitted = Candidate{el.center.x, el.center.y, a, c.score, bmin, std::atan2(sa, ca)};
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
