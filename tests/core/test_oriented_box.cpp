#include <gtest/gtest.h>

#include <cmath>

#include "gw/oriented_box.hpp"

namespace gw {

TEST(OrientedBox, AxisAlignedCases) {
  const OrientedBox a{0, 0, 0, 4, 2};
  EXPECT_TRUE(boxes_overlap(a, {3.9, 0, 0, 4, 2}));
  EXPECT_FALSE(boxes_overlap(a, {4.1, 0, 0, 4, 2}));
  EXPECT_TRUE(boxes_overlap(a, {0, 1.9, 0, 4, 2}));
  EXPECT_FALSE(boxes_overlap(a, {0, 2.1, 0, 4, 2}));
}

TEST(OrientedBox, RotatedCornerCases) {
  // A square rotated 45° reaches sqrt(2) from its centre along the x axis.
  const OrientedBox a{0, 0, 0, 2, 2};
  EXPECT_TRUE(boxes_overlap(a, {2.3, 0, M_PI / 4, 2, 2}));
  EXPECT_FALSE(boxes_overlap(a, {2.5, 0, M_PI / 4, 2, 2}));
  // Diagonal neighbours whose bounding circles overlap but the boxes do not.
  EXPECT_FALSE(boxes_overlap({0, 0, M_PI / 4, 4, 1}, {1.6, -1.6, M_PI / 4, 4, 1}));
}

TEST(OrientedBox, FromPoseAndSize) {
  const OrientedBox b = box_of({1, 2, 0.5}, {4.0, 1.8, 1.5});
  EXPECT_EQ(b.x, 1);
  EXPECT_EQ(b.length, 4.0);
  EXPECT_EQ(b.width, 1.8);
}

TEST(OrientedBox, OverlapDepthIsThePenetrationAlongTheShallowestAxis) {
  const OrientedBox a{0, 0, 0, 4, 2};
  EXPECT_NEAR(overlap_depth(a, {3.5, 0, 0, 4, 2}), 0.5, 1e-12);  // 0.5 m into it along x
  EXPECT_NEAR(overlap_depth(a, {0, 1.5, 0, 4, 2}), 0.5, 1e-12);  // and along y
  EXPECT_NEAR(overlap_depth(a, {1, 0.2, 0, 4, 2}), 1.8, 1e-12);  // y is the shallower axis
  EXPECT_NEAR(overlap_depth(a, {4, 0, 0, 4, 2}), 0.0, 1e-12);    // touching
  EXPECT_NEAR(overlap_depth(a, {5, 0, 0, 4, 2}), -1.0, 1e-12);   // a 1 m gap
  EXPECT_TRUE(boxes_overlap(a, {4, 0, 0, 4, 2}));
}

}  // namespace gw
