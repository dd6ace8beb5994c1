#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "gw/closedloop/closed_loop_planner.hpp"
#include "gw/closedloop/world_state.hpp"
#include "gw/map/road_map.hpp"
#include "gw/scene.hpp"

namespace gw::closedloop {

inline constexpr double kStepDt = 0.1;      // nuPlan's simulation step (10 Hz)
inline constexpr int kMaxReplanEvery = 30;  // the tracker follows at most 4 s of a plan

struct ClosedLoopOptions {
  std::size_t start_frame = 0;
  int replan_every = 0;  // steps between replans; 0: one scene period
  bool reactive = false;
  int history_frames = 8;  // frames before now the planner sees (scene periods)
};

// One replan: the step it was made at, the plan in the scene frame (rear axle poses, one per
// scene period ahead) and how long the planner took.
struct Replan {
  std::size_t step = 0;
  std::vector<Pose> plan;
  double ms = 0;
};

// A closed-loop run: every step's world from the start frame to the scene's end (step 0 is the
// start), the logged ego at the same times, and the plans the ego followed.
struct ClosedLoopRun {
  ClosedLoopOptions options;
  std::string planner;
  double start_time = 0;  // seconds since the scene's first frame
  std::vector<WorldState> steps;
  std::vector<Pose> logged_ego;  // the log's ego (rear axle) at each step's time
  std::vector<Replan> replans;
  std::vector<std::int64_t> left_out;  // reactive: vehicles that could not be put on a lane
  std::string error;                   // a planner fault that ended the run early ("": none)
  bool cancelled = false;

  // The replan the ego followed at step `i` (the last one at or before it); -1: none.
  int replan_of(std::size_t i) const;
};

// Checks options against the scene (start frame, replan interval, period a multiple of the step);
// a one-line message, or "" when fine.
std::string check_options(const Scene& scene, const ClosedLoopOptions& options);

// Runs the planner in closed loop (nuPlan's simulation loop with its two-stage controller: the
// LQR tracker and the kinematic bicycle of the driving score). Deterministic for a deterministic
// planner. `progress` (optional) gets the share done after each step and stops the run when it
// returns false. Throws std::invalid_argument when check_options fails.
ClosedLoopRun simulate(const Scene& scene, const map::RoadMap& map, ClosedLoopPlanner& planner,
                       const ClosedLoopOptions& options,
                       const std::function<bool(double)>& progress = {});

}  // namespace gw::closedloop
