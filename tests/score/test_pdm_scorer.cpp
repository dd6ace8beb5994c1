#include <gtest/gtest.h>

#include <cmath>

#include "gw/map/road_map.hpp"
#include "gw/score/observation.hpp"
#include "gw/score/pdm_scorer.hpp"
#include "score/score_test_scenes.hpp"

using namespace gw;
using namespace gw::score;
using score_test::add_agent;
using score_test::straight_road;

namespace {

// The ego's rear axle along a line: x0 + v t, at lateral y, heading yaw, every 0.1 s.
sim::EgoTrajectory line(double x0, double v, double y = 0.0, double yaw = 0.0) {
  sim::EgoTrajectory t(kScorePoses + 1);
  for (int i = 0; i <= kScorePoses; ++i) {
    t[static_cast<std::size_t>(i)].x = x0 + v * std::cos(yaw) * i * kScoreDt;
    t[static_cast<std::size_t>(i)].y = y + v * std::sin(yaw) * i * kScoreDt;
    t[static_cast<std::size_t>(i)].heading = yaw;
    t[static_cast<std::size_t>(i)].vx = v;
  }
  return t;
}

struct Scored {
  Scene scene;
  map::RoadMap map;
  Observation obs;
  ScoreContext ctx;
  explicit Scored(Scene s) : scene(std::move(s)), map(scene), obs(log_observation(scene, 0, map)) {
    ctx.map = &map;
    ctx.observation = &obs;
    ctx.centerline = map.route_centerline(map.lane_index(100));
    ctx.vehicle = sim::VehicleParameters::pacifica();
  }
  ProposalMetrics measure(const sim::EgoTrajectory& t) const {
    return measure_proposals({t}, ctx).front();
  }
};

const double kHalfWidth = sim::VehicleParameters::pacifica().width / 2;

}  // namespace

TEST(PdmScorer, ACornerJustOutsideTheAreaFailsDrivableArea) {
  Scored s(straight_road());
  // The left edge is y = 5.25; turned by 0.07 rad, the front-left corner pokes out by 8 cm.
  const double y = 5.25 - kHalfWidth - 0.2;
  const ProposalMetrics out = s.measure(line(0, 0, y, 0.07));
  ASSERT_TRUE(out.dac);
  EXPECT_EQ(*out.dac, 0.0);
  ASSERT_TRUE(out.off_road);
  EXPECT_EQ(out.off_road->corner, 0);  // front left
  EXPECT_EQ(out.off_road->step, 0);
  EXPECT_NEAR(out.off_road->outside_m, 0.08, 0.01);

  const ProposalMetrics in = s.measure(line(0, 0, 5.25 - kHalfWidth - 0.01, 0.0));
  EXPECT_EQ(*in.dac, 1.0);
  EXPECT_FALSE(in.off_road);
}

TEST(PdmScorer, WithoutADrivableAreaDrivableAreaIsNotApplicable) {
  Scene scene = straight_road();
  scene.drivable_area.clear();
  Scored s(std::move(scene));
  EXPECT_FALSE(s.measure(line(0, 10)).dac);
}

TEST(PdmScorer, ACarRunningIntoAStoppedEgoIsNotItsFault) {
  Scene scene = straight_road();
  add_agent(scene, 7, AgentClass::Car, -8, 0, 6.0);  // closes 6 m/s from 8 m behind the axle
  Scored s(std::move(scene));
  const ProposalMetrics m = s.measure(line(0, 0));
  EXPECT_EQ(m.nc, 1.0);
  EXPECT_FALSE(m.collision);
}

TEST(PdmScorer, ARearEndByAFasterCarIsNotTheEgosFault) {
  Scene scene = straight_road();
  add_agent(scene, 7, AgentClass::Car, -9, 0, 9.0);  // the ego drives 5 m/s
  Scored s(std::move(scene));
  EXPECT_EQ(s.measure(line(0, 5)).nc, 1.0);
}

TEST(PdmScorer, DrivingIntoAStoppedCarIsAtFault) {
  Scene scene = straight_road();
  add_agent(scene, 7, AgentClass::Car, 25, 0, 0.0);
  Scored s(std::move(scene));
  const ProposalMetrics m = s.measure(line(0, 10));
  EXPECT_EQ(m.nc, 0.0);
  ASSERT_TRUE(m.collision);
  EXPECT_EQ(m.collision->type, CollisionType::StoppedTrack);
  EXPECT_EQ(s.obs.tracks[static_cast<std::size_t>(m.collision->track)].id, 7);
  // The ego's front (4.05 m ahead of the axle) meets the car's rear (22.75 m) at about 1.9 s.
  EXPECT_NEAR(m.collision->step * kScoreDt, 1.9, 0.11);
}

TEST(PdmScorer, HittingAStaticObjectCountsHalf) {
  Scene scene = straight_road();
  add_agent(scene, 8, AgentClass::Barrier, 25, 0, 0.0, {0.5, 2.0, 1.0});
  Scored s(std::move(scene));
  EXPECT_EQ(s.measure(line(0, 10)).nc, 0.5);
}

