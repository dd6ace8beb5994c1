#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "gw/eval/confidence.hpp"
#include "gw/eval/evaluation.hpp"
#include "gw/eval/report.hpp"

namespace gw::eval {

namespace {

FrameResult bootstrap_frame(const std::string& scene, std::size_t k, double l2, double col,
                            const std::string& method = "m") {
  FrameResult r;
  r.method = method;
  r.scene = scene;
  r.frame = k;
  HorizonScores s;
  for (std::size_t h = 0; h < 6; ++h) {
    s.l2[h] = l2 * static_cast<double>(h + 1);
    s.collision[h] = col;
    s.collision_moving[h] = col;
    s.collision_static[h] = 0;
  }
  r.scores = s;
  return r;
}

// The same generator as the library's, written out again: the test resamples by hand with it.
std::uint64_t bootstrap_splitmix(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace

// Two scenes, one frame each: the resampled means are a's, b's or halfway, so the central 95 %
// of them runs from a's to b's.
TEST(Bootstrap, TwoScenesSpanFromOneToTheOther) {
  const std::vector<FrameResult> rs{bootstrap_frame("a", 0, 1.0, 0.0),
                                    bootstrap_frame("b", 0, 3.0, 0.5)};
  const MeanIntervals i = mean_intervals(rs, Bootstrap{});
  EXPECT_DOUBLE_EQ(i[0].lo, 1.0);
  EXPECT_DOUBLE_EQ(i[0].hi, 3.0);
  EXPECT_DOUBLE_EQ(i[kCollisionFirst].lo, 0.0);
  EXPECT_DOUBLE_EQ(i[kCollisionFirst].hi, 50.0);
  EXPECT_FALSE(i[kPdms].defined());  // not scored
  // One scene: nothing to resample.
  EXPECT_FALSE(
      mean_intervals({bootstrap_frame("a", 0, 1.0, 0.0), bootstrap_frame("a", 1, 2.0, 0.0)},
                     Bootstrap{})[0]
          .defined());
}

// Against a bootstrap done by hand: draw scenes with the same generator, put their frames
// together, summarise() them (the table's own path), take numpy-style quantiles.
TEST(Bootstrap, EqualsAResamplingByHandThroughSummarise) {
  std::vector<FrameResult> rs;
  const std::vector<std::string> names{"s0", "s1", "s2", "s3", "s4"};
  for (std::size_t s = 0; s < names.size(); ++s) {
    for (std::size_t k = 0; k <= s; ++k)  // scenes of 1 to 5 frames
      rs.push_back(bootstrap_frame(names[s], k, 0.3 * static_cast<double>(s * s + k),
                                   (s + k) % 2 ? 0.25 : 0));
  }
  Bootstrap b;
  b.resamples = 400;
  b.level = 0.9;
  const MeanIntervals got = mean_intervals(rs, b);

  std::map<std::string, std::vector<FrameResult>> by_scene;
  for (const FrameResult& r : rs) by_scene[r.scene].push_back(r);
  std::uint64_t state = b.seed;
  std::vector<double> l2_avg, col_3s;
  for (int r = 0; r < b.resamples; ++r) {
    std::vector<FrameResult> sample;
    for (std::size_t s = 0; s < names.size(); ++s) {
      const auto& picked = by_scene[names[bootstrap_splitmix(state) % names.size()]];
      sample.insert(sample.end(), picked.begin(), picked.end());
    }
    const EvalRow row = summarise("m", sample);
    l2_avg.push_back(row.l2_avg);
    col_3s.push_back(row.collision[2]);
  }
  const auto quantile = [](std::vector<double> v, double q) {
    std::sort(v.begin(), v.end());
    const double pos = q * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(pos);
    return v[lo] + (pos - static_cast<double>(lo)) * (v[std::min(lo + 1, v.size() - 1)] - v[lo]);
  };
  EXPECT_NEAR(got[kL2Avg].lo, quantile(l2_avg, 0.05), 1e-12);
  EXPECT_NEAR(got[kL2Avg].hi, quantile(l2_avg, 0.95), 1e-12);
  EXPECT_NEAR(got[kCollisionFirst + 2].lo, quantile(col_3s, 0.05), 1e-12);
  EXPECT_NEAR(got[kCollisionFirst + 2].hi, quantile(col_3s, 0.95), 1e-12);
  EXPECT_LT(got[kL2Avg].lo, summarise("m", rs).l2_avg);
  EXPECT_GT(got[kL2Avg].hi, summarise("m", rs).l2_avg);
}

// A row 0.5 m worse on every frame: the difference is 0.5 whatever the resample. A row that is
// better on one scene and worse on another: not distinguishable.
TEST(Bootstrap, PairedDifferencesMatchFramesAndSayWhenTheyExcludeZero) {
  std::vector<FrameResult> base, worse, mixed;
  for (const char* s : {"a", "b", "c"}) {
    for (std::size_t k = 0; k < 3; ++k) {
      base.push_back(bootstrap_frame(s, k, 1.0, 0.0, "base"));
      worse.push_back(bootstrap_frame(s, k, 1.5, 0.0, "worse"));
      mixed.push_back(bootstrap_frame(s, k, std::string(s) == "a" ? 0.5 : 1.5, 0.0, "mixed"));
    }
  }
  worse.push_back(bootstrap_frame("d", 0, 9.0, 1.0, "worse"));  // no base frame: left out
  const PairedDifference d = paired_difference(worse, base, Bootstrap{});
  EXPECT_EQ(d.frames, 9);
  EXPECT_EQ(d.scenes, 3);
  EXPECT_DOUBLE_EQ(d.difference[0], 0.5);
  EXPECT_DOUBLE_EQ(d.interval[0].lo, 0.5);
  EXPECT_DOUBLE_EQ(d.interval[0].hi, 0.5);
  EXPECT_TRUE(d.interval[kL2Avg].excludes_zero());
  const PairedDifference m = paired_difference(mixed, base, Bootstrap{});
  EXPECT_LT(m.interval[0].lo, 0);
  EXPECT_GT(m.interval[0].hi, 0);
  EXPECT_FALSE(m.interval[0].excludes_zero());

  // The tables: intervals in the cells, the paired table marks what excludes zero.
  std::vector<FrameResult> all = base;
  all.insert(all.end(), worse.begin(), worse.end() - 1);
  const std::vector<EvalRow> rows{summarise("base", base),
                                  summarise("worse", {worse.begin(), worse.end() - 1})};
  const TableStatistics st = table_statistics(rows, all, Bootstrap{}, 0);
  const std::string md = markdown_table(rows, {1}, false, false, &st);
  EXPECT_NE(md.find("| base | 9 | 1.00 [1.00, 1.00] |"), std::string::npos) << md;
  const std::string p = paired_table(rows, st, {1}, false);
  EXPECT_NE(p.find("| worse | 9 | 3 | +0.50 [+0.50, +0.50] * |"), std::string::npos) << p;
  const std::string csv = csv_table(rows, &st);
  EXPECT_NE(csv.find(",l2_1s_lo,l2_1s_hi,"), std::string::npos);
  EXPECT_NE(csv.find(",d_l2_1s,d_l2_1s_lo,d_l2_1s_hi,"), std::string::npos);
}

}  // namespace gw::eval
