// One closed-loop step without the planner (not a test): 200 reactive IDM agents on a two-lane
// road, the tracker and bicycle, and the run's score per step; and a 20 s run of constant
// velocity. build/tests/gwclosedloop_bench.

#include <benchmark/benchmark.h>

#include <cmath>

#include "../score/score_test_scenes.hpp"
#include "gw/closedloop/closed_loop_score.hpp"
#include "gw/closedloop/idm_agents.hpp"
#include "gw/closedloop/simulation.hpp"
#include "gw/score/ego_box.hpp"
#include "gw/sim/vehicle.hpp"

namespace {

using namespace gw;

// 200 cars within 100 m of the ego: ten eastbound lanes 3.5 m apart, twenty cars a lane 9 m
// apart (one left out where the ego stands), the ego in the first lane.
Scene crowded_road(int frames) {
  Scene s = score_test::straight_road(frames, 10.0, 0.0);
  s.lanes.clear();
  s.drivable_area = {
      {0, AreaKind::Road, {{-100, -1.75}, {600, -1.75}, {600, 33.25}, {-100, 33.25}}}};
  for (int j = 0; j < 10; ++j) {
    Lane l;
    l.id = 100 + j;
    const double y = 3.5 * j;
    l.centerline = {{-100, y}, {600, y}};
    l.left_boundary = {{-100, y + 1.75}, {600, y + 1.75}};
    l.right_boundary = {{-100, y - 1.75}, {600, y - 1.75}};
    l.speed_limit = 12.0;
    s.lanes.push_back(l);
  }
  s.route = {100};
  for (int j = 0; j < 10; ++j) {
    for (int k = 0; k < 21; ++k) {
      const double x = -90 + 9.0 * k;
      if (j == 0 && std::abs(x) < 6) continue;
      score_test::add_agent(s, 1000 + 100 * j + k, AgentClass::Car, x, 3.5 * j, 9.0);
    }
  }
  return s;
}

void IdmStep200(benchmark::State& state) {
  const Scene s = crowded_road(2);
  const map::RoadMap map(s);
  const auto vehicle = sim::VehicleParameters::of_size(s.ego_size);
  sim::EgoSimState ego;
  ego.vx = 10;
  std::vector<closedloop::SimAgent> agents;
  for (const AgentState& a : s.frames[0].agents)
    agents.push_back({a.id, a.cls, a.size, a.pose, a.vx, a.vy, closedloop::AgentMotion::Log});
  const map::Quad box = score::ego_box(ego, vehicle).corners;
  double agents_stepped = 0;
  for (auto _ : state) {
    // A fresh crowd each time: agents that drive past 100 m leave the run.
    state.PauseTiming();
    closedloop::IdmAgents idm(s, map, agents, box);
    agents_stepped += static_cast<double>(idm.size());
    state.ResumeTiming();
    idm.step(ego, box, {}, {}, 0.1);
    benchmark::DoNotOptimize(idm.agents());
  }
  state.counters["agents"] = agents_stepped / static_cast<double>(state.iterations());
}
BENCHMARK(IdmStep200)->Unit(benchmark::kMillisecond);

// A whole reactive run (planner: constant velocity) and its score, per simulated step.
void ReactiveRunPerStep(benchmark::State& state) {
  const Scene s = crowded_road(21);
  const map::RoadMap map(s);
  closedloop::ClosedLoopOptions o;
  o.reactive = true;
  std::size_t steps = 0;
  for (auto _ : state) {
    auto cv = closedloop::constant_velocity_planner();
    const auto run = closedloop::simulate(s, map, *cv, o);
    benchmark::DoNotOptimize(closedloop::score_run(s, map, run));
    steps += run.steps.size();
  }
  state.counters["steps_per_run"] =
      static_cast<double>(steps) / static_cast<double>(state.iterations());
}
BENCHMARK(ReactiveRunPerStep)->Unit(benchmark::kMillisecond);

// The run alone (no score).
void ReactiveRunWithoutScore(benchmark::State& state) {
  const Scene s = crowded_road(21);
  const map::RoadMap map(s);
  closedloop::ClosedLoopOptions o;
  o.reactive = true;
  for (auto _ : state) {
    auto cv = closedloop::constant_velocity_planner();
    benchmark::DoNotOptimize(closedloop::simulate(s, map, *cv, o));
  }
}
BENCHMARK(ReactiveRunWithoutScore)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
