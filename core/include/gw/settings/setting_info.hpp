#pragma once

#include <span>
#include <string_view>

namespace gw::model {
struct InferenceSettings;
}  // namespace gw::model

// What the settings table (python/gwscene/settings_schema.json, compiled into
// gw/settings/settings_schema.hpp) says of one setting. Every format a setting travels in is driven
// from these rows (settings_io.hpp), so a new setting needs no code in any of them.
namespace gw::settings {

enum class Type { Int, Float, Bool, Enum, Ids };

// The plan sources that use a setting (a planner: when its handshake accepts it).
enum Source : unsigned { kModel = 1u, kPlanner = 2u };

// Its row in the Parameters panel (has_ui false: drawn by the panel's own code, or not at all).
struct UiRow {
  bool has_ui = false;
  std::string_view section, label;
  double min = 0, max = 0;                   // the slider's range (numbers), inside the valid one
  std::string_view format;                   // printf format of a float slider
  double step = 0;                           // a float slider's value is rounded to this (0: not)
  std::span<const std::string_view> labels;  // an enum's combo entries, one per value
  std::string_view enabled_if_field, enabled_if_value;  // drawn disabled unless FIELD=VALUE
};

struct SettingInfo {
  std::string_view name;  // the key in every format
  Type type;
  double min = 0, max = 0;  // valid range (numbers)
  std::string_view unit;
  std::span<const std::string_view> values;  // enum values; a bool's words for false and true
  bool from_weights = false;                 // a weight file's config carries the default
  std::string_view cli;                      // "--radius"
  std::string_view grid;                     // the --grid key ("" when not sweepable)
  std::string_view accept;                   // the handshake's name for it
  unsigned sources = 0;                      // Source bits
  std::string_view doc;
  std::string_view change_label;           // "min score": how undo names a number's change
  std::string_view change_off, change_on;  // a bool's words for the undo history
  UiRow ui;
};

// One setting and its member in InferenceSettings: for_each_setting hands these out.
template <typename T>
struct Field {
  const SettingInfo& info;
  T model::InferenceSettings::*member;
};

}  // namespace gw::settings
