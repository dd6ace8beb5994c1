#include <gtest/gtest.h>

#include <cmath>

#include "gw/map/road_map.hpp"
#include "gw/score/logged_ego.hpp"
#include "gw/score/observation.hpp"
#include "gw/score/pdm_closed.hpp"
#include "gw/score/pdm_scorer.hpp"
#include "score/score_test_scenes.hpp"

using namespace gw;
using namespace gw::score;
using score_test::add_agent;
using score_test::straight_road;

namespace {

PdmClosed run(const Scene& scene, const map::RoadMap& map) {
  const auto vehicle = sim::VehicleParameters::pacifica();
  return run_pdm_closed(scene, 0, map, logged_ego_state(scene, 0, vehicle), vehicle);
}

double step_length(const sim::EgoTrajectory& t, std::size_t i) {
  return std::hypot(t[i + 1].x - t[i].x, t[i + 1].y - t[i].y);
}

}  // namespace

TEST(PdmClosed, OnAFreeRoadKeepsTheFastestProposalOnTheCenterline) {
  const Scene scene = straight_road();
  const map::RoadMap map(scene);
  const PdmClosed p = run(scene, map);
  ASSERT_TRUE(p.available);
  EXPECT_EQ(p.proposals.size(), 15u);
  EXPECT_EQ(p.target_speed_limit, 15.0);
  EXPECT_EQ(p.chosen_v2, 4);  // the centerline at the full speed limit
  EXPECT_EQ(p.chosen_v1, 4);
}

// PDMGenerator updates the leading agent every second step; at step 1 it still holds zeros, so
// IDM sees an obstacle at progress 0 and brakes at 3 m/s² for one step.
TEST(PdmClosed, BrakesForOneStepBeforeItSeesTheRoadAhead) {
  const Scene scene = straight_road(12, 10.0);
  const map::RoadMap map(scene);
  const PdmClosed p = run(scene, map);
  ASSERT_TRUE(p.available);
  const sim::EgoTrajectory& fastest = p.proposals[4];
  EXPECT_NEAR(step_length(fastest, 0), 1.0, 1e-9);   // 10 m/s for 0.1 s
  EXPECT_NEAR(step_length(fastest, 1), 0.97, 1e-9);  // 9.7 m/s after the brake
  EXPECT_GT(step_length(fastest, 10), 0.97);         // then speeding up
}

TEST(PdmClosed, StopsBehindAStoppedCar) {
  Scene scene = straight_road();
  add_agent(scene, 3, AgentClass::Car, 40, 0, 0.0);
  const map::RoadMap map(scene);
  const PdmClosed p = run(scene, map);
  ASSERT_TRUE(p.available);
  const Observation obs = log_observation(scene, 0, map);
  ScoreContext ctx;
  ctx.map = &map;
  ctx.observation = &obs;
  ctx.centerline = p.centerline;
  ctx.vehicle = sim::VehicleParameters::pacifica();
  const auto m = measure_proposals({p.simulated[static_cast<std::size_t>(p.chosen_v2)]}, ctx);
  EXPECT_EQ(m.front().nc, 1.0);
  const auto& last = p.simulated[static_cast<std::size_t>(p.chosen_v2)].back();
  EXPECT_LT(last.x + ctx.vehicle.front_length, 40 - 2.25);
}

TEST(PdmClosed, NeedsARoute) {
  Scene scene = straight_road();
  scene.route.clear();
  const map::RoadMap map(scene);
  EXPECT_FALSE(run(scene, map).available);
}
