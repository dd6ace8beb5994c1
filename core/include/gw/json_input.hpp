#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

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

// A JSON number as T when T can hold it, else nullopt. An integer type takes only integral JSON
// values within its range (not 2.5, not 1e308); float and double take finite values within their
// range. nlohmann's own get<T>() converts out-of-range values with undefined behaviour.
template <typename T>
std::optional<T> json_number_as(const nlohmann::json& v) {
  using limits = std::numeric_limits<T>;
  if constexpr (std::is_integral_v<T>) {
    if (v.is_number_unsigned()) {
      const std::uint64_t u = v.get<std::uint64_t>();
      if (u > static_cast<std::uint64_t>(limits::max())) return std::nullopt;
      return static_cast<T>(u);
    }
    if (!v.is_number_integer()) return std::nullopt;
    const std::int64_t i = v.get<std::int64_t>();
    if constexpr (std::is_unsigned_v<T>) {
      if (i < 0 || static_cast<std::uint64_t>(i) > static_cast<std::uint64_t>(limits::max()))
        return std::nullopt;
    } else {
      if (i < static_cast<std::int64_t>(limits::lowest()) ||
          i > static_cast<std::int64_t>(limits::max()))
        return std::nullopt;
    }
    return static_cast<T>(i);
  } else {
    if (!v.is_number()) return std::nullopt;
    const double d = v.get<double>();
    if (!std::isfinite(d) || std::fabs(d) > static_cast<double>(limits::max())) return std::nullopt;
    return static_cast<T>(d);
  }
}

}  // namespace gw
