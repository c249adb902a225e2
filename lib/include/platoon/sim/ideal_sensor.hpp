#pragma once
#include <random>

#include "platoon/core/field_of_view.hpp"
#include "platoon/sim/sensor.hpp"

namespace platoon {

/// Optional zero-mean Gaussian measurement noise of the ideal sensor (0 = exact).
struct RangeBearingNoise {
  double range_sigma_m{0.0};      ///< [m]
  double bearing_sigma_rad{0.0};  ///< [rad]
};

/// Exact d and beta from the poses, "not visible" outside the camera's range or angle of view.
class IdealSensor final : public Sensor {
 public:
  explicit IdealSensor(const FieldOfView& fov, const RangeBearingNoise& noise = {}, unsigned long long seed = 1);
  Measurement measure(const std::vector<Pose2>& poses, const std::vector<Command>& commands, std::size_t follower,
                      double t) override;
  /// Measures from the truth it is given, follower by follower (measure()'s values up to rounding).
  void measureAll(const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                  const std::vector<RangeBearing>& truth, double t, std::vector<Measurement>& out) override;
  std::string name() const override { return "ideal"; }

 private:
  Measurement measured(const RangeBearing& truth);  // what it reports when the truth is `truth`

  FieldOfView fov_;
  RangeBearingNoise noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> unit_{0.0, 1.0};
};

}  // namespace platoon
