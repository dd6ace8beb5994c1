#include <gtest/gtest.h>

#include "../support/test_support.hpp"
#include "gw/scene_io.hpp"

namespace gw {

TEST(SceneIo, SaveLoadRoundTripKeepsEveryField) {
  test::TempDir dir;
  const Scene s = test::small_scene();
  save_scene(s, dir.file("small.gwscene.json"));
  const Scene back = load_scene(dir.file("small.gwscene.json"));
  EXPECT_TRUE(back.same_content(s));
  EXPECT_EQ(back.frames[0].agents[1].score, 0.8);
  EXPECT_FALSE(back.frames[0].agents[0].score.has_value());
  EXPECT_EQ(back.tensors, nullptr);
  EXPECT_EQ(back.json_path, dir.file("small.gwscene.json"));
}

TEST(SceneIo, JsonTextIsDeterministicAndStableUnderReload) {
  test::TempDir dir;
  const Scene s = test::small_scene();
  const std::string a = scene_to_json(s, "");
  EXPECT_EQ(a, scene_to_json(s, ""));
  save_scene(s, dir.file("x.gwscene.json"));
  const Scene back = load_scene(dir.file("x.gwscene.json"));
  EXPECT_EQ(scene_to_json(back, ""), a);
  EXPECT_EQ(test::read_file(dir.file("x.gwscene.json")), a);
}

TEST(SceneIo, TensorsAreSavedBesideTheSceneAndMemoryMapped) {
  test::TempDir dir;
  const Scene s = test::small_scene();
  SafeTensorsWriter w;
  for (std::size_t f = 0; f < s.frames.size(); ++f) {
    std::vector<float> feat(2 * 4);
    for (std::size_t i = 0; i < feat.size(); ++i) feat[i] = static_cast<float>(f * 100 + i);
    w.add(frame_tensor_name(f, tensor_names::kInstanceFeatures), DType::F32, {2, 4}, feat);
    w.add(frame_tensor_name(f, tensor_names::kMotionQueries), DType::F16, {2, 3, 4},
          std::vector<float>(24, 0.5f));
    w.add(frame_tensor_name(f, tensor_names::kRecordedAlpha), DType::BF16, {2, 3},
          std::vector<float>(6, 0.25f));
  }
  save_scene(s, dir.file("t.gwscene.json"), &w);
  const Scene back = load_scene(dir.file("t.gwscene.json"));
  ASSERT_NE(back.tensors, nullptr);
  const TensorView* feat = back.frame_tensor(1, tensor_names::kInstanceFeatures);
  ASSERT_NE(feat, nullptr);
  EXPECT_EQ(feat->at(5), 105.0f);
  EXPECT_EQ(back.frame_tensor(0, tensor_names::kMotionQueries)->at(23), 0.5f);
  EXPECT_EQ(back.frame_tensor(0, tensor_names::kRecordedAlpha)->dtype, DType::BF16);
  EXPECT_EQ(back.frame_tensor(0, tensor_names::kPlanningQueries), nullptr);
  EXPECT_NE(
      test::read_file(dir.file("t.gwscene.json")).find("\"tensors\": \"t.gwscene.safetensors\""),
      std::string::npos);
}

TEST(SceneIo, TensorsPathPairing) {
  EXPECT_EQ(tensors_path_for("a/b.gwscene.json"), "a/b.gwscene.safetensors");
}

TEST(SceneIo, MissingSceneFileNamesThePath) {
  test::expect_load_error([] { load_scene("/nonexistent/x.gwscene.json"); }, "", "cannot open");
}

}  // namespace gw

namespace gw {

TEST(SceneIo, InvalidTensorsDoNotReplaceAnExistingScene) {
  test::TempDir dir;
  const Scene s = test::small_scene();
  SafeTensorsWriter good;
  good.add("frames.0.instance_features", DType::F32, {2, 4}, std::vector<float>(8, 1.0f));
  save_scene(s, dir.file("keep.gwscene.json"), &good);
  const std::string json_before = test::read_file(dir.file("keep.gwscene.json"));
  const std::string tensors_before = test::read_file(dir.file("keep.gwscene.safetensors"));
  SafeTensorsWriter bad;
  bad.add("frames.0.instance_features", DType::F32, {5, 4}, std::vector<float>(20, 1.0f));
  test::expect_load_error([&] { save_scene(s, dir.file("keep.gwscene.json"), &bad); },
                          "tensor 'frames.0.instance_features'", "N = 2");
  EXPECT_EQ(test::read_file(dir.file("keep.gwscene.json")), json_before);
  EXPECT_EQ(test::read_file(dir.file("keep.gwscene.safetensors")), tensors_before);
  EXPECT_FALSE(std::filesystem::exists(dir.file("keep.gwscene.safetensors.new")));
}

}  // namespace gw
