// Mutates and truncates a valid scene many times; every outcome must be a clean load or a
// LoadError (never another exception, a crash or a hang). Run under ASan/UBSan in CI.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>

#include "../support/test_support.hpp"
#include "gw/scene_io.hpp"

namespace gw {

namespace {

using json = nlohmann::json;

void collect_pointers(const json& j, const json::json_pointer& at,
                      std::vector<json::json_pointer>& out) {
  out.push_back(at);
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) collect_pointers(*it, at / it.key(), out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) collect_pointers(j[i], at / i, out);
  }
}

json random_value(std::mt19937& rng) {
  switch (rng() % 10) {
    case 0:
      return nullptr;
    case 1:
      return "x";
    case 2:
      return -1;
    case 3:
      return 1e308;
    case 4:
      return json::array();
    case 5:
      return json::object();
    case 6:
      return 0.5;
    case 7:
      return true;
    case 8:
      return 18446744073709551615ull;
    default:
      return json::array({1, 2, 3});
  }
}

enum class Outcome { Loaded, Rejected };

Outcome try_parse(const std::string& text) {
  try {
    parse_scene_json(text, "fuzz.gwscene.json");
    return Outcome::Loaded;
  } catch (const LoadError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    return Outcome::Rejected;
  }
}

}  // namespace

TEST(SceneFuzz, StructuralMutationsLoadOrFailCleanly) {
  const json base = json::parse(scene_to_json(test::small_scene(), ""));
  std::vector<json::json_pointer> pointers;
  collect_pointers(base, json::json_pointer(), pointers);
  std::mt19937 rng(1234);
  int rejected = 0;
  for (int i = 0; i < 3000; ++i) {
    json j = base;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      const auto& p = pointers[rng() % pointers.size()];
      if (!j.contains(p)) continue;
      if (p.empty()) {
        j = random_value(rng);
      } else if (rng() % 4 == 0) {
        json& parent = j[p.parent_pointer()];
        if (parent.is_object())
          parent.erase(p.back());
        else if (parent.is_array() && !parent.empty())
          parent.erase(parent.begin() +
                       static_cast<long>(std::stoul(p.back())) % static_cast<long>(parent.size()));
      } else {
        j[p] = random_value(rng);
      }
    }
    if (try_parse(j.dump()) == Outcome::Rejected) ++rejected;
  }
  EXPECT_GT(rejected, 2000);  // almost every edit breaks the scene; all were reported cleanly
}

TEST(SceneFuzz, ByteMutationsAndTruncationsLoadOrFailCleanly) {
  const std::string base = scene_to_json(test::small_scene(), "");
  std::mt19937 rng(99);
  for (int i = 0; i < 3000; ++i) {
    std::string text = base;
    switch (rng() % 4) {
      case 0:
        text.resize(rng() % text.size());
        break;
      case 1:
        text[rng() % text.size()] = static_cast<char>(rng() % 256);
        break;
      case 2:
        text.insert(rng() % text.size(), 1, "{}[],:\"0-e."[rng() % 11]);
        break;
      default:
        text.erase(rng() % text.size(), 1 + rng() % 8);
        break;
    }
    try_parse(text);
  }
}

TEST(SceneFuzz, TensorFileMutationsLoadOrFailCleanly) {
  test::TempDir dir;
  const Scene s = test::small_scene();
  SafeTensorsWriter w;
  w.add("frames.0.instance_features", DType::F32, {2, 4}, std::vector<float>(8, 1.0f));
  w.add("frames.1.motion_queries", DType::F16, {2, 3, 4}, std::vector<float>(24, 2.0f));
  w.add("frames.1.recorded.plan", DType::BF16, {2, 3, 2}, std::vector<float>(12, 3.0f));
  save_scene(s, dir.file("f.gwscene.json"), &w);
  const std::string base = test::read_file(dir.file("f.gwscene.safetensors"));
  std::mt19937 rng(7);
  int loaded = 0;
  for (int i = 0; i < 2000; ++i) {
    std::string bytes = base;
    switch (rng() % 3) {
      case 0:
        bytes.resize(rng() % bytes.size());
        break;
      case 1:
        for (int k = 0; k < 1 + static_cast<int>(rng() % 4); ++k)
          bytes[rng() % bytes.size()] = static_cast<char>(rng() % 256);
        break;
      default: {
        // Rewrite a digit in the header: shapes and offsets change.
        std::uint64_t n = 0;
        for (int b = 7; b >= 0; --b) n = (n << 8) | static_cast<unsigned char>(bytes[b]);
        const std::size_t at = 8 + rng() % n;
        if (bytes[at] >= '0' && bytes[at] <= '9') bytes[at] = static_cast<char>('0' + rng() % 10);
      }
    }
    test::write_file(dir.file("f.gwscene.safetensors"), bytes);
    try {
      load_scene(dir.file("f.gwscene.json"));
      ++loaded;
    } catch (const LoadError&) {
    }
  }
  EXPECT_GT(loaded, 0);  // some mutations only touch data bytes and still load
}

}  // namespace gw
