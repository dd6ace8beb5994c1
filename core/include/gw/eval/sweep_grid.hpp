#pragma once

#include <string>
#include <vector>

#include "gw/model/model_config.hpp"

namespace gw::eval {

// A grid over the inference settings, written "tau=5,8,10 K=4,8 S=1,2 solver=euler,heun
// strategy=radius,nearest graph=star,full" (any subset, any order; the keys are the settings
// table's grid keys). Every combination is one point; keys left out keep the model's defaults.
struct SweepPoint {
  std::string label;  // "tau=5 K=4", only the swept keys
  model::InferenceSettings settings;
};

// Throws std::invalid_argument naming the key and value at fault ("grid: K: 'x' is not an
// integer", "grid: unknown key 'k'", "grid: tau=-1: ...").
std::vector<SweepPoint> expand_grid(const std::string& grid, const model::InferenceSettings& base);

// The settings a per-frame result was planned with, from its `settings` text
// (settings::settings_text, or an older file's "K=8 tau=10.0 ...") on top of `base`. Throws
// std::invalid_argument naming the field.
model::InferenceSettings described_settings(const std::string& text,
                                            const model::InferenceSettings& base);

}  // namespace gw::eval
