#include "gw/debug/settings_history.hpp"

#include "gw/settings/settings_io.hpp"

namespace gw::debug {

void SettingsHistory::record(const model::InferenceSettings& before,
                             const model::InferenceSettings& after, bool merge) {
  if (before == after) return;
  redo_.clear();
  if (!(merge && last_mergeable_ && !undo_.empty())) {
    undo_.push_back(before);
    if (undo_.size() > kMaxSteps) undo_.erase(undo_.begin());
  }
  last_mergeable_ = true;
}

namespace {

// Undo and redo are the same move between the two stacks.
std::optional<model::InferenceSettings> step(std::vector<model::InferenceSettings>& from,
                                             std::vector<model::InferenceSettings>& to,
                                             const model::InferenceSettings& current) {
  if (from.empty()) return std::nullopt;
  model::InferenceSettings target = from.back();
  from.pop_back();
  to.push_back(current);
  return target;
}

}  // namespace

std::optional<model::InferenceSettings> SettingsHistory::undo(
    const model::InferenceSettings& current) {
  last_mergeable_ = false;
  return step(undo_, redo_, current);
}

std::optional<model::InferenceSettings> SettingsHistory::redo(
    const model::InferenceSettings& current) {
  last_mergeable_ = false;
  return step(redo_, undo_, current);
}

std::string SettingsHistory::undo_label(const model::InferenceSettings& current) const {
  return undo_.empty() ? "" : describe_change(current, undo_.back());
}

std::string SettingsHistory::redo_label(const model::InferenceSettings& current) const {
  return redo_.empty() ? "" : describe_change(current, redo_.back());
}

void SettingsHistory::clear() {
  undo_.clear();
  redo_.clear();
  last_mergeable_ = false;
}

std::string describe_changes(const model::InferenceSettings& from,
                             const model::InferenceSettings& to) {
  return settings::describe_changes(from, to);
}

std::string describe_change(const model::InferenceSettings& a, const model::InferenceSettings& b) {
  return settings::describe_change(a, b);
}

}  // namespace gw::debug
