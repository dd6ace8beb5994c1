#pragma once

#include <functional>
#include <string>
#include <vector>

#include "gw/eval/closed_loop_unit.hpp"
#include "gw/eval/run_spec.hpp"
#include "gw/eval/run_store.hpp"
#include "gw/scene.hpp"

namespace gw::eval {

struct ClosedLoopOutcome {
  std::vector<ClosedLoopUnitRecord> units;  // this shard's units, row-major, scenes in order
  std::size_t units_mine = 0, units_resumed = 0;
  // Finished units in the store that could not be read: kept aside and evaluated again.
  std::vector<std::string> warnings;
};

// eval --closed-loop: this shard's (row, scene) units of `spec` (shard_units, as open loop), each
// driven through its scene from frame 0, non-reactive or reactive. With a store, finished units
// are read from it and each unit finished now is written to it at once (--resume). Rows of
// recorded plans are refused (std::invalid_argument): a recording cannot react. A planner fault
// throws std::runtime_error naming the scene and row. `progress` gets the share done and the unit.
ClosedLoopOutcome run_closed_loop_units(
    const RunSpec& spec, const std::vector<Scene>& scenes, bool reactive, Shard shard,
    const RunStore* store, const std::function<void(double, const std::string&)>& progress = {});

// The table: one line per row, the means over its scenes of CLS, each metric and the
// divergence (metrics a scene cannot say are left out of that mean; "n/a" when none can).
std::string closed_loop_markdown(const std::vector<ClosedLoopUnitRecord>& units, bool reactive);
// The same as CSV: a line per row (scene "all") and one per unit,
// method,scene,steps,cls,nc,dac,ddc,making_progress,progress,ttc,speed_limit,comfort,divergence_m.
std::string closed_loop_csv(const std::vector<ClosedLoopUnitRecord>& units);
// One line per simulated step of every unit: time, ego pose and speed, divergence, infractions.
std::string closed_loop_steps_csv(const std::vector<ClosedLoopUnitRecord>& units);

// The --resume folders of a closed-loop run's shards put together, as merge_runs does for open
// loop: the same units a single run gives, in the same order.
struct MergedClosedLoop {
  RunPlan plan;
  std::vector<ClosedLoopUnitRecord> units;
  std::size_t found = 0;
  UnitTally missing, duplicated;
};
MergedClosedLoop merge_closed_loop_runs(const std::vector<std::string>& dirs);

}  // namespace gw::eval
