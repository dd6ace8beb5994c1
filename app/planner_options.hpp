#pragma once

#include "gw/planner/external_planner.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace gw::app {

// --planner-timeout SECONDS, shared by every command that takes --planner.
void add_planner_timeout_option(CLI::App& cmd, double& seconds);
planner::PlannerOptions app_planner_options(double timeout_seconds);

}  // namespace gw::app
