#pragma once
// The pictures of a run video (run_video.hpp), each drawn into a region of a BGR frame:
//   TopView      the platoon from above: bodies coloured by follower state, each camera's field of
//                view clipped at its range, the desired distance, trails, a scale bar and the time;
//   drawCamera   one camera's frame with the tracker's result (outline or tag corners, range,
//                bearing, status); with ROI readout, the pixels outside this frame's window are
//                from the camera's last whole frame and are shown dimmed;
//   FunnelStrip  e_d and e_beta of one follower inside their funnels -Ml rho(t) < e < Mu rho(t)
//                (paper eq. PP_inequalities), with a cursor at the current time.

#include <visp3/core/vpImage.h>
#include <opencv2/core.hpp>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "platoon/camera/camera_model.hpp"
#include "platoon/camera/mounting.hpp"
#include "platoon/control/ppc_controller.hpp"
#include "platoon/perception/marker_tracker.hpp"
#include "platoon/sim/platoon_simulation.hpp"

namespace platoon {

/// How a follower stands against its funnels, from its true errors (the colour of its body).
enum class FollowerState : std::uint8_t {
  inside,      ///< both errors inside their funnels, by more than 10 % of each bound
  near_bound,  ///< inside, but within 10 % of a funnel bound
  outside,     ///< an error on or outside its funnel
  lost,        ///< the marker-loss policy holds or stops: the predecessor is not seen
};
const char* toString(FollowerState state);

/// The state of follower step `f` at time t [s] under `law`'s funnels.
FollowerState followerState(const FollowerStep& f, const PpcController& law, double t);

/// The colour [BGR] a state is drawn in (the leader's is leaderColour()).
cv::Scalar stateColour(FollowerState state);
cv::Scalar leaderColour();

/// Where the top view puts the world: pixel = origin + px_per_m (x - centre_x, -(y - centre_y)).
struct TopViewMapping {
  double centre_x_m{0.0}, centre_y_m{0.0};    ///< the world point at `origin` [m]
  double px_per_m{1.0};                       ///< scale [px/m]
  double origin_u_px{0.0}, origin_v_px{0.0};  ///< pixel of the centre, in the frame [px]
  cv::Point2d toPixel(double x, double y) const {
    return {origin_u_px + px_per_m * (x - centre_x_m), origin_v_px - px_per_m * (y - centre_y_m)};
  }
};

struct TopViewConfig {
  cv::Rect region;             ///< where in the frame [px]
  double span_m{10.0};         ///< world extent across the region's smaller side [m]
  double trail_s{5.0};         ///< trail length [s]
  double body_length_m{0.30};  ///< drawn body, along the heading [m]
  double body_width_m{0.24};   ///< [m]
  CameraModel camera;          ///< the followers' camera: angle of view and range
  CameraMount mount;           ///< where it sits on the body
  double d_des{0.75};          ///< desired distance, drawn as an arc inside the view [m]
};

/// The platoon from above; the view follows the platoon's centre, north up.
class TopView {
 public:
  explicit TopView(const TopViewConfig& config);
  /// Remembers the step's poses (trails). Steps come in order.
  void add(const PlatoonStep& step);
  /// Draws the last step added, each follower in its state's colour.
  void draw(cv::Mat& frame, const std::vector<FollowerState>& states) const;
  /// The mapping of the last step added.
  const TopViewMapping& mapping() const { return mapping_; }

 private:
  struct TrailPoint {
    double t, x, y;
  };
  TopViewConfig config_;
  std::vector<Pose2> poses_;                    // [0] leader, [i] follower i, at t_
  std::vector<std::deque<TrailPoint>> trails_;  // the same indices
  double t_{0.0};
  TopViewMapping mapping_;
};

/// What one camera read out at a step, for drawCamera.
struct CameraTile {
  std::size_t follower{0};                       ///< i (0: not shown)
  const vpImage<unsigned char>* image{nullptr};  ///< the camera's frame buffer
  PixelWindow read;                              ///< the pixels of this frame (empty: all)
  MarkerMeasurement measured;                    ///< what its tracker measured
  std::string caption;                           ///< extra text (platoon-track: the command)
};

/// Draws the camera's frame scaled into `region` of `frame`, with the tracker's result.
void drawCamera(cv::Mat& frame, const cv::Rect& region, const CameraTile& tile);

/// The regions of n camera tiles in `area`, in rows of 4:3 tiles as large as fit.
std::vector<cv::Rect> mosaicRegions(const cv::Rect& area, std::size_t n);

/// e_d and e_beta of one follower over the run, inside their funnels.
class FunnelStrip {
 public:
  /// @param region where in the frame [px]; @param duration_s the time axis [0, duration]
  FunnelStrip(const cv::Rect& region, const PpcController& law, double duration_s, const std::string& title);
  /// Adds the errors at t [s] (t increasing); a non-finite error leaves a gap.
  void add(double t, double e_d, double e_beta);
  /// Draws the strip with a cursor at t [s].
  void draw(cv::Mat& frame, double t) const;

 private:
  struct Panel {
    cv::Rect box;         // plot area, in the strip's own coordinates
    double lower, upper;  // the value axis
  };
  cv::Point2d toPixel(const Panel& p, double t, double e) const;
  cv::Rect region_;
  double duration_s_;
  Panel d_, beta_;
  cv::Mat strip_;  // background, funnels and the errors so far
  double last_t_{-1.0}, last_e_d_{0.0}, last_e_beta_{0.0};
  bool have_last_{false};
};

}  // namespace platoon
