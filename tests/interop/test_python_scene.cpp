// Reads the scene written by write_python_scene.py (run first by ctest as a fixture).

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "gw/scene_io.hpp"

namespace gw {

TEST(PythonWriter, SceneAndTensorsLoadInCpp) {
  const char* dir = std::getenv("GW_PYTHON_SCENE_DIR");
  ASSERT_NE(dir, nullptr) << "run through ctest: the python fixture writes the scene";
  const Scene s = load_scene(std::string(dir) + "/from_python.gwscene.json");
  ASSERT_EQ(s.frames.size(), 3u);
  EXPECT_EQ(s.name, "from_python");
  EXPECT_EQ(s.future_steps, 4);
  EXPECT_EQ(s.map.size(), 2u);
  EXPECT_EQ(s.map[1].type, MapElementType::Crosswalk);
  EXPECT_EQ(s.frames[1].agents[1].cls, AgentClass::Pedestrian);
  EXPECT_EQ(s.frames[1].agents[1].score, 0.9);
  ASSERT_NE(s.tensors, nullptr);
  const DType expected[] = {DType::F32, DType::F16, DType::BF16};
  for (std::size_t k = 0; k < 3; ++k) {
    const TensorView* f = s.frame_tensor(k, tensor_names::kInstanceFeatures);
    ASSERT_NE(f, nullptr);
    EXPECT_EQ(f->dtype, expected[k]);
    EXPECT_EQ(f->shape_string(), "[2, 8]");
    for (std::size_t i = 0; i < 16; ++i)
      EXPECT_EQ(f->at(i), static_cast<float>(i) / 4 + static_cast<float>(k));
    EXPECT_EQ(s.frame_tensor(k, tensor_names::kMotionQueries)->at(95),
              0.5f + static_cast<float>(k));
    EXPECT_EQ(s.frame_tensor(k, tensor_names::kRecordedAlpha)->at(0), 0.25f);
  }
}

}  // namespace gw
