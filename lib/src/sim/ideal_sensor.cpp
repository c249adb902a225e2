#include "platoon/sim/ideal_sensor.hpp"

#include "platoon/kinematics/unicycle.hpp"

namespace platoon {

IdealSensor::IdealSensor(const FieldOfView& fov, const RangeBearingNoise& noise, unsigned long long seed)
    : fov_(fov), noise_(noise), rng_(seed) {}

Measurement IdealSensor::measure(const std::vector<Pose2>& poses, const std::vector<Command>&, std::size_t follower,
                                 double) {
  return measured(rangeBearing(poses[follower], poses[follower - 1]));
}

void IdealSensor::measureAll(const std::vector<Pose2>& poses, const std::vector<Command>& commands,
                             const std::vector<RangeBearing>& truth, double t, std::vector<Measurement>& out) {
  out.resize(poses.size() - 1);
  if (truth.size() != out.size()) return Sensor::measureAll(poses, commands, truth, t, out);  // measure() each
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = measured(truth[i]);
}

Measurement IdealSensor::measured(const RangeBearing& truth) {
  if (!fov_.contains(truth)) return Measurement{};
  Measurement m{true, truth.range, truth.bearing};
  if (noise_.range_sigma_m > 0.0) m.range += noise_.range_sigma_m * unit_(rng_);
  if (noise_.bearing_sigma_rad > 0.0) m.bearing += noise_.bearing_sigma_rad * unit_(rng_);
  return m;
}

}  // namespace platoon
