#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace gw::app {

// Each sub-command registers its options on the parser and returns the action to run.
using Action = std::function<int()>;

Action add_info_command(CLI::App& app);
Action add_generate_command(CLI::App& app);
Action add_bench_command(CLI::App& app);

}  // namespace gw::app
