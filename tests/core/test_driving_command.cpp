#include <gtest/gtest.h>

#include <cmath>

#include "gw/driving_command.hpp"

namespace gw {

TEST(DrivingCommand, FromHeadingChangeAtTheEndOfTheFuture) {
  const Pose ego{0, 0, 0.1};
  EXPECT_EQ(derive_command(ego, {}), Command::Straight);
  EXPECT_EQ(derive_command(ego, {{10, 0, 0.1}, {20, 1, 0.3}}), Command::Straight);
  EXPECT_EQ(derive_command(ego, {{10, 0, 0.3}, {20, 5, 0.1 + 1.2}}), Command::Left);
  EXPECT_EQ(derive_command(ego, {{10, 0, 0.0}, {20, -5, 0.1 - 0.5}}), Command::Right);
}

TEST(DrivingCommand, WrapsAroundPi) {
  // From heading 170° to -170° is a 20°+ left turn, not a 340° right turn.
  const double d = M_PI / 180;
  EXPECT_EQ(derive_command({0, 0, 170 * d}, {{0, 0, -165 * d}}), Command::Left);
  EXPECT_EQ(derive_command({0, 0, -170 * d}, {{0, 0, 165 * d}}), Command::Right);
}

}  // namespace gw
