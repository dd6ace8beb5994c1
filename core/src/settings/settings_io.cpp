#include "gw/settings/settings_io.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "gw/json_input.hpp"
#include "gw/load_error.hpp"

namespace gw::settings {

namespace {

using model::InferenceSettings;
using Ids = std::set<std::int64_t>;

// Calls f(field) for the one setting `info` is the row of.
template <typename F>
void visit(const SettingInfo& info, F&& f) {
  for_each_setting([&](auto field) {
    if (&field.info == &info) f(field);
  });
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string either(std::span<const std::string_view> values) {
  std::string out;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += i + 1 == values.size() ? " or " : ", ";
    out += values[i];
  }
  return out;
}

[[noreturn]] void bad(const SettingInfo& info, const std::string& what) {
  throw std::invalid_argument(std::string(info.name) + ": " + what);
}

std::string join_ids(const Ids& ids) {
  std::string out;
  for (const std::int64_t id : ids) {
    if (!out.empty()) out += ',';
    out += std::to_string(id);
  }
  return out;
}

template <typename T>
T parse_integer(const SettingInfo& info, std::string_view v) {
  T x{};
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (v.empty() || ec != std::errc() || end != v.data() + v.size())
    bad(info, "'" + printable(v, 40) + "' is not an integer");
  return x;
}

float parse_float(const SettingInfo& info, std::string_view v) {
  const std::string text(v);
  char* end = nullptr;
  const double d = text.empty() ? 0.0 : std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(d) ||
      std::fabs(d) > 3.4e38)
    bad(info, "'" + printable(v, 40) + "' is not a number");
  return static_cast<float>(d);
}

template <typename T>
std::string text_of(const SettingInfo& info, const T& v) {
  if constexpr (std::is_same_v<T, bool>) {
    return std::string(info.values[v ? 1 : 0]);
  } else if constexpr (std::is_same_v<T, float>) {
    return shortest(v);
  } else if constexpr (std::is_integral_v<T>) {
    return std::to_string(v);
  } else if constexpr (std::is_enum_v<T>) {
    return std::string(info.values[static_cast<std::size_t>(v)]);
  } else {
    return join_ids(v);
  }
}

template <typename T>
T value_from_text(const SettingInfo& info, std::string_view v) {
  if constexpr (std::is_same_v<T, bool>) {
    if (v == info.values[0] || v == "false" || v == "0") return false;
    if (v == info.values[1] || v == "true" || v == "1") return true;
    bad(info, "expected " + either(info.values) + ", found '" + printable(v, 40) + "'");
  } else if constexpr (std::is_same_v<T, float>) {
    return parse_float(info, v);
  } else if constexpr (std::is_integral_v<T>) {
    return parse_integer<T>(info, v);
  } else if constexpr (std::is_enum_v<T>) {
    for (std::size_t i = 0; i < info.values.size(); ++i) {
      if (info.values[i] == v) return static_cast<T>(i);
    }
    bad(info, "expected " + either(info.values) + ", found '" + printable(v, 40) + "'");
  } else {
    Ids ids;
    std::size_t begin = 0;
    while (begin < v.size()) {
      std::size_t end = v.find(',', begin);
      if (end == std::string_view::npos) end = v.size();
      ids.insert(parse_integer<std::int64_t>(info, v.substr(begin, end - begin)));
      begin = end + 1;
    }
    return ids;
  }
}

template <typename T>
nlohmann::json json_of(const T& v) {
  if constexpr (std::is_same_v<T, float>) {
    // The double nearest the float's shortest text ("0.35", not 0.3499999940395355): it converts
    // back to the same float.
    return std::strtod(shortest(v).c_str(), nullptr);
  } else if constexpr (std::is_enum_v<T>) {
    return std::string(model::to_string(v));
  } else {
    return v;
  }
}

template <typename T>
T value_from_json(const SettingInfo& info, const nlohmann::json& j) {
  if constexpr (std::is_same_v<T, bool>) {
    if (!j.is_boolean()) bad(info, "expected true or false, found " + printable(j.dump(), 40));
    return j.get<bool>();
  } else if constexpr (std::is_arithmetic_v<T>) {
    if (const auto n = json_number_as<T>(j)) return *n;
    bad(info, std::string("expected ") + (std::is_integral_v<T> ? "an integer" : "a number") +
                  " that fits, found " + printable(j.dump(), 40));
  } else if constexpr (std::is_enum_v<T>) {
    if (!j.is_string())
      bad(info, "expected " + either(info.values) + ", found " + printable(j.dump(), 40));
    return value_from_text<T>(info, j.get<std::string>());
  } else {
    if (!j.is_array())
      bad(info, "expected an array of track ids, found " + printable(j.dump(), 40));
    Ids ids;
    for (const nlohmann::json& id : j) {
      const auto track = json_number_as<std::int64_t>(id);
      if (!track) bad(info, "expected track ids, found " + printable(id.dump(), 40));
      ids.insert(*track);
    }
    return ids;
  }
}

template <typename T>
std::string change_of(const SettingInfo& info, const T& a, const T& b) {
  if constexpr (std::is_same_v<T, bool>) {
    return std::string(b ? info.change_on : info.change_off);
  } else if constexpr (std::is_arithmetic_v<T>) {
    return std::string(info.change_label) + " " + text_of(info, a) + " -> " + text_of(info, b);
  } else if constexpr (std::is_enum_v<T>) {
    return std::string(info.change_label) + " " + text_of(info, b);
  } else {
    // One id in one set and not the other says it best; several become a count.
    std::vector<std::int64_t> added, removed;
    std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(added));
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(removed));
    if (added.size() == 1 && removed.empty()) return "exclude #" + std::to_string(added[0]);
    if (removed.size() == 1 && added.empty()) return "include #" + std::to_string(removed[0]);
    return "exclusions (" + std::to_string(b.size()) + " agents)";
  }
}

