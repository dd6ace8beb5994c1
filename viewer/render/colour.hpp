#pragma once

#include <cstdint>

#include "gw/scene.hpp"

namespace gw::viewer {

struct Rgba {
  float r = 1, g = 1, b = 1, a = 1;
  Rgba with_alpha(float alpha) const { return {r, g, b, alpha}; }
  std::uint32_t packed() const;  // ImGui's IM_COL32 layout (A B G R from high to low byte)
};

// Perceptual sequential map (viridis-like) for weights in [0, 1].
Rgba sequential(float v);
// Diverging-free "heat" map for attention edges: dark blue -> yellow.
Rgba heat(float v);
Rgba class_colour(AgentClass c);

namespace palette {
inline constexpr Rgba kBackground{0.105f, 0.115f, 0.13f, 1};
inline constexpr Rgba kRoadSurface{0.17f, 0.18f, 0.2f, 1};
inline constexpr Rgba kLaneCentre{0.36f, 0.38f, 0.42f, 1};
inline constexpr Rgba kDivider{0.78f, 0.78f, 0.74f, 1};
inline constexpr Rgba kBoundary{0.93f, 0.93f, 0.9f, 1};
inline constexpr Rgba kCrosswalk{0.85f, 0.85f, 0.8f, 0.55f};
inline constexpr Rgba kStopLine{0.95f, 0.35f, 0.3f, 1};
inline constexpr Rgba kEgo{0.2f, 0.85f, 0.45f, 1};
inline constexpr Rgba kSelected{0.25f, 0.85f, 1.0f, 1};
inline constexpr Rgba kCandidate{1.0f, 0.62f, 0.15f, 1};
inline constexpr Rgba kExcluded{0.95f, 0.25f, 0.25f, 1};
inline constexpr Rgba kInspected{1.0f, 0.95f, 0.3f, 1};
inline constexpr Rgba kGroundTruth{1.0f, 1.0f, 1.0f, 0.85f};
inline constexpr Rgba kDefaultPlan{0.75f, 0.55f, 1.0f, 0.9f};
inline constexpr Rgba kCollision{1.0f, 0.2f, 0.8f, 1};  // magenta: no other role is near it
inline constexpr Rgba kTauCircle{0.25f, 0.85f, 1.0f, 0.6f};
}  // namespace palette

}  // namespace gw::viewer
