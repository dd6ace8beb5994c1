#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../support/test_support.hpp"
#include "gw/model/model_config.hpp"
#include "gw/settings/settings_io.hpp"

namespace gw::model {

namespace {

// A config with every schema field at its default, and the settings a weight file carries
// (settings::SettingInfo::from_weights), as the reference writes it.
nlohmann::json schema_defaults() {
  nlohmann::json j = nlohmann::json::object();
  for (const schema::ConfigField& f : schema::kConfigFields) {
    const std::string name(f.name);
    switch (f.type) {
      case schema::FieldType::Int:
        j[name] = static_cast<int>(f.default_number);
        break;
      case schema::FieldType::Float:
        j[name] = f.default_number;
        break;
      case schema::FieldType::Bool:
        j[name] = f.default_number != 0;
        break;
      case schema::FieldType::Enum:
        j[name] = std::string(f.default_text);
        break;
    }
  }
  const nlohmann::json settings = settings::to_json(InferenceSettings{});
  for (const settings::SettingInfo& s : settings::kSettings) {
    if (s.from_weights) j[std::string(s.name)] = settings[std::string(s.name)];
  }
  return j;
}

}  // namespace

TEST(ModelConfig, SchemaDefaultsParseToTheStructDefaults) {
  const ModelConfig c = parse_model_config(schema_defaults().dump(), "w.safetensors");
  const ModelConfig d;
  EXPECT_EQ(c.arch.C, d.arch.C);
  EXPECT_EQ(c.arch.heads, d.arch.heads);
  EXPECT_EQ(c.arch.M, d.arch.M);
  EXPECT_EQ(c.arch.M_ego, d.arch.M_ego);
  EXPECT_EQ(c.arch.T, d.arch.T);
  EXPECT_EQ(c.arch.L, d.arch.L);
  EXPECT_EQ(c.arch.map_points, d.arch.map_points);
  EXPECT_EQ(c.arch.ecig, d.arch.ecig);
  EXPECT_EQ(c.arch.wscp, d.arch.wscp);
  EXPECT_EQ(c.arch.velocity_prior, d.arch.velocity_prior);
  EXPECT_EQ(c.arch.step_seconds, d.arch.step_seconds);
  EXPECT_TRUE(c.defaults == d.defaults);
}

TEST(ModelConfig, UnknownFieldIsRejectedByName) {
  nlohmann::json j = schema_defaults();
  j["dropout"] = 0.1;
  test::expect_load_error([&] { parse_model_config(j.dump(), "w.safetensors"); },
                          "__metadata__.config.dropout", "unknown field");
}

TEST(ModelConfig, EveryFieldIsRangeChecked) {
  const auto reject = [](const char* key, const nlohmann::json& value, const char* message) {
    nlohmann::json j = schema_defaults();
    j[key] = value;
    test::expect_load_error([&] { parse_model_config(j.dump(), "w.safetensors"); },
                            std::string("__metadata__.config.") + key, message);
  };
  reject("K", 0, "expected an integer in [1, 256], found 0");
  reject("T", 2.5, "expected an integer");
  reject("step_seconds", 1e-50, "expected a number in [0.001, 60]");
  reject("tau", "ten", "expected a number");
  reject("ecig", 1, "expected true or false");
  reject("solver", "rk4", "expected one of euler|heun, found rk4");
}

TEST(ModelConfig, OptionalFieldsDefaultAndRequiredOnesAreNamed) {
  nlohmann::json j = schema_defaults();
  j.erase("velocity_prior");
  j.erase("step_seconds");
  const ModelConfig c = parse_model_config(j.dump(), "w.safetensors");
  EXPECT_FALSE(c.arch.velocity_prior);
  EXPECT_FLOAT_EQ(c.arch.step_seconds, 0.5f);
  j.erase("K");
  test::expect_load_error([&] { parse_model_config(j.dump(), "w.safetensors"); },
                          "__metadata__.config.K", "missing");
}

}  // namespace gw::model
