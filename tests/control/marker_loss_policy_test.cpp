#include "platoon/control/marker_loss_policy.hpp"

#include "test_helpers.hpp"

using namespace platoon;

TEST(MarkerLossPolicy, NeverSeenMeansStopped) {
  MarkerLossPolicy p(MarkerLossParams{0.5});
  const Command c = p.apply(false, Command{1.0, 1.0}, 0.0);
  EXPECT_EQ(p.mode(), FollowerMode::lost_stop);
  EXPECT_EQ(c.v, 0.0);
  EXPECT_EQ(c.omega, 0.0);
}

TEST(MarkerLossPolicy, HoldsThenStopsThenRecovers) {
  MarkerLossPolicy p(MarkerLossParams{0.5});
  const Command seen{0.3, -0.1};
  EXPECT_EQ(p.apply(true, seen, 1.0).v, 0.3);
  EXPECT_EQ(p.mode(), FollowerMode::tracking);

  const Command held = p.apply(false, Command{9.0, 9.0}, 1.4);  // fresh command ignored when unseen
  EXPECT_EQ(p.mode(), FollowerMode::lost_hold);
  EXPECT_EQ(held.v, 0.3);
  EXPECT_EQ(held.omega, -0.1);
  EXPECT_EQ(p.apply(false, Command{}, 1.5).v, 0.3);  // exactly hold_s after: still held

  const Command stopped = p.apply(false, Command{}, 1.6);
  EXPECT_EQ(p.mode(), FollowerMode::lost_stop);
  EXPECT_EQ(stopped.v, 0.0);
  EXPECT_EQ(stopped.omega, 0.0);

  const Command back = p.apply(true, Command{0.2, 0.05}, 3.0);
  EXPECT_EQ(p.mode(), FollowerMode::tracking);
  EXPECT_EQ(back.v, 0.2);
}

TEST(MarkerLossPolicy, ZeroHoldStopsAtOnce) {
  MarkerLossPolicy p(MarkerLossParams{0.0});
  p.apply(true, Command{0.3, 0.0}, 1.0);
  EXPECT_EQ(p.apply(false, Command{}, 1.01).v, 0.0);
  EXPECT_EQ(p.mode(), FollowerMode::lost_stop);
}
