#include <gtest/gtest.h>

#include "gw/model/neighbour_selection.hpp"

namespace gw::model {

namespace {

// Agents at the given ego-frame positions (ids 100, 101, ...), L = 1.
ModelInputs agents_at(const std::vector<std::pair<float, float>>& xy) {
  ModelInputs in;
  in.agent_hist = nn::Mat::Zero(static_cast<Eigen::Index>(xy.size()), kStateDim);
  for (std::size_t i = 0; i < xy.size(); ++i) {
    in.agent_hist(static_cast<Eigen::Index>(i), 0) = xy[i].first;
    in.agent_hist(static_cast<Eigen::Index>(i), 1) = xy[i].second;
    in.agent_hist(static_cast<Eigen::Index>(i), 6) = 1;
    in.agent_ids.push_back(100 + static_cast<std::int64_t>(i));
  }
  return in;
}

InferenceSettings with(int K, float tau) {
  InferenceSettings s;
  s.K = K;
  s.tau = tau;
  return s;
}

}  // namespace

TEST(NeighbourSelection, MoreThanKKeepsTheNearestInOrder) {
  const auto in = agents_at({{9, 0}, {1, 1}, {0, -5}, {3, 0}, {2, 2}});
  NeighbourSelection sel;
  select_neighbours(in, with(3, 10), sel);
  EXPECT_EQ(sel.index, (std::vector<int>{1, 4, 3}));
  EXPECT_EQ(sel.mask, (std::vector<char>{1, 1, 1}));
  EXPECT_EQ(sel.candidates.size(), 5u);
  EXPECT_EQ(sel.fallback, NeighbourSelection::Fallback::None);
  EXPECT_FLOAT_EQ(sel.slot_distance[2], 3.0f);
}

TEST(NeighbourSelection, FewerThanKArePaddedAndMasked) {
  const auto in = agents_at({{4, 0}, {30, 0}});
  NeighbourSelection sel;
  select_neighbours(in, with(4, 10), sel);
  EXPECT_EQ(sel.index, (std::vector<int>{0, -1, -1, -1}));
  EXPECT_EQ(sel.mask, (std::vector<char>{1, 0, 0, 0}));
  EXPECT_EQ(sel.selected(), 1);
}

TEST(NeighbourSelection, TiesGoToTheLowerRow) {
  const auto in = agents_at({{0, 5}, {5, 0}, {-5, 0}, {3, 4}});
  NeighbourSelection sel;
  select_neighbours(in, with(2, 10), sel);
  EXPECT_EQ(sel.index, (std::vector<int>{0, 1}));
}

TEST(NeighbourSelection, RadiusIsStrict) {
  const auto in = agents_at({{10, 0}, {9.99f, 0}});
  NeighbourSelection sel;
  select_neighbours(in, with(4, 10), sel);
  EXPECT_EQ(sel.candidates, (std::vector<int>{1}));
}

TEST(NeighbourSelection, NoneInRangeFallsBackToTheNearestAgent) {
  const auto in = agents_at({{40, 0}, {0, 25}, {-30, 0}});
  NeighbourSelection sel;
  select_neighbours(in, with(3, 8), sel);
  EXPECT_EQ(sel.fallback, NeighbourSelection::Fallback::NearestOutsideRadius);
  EXPECT_EQ(sel.index, (std::vector<int>{1, -1, -1}));
  EXPECT_EQ(sel.mask, (std::vector<char>{1, 0, 0}));
  EXPECT_TRUE(sel.candidates.empty());
}

TEST(NeighbourSelection, NearestStrategyIgnoresTheRadius) {
  const auto in = agents_at({{40, 0}, {0, 25}, {-30, 0}});
  InferenceSettings s = with(2, 8);
  s.strategy = NeighbourStrategy::Nearest;
  NeighbourSelection sel;
  select_neighbours(in, s, sel);
  EXPECT_EQ(sel.index, (std::vector<int>{1, 2}));
  EXPECT_EQ(sel.fallback, NeighbourSelection::Fallback::None);
}

TEST(NeighbourSelection, ExcludedAgentsAreSkippedByTrackId) {
  const auto in = agents_at({{1, 0}, {2, 0}, {3, 0}});
  InferenceSettings s = with(2, 10);
  s.excluded = {100};
  NeighbourSelection sel;
  select_neighbours(in, s, sel);
  EXPECT_EQ(sel.index, (std::vector<int>{1, 2}));
  s.excluded = {100, 101, 102};
  select_neighbours(in, s, sel);
  EXPECT_EQ(sel.fallback, NeighbourSelection::Fallback::EgoSelf);
  EXPECT_EQ(sel.index, (std::vector<int>{-1, -1}));
  EXPECT_EQ(sel.mask, (std::vector<char>{1, 0}));
}

// On nuScenes 7 of the 8 slots went to cones and barriers; ignore_static keeps them out.
TEST(NeighbourSelection, IgnoreStaticLeavesBarriersConesAndOtherOut) {
  auto in = agents_at({{1, 0}, {2, 0}, {3, 0}, {4, 0}, {5, 0}});
  in.agent_class = {static_cast<int>(AgentClass::TrafficCone), static_cast<int>(AgentClass::Car),
                    static_cast<int>(AgentClass::Barrier), static_cast<int>(AgentClass::Other),
                    static_cast<int>(AgentClass::Pedestrian)};
  InferenceSettings s = with(2, 10);
  NeighbourSelection sel;
  select_neighbours(in, s, sel);
  EXPECT_EQ(sel.index, (std::vector<int>{0, 1}));
  s.ignore_static = true;
  select_neighbours(in, s, sel);
  EXPECT_EQ(sel.index, (std::vector<int>{1, 4}));
  EXPECT_EQ(sel.candidates, (std::vector<int>{1, 4}));
}

// Short-lived false positives score 0.05-0.4 in the generated corpus; a minimum score keeps them
// out. A score equal to the minimum stays in, and inputs without scores count as 1.
TEST(NeighbourSelection, MinScoreLeavesLowScoringDetectionsOut) {
  auto in = agents_at({{1, 0}, {2, 0}, {3, 0}, {4, 0}});
  InferenceSettings s = with(3, 10);
  NeighbourSelection sel;
  s.min_score = 0.5f;
  select_neighbours(in, s, sel);
  EXPECT_EQ(sel.index, (std::vector<int>{0, 1, 2}));
  in.agent_score = {0.2f, 0.9f, 0.5f, 0.49f};
  select_neighbours(in, s, sel);
  EXPECT_EQ(sel.index, (std::vector<int>{1, 2, -1}));
  EXPECT_EQ(sel.candidates, (std::vector<int>{1, 2}));
  s.min_score = 0;
  select_neighbours(in, s, sel);
  EXPECT_EQ(sel.index, (std::vector<int>{0, 1, 2}));
  // Every detection too weak: the nearest usable agent is searched among the kept ones only.
  s.min_score = 0.95f;
  select_neighbours(in, s, sel);
  EXPECT_EQ(sel.fallback, NeighbourSelection::Fallback::EgoSelf);
}

TEST(NeighbourSelection, NoAgentsAtAllMeansTheEgoAttendsToItself) {
  const auto in = agents_at({});
  NeighbourSelection sel;
  select_neighbours(in, with(3, 10), sel);
  EXPECT_EQ(sel.fallback, NeighbourSelection::Fallback::EgoSelf);
  EXPECT_EQ(sel.selected(), 0);
}

}  // namespace gw::model
