#include "platoon/sim/ideal_sensor.hpp"

#include "platoon/kinematics/unicycle.hpp"

namespace platoon {

IdealSensor::IdealSensor(const FieldOfView& fov, const RangeBearingNoise& noise, unsigned long long seed)
    : fov_(fov), noise_(noise), rng_(seed) {}

Measurement IdealSensor::measure(const std::vector<Pose2>& poses, const std::vector<Command>&, std::size_t follower,
                                 double) {
  const RangeBearing truth = rangeBearing(poses[follower], poses[follower - 1]);
  if (!fov_.contains(truth)) return Measurement{};
  Measurement m{true, truth.range, truth.bearing};
  if (noise_.range_sigma_m > 0.0) m.range += noise_.range_sigma_m * unit_(rng_);
  if (noise_.bearing_sigma_rad > 0.0) m.bearing += noise_.bearing_sigma_rad * unit_(rng_);
  return m;
}

}  // namespace platoon
