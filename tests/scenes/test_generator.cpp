#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "../support/source_dir.hpp"
#include "../support/test_support.hpp"
#include "gw/oriented_box.hpp"
#include "gw/scene_io.hpp"
#include "path.hpp"
#include "scenarios.hpp"

namespace gw {

namespace {

const gen::BuiltinScene& builtin(const std::string& name) {
  for (const auto& b : gen::builtin_scenes()) {
    if (b.name == name) return b;
  }
  throw std::runtime_error("no built-in scene " + name);
}

double speed(const EgoState& e) {
  return std::hypot(e.vx, e.vy);
}

}  // namespace

TEST(Path, ArcLengthPoseAndProjection) {
  const gen::Path p = gen::PathBuilder(0, 0, 0, 1.0).straight(10).arc(10, M_PI / 2).build();
  EXPECT_NEAR(p.length(), 10 + 10 * M_PI / 2, 0.05);
  const Pose mid = p.pose_at(5, 1.0);
  EXPECT_NEAR(mid.x, 5, 1e-9);
  EXPECT_NEAR(mid.y, 1.0, 1e-9);
  const Pose end = p.pose_at(p.length());
  EXPECT_NEAR(end.x, 20, 0.05);
  EXPECT_NEAR(end.y, 10, 0.05);
  EXPECT_NEAR(end.yaw, M_PI / 2, 0.06);
  EXPECT_NEAR(p.curvature_at(10 + 5 * M_PI / 2), 0.1, 0.01);
  const auto pr = p.project({4, -2}, 0, p.length());
  ASSERT_TRUE(pr);
  EXPECT_NEAR(pr->s, 4, 1e-9);
  EXPECT_NEAR(pr->lateral, -2, 1e-9);
  EXPECT_FALSE(p.project({4, -2}, 30, 20));
}

TEST(Generator, SameSeedSameSceneDifferentSeedDifferentScene) {
  GW_SKIP_IN_SANITIZER_TREE();  // ten scenes generated: the Release tree's check
  const auto& b = builtin("highway_merge");
  const std::string a = scene_to_json(gen::make_builtin_scene(b), "");
  EXPECT_EQ(a, scene_to_json(gen::make_builtin_scene(b), ""));
  EXPECT_NE(scene_to_json(gen::make_corpus_scene(5), ""),
            scene_to_json(gen::make_corpus_scene(6), ""));
  EXPECT_EQ(scene_to_json(gen::make_corpus_scene(5), ""),
            scene_to_json(gen::make_corpus_scene(5), ""));
}

// The shipped files are exactly what the generator writes today.
TEST(Generator, ShippedBuiltinScenesRegenerateByteForByte) {
  GW_SKIP_IN_SANITIZER_TREE();  // what the shipped build writes: the Release tree's check
  test::TempDir dir;
  for (const auto& b : gen::builtin_scenes()) {
    const std::string shipped =
        std::string(GW_SOURCE_DIR) + "/scenes/builtin/" + b.name + ".gwscene.json";
    save_scene(gen::make_builtin_scene(b), dir.file(b.name + ".gwscene.json"));
    EXPECT_EQ(test::read_file(dir.file(b.name + ".gwscene.json")), test::read_file(shipped))
        << b.name << " differs from " << shipped
        << "; regenerate with: gwdebug generate builtin -o scenes/builtin";
  }
}

class BuiltinScene : public ::testing::TestWithParam<std::string> {
 protected:
  Scene load() const {
    return load_scene(std::string(GW_SOURCE_DIR) + "/scenes/builtin/" + GetParam() +
                      ".gwscene.json");
  }
};

TEST_P(BuiltinScene, LoadsWithFortyFramesAndCompleteFutures) {
  const Scene s = load();
  EXPECT_EQ(s.frames.size(), 40u);
  EXPECT_DOUBLE_EQ(s.period, 0.5);
  EXPECT_EQ(s.future_steps, 12);
  for (const auto& f : s.frames) EXPECT_EQ(f.ego.future.size(), 12u);
  EXPECT_FALSE(s.map.empty());
}

TEST_P(BuiltinScene, GroundTruthEgoNeverOverlapsAnotherAgent) {
  const Scene s = load();
  for (std::size_t k = 0; k < s.frames.size(); ++k) {
    const Frame& f = s.frames[k];
    const OrientedBox ego = box_of(f.ego.pose, s.ego_size);
    for (const auto& a : f.agents) {
      EXPECT_FALSE(boxes_overlap(ego, box_of(a.pose, a.size)))
          << "frame " << k << " agent " << a.id;
    }
  }
}

TEST_P(BuiltinScene, TrackIdsAreStableAndFuturesMatchLaterFrames) {
  const Scene s = load();
  for (std::size_t k = 0; k + 1 < s.frames.size(); ++k) {
    for (const auto& a : s.frames[k].agents) {
      const AgentState* next = s.frames[k + 1].find_agent(a.id);
      if (!next || a.future.empty()) continue;
      EXPECT_EQ(next->pose, a.future[0]) << "agent " << a.id << " frame " << k;
      EXPECT_EQ(next->cls, a.cls);
    }
    EXPECT_EQ(s.frames[k + 1].ego.pose, s.frames[k].ego.future[0]);
  }
}

INSTANTIATE_TEST_SUITE_P(All, BuiltinScene,
                         ::testing::Values("highway_cut_in", "unprotected_left_turn",
                                           "pedestrian_crossing", "highway_merge",
                                           "urban_stop_and_go", "overtake_slow_vehicle"));

// Each scene shows the behaviour it is named for.
TEST(BuiltinBehaviour, CutInBringsACarCloseAheadAndTheEgoBrakes) {
  const Scene s =
      load_scene(std::string(GW_SOURCE_DIR) + "/scenes/builtin/highway_cut_in.gwscene.json");
  double closest_ahead_in_lane = 1e9, min_speed = 1e9, max_speed = 0;
  for (const auto& f : s.frames) {
    min_speed = std::min(min_speed, speed(f.ego));
    max_speed = std::max(max_speed, speed(f.ego));
    const double c = std::cos(f.ego.pose.yaw), sn = std::sin(f.ego.pose.yaw);
    for (const auto& a : f.agents) {
      const double dx = a.pose.x - f.ego.pose.x, dy = a.pose.y - f.ego.pose.y;
      const double ahead = c * dx + sn * dy, lateral = -sn * dx + c * dy;
      if (ahead > 0 && std::fabs(lateral) < 1.0)
        closest_ahead_in_lane = std::min(closest_ahead_in_lane, ahead);
    }
  }
  EXPECT_LT(closest_ahead_in_lane, 20.0);
  EXPECT_GT(max_speed - min_speed, 3.0);
}

TEST(BuiltinBehaviour, LeftTurnWaitsThenTurnsNinetyDegrees) {
  const Scene s =
      load_scene(std::string(GW_SOURCE_DIR) + "/scenes/builtin/unprotected_left_turn.gwscene.json");
  int stopped = 0, left = 0;
  for (const auto& f : s.frames) {
    if (speed(f.ego) < 0.5) ++stopped;
    if (f.command == Command::Left) ++left;
  }
  EXPECT_GE(stopped, 4);
  EXPECT_GE(left, 5);
  const double turned =
      std::remainder(s.frames.back().ego.pose.yaw - s.frames.front().ego.pose.yaw, 2 * M_PI);
  EXPECT_NEAR(turned, M_PI / 2, 0.1);
}

TEST(BuiltinBehaviour, PedestrianCrossingStopsTheEgo) {
  const Scene s =
      load_scene(std::string(GW_SOURCE_DIR) + "/scenes/builtin/pedestrian_crossing.gwscene.json");
  int stopped = 0;
  for (const auto& f : s.frames) stopped += speed(f.ego) < 0.5;
  EXPECT_GE(stopped, 3);
  EXPECT_GT(speed(s.frames.back().ego), 3.0);  // and it moves off again
}

TEST(BuiltinBehaviour, MergeEndsOnTheMainRoad) {
  const Scene s =
      load_scene(std::string(GW_SOURCE_DIR) + "/scenes/builtin/highway_merge.gwscene.json");
  EXPECT_LT(s.frames.front().ego.pose.y, -15);
  EXPECT_NEAR(s.frames.back().ego.pose.y, 0.0, 0.3);
}

TEST(BuiltinBehaviour, StopAndGoStopsAtLeastTwice) {
  const Scene s =
      load_scene(std::string(GW_SOURCE_DIR) + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  int stops = 0;
  bool moving = true;
  for (const auto& f : s.frames) {
    if (moving && speed(f.ego) < 0.5) ++stops;
    moving = speed(f.ego) > 1.0 ? true : (speed(f.ego) < 0.5 ? false : moving);
  }
  EXPECT_GE(stops, 2);
  std::size_t parked = 0;
  for (const auto& a : s.frames[0].agents)
    parked += std::hypot(a.vx, a.vy) < 0.01 && a.cls != AgentClass::Pedestrian;
  EXPECT_GE(parked, 10u);
}

TEST(BuiltinBehaviour, OvertakeGoesLeftPassesTheSlowTruckAndComesBack) {
  const Scene s =
      load_scene(std::string(GW_SOURCE_DIR) + "/scenes/builtin/overtake_slow_vehicle.gwscene.json");
  // Agent 2 is the slow truck: ahead of the ego at the start, behind it at the end.
  const auto rel = [](const Frame& f, std::int64_t id) {
    const AgentState* a = f.find_agent(id);
    const double c = std::cos(f.ego.pose.yaw), sn = std::sin(f.ego.pose.yaw);
    return a ? c * (a->pose.x - f.ego.pose.x) + sn * (a->pose.y - f.ego.pose.y) : -1e9;
  };
  ASSERT_EQ(s.frames[0].find_agent(2)->cls, AgentClass::Truck);
  EXPECT_GT(rel(s.frames.front(), 2), 10);
  EXPECT_LT(rel(s.frames.back(), 2), -10);
}

constexpr std::uint64_t kCorpusSeeds = 24;

TEST(Corpus, FirstSeedsCoverEveryScenarioKind) {
  std::set<std::size_t> kinds;
  for (std::uint64_t seed = 1; seed <= kCorpusSeeds; ++seed) kinds.insert(gen::corpus_kind(seed));
  EXPECT_EQ(kinds.size(), gen::builtin_scenes().size());
}

// One scene per kind (the first seed of that kind), each its own test so they run in parallel.
class CorpusKind : public ::testing::TestWithParam<std::size_t> {};

TEST_P(CorpusKind, FirstSceneHasFortyFramesAndRoundTrips) {
  std::uint64_t seed = 1;
  while (seed <= kCorpusSeeds && gen::corpus_kind(seed) != GetParam()) ++seed;
  ASSERT_LE(seed, kCorpusSeeds) << "no seed of this kind";
  const Scene s = gen::make_corpus_scene(seed);
  EXPECT_EQ(s.name,
            "corpus_" + gen::builtin_scenes()[GetParam()].name + "_" + std::to_string(seed));
  ASSERT_EQ(s.frames.size(), 40u);
  test::TempDir dir;
  save_scene(s, dir.file("c.gwscene.json"));
  EXPECT_TRUE(load_scene(dir.file("c.gwscene.json")).same_content(s));
}

INSTANTIATE_TEST_SUITE_P(All, CorpusKind, ::testing::Range<std::size_t>(0, 6),
                         [](const auto& info) { return gen::builtin_scenes()[info.param].name; });

}  // namespace gw
