#include <gtest/gtest.h>

#include <string>

#include "../support/test_support.hpp"
#include "gw/json_input.hpp"
#include "gw/scene_io.hpp"

namespace gw {

namespace {

std::string nested(int levels, const std::string& inner = "1") {
  return std::string(static_cast<std::size_t>(levels), '[') + inner +
         std::string(static_cast<std::size_t>(levels), ']');
}

}  // namespace

TEST(JsonInput, NestingUpToTheLimitParsesDeeperIsOneLineError) {
  EXPECT_NO_THROW(parse_json_input(nested(kMaxJsonDepth), "ok.json"));
  test::expect_load_error([&] { parse_json_input(nested(kMaxJsonDepth + 1), "deep.json"); }, "",
                          "nested deeper than 256 levels");
  // Far deeper than any stack would take when written back: refused, not a crash.
  test::expect_load_error([&] { parse_json_input(nested(200000), "very_deep.json"); }, "",
                          "nested deeper");
}

TEST(JsonInput, DuplicateKeysAreNamedWithTheirObject) {
  test::expect_load_error(
      [&] { parse_json_input(R"({"a": {"b": [{"id": 1, "id": 2}]}})", "dup.json"); }, "a.b[0]",
      "key 'id' appears twice");
  test::expect_load_error([&] { parse_json_input(R"({"x": 1, "x": 1})", "dup.json"); }, "",
                          "key 'x' appears twice");
  // The same key in sibling objects is fine.
  EXPECT_NO_THROW(parse_json_input(R"([{"id": 1}, {"id": 2}])", "ok.json"));
}

TEST(JsonInput, MalformedTextNamesTheFieldGiven) {
  test::expect_load_error([&] { parse_json_input("{nope", "w.safetensors", "header"); }, "header",
                          "not valid JSON");
}

TEST(JsonInput, DeepProvenanceInASceneIsRefusedOnLoad) {
  const test::TempDir dir;
  Scene s = test::small_scene();
  save_scene(s, dir.file("ok.gwscene.json"));
  std::string text = test::read_file(dir.file("ok.gwscene.json"));
  const std::string key = "\"period\"";
  text.insert(text.find(key), "\"provenance\": {\"deep\": " + nested(90000) + "},\n  ");
  test::write_file(dir.file("deep.gwscene.json"), text);
  test::expect_load_error([&] { load_scene(dir.file("deep.gwscene.json")); }, "provenance.deep",
                          "nested deeper than 256 levels");
}

}  // namespace gw
