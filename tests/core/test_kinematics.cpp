#include <gtest/gtest.h>

#include "gw/metrics/kinematics.hpp"

namespace gw::metrics {

TEST(Kinematics, SpeedAndAccelerationPerStep) {
  // 1 m, then 2 m, then 2 m per 0.5 s step, from 1 m/s.
  const auto p = speed_profile({{1, 0}, {3, 0}, {5, 0}}, {0, 0}, 0.5, 1.0);
  ASSERT_EQ(p.speed.size(), 3u);
  EXPECT_DOUBLE_EQ(p.time[2], 1.5);
  EXPECT_DOUBLE_EQ(p.speed[0], 2.0);
  EXPECT_DOUBLE_EQ(p.speed[1], 4.0);
  EXPECT_DOUBLE_EQ(p.acceleration[0], 2.0);  // (2 - 1) / 0.5
  EXPECT_DOUBLE_EQ(p.acceleration[1], 4.0);
  EXPECT_DOUBLE_EQ(p.acceleration[2], 0.0);
}

TEST(Kinematics, GroundTruthStartsAtTheEgo) {
  Scene s;
  s.period = 0.5;
  Frame f;
  f.ego.pose = {10, 5, 0};
  f.ego.vx = 3;
  f.ego.vy = 4;
  f.ego.future = {{12.5, 5, 0}, {15, 5, 0}};
  s.frames.push_back(f);
  const auto p = ground_truth_profile(s, 0);
  ASSERT_EQ(p.speed.size(), 2u);
  EXPECT_DOUBLE_EQ(p.speed[0], 5.0);
  EXPECT_DOUBLE_EQ(p.acceleration[0], 0.0);  // 5 m/s before and after
}

}  // namespace gw::metrics
