#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "gw/model/model_config.hpp"
#include "gw/model/model_inputs.hpp"
#include "gw/model/trace.hpp"
#include "gw/safetensors.hpp"
#include "gw/scene.hpp"
#include "gw/settings/settings_io.hpp"

// The external planner protocol, version 1 (docs/planner-protocol.md): every message either way is
// one safetensors blob; "gw.type" in its __metadata__ says what it is.
namespace gw::planner {

inline constexpr const char* kProtocolVersion = "1";

// Every setting a planner may accept, as the handshake names them: the settings table's accept
// names and flow_t.
inline const std::set<std::string>& known_settings() {
  return settings::accept_names();
}
// Every output tensor a reply may carry, with its shape (docs/planner-protocol.md).
inline const std::set<std::string>& known_outputs() {
  static const std::set<std::string> s{"plan_traj", "plan_prob",   "neighbours",  "ecig_attn",
                                       "alpha",     "motion_traj", "motion_prob", "w_steps"};
  return s;
}

// What the planner said about itself in the handshake.
struct PlannerInfo {
  std::string name, version;
  std::set<std::string> settings;         // of known_settings(); the others it ignores
  std::set<std::string> outputs;          // of known_outputs(); plan_traj always
  int history = model::Architecture{}.L;  // input history steps L it wants
  int map_points = model::Architecture{}.map_points;
  int horizon = model::Architecture{}.T;  // plan steps T it returns
  float step_seconds = model::Architecture{}.step_seconds;
  bool reset = false;  // it wants a `reset` message at the start of each closed-loop run
  bool accepts(const std::string& setting) const { return settings.count(setting) > 0; }
};

// What a reply said besides its tensors.
struct ReplyInfo {
  double compute_ms = -1;         // the planner's own time for the request, when it reports it
  std::set<std::string> outputs;  // the tensors it carried
  std::size_t bytes = 0;          // the message's size
};

// Where a request comes from: open loop (a recorded frame) or a closed-loop run, whose step and
// time it then carries (metadata `mode`, `step_dt`, `sim_time`).
struct RunContext {
  bool closed_loop = false;
  double step_dt = 0;   // seconds between simulation steps
  double sim_time = 0;  // seconds since the scene's first frame
};

std::string hello_message();
// The start of a closed-loop run (only to planners that declared `reset` in the handshake).
std::string reset_message(std::uint64_t id, const Scene& scene, std::size_t start_frame,
                          double step_dt, bool reactive);
// Checks the planner's answer to reset_message: `reset` with the same id; throws LoadError.
void parse_reset_reply(const SafeTensorsFile& reply, std::uint64_t id);
std::string bye_message();
// `reply` is the planner's first message; throws LoadError("planner handshake", FIELD, ...).
PlannerInfo parse_hello(const SafeTensorsFile& reply);

// The request for one frame: the model inputs (inputs.*), recorded features when the frame has
// them (features.*), and the settings, frame and agent ids in the metadata. `want` names the
// outputs the debugger will use (empty: all the planner offers); a planner may skip the others,
// which saves their copy through the pipe (about 5 us per kB here).
std::string plan_request(std::uint64_t id, const Scene& scene, std::size_t frame,
                         const model::ModelInputs& in, const model::InferenceSettings& s,
                         float flow_t, const std::set<std::string>& want = {},
                         const RunContext& context = {});

// Checks a reply against the request it answers (id, N agents, every shape) and fills `trace` with
// what it carries: the decoded plans and modes, the neighbour selection (recomputed distances; the
// slots as the planner chose them), attention and the solver states. What the planner did not send
// stays empty. Throws LoadError("planner reply", "TENSOR", ...) naming the tensor and the problem;
// a reply of type "error" throws with the planner's message.
ReplyInfo parse_plan_reply(const SafeTensorsFile& reply, std::uint64_t id,
                           const model::ModelInputs& in, const PlannerInfo& info,
                           model::Trace& trace);

}  // namespace gw::planner
