#pragma once

#include <string>

#include "gw/scene.hpp"

namespace gw {

// Bounds of every number in a scene (docs/scene-format.md). Coordinates allow UTM-sized world
// frames (northing up to 10,000 km); beyond, metre precision is lost in the model's float inputs
// and the picture's. A value outside is a LoadError naming the field.
inline constexpr double kMaxSceneCoordinate = 1e7;     // |x|, |y| in metres
inline constexpr double kMaxSceneSpeed = 1000;         // |vx|, |vy| in m/s
inline constexpr double kMaxSceneAcceleration = 1000;  // |ax|, |ay| in m/s²
inline constexpr double kMaxSceneTimestamp = 1e10;     // |timestamp| in seconds
// Importers name the scene's file after the scene, and file names stop at 255 bytes.
inline constexpr std::size_t kMaxSceneNameBytes = 200;

// Semantic checks on a parsed scene: increasing timestamps, unique track ids, sizes, futures,
// map geometry. Throws LoadError("file", "frames[3].agents[2].id", ...) on the first problem.
void validate_scene(const Scene& scene, const std::string& file);

// Checks the tensor part against the scene: known names, frame indices, shapes consistent with
// the frames' agent counts and with each other, finite values.
void validate_scene_tensors(const Scene& scene, const SafeTensorsFile& tensors);

}  // namespace gw
