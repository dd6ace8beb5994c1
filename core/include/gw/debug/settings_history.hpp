#pragma once

#include <optional>
#include <string>
#include <vector>

#include "gw/model/model_config.hpp"

namespace gw::debug {

// Undo and redo of inference-setting changes (every setting of the settings table): every change is
// a step, except that a change marked `merge` joins the step before it (dragging one slider across
// many values is one step, as in any editor).
class SettingsHistory {
 public:
  void record(const model::InferenceSettings& before, const model::InferenceSettings& after,
              bool merge);
  bool can_undo() const { return !undo_.empty(); }
  bool can_redo() const { return !redo_.empty(); }
  // The settings to return to, remembering `current` for redo (nullopt when there is none).
  std::optional<model::InferenceSettings> undo(const model::InferenceSettings& current);
  std::optional<model::InferenceSettings> redo(const model::InferenceSettings& current);
  // What undo or redo would change, for the menu: "K 5 -> 8", "include #12", "" when nothing.
  std::string undo_label(const model::InferenceSettings& current) const;
  std::string redo_label(const model::InferenceSettings& current) const;
  void clear();

 private:
  static constexpr std::size_t kMaxSteps = 200;
  std::vector<model::InferenceSettings> undo_, redo_;  // the settings before each step
  bool last_mergeable_ = false;  // a step was recorded last (not undone or redone since)
};

// The first difference between two settings in words: "K 8 -> 5", "exclude #12", "tau 10 ->
// 12.5" (settings::describe_change, from the settings table).
std::string describe_change(const model::InferenceSettings& from,
                            const model::InferenceSettings& to);
// Every difference, comma-separated ("K 3 -> 8, tau 12 -> 20"; "" when equal).
std::string describe_changes(const model::InferenceSettings& from,
                             const model::InferenceSettings& to);

}  // namespace gw::debug
