#pragma once

#include <string>
#include <vector>

#include "gw/eval/frame_result.hpp"

namespace gw::eval {

// Per method, what ECIG had made of the agents the chosen plans hit (FrameResult::partner_role),
// under a heading line, one line each: "GraphWorld: 84 colliding frames; the partner was a
// neighbour in 52, trimmed by K in 20, outside tau in 10, excluded in 2". Methods that know no
// roles (the baselines, a planner without slots) have no line; "" when none has one.
std::string partner_role_summary(const std::vector<FrameResult>& results);

}  // namespace gw::eval
