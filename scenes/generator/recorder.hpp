#pragma once

#include <optional>
#include <string>
#include <vector>

#include "detection_noise.hpp"
#include "gw/scene.hpp"
#include "map_builder.hpp"
#include "traffic.hpp"

namespace gw::gen {

// Seconds simulated before frame 0 so that traffic has settled; simulation time 0 is frame 0.
inline constexpr double kWarmup = 3.0;

struct RecordingSpec {
  std::string name;
  std::string description;
  std::string provenance;  // JSON object text
  double period = 0.5;
  int frames = 40;
  int future_steps = 12;
  double perception_range = 60.0;  // agents farther than this from the ego are not in a frame
  BoxSize ego_size{4.084, 1.85, 1.56};
  std::optional<DetectionNoise> detections;  // none: the agents are exact labels
};

// Runs a simulation from t = -warmup to the end of the last frame's future, snapshots it every
// period and turns the snapshots into a scene with ground-truth futures and commands.
Scene record_scene(Simulation& sim, const RecordingSpec& spec, std::vector<MapElement> map,
                   RoadGraph graph = {}, double warmup = kWarmup);

}  // namespace gw::gen
