#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>

#include "gw/eval/per_frame_csv.hpp"
#include "gw/eval/result_ranking.hpp"
#include "gw/eval/run_merge.hpp"
#include "gw/eval/run_store.hpp"
#include "gw/load_error.hpp"

namespace gw::eval {

namespace {

FrameResult scored(const std::string& scene, std::size_t frame, double l2) {
  FrameResult r;
  r.method = "tau=5 K=4";
  r.settings = "K=4 tau=5.0, \"quoted\"";
  r.scene = scene;
  r.frame = frame;
  r.timestamp = 0.5 * static_cast<double>(frame);
  HorizonScores s;
  for (std::size_t h = 0; h < 6; ++h) {
    s.l2[h] = h < 4 ? l2 * static_cast<double>(h + 1) / 3.0 : std::nan("");
    s.collision[h] = h < 4 ? 1.0 / 3.0 : std::nan("");
    s.collision_moving[h] = h < 4 ? 0.25 : std::nan("");
    s.collision_static[h] = h < 4 ? 0.125 * static_cast<double>(h) : std::nan("");
  }
  r.scores = s;
  r.partner_id = 42;
  r.partner_class = AgentClass::Pedestrian;
  r.partner_step = 3;
  r.chosen_mode = 2;
  r.confidence = 0.1 + 0.2;
  r.replan_ms = 0.125;
  return r;
}

std::string error_of(const std::string& csv) {
  try {
    read_per_frame_csv(csv, "f.csv");
  } catch (const LoadError& e) {
    return e.what();
  }
  return "";
}

RunPlan two_by_two() {
  RunPlan p;
  p.period = 0.5;
  p.rows = {{"tau=5", "K=4 tau=5.0", "weights 01"}, {"tau=10", "K=4 tau=10.0", "weights 01"}};
  p.scenes = {"a", "b"};
  p.scene_frames = {2, 1};
  return p;
}

std::string temp_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() /
                 ("gw_run_store_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  return d.string();
}

}  // namespace

TEST(PerFrameCsv, ReadsBackEveryDoubleExactly) {
  FrameResult unscored;
  unscored.method = "constant velocity";
  unscored.scene = "a";
  unscored.frame = 7;
  const std::vector<FrameResult> rows{scored("a", 0, 1.0 / 7.0), scored("b", 1, M_PI), unscored};
  const auto back = read_per_frame_csv(per_frame_csv(rows), "f.csv");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].settings, rows[0].settings);
  ASSERT_TRUE(back[1].scores);
  for (std::size_t h = 0; h < 4; ++h) {
    EXPECT_EQ(back[1].scores->l2[h], rows[1].scores->l2[h]);  // bit for bit
    EXPECT_EQ(back[1].scores->collision[h], rows[1].scores->collision[h]);
    EXPECT_EQ(back[1].scores->collision_moving[h], rows[1].scores->collision_moving[h]);
    EXPECT_EQ(back[1].scores->collision_static[h], rows[1].scores->collision_static[h]);
  }
  EXPECT_TRUE(std::isnan(back[1].scores->collision_static[5]));
  EXPECT_TRUE(std::isnan(back[1].scores->l2[5]));
  EXPECT_EQ(back[0].confidence, 0.1 + 0.2);
  EXPECT_EQ(back[0].partner_class, AgentClass::Pedestrian);
  EXPECT_EQ(back[0].partner_id, 42);
  EXPECT_FALSE(back[2].scores);
  EXPECT_EQ(back[2].partner_id, -1);
  EXPECT_EQ(back[2].chosen_mode, -1);
  EXPECT_EQ(per_frame_csv(back), per_frame_csv(rows));
}

TEST(PerFrameCsv, NamesTheLineAndColumnOfWhatIsWrong) {
  const std::string good = per_frame_csv({scored("a", 0, 1.0)});
  const std::string header = good.substr(0, good.find('\n') + 1);
  std::string line = good.substr(header.size());
  EXPECT_EQ(error_of(""), "f.csv: line 1: empty file, expected the column names");
  EXPECT_NE(error_of("scene,frame\n").find("f.csv: line 1: not a per-frame file"),
            std::string::npos);
  EXPECT_EQ(error_of(header + "a,0,0\n"), "f.csv: line 2: expected 36 fields, found 3");
  std::string bad = line;
  bad.replace(bad.find(",0,"), 3, ",x,");
  EXPECT_EQ(error_of(header + bad),
            "f.csv: line 2: frame: expected a whole number >= 0, found 'x'");
  EXPECT_EQ(error_of(header + "\"a,0\n"), "f.csv: line 2: a quoted field is not closed");
  std::string nan_l2 = line;
  const auto l2 = nan_l2.find(",0.333");  // l2_1s of 1.0 / 3
  nan_l2.replace(l2, 6, ",nan");
  EXPECT_NE(error_of(header + nan_l2).find("line 2: l2_1s: expected a number, found 'nan"),
            std::string::npos);
  std::string share = line;
  share.replace(share.find(",0.25,"), 6, ",1.5,");
  EXPECT_EQ(error_of(header + share),
            "f.csv: line 2: col_moving_1s: a fraction of steps in [0, 1], found '1.5'");
  std::string lone = line;
  // A static share at 6 s, where there is no L2 (the field before partner_role).
  lone.replace(lone.rfind(',', lone.rfind(',') - 1), 1, ",0.5");
  EXPECT_EQ(error_of(header + lone),
            "f.csv: line 2: col_static_6s: a collision share without its L2 (or the other way "
            "round)");
}