TEST(PdmScorer, CatchingUpWithASlowerCarIsAFrontCollision) {
  Scene scene = straight_road();
  add_agent(scene, 9, AgentClass::Car, 15, 0, 2.0);
  Scored s(std::move(scene));
  const ProposalMetrics m = s.measure(line(0, 10));
  EXPECT_EQ(m.nc, 0.0);
  ASSERT_TRUE(m.collision);
  EXPECT_EQ(m.collision->type, CollisionType::ActiveFront);
  // Long before the contact the projected boxes meet: time to collision fails too.
  EXPECT_EQ(m.ttc, 0.0);
  ASSERT_TRUE(m.ttc_event);
  EXPECT_TRUE(m.ttc_event->ahead);
  EXPECT_LT(m.ttc_event->step, m.collision->step);
}

TEST(PdmScorer, EnteringARedLaneFailsTrafficLights) {
  Scene scene = straight_road();
  // A junction lane from x = 40 to 50 on the route, its light red.
  Lane junction;
  junction.id = 102;
  junction.centerline = {{40, 0}, {50, 0}};
  junction.left_boundary = {{40, 1.75}, {50, 1.75}};
  junction.right_boundary = {{40, -1.75}, {50, -1.75}};
  junction.intersection = true;
  scene.lanes.push_back(junction);
  scene.route.push_back(102);
  for (Frame& f : scene.frames) f.signals.push_back({102, SignalState::Red});
  Scored red(scene);
  const ProposalMetrics through = red.measure(line(0, 12));  // the front reaches x = 40 at 3 s
  EXPECT_EQ(*through.tlc, 0.0);
  ASSERT_TRUE(through.red_light);
  EXPECT_EQ(through.red_light->lane_id, 102);
  EXPECT_EQ(*red.measure(line(0, 5)).tlc, 1.0);  // stays short of it

  for (Frame& f : scene.frames) f.signals.back().state = SignalState::Green;
  Scored green(scene);
  EXPECT_EQ(*green.measure(line(0, 12)).tlc, 1.0);
}

TEST(PdmScorer, DrivingAgainstTrafficScalesWithTheDistanceInOneSecond) {
  Scored s(straight_road());
  // In the westbound lane (y = 3.5) at 1.5, 4 and 8 m/s. NAVSIM's 1 s window sums the steps
  // into 11 samples, 1.1 s of driving: 1.65 m (under 2), 4.4 m (under 6), 8.8 m.
  EXPECT_EQ(*s.measure(line(0, 1.5, 3.5)).ddc, 1.0);
  EXPECT_EQ(*s.measure(line(0, 4.0, 3.5)).ddc, 0.5);
  const ProposalMetrics fast = s.measure(line(0, 8.0, 3.5));
  EXPECT_EQ(*fast.ddc, 0.0);
  ASSERT_TRUE(fast.oncoming);
  EXPECT_NEAR(fast.oncoming->metres, 8.8, 1e-6);
  EXPECT_EQ(*s.measure(line(0, 8.0, 0.0)).ddc, 1.0);
}

TEST(PdmScorer, LaneKeepingFailsAfterTwoSecondsOffTheCenterline) {
  Scored s(straight_road());
  EXPECT_EQ(*s.measure(line(0, 10, 0.45)).lk, 1.0);
  const ProposalMetrics off = s.measure(line(0, 10, 0.8));
  EXPECT_EQ(*off.lk, 0.0);
  ASSERT_TRUE(off.lane_keeping);
  EXPECT_EQ(off.lane_keeping->step, 0);
  EXPECT_NEAR(off.lane_keeping->max_deviation_m, 0.8, 1e-9);
  // 1.9 s off, then back: passes.
  sim::EgoTrajectory back = line(0, 10, 0.8);
  for (std::size_t i = 19; i < back.size(); ++i) back[i].y = 0.0;
  EXPECT_EQ(*s.measure(back).lk, 1.0);
}

TEST(PdmScorer, ProgressBelowFiveMetresCountsInFull) {
  Scored s(straight_road());
  const auto slow = s.measure(line(0, 1.0));  // 4 m in 4 s (box centre)
  const auto fast = s.measure(line(0, 4.0));  // 16 m
  EXPECT_NEAR(*slow.progress_m, 4.0, 1e-6);
  const auto both_slow = normalised_progress({slow, slow}, true, 5.0);
  EXPECT_EQ(*both_slow[0], 1.0);
  const auto mixed = normalised_progress({fast, slow}, true, 5.0);
  EXPECT_EQ(*mixed[0], 1.0);
  EXPECT_NEAR(*mixed[1], 0.25, 1e-6);
}

TEST(PdmScorer, TimeToCollisionLooksAheadOnlyFromTheFirstThreeSecondsInV2) {
  Scene scene = straight_road();
  // A stopped car whose projected meeting starts after step 31 (3.1 s).
  add_agent(scene, 5, AgentClass::Car, 47, 0, 0.0);
  Scored s(std::move(scene));
  const ProposalMetrics m = s.measure(line(0, 10));
  ASSERT_TRUE(m.ttc_event);
  EXPECT_GT(m.ttc_event->step, 31);
  EXPECT_EQ(m.ttc_v1, 0.0);
  EXPECT_EQ(m.ttc, 1.0);
}
