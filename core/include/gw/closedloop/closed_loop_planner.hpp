#pragma once

#include <memory>
#include <string>
#include <vector>

#include "gw/debug/plan_backend.hpp"
#include "gw/map/road_map.hpp"
#include "gw/model/model_config.hpp"
#include "gw/scene.hpp"
#include "gw/sim/ego_state.hpp"

namespace gw::closedloop {

// What a planner sees at a replan: a scene whose last frame is now (the simulated ego and the
// agents as observed, earlier frames one scene period apart: the simulated history, and the log
// before the run's start), the ego's full simulated state and the road map.
struct PlannerInput {
  const Scene& scene;
  std::size_t frame;  // the last frame of `scene`
  const sim::EgoSimState& ego;
  const map::RoadMap& map;
  double time = 0;       // seconds since the scene's first frame
  double step_dt = 0.1;  // the simulation's step
};

// The start of a run, as reset() gets it.
struct RunStart {
  const Scene& scene;
  std::size_t start_frame = 0;
  bool reactive = false;
  double step_dt = 0.1;
};

// A planner the closed loop drives with: a plan in ego coordinates (rear axle, x forward), one
// pose per scene period from one period ahead.
class ClosedLoopPlanner {
 public:
  virtual ~ClosedLoopPlanner() = default;
  // Called once at the start of each run (a stateful planner forgets the last one).
  virtual void reset(const RunStart&) {}
  // Throws with a one-line message when the planner fails.
  virtual std::vector<Pose> plan(const PlannerInput& in) = 0;
  virtual std::string name() const = 0;
};

// Constant velocity from the simulated ego's speed and heading.
std::unique_ptr<ClosedLoopPlanner> constant_velocity_planner();
// NAVSIM's PDM-Closed on the simulated state (score/pdm_closed.hpp): 4 s of plan.
std::unique_ptr<ClosedLoopPlanner> pdm_closed_planner();
// The logged ego: from wherever the ego is now, the log's poses at the coming periods (the
// "human" row; with the log's agents it should drive the log again).
std::unique_ptr<ClosedLoopPlanner> log_replay_planner(const Scene& scene);
// A debugger backend (the C++ head or an external planner): its chosen mode, with `settings`.
std::unique_ptr<ClosedLoopPlanner> backend_planner(std::unique_ptr<debug::PlanBackend> backend,
                                                   model::InferenceSettings settings);

}  // namespace gw::closedloop
