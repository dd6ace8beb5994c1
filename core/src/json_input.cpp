#include "gw/json_input.hpp"

#include <set>
#include <vector>

#include "gw/load_error.hpp"

namespace gw {

namespace {

// The parser's callback: keeps the path to the value being read (for messages), the keys seen in
// each open object, and refuses too deep a document before it is built.
template <class Json>
class InputChecks {
 public:
  InputChecks(const std::string& file, const std::string& field) : file_(file), field_(field) {}

  bool operator()(int depth, nlohmann::json::parse_event_t event, Json& parsed) {
    using E = nlohmann::json::parse_event_t;
    switch (event) {
      case E::object_start:
      case E::array_start:
        if (depth >= kMaxJsonDepth) {
          throw LoadError(file_, path(),
                          "nested deeper than " + std::to_string(kMaxJsonDepth) +
                              " levels (the limit for any JSON input)");
        }
        open_.push_back({event == E::object_start, {}, "", 0});
        break;
      case E::object_end:
      case E::array_end:
        open_.pop_back();
        count_element();
        break;
      case E::key: {
        Level& l = open_.back();
        l.key = parsed.template get<std::string>();
        if (!l.keys.insert(l.key).second) {
          throw LoadError(file_, path(true), "key '" + l.key + "' appears twice");
        }
        break;
      }
      case E::value:
        count_element();
        break;
    }
    return true;
  }

 private:
  struct Level {
    bool object;
    std::set<std::string> keys;
    std::string key;    // objects: the member being read
    std::size_t index;  // arrays: the element being read
  };

  void count_element() {
    if (!open_.empty() && !open_.back().object) ++open_.back().index;
  }
  // Where the parser is, as "frames[3].agents[0].id"; without the key being read in the
  // innermost object when `holder` (the object holding a duplicate key).
  std::string path(bool holder = false) const {
    std::string p = field_;
    for (std::size_t i = 0; i < open_.size(); ++i) {
      const Level& l = open_[i];
      if (!l.object) {
        p += "[" + std::to_string(l.index) + "]";
      } else if (!l.key.empty() && !(holder && i + 1 == open_.size())) {
        p += (p.empty() ? "" : ".") + l.key;
      }
    }
    constexpr std::size_t kShown = 160;  // a path 256 levels deep would fill the terminal
    if (p.size() > kShown) p = p.substr(0, kShown - 40) + "..." + p.substr(p.size() - 37);
    return p;
  }

  const std::string& file_;
  const std::string& field_;
  std::vector<Level> open_;
};

template <class Json>
Json parse_with_checks(std::string_view text, const std::string& file, const std::string& field) {
  InputChecks<Json> checks(file, field);
  try {
    return Json::parse(text.begin(), text.end(), std::ref(checks));
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for e.g. 1e999
    throw LoadError(file, field, std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace

nlohmann::json parse_json_input(std::string_view text, const std::string& file,
                                const std::string& field) {
  return parse_with_checks<nlohmann::json>(text, file, field);
}

nlohmann::ordered_json parse_ordered_json_input(std::string_view text, const std::string& file,
                                                const std::string& field) {
  return parse_with_checks<nlohmann::ordered_json>(text, file, field);
}

}  // namespace gw
