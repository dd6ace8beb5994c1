#pragma once

#include <string>

#include "gw/scene.hpp"

namespace gw {

// Semantic checks on a parsed scene: increasing timestamps, unique track ids, sizes, futures,
// map geometry. Throws LoadError("file", "frames[3].agents[2].id", ...) on the first problem.
void validate_scene(const Scene& scene, const std::string& file);

// Checks the tensor part against the scene: known names, frame indices, shapes consistent with
// the frames' agent counts and with each other, finite values.
void validate_scene_tensors(const Scene& scene, const SafeTensorsFile& tensors);

}  // namespace gw
