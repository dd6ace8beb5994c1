#pragma once

#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "gw/model/model_config.hpp"
#include "gw/model/neighbour_selection.hpp"
#include "gw/scene.hpp"

namespace gw::debug {

// What an agent was to the plan of one frame: the one classification the scene view, the
// Inspector, the Importance panel, the agent timeline, the collision explanation and eval's
// partner roles all use.
enum class AgentFrameRole { Absent, Neighbour, Trimmed, Excluded, OutsideTau, NotNeighbour };
std::string_view to_string(AgentFrameRole r);

// The classifier itself: an agent's role from the rows a plan selected (`slots`), the candidates K
// trimmed (`trimmed`, known when `from_rules`), and the settings; `row` -1 when the agent is not in
// the frame.
AgentFrameRole role_of(std::span<const int> slots, std::span<const int> trimmed, bool from_rules,
                       const AgentState* agent, int row, const model::InferenceSettings& settings);

// An agent's role from a plan's own selection (agent, row: -1 when not in the frame); nullopt when
// the selection is not known (a planner that reports no slots). Excluded: a setting left it out
// (model::left_out_by says which); NotNeighbour: a recording's or a planner's slots, whose rules
// are not known.
std::optional<AgentFrameRole> selection_role(const model::NeighbourSelection& sel,
                                             const AgentState* agent, int row,
                                             const model::InferenceSettings& settings);

// The role of every agent of `f`, by row, in a plan planned with `settings` whose selection is
// `sel` (null when there is no plan for the frame, or it reports no slots: then only what the
// settings left out is known, and the rest is NotNeighbour).
std::vector<AgentFrameRole> agent_roles(const Frame& f, const model::NeighbourSelection* sel,
                                        const model::InferenceSettings& settings);

// Whether a role draws as "left out by you": excluded by id or by the minimum score, not the
// static clutter ignore static leaves out (that draws as clutter).
bool drawn_as_excluded(AgentFrameRole role, const AgentState& agent,
                       const model::InferenceSettings& settings);

}  // namespace gw::debug
