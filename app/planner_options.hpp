#pragma once

#include <string>

#include "gw/planner/external_planner.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace gw::app {

// --planner CMD, shared by every command that takes it: an empty or blank command is a usage error.
void add_planner_option(CLI::App& cmd, std::string& command, const std::string& description);
// --planner-timeout SECONDS, shared by every command that takes --planner.
void add_planner_timeout_option(CLI::App& cmd, double& seconds);
planner::PlannerOptions app_planner_options(double timeout_seconds);

}  // namespace gw::app
