#pragma once

#include <nlohmann/json_fwd.hpp>
#include <set>
#include <string>
#include <string_view>

#include "gw/settings/settings_schema.hpp"  // generated from python/gwscene/settings_schema.json

// Every format a setting travels in, driven from the settings table (kSettings): a setting the
// table declares is read and written by all of them, with no code of its own.
namespace gw::settings {

// The row named `name` (its key in every format), or null.
const SettingInfo* find(std::string_view name);
// The row whose --grid key is `key`, or null.
const SettingInfo* find_grid_key(std::string_view key);

// One setting's value as text: a number's shortest exact form ("7.25"), an enum's value, a bool's
// word (values[0] or [1]: "ignore"), ids comma-separated ("4,21").
std::string value_text(const model::InferenceSettings& s, const SettingInfo& info);
// Sets one setting from that text (a bool also takes true/false/1/0); throws
// std::invalid_argument naming the setting ("K: 'x' is not an integer", "solver: expected euler or
// heun, found 'rk4'"). The range is checked by problem(), not here.
void set_from_text(model::InferenceSettings& s, const SettingInfo& info, std::string_view text);

// The settings as a JSON object keyed by name (every field; ids as an array).
nlohmann::json to_json(const model::InferenceSettings& s);
// `base` with the fields `o` has (unknown keys are ignored, missing ones keep base). Throws
// std::invalid_argument naming the field ("K: expected an integer that fits, found 1e+308") or the
// range problem.
model::InferenceSettings from_json(const nlohmann::json& o, const model::InferenceSettings& base);

// The same for state a program keeps for itself (the window's state.json): a field whose value is
// not valid (its type, its range) keeps base's value instead of failing the whole object.
model::InferenceSettings from_json_lenient(const nlohmann::json& o,
                                           const model::InferenceSettings& base);

// The settings text of per-frame CSVs, run.json, kept sweeps and status lines: compact JSON with
// every field, floats exact ({"strategy":"radius","tau":7.25,...,"excluded":[4,21]}).
std::string settings_text(const model::InferenceSettings& s);
// Reads settings_text(), or the older "K=8 tau=10.0 S=2 solver=euler strategy=radius graph=star
// [ignore_static] [min_score=0.30]" (fields it lacks keep `base`). Throws std::invalid_argument.
model::InferenceSettings parse_settings_text(std::string_view text,
                                             const model::InferenceSettings& base);

// The settings in words for messages and status lines, exact and complete: "strategy=radius tau=10
// K=8 graph=star static=keep min_score=0 S=2 solver=euler" (grid keys; ids only when any:
// "excluded=4,21").
std::string settings_words(const model::InferenceSettings& s);

// The protocol's metadata value of one setting (docs/planner-protocol.md): numbers in %.9g, a bool
// as 1 or 0, ids comma-separated.
std::string protocol_text(const model::InferenceSettings& s, const SettingInfo& info);
// The names a planner's handshake may list (each setting's `accept`, and flow_t).
const std::set<std::string>& accept_names();

// The first difference in words, as the undo history names it: "K 8 -> 5", "tau 10 -> 12.5",
// "solver heun", "ignore static classes", "exclude #12", "include #12", "exclusions (3 agents)";
// "" when equal.
std::string describe_change(const model::InferenceSettings& from,
                            const model::InferenceSettings& to);
// Every difference, comma-separated ("K 3 -> 8, tau 12 -> 20").
std::string describe_changes(const model::InferenceSettings& from,
                             const model::InferenceSettings& to);

// A float's shortest text that reads back as the same float ("0.04", "7.25", "10").
std::string shortest(float v);

}  // namespace gw::settings
