#pragma once

#include <functional>

namespace CLI {
class App;
}  // namespace CLI

namespace gw::app {

// Each sub-command registers its options on the parser and returns the action to run. Actions
// may throw: main turns UsageError (and CLI11 parse errors) into exit 2 and any other exception
// into exit 1, with the message on one line.
using Action = std::function<int()>;

Action add_info_command(CLI::App& app);
Action add_generate_command(CLI::App& app);
Action add_bench_command(CLI::App& app);
Action add_eval_command(CLI::App& app);
Action add_import_command(CLI::App& app);
Action add_check_command(CLI::App& app);
Action add_docs_command(CLI::App& app);
Action add_simulate_command(CLI::App& app);

}  // namespace gw::app
