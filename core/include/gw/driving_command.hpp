#pragma once

#include <vector>

#include "gw/scene.hpp"

namespace gw {

// Heading change over the ground-truth future above which the command is a turn (20°).
inline constexpr double kTurnCommandThreshold = 0.349;

// The driving command from the ego's future: left or right when the heading at the end of the
// future differs from the current one by more than kTurnCommandThreshold, straight otherwise.
Command derive_command(const Pose& ego, const std::vector<Pose>& future);

}  // namespace gw
