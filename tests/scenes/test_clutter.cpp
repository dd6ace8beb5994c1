#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "../support/test_support.hpp"
#include "detection_noise.hpp"
#include "gw/metrics/planning_metrics.hpp"
#include "gw/oriented_box.hpp"
#include "gw/scene_io.hpp"
#include "gw/scene_summary.hpp"
#include "gw/scene_validation.hpp"
#include "scenarios.hpp"

namespace gw {

namespace {

// 15 seeds: every kind of clutter appears in at least two of them.
constexpr std::uint64_t kClutterSeeds = 15;

bool is_static_clutter(AgentClass c) {
  return c == AgentClass::TrafficCone || c == AgentClass::Barrier ||
         c == AgentClass::ConstructionVehicle;
}

bool is_false_positive(const AgentState& a) {
  return a.score && *a.score < 0.45 && a.future.empty();
}

}  // namespace

// One test over one set of generated scenes: generating them is most of its time.
TEST(ClutterCorpus, FirstSeedsHaveEveryKindOfClutterAndTheEgoNeverTouchesIt) {
  // The sanitizer tree looks for memory errors in the generator, which every scene-generating
  // test there exercises; this statistic of the corpus is the Release tree's.
  GW_SKIP_IN_SANITIZER_TREE();
  std::map<std::string, int> scenes_with;
  for (std::uint64_t seed = 1; seed <= kClutterSeeds; ++seed) {
    const Scene s = gen::make_corpus_scene(seed);
    std::set<std::string> kinds;
    for (std::size_t k = 0; k < s.frames.size(); ++k) {
      const Frame& f = s.frames[k];
      const OrientedBox ego = box_of(f.ego.pose, s.ego_size);
      for (const AgentState& a : f.agents) {
        if (a.cls == AgentClass::TrafficCone && !is_false_positive(a)) kinds.insert("cones");
        if (a.cls == AgentClass::Barrier) kinds.insert("barriers");
        if (a.cls == AgentClass::ConstructionVehicle) kinds.insert("construction");
        if (a.score) kinds.insert("scores");
        if (is_false_positive(a)) kinds.insert("false positives");
        if (is_static_clutter(a.cls) && !is_false_positive(a)) {
          EXPECT_FALSE(boxes_overlap(ego, box_of(a.pose, a.size)))
              << s.name << " frame " << k << " agent " << a.id;
        }
      }
      if (f.agents.size() >= 30) kinds.insert("30+ agents in a frame");
      // Nor does the metric's ground truth: a false positive entering later is no box.
      if (const auto m = metrics::evaluate_plan(s, k, metrics::constant_velocity_plan(s, k))) {
        for (std::size_t step = 0; step < m->gt_collides.size(); ++step)
          EXPECT_FALSE(m->gt_collides[step]) << s.name << " frame " << k << " step " << step + 1;
      }
    }
    for (const auto& kind : kinds) ++scenes_with[kind];
  }
  for (const char* k :
       {"cones", "barriers", "construction", "scores", "false positives", "30+ agents in a frame"})
    EXPECT_GE(scenes_with[k], 2) << k << " in only " << scenes_with[k] << " of " << kClutterSeeds;
  // About one scene in three keeps exact labels.
  EXPECT_LT(scenes_with["scores"], static_cast<int>(kClutterSeeds));
}

TEST(ClutterCorpus, BuiltinScenesStayClean) {
  GW_SKIP_IN_SANITIZER_TREE();  // every built-in scene generated again: the Release tree's check
  for (const auto& b : gen::builtin_scenes()) {
    const Scene s = gen::make_builtin_scene(b);
    for (const Frame& f : s.frames) {
      for (const AgentState& a : f.agents) EXPECT_FALSE(a.score) << b.name << " agent " << a.id;
    }
  }
}

class DetectionNoiseOnCutIn : public ::testing::Test {
 protected:
  static Scene clean() { return gen::make_builtin_scene(gen::builtin_scenes().front()); }
  static gen::DetectionNoise noise() {
    gen::DetectionNoise n;
    n.position_sd = 0.2;
    n.yaw_sd = 0.03;
    n.velocity_sd = 0.3;
    n.false_positives_per_frame = 2.0;
    n.seed = 42;
    return n;
  }
};

TEST_F(DetectionNoiseOnCutIn, JittersTheDetectionsButNotTheEgoOrTheLabels) {
  const Scene before = clean();
  Scene after = before;
  gen::apply_detection_noise(after, noise());
  ASSERT_EQ(after.frames.size(), before.frames.size());
  int moved = 0, total = 0;
  for (std::size_t k = 0; k < before.frames.size(); ++k) {
    const Frame& b = before.frames[k];
    const Frame& a = after.frames[k];
    EXPECT_EQ(a.ego.pose, b.ego.pose);
    EXPECT_EQ(a.ego.future, b.ego.future);
    for (const AgentState& truth : b.agents) {
      const AgentState* seen = a.find_agent(truth.id);
      ASSERT_NE(seen, nullptr);
      EXPECT_EQ(seen->future, truth.future) << "the future is the label";
      const double d = std::hypot(seen->pose.x - truth.pose.x, seen->pose.y - truth.pose.y);
      EXPECT_LT(d, 6 * 0.2 * std::sqrt(2.0));
      moved += d > 1e-3;
      ++total;
      ASSERT_TRUE(seen->score);
      EXPECT_GE(*seen->score, 0.35);
      EXPECT_LE(*seen->score, 1.0);
    }
  }
  EXPECT_GT(moved, total * 9 / 10);
}

TEST_F(DetectionNoiseOnCutIn, FalsePositivesAreShortLivedLowScoredAndNearTheEgo) {
  const Scene before = clean();
  Scene after = before;
  gen::apply_detection_noise(after, noise());
  std::int64_t max_true_id = 0;
  for (const Frame& f : before.frames) {
    for (const AgentState& a : f.agents) max_true_id = std::max(max_true_id, a.id);
  }
  std::map<std::int64_t, int> frames_seen;
  for (const Frame& f : after.frames) {
    for (const AgentState& a : f.agents) {
      if (a.id <= max_true_id) continue;
      EXPECT_TRUE(is_false_positive(a)) << "agent " << a.id;
      EXPECT_GE(*a.score, 0.05);
      // It stays where it appeared, within range of the ego then.
      if (frames_seen[a.id]++ == 0) {
        EXPECT_LE(std::hypot(a.pose.x - f.ego.pose.x, a.pose.y - f.ego.pose.y), 35 + 2.0);
      }
    }
  }
  // 2 per frame over 40 frames: far more than 20, and none held for more than 3 frames.
  EXPECT_GT(frames_seen.size(), 40u);
  for (const auto& [id, n] : frames_seen) EXPECT_LE(n, 3) << "agent " << id;
}

TEST_F(DetectionNoiseOnCutIn, InfoCountsTheScoredDetections) {
  Scene s = clean();
  EXPECT_EQ(summarize_scene(s).find("scores"), std::string::npos);
  gen::apply_detection_noise(s, noise());
  std::size_t states = 0, low = 0;
  for (const Frame& f : s.frames) {
    for (const AgentState& a : f.agents) {
      ++states;
      low += *a.score < 0.5;
    }
  }
  const std::string text = summarize_scene(s);
  EXPECT_NE(text.find("scores     " + std::to_string(states) + " of " + std::to_string(states) +
                      " agent states are detections with a score (0."),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("), " + std::to_string(low) + " below 0.5\n"), std::string::npos) << text;
}

TEST_F(DetectionNoiseOnCutIn, TheNoisySceneIsValidAndTheSameSeedGivesTheSameScene) {
  Scene a = clean(), b = clean();
  gen::apply_detection_noise(a, noise());
  gen::apply_detection_noise(b, noise());
  EXPECT_TRUE(a.same_content(b));
  EXPECT_NO_THROW(validate_scene(a, "noisy.gwscene.json"));
  test::TempDir dir;
  save_scene(a, dir.file("noisy.gwscene.json"));
  EXPECT_TRUE(load_scene(dir.file("noisy.gwscene.json")).same_content(a));
}

}  // namespace gw
