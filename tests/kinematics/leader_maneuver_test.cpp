#include "platoon/kinematics/leader_maneuver.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "platoon/core/config_error.hpp"
#include "test_helpers.hpp"

using namespace platoon;

namespace {
LeaderManeuver bothWays() {
  return LeaderManeuver({{SegmentType::straight, 10.0, 0.3, 0.0},
                         {SegmentType::turn, 20.0, 0.3, 0.06},
                         {SegmentType::s_curve, 30.0, 0.2, -0.08},
                         {SegmentType::turn, 15.0, 0.3, -0.06}},
                        3.0);
}
}  // namespace

TEST(LeaderManeuver, StartsAtRestAndReachesCruise) {
  const LeaderManeuver m = bothWays();
  EXPECT_EQ(m.at(0.0).v, 0.0);
  EXPECT_NEAR(m.at(1.5).v, 0.15, 1e-12);  // half-way through the half-cosine ramp
  EXPECT_DOUBLE_EQ(m.at(5.0).v, 0.3);
  EXPECT_DOUBLE_EQ(m.duration(), 75.0);
}

TEST(LeaderManeuver, ContinuousAndBounded) {
  const LeaderManeuver m = bothWays();
  const double dt = 1e-4;
  Command prev = m.at(0.0);
  for (double t = dt; t < 80.0; t += dt) {
    const Command c = m.at(t);
    ASSERT_LE(std::abs(c.v - prev.v), 1e-3) << "v jumps at t = " << t;
    ASSERT_LE(std::abs(c.omega - prev.omega), 1e-3) << "omega jumps at t = " << t;
    ASSERT_LE(std::abs(c.v), m.maxSpeed() + 1e-15);
    ASSERT_LE(std::abs(c.omega), m.maxTurnRate() + 1e-15);
    prev = c;
  }
}

TEST(LeaderManeuver, TurnsBothWaysAndSCurveKeepsHeading) {
  const LeaderManeuver m = bothWays();
  double heading = 0.0, min_omega = 0.0, max_omega = 0.0, s_curve_heading = 0.0;
  const double dt = 1e-3;
  for (double t = 0.5 * dt; t < m.duration(); t += dt) {
    const double w = m.at(t).omega;
    heading += w * dt;
    if (t >= 30.0 && t < 60.0) s_curve_heading += w * dt;
    min_omega = std::min(min_omega, w);
    max_omega = std::max(max_omega, w);
  }
  EXPECT_NEAR(max_omega, 0.08, 1e-6);  // the S-curve's second half
  EXPECT_NEAR(min_omega, -0.08, 1e-6);
  EXPECT_NEAR(s_curve_heading, 0.0, 1e-9);
  // A turn of 20 s at 0.06 rad/s with 3 s half-cosine ramps at both ends turns 0.06 (20 - 3) rad.
  EXPECT_NEAR(heading, 0.06 * 17.0 - 0.06 * 12.0, 1e-6);
}

TEST(LeaderManeuver, AfterTheEndDrivesStraight) {
  const LeaderManeuver m = bothWays();
  EXPECT_DOUBLE_EQ(m.at(100.0).v, 0.3);
  EXPECT_EQ(m.at(100.0).omega, 0.0);
}

TEST(LeaderManeuver, IsConstantOverTheCruisesAndTheTurnsSteadyParts) {
  const LeaderManeuver m = bothWays();  // ramps of 3 s: constant on [3, 10], [13, 27], [63, 72], from 75
  EXPECT_TRUE(m.constantOver(3.0, 10.0));
  EXPECT_TRUE(m.constantOver(13.0, 27.0));
  EXPECT_TRUE(m.constantOver(63.5, 64.0));
  EXPECT_TRUE(m.constantOver(80.0, 81.0));
  EXPECT_FALSE(m.constantOver(2.9, 3.1));    // the speed's ramp
  EXPECT_FALSE(m.constantOver(9.9, 10.1));   // into the turn
  EXPECT_FALSE(m.constantOver(12.9, 13.1));  // the turn rate's ramp
  EXPECT_FALSE(m.constantOver(26.9, 27.1));
  EXPECT_FALSE(m.constantOver(40.0, 40.01));  // an S-curve
  EXPECT_FALSE(m.constantOver(74.9, 75.1));
  // A cruise at the speed it starts with has no ramp.
  EXPECT_TRUE(LeaderManeuver({{SegmentType::straight, 5.0, 0.3, 0.0}}, 3.0, 0.3).constantOver(0.0, 1.0));
}

