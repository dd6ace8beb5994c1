#pragma once

#include <string>

#include "gw/model/model_config.hpp"
#include "gw/planner/external_planner.hpp"
#include "gw/scene.hpp"

namespace gw::app {

// `gwdebug bench --planner CMD`: the protocol's cost on top of the planner's own compute, per
// request, on one frame, asking for every output (the window's case) or the plans only (eval's).
// Prints a table (or one JSON line); returns the exit code.
int run_planner_bench(const Scene& scene, std::size_t frame, const std::string& command,
                      const planner::PlannerOptions& options, const model::InferenceSettings& s,
                      int repeat, int warmup, bool json, bool plan_only);

}  // namespace gw::app
