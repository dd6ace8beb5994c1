#include "gw/debug/agent_roles.hpp"

#include <algorithm>

namespace gw::debug {

std::string_view to_string(AgentFrameRole r) {
  switch (r) {
    case AgentFrameRole::Absent:
      return "not in the frame";
    case AgentFrameRole::Neighbour:
      return "neighbour";
    case AgentFrameRole::Trimmed:
      return "within tau, trimmed by K";
    case AgentFrameRole::Excluded:
      return "excluded";
    case AgentFrameRole::OutsideTau:
      return "outside tau";
    default:
      return "not a neighbour";
  }
}

namespace {

// Not a candidate: left out by the settings, else beyond tau (the radius strategy).
AgentFrameRole role_outside_the_candidates(const AgentState& agent,
                                           const model::InferenceSettings& settings) {
  if (model::left_out_by(agent, settings) != model::LeftOutBy::Nothing)
    return AgentFrameRole::Excluded;
  return settings.strategy == model::NeighbourStrategy::Radius ? AgentFrameRole::OutsideTau
                                                               : AgentFrameRole::NotNeighbour;
}

}  // namespace

AgentFrameRole role_of(std::span<const int> slots, std::span<const int> trimmed, bool from_rules,
                       const AgentState* agent, int row, const model::InferenceSettings& settings) {
  if (!agent || row < 0) return AgentFrameRole::Absent;
  const auto in = [&](std::span<const int> v) {
    return std::find(v.begin(), v.end(), row) != v.end();
  };
  if (in(slots)) return AgentFrameRole::Neighbour;
  if (!from_rules) return AgentFrameRole::NotNeighbour;
  if (in(trimmed)) return AgentFrameRole::Trimmed;
  return role_outside_the_candidates(*agent, settings);
}

std::optional<AgentFrameRole> selection_role(const model::NeighbourSelection& sel,
                                             const AgentState* agent, int row,
                                             const model::InferenceSettings& settings) {
  if (!agent || row < 0) return AgentFrameRole::Absent;
  if (sel.index.empty()) return std::nullopt;
  return role_of(sel.index, sel.candidates, sel.from_rules, agent, row, settings);
}

std::vector<AgentFrameRole> agent_roles(const Frame& f, const model::NeighbourSelection* sel,
                                        const model::InferenceSettings& settings) {
  std::vector<AgentFrameRole> roles(f.agents.size(), AgentFrameRole::NotNeighbour);
  for (std::size_t i = 0; i < f.agents.size(); ++i) {
    const AgentState& a = f.agents[i];
    const auto role = sel ? selection_role(*sel, &a, static_cast<int>(i), settings) : std::nullopt;
    if (role) {
      roles[i] = *role;
    } else if (model::left_out_by(a, settings) != model::LeftOutBy::Nothing) {
      roles[i] = AgentFrameRole::Excluded;
    }
  }
  return roles;
}

bool drawn_as_excluded(AgentFrameRole role, const AgentState& agent,
                       const model::InferenceSettings& settings) {
  return role == AgentFrameRole::Excluded &&
         model::left_out_by(agent, settings) != model::LeftOutBy::IgnoreStatic;
}

}  // namespace gw::debug
