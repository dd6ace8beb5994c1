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
// Diverging-free "heat" map for categories along a line (dark blue -> yellow).
Rgba heat(float v);
// Attention edges: one hue (palette::kAttention), from faint at 0 to full at 1.
Rgba attention_colour(float v);
Rgba class_colour(AgentClass c);
Rgba signal_colour(SignalState s);
// Distinct colours for the M modes of a plot (Okabe-Ito order, safe under colour-vision
// deficiency); repeats after eight.
Rgba mode_colour(int mode);

namespace palette {
inline constexpr Rgba kBackground{0.105f, 0.115f, 0.13f, 1};
inline constexpr Rgba kRoadSurface{0.17f, 0.18f, 0.2f, 1};
inline constexpr Rgba kLaneCentre{0.36f, 0.38f, 0.42f, 1};
inline constexpr Rgba kDivider{0.78f, 0.78f, 0.74f, 1};
inline constexpr Rgba kBoundary{0.93f, 0.93f, 0.9f, 1};
inline constexpr Rgba kCrosswalk{0.85f, 0.85f, 0.8f, 0.55f};
inline constexpr Rgba kStopLine{0.95f, 0.35f, 0.3f, 1};
// The roles: pairwise distinct (CIE76 distance at least 10) to normal vision and under protan,
// deutan and tritan simulation, and visible on kBackground; tests/viewer/test_palette.cpp checks.
inline constexpr Rgba kEgo{0.15f, 0.80f, 0.35f, 1};
inline constexpr Rgba kSelected{0.30f, 0.70f, 1.0f, 1};   // a neighbour
inline constexpr Rgba kCandidate{1.0f, 0.60f, 0.10f, 1};  // within tau, trimmed by K
inline constexpr Rgba kExcluded{0.82f, 0.10f, 0.10f, 1};
inline constexpr Rgba kInspected{1.0f, 1.0f, 1.0f, 1};
inline constexpr Rgba kChosenPlan{0.993f, 0.906f, 0.144f, 1};  // sequential(1): the top mode
inline constexpr Rgba kGroundTruth{0.70f, 0.70f, 0.70f, 1};
inline constexpr Rgba kDefaultPlan{0.70f, 0.45f, 1.0f, 1};
inline constexpr Rgba kCollision{1.0f, 0.2f, 0.8f, 1};
inline constexpr Rgba kBookmark{0.45f, 0.90f, 0.85f, 1};
// The hue of attention edges: they fade from kBackground towards it with the weight.
inline constexpr Rgba kAttention{0.70f, 0.0f, 1.0f, 1};
inline constexpr Rgba kTauCircle{0.25f, 0.85f, 1.0f, 0.6f};
// Traffic lights, drawn over the stop line or lane they control (and labelled: colour alone is
// not enough under colour-vision deficiency).
inline constexpr Rgba kSignalRed{0.95f, 0.12f, 0.12f, 1};
inline constexpr Rgba kSignalYellow{1.0f, 0.80f, 0.05f, 1};
inline constexpr Rgba kSignalGreen{0.20f, 0.90f, 0.35f, 1};
inline constexpr Rgba kSignalUnknown{0.60f, 0.60f, 0.62f, 1};
// The driving score's map and simulation: the route band, the tracked plan, what failed.
inline constexpr Rgba kRoute{0.25f, 0.55f, 0.95f, 0.16f};
inline constexpr Rgba kTracked{0.35f, 0.95f, 0.95f, 1};
inline constexpr Rgba kScoreFailure{1.0f, 0.35f, 0.2f, 1};
}  // namespace palette

}  // namespace gw::viewer
