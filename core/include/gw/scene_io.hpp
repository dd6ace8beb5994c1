#pragma once

#include <string>
#include <string_view>

#include "gw/safetensors.hpp"
#include "gw/scene.hpp"

namespace gw {

// Loads NAME.gwscene.json and, when it names one, its tensor part (memory-mapped).
// Throws LoadError naming the file and the field on any problem; never returns a half-valid scene.
Scene load_scene(const std::string& json_path);

// Parses scene JSON text; `file` is used in error messages and to resolve the tensor part.
Scene parse_scene_json(std::string_view text, const std::string& file);

// The JSON text of a scene, deterministic for identical scenes: keys in a fixed order, numbers in
// their shortest round-trip form, small arrays on one line. `tensors_file` may be empty.
std::string scene_to_json(const Scene& scene, const std::string& tensors_file);

// Writes NAME.gwscene.json (and NAME.gwscene.safetensors when `tensors` is non-empty), each
// atomically. The tensors are validated against the frames before any file is replaced.
void save_scene(const Scene& scene, const std::string& json_path,
                const SafeTensorsWriter* tensors = nullptr);

// "dir/x.gwscene.json" -> "dir/x.gwscene.safetensors".
std::string tensors_path_for(const std::string& json_path);

}  // namespace gw
