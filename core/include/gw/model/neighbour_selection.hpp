#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "gw/model/model_config.hpp"
#include "gw/model/model_inputs.hpp"
#include "gw/settings/settings_io.hpp"

namespace gw::model {

// ECIG's ego-centric neighbour set, padded or trimmed to K.
struct NeighbourSelection {
  enum class Fallback {
    None,                  // at least one candidate
    NearestOutsideRadius,  // no candidate: the nearest usable agent, whatever its distance
    EgoSelf                // no usable agent at all: slot 0 is the ego's own feature
  };
  std::vector<float> distance;       // [N] distance of every agent to the ego
  std::vector<int> candidates;       // agents that passed the test, nearest first (before trim)
  std::vector<int> index;            // [K] agent index per slot, -1 for padding or the ego
  std::vector<char> mask;            // [K] 1 where the slot is a key
  std::vector<float> slot_distance;  // [K] 0 for padding
  Fallback fallback = Fallback::None;
  // False for slots a recording or an external planner gave: their candidates and tau are not
  // known, so "trimmed by K" or "outside tau" cannot be said of an agent that is not a neighbour.
  bool from_rules = true;
  int selected() const;  // slots holding an agent
};

// Candidates: agents not excluded and, for the radius strategy, closer than tau; taken nearest
// first with ties by row, at most K. Padded slots are masked out of attention.
// barrier, traffic_cone and other: what InferenceSettings::ignore_static leaves out.
inline bool is_static_class(int agent_class) {
  return gw::is_static_class(static_cast<AgentClass>(agent_class));
}

// A detection InferenceSettings::min_score leaves out; an agent without a score counts as 1.
inline bool below_min_score(float score, const InferenceSettings& s) {
  return s.min_score > 0 && score < s.min_score;
}
inline bool below_min_score(const AgentState& a, const InferenceSettings& s) {
  return below_min_score(static_cast<float>(a.score.value_or(1.0)), s);
}

// Which setting keeps an agent out of the candidates whatever its distance, checked in this order:
// the user's exclusions, ignore static, min score. Rules of other settings go last, as
// OtherSetting with the setting's name: the explanations name it by its Parameters label.
enum class LeftOutBy { Nothing, You, IgnoreStatic, MinScore, OtherSetting };
struct LeftOut {
  LeftOutBy by = LeftOutBy::Nothing;
  std::string_view setting;  // its name in the settings table ("" for Nothing)
};
inline LeftOut left_out(std::int64_t id, AgentClass cls, float score, const InferenceSettings& s) {
  if (s.excluded.count(id)) return {LeftOutBy::You, "excluded"};
  if (s.ignore_static && gw::is_static_class(cls))
    return {LeftOutBy::IgnoreStatic, "ignore_static"};
  if (below_min_score(score, s)) return {LeftOutBy::MinScore, "min_score"};
  return {};
}
inline LeftOut left_out(const AgentState& a, const InferenceSettings& s) {
  return left_out(a.id, a.cls, static_cast<float>(a.score.value_or(1.0)), s);
}
inline LeftOutBy left_out_by(const AgentState& a, const InferenceSettings& s) {
  return left_out(a, s).by;
}
// The setting's Parameters label ("min score"), else its name, for the explanations.
inline std::string left_out_label(const LeftOut& out) {
  const settings::SettingInfo* info = settings::find(out.setting);
  if (!info) return std::string(out.setting);
  return std::string(info->ui.has_ui ? info->ui.label : info->name);
}

void select_neighbours(const ModelInputs& in, const InferenceSettings& s, NeighbourSelection& out);

}  // namespace gw::model