// "K=8 tau=10.0 S=2 solver=euler strategy=radius graph=star [ignore_static] [min_score=0.30]",
// the settings text before it was JSON.
InferenceSettings parse_legacy_text(std::string_view text, const InferenceSettings& base) {
  InferenceSettings s = base;
  s.ignore_static = false;
  s.min_score = 0;
  std::istringstream in{std::string(text)};
  std::set<std::string> seen;
  for (std::string term; in >> term;) {
    if (term == "ignore_static") {
      s.ignore_static = true;
      continue;
    }
    const auto eq = term.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("settings: '" + printable(term, 40) + "': expected KEY=VALUE");
    const std::string key = term.substr(0, eq);
    const SettingInfo* info = find_grid_key(key);
    if (!info) throw std::invalid_argument("settings: unknown key '" + printable(key, 40) + "'");
    if (!seen.insert(key).second) throw std::invalid_argument("settings: " + key + " given twice");
    set_from_text(s, *info, std::string_view(term).substr(eq + 1));
  }
  return s;
}

}  // namespace

const SettingInfo* find(std::string_view name) {
  for (const SettingInfo& info : kSettings) {
    if (info.name == name) return &info;
  }
  return nullptr;
}

const SettingInfo* find_grid_key(std::string_view key) {
  for (const SettingInfo& info : kSettings) {
    if (!info.grid.empty() && info.grid == key) return &info;
  }
  return nullptr;
}

