// Opening another scene in the window: the camera follows the new ego again, and the status says
// which non-default parameters carry over.

#include <gtest/gtest.h>

#include "../support/source_dir.hpp"
#include "file_actions.hpp"

namespace gw::viewer {

namespace {

TEST(FileActions, AnotherSceneResetsTheCameraAndSaysWhichParametersCarryOver) {
  debug::Session s;
  ViewState v;
  HostLink h;
  ASSERT_TRUE(
      open_scene_file(s, v, h, GW_SOURCE_DIR + "/scenes/builtin/highway_merge.gwscene.json"));
  s.open_model(GW_SOURCE_DIR + "/tests/fixtures/head_small/weights.safetensors");
  model::InferenceSettings next = s.settings();
  next.K = 8;
  next.tau = 20;
  s.set_settings(next);
  v.follow_ego = false;  // panned and turned by hand
  v.camera.centre = {500, -40};
  v.camera.up_heading = 1.2f;
  v.camera.pixels_per_metre = 14;
  ASSERT_TRUE(
      open_scene_file(s, v, h, GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json"));
  EXPECT_TRUE(v.follow_ego);
  EXPECT_FLOAT_EQ(v.camera.up_heading, Camera{}.up_heading);
  EXPECT_FLOAT_EQ(v.camera.pixels_per_metre, 14);  // the zoom is the user's
  EXPECT_NE(h.status.find("parameters kept from before (defaults -> now): tau 12 -> 20, K 3 -> 8"),
            std::string::npos)
      << h.status;
  s.set_settings(s.default_settings());
  ASSERT_TRUE(
      open_scene_file(s, v, h, GW_SOURCE_DIR + "/scenes/builtin/highway_merge.gwscene.json"));
  EXPECT_EQ(h.status.find("kept"), std::string::npos) << h.status;
}

}  // namespace

}  // namespace gw::viewer
