#include <gtest/gtest.h>

#include "gw/map/road_map.hpp"
#include "gw/score/driving_score.hpp"
#include "score/score_test_scenes.hpp"

using namespace gw;
using namespace gw::score;
using score_test::straight_plan;
using score_test::straight_road;

TEST(DrivingScore, TheLoggedHumanOnAnEmptyRoadScoresFull) {
  Scene scene = straight_road(12, 10.0);
  scene.lanes[0].speed_limit = 10.0;
  const map::RoadMap map(scene);
  const FrameScorer scorer(scene, 2, map);
  const PlanScore& h = scorer.human();
  for (SubScore s : {SubScore::NC, SubScore::DAC, SubScore::DDC, SubScore::TLC, SubScore::TTC,
                     SubScore::LK, SubScore::C, SubScore::HC}) {
    ASSERT_TRUE(h[s].value) << column_name(s);
    EXPECT_EQ(*h[s].value, 1.0) << column_name(s) << ": " << h[s].why;
  }
  EXPECT_FALSE(h[SubScore::EC].value);  // no plan at the frame before
  ASSERT_TRUE(h.pdms);
  EXPECT_GT(*h.pdms, 0.95);
}

TEST(DrivingScore, AScoreWithoutAMapSaysWhatItCannotJudge) {
  Scene scene = straight_road();
  scene.drivable_area.clear();
  scene.lanes.clear();
  scene.route.clear();
  const map::RoadMap map(scene);
  const FrameScorer scorer(scene, 0, map);
  EXPECT_FALSE(scorer.pdm_closed().available);
  const PlanScore p = scorer.score(straight_plan(10));
  EXPECT_FALSE(p[SubScore::DAC].value);
  EXPECT_EQ(p[SubScore::DAC].why, "n/a: the scene has no drivable area");
  EXPECT_FALSE(p[SubScore::EP].value);
  EXPECT_FALSE(p[SubScore::DDC].value);
  EXPECT_FALSE(p[SubScore::LK].value);
  EXPECT_EQ(*p[SubScore::NC].value, 1.0);
  // PDMS over what is left: NC · (5 TTC + 2 C) / 7.
  ASSERT_TRUE(p.pdms);
  EXPECT_EQ(*p.pdms, 1.0);
}

TEST(DrivingScore, WhatTheHumanFailsTooCountsAsPassedInV2) {
  Scene scene = straight_road();
  // The logged ego drives along the road's left edge, half outside.
  for (Frame& f : scene.frames) {
    f.ego.pose.y = 5.0;
    for (Pose& p : f.ego.future) p.y = 5.0;
  }
  const map::RoadMap map(scene);
  const FrameScorer scorer(scene, 0, map);
  EXPECT_EQ(*scorer.human()[SubScore::DAC].raw, 0.0);
  const PlanScore p = scorer.score(straight_plan(10));
  EXPECT_EQ(*p[SubScore::DAC].raw, 0.0);
  EXPECT_EQ(*p[SubScore::DAC].value, 1.0);
  EXPECT_TRUE(p[SubScore::DAC].human_filtered);
  EXPECT_NE(p[SubScore::DAC].why.find("corner leaves the drivable area"), std::string::npos);
  // PDMS (v1.1) has no filter: DAC 0 zeroes it.
  EXPECT_EQ(*p.pdms, 0.0);
}

TEST(DrivingScore, ExtendedComfortComparesWithThePreviousFramesPlan) {
  const Scene scene = straight_road();
  const map::RoadMap map(scene);
  const FrameScorer before(scene, 1, map), now(scene, 2, map);
  const PlanScore a = before.score(straight_plan(10));
  const PlanScore b = now.score(straight_plan(10), &a.simulated, 0.5);
  ASSERT_TRUE(b[SubScore::EC].value);
  EXPECT_EQ(*b[SubScore::EC].value, 1.0);
  const PlanScore stop = now.score(straight_plan(0), &a.simulated, 0.5);
  EXPECT_EQ(*stop[SubScore::EC].value, 0.0);
  EXPECT_NE(stop[SubScore::EC].why.find("previous frame's plan"), std::string::npos);
}

TEST(DrivingScore, AnAtFaultCollisionZeroesBothScores) {
  Scene scene = straight_road(12, 0.0);  // the logged ego waits; the plan drives on
  score_test::add_agent(scene, 4, AgentClass::Car, 30, 0, 0.0);
  const map::RoadMap map(scene);
  const FrameScorer scorer(scene, 0, map);
  const PlanScore p = scorer.score(straight_plan(10));
  EXPECT_EQ(*p[SubScore::NC].value, 0.0);
  EXPECT_EQ(*p.pdms, 0.0);
  EXPECT_EQ(*p.epdms, 0.0);
  EXPECT_NE(p[SubScore::NC].why.find("car #4"), std::string::npos) << p[SubScore::NC].why;
}
