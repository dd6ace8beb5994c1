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

// `r` as row `row` of `plan` writes it.
FrameResult of_row(FrameResult r, const RunPlan& plan, std::size_t row) {
  r.method = plan.rows[row].label;
  r.settings = plan.rows[row].settings;
  return r;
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
            "f.csv: line 2: frame: expected a whole number in [0, 999999], found 'x'");
  // Values no run writes: an L2 below zero or beyond the coordinate bound, a confidence outside
  // [0, 1], a frame past any scene's; a long field is quoted short.
  const auto replaced = [&](std::size_t column, const std::string& value) {
    std::vector<std::string> fields;
    std::string rest = line.substr(0, line.size() - 1), f;
    // No quoted commas before the settings column; the settings field is quoted.
    std::size_t start = 0;
    for (std::size_t c = 0; c <= column; ++c) {
      std::size_t end = rest.find(',', start);
      if (rest[start] == '"') end = rest.find(',', rest.find('"', start + 1) + 1);
      if (c == column) return header + rest.substr(0, start) + value + rest.substr(end) + "\n";
      start = end + 1;
    }
    return std::string();
  };
  EXPECT_EQ(error_of(replaced(5, "-5")),
            "f.csv: line 2: l2_1s: expected a number in [0, 4e+07], found '-5'");
  EXPECT_EQ(error_of(replaced(5, "1e308")),
            "f.csv: line 2: l2_1s: expected a number in [0, 4e+07], found '1e308'");
  EXPECT_EQ(error_of(replaced(21, "-3")),
            "f.csv: line 2: confidence: expected a number in [0, 1], found '-3'");
  EXPECT_EQ(error_of(replaced(1, "2147483647")),
            "f.csv: line 2: frame: expected a whole number in [0, 999999], found '2147483647'");
  EXPECT_EQ(error_of(replaced(5, std::string(900, '9') + "x")),
            "f.csv: line 2: l2_1s: expected a number, found '" + std::string(40, '9') +
                "... (861 more bytes)'");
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
  EXPECT_EQ(plan_conflict(a, b), "the period is 0.1 s here, 0.5 s there");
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
  store.save(1, 1, {of_row(scored("b", 0, 2.0), plan, 1)});
  store.save(0, 0, {of_row(scored("a", 0, 1.0), plan, 0), of_row(scored("a", 1, 3.0), plan, 0)});
  EXPECT_TRUE(store.load(0, 0));
  // Reopened for the same plan, the units are still there; another plan is refused.
  EXPECT_TRUE(RunStore::open(dir, plan).load(1, 1));
  RunPlan other = plan;
  other.rows[0].label = "tau=6";
  EXPECT_THROW(RunStore::open(dir, other), LoadError);
  // A unit that is not its scene's frames is damaged.
  store.save(0, 1, {of_row(scored("a", 0, 1.0), plan, 0)});
  EXPECT_THROW(store.load(0, 1), LoadError);
  std::filesystem::remove(store.unit_path(0, 1));

  const MergedRun m = merge_runs({dir});
  EXPECT_EQ(m.found, 2u);
  EXPECT_EQ(m.missing.size(), 2u);
  EXPECT_EQ(m.missing.first[0], "row 'tau=5' x scene 'b'");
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

// A unit file says what planned it: its name carries the row's label, settings and source and the
// scene, and its lines the row's method and settings.
TEST(RunStore, AUnitIsFoundOnlyByTheRunThatPlannedIt) {
  const std::string dir = temp_dir("identity");
  const RunPlan plan = two_by_two();
  RunStore::open(dir, plan).save(
      0, 0, {of_row(scored("a", 0, 1.0), plan, 0), of_row(scored("a", 1, 3.0), plan, 0)});
  // run.json gone, resumed with other weights: the old units are not this run's.
  std::filesystem::remove(std::filesystem::path(dir) / "run.json");
  RunPlan other = plan;
  other.rows[0].source = "weights 02";
  EXPECT_FALSE(RunStore::open(dir, other).load(0, 0));
  EXPECT_NE(unit_key(plan, 0, 0), unit_key(other, 0, 0));
  EXPECT_NE(unit_key(plan, 0, 0), unit_key(plan, 0, 1));
  // The same settings written another way are the same unit.
  RunPlan spelled = plan;
  spelled.rows[0].settings = "tau=5.0 K=4";
  EXPECT_EQ(unit_key(plan, 0, 0), unit_key(spelled, 0, 0));
  std::filesystem::remove_all(dir);

  // A renamed method or other settings in the unit's lines: damaged, naming the line and column.
  const RunStore store = RunStore::open(dir, plan);
  FrameResult renamed = of_row(scored("a", 1, 3.0), plan, 0);
  renamed.method = "best planner";
  store.save(0, 0, {of_row(scored("a", 0, 1.0), plan, 0), renamed});
  try {
    store.load(0, 0);
    ADD_FAILURE() << "a renamed method was accepted";
  } catch (const LoadError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3.method: expected 'tau=5', found 'best planner'"),
              std::string::npos)
        << e.what();
  }
  FrameResult resettled = of_row(scored("a", 1, 3.0), plan, 0);
  resettled.settings = "K=8 tau=5.0";
  store.save(0, 0, {of_row(scored("a", 0, 1.0), plan, 0), resettled});
  EXPECT_THROW(store.load(0, 0), LoadError);
  std::filesystem::remove_all(dir);
}

