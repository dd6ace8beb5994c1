#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "gw/debug/plan_backend.hpp"
#include "gw/model/model_inputs.hpp"
#include "gw/planner/child_process.hpp"
#include "gw/planner/planner_protocol.hpp"

namespace gw::planner {

// Why a request to the planner failed. Every fault leaves the planner stopped; restart() starts
// it again.
enum class FaultKind {
  Start,     // it could not be started, or it exited or answered wrongly during the handshake
  Exited,    // it exited (or crashed) while working on a request
  Timeout,   // no complete reply within the timeout
  Protocol,  // it wrote something that is not a protocol message, or a reply with bad tensors
  Refused    // it answered with an error message of its own (it keeps running)
};
std::string_view to_string(FaultKind k);

// One line: what happened, and the last lines the planner wrote on stderr.
class PlannerFault : public std::runtime_error {
 public:
  PlannerFault(FaultKind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  FaultKind kind() const { return kind_; }

 private:
  FaultKind kind_;
};

struct PlannerOptions {
  std::chrono::milliseconds timeout{10000};  // per request
  // For the handshake: a planner that loads a large network (or initialises a GPU) takes long to
  // start, and that says nothing about how long a request may take.
  std::chrono::milliseconds start_timeout{60000};
  std::size_t max_message_bytes = std::size_t{1} << 30;
};

// The user's planner as a child process speaking the protocol over its stdin and stdout.
// Not thread-safe: one request at a time (PlanQueue runs it off the UI thread).
class ExternalPlanner : public debug::PlanBackend {
 public:
  // Starts `command` with /bin/sh -c and does the handshake; throws PlannerFault(Start).
  ExternalPlanner(std::string command, PlannerOptions options = {});
  ~ExternalPlanner() override;

  void plan(const Scene& scene, std::size_t frame, const model::InferenceSettings& s) override;
  // The same at a flow time (sent as "flow_t"; a planner that does not accept it ignores it).
  void plan_at(const Scene& scene, std::size_t frame, const model::InferenceSettings& s,
               float flow_t);
  const model::Trace& trace() const override { return trace_; }
  double replan_ms() const override { return round_trip_ms_; }
  int horizon() const override { return info_.horizon; }
  std::string name() const override;

  const PlannerInfo& info() const { return info_; }
  const ReplyInfo& last_reply() const { return reply_; }
  const model::ModelInputs& inputs() const { return inputs_; }
  // Encoding the request and decoding the reply, in ms, for the last plan (the protocol's own
  // cost on our side; the rest of the round trip is pipes and the planner).
  double codec_ms() const { return codec_ms_; }
  bool running() const { return child_ != nullptr; }
  // The outputs to ask for (empty: everything the planner offers). Evaluation needs only
  // plan_traj and plan_prob.
  void set_wanted_outputs(std::set<std::string> want) { want_ = std::move(want); }
  const std::string& command() const { return command_; }
  // The start of a closed-loop run: a `reset` message to a planner that asked for one, and every
  // request after it says closed_loop (set_sim_time gives each its time). Throws PlannerFault.
  void begin_closed_loop(const Scene& scene, std::size_t start_frame, double step_dt,
                         bool reactive);
  void set_sim_time(double seconds) { context_.sim_time = seconds; }
  const RunContext& context() const { return context_; }
  // Stops the planner if it runs, starts it again and repeats the handshake (throws as the
  // constructor does).
  void restart();

 private:
  void start();
  [[noreturn]] void fail(FaultKind kind, const std::string& what);
  std::string exchange(const std::string& request, const char* during);

  std::string command_;
  PlannerOptions options_;
  std::unique_ptr<ChildProcess> child_;
  PlannerInfo info_;
  ReplyInfo reply_;
  model::ModelInputs inputs_;
  model::Trace trace_;
  std::set<std::string> want_;
  std::uint64_t next_id_ = 1;
  RunContext context_;
  bool handshake_done_ = false;
  double round_trip_ms_ = 0, codec_ms_ = 0;
};

}  // namespace gw::planner
