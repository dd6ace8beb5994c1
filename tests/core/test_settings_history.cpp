// Undo and redo of settings changes: one step per change, a slider drag merged into one, redo
// cleared by a new change, and the session applying them.

#include <gtest/gtest.h>

#include "../support/source_dir.hpp"
#include "gw/debug/session.hpp"
#include "gw/debug/settings_history.hpp"
#include "gw/scene_io.hpp"

namespace gw::debug {

namespace {

model::InferenceSettings with_k(int K) {
  model::InferenceSettings s;
  s.K = K;
  return s;
}

TEST(SettingsHistory, EachChangeIsAStepAndADragIsOne) {
  SettingsHistory h;
  h.record(with_k(8), with_k(5), false);  // typed
  h.record(with_k(5), with_k(6), false);  // a drag: 6, 7, 9
  h.record(with_k(6), with_k(7), true);
  h.record(with_k(7), with_k(9), true);
  EXPECT_EQ(h.undo_label(with_k(9)), "K 9 -> 5");
  auto back = h.undo(with_k(9));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->K, 5);  // the whole drag
  back = h.undo(*back);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->K, 8);
  EXPECT_FALSE(h.undo(*back));
  EXPECT_EQ(h.redo_label(with_k(8)), "K 8 -> 5");
  const auto again = h.redo(with_k(8));
  ASSERT_TRUE(again);
  EXPECT_EQ(again->K, 5);
  h.record(with_k(5), with_k(3), false);  // a new change ends the redo chain
  EXPECT_FALSE(h.can_redo());
}

TEST(SettingsHistory, ExclusionsAreDescribedByAgent) {
  model::InferenceSettings a, b = a;
  b.excluded = {12};
  EXPECT_EQ(describe_change(a, b), "exclude #12");
  EXPECT_EQ(describe_change(b, a), "include #12");
  b.excluded = {12, 13};
  EXPECT_EQ(describe_change(a, b), "exclusions (2 agents)");
  b = a;
  b.ignore_static = true;
  EXPECT_EQ(describe_change(a, b), "ignore static classes");
  b = a;
  b.min_score = 0.3f;
  EXPECT_EQ(describe_change(a, b), "min score 0 -> 0.3");
  b.K = 3;
  EXPECT_EQ(describe_changes(a, b), "K 8 -> 3, min score 0 -> 0.3");
  EXPECT_EQ(describe_change(a, a), "");
}

TEST(SettingsHistory, TheSessionUndoesAnExclusionAndForgetsOnANewScene) {
  Session s;
  s.set_scene(std::make_shared<Scene>(
      load_scene(GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json")));
  model::InferenceSettings next = s.settings();
  next.excluded.insert(56);
  s.change_settings(next);
  EXPECT_EQ(s.settings().excluded.count(56), 1u);
  EXPECT_TRUE(s.undo());
  EXPECT_TRUE(s.settings().excluded.empty());
  EXPECT_TRUE(s.redo());
  EXPECT_EQ(s.settings().excluded.count(56), 1u);
  model::InferenceSettings bad = s.settings();
  bad.K = 0;
  EXPECT_THROW(s.change_settings(bad), std::invalid_argument);
  EXPECT_EQ(s.history().undo_label(s.settings()), "include #56");  // the refused one left no step
  s.set_scene(std::make_shared<Scene>(
      load_scene(GW_SOURCE_DIR + "/scenes/builtin/highway_merge.gwscene.json")));
  EXPECT_FALSE(s.undo());  // another scene's agents
}

}  // namespace

}  // namespace gw::debug
