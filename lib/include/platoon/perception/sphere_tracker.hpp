#pragma once
// Sphere tracker. A sphere of radius R at distance D subtends a cone of half-angle a, sin(a) = R / D;
// its image is an ellipse whose major axis is radial, and the rays through the two major-axis ends
// enclose 2a. The frame also holds floors, walls, doors, lamps, the predecessor's mast and body and
// the spheres of vehicles further ahead, so no global threshold is used:
//   1. candidates, only on the image rows where a sphere of that image size can be (the camera is
//      level and the sphere sits at a known height above the floor): local maxima of a multi-scale
//      centre-minus-surround box response (brightness step plus the centre's own shading), over
//      the surround's own deviation, on a 4x decimated frame, at the image sizes a sphere can have
//      between tracker.min_range_m and 1.5x the range gate (the sizes tracking may follow a sphere
//      to), the strongest 20 x tracker.max_candidates; plus outlines of radial Sobel gradient
//      (either sign) within the range gate, 4 x max_candidates (a sphere in front of a door or a
//      wall as bright as it has an outline but no brightness step): the camera model's ellipses
//      (a sphere's image, stretched by 1 / cos(theta) away from the principal point), whose inside
//      is smooth (a texture is not); such an outline replaces a blob of its size at its place, and
//      is the prior of its first pass (step 2). All get a cheap 16-ray outline, and the roundest
//      20 x max_candidates are verified.
//      When tracking, the last detection is the only candidate, searched within 1.5 a + 12 px of
//      its centre (a: its semi-major axis; the whole frame if it fails or its rays reach the
//      window's edge);
//   2. outline: along rays from the candidate centre, on linearized intensities (the camera
//      response inverted), edges of either sign (a shaded limb may be darker than a white wall
//      behind it): from a coarse centre the first of at least half the ray's strongest step; from
//      a fitted ellipse (later passes, a gradient outline, or the last frame's when tracking) up
//      to 3 edges near it whose gradient points along the ray (a brick's mortar line or a door
//      edge crossed at a slant does not), as a weak limb in front of a brick wall is not the
//      strongest edge on its ray. Each located to sub-pixel accuracy where the covered fraction
//      (I - background) / (limb - background), integrated across the edge, puts it (exact for a
//      box-filtered edge), with the local background just outside and the limb brightness
//      extrapolated from the inside profile; against a textured background (a painting), whose
//      variation the integral would take for coverage, at the peak of the gradient instead. Up to
//      three passes, each from the centre fitted before;
//   3. verification: the sphere's own image fitted, not a free ellipse: its outline rays m satisfy
//      m . c = cos(a) (c the centre direction, sin(a) = R / D), linear in c / cos(a), so 3 edges
//      give a cone; RANSAC over the rays' edges (scored by their strength) picks one edge per ray.
//      Then the fit residual, the share of rays on the cone (most rays, for a sphere found afresh:
//      with several edges per ray, clutter lines up by chance on fewer), few rays whose strongest
//      edge lies inside with no step where they cross the outline (a half-disc or a D shape; a
//      shaded sphere's terminator has its limb beyond it), the free ellipse's minor axis, a plausible
//      range, and shading: a lit sphere's interior varies smoothly (centre against limb, or one
//      side against the other), a lamp or a tile is flat, a ring is darker inside than all
//      around, a face or a print is not smooth (residual to a quadratic);
//   4. D = R / sin(a) and the centre direction c, from the cone.
// Temporal gating: while a track is under kGateFrames old, a measurement must lie within the range
// and bearing the predecessor can have moved since (another vehicle's sphere or clutter elsewhere
// is no measurement of it: not_found), and the last outline is searched first.
// Among verified spheres the largest (nearest) is the predecessor. The whole-frame search reports
// spheres within the range gate only; one tracked from inside keeps being measured beyond it
// (out_of_range). Statuses: cut_by_border only
// for a verified outline touching the border; implausible_shape for a closed outline that is not a
// sphere's; not_found otherwise.

#include <opencv2/core.hpp>
#include <vector>

#include "platoon/camera/camera_response.hpp"
#include "platoon/perception/marker_tracker.hpp"

