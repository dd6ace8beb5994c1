#include <gtest/gtest.h>

#include "label_layout.hpp"

namespace gw::viewer {
namespace {

bool overlap(const LabelPlacement& a, const LabelRequest& ra, const LabelPlacement& b,
             const LabelRequest& rb) {
  return a.x < b.x + rb.width && b.x < a.x + ra.width && a.y < b.y + rb.height &&
         b.y < a.y + ra.height;
}

TEST(LabelLayout, LabelsOnOnePointAreSpreadWithoutOverlap) {
  std::vector<LabelRequest> r(8, {200, 200, 40, 13, 5});
  const auto p = place_labels(r, 800, 600, 3);
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_TRUE(p[i].shown) << i;
    for (std::size_t j = i + 1; j < p.size(); ++j) EXPECT_FALSE(overlap(p[i], r[i], p[j], r[j]));
  }
  EXPECT_FALSE(p[0].leader);  // the first takes the default spot, beside its anchor
  EXPECT_FLOAT_EQ(p[0].x, 206);
  EXPECT_FLOAT_EQ(p[0].y, 187);
  int leaders = 0;
  for (const auto& q : p) leaders += q.leader;
  EXPECT_EQ(leaders, 2);  // six spots beside the anchor, then out along leader lines
}

TEST(LabelLayout, TheImportantOneWinsTheDefaultSpot) {
  std::vector<LabelRequest> r{{100, 100, 40, 13, 5}, {100, 100, 40, 13, 0}};
  const auto p = place_labels(r, 800, 600, 3);
  EXPECT_FLOAT_EQ(p[1].x, 106);  // priority 0 placed first
  EXPECT_FLOAT_EQ(p[1].y, 87);
  EXPECT_TRUE(p[0].shown);
  EXPECT_FALSE(overlap(p[0], r[0], p[1], r[1]));
}

TEST(LabelLayout, ACrowdDropsTheUnimportantButNeverTheAlwaysShown) {
  std::vector<LabelRequest> r(200, {50, 50, 30, 13, 5});
  r.push_back({50, 50, 30, 13, 0});  // the ego, at the same spot as everyone
  const auto p = place_labels(r, 120, 100, 3);
  int shown = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) shown += p[i].shown;
  EXPECT_LT(shown, 20);
  EXPECT_TRUE(p.back().shown);
}

TEST(LabelLayout, AnchorsOutsideThePictureAreLeftOut) {
  const auto p = place_labels({{-5, 10, 20, 13, 0}, {10, 900, 20, 13, 0}}, 800, 600, 3);
  EXPECT_FALSE(p[0].shown);
  EXPECT_FALSE(p[1].shown);
}

}  // namespace
}  // namespace gw::viewer
