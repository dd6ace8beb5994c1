#include "gw/planner/external_planner.hpp"

#include <unistd.h>

#include <cstring>

#include "gw/json_input.hpp"
#include "gw/load_error.hpp"

namespace gw::planner {

namespace {

constexpr std::uint64_t kMaxHeaderBytes = 16u << 20;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

std::uint64_t little_endian_u64(const std::string& b) {
  std::uint64_t v = 0;
  for (int i = 7; i >= 0; --i)
    v = (v << 8) | static_cast<unsigned char>(b[static_cast<std::size_t>(i)]);
  return v;
}

// The data size a safetensors header announces: the largest end offset of its tensors.
std::uint64_t data_bytes(const nlohmann::json& header) {
  std::uint64_t end = 0;
  for (const auto& [name, entry] : header.items()) {
    if (name == "__metadata__") continue;
    if (!entry.is_object() || !entry.contains("data_offsets") ||
        !entry["data_offsets"].is_array() || entry["data_offsets"].size() != 2 ||
        !entry["data_offsets"][1].is_number_unsigned()) {
      throw LoadError("planner reply", name, "data_offsets: expected [begin, end]");
    }
    end = std::max(end, entry["data_offsets"][1].get<std::uint64_t>());
  }
  return end;
}

}  // namespace

std::string_view to_string(FaultKind k) {
  switch (k) {
    case FaultKind::Start:
      return "start";
    case FaultKind::Exited:
      return "exited";
    case FaultKind::Timeout:
      return "timeout";
    case FaultKind::Protocol:
      return "protocol";
    case FaultKind::Refused:
      return "refused";
  }
  return "?";
}

ExternalPlanner::ExternalPlanner(std::string command, PlannerOptions options)
    : command_(std::move(command)), options_(options) {
  start();
}

ExternalPlanner::~ExternalPlanner() {
  if (!child_) return;
  bool timed_out = false;
  child_->write_all(bye_message(), Clock::now() + std::chrono::milliseconds(200), timed_out);
  child_->close_and_wait(std::chrono::milliseconds(500));
}

std::string ExternalPlanner::name() const {
  return info_.version.empty() ? info_.name : info_.name + " " + info_.version;
}

void ExternalPlanner::restart() {
  child_.reset();
  handshake_done_ = false;
  start();
}

void ExternalPlanner::start() {
  try {
    child_ = std::make_unique<ChildProcess>(command_);
  } catch (const std::exception& e) {
    throw PlannerFault(FaultKind::Start, "planner '" + printable(command_) + "': " + e.what());
  }
  const std::string reply = exchange(hello_message(), "during the handshake");
  try {
    info_ = parse_hello(SafeTensorsFile::parse(FileBytes::of("planner handshake", reply)));
  } catch (const LoadError& e) {
    fail(FaultKind::Start, e.what());
  }
  handshake_done_ = true;
}

void ExternalPlanner::fail(FaultKind kind, const std::string& what) {
  // After the handshake the planner has a name, which reads better than its command line.
  const std::string who = handshake_done_ ? name() : command_;
  std::string line = "planner '" + printable(who, 80) + "': " + what;
  if (child_) {
    if (kind != FaultKind::Refused) child_->kill_now();
    // A refusal carries the planner's own message; for the rest, its last words on stderr.
    const std::string tail = kind == FaultKind::Refused ? "" : child_->stderr_tail();
    if (!tail.empty()) line += "; its stderr: " + printable(tail, 160);
    if (kind != FaultKind::Refused) child_.reset();
  }
  throw PlannerFault(kind, line);
}

std::string ExternalPlanner::exchange(const std::string& request, const char* during) {
  if (!child_) fail(FaultKind::Exited, "is not running (restart it)");
  const bool handshake = std::strcmp(during, "during the handshake") == 0;
  // Anything that goes wrong before the handshake is done is a failure to start.
  const FaultKind exited = handshake ? FaultKind::Start : FaultKind::Exited;
  const FaultKind late = handshake ? FaultKind::Start : FaultKind::Timeout;
  const auto limit = handshake ? options_.start_timeout : options_.timeout;
  const auto deadline = Clock::now() + limit;
  const std::string timeout_text =
      "no reply within " + std::to_string(limit.count()) + " ms " + during;
  auto gone = [&]() -> std::string {
    // Give a crashing child a moment to be reaped, so the message says how it ended.
    for (int i = 0; i < 50 && child_->running(); ++i) ::usleep(2000);
    return child_->exit_description() + " " + during;
  };
  bool timed_out = false;
  if (!child_->write_all(request, deadline, timed_out))
    fail(timed_out ? late : exited, timed_out ? timeout_text : gone());

  std::string prefix, header, data;
  if (!child_->read_exact(8, prefix, deadline, timed_out))
    fail(timed_out ? late : exited, timed_out ? timeout_text : gone());
  const std::uint64_t n = little_endian_u64(prefix);
  if (n < 2 || n > kMaxHeaderBytes) {
    fail(handshake ? FaultKind::Start : FaultKind::Protocol,
         std::string("wrote something on stdout that is not a protocol message ") + during +
             " (it begins \"" + printable(prefix, 8) +
             "\"; a planner must print its logs on stderr)");
  }
  if (!child_->read_exact(n, header, deadline, timed_out))
    fail(timed_out ? late : FaultKind::Protocol,
         timed_out ? timeout_text
                   : "a truncated message " + std::string(during) + " (" + gone() + ")");
  std::uint64_t body = 0;
  try {
    body = data_bytes(parse_json_input(header, "planner reply", "header"));
  } catch (const LoadError& e) {
    fail(handshake ? FaultKind::Start : FaultKind::Protocol, e.what());
  }
  if (body > options_.max_message_bytes - n - 8)
    fail(FaultKind::Protocol,
         "announced a message of " + std::to_string(body) + " bytes, more than the limit");
  if (!child_->read_exact(body, data, deadline, timed_out))
    fail(timed_out ? late : FaultKind::Protocol,
         timed_out ? timeout_text
                   : "a truncated message " + std::string(during) + " (" + gone() + ")");
  return prefix + header + data;
}

void ExternalPlanner::begin_closed_loop(const Scene& scene, std::size_t start_frame, double step_dt,
                                        bool reactive) {
  context_ = {true, step_dt, static_cast<double>(start_frame) * scene.period};
  if (!info_.reset) return;
  const std::uint64_t id = next_id_++;
  const std::string reply =
      exchange(reset_message(id, scene, start_frame, step_dt, reactive), "while resetting");
  try {
    parse_reset_reply(SafeTensorsFile::parse(FileBytes::of("planner reply", reply)), id);
  } catch (const LoadError& e) {
    const bool refused = std::string(e.what()).find("failed to reset") != std::string::npos;
    fail(refused ? FaultKind::Refused : FaultKind::Protocol, e.what());
  }
}

void ExternalPlanner::plan(const Scene& scene, std::size_t frame,
                           const model::InferenceSettings& s) {
  plan_at(scene, frame, s, 1.0f);
}

void ExternalPlanner::plan_at(const Scene& scene, std::size_t frame,
                              const model::InferenceSettings& s, float flow_t) {
  model::Architecture arch;
  arch.L = info_.history;
  arch.map_points = info_.map_points;
  model::ModelInputs inputs = model::build_model_inputs(scene, frame, arch);
  const auto t0 = Clock::now();
  const std::uint64_t id = next_id_++;
  const std::string request = plan_request(id, scene, frame, inputs, s, flow_t, want_, context_);
  double codec = ms_since(t0);
  const auto t1 = Clock::now();
  const std::string reply = exchange(request, "while planning");
  const double exchange_ms = ms_since(t1);
  const auto t2 = Clock::now();
  // Parsed aside, so that a bad reply leaves the last good plan in place.
  model::Trace fresh;
  ReplyInfo info;
  try {
    info = parse_plan_reply(SafeTensorsFile::parse(FileBytes::of("planner reply", reply)), id,
                            inputs, info_, fresh);
  } catch (const LoadError& e) {
    const bool refused = std::string(e.what()).find("the planner failed: ") != std::string::npos;
    fail(refused ? FaultKind::Refused : FaultKind::Protocol,
         std::string(e.what()) + " (frame " + std::to_string(frame) + ")");
  }
  codec += ms_since(t2);
  trace_ = std::move(fresh);
  inputs_ = std::move(inputs);
  reply_ = std::move(info);
  codec_ms_ = codec;
  round_trip_ms_ = codec + exchange_ms;
}

}  // namespace gw::planner
