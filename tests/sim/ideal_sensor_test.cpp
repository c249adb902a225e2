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

TEST(IdealSensor, MeasureAllFromTheTruthIsMeasureFollowerByFollower) {
  // Three followers (the last out of view), noisy: the same values and the same noise draws, in
  // the same order, whether measured from the loop's truth or one by one; without the truth,
  // measureAll measures one by one.
  const RangeBearingNoise noise{0.01, deg2rad(0.2)};
  const std::vector<Pose2> poses{Pose2{3.0, 0.2, 0.1}, Pose2{2.2, 0.0, 0.05}, Pose2{1.4, -0.3, 0.0}, Pose2{-1.0, 0, 0}};
  const std::vector<Command> commands(poses.size());
  std::vector<RangeBearing> truth;
  for (std::size_t i = 1; i < poses.size(); ++i) truth.push_back(rangeBearing(poses[i], poses[i - 1]));
  IdealSensor one(FieldOfView{2.0, deg2rad(90)}, noise, 7), all(FieldOfView{2.0, deg2rad(90)}, noise, 7),
      no_truth(FieldOfView{2.0, deg2rad(90)}, noise, 7);
  for (int step = 0; step < 3; ++step) {
    std::vector<Measurement> from_truth, without;
    all.measureAll(poses, commands, truth, 0.0, from_truth);
    no_truth.measureAll(poses, commands, {}, 0.0, without);
    ASSERT_EQ(from_truth.size(), 3u);
    ASSERT_EQ(without.size(), 3u);
    for (std::size_t i = 1; i < poses.size(); ++i) {
      const Measurement m = one.measure(poses, commands, i, 0.0);
      for (const Measurement& other : {from_truth[i - 1], without[i - 1]}) {
        EXPECT_EQ(other.visible, m.visible) << i;
        EXPECT_EQ(other.range, m.range) << i;
        EXPECT_EQ(other.bearing, m.bearing) << i;
      }
    }
    EXPECT_FALSE(from_truth[2].visible);  // 2.4 m behind its predecessor
  }
}