TEST(RunPlan, RefusesOtherVersionsAndRunsTooLargeToCheck) {
  const auto error_of_plan = [](const std::string& text) -> std::string {
    try {
      parse_run_plan(text, "run.json");
    } catch (const LoadError& e) {
      return e.what();
    }
    return "";
  };
  const auto plan_text = [](int version, std::size_t rows, std::size_t scenes,
                            std::size_t frames = 3) {
    std::string t = R"({"format": "gwdebug eval run", "version": )" + std::to_string(version) +
                    R"(, "period": 0.5, "rows": [)";
    for (std::size_t r = 0; r < rows; ++r)
      t += (r ? "," : "") + std::string(R"({"label": "a", "settings": "", "source": ""})");
    t += R"(], "scenes": [)";
    for (std::size_t k = 0; k < scenes; ++k)
      t += (k ? "," : "") + std::string(R"({"name": "s", "frames": )") + std::to_string(frames) +
           "}";
    return t + "]}";
  };
  EXPECT_EQ(error_of_plan(plan_text(2, 1, 1)), "");
  EXPECT_NE(error_of_plan(plan_text(1, 1, 1)).find("run.json: version: expected 2, found 1"),
            std::string::npos);
  EXPECT_NE(error_of_plan(plan_text(2, 1, 1, 0)).find("scenes[0].frames: expected 1 to"),
            std::string::npos);
  // The row count is checked before any row is read: placeholders will do.
  std::string rows = R"({"format": "gwdebug eval run", "version": 2, "period": 0.5, "rows": [0)";
  for (std::size_t r = 0; r < kMaxRunRows; ++r) rows += ",0";
  EXPECT_NE(error_of_plan(rows + "]}").find("expected at most 10000 rows"), std::string::npos);
  // 9 M units declared in a few hundred kB: refused before a single unit is looked for.
  EXPECT_NE(error_of_plan(plan_text(2, 1001, 1000)).find("expected at most 1000000 units"),
            std::string::npos);
}

TEST(UnitTally, StaysShortWhateverTheCount) {
  RunPlan plan;
  plan.period = 0.5;
  for (int r = 0; r < 30; ++r) plan.rows.push_back({"r" + std::to_string(r), "", ""});
  for (int k = 0; k < 1000; ++k) {
    plan.scenes.push_back("s" + std::to_string(k));
    plan.scene_frames.push_back(1);
  }
  UnitTally t;
  for (std::size_t r = 0; r < plan.rows.size(); ++r)
    for (std::size_t k = 0; k < plan.scenes.size(); ++k) t.add(plan, r, k);
  EXPECT_EQ(t.size(), 30000u);
  const auto lines = t.summary(plan, "missing");
  ASSERT_EQ(lines.size(), 2 + UnitTally::kListed + 1);
  EXPECT_EQ(lines[0].rfind("missing by row: 'r0' 1000, 'r1' 1000", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find("... and 10 more rows"), std::string::npos);
  EXPECT_NE(lines[1].find("... and 980 more scenes"), std::string::npos);
  EXPECT_EQ(lines[2], "missing: row 'r0' x scene 's0'");
  EXPECT_EQ(lines.back(), "... and 29980 more units");
  for (const auto& l : lines) EXPECT_LT(l.size(), 400u) << l;
}

}  // namespace gw::eval