namespace platoon {

class SphereTracker final : public MarkerTracker {
 public:
  /// @throws ConfigError for a bad tracker.response or tracker.min_range_m.
  SphereTracker(const CameraModel& camera, const CameraMount& mount, const MarkerSpec& marker,
                const TrackerOptions& options);
  PixelWindow window() const override;
  std::optional<MarkerMeasurement> trackWindow(const vpImage<unsigned char>& I) override;
  MarkerMeasurement acquire(const vpImage<unsigned char>& I) override;
  void reset() override {
    have_last_ = false;
    lost_frames_ = kGateFrames;
  }
  std::string name() const override { return "sphere"; }

  /// A blob worth verifying: centre and radius estimate [px]; score: for a box-response blob its
  /// contrast to its surround over the surround's deviation (+ 4 grey levels), for an outline of the
  /// gradient vote the number of its 24 samples with a radial gradient. An outline (the vote's, or
  /// the last frame's when tracking) also has its semi-minor axis `minor` [px] (0: unknown) and the
  /// major axis direction `angle` [rad]; `radius` is then the semi-major axis.
  struct Candidate {
    double u{0}, v{0}, radius{0}, score{0}, minor{0}, angle{0};
  };
  /// Step 1 on the whole frame: the strongest blobs, roundest first (at most 20 x tracker.max_candidates).
  std::vector<Candidate> candidates(const vpImage<unsigned char>& I);
  /// Steps 2-4 for one candidate, reading the pixels of `bounds` only (empty: the whole image);
  /// `fitted` receives the verified outline (radius 0 if none).
  MarkerMeasurement verify(const vpImage<unsigned char>& I, const Candidate& c, Candidate& fitted,
                           const PixelWindow& bounds = {}) const;

 private:
  /// The frame's 4x4 block sums (W x H blocks) and the integral images of their means and squares.
  void blockIntegrals(const vpImage<unsigned char>& I, int W, int H);
  /// The box half-sizes searched [decimated px], one per image size a sphere can have.
  std::vector<int> boxScales() const;
  /// The centre-minus-surround response of half-size h on the grid of `pitch` into response_map_.
  void boxResponse(int W, int H, int h, int pitch);
  /// Local maxima of response_map_ on the grid of `pitch`, on the rows a sphere can lie on.
  void responsePeaks(int W, int H, int h, int pitch, std::vector<Candidate>& out) const;
  /// Of `kept`, those whose cheap 16-ray outline is round, roundest first (at most 20 x max_candidates).
  std::vector<Candidate> roundest(const vpImage<unsigned char>& I, const std::vector<Candidate>& kept) const;
  /// Outlines of radial gradient on the rows a sphere can lie on (the camera model's ellipses, with
  /// a smooth inside), most complete first.
  std::vector<Candidate> gradientOutlines(const vpImage<unsigned char>& I);
  /// Image row [px] of the centre of a sphere on its mast with image radius `radius` [px], and the
  /// `slack` [px] a candidate may lie off it.
  double markerRow(double radius, double& slack) const;

  CameraModel camera_;
  CameraMount mount_;
  MarkerSpec marker_;
  TrackerOptions opt_;
  CameraResponse response_;
  double min_radius_px_{0}, max_radius_px_{0};  // image radii a candidate may have [px]
  std::vector<int> decimated_;                  // 4x4 block sums of the frame
  std::vector<double> integral_, integral_sq_;  // integral images of the block means and their squares
  std::vector<float> response_map_;             // per scale, centre minus surround over the surround's deviation
  cv::Mat smoothed_, gx_, gy_;                  // the frame smoothed, and its Sobel gradients
  /// A measurement agrees with the track: within the range and bearing the predecessor can have
  /// moved since it was last measured (always, once the track is kGateFrames old).
  bool consistentWithTrack(const MarkerMeasurement& m) const;

  /// Starts a track at the measurement (status ok or out_of_range) of the outline `fitted`.
  void follow(const MarkerMeasurement& m, const Candidate& fitted);

  /// Frames after which a lost track no longer gates the search (1 s at 30 Hz).
  static constexpr int kGateFrames = 30;
  bool have_last_{false};
  Candidate last_;                            // the last verified outline, searched first
  double track_range_{0}, track_bearing_{0};  // its measurement [m, rad]
  int lost_frames_{kGateFrames};              // frames since it (kGateFrames: no track)
};

}  // namespace platoon
