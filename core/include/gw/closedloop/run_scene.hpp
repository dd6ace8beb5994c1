#pragma once

#include <string>

#include "gw/closedloop/closed_loop_score.hpp"
#include "gw/closedloop/simulation.hpp"
#include "gw/safetensors.hpp"
#include "gw/scene.hpp"

namespace gw::closedloop {

// A closed-loop run as a scene any panel can open: one frame per scene period from the start
// frame, the simulated ego and agents (their futures: where the run took them), the plan the ego
// followed at each frame as recorded.plan (tensors added to `tensors`), and in `provenance` a
// "closed_loop" object: the source scene, planner, mode, options, the logged ego's pose at each
// frame ("logged_ego", [x, y, yaw]), the scores and the infractions.
Scene run_scene(const Scene& source, const ClosedLoopRun& run, const ClosedLoopScore& score,
                SafeTensorsWriter& tensors);

}  // namespace gw::closedloop
