#include "platoon/sim/ideal_sensor.hpp"

#include "platoon/kinematics/unicycle.hpp"
#include "test_helpers.hpp"

using namespace platoon;

namespace {
Measurement see(const Pose2& pred, const Pose2& self = Pose2{}) {
  IdealSensor s(FieldOfView{2.0, deg2rad(90)});
  return s.measure({pred, self}, {Command{}, Command{}}, 1, 0.0);
}
}  // namespace

TEST(IdealSensor, ExactInsideTheView) {
  const Measurement m = see(Pose2{1.0, 0.5, 0.2});
  ASSERT_TRUE(m.visible);
  EXPECT_DOUBLE_EQ(m.range, std::hypot(1.0, 0.5));
  EXPECT_DOUBLE_EQ(m.bearing, std::atan2(0.5, 1.0));
  EXPECT_GT(m.bearing, 0.0);  // to the left
}

TEST(IdealSensor, NotVisibleBeyondRange) {
  EXPECT_TRUE(see(Pose2{1.99, 0.0, 0.0}).visible);
  EXPECT_FALSE(see(Pose2{2.0, 0.0, 0.0}).visible);
  EXPECT_FALSE(see(Pose2{2.5, 0.0, 0.0}).visible);
}

TEST(IdealSensor, NotVisibleOutsideTheAngleOfView) {
  const auto at = [](double bearing_deg) {
    return see(Pose2{std::cos(deg2rad(bearing_deg)), std::sin(deg2rad(bearing_deg)), 0.0}).visible;
  };
  EXPECT_TRUE(at(44.9));
  EXPECT_TRUE(at(-44.9));
  EXPECT_FALSE(at(45.1));
  EXPECT_FALSE(at(-45.1));
  EXPECT_FALSE(at(180.0));  // behind
}

TEST(IdealSensor, SeededNoiseIsReproducibleAndHasTheRightSpread) {
  const RangeBearingNoise noise{0.01, deg2rad(0.2)};
  IdealSensor a(FieldOfView{}, noise, 42), b(FieldOfView{}, noise, 42);
  const std::vector<Pose2> poses{Pose2{1.0, 0.0, 0.0}, Pose2{}};
  double sum2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Measurement ma = a.measure(poses, {Command{}, Command{}}, 1, 0.0),
                      mb = b.measure(poses, {Command{}, Command{}}, 1, 0.0);
    ASSERT_EQ(ma.range, mb.range);
    sum2 += (ma.range - 1.0) * (ma.range - 1.0);
  }
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.01, 0.0003);
}
