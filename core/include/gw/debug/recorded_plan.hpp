#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "gw/scene.hpp"

namespace gw::debug {

// The plan a user's own planner recorded into a frame (recorded.plan [M_ego, T, 2] in the scene
// frame, recorded.plan_confidence [M_ego]), as the debugger's views take a plan: every mode in
// the frame's ego coordinates, and the chosen one (the most confident; mode 0 without
// confidences). The "recorded" plan source, beside the C++ head's replans.
struct RecordedPlan {
  std::vector<std::vector<Point2>> modes;  // [M_ego][T], ego coordinates (x forward, y left)
  std::vector<float> confidence;           // [M_ego], empty when not recorded
  int chosen = 0;

  const std::vector<Point2>& chosen_plan() const { return modes[static_cast<std::size_t>(chosen)]; }
};

// Empty when the frame has no recorded.plan.
std::optional<RecordedPlan> recorded_plan(const Scene& scene, std::size_t frame);
bool has_recorded_plans(const Scene& scene);

}  // namespace gw::debug
