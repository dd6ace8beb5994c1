#include <gtest/gtest.h>

#include "gw/model/plan_attention.hpp"

namespace gw {

namespace {

// 2 heads x 2 plan queries over 3 agents x 2 modes and W_ego (7 columns); slot 0 holds agent 2,
// slot 1 the ego's own feature, slot 2 is padding (agent 0 masked out).
struct Case {
  nn::Mat attn = nn::Mat::Zero(4, 7);
  model::NeighbourSelection sel;
  Case() {
    sel.index = {2, -1, 0};
    sel.mask = {1, 1, 0};
    // head 0: q0, q1; head 1: q0, q1. Columns: a0m0 a0m1 a1m0 a1m1 a2m0 a2m1 w_ego.
    attn.row(0) << 0, 0, 0, 0, 0.5f, 0.25f, 0.25f;
    attn.row(1) << 0, 0, 0, 0, 0.1f, 0.1f, 0.8f;
    attn.row(2) << 0, 0, 0, 0, 0.0f, 1.0f, 0.0f;
    attn.row(3) << 0, 0, 0, 0, 0.3f, 0.3f, 0.4f;
  }
};

}  // namespace

TEST(PlanAttentionBySlot, SumsAnAgentsModesAndAveragesTheHeads) {
  const Case c;
  const nn::Mat m = model::plan_attention_by_slot(c.attn, 2, -1, c.sel, 3);
  ASSERT_EQ(m.rows(), 2);
  ASSERT_EQ(m.cols(), 4);  // K slots and W_ego
  EXPECT_FLOAT_EQ(m(0, 0), (0.75f + 1.0f) / 2);
  EXPECT_FLOAT_EQ(m(0, 3), (0.25f + 0.0f) / 2);
  EXPECT_FLOAT_EQ(m(1, 0), (0.2f + 0.6f) / 2);
  EXPECT_FLOAT_EQ(m(1, 3), (0.8f + 0.4f) / 2);
  for (Eigen::Index q = 0; q < 2; ++q) {
    EXPECT_EQ(m(q, 1), 0.0f) << "the ego's slot has no modes";
    EXPECT_EQ(m(q, 2), 0.0f) << "padding";
    EXPECT_FLOAT_EQ(m.row(q).sum(), 1.0f);
  }
}

TEST(PlanAttentionBySlot, OneHead) {
  const Case c;
  const nn::Mat m = model::plan_attention_by_slot(c.attn, 2, 1, c.sel, 3);
  EXPECT_FLOAT_EQ(m(0, 0), 1.0f);
  EXPECT_FLOAT_EQ(m(1, 0), 0.6f);
  EXPECT_FLOAT_EQ(m(1, 3), 0.4f);
}

TEST(PlanAttentionBySlot, EmptyWithoutTheTensorOrWhenTheShapesDisagree) {
  const Case c;
  EXPECT_EQ(model::plan_attention_by_slot(nn::Mat(), 2, -1, c.sel, 3).size(), 0);
  EXPECT_EQ(model::plan_attention_by_slot(c.attn, 3, -1, c.sel, 3).size(), 0);  // 4 rows, 3 heads
  EXPECT_EQ(model::plan_attention_by_slot(c.attn, 2, -1, c.sel, 4).size(), 0);  // 7 != 4 M + 1
  EXPECT_EQ(model::plan_attention_by_slot(c.attn, 2, -1, c.sel, 0).size(), 0);
}

}  // namespace gw
