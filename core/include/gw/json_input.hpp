#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace gw {

// Deepest nesting of objects and arrays any JSON input may have (scenes, bookmarks, the window's
// state, weight-file headers and configs). Writing JSON back (a scene's provenance) recurses once
// per level, so an unbounded depth would overflow the stack; real inputs use fewer than 10.
inline constexpr int kMaxJsonDepth = 256;

// Parses a JSON document from user input: at most kMaxJsonDepth levels deep and no key twice in an
// object (the last value would silently win). Throws LoadError(file, field-path, ...), e.g.
// "scene.gwscene.json: frames[3].agents[0]: key 'id' appears twice".
nlohmann::json parse_json_input(std::string_view text, const std::string& file,
                                const std::string& field = "");
nlohmann::ordered_json parse_ordered_json_input(std::string_view text, const std::string& file,
                                                const std::string& field = "");

}  // namespace gw
