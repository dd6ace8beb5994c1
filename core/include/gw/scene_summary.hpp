#pragma once

#include <string>

#include "gw/scene.hpp"

namespace gw {

// Multi-line human-readable summary: frames, period, agents by class, map elements, tensors.
std::string summarize_scene(const Scene& scene);

}  // namespace gw