namespace {
// Maneuvers whose segments end between 30 Hz samples, without ramps, with a turn all ramp (its ramp
// of 4 s is half of it), and with no segment at all; bothWays() first.
std::vector<LeaderManeuver> variety() {
  const std::vector<ManeuverSegment> offset{{SegmentType::straight, 10.01, 0.3, 0.0},
                                            {SegmentType::turn, 19.995, 0.3, 0.06},
                                            {SegmentType::s_curve, 30.013, 0.2, -0.08},
                                            {SegmentType::turn, 8.0, 0.25, -0.06},
                                            {SegmentType::straight, 5.0, 0.25, 0.0}};
  return {bothWays(), LeaderManeuver(offset, 3.0), LeaderManeuver(offset, 0.0), LeaderManeuver(offset, 5.0),
          LeaderManeuver({}, 3.0, 0.2)};
}

// The time of sample j of n in period k of a 30 Hz loop: its start (j = -1/2) or a midpoint.
double sampleTime(int k, double j, std::size_t n) {
  return k / 30.0 + (j + 0.5) * (1.0 / 30.0 / static_cast<double>(n));
}
}  // namespace

TEST(LeaderManeuver, WhereItIsConstantEverySampleIsTheSameCommand) {
  // A period it calls constant: at() the same at its start and at the 10 sub-steps' midpoints, the
  // samples a simulation integrates.
  for (const LeaderManeuver& m : variety()) {
    int constant = 0;
    for (int k = 0; k < 30 * 80; ++k) {
      if (!m.constantOver(k / 30.0, (k + 1) / 30.0)) continue;
      ++constant;
      const Command c = m.at(k / 30.0);
      for (int j = 0; j < 10; ++j) {
        const Command cj = m.at(sampleTime(k, j, 10));
        ASSERT_TRUE(cj.v == c.v && cj.omega == c.omega) << "period " << k << ", sub-step " << j;
      }
    }
    EXPECT_GT(constant, 30 * 15);  // every one has cruises or steady turns
  }
  // bothWays(): the intervals listed above, up to their ends' rounding
  int constant = 0;
  for (int k = 0; k < 30 * 80; ++k) constant += bothWays().constantOver(k / 30.0, (k + 1) / 30.0);
  EXPECT_NEAR(constant, 30 * (7 + 14 + 9 + 5), 3);
}

TEST(LeaderManeuver, MidpointsAreTheCommandsAtTheSubStepsMidpoints) {
  // Every 30 Hz period of each maneuver and after its end, in 10 and in 1000 sub-steps: the stepped
  // half-cosines and sine against at()'s, periods across two segments included.
  for (const LeaderManeuver& m : variety()) {
    for (const std::size_t n : {std::size_t{10}, std::size_t{1000}}) {
      std::vector<Command> got(n);
      double worst = 0.0;
      for (int k = 0; k < 30 * 80; ++k) {
        m.midpoints(k / 30.0, 1.0 / 30.0 / static_cast<double>(n), n, got.data());
        for (std::size_t j = 0; j < n; ++j) {
          const Command want = m.at(sampleTime(k, static_cast<double>(j), n));
          worst = std::max({worst, std::abs(got[j].v - want.v), std::abs(got[j].omega - want.omega)});
        }
      }
      EXPECT_LT(worst, n == 10 ? 1e-15 : 1e-13) << n << " sub-steps";
      std::cout << n << " sub-steps: worst " << worst << "\n";
    }
  }
}

TEST(LeaderManeuver, ConstantOverRefusesWhatItCannotTell) {
  const LeaderManeuver m = bothWays();
  EXPECT_FALSE(m.constantOver(-1.0, -0.5));
  EXPECT_FALSE(m.constantOver(5.0, 4.0));
  EXPECT_FALSE(m.constantOver(std::nan(""), 5.0));
  EXPECT_TRUE(LeaderManeuver({}, 3.0, 0.2).constantOver(0.0, 1.0));  // no segment: start_speed forever
}

TEST(LeaderManeuver, RejectsBadSegments) {
  EXPECT_THROW(LeaderManeuver({{SegmentType::turn, 0.0, 0.3, 0.1}}, 1.0), ConfigError);
  EXPECT_THROW(LeaderManeuver({{SegmentType::turn, 5.0, std::nan(""), 0.1}}, 1.0), ConfigError);
  EXPECT_THROW(LeaderManeuver({{SegmentType::turn, 5.0, 0.3, 0.1}}, -1.0), ConfigError);
  try {
    LeaderManeuver({{SegmentType::straight, 1.0, 0.3, 0.0}, {SegmentType::turn, -2.0, 0.3, 0.1}}, 1.0);
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "leader.segments[1].duration_s");
  }
}

TEST(LeaderManeuver, SegmentTypeNamesRoundTrip) {
  for (SegmentType t : {SegmentType::straight, SegmentType::turn, SegmentType::s_curve}) {
    SegmentType parsed{};
    ASSERT_TRUE(parseSegmentType(toString(t), parsed));
    EXPECT_EQ(parsed, t);
  }
  SegmentType dummy{};
  EXPECT_FALSE(parseSegmentType("zigzag", dummy));
}
