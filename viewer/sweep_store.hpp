#pragma once

#include <memory>
#include <optional>
#include <string>

#include "gw/eval/sweep_run.hpp"

namespace gw::viewer {

// A finished sweep as the Sweep panel keeps it: what was swept, over what, and its result.
struct KeptSweep {
  std::shared_ptr<const eval::SweepResult> result;
  std::string x_key, y_key, scope;
  std::vector<std::string> x_values, y_values;
  std::string base;  // debug::describe_settings of the settings not swept
};

// The last sweep of each scene and weight file, kept across runs of the window in
// DIR/sweeps/HASH.json (HASH of the two paths). The per-frame results are kept while they stay
// under 20,000 lines (Shift+click on a cell needs them). Nothing is written where `dir` is empty
// (a snapshot).
void save_sweep(const std::string& dir, const std::string& scene_path,
                const std::string& model_path, const KeptSweep& sweep);
// The kept sweep, or none. Throws LoadError naming the file when one is there but does not read.
std::optional<KeptSweep> load_sweep(const std::string& dir, const std::string& scene_path,
                                    const std::string& model_path,
                                    const model::InferenceSettings& defaults);

}  // namespace gw::viewer
