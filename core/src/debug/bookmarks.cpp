#include "gw/debug/bookmarks.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "gw/input_file.hpp"
#include "gw/json_input.hpp"
#include "gw/load_error.hpp"
#include "gw/output_file.hpp"
#include "gw/settings/settings_io.hpp"

namespace gw::debug {

using nlohmann::json;

std::string bookmarks_path_for(const std::string& scene_path) {
  const std::string suffix = ".gwscene.json";
  std::string base = scene_path;
  if (base.size() > suffix.size() &&
      base.compare(base.size() - suffix.size(), suffix.size(), suffix) == 0) {
    base.resize(base.size() - suffix.size());
  }
  return base + ".bookmarks.json";
}

namespace {

// o[key] as T, or an error naming the key (a float where an integer belongs, 1e308 for a float).
template <typename T>
T number_at(const json& o, const char* key) {
  const json& v = o.at(key);
  if (const auto n = json_number_as<T>(v)) return *n;
  throw std::invalid_argument(std::string(key) + ": expected " +
                              (std::is_integral_v<T> ? "an integer" : "a number") +
                              " that fits, found " + v.dump());
}

}  // namespace

std::vector<Bookmark> parse_bookmarks(std::string_view text, const std::string& path) {
  std::vector<Bookmark> marks;
  const json j = parse_json_input(text, path);
  if (!j.is_object() || !j.contains("bookmarks") || !j["bookmarks"].is_array()) {
    throw LoadError(path, "bookmarks", "expected an array");
  }
  // A version or a field this gwdebug does not know is refused, so that adding a bookmark never
  // rewrites the file without what it does not understand.
  if (j.contains("version")) {
    const auto v = json_number_as<int>(j["version"]);
    if (!v || *v < 1 || *v > kBookmarksVersion)
      throw LoadError(path, "version",
                      "expected 1 to " + std::to_string(kBookmarksVersion) + ", found " +
                          printable(j["version"].dump(), 40) + " (a newer gwdebug's file?)");
  }
  for (const auto& [key, value] : j.items()) {
    if (key != "version" && key != "bookmarks")
      throw LoadError(path, printable(key, 40), "unknown field");
  }
  if (j["bookmarks"].size() > kMaxBookmarks)
    throw LoadError(path, "bookmarks",
                    "expected at most " + std::to_string(kMaxBookmarks) + " bookmarks, found " +
                        std::to_string(j["bookmarks"].size()));
  for (std::size_t i = 0; i < j["bookmarks"].size(); ++i) {
    const json& b = j["bookmarks"][i];
    const std::string field = "bookmarks[" + std::to_string(i) + "]";
    if (b.is_object()) {
      for (const auto& [key, value] : b.items()) {
        if (key != "frame" && key != "flow_t" && key != "note" && key != "parameters")
          throw LoadError(path, field + "." + printable(key, 40), "unknown field");
      }
    }
    try {
      Bookmark m;
      m.frame = number_at<std::size_t>(b, "frame");
      m.flow_t = number_at<float>(b, "flow_t");
      m.note = b.at("note").get<std::string>();
      // Fields a bookmark of an older version lacks keep their defaults.
      m.settings = settings::from_json(b.at("parameters"), model::InferenceSettings{});
      if (!(m.flow_t >= 0.0f && m.flow_t <= 1.0f))
        throw std::invalid_argument("flow_t not in [0, 1]");
      marks.push_back(std::move(m));
    } catch (const std::exception& e) {
      throw LoadError(path, field, e.what());
    }
  }
  return marks;
}

void save_bookmarks(const std::string& path, const std::vector<Bookmark>& marks) {
  if (marks.size() > kMaxBookmarks)
    throw std::runtime_error(path + ": at most " + std::to_string(kMaxBookmarks) + " bookmarks");
  json list = json::array();
  for (const Bookmark& m : marks) {
    list.push_back({{"frame", m.frame},
                    {"flow_t", m.flow_t},
                    {"note", m.note},
                    {"parameters", settings::to_json(m.settings)}});
  }
  write_file_atomically(path, json{{"version", kBookmarksVersion}, {"bookmarks", list}}.dump(
                                  2, ' ', false, json::error_handler_t::replace) +
                                  "\n");
}

std::string save_bookmarks_keeping_unreadable(const std::string& path,
                                              const std::vector<Bookmark>& marks) {
  std::error_code ec;
  const std::string kept =
      std::filesystem::exists(std::filesystem::symlink_status(path, ec)) ? move_aside(path) : "";
  save_bookmarks(path, marks);
  return kept;
}

std::vector<Bookmark> load_bookmarks(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(std::filesystem::symlink_status(path, ec))) return {};
  return reading_file(path, [&] {
    return parse_bookmarks(FileBytes::read(path, kMaxBookmarksFileBytes)->text(), path);
  });
}

}  // namespace gw::debug
