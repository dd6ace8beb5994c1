#include <gtest/gtest.h>

#include <stdexcept>

#include "gw/debug/frame_planner.hpp"
#include "gw/eval/sweep_grid.hpp"
#include "gw/settings/settings_io.hpp"

namespace gw::eval {

TEST(SweepGrid, EveryCombinationInOrderWithLabelsOfTheSweptKeysOnly) {
  model::InferenceSettings base;
  base.S = 3;
  const auto points = expand_grid("tau=5,12.5 K=4,8,16", base);
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0].label, "tau=5 K=4");
  EXPECT_EQ(points[5].label, "tau=12.5 K=16");
  EXPECT_FLOAT_EQ(points[5].settings.tau, 12.5f);
  EXPECT_EQ(points[5].settings.K, 16);
  EXPECT_EQ(points[2].settings.K, 16);
  EXPECT_FLOAT_EQ(points[2].settings.tau, 5.0f);
  for (const auto& p : points) EXPECT_EQ(p.settings.S, 3);  // not swept: the base value
}

TEST(SweepGrid, SolverStrategyAndGraph) {
  const auto points = expand_grid("S=1,2 solver=euler,heun strategy=nearest graph=full",
                                  model::InferenceSettings{});
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[3].label, "S=2 solver=heun strategy=nearest graph=full");
  EXPECT_EQ(points[3].settings.solver, model::Solver::Heun);
  EXPECT_EQ(points[3].settings.strategy, model::NeighbourStrategy::Nearest);
  EXPECT_EQ(points[3].settings.graph, model::GraphStructure::Full);
  EXPECT_EQ(points[0].settings.solver, model::Solver::Euler);
}

void expect_error(const std::string& grid, const std::string& fragment) {
  try {
    expand_grid(grid, model::InferenceSettings{});
    ADD_FAILURE() << grid << ": no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SweepGrid, BadGridsNameTheKeyAndValue) {
  expect_error("", "grid: empty");
  expect_error("k=4", "unknown key 'k'");
  expect_error("K=4,x", "K: 'x' is not an integer");
  expect_error("tau=5,nan", "tau: 'nan' is not a number");
  expect_error("tau", "expected KEY=V1,V2");
  expect_error("K=4 K=8", "K given twice");
  expect_error("K=4,,8", "K: empty value");
  expect_error("solver=rk4", "expected euler or heun, found 'rk4'");
  expect_error("K=0", "grid: K=0:");
  expect_error("tau=-1", "grid: tau=-1:");
}

}  // namespace gw::eval

namespace gw::eval {

TEST(SweepGrid, DescribedSettingsReadBack) {
  model::InferenceSettings s;
  s.K = 3;
  s.tau = 12.5;
  s.S = 4;
  s.solver = model::Solver::Heun;
  s.graph = model::GraphStructure::Full;
  s.ignore_static = true;
  model::InferenceSettings base;
  base.ignore_static = false;
  EXPECT_EQ(described_settings(settings::settings_text(s), base), s);
  s.ignore_static = false;
  base.ignore_static = true;
  EXPECT_EQ(described_settings(settings::settings_text(s), base), s);
  EXPECT_THROW(described_settings("K=x", base), std::invalid_argument);
  s.min_score = 0.35f;
  EXPECT_NE(settings::settings_text(s).find("\"min_score\":0.35"), std::string::npos);
  // The text of files written before the settings text was JSON reads back too.
  EXPECT_EQ(described_settings("K=3 tau=12.5 S=4 solver=heun strategy=radius graph=full "
                               "min_score=0.35",
                               base),
            s);
  EXPECT_EQ(described_settings(settings::settings_text(s), base), s);
  base.min_score = 0.6f;
  s.min_score = 0;
  EXPECT_EQ(described_settings(settings::settings_text(s), base), s);
}

TEST(SweepGrid, MinScoreIsAKeyInZeroToOne) {
  const auto points = expand_grid("min_score=0,0.3", {});
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[1].label, "min_score=0.3");
  EXPECT_FLOAT_EQ(points[1].settings.min_score, 0.3f);
  try {
    expand_grid("min_score=1.5", {});
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "grid: min_score=1.5: min score must be in [0, 1]");
  }
}

}  // namespace gw::eval
