#include "planner_options.hpp"

#include <CLI/CLI.hpp>

namespace gw::app {

void add_planner_option(CLI::App& cmd, std::string& command, const std::string& description) {
  cmd.add_option("--planner", command, description)
      ->check(CLI::Validator(
          [](const std::string& v) -> std::string {
            if (v.find_first_not_of(" \t\n\r") == std::string::npos)
              return "empty planner command: give the command that starts your planner";
            return "";
          },
          "CMD"));
}

void add_planner_timeout_option(CLI::App& cmd, double& seconds) {
  cmd.add_option("--planner-timeout", seconds,
                 "Seconds the planner may take per request before it counts as hung (default "
                 "10; starting it, up to its handshake, may take 60)")
      ->check(CLI::Range(0.01, 3600.0));
}

planner::PlannerOptions app_planner_options(double timeout_seconds) {
  planner::PlannerOptions o;
  o.timeout = std::chrono::milliseconds(static_cast<long long>(timeout_seconds * 1000));
  return o;
}

}  // namespace gw::app
