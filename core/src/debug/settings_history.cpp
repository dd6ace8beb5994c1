#include "gw/debug/settings_history.hpp"

#include <algorithm>
#include <cstdio>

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

std::string describe_changes(model::InferenceSettings from, const model::InferenceSettings& to) {
  std::string out;
  // describe_change names the first difference; take it over and look again.
  for (int field = 0; field < 9 && !(from == to); ++field) {
    out += (out.empty() ? "" : ", ") + describe_change(from, to);
    if (from.K != to.K) {
      from.K = to.K;
    } else if (from.tau != to.tau) {
      from.tau = to.tau;
    } else if (from.S != to.S) {
      from.S = to.S;
    } else if (from.solver != to.solver) {
      from.solver = to.solver;
    } else if (from.strategy != to.strategy) {
      from.strategy = to.strategy;
    } else if (from.graph != to.graph) {
      from.graph = to.graph;
    } else if (from.ignore_static != to.ignore_static) {
      from.ignore_static = to.ignore_static;
    } else if (from.min_score != to.min_score) {
      from.min_score = to.min_score;
    } else {
      from.excluded = to.excluded;
    }
  }
  return out;
}

std::string describe_change(const model::InferenceSettings& a, const model::InferenceSettings& b) {
  char buf[96];
  if (a.K != b.K) {
    std::snprintf(buf, sizeof buf, "K %d -> %d", a.K, b.K);
  } else if (a.tau != b.tau) {
    std::snprintf(buf, sizeof buf, "tau %.1f -> %.1f", a.tau, b.tau);
  } else if (a.S != b.S) {
    std::snprintf(buf, sizeof buf, "S %d -> %d", a.S, b.S);
  } else if (a.solver != b.solver) {
    std::snprintf(buf, sizeof buf, "solver %s", std::string(model::to_string(b.solver)).c_str());
  } else if (a.strategy != b.strategy) {
    std::snprintf(buf, sizeof buf, "strategy %s",
                  std::string(model::to_string(b.strategy)).c_str());
  } else if (a.graph != b.graph) {
    std::snprintf(buf, sizeof buf, "graph %s", std::string(model::to_string(b.graph)).c_str());
  } else if (a.ignore_static != b.ignore_static) {
    std::snprintf(buf, sizeof buf, "%s static classes", b.ignore_static ? "ignore" : "keep");
  } else if (a.min_score != b.min_score) {
    std::snprintf(buf, sizeof buf, "min score %.2f -> %.2f", a.min_score, b.min_score);
  } else if (a.excluded != b.excluded) {
    // One id in one set and not the other says it best; several become a count.
    std::vector<std::int64_t> added, removed;
    std::set_difference(b.excluded.begin(), b.excluded.end(), a.excluded.begin(), a.excluded.end(),
                        std::back_inserter(added));
    std::set_difference(a.excluded.begin(), a.excluded.end(), b.excluded.begin(), b.excluded.end(),
                        std::back_inserter(removed));
    if (added.size() == 1 && removed.empty()) {
      std::snprintf(buf, sizeof buf, "exclude #%lld", static_cast<long long>(added[0]));
    } else if (removed.size() == 1 && added.empty()) {
      std::snprintf(buf, sizeof buf, "include #%lld", static_cast<long long>(removed[0]));
    } else {
      std::snprintf(buf, sizeof buf, "exclusions (%zu agents)", b.excluded.size());
    }
  } else {
    return "";
  }
  return buf;
}

}  // namespace gw::debug