TEST(RunPlan, ConflictsNameWhatDiffers) {
  const RunPlan a = two_by_two();
  EXPECT_EQ(plan_conflict(a, a), "");
  RunPlan b = a;
  b.period = 0.1;
  EXPECT_EQ(plan_conflict(a, b), "the period is 0.100000 s here, 0.500000 s there");
  b = a;
  b.rows[1].settings = "K=4 tau=10.0 S=1";
  EXPECT_EQ(plan_conflict(a, b),
            "row 2 'tau=10': settings are 'K=4 tau=10.0 S=1' here, 'K=4 tau=10.0' there");
  b = a;
  b.rows[0].source = "weights 02";
  EXPECT_EQ(plan_conflict(a, b), "row 1 'tau=5': planned by 'weights 02' here, 'weights 01' there");
  b = a;
  b.rows.pop_back();
  EXPECT_EQ(plan_conflict(a, b), "1 rows here, 2 there (another --grid or set of models)");
  b = a;
  b.scene_frames[1] = 40;
  EXPECT_EQ(plan_conflict(a, b), "scene 'b' has 40 frames here, 1 there");
  b = a;
  b.scenes.push_back("c");
  b.scene_frames.push_back(3);
  EXPECT_EQ(plan_conflict(a, b), "3 scenes here, 2 there");
}

TEST(RunStore, KeepsFinishedUnitsAndMergesThemInRunOrder) {
  const std::string dir = temp_dir("merge");
  const RunPlan plan = two_by_two();
  const RunStore store = RunStore::open(dir, plan);
  EXPECT_FALSE(store.load(0, 0));
  store.save(1, 1, {scored("b", 0, 2.0)});
  store.save(0, 0, {scored("a", 0, 1.0), scored("a", 1, 3.0)});
  EXPECT_TRUE(store.load(0, 0));
  // Reopened for the same plan, the units are still there; another plan is refused.
  EXPECT_TRUE(RunStore::open(dir, plan).load(1, 1));
  RunPlan other = plan;
  other.rows[0].label = "tau=6";
  EXPECT_THROW(RunStore::open(dir, other), LoadError);
  // A unit that is not its scene's frames is damaged.
  store.save(0, 1, {scored("a", 0, 1.0)});
  EXPECT_THROW(store.load(0, 1), LoadError);
  std::filesystem::remove(store.unit_path(0, 1));

  const MergedRun m = merge_runs({dir});
  EXPECT_EQ(m.found, 2u);
  EXPECT_EQ(m.missing.size(), 2u);
  EXPECT_EQ(m.missing[0], "row 'tau=5' x scene 'b'");
  ASSERT_EQ(m.rows.size(), 2u);
  EXPECT_EQ(m.rows[0].frames, 2);
  EXPECT_DOUBLE_EQ(m.rows[0].l2[0], (1.0 + 3.0) / 3.0 / 2.0);
  EXPECT_DOUBLE_EQ(m.rows[0].collision[3], 100.0 / 3.0);
  EXPECT_EQ(m.per_frame.front().scene, "a");
  EXPECT_EQ(m.per_frame.back().scene, "b");
  std::filesystem::remove_all(dir);
}

}  // namespace gw::eval

namespace gw::eval {

TEST(ResultRanking, WorstFramesOfOneRowAcrossScenes) {
  std::vector<FrameResult> rs{scored("a", 0, 1.0), scored("a", 1, 3.0), scored("b", 0, 2.0)};
  rs[1].scores->collision[3] = 0;
  FrameResult other = scored("b", 1, 9.0);
  other.method = "constant velocity";
  rs.push_back(other);
  FrameResult unscored;
  unscored.method = rs[0].method;
  rs.push_back(unscored);
  EXPECT_EQ(result_methods(rs), (std::vector<std::string>{"tau=5 K=4", "constant velocity"}));
  const auto by_l2 = rank_results(rs, "tau=5 K=4", ResultCriterion::L2, 4);
  ASSERT_EQ(by_l2.size(), 3u);
  EXPECT_EQ(by_l2[0].index, 1u);
  EXPECT_EQ(by_l2[1].index, 2u);
  EXPECT_DOUBLE_EQ(by_l2[0].score, 3.0 * 4 / 3);
  // Collision: only colliding frames, ties in file order; past the plan nothing.
  const auto by_col = rank_results(rs, "tau=5 K=4", ResultCriterion::Collision, 4);
  ASSERT_EQ(by_col.size(), 2u);
  EXPECT_EQ(by_col[0].index, 0u);
  EXPECT_EQ(by_col[1].index, 2u);
  EXPECT_TRUE(rank_results(rs, "tau=5 K=4", ResultCriterion::L2, 6).empty());
}

}  // namespace gw::eval
