#include "platoon/perception/apriltag_tracker.hpp"

#include <visp3/core/vpMeterPixelConversion.h>
#include <visp3/core/vpPixelMeterConversion.h>
#include <visp3/vision/vpPose.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "../apriltag_families.hpp"
#include "linear_image.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/core/enum_names.hpp"
#include "platoon/perception/sphere_tracker.hpp"

namespace platoon {
namespace {

// The corners as an overlay draws them.
ImageOutline quadOutline(const std::array<vpImagePoint, 4>& c) {
  ImageOutline o;
  o.shape = ImageOutline::Shape::quad;
  for (std::size_t k = 0; k < 4; ++k) o.corners[k] = {c[k].get_u(), c[k].get_v()};
  return o;
}

constexpr std::array<EnumName<PoseMethod>, 3> kPoseMethods{{{PoseMethod::homography, "homography"},
                                                            {PoseMethod::vvs, "vvs"},
                                                            {PoseMethod::ortho_iteration, "ortho_iteration"}}};

vpDetectorAprilTag::vpAprilTagFamily family(TagFamily f) {
  switch (f) {
    case TagFamily::tag36h11: return vpDetectorAprilTag::TAG_36h11;
    case TagFamily::tag25h9: return vpDetectorAprilTag::TAG_25h9;
    case TagFamily::tag16h5: return vpDetectorAprilTag::TAG_16h5;
    case TagFamily::tagStandard41h12: return vpDetectorAprilTag::TAG_STANDARD41h12;
  }
  return vpDetectorAprilTag::TAG_36h11;
}

vpDetectorAprilTag::vpPoseEstimationMethod poseMethod(PoseMethod m) {
  switch (m) {
    case PoseMethod::homography: return vpDetectorAprilTag::HOMOGRAPHY;
    case PoseMethod::vvs: return vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS;
    case PoseMethod::ortho_iteration: return vpDetectorAprilTag::HOMOGRAPHY_ORTHOGONAL_ITERATION;
  }
  return vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS;
}

// The same camera with its principal point moved by (du, dv) pixels.
vpCameraParameters shifted(const vpCameraParameters& c, double du, double dv) {
  vpCameraParameters s;
  if (c.get_projModel() == vpCameraParameters::perspectiveProjWithDistortion)
    s.initPersProjWithDistortion(c.get_px(), c.get_py(), c.get_u0() + du, c.get_v0() + dv, c.get_kud(), c.get_kdu());
  else
    s.initPersProjWithoutDistortion(c.get_px(), c.get_py(), c.get_u0() + du, c.get_v0() + dv);
  return s;
}

// Modules across the black square of the classic families (its outer ring is black, with one
// white module around it); 0 for layouts whose black square is not the outer ring.
int borderModules(TagFamily f) {
  switch (f) {
    case TagFamily::tag36h11: return 8;
    case TagFamily::tag25h9: return 7;
    case TagFamily::tag16h5: return 6;
    case TagFamily::tagStandard41h12: return 0;
  }
  return 0;
}

// A line n . p = c through points (total least squares), n a unit normal.
struct Line {
  double nx{0}, ny{0}, c{0};
};
bool fitLine(const std::vector<vpImagePoint>& pts, Line& l) {
  if (pts.size() < 3) return false;
  double mu = 0, mv = 0;
  for (const vpImagePoint& p : pts) mu += p.get_u(), mv += p.get_v();
  mu /= static_cast<double>(pts.size()), mv /= static_cast<double>(pts.size());
  double suu = 0, suv = 0, svv = 0;
  for (const vpImagePoint& p : pts) {
    const double du = p.get_u() - mu, dv = p.get_v() - mv;
    suu += du * du, suv += du * dv, svv += dv * dv;
  }
  // Normal = eigenvector of the smaller eigenvalue of the scatter matrix.
  const double th = 0.5 * std::atan2(2.0 * suv, suu - svv);  // direction of the line
  l.nx = -std::sin(th), l.ny = std::cos(th), l.c = l.nx * mu + l.ny * mv;
  return true;
}
bool intersect(const Line& a, const Line& b, vpImagePoint& p) {
  const double det = a.nx * b.ny - a.ny * b.nx;
  if (std::abs(det) < 1e-6) return false;
  p.set_uv((a.c * b.ny - a.ny * b.c) / det, (a.nx * b.c - a.c * b.nx) / det);
  return true;
}

// Pose residual (vpPose::computeResidual: sum over the 4 corners of squared normalized image
// errors) above which the corners are not a square's image.
constexpr double kMaxPoseResidual = 1e-4;

// The same for refined corners: a clean refinement fits to about 1e-7 (0.05 px rms), on the
// POV-Ray set's first (depth-3) frames 99 % under 5e-7; above 1e-5 (0.5 px rms at f = 320 px) a
// corner is off its edge.
constexpr double kMaxRefinedResidual = 1e-5;

// How much worse [px rms per coordinate] the level plate may reproject the refined corners than the
// free pose does: the edge model's corners are good to about 0.15 px (their bias on the POV-Ray
// set's first, depth-3 frames; their noise is a few hundredths). A plate's image that contradicts a
// level plate by more keeps the free pose.
constexpr double kLevelSlackPx = 0.25;

// The detector thresholds each pixel at the middle of its neighbourhood's darkest and brightest
// values. On encoded values a plate in shade beside a bright door or wall then falls below that
// middle and its white border merges with the black square, so no quad is found. On the logarithm
// of linear intensity the middle is the geometric mean instead: a white surface stays well above it
// under any shading, as its ratio to black ink (about 10-20 : 1) does not depend on the light.
// Intensities below 1 % of full scale (sensor noise) are clipped there. The log is the second
// choice, not the first: it widens white modules of a pixel or less (a half-covered pixel is near
// white in log), so steeply yawed tags decode better as encoded.
std::array<unsigned char, 256> logTone(const CameraResponse& response) {
  constexpr double kFloor = 0.01 * 255.0;
  const double span = std::log(255.0 / kFloor);
  std::array<unsigned char, 256> tone{};
  for (std::size_t i = 0; i < tone.size(); ++i) {
    const double l = std::log(std::max(static_cast<double>(response.table()[i]), kFloor) / kFloor) / span;
    tone[i] = static_cast<unsigned char>(std::lround(255.0 * std::clamp(l, 0.0, 1.0)));
  }
  return tone;
}

// |camera-frame y of the plate normal|: 0 for a vertical plate seen by a level camera.
double tilt(const vpHomogeneousMatrix& cMo) { return std::abs(cMo[1][2]); }

// The level plate (no roll, no pitch in the camera frame) that best reprojects the corners `pts`
// (ViSP's tag frame oX, oY; normalized image x, y): Gauss-Newton on (X, Y, Z, yaw) from `start`.
// Returns the sum of squared normalized residuals of `cMo` (vpPose::computeResidual's measure),
// INFINITY if the fit puts a corner behind the camera.
double fitLevelPlate(const std::vector<vpPoint>& pts, const vpHomogeneousMatrix& start, vpHomogeneousMatrix& cMo) {
  double X = start[0][3], Y = start[1][3], Z = start[2][3], yaw = std::atan2(start[0][2], start[2][2]);
  const auto n = static_cast<unsigned>(2 * pts.size());
  vpMatrix J(n, 4);
  vpColVector r(n);
  // Residuals r and their Jacobian J at (X, Y, Z, yaw); false for a corner behind the camera.
  auto linearize = [&]() {
    const double c = std::cos(yaw), s = std::sin(yaw);
    for (unsigned k = 0; k < pts.size(); ++k) {
      const double ox = pts[k].get_oX(), oy = -pts[k].get_oY();  // our marker frame: y down
      const double Xc = c * ox + X, Yc = oy + Y, Zc = -s * ox + Z;
      if (!(Zc > 0.0)) return false;
      const double iz = 1.0 / Zc, dXc = -s * ox, dZc = -c * ox;  // d/dyaw of Xc and Zc
      r[2 * k] = Xc * iz - pts[k].get_x(), r[2 * k + 1] = Yc * iz - pts[k].get_y();
      J[2 * k][0] = iz, J[2 * k][1] = 0.0, J[2 * k][2] = -Xc * iz * iz, J[2 * k][3] = (dXc - Xc * iz * dZc) * iz;
      J[2 * k + 1][0] = 0.0, J[2 * k + 1][1] = iz, J[2 * k + 1][2] = -Yc * iz * iz;
      J[2 * k + 1][3] = -Yc * iz * iz * dZc;
    }
    return true;
  };
  for (int it = 0; it < 10; ++it) {
    if (!linearize()) return INFINITY;
    const vpColVector d = J.pseudoInverse() * r;
    X -= d[0], Y -= d[1], Z -= d[2], yaw -= d[3];
    if (d.frobeniusNorm() < 1e-10) break;
  }
  if (!linearize()) return INFINITY;
  cMo = vpHomogeneousMatrix(X, Y, Z, 0.0, yaw, 0.0);  // cRo: a rotation by yaw about the camera's y axis
  return r.sumSquare();
}

}  // namespace

const char* toString(PoseMethod method) { return nameIn(kPoseMethods, method); }

PoseMethod parsePoseMethod(const std::string& name, const std::string& key) {
  if (const std::optional<PoseMethod> m = valueIn(kPoseMethods, name)) return *m;
  throw ConfigError(key, "unknown pose method '" + name + "' (" + listOf(kPoseMethods) + ")");
}

const char* toString(TrackStatus s) {
  switch (s) {
    case TrackStatus::ok: return "ok";
    case TrackStatus::not_found: return "not_found";
    case TrackStatus::cut_by_border: return "cut_by_border";
    case TrackStatus::out_of_range: return "out_of_range";
    case TrackStatus::implausible_shape: return "implausible_shape";
    case TrackStatus::pose_ambiguous: return "pose_ambiguous";
  }
  return "unknown";
}

AprilTagTracker::AprilTagTracker(const CameraModel& camera, const CameraMount& mount, const MarkerSpec& marker,
                                 const TrackerOptions& options)
    : camera_(camera),
      response_(CameraResponse::parse(options.response)),
      log_tone_(logTone(response_)),
      border_modules_(options.refine_corners ? borderModules(marker.tag_family) : 0),
      mount_(mount),
      marker_(marker),
      opt_(options),
      detector_(family(marker.tag_family), poseMethod(options.pose_method)) {
  if (!(options.quad_decimate >= 1.0)) throw ConfigError("tracker.quad_decimate", "must be >= 1");
  if (!(options.quad_sigma >= 0.0)) throw ConfigError("tracker.quad_sigma", "must be >= 0");
  detector_.setAprilTagQuadDecimate(static_cast<float>(options.quad_decimate));
  detector_.setAprilTagQuadSigma(static_cast<float>(options.quad_sigma));
  detector_.setAprilTagNbThreads(1);
  detector_cam_ = shifted(camera.cam, 0.5, 0.5);  // AprilTag's pixel centres are at +0.5
  if (options.quad_decimate < kCoarseDecimate) coarse_ = std::make_unique<CoarseLocator>(marker.tag_family);
}

PixelWindow AprilTagTracker::windowAround(double left, double top, double right, double bottom) const {
  const double grow = std::max(12.0, 0.25 * std::max(right - left, bottom - top));
  const int W = static_cast<int>(camera_.width), H = static_cast<int>(camera_.height);
  return PixelWindow{std::max(0, static_cast<int>(left - grow)), std::max(0, static_cast<int>(top - grow)),
                     std::min(W, static_cast<int>(right + grow) + 1), std::min(H, static_cast<int>(bottom + grow) + 1)};
}

PixelWindow AprilTagTracker::window() const {
  if (!have_last_) return {};
  return windowAround(last_left_, last_top_, last_right_, last_bottom_);
}

std::optional<MarkerMeasurement> AprilTagTracker::trackWindow(const vpImage<unsigned char>& I) {
  if (!have_last_) return std::nullopt;
  const PixelWindow w = window();
  const MarkerMeasurement m = trackIn(I, w);
  if (!m.valid()) return std::nullopt;
  // The edge model reads up to about 5 px beyond the black square (black and white levels, edge
  // profiles): a tag that came that close to the window's edge is measured on the whole frame.
  if (!w.holds(last_left_ - kEdgeReachPx, last_top_ - kEdgeReachPx, last_right_ + kEdgeReachPx,
               last_bottom_ + kEdgeReachPx, static_cast<int>(I.getWidth()), static_cast<int>(I.getHeight())))
    return std::nullopt;
  return m;
}

MarkerMeasurement AprilTagTracker::acquire(const vpImage<unsigned char>& I) {
  const PixelWindow whole{0, 0, static_cast<int>(I.getWidth()), static_cast<int>(I.getHeight())};
  MarkerMeasurement m;
  // A coarse look first (quads at 4x decimation, no pose: a third of the cost), then the tag is
  // measured in its window as when tracking; where that finds nothing valid, the whole frame.
  PixelWindow around;
  if (coarse_ && locateCoarsely(I, around)) m = trackIn(I, around);
  if (!m.valid()) m = trackIn(I, whole);
  if (m.status == TrackStatus::not_found && opt_.quad_decimate > 1.0) {
    // A far or steeply yawed tag can be too small for the decimated quad search: look once more at
    // full resolution (slower, so only when nothing was found).
    detector_.setAprilTagQuadDecimate(1.0f);
    m = trackIn(I, whole);
    detector_.setAprilTagQuadDecimate(static_cast<float>(opt_.quad_decimate));
  }
  have_last_ = m.valid();
  return m;
}

// The coarse look, on the AprilTag library itself (ViSP 3.5 does not expose its quad thresholds):
// quads at 4x decimation, only those whose black and white differ by 80 grey levels or more (a
// printed tag does; brick joints and floor tiles, which make most of a room's quads, do not), one
// bit of error correction, no pose.
struct AprilTagTracker::CoarseLocator {
  explicit CoarseLocator(TagFamily family_name)
      : name(family_name), family(createAprilTagFamily(family_name)), detector(apriltag_detector_create()) {
    apriltag_detector_add_family_bits(detector, family, 1);
    detector->quad_decimate = static_cast<float>(kCoarseDecimate);
    detector->quad_sigma = 0.0f;
    detector->nthreads = 1;
    detector->qtp.min_white_black_diff = 80;
  }
  ~CoarseLocator() {
    apriltag_detector_destroy(detector);
    destroyAprilTagFamily(name, family);
  }
  CoarseLocator(const CoarseLocator&) = delete;
  CoarseLocator& operator=(const CoarseLocator&) = delete;

