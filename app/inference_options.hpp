#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gw/model/model_config.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace gw::app {

// The head's inference settings as command-line options, shared by every command that replans.
// Unset options keep the weight file's defaults.
struct InferenceOptions {
  std::optional<int> K, steps;
  std::optional<float> tau;
  std::optional<std::string> solver, strategy, graph;
  std::vector<std::int64_t> exclude;
  bool ignore_static = false;
  std::optional<float> min_score;

  void add_to(CLI::App& cmd);
  // Applies the options over `defaults`; throws UsageError on a bad combination.
  model::InferenceSettings resolve(const model::InferenceSettings& defaults) const;
};

}  // namespace gw::app
