#include "inference_options.hpp"

#include <CLI/CLI.hpp>
#include <type_traits>
#include <vector>

#include "gw/settings/settings_io.hpp"
#include "usage_error.hpp"

namespace gw::app {

void InferenceOptions::add_to(CLI::App& cmd) {
  settings::for_each_setting([&](auto field) {
    using T = std::remove_cvref_t<decltype(values_.*field.member)>;
    const settings::SettingInfo& info = field.info;
    if (info.cli.empty()) return;
    const std::string flag(info.cli), doc(info.doc), name(info.name);
    auto& value = values_.*field.member;
    if constexpr (std::is_same_v<T, bool>) {
      cmd.add_flag_callback(
          flag,
          [this, name, &value] {
            value = true;
            given_.insert(name);
          },
          doc);
    } else if constexpr (std::is_arithmetic_v<T>) {
      cmd.add_option_function<T>(
             flag,
             [this, name, &value](const T& v) {
               value = v;
               given_.insert(name);
             },
             doc)
          ->check(CLI::Range(static_cast<T>(info.min), static_cast<T>(info.max)));
    } else if constexpr (std::is_enum_v<T>) {
      const std::vector<std::string> values(info.values.begin(), info.values.end());
      std::string choices;
      for (const std::string& v : values) choices += (choices.empty() ? "" : " | ") + v;
      cmd.add_option_function<std::string>(
             flag,
             [this, name, &info](const std::string& v) {
               settings::set_from_text(values_, info, v);
               given_.insert(name);
             },
             choices + ": " + doc)
          ->check(CLI::IsMember(values));
    } else {
      cmd.add_option_function<std::vector<std::int64_t>>(
             flag,
             [this, name, &value](const std::vector<std::int64_t>& ids) {
               value.insert(ids.begin(), ids.end());
               given_.insert(name);
             },
             doc)
          ->delimiter(',');
    }
  });
}

model::InferenceSettings InferenceOptions::resolve(const model::InferenceSettings& defaults) const {
  model::InferenceSettings s = defaults;
  settings::for_each_setting([&](auto field) {
    if (!given_.count(std::string(field.info.name))) return;
    using T = std::remove_cvref_t<decltype(s.*field.member)>;
    if constexpr (std::is_same_v<T, std::set<std::int64_t>>) {
      (s.*field.member).insert((values_.*field.member).begin(), (values_.*field.member).end());
    } else {
      s.*field.member = values_.*field.member;
    }
  });
  if (auto p = s.problem(); !p.empty()) throw UsageError(p);
  return s;
}

}  // namespace gw::app
