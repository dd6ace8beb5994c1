#pragma once

#include "gw/scene.hpp"

namespace gw::sim {

// nuPlan's get_agent_relative_angle (nuplan/planning/simulation/observation/idm/utils.py): the
// angle between a heading and the direction from `from` to `agent`; NaN when the two points
// coincide (then neither ahead nor behind, as numpy's comparisons with NaN).
double agent_relative_angle(double x, double y, double heading, const Point2& agent);
// is_agent_ahead (within 30°) and is_agent_behind (beyond 150°).
bool agent_ahead(double x, double y, double heading, const Point2& agent);
bool agent_behind(double x, double y, double heading, const Point2& agent);

}  // namespace gw::sim
