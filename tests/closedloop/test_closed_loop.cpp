#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../score/score_test_scenes.hpp"
#include "gw/closedloop/closed_loop_score.hpp"
#include "gw/closedloop/idm_agents.hpp"
#include "gw/closedloop/log_replay.hpp"
#include "gw/closedloop/run_scene.hpp"
#include "gw/closedloop/simulation.hpp"
#include "gw/eval/closed_loop_eval.hpp"
#include "gw/load_error.hpp"
#include "gw/scene_validation.hpp"

namespace gw::closedloop {
namespace {

using score_test::add_agent;
using score_test::straight_road;

// Plans the same fixed poses every replan (ego coordinates).
class FixedPlanner final : public ClosedLoopPlanner {
 public:
  explicit FixedPlanner(std::vector<Pose> plan) : plan_(std::move(plan)) {}
  std::vector<Pose> plan(const PlannerInput&) override {
    ++calls;
    return plan_;
  }
  void reset(const RunStart&) override { ++resets; }
  std::string name() const override { return "fixed"; }
  int calls = 0, resets = 0;

 private:
  std::vector<Pose> plan_;
};

// Stops within a metre: every pose a metre ahead.
std::vector<Pose> stop_plan() {
  return std::vector<Pose>(12, Pose{1.0, 0, 0});
}

TEST(LogReplay, InterpolatesBetweenKeyframesByTrack) {
  Scene s = straight_road(4);
  add_agent(s, 7, AgentClass::Car, 20, 0, 4.0);
  add_agent(s, 8, AgentClass::Car, 40, 3.5, 0.0);
  s.frames[2].agents.pop_back();  // #8 missing from frame 2
  const LogReplay log(s);
  const auto at = log.agents_at(0.25);
  ASSERT_EQ(at.size(), 2u);
  EXPECT_NEAR(at[0].pose.x, 21.0, 1e-9);
  EXPECT_EQ(log.agents_at(0.75).size(), 1u);  // between frames 1 and 2: only #7 in both
  EXPECT_NEAR(log.ego_at(0.75).x, 7.5, 1e-9);
  EXPECT_TRUE(log.agents_at(10.0).empty());
}

TEST(ClosedLoop, ReplayingTheLogDrivesTheLogAgain) {
  Scene s = straight_road(21, 10.0);
  add_agent(s, 3, AgentClass::Car, 40, 3.5, -8.0);  // oncoming, in its own lane
  const map::RoadMap map(s);
  auto human = log_replay_planner(s);
  ClosedLoopOptions o;
  o.replan_every = 1;
  const ClosedLoopRun run = simulate(s, map, *human, o);
  ASSERT_TRUE(run.error.empty()) << run.error;
  EXPECT_EQ(run.steps.size(), 101u);  // 10 s at 10 Hz and the start
  const ClosedLoopScore sc = score_run(s, map, run);
  EXPECT_LT(sc.divergence_mean, 0.5);
  EXPECT_EQ(*sc[ClMetric::NoAtFaultCollisions].value, 1.0);
  EXPECT_EQ(*sc[ClMetric::DrivableArea].value, 1.0);
  EXPECT_EQ(*sc[ClMetric::MakingProgress].value, 1.0);
  EXPECT_GT(*sc.cls, 0.95);
}

TEST(ClosedLoop, TheSameRunTwiceIsBitIdentical) {
  Scene s = straight_road(12, 8.0);
  add_agent(s, 3, AgentClass::Car, 30, 0, 5.0);
  const map::RoadMap map(s);
  ClosedLoopOptions o;
  o.reactive = true;
  auto a = pdm_closed_planner(), b = pdm_closed_planner();
  const ClosedLoopRun r1 = simulate(s, map, *a, o), r2 = simulate(s, map, *b, o);
  ASSERT_EQ(r1.steps.size(), r2.steps.size());
  for (std::size_t i = 0; i < r1.steps.size(); ++i) {
    EXPECT_EQ(r1.steps[i].ego.x, r2.steps[i].ego.x);
    EXPECT_EQ(r1.steps[i].ego.vx, r2.steps[i].ego.vx);
    ASSERT_EQ(r1.steps[i].agents.size(), r2.steps[i].agents.size());
    for (std::size_t j = 0; j < r1.steps[i].agents.size(); ++j)
      EXPECT_EQ(r1.steps[i].agents[j].pose, r2.steps[i].agents[j].pose);
  }
}

TEST(ClosedLoop, StandingStillFailsMakingProgress) {
  Scene s = straight_road(12, 0.0);
  for (std::size_t k = 0; k < s.frames.size(); ++k) {  // the log drives off at 10 m/s
    s.frames[k].ego.pose.x = 10.0 * s.frames[k].timestamp;
    s.frames[k].ego.vx = 10.0;
  }
  s.frames[0].ego.vx = 0;
  const map::RoadMap map(s);
  FixedPlanner still(std::vector<Pose>(12, Pose{0, 0, 0}));
  const ClosedLoopRun run = simulate(s, map, still, {});
  EXPECT_EQ(still.resets, 1);
  EXPECT_EQ(still.calls, 11);  // one replan per period over 5.5 s
  const ClosedLoopScore sc = score_run(s, map, run);
  EXPECT_EQ(*sc[ClMetric::MakingProgress].value, 0.0);
  EXPECT_NE(sc[ClMetric::MakingProgress].why.find("not making progress"), std::string::npos);
  EXPECT_EQ(*sc.cls, 0.0);
}

TEST(ClosedLoop, AReactiveCarBehindAStoppingEgoStopsAndTheEgoIsNotAtFault) {
  Scene s = straight_road(21, 5.0, 50.0);
  add_agent(s, 9, AgentClass::Car, 30, 0, 8.0);  // 20 m behind, faster
  const map::RoadMap map(s);
  FixedPlanner stop(stop_plan());
  ClosedLoopOptions o;
  o.reactive = true;
  const ClosedLoopRun run = simulate(s, map, stop, o);
  const SimAgent* car = nullptr;
  for (const SimAgent& a : run.steps.back().agents)
    if (a.id == 9) car = &a;
  ASSERT_NE(car, nullptr);
  EXPECT_EQ(car->motion, AgentMotion::Idm);
  EXPECT_LT(car->speed(), 0.1);
  const double ego_rear = run.steps.back().ego.x - s.ego_size.length * 0.0;
  EXPECT_LT(car->pose.x + car->size.length / 2, ego_rear);  // it stopped behind
  const ClosedLoopScore sc = score_run(s, map, run);
  EXPECT_EQ(*sc[ClMetric::NoAtFaultCollisions].value, 1.0);

  // Replayed, the same car drives into the ego from behind: a collision, not the ego's fault.
  o.reactive = false;
  FixedPlanner stop2(stop_plan());
  const ClosedLoopScore replayed = score_run(s, map, simulate(s, map, stop2, o));
  EXPECT_EQ(*replayed[ClMetric::NoAtFaultCollisions].value, 1.0);
}

TEST(ClosedLoop, DrivingIntoAStandingCarIsAtFault) {
  Scene s = straight_road(12, 10.0);
  add_agent(s, 4, AgentClass::Car, 40, 0, 0.0);
  const map::RoadMap map(s);
  auto cv = constant_velocity_planner();
  const ClosedLoopScore sc = score_run(s, map, simulate(s, map, *cv, {}));
  EXPECT_EQ(*sc[ClMetric::NoAtFaultCollisions].value, 0.0);
  EXPECT_NE(sc[ClMetric::NoAtFaultCollisions].why.find("car #4"), std::string::npos);
  EXPECT_TRUE(std::any_of(sc.infractions.begin(), sc.infractions.end(), [](const Infraction& i) {
    return i.metric == ClMetric::NoAtFaultCollisions;
  }));
  EXPECT_EQ(*sc[ClMetric::Ttc].value, 0.0);
}

TEST(ClosedLoop, LeavingTheRoadFailsDrivableArea) {
  Scene s = straight_road(12, 10.0);
  const map::RoadMap map(s);
  std::vector<Pose> right;  // veers 6 m right over 6 s
  for (int k = 1; k <= 12; ++k) right.push_back({5.0 * k, -0.5 * k, -0.1});
  FixedPlanner off(right);
  const ClosedLoopScore sc = score_run(s, map, simulate(s, map, off, {}));
  EXPECT_EQ(*sc[ClMetric::DrivableArea].value, 0.0);
  EXPECT_NE(sc[ClMetric::DrivableArea].why.find("off the drivable area"), std::string::npos);
}

TEST(ClosedLoop, SpeedingIsCountedAgainstTheLaneLimit) {
  Scene s = straight_road(12, 20.0);  // the lane allows 15 m/s
  const map::RoadMap map(s);
  auto human = log_replay_planner(s);
  const ClosedLoopScore sc = score_run(s, map, simulate(s, map, *human, {}));
  // 5 m/s over for the whole run: 1 - 5 / 2.23 < 0.
  EXPECT_EQ(*sc[ClMetric::SpeedLimit].value, 0.0);
  EXPECT_NE(sc[ClMetric::SpeedLimit].why.find("over the speed limit"), std::string::npos);
}

TEST(ClosedLoop, IdmAgentsDriveTheirLaneUpToItsLimit) {
  Scene s = straight_road(21, 0.0);
  add_agent(s, 5, AgentClass::Car, 20, 0, 5.0);
  add_agent(s, 6, AgentClass::Pedestrian, 10, 8, 0.0);  // off the lanes: replayed
  const map::RoadMap map(s);
  FixedPlanner still(std::vector<Pose>(12, Pose{0, 0, 0}));
  ClosedLoopOptions o;
  o.reactive = true;
  const ClosedLoopRun run = simulate(s, map, still, o);
  const auto car_at = [&](std::size_t step) -> const SimAgent* {
    for (const SimAgent& a : run.steps[step].agents)
      if (a.id == 5) return &a;
    return nullptr;
  };
  const SimAgent* car = car_at(60);
  ASSERT_NE(car, nullptr);
  EXPECT_GT(car->speed(), 10.0);
  EXPECT_LE(car->speed(), 15.0 + 1e-9);
  EXPECT_NEAR(car->pose.y, 0.0, 1e-9);  // on the centerline
  EXPECT_EQ(run.steps[60].agents.size(), 2u);
  // Farther than 100 m from the ego, it leaves the run (nuPlan's radius).
  EXPECT_EQ(car_at(run.steps.size() - 1), nullptr);
}

TEST(ClosedLoop, OptionsOutsideTheSceneAreRefusedInOneLine) {
  const Scene s = straight_road(12);
  ClosedLoopOptions o;
  o.start_frame = 11;
  EXPECT_NE(check_options(s, o).find("start frame 11"), std::string::npos);
  o.start_frame = 0;
  o.replan_every = 31;
  EXPECT_NE(check_options(s, o).find("replan every 31"), std::string::npos);
  Scene odd = s;
  odd.period = 0.25;
  EXPECT_NE(check_options(odd, {}).find("not a multiple"), std::string::npos);
  FixedPlanner p(stop_plan());
  const map::RoadMap map(s);
  EXPECT_THROW(simulate(s, map, p, o), std::invalid_argument);
}

TEST(ClosedLoop, APlannerFaultEndsTheRunWithItsMessage) {
  class Failing final : public ClosedLoopPlanner {
   public:
    std::vector<Pose> plan(const PlannerInput& in) override {
      if (in.time > 1.0) throw std::runtime_error("planner crashed");
      return score_test::straight_plan(10.0);
    }
    std::string name() const override { return "failing"; }
  } failing;
  const Scene s = straight_road(12);
  const map::RoadMap map(s);
  const ClosedLoopRun run = simulate(s, map, failing, {});
  EXPECT_EQ(run.error, "planner crashed");
  EXPECT_EQ(run.steps.size(), 16u);  // up to the replan at 1.5 s
}

TEST(ClosedLoop, TheRunIsAValidScene) {
  Scene s = straight_road(12, 10.0);
  add_agent(s, 3, AgentClass::Car, 30, 0, 12.0);
  const map::RoadMap map(s);
  auto cv = constant_velocity_planner();
  const ClosedLoopRun run = simulate(s, map, *cv, {});
  SafeTensorsWriter tensors;
  const Scene out = run_scene(s, run, score_run(s, map, run), tensors);
  EXPECT_EQ(out.frames.size(), 12u);
  EXPECT_NE(out.provenance.find("\"logged_ego\""), std::string::npos);
  EXPECT_NE(out.provenance.find("\"cls\""), std::string::npos);
  EXPECT_NO_THROW(validate_scene(out, "run.gwscene.json"));
  EXPECT_FALSE(tensors.empty());
}

TEST(ClosedLoopEval, RecordedPlansAreRefusedAndTheTableHasEveryColumn) {
  const std::vector<Scene> scenes = {straight_road(12, 10.0)};
  eval::RunSpec spec;
  spec.rows.push_back({"recorded", eval::RowKind::Recorded, 0, {}});
  EXPECT_THROW(eval::run_closed_loop_units(spec, scenes, false, {}, nullptr),
               std::invalid_argument);
  spec.rows = {{"constant velocity", eval::RowKind::ConstantVelocity, 0, {}},
               {"human", eval::RowKind::Human, 0, {}}};
  const auto units = eval::run_closed_loop_units(spec, scenes, true, {}, nullptr).units;
  ASSERT_EQ(units.size(), 2u);
  const std::string csv = eval::closed_loop_csv(units);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "method,scene,steps,cls,nc,dac,ddc,making_progress,progress,ttc,speed_limit,comfort,"
            "divergence_m");
  EXPECT_NE(csv.find("\"human\",all,56,"), std::string::npos);
  EXPECT_NE(eval::closed_loop_markdown(units, true).find("| human | 1 |"), std::string::npos);
  const std::string steps = eval::closed_loop_steps_csv(units);
  EXPECT_EQ(std::count(steps.begin(), steps.end(), '\n'), 1 + 2 * 56);
}

TEST(ClosedLoopEval, AUnitRecordReadsBackAndRefusesBadValues) {
  const Scene s = straight_road(12, 10.0);
  const map::RoadMap map(s);
  auto cv = constant_velocity_planner();
  const ClosedLoopRun run = simulate(s, map, *cv, {});
  const eval::ClosedLoopUnitRecord r = eval::unit_record("cv", s.name, run, score_run(s, map, run));
  const std::string text = eval::closed_loop_unit_json(r);
  EXPECT_EQ(eval::parse_closed_loop_unit(text, "u.json"), r);
  const auto refused = [&](const std::string& from, const std::string& to, const char* field) {
    std::string bad = text;
    const auto at = bad.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    bad.replace(at, from.size(), to);
    try {
      eval::parse_closed_loop_unit(bad, "u.json");
      ADD_FAILURE() << "accepted " << to;
    } catch (const LoadError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  refused("\"nc\":1.0", "\"nc\":-5", "metrics.nc");
  refused("\"nc\":1.0", "\"nc\":1e308", "metrics.nc");
  refused("\"divergence_m\":", "\"divergence_m\":-1,\"x\":", "divergence_m");
  refused("\"steps\":[", "\"steps\":[[1,2],", "steps[0]");
}

}  // namespace
}  // namespace gw::closedloop
