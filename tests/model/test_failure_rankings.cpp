// The failure finder's two rankings beyond collision and L2: a collision with an agent that was
// not a neighbour (the model planned into what it did not see), and attention spent on static
// clutter.

#include <gtest/gtest.h>

#include "../support/source_dir.hpp"
#include "gw/debug/failure_ranking.hpp"
#include "gw/debug/frame_planner.hpp"
#include "gw/model/model_weights.hpp"
#include "gw/scene_io.hpp"

namespace gw::debug {

namespace {

const std::string kSmall = "/tests/fixtures/head_small/weights.safetensors";

// urban_stop_and_go frame 31: the small model's plan hits parked car #56 (golden
// collision_explained); with K = 3 #56 is a neighbour, with K = 1 it is trimmed.
FrameStats stats_with_k(int K) {
  const Scene scene = load_scene(GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  FramePlanner planner(model::ModelWeights::load(GW_SOURCE_DIR + kSmall));
  model::InferenceSettings s = planner.weights().config.defaults;
  s.K = K;
  planner.plan(scene, 31, s);
  return frame_stats(scene, 31, planner.trace(), planner.weights().config.arch.heads, s);
}

TEST(FailureRankings, ACollisionWithANeighbourIsNotUnseen) {
  const FrameStats st = stats_with_k(3);
  ASSERT_NE(st.explanation.find("#56 was a neighbour"), std::string::npos) << st.explanation;
  EXPECT_EQ(st.unseen_collision_agent, -1);
  EXPECT_LT(st.unseen_collision_m, 0);
}

TEST(FailureRankings, ACollisionWithATrimmedAgentIsUnseenAtItsDistance) {
  const FrameStats st = stats_with_k(1);
  ASSERT_GE(st.unseen_collision_agent, 0) << st.explanation;
  const Scene scene = load_scene(GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  const Frame& f = scene.frames[31];
  const AgentState* a = f.find_agent(st.unseen_collision_agent);
  ASSERT_TRUE(a);
  EXPECT_NEAR(st.unseen_collision_m, std::hypot(a->pose.x - f.ego.pose.x, a->pose.y - f.ego.pose.y),
              1e-9);
}

TEST(FailureRankings, AttentionOnAStaticAgentIsFound) {
  Scene scene = load_scene(GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  FramePlanner planner(model::ModelWeights::load(GW_SOURCE_DIR + kSmall));
  const model::InferenceSettings s = planner.weights().config.defaults;
  planner.plan(scene, 31, s);
  EXPECT_EQ(frame_stats(scene, 31, planner.trace(), 2, s).static_attention_agent, -1);  // all cars
  // The same trace with its first neighbour relabelled a traffic cone.
  const int row = planner.trace().selection.index.at(0);
  scene.frames[31].agents[static_cast<std::size_t>(row)].cls = AgentClass::TrafficCone;
  const FrameStats st = frame_stats(scene, 31, planner.trace(), 2, s);
  EXPECT_EQ(st.static_attention_agent, scene.frames[31].agents[static_cast<std::size_t>(row)].id);
  const nn::Mat mean = planner.trace().ecig_attn_mean(2);
  EXPECT_NEAR(st.static_attention, mean.col(0).mean(), 1e-6);
  EXPECT_GT(st.static_attention, 0.0);
}

}  // namespace

// The agent timeline's roles for #56 at frame 31: a neighbour with K = 3, trimmed with K = 1,
// excluded when excluded, and outside tau when tau is smaller than its distance.
TEST(AgentFrameRoles, FollowTheSelectionRules) {
  const Scene scene = load_scene(GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  const Frame& f = scene.frames[31];
  int row = -1;
  for (std::size_t i = 0; i < f.agents.size(); ++i) {
    if (f.agents[i].id == 56) row = static_cast<int>(i);
  }
  ASSERT_GE(row, 0);
  const AgentState* a = &f.agents[static_cast<std::size_t>(row)];
  FramePlanner planner(model::ModelWeights::load(GW_SOURCE_DIR + kSmall));
  auto role_with = [&](const model::InferenceSettings& s) {
    planner.plan(scene, 31, s);
    return agent_frame_role(frame_stats(scene, 31, planner.trace(), 2, s), a, row, s);
  };
  model::InferenceSettings s = planner.weights().config.defaults;
  s.K = 3;
  EXPECT_EQ(role_with(s), AgentFrameRole::Neighbour);
  s.K = 1;
  EXPECT_EQ(role_with(s), AgentFrameRole::Trimmed);
  s.excluded = {56};
  EXPECT_EQ(role_with(s), AgentFrameRole::Excluded);
  s.excluded.clear();
  s.tau = 1.0f;
  EXPECT_EQ(role_with(s), AgentFrameRole::OutsideTau);
  s.strategy = model::NeighbourStrategy::Nearest;  // no tau: not kept is trimmed by K
  EXPECT_EQ(role_with(s), AgentFrameRole::Trimmed);
  EXPECT_EQ(agent_frame_role(FrameStats{}, nullptr, -1, s), AgentFrameRole::Absent);
}

// The timeline reads the attention each slot received and alpha per agent off the frame's stats.
TEST(AgentFrameRoles, StatsKeepSlotAttentionAndAlpha) {
  const FrameStats st = stats_with_k(3);
  ASSERT_EQ(st.slot_rows.size(), 3u);
  ASSERT_EQ(st.slot_attention.size(), 3u);
  double sum = 0;
  for (float w : st.slot_attention) sum += w;
  EXPECT_NEAR(sum, 1.0, 1e-5);  // mean over heads and queries of rows that each sum to 1
  EXPECT_GT(st.alpha.rows(), 0);
  EXPECT_TRUE(st.roles_from_rules);
}

TEST(FailureRanking, WorstFirstAndOnlyScoredFramesForSparseCriteria) {
  std::vector<FrameStats> stats(4);
  stats[0].attention_entropy = 0.2;
  stats[1].attention_entropy = 0.9;
  stats[2].attention_entropy = 0.5;
  stats[3].attention_entropy = 0.9;
  stats[2].static_attention_agent = 7;
  stats[2].static_attention = 0.4;
  const std::vector<char> done{1, 1, 1, 0};
  EXPECT_EQ(rank_failures(stats, done, FailureCriterion::AttentionEntropy, 6),
            (std::vector<int>{1, 2, 0}));
  EXPECT_EQ(rank_failures(stats, done, FailureCriterion::StaticAttention, 6),
            (std::vector<int>{2}));
  EXPECT_EQ(failure_score_text(stats[2], FailureCriterion::StaticAttention, 0.4), "0.40 #7");
  EXPECT_EQ(failure_horizon_seconds(12, 0.5), 6);
  EXPECT_EQ(failure_horizon_seconds(4, 0.5), 2);
  EXPECT_EQ(failure_horizon_seconds(1, 0.5), 1);
}

}  // namespace gw::debug
