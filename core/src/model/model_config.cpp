#include "gw/model/model_config.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <type_traits>

#include "gw/json_input.hpp"
#include "gw/load_error.hpp"
#include "gw/settings/settings_io.hpp"

namespace gw::model {

namespace {

using schema::ConfigField;
using schema::FieldType;

// "2.5", "\"ten\"", "an array": what a field holds, for messages.
std::string found(const nlohmann::json& x) {
  if (x.is_primitive()) return printable(x.dump(), 40);
  return std::string("an ") + x.type_name();
}

std::string number_text(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// Reads the fields of a config object as the schema declares them, and knows which it read, so
// that a schema field the C++ side forgets is a programming error, not a silent default.
class ConfigReader {
 public:
  ConfigReader(const nlohmann::json& j, const std::string& file) : j_(j), file_(file) {
    for (const auto& [key, value] : j_.items()) {
      if (!spec(key) && !weights_setting(key)) {
        std::string known;
        for (const ConfigField& f : schema::kConfigFields)
          known += (known.empty() ? "" : ", ") + std::string(f.name);
        for (const settings::SettingInfo& s : settings::kSettings) {
          if (s.from_weights) known += ", " + std::string(s.name);
        }
        fail(key, "unknown field (a weight file of another version?); known: " + known);
      }
    }
  }

  // A setting whose default the file carries (settings::SettingInfo::from_weights); required.
  template <typename T>
  T setting(const settings::SettingInfo& info) {
    const std::string name(info.name);
    if (!j_.contains(name)) fail(name, "missing");
    const nlohmann::json& x = j_[name];
    if constexpr (std::is_same_v<T, bool>) {
      if (!x.is_boolean()) fail(name, "expected true or false, found " + found(x));
      return x.get<bool>();
    } else if constexpr (std::is_integral_v<T>) {
      if (!x.is_number_integer()) fail(name, "expected an integer, found " + found(x));
      const auto v = x.get<std::int64_t>();
      if (v < info.min || v > info.max) {
        fail(name, "expected an integer in [" + number_text(info.min) + ", " +
                       number_text(info.max) + "], found " + std::to_string(v));
      }
      return static_cast<T>(v);
    } else if constexpr (std::is_floating_point_v<T>) {
      if (!x.is_number()) fail(name, "expected a number, found " + found(x));
      const double v = x.get<double>();
      if (!(v >= info.min && v <= info.max)) {
        fail(name, "expected a number in [" + number_text(info.min) + ", " + number_text(info.max) +
                       "], found " + number_text(v));
      }
      return static_cast<T>(v);
    } else {
      std::string expected = "expected one of ";
      for (std::size_t i = 0; i < info.values.size(); ++i) {
        if (i > 0) expected += '|';
        expected += info.values[i];
      }
      if (!x.is_string()) fail(name, expected + ", found " + found(x));
      const std::string v = x.get<std::string>();
      for (std::size_t i = 0; i < info.values.size(); ++i) {
        if (info.values[i] == v) return static_cast<T>(i);
      }
      fail(name, expected + ", found " + v);
    }
  }

  int integer(std::string_view name) {
    const ConfigField& f = field(name, FieldType::Int);
    if (!present(f)) return static_cast<int>(f.default_number);
    const nlohmann::json& x = j_[std::string(name)];
    if (!x.is_number_integer()) fail(name, "expected an integer, found " + found(x));
    const auto v = x.get<std::int64_t>();
    if (v < f.min || v > f.max) {
      fail(name, "expected an integer in [" + number_text(f.min) + ", " + number_text(f.max) +
                     "], found " + std::to_string(v));
    }
    return static_cast<int>(v);
  }

  float number(std::string_view name) {
    const ConfigField& f = field(name, FieldType::Float);
    if (!present(f)) return static_cast<float>(f.default_number);
    const nlohmann::json& x = j_[std::string(name)];
    if (!x.is_number()) fail(name, "expected a number, found " + found(x));
    const double v = x.get<double>();
    if (!(v >= f.min && v <= f.max)) {
      fail(name, "expected a number in [" + number_text(f.min) + ", " + number_text(f.max) +
                     "], found " + number_text(v));
    }
    return static_cast<float>(v);
  }

  bool flag(std::string_view name) {
    const ConfigField& f = field(name, FieldType::Bool);
    if (!present(f)) return f.default_number != 0;
    const nlohmann::json& x = j_[std::string(name)];
    if (!x.is_boolean()) fail(name, "expected true or false, found " + found(x));
    return x.get<bool>();
  }

  // Every schema field has been read.
  void check_all_read() const {
    for (const ConfigField& f : schema::kConfigFields) {
      if (!read_.count(f.name)) {
        throw std::logic_error("parse_model_config does not read schema field " +
                               std::string(f.name));
      }
    }
  }

 private:
  static const settings::SettingInfo* weights_setting(std::string_view name) {
    const settings::SettingInfo* s = settings::find(name);
    return s && s->from_weights ? s : nullptr;
  }
  static const ConfigField* spec(std::string_view name) {
    const auto it = std::find_if(schema::kConfigFields.begin(), schema::kConfigFields.end(),
                                 [&](const ConfigField& f) { return f.name == name; });
    return it == schema::kConfigFields.end() ? nullptr : &*it;
  }
  const ConfigField& field(std::string_view name, FieldType type) {
    const ConfigField* f = spec(name);
    if (!f || f->type != type) {
      throw std::logic_error("schema has no field " + std::string(name) + " of this type");
    }
    read_.insert(f->name);
    return *f;
  }
  bool present(const ConfigField& f) const {
    if (j_.contains(std::string(f.name))) return true;
    if (f.required) fail(f.name, "missing");
    return false;
  }
  [[noreturn]] void fail(std::string_view name, const std::string& what) const {
    throw LoadError(file_, "__metadata__.config." + std::string(name), what);
  }

  const nlohmann::json& j_;
  const std::string& file_;
  std::set<std::string_view> read_;
};

}  // namespace

ModelConfig parse_model_config(const std::string& text, const std::string& file) {
  const nlohmann::json j = parse_json_input(text, file, "__metadata__.config");
  if (!j.is_object()) throw LoadError(file, "__metadata__.config", "expected a JSON object");
  ConfigReader r(j, file);
  ModelConfig c;
  c.arch.C = r.integer("C");
  c.arch.heads = r.integer("heads");
  if (c.arch.C % c.arch.heads != 0 || c.arch.C % 2 != 0) {
    throw LoadError(file, "__metadata__.config.heads", "C must be even and divisible by heads");
  }
  c.arch.M = r.integer("M");
  c.arch.M_ego = r.integer("M_ego");
  c.arch.T = r.integer("T");
  c.arch.L = r.integer("L");
  c.arch.map_points = r.integer("map_points");
  c.arch.ecig = r.flag("ecig");
  c.arch.wscp = r.flag("wscp");
  c.arch.velocity_prior = r.flag("velocity_prior");
  c.arch.step_seconds = r.number("step_seconds");
  c.arch.plan_anchors = r.flag("plan_anchors");
  c.arch.plan_attends_motion = r.flag("plan_attends_motion");
  c.arch.map_signals = r.flag("map_signals");
  c.arch.plan_score_head = r.flag("plan_score_head");
  settings::for_each_setting([&](auto field) {
    using T = std::remove_cvref_t<decltype(c.defaults.*field.member)>;
    if constexpr (!std::is_same_v<T, std::set<std::int64_t>>) {
      if (field.info.from_weights) c.defaults.*field.member = r.setting<T>(field.info);
    }
  });
  r.check_all_read();
  if (auto p = c.defaults.problem(); !p.empty()) throw LoadError(file, "__metadata__.config", p);
  return c;
}

}  // namespace gw::model
