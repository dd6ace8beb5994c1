#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "gw/model/model_config.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// What the window remembers between runs: view choices, and the last parameters together with
// the weight file they were used with (they are restored only for that file).
struct PersistentState {
  ViewState view;
  std::string model_path;
  nlohmann::json parameters;  // the remembered settings object; null when there is none
  bool readable = true;       // false: the text was not a JSON object (defaults were taken)
  // The remembered settings over the model's `defaults`: a value that is not valid for its
  // setting keeps the default (nullopt when nothing was remembered).
  std::optional<model::InferenceSettings> settings(const model::InferenceSettings& defaults) const;
};

std::string to_json(const ViewState& v, const std::string& model_path,
                    const model::InferenceSettings* settings);
// Unknown or malformed content gives defaults, never an error: a stale file must not stop the
// debugger from opening.
PersistentState from_json(const std::string& text);

bool save_persistent_state(const std::string& path, const std::string& json_text);
std::optional<std::string> read_persistent_state(const std::string& path);

}  // namespace gw::viewer