std::string shortest(float v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

std::string value_text(const InferenceSettings& s, const SettingInfo& info) {
  std::string out;
  visit(info, [&](auto field) { out = text_of(info, s.*field.member); });
  return out;
}

void set_from_text(InferenceSettings& s, const SettingInfo& info, std::string_view text) {
  visit(info, [&](auto field) {
    using T = std::remove_cvref_t<decltype(s.*field.member)>;
    s.*field.member = value_from_text<T>(info, text);
  });
}

nlohmann::json to_json(const InferenceSettings& s) {
  nlohmann::json o = nlohmann::json::object();
  for_each_setting([&](auto field) { o[std::string(field.info.name)] = json_of(s.*field.member); });
  return o;
}

InferenceSettings from_json(const nlohmann::json& o, const InferenceSettings& base) {
  if (!o.is_object()) throw std::invalid_argument("expected an object of settings");
  InferenceSettings s = base;
  for_each_setting([&](auto field) {
    using T = std::remove_cvref_t<decltype(s.*field.member)>;
    const auto it = o.find(std::string(field.info.name));
    if (it != o.end()) s.*field.member = value_from_json<T>(field.info, *it);
  });
  if (const std::string p = s.problem(); !p.empty()) throw std::invalid_argument(p);
  return s;
}

InferenceSettings from_json_lenient(const nlohmann::json& o, const InferenceSettings& base) {
  InferenceSettings s = base;
  if (!o.is_object()) return s;
  for_each_setting([&](auto field) {
    using T = std::remove_cvref_t<decltype(s.*field.member)>;
    const auto it = o.find(std::string(field.info.name));
    if (it == o.end()) return;
    InferenceSettings candidate = s;
    try {
      candidate.*field.member = value_from_json<T>(field.info, *it);
    } catch (const std::invalid_argument&) {
      return;
    }
    if (candidate.problem().empty()) s = std::move(candidate);
  });
  return s;
}

std::string settings_text(const InferenceSettings& s) {
  return to_json(s).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

InferenceSettings parse_settings_text(std::string_view text, const InferenceSettings& base) {
  const auto first = text.find_first_not_of(" \t");
  InferenceSettings s;
  if (first != std::string_view::npos && text[first] == '{') {
    nlohmann::json j;
    try {
      j = parse_json_input(text, "settings");
    } catch (const std::exception&) {
      throw std::invalid_argument("settings: not valid JSON");
    }
    try {
      return from_json(j, base);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("settings: ") + e.what());
    }
  }
  s = parse_legacy_text(text, base);
  if (const std::string p = s.problem(); !p.empty()) throw std::invalid_argument("settings: " + p);
  return s;
}

std::string settings_words(const InferenceSettings& s) {
  std::string out;
  for_each_setting([&](auto field) {
    using T = std::remove_cvref_t<decltype(s.*field.member)>;
    if constexpr (std::is_same_v<T, Ids>) {
      if ((s.*field.member).empty()) return;
    }
    const std::string_view key = field.info.grid.empty() ? field.info.name : field.info.grid;
    if (!out.empty()) out += ' ';
    out.append(key.data(), key.size());
    out += '=';
    out += text_of(field.info, s.*field.member);
  });
  return out;
}

std::string protocol_text(const InferenceSettings& s, const SettingInfo& info) {
  std::string out;
  visit(info, [&](auto field) {
    using T = std::remove_cvref_t<decltype(s.*field.member)>;
    const T& v = s.*field.member;
    if constexpr (std::is_same_v<T, bool>) {
      out = v ? "1" : "0";
    } else if constexpr (std::is_same_v<T, float>) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
      out = buf;
    } else {
      out = text_of(info, v);
    }
  });
  return out;
}

const std::set<std::string>& accept_names() {
  static const std::set<std::string> names = [] {
    std::set<std::string> n{"flow_t"};
    for (const SettingInfo& info : kSettings) n.insert(std::string(info.accept));
    return n;
  }();
  return names;
}

std::string describe_change(const InferenceSettings& a, const InferenceSettings& b) {
  std::string out;
  for_each_setting([&](auto field) {
    if (out.empty() && !(a.*field.member == b.*field.member))
      out = change_of(field.info, a.*field.member, b.*field.member);
  });
  return out;
}

std::string describe_changes(const InferenceSettings& a, const InferenceSettings& b) {
  std::string out;
  for_each_setting([&](auto field) {
    if (!(a.*field.member == b.*field.member))
      out += (out.empty() ? "" : ", ") + change_of(field.info, a.*field.member, b.*field.member);
  });
  return out;
}

}  // namespace gw::settings

namespace gw::model {

std::string InferenceSettings::problem() const {
  std::string out;
  settings::for_each_setting([&](auto field) {
    using T = std::remove_cvref_t<decltype(this->*field.member)>;
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
      const double v = static_cast<double>(this->*field.member);
      if (out.empty() && !(v >= field.info.min && v <= field.info.max)) {
        out = std::string(field.info.change_label) + " must be in [" +
              settings::number_text(field.info.min) + ", " + settings::number_text(field.info.max) +
              "]";
        if (!field.info.unit.empty()) out += " " + std::string(field.info.unit);
      }
    } else if constexpr (std::is_enum_v<T>) {
      if (out.empty() && static_cast<std::size_t>(this->*field.member) >= field.info.values.size())
        out =
            std::string(field.info.name) + " is not one of " + settings::either(field.info.values);
    }
  });
  return out;
}

}  // namespace gw::model
