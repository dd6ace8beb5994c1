// What ECIG made of the agent a plan hit: the role eval records per frame (partner_role), the
// per-frame CSV column and the summary under eval's table.

#include <gtest/gtest.h>

#include <memory>

#include "../support/source_dir.hpp"
#include "gw/eval/evaluation.hpp"
#include "gw/eval/partner_roles.hpp"
#include "gw/eval/per_frame_csv.hpp"
#include "gw/load_error.hpp"
#include "gw/model/model_weights.hpp"
#include "gw/scene_io.hpp"

namespace gw::eval {

namespace {

using debug::AgentFrameRole;

FrameResult hit(const std::string& method, std::int64_t id, std::optional<AgentFrameRole> role) {
  FrameResult r;
  r.method = method;
  r.scene = "s";
  r.partner_id = id;
  r.partner_role = role;
  return r;
}

}  // namespace

// With K = 1 at frame 31 of urban_stop_and_go, car #14 (3.6 m) takes the one slot and the plan
// hits car #56 (3.7 m): trimmed by K. With K = 3 #56 is a neighbour.
TEST(PartnerRoles, EvalRecordsWhatTheHitAgentWasToEcig) {
  const Scene scene = load_scene(GW_SOURCE_DIR + "/scenes/builtin/urban_stop_and_go.gwscene.json");
  const auto weights =
      model::ModelWeights::load(GW_SOURCE_DIR + "/tests/fixtures/head_small/weights.safetensors");
  for (const int K : {1, 3}) {
    model::InferenceSettings s = weights->config.defaults;
    s.K = K;
    std::vector<FrameResult> frames;
    EvalHooks hooks;
    hooks.frames = &frames;
    evaluate_model({scene}, weights, s, "K", 1, hooks);
    ASSERT_EQ(frames.size(), scene.frames.size());
    const FrameResult& r = frames[31];
    ASSERT_EQ(r.partner_id, 56) << "K = " << K;
    EXPECT_EQ(r.partner_role, K == 1 ? AgentFrameRole::Trimmed : AgentFrameRole::Neighbour);
    for (const FrameResult& f : frames) EXPECT_EQ(f.partner_id >= 0, f.partner_role.has_value());
  }
}

TEST(PartnerRoles, TheSummaryCountsRolesPerMethodAndSaysWhatIsUnknown) {
  const std::vector<FrameResult> results{hit("constant velocity", 3, std::nullopt),
                                         hit("GraphWorld", 3, AgentFrameRole::Neighbour),
                                         hit("GraphWorld", 4, AgentFrameRole::Trimmed),
                                         hit("GraphWorld", 4, AgentFrameRole::Trimmed),
                                         hit("GraphWorld", 9, AgentFrameRole::Absent),
                                         hit("GraphWorld", -1, std::nullopt),
                                         hit("GraphWorld", 5, std::nullopt)};
  EXPECT_EQ(
      partner_role_summary(results),
      "What ECIG made of the agent each colliding plan hit first:\n"
      "- GraphWorld: 5 colliding frames; the partner was a neighbour in 1, trimmed by K in 2, "
      "not yet in the frame in 1, unknown in 1\n");
  EXPECT_EQ(partner_role_summary({hit("constant velocity", 3, std::nullopt)}), "");
}

TEST(PartnerRoles, ThePerFrameCsvKeepsTheRoleAndReadsFilesWrittenBeforeIt) {
  std::vector<FrameResult> rows{hit("GraphWorld", 4, AgentFrameRole::Trimmed),
                                hit("GraphWorld", 7, AgentFrameRole::Absent),
                                hit("GraphWorld", -1, std::nullopt)};
  const std::string csv = per_frame_csv(rows);
  const auto back = read_per_frame_csv(csv, "r.csv");
  ASSERT_EQ(back.size(), 3u);
  EXPECT_EQ(back[0].partner_role, AgentFrameRole::Trimmed);
  EXPECT_EQ(back[1].partner_role, AgentFrameRole::Absent);
  EXPECT_FALSE(back[2].partner_role.has_value());
  EXPECT_NE(csv.find(",trimmed\n"), std::string::npos);
  EXPECT_NE(csv.find(",entered_later\n"), std::string::npos);

  // The same file without its last column, as eval wrote it before partner_role.
  std::string old;
  for (std::size_t at = 0; at < csv.size();) {
    const std::size_t end = csv.find('\n', at);
    const std::string line = csv.substr(at, end - at);
    old += line.substr(0, line.rfind(',')) + "\n";
    at = end + 1;
  }
  const auto read_old = read_per_frame_csv(old, "old.csv");
  ASSERT_EQ(read_old.size(), 3u);
  EXPECT_EQ(read_old[0].partner_id, 4);
  EXPECT_FALSE(read_old[0].partner_role.has_value());

  const auto expect_error = [](const std::string& text, const std::string& what) {
    try {
      read_per_frame_csv(text, "bad.csv");
      ADD_FAILURE() << "no error";
    } catch (const LoadError& e) {
      EXPECT_EQ(std::string(e.what()), what);
    }
  };
  std::string bad = csv;
  bad.replace(bad.find(",trimmed\n"), 9, ",sideways\n");
  expect_error(bad,
               "bad.csv: line 2: partner_role: expected neighbour, trimmed, outside_tau, excluded, "
               "not_neighbour or entered_later, found 'sideways'");
  rows[2].partner_role = AgentFrameRole::Neighbour;
  expect_error(per_frame_csv(rows),
               "bad.csv: line 4: partner_role: a partner role without a partner_id");
}

}  // namespace gw::eval
