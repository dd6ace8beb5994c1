// A planner's reply to one request (every tensor's shape, values and bounds, the metadata) on
// arbitrary bytes: the reader the debugger runs on whatever a user's planner sends.
#include <cstdint>

#include "fuzz_input.hpp"
#include "gw/model/trace.hpp"
#include "gw/planner/planner_protocol.hpp"
#include "gw/safetensors.hpp"

namespace {

// A request with three agents, one of them at (4, 1) m: what the reply's shapes are checked
// against.
const gw::model::ModelInputs& three_agents() {
  static const gw::model::ModelInputs in = [] {
    gw::model::ModelInputs m;
    m.agent_ids = {3, 7, 11};
    m.agent_class = {0, 0, 1};
    m.agent_score = {1, 1, 1};
    m.agent_hist = gw::nn::Mat::Zero(3, gw::model::kStateDim * 4);
    m.agent_hist(1, m.agent_hist.cols() - gw::model::kStateDim) = 4;
    m.agent_hist(1, m.agent_hist.cols() - gw::model::kStateDim + 1) = 1;
    m.agent_size = gw::nn::Mat::Ones(3, 2);
    m.ego_hist = gw::nn::Mat::Zero(4, gw::model::kStateDim);
    return m;
  }();
  return in;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gw::planner::PlannerInfo info;
  info.horizon = 6;
  gw::fuzz::expect_load_error_or_success([&] {
    const auto reply = gw::SafeTensorsFile::parse(
        gw::FileBytes::of("planner reply", gw::fuzz::as_text(data, size)));
    gw::model::Trace trace;
    (void)gw::planner::parse_plan_reply(reply, 1, three_agents(), info, trace);
  });
  return 0;
}
