#include "render/colour.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace gw::viewer {

std::uint32_t Rgba::packed() const {
  auto byte = [](float v) {
    return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  };
  return (byte(a) << 24) | (byte(b) << 16) | (byte(g) << 8) | byte(r);
}

namespace {

template <std::size_t N>
Rgba interpolate(const std::array<Rgba, N>& stops, float v) {
  if (!(v >= 0.0f)) v = 0.0f;  // also NaN
  v = std::min(v, 1.0f) * (N - 1);
  const std::size_t i = std::min<std::size_t>(static_cast<std::size_t>(v), N - 2);
  const float u = v - static_cast<float>(i);
  const Rgba& a = stops[i];
  const Rgba& b = stops[i + 1];
  return {a.r + u * (b.r - a.r), a.g + u * (b.g - a.g), a.b + u * (b.b - a.b), 1.0f};
}

}  // namespace

Rgba sequential(float v) {
  static constexpr std::array<Rgba, 5> kStops{{{0.267f, 0.005f, 0.329f, 1},
                                               {0.229f, 0.322f, 0.546f, 1},
                                               {0.128f, 0.567f, 0.551f, 1},
                                               {0.369f, 0.789f, 0.383f, 1},
                                               {0.993f, 0.906f, 0.144f, 1}}};
  return interpolate(kStops, v);
}

Rgba heat(float v) {
  static constexpr std::array<Rgba, 4> kStops{{{0.15f, 0.25f, 0.55f, 1},
                                               {0.55f, 0.3f, 0.75f, 1},
                                               {0.95f, 0.45f, 0.3f, 1},
                                               {1.0f, 0.92f, 0.35f, 1}}};
  return interpolate(kStops, v);
}

Rgba attention_colour(float v) {
  const float u = 0.3f + 0.7f * std::clamp(v, 0.0f, 1.0f);
  const Rgba& b = palette::kBackground;
  const Rgba& a = palette::kAttention;
  return {b.r + (a.r - b.r) * u, b.g + (a.g - b.g) * u, b.b + (a.b - b.b) * u, 1};
}

Rgba mode_colour(int mode) {
  static constexpr std::array<Rgba, 8> kModes{{{0.90f, 0.62f, 0.0f, 1},
                                               {0.34f, 0.71f, 0.91f, 1},
                                               {0.0f, 0.62f, 0.45f, 1},
                                               {0.94f, 0.89f, 0.26f, 1},
                                               {0.0f, 0.45f, 0.70f, 1},
                                               {0.84f, 0.37f, 0.0f, 1},
                                               {0.80f, 0.47f, 0.65f, 1},
                                               {0.75f, 0.75f, 0.75f, 1}}};
  return kModes[static_cast<std::size_t>(((mode % 8) + 8) % 8)];
}

Rgba signal_colour(SignalState s) {
  switch (s) {
    case SignalState::Red:
      return palette::kSignalRed;
    case SignalState::Yellow:
      return palette::kSignalYellow;
    case SignalState::Green:
      return palette::kSignalGreen;
    case SignalState::Unknown:
      break;
  }
  return palette::kSignalUnknown;
}

Rgba class_colour(AgentClass c) {
  switch (c) {
    case AgentClass::Car:
      return {0.55f, 0.62f, 0.75f, 1};
    case AgentClass::Truck:
    case AgentClass::Trailer:
      return {0.7f, 0.55f, 0.45f, 1};
    case AgentClass::Bus:
      return {0.75f, 0.6f, 0.3f, 1};
    case AgentClass::ConstructionVehicle:
      return {0.8f, 0.7f, 0.2f, 1};
    case AgentClass::Bicycle:
    case AgentClass::Motorcycle:
      return {0.85f, 0.45f, 0.7f, 1};
    case AgentClass::Pedestrian:
      return {0.95f, 0.55f, 0.55f, 1};
    case AgentClass::Barrier:
    case AgentClass::TrafficCone:
      return {0.9f, 0.5f, 0.2f, 1};
    case AgentClass::Other:
      break;
  }
  return {0.6f, 0.6f, 0.6f, 1};
}

}  // namespace gw::viewer
