#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gw/closedloop/closed_loop_score.hpp"
#include "gw/eval/run_spec.hpp"
#include "gw/scene.hpp"

namespace gw::eval {

// One closed-loop run of one row on one scene (eval --closed-loop).
struct ClosedLoopUnit {
  std::string row, scene;
  closedloop::ClosedLoopRun run;
  closedloop::ClosedLoopScore score;
};

// Every row of `spec` driven through every scene from its first frame, non-reactive or reactive.
// Rows of recorded plans are refused (std::invalid_argument): a recording cannot react.
// `progress` gets the share done and the unit at work.
std::vector<ClosedLoopUnit> evaluate_closed_loop(
    const RunSpec& spec, const std::vector<Scene>& scenes, bool reactive,
    const std::function<void(double, const std::string&)>& progress = {});

// The table: one line per row, the means over its scenes of CLS, each metric and the
// divergence (metrics a scene cannot say are left out of that mean; "n/a" when none can).
std::string closed_loop_markdown(const std::vector<ClosedLoopUnit>& units, bool reactive);
// The same as CSV (method,scenes,cls,nc,...,divergence_m), then one CSV line per unit.
std::string closed_loop_csv(const std::vector<ClosedLoopUnit>& units);
// One line per simulated step of every unit: time, ego pose and speed, divergence, infractions.
std::string closed_loop_steps_csv(const std::vector<ClosedLoopUnit>& units);

}  // namespace gw::eval
