#pragma once
// Sphere tracker. A sphere of radius R at distance D subtends a cone of half-angle a, sin(a) = R / D;
// its image is an ellipse whose major axis is radial, and the rays through the two major-axis ends
// enclose 2a. So:
//   1. find the bright blob (Otsu threshold, connected components; the largest plausible one, in a
//      window around the last detection when there is one, else the whole image);
//   2. locate its outline to sub-pixel accuracy along rays from the blob centre: the edge is where
//      the covered fraction (I - background) / (limb - background), integrated across the edge,
//      puts it (exact for a box-filtered edge, unlike a level crossing); the limb brightness is
//      extrapolated from the inside profile, since a shaded sphere darkens towards its limb;
//   3. fit an ellipse (cv::fitEllipseDirect); when the residual is high (another sphere further ahead
//      merged into the blob), a RANSAC over 5-point fits finds the dominant outline; reject poor fits
//      and outlines whose minor axis does not match the sphere predicted from the major axis;
//   4. D = R / sin(a) from the rays through the major-axis ends (not from the blob's area, which
//      under-reads the radius), centre direction = the bisector of the two rays.

#include "platoon/perception/marker_tracker.hpp"

namespace platoon {

class SphereTracker final : public MarkerTracker {
 public:
  SphereTracker(const CameraModel& camera, const CameraMount& mount, const MarkerSpec& marker,
                const TrackerOptions& options);
  MarkerMeasurement track(const vpImage<unsigned char>& I) override;
  void reset() override { have_last_ = false; }
  std::string name() const override { return "sphere"; }

 private:
  MarkerMeasurement trackIn(const vpImage<unsigned char>& I, int left, int top, int right, int bottom);

  CameraModel camera_;
  CameraMount mount_;
  MarkerSpec marker_;
  TrackerOptions opt_;
  bool have_last_{false};
  double last_u_{0}, last_v_{0}, last_radius_{0};
};

}  // namespace platoon
