#pragma once

#include <vector>

#include "gw/model/model_schema.hpp"
#include "gw/scene.hpp"

namespace gw {

// Heading change over the ground-truth future above which the command is a turn (20°; shared with
// the ScenarioNet importer through python/graphworld/model_schema.json).
inline constexpr double kTurnCommandThreshold = model::schema::kTurnCommandThreshold;

// The driving command from the ego's future: left or right when the heading at the end of the
// future differs from the current one by more than kTurnCommandThreshold, straight otherwise.
Command derive_command(const Pose& ego, const std::vector<Pose>& future);

}  // namespace gw