  TagFamily name;
  apriltag_family_t* family;
  apriltag_detector_t* detector;
};

AprilTagTracker::~AprilTagTracker() = default;

bool AprilTagTracker::locateCoarsely(const vpImage<unsigned char>& I, PixelWindow& around) {
  // The library reads out of bounds on images of fewer than 5 rows after decimation; no tag fits in
  // fewer than 8 pixels anyway.
  const double min_side = 8.0 * kCoarseDecimate;
  if (I.getWidth() < min_side || I.getHeight() < min_side) return false;
  // The library writes into its input only to blur it at decimation 1; at 4 with no blur it reads.
  image_u8_t im{static_cast<int32_t>(I.getWidth()), static_cast<int32_t>(I.getHeight()),
                static_cast<int32_t>(I.getWidth()), I.bitmap};
  zarray_t* detections = apriltag_detector_detect(coarse_->detector, &im);
  bool found = false;
  for (int i = 0; i < zarray_size(detections) && !found; ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(detections, i, &det);
    if (det->id != opt_.tag_id) continue;
    double l = INFINITY, t = INFINITY, r = -INFINITY, b = -INFINITY;
    for (const auto& p : det->p) {  // the library's pixel centres are at +0.5 (docs/conventions.md "ViSP facts")
      l = std::min(l, p[0] - 0.5), r = std::max(r, p[0] - 0.5);
      t = std::min(t, p[1] - 0.5), b = std::max(b, p[1] - 0.5);
    }
    // A small (far) tag is left to the whole-frame search: in a window the decimated quads of a
    // tag of a few modules can differ from the whole frame's.
    if (std::max(r - l, b - t) < kCoarseMinSizePx) break;
    around = windowAround(l, t, r, b);
    found = true;
  }
  apriltag_detections_destroy(detections);
  return found;
}

namespace {

// Some corner lies within `margin` [px] of the border of a W x H image.
bool cutByBorder(const std::array<vpImagePoint, 4>& q, double margin, unsigned W, unsigned H) {
  bool cut = false;
  for (const vpImagePoint& p : q)
    cut =
        cut || p.get_u() < margin || p.get_v() < margin || p.get_u() > W - 1.0 - margin || p.get_v() > H - 1.0 - margin;
  return cut;
}

// One tag edge k -> k + 1 of the detected corners, as the edge model sees it.
struct Edge {
  double au, av, tu, tv, nu, nv;  // start, unit direction, outward unit normal
  double len, half_module;        // [px]; half a module across this edge
  // Fraction of the edge left clear at each end, where the neighbouring edge enters: around the
  // detector's corners, which may be a module off, 15 % (more than a module of 6 to 8).
  double margin{0.15};
};

// The 4 edges of corners c around their centre (cu, cv), and the smallest module [px] of a black
// square `modules` wide; false if an edge is too short to be located.
bool tagEdges(const std::array<vpImagePoint, 4>& c, int modules, std::array<Edge, 4>& edges, double& module) {
  const double cu = 0.25 * (c[0].get_u() + c[1].get_u() + c[2].get_u() + c[3].get_u());
  const double cv = 0.25 * (c[0].get_v() + c[1].get_v() + c[2].get_v() + c[3].get_v());
  module = INFINITY;
  for (std::size_t k = 0; k < 4; ++k) {
    const vpImagePoint& a = c[k];
    const vpImagePoint& b = c[(k + 1) % 4];
    Edge& e = edges[k];
    e.len = vpImagePoint::distance(a, b);
    if (!(e.len > 8.0)) return false;
    module = std::min(module, e.len / modules);
    e.au = a.get_u(), e.av = a.get_v();
    e.tu = (b.get_u() - a.get_u()) / e.len, e.tv = (b.get_v() - a.get_v()) / e.len;
    e.nu = -e.tv, e.nv = e.tu;
    if (e.nu * (a.get_u() - cu) + e.nv * (a.get_v() - cv) < 0.0) e.nu = -e.nu, e.nv = -e.nv;
    // A module across this edge: the neighbouring edges' length sets it.
    e.half_module =
        0.5 * std::min(vpImagePoint::distance(c[(k + 3) % 4], a), vpImagePoint::distance(b, c[(k + 2) % 4])) / modules;
  }
  return true;
}

// Profiles across an edge, clear of the corners where the neighbouring edge enters them: how many
// (about one per pixel of edge), and where profile j of n crosses the edge.
int profileCount(const Edge& e) { return std::clamp(static_cast<int>(e.len * (1.0 - 2.0 * e.margin) / 1.05), 6, 40); }
void profileBase(const Edge& e, int j, int n, double& bu, double& bv) {
  const double s = e.len * (e.margin + (1.0 - 2.0 * e.margin) * (j + 0.5) / n);
  bu = e.au + s * e.tu, bv = e.av + s * e.tv;
}
// Half the width of the window edgeLine integrates across edge E [px].
double profileReach(const Edge& e) { return std::clamp(e.half_module, 1.2, 4.0); }
// Mean of 3 samples around distance r along the edge's normal from (bu, bv).
double mean3(const LinearImage& L, const Edge& e, double bu, double bv, double r) {
  return (L(bu + (r - 0.25) * e.nu, bv + (r - 0.25) * e.nv) + L(bu + r * e.nu, bv + r * e.nv) +
          L(bu + (r + 0.25) * e.nu, bv + (r + 0.25) * e.nv)) /
         3.0;
}

// Black and white levels of the tag, in the middles of its black ring and of the white ring
// around it: as far from the edge as from the data bits and from what lies beyond the plate, so
// a symmetric blur moves both alike, which cancels. Taken on the edges with room for it (a
// plate seen obliquely has narrow modules across two of its edges). False without enough room or
// contrast.
bool tagLevels(const LinearImage& L, const std::array<Edge, 4>& edges, double& black, double& white) {
  std::vector<double> blacks, whites;
  for (int pass = 0; pass < 2 && blacks.empty(); ++pass)
    for (const Edge& e : edges) {
      if (pass == 0 && e.half_module < 1.5) continue;
      const double w = std::min(e.half_module, 4.0);
      for (int j = 0, n = profileCount(e); j < n; ++j) {
        double bu = 0, bv = 0;
        profileBase(e, j, n, bu, bv);
        if (!L.inside(bu - (w + 0.25) * e.nu, bv - (w + 0.25) * e.nv) ||
            !L.inside(bu + (w + 0.25) * e.nu, bv + (w + 0.25) * e.nv))
          continue;
        blacks.push_back(mean3(L, e, bu, bv, -w));
        whites.push_back(mean3(L, e, bu, bv, w));
      }
    }
  if (blacks.size() < 6) return false;
  const auto mid = static_cast<long>(blacks.size() / 2);
  std::nth_element(blacks.begin(), blacks.begin() + mid, blacks.end());
  std::nth_element(whites.begin(), whites.begin() + mid, whites.end());
  black = blacks[static_cast<std::size_t>(mid)], white = whites[static_cast<std::size_t>(mid)];
  return white - black > 8.0;
}

// The line of edge E: on each profile, the edge at start + the length covered by black (integral
// of 1 - (I - black) / (white - black) over a window centred on the detector's edge, then once more
// on the edge found); false if too few profiles fit in the image.
bool edgeLine(const LinearImage& L, const Edge& E, double black, double white, Line& line) {
  const double w = profileReach(E), step = 0.5;
  const int n = profileCount(E);
  std::vector<vpImagePoint> pts;
  for (int j = 0; j < n; ++j) {
    double bu = 0, bv = 0;
    profileBase(E, j, n, bu, bv);
    auto prof = [&](double r) { return L(bu + r * E.nu, bv + r * E.nv); };
    double e = 0.0;
    bool ok = true;
    for (int pass = 0; pass < 2 && ok; ++pass) {
      const double lo = e - w, hi = e + w;
      ok = L.inside(bu + lo * E.nu, bv + lo * E.nv) && L.inside(bu + hi * E.nu, bv + hi * E.nv);
      double dark = 0.0, span = 0.0;  // span: the length sampled
      for (double r = lo + 0.5 * step; r < hi && ok; r += step, span += step)
        dark += step * (1.0 - std::clamp((prof(r) - black) / (white - black), 0.0, 1.0));
      // Exact where the window holds this edge alone, which may lie up to 2w from the detector's
      // (a corner beside a bright door can be that far off). A second window whose edge comes
      // within a quarter pixel of its ends is all white or all black but for the noise: it does
      // not reach the edge, no measurement.
      ok = ok && (pass == 0 || (dark > 0.25 && dark < span - 0.25));
      e = lo + dark;
    }
    if (ok) pts.emplace_back(bv + e * E.nv, bu + e * E.nu);  // vpImagePoint(i = v, j = u)
  }
  return static_cast<int>(pts.size()) >= n / 2 && fitLine(pts, line);
}

// Corners where the lines of `edges` meet (corner k on edges k - 1 and k); false if an edge
// cannot be located or two lines do not meet.
bool locateCorners(const LinearImage& L, const std::array<Edge, 4>& edges, double black, double white,
                   std::array<vpImagePoint, 4>& corners) {
  std::array<Line, 4> lines;
  for (std::size_t k = 0; k < 4; ++k)
    if (!edgeLine(L, edges[k], black, white, lines[k])) return false;
  for (std::size_t k = 0; k < 4; ++k)
    if (!intersect(lines[(k + 3) % 4], lines[k], corners[k])) return false;
  return true;
}

// Edges between corners known to a fraction of a pixel: the profiles come as near the corners as
// the neighbouring edge allows. That edge's image spreads 1.5 px from it (half a pixel's width,
// and the pixel that bilinear reads span), and the ends of a profile's window come nearer to it
// where the two edges' images do not meet square. The longer stretch of each edge fixes its
// direction better: the plate's yaw rests on those directions (the perspective of its edges).
void clearOfTheCorners(std::array<Edge, 4>& edges) {
  for (std::size_t k = 0; k < 4; ++k) {
    Edge& e = edges[k];
    const Edge& prev = edges[(k + 3) % 4];
    const Edge& next = edges[(k + 1) % 4];
    const double skew = std::max(std::abs(e.tu * prev.tu + e.tv * prev.tv), std::abs(e.tu * next.tu + e.tv * next.tv));
    e.margin = std::min(e.margin, (1.5 + profileReach(e) * skew) / e.len);
  }
}

}  // namespace

// The detector's two planar solutions (ViSP's tag frame) and their residuals; alt only if have_alt.
struct AprilTagTracker::PlanarSolutions {
  vpHomogeneousMatrix cMo, alt;
  double e1{0}, e2{INFINITY};
  bool have_alt{false};
  std::vector<vpPoint> corners;  // the refined corners (tag frame and normalized image), if refined
};

void AprilTagTracker::rememberCorners(const std::array<vpImagePoint, 4>& c) {
  last_left_ = std::min({c[0].get_u(), c[1].get_u(), c[2].get_u(), c[3].get_u()});
  last_right_ = std::max({c[0].get_u(), c[1].get_u(), c[2].get_u(), c[3].get_u()});
  last_top_ = std::min({c[0].get_v(), c[1].get_v(), c[2].get_v(), c[3].get_v()});
  last_bottom_ = std::max({c[0].get_v(), c[1].get_v(), c[2].get_v(), c[3].get_v()});
}

void AprilTagTracker::addTagCorners(vpPose& pose, const std::array<vpImagePoint, 4>& c,
                                    const vpHomogeneousMatrix& detected, const vpCameraParameters& cam, int left,
                                    int top) const {
  const double h = 0.5 * marker_.tag_size_m;
  for (const vpImagePoint& p : c) {
    double best = INFINITY, bx = 0, by = 0;
    for (int k = 0; k < 4; ++k) {
      vpPoint P((k & 1) ? h : -h, (k & 2) ? h : -h, 0.0);
      P.track(detected);
      double u = 0, v = 0;
      vpMeterPixelConversion::convertPoint(cam, P.get_x(), P.get_y(), u, v);
      const double d = std::hypot(u - 0.5 + left - p.get_u(), v - 0.5 + top - p.get_v());
      if (d < best) best = d, bx = P.get_oX(), by = P.get_oY();
    }
    vpPoint P(bx, by, 0.0);
    double x = 0, y = 0;
    vpPixelMeterConversion::convertPoint(camera_.cam, p, x, y);
    P.set_x(x), P.set_y(y);
    pose.addPoint(P);
  }
}

MarkerMeasurement AprilTagTracker::measurementOf(const PlanarSolutions& s, MarkerMeasurement out) const {
  vpHomogeneousMatrix cMo = tagPoseFromVisp(s.cMo);
  double e = s.e1;  // the residual of cMo
  if (s.have_alt) {
    const vpHomogeneousMatrix alt = tagPoseFromVisp(s.alt);
    // Close residuals: the plate stands vertical on its vehicle, take the more vertical one.
    if (s.e2 < 3.0 * s.e1 && tilt(alt) < tilt(cMo)) cMo = alt, e = s.e2;
  }
  // The plate stands vertical on its vehicle and the camera is level: the pose has 4 unknowns
  // (X, Y, Z, yaw), not 6, so the corners' errors move the range and yaw less. The height is left
  // free although the mounts give it: a camera pitched by 0.05 deg moves the tag's image by 0.3 px,
  // which a fixed height would read as 1 % of the range at 2 m. Kept where the corners agree with
  // it (kLevelSlackPx).
  if (!s.corners.empty() && e < kMaxPoseResidual) {
    vpHomogeneousMatrix level;
    const double e_level = fitLevelPlate(s.corners, cMo, level);
    const double n = static_cast<double>(2 * s.corners.size());  // residual coordinates
    if ((std::sqrt(e_level / n) - std::sqrt(e / n)) * camera_.cam.get_px() < kLevelSlackPx) cMo = level;
  }
  out.marker_x = cMo[0][3], out.marker_y = cMo[1][3], out.marker_z = cMo[2][3];
  const RangeBearing rb = predecessorFromMarker(cMo, mount_, marker_);
  out.range = rb.range;
  out.bearing = rb.bearing;
  out.quality = 1.0 / (1.0 + 1e5 * s.e1);  // e1: the pose residual, ~1e-7 for a clean detection
  // Corners that no square's image fits (about 1.5 px rms at f = 320 px): the pose is not to
  // be trusted, whichever solution it is.
  if (!(s.e1 < kMaxPoseResidual)) {
    out.status = TrackStatus::pose_ambiguous;
    return out;
  }
  // Beyond the gate: measured, but not a measurement.
  out.status = std::hypot(cMo[0][3], cMo[2][3]) < camera_.range_m ? TrackStatus::ok : TrackStatus::out_of_range;
  return out;
}

MarkerMeasurement AprilTagTracker::trackIn(const vpImage<unsigned char>& I, const PixelWindow& w) {
  MarkerMeasurement m = detectIn(I, w, DetectorInput::encoded);
  if (m.status != TrackStatus::not_found && m.status != TrackStatus::pose_ambiguous) return m;
  MarkerMeasurement in_log = detectIn(I, w, DetectorInput::log_intensity);
  return in_log.status == TrackStatus::not_found ? m : in_log;
}

MarkerMeasurement AprilTagTracker::detectIn(const vpImage<unsigned char>& I, const PixelWindow& w,
                                            DetectorInput input) {
  MarkerMeasurement out;
  const PixelWindow clip = w.within(static_cast<int>(I.getWidth()), static_cast<int>(I.getHeight()));
  const int left = clip.left, top = clip.top, right = clip.right, bottom = clip.bottom;
  // No tag fits in fewer pixels than its modules with the white ring (8 across for 16h5, more for
  // the others); and ViSP 3.5's AprilTag reads out of bounds on images of fewer than 5 rows after
  // its decimation.
  const int min_side = std::max(8, 5 * static_cast<int>(std::ceil(opt_.quad_decimate)));
  if (right - left < min_side || bottom - top < min_side) return out;
  const bool whole =
      left == 0 && top == 0 && right == static_cast<int>(I.getWidth()) && bottom == static_cast<int>(I.getHeight());
  // detect() takes a non-const image in ViSP 3.5: always hand it our own copy (or crop).
  window_.resize(static_cast<unsigned>(bottom - top), static_cast<unsigned>(right - left));
  for (int r = top; r < bottom; ++r) {
    if (input == DetectorInput::encoded)
      std::copy(I[r] + left, I[r] + right, window_[r - top]);
    else
      std::transform(I[r] + left, I[r] + right, window_[r - top], [this](unsigned char p) { return log_tone_[p]; });
  }
  const vpCameraParameters cam = whole ? detector_cam_ : shifted(detector_cam_, -left, -top);  // window coordinates
  std::vector<vpHomogeneousMatrix> poses, poses2;
  std::vector<double> err, err2;
  detector_.detect(window_, marker_.tag_size_m, cam, poses, &poses2, &err, &err2);
  const std::vector<int> ids = detector_.getTagsId();
  const auto corners = detector_.getTagsCorners();
  for (std::size_t i = 0; i < ids.size() && i < poses.size(); ++i) {
    if (ids[i] != opt_.tag_id || corners[i].size() != 4) continue;
    std::array<vpImagePoint, 4> c;
    for (std::size_t k = 0; k < 4; ++k)  // ViSP convention, full image
      c[k].set_uv(corners[i][k].get_u() - 0.5 + left, corners[i][k].get_v() - 0.5 + top);
    out.u = 0.25 * (c[0].get_u() + c[1].get_u() + c[2].get_u() + c[3].get_u());
    out.v = 0.25 * (c[0].get_v() + c[1].get_v() + c[2].get_v() + c[3].get_v());
    out.outline = quadOutline(c);
    if (cutByBorder(c, opt_.border_margin_px, I.getWidth(), I.getHeight())) {
      out.status = TrackStatus::cut_by_border;
      return out;
    }
    rememberCorners(c);
    PlanarSolutions s;
    s.cMo = poses[i];
    s.e1 = err[i], s.e2 = i < err2.size() ? err2[i] : INFINITY;
    s.have_alt = std::isfinite(s.e2) && i < poses2.size();
    if (s.have_alt) s.alt = poses2[i];
    std::array<vpImagePoint, 4> refined = c;
    if (border_modules_ > 0 && refineCorners(I, PixelWindow{left, top, right, bottom}, refined) &&
        !cutByBorder(refined, opt_.border_margin_px, I.getWidth(), I.getHeight())) {
      // Which tag corner each image corner is: project the detector's pose (its camera has the
      // +0.5 px principal point, as its corners).
      vpPose pose;
      addTagCorners(pose, refined, poses[i], cam, left, top);
      // Virtual visual servoing from each planar solution; their residuals decide below. The
      // second one only when the detector found the two close (a clear winner stays one).
      PlanarSolutions r = s;
      pose.computePose(vpPose::VIRTUAL_VS, r.cMo);
      r.e1 = pose.computeResidual(r.cMo);
      // (An alternative the detector did not find close is no candidate for these corners.)
      r.have_alt = r.have_alt && r.e2 < 3.0 * err[i];
      if (r.have_alt) {
        pose.computePose(vpPose::VIRTUAL_VS, r.alt);
        r.e2 = pose.computeResidual(r.alt);
      }
      r.corners = pose.getPoints();
      // Refined corners that no longer fit a square's image (the edge model moved one onto
      // another edge): the detector's stand.
      if (r.e1 < kMaxRefinedResidual) s = r, out.outline = quadOutline(refined);
    }
    out = measurementOf(s, out);
    // On log intensity the detector's own corners lie inside the black square (its threshold sits
    // nearer black): only refined corners give a value.
    if (input == DetectorInput::log_intensity && s.corners.empty() && out.valid())
      out.status = TrackStatus::pose_ambiguous;
    return out;
  }
  return out;  // not_found
}

bool AprilTagTracker::refineCorners(const vpImage<unsigned char>& I, const PixelWindow& bounds,
                                    std::array<vpImagePoint, 4>& c) const {
  const LinearImage L{I, response_.table(), bounds};
  std::array<Edge, 4> edges;
  double module = INFINITY;  // [px]
  if (!tagEdges(c, border_modules_, edges, module)) return false;
  double black = 0.0, white = 0.0;
  if (!tagLevels(L, edges, black, white)) return false;
  std::array<vpImagePoint, 4> refined;
  if (!locateCorners(L, edges, black, white, refined)) return false;
  // A corner the edge model moves by more than a module is not the same corner (each edge moves by
  // up to two profile half-widths, 2.4-8 px, about the module across it; their intersection by
  // more where they meet obliquely).
  for (std::size_t k = 0; k < 4; ++k)
    if (vpImagePoint::distance(refined[k], c[k]) > std::max(1.5, module)) return false;
  // Once more, around the corners found so (clearOfTheCorners). Kept where it moves them by a
  // fraction of a pixel: more, and it read something else than the edges' straight stretches.
  double refined_module = 0.0;
  std::array<vpImagePoint, 4> again;
  if (tagEdges(refined, border_modules_, edges, refined_module)) {
    clearOfTheCorners(edges);
    bool near = locateCorners(L, edges, black, white, again);
    for (std::size_t k = 0; k < 4 && near; ++k) near = vpImagePoint::distance(again[k], refined[k]) < 0.5;
    if (near) refined = again;
  }
  c = refined;
  return true;
}

std::unique_ptr<MarkerTracker> makeTracker(const CameraModel& camera, const CameraMount& mount,
                                           const MarkerSpec& marker, const TrackerOptions& options) {
  if (marker.type == MarkerType::apriltag) return std::make_unique<AprilTagTracker>(camera, mount, marker, options);
  return std::make_unique<SphereTracker>(camera, mount, marker, options);
}

}  // namespace platoon
