#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "gw/model/model_config.hpp"

namespace gw::debug {

inline constexpr int kBookmarksVersion = 1;
// A file may hold this many; the panel adds no more.
inline constexpr std::size_t kMaxBookmarks = 10000;
// 10000 bookmarks with long notes; a larger file is refused before it is read.
inline constexpr std::size_t kMaxBookmarksFileBytes = 16u << 20;

// A moment worth coming back to: frame, parameters, flow time and a note.
struct Bookmark {
  std::size_t frame = 0;
  model::InferenceSettings settings;
  float flow_t = 1.0f;
  std::string note;
  bool operator==(const Bookmark&) const = default;
};

// Beside the scene: NAME.gwscene.json -> NAME.bookmarks.json.
std::string bookmarks_path_for(const std::string& scene_path);
// A missing file is an empty list; a malformed one, one of a newer version or with fields this
// version does not know, or with more than kMaxBookmarks, throws LoadError(path, field, ...).
std::vector<Bookmark> load_bookmarks(const std::string& path);
// The bookmarks in a file's text; `path` names it in errors.
std::vector<Bookmark> parse_bookmarks(std::string_view text, const std::string& path);
// Atomic (temporary file renamed into place); throws std::runtime_error naming the file.
void save_bookmarks(const std::string& path, const std::vector<Bookmark>& marks);
// The same over a file that did not load: the user's file is first kept as PATH.corrupt-N, whose
// name is returned ("" when there was no file to keep).
std::string save_bookmarks_keeping_unreadable(const std::string& path,
                                              const std::vector<Bookmark>& marks);

}  // namespace gw::debug
