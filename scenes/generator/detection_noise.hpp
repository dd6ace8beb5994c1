#pragma once

#include <cstdint>

#include "gw/scene.hpp"

namespace gw::gen {

// What a detector would have added to a recording: every agent's pose jittered (its future, the
// label, is not), a score that falls with distance, and false positives that live a frame or
// three with low scores and no future.
struct DetectionNoise {
  double position_sd = 0;  // m
  double yaw_sd = 0;       // rad
  double velocity_sd = 0;  // m/s
  double false_positives_per_frame = 0;
  double false_positive_range = 35;  // m from the ego
  std::uint64_t seed = 0;
};

void apply_detection_noise(Scene& scene, const DetectionNoise& noise);

}  // namespace gw::gen
