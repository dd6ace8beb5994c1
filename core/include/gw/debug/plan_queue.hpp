#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "gw/planner/external_planner.hpp"

namespace gw::debug {

// The external planner on a worker thread, so the UI never waits for it. The newest request
// wins: one submitted while another is pending replaces it (a slider dragged faster than the
// planner answers does not build a backlog). Starting the planner (its handshake) also happens on
// the worker. A fault stops the planner, keeps the last good result and waits for restart().
class PlanQueue {
 public:
  struct Request {
    std::shared_ptr<const Scene> scene;
    std::size_t frame = 0;
    model::InferenceSettings settings;
    float flow_t = 1.0f;
    std::uint64_t serial = 0;  // set by submit()
  };
  struct Result {
    Request request;
    model::Trace trace;
    model::ModelInputs inputs;
    double round_trip_ms = 0;
  };

  PlanQueue(std::string command, planner::PlannerOptions options);
  ~PlanQueue();
  PlanQueue(const PlanQueue&) = delete;
  PlanQueue& operator=(const PlanQueue&) = delete;

  // Queues `r` in place of any request not yet started; returns its serial.
  std::uint64_t submit(Request r);
  // The newest result finished since the last call, if any.
  std::optional<Result> take();
  // Waits until nothing is pending or running (or the timeout); true when idle.
  bool wait_idle(std::chrono::milliseconds timeout);

  // What the planner is doing, for the status line: "starting the planner…", "replanning… 23 ms",
  // or "" when idle.
  std::string activity() const;
  bool busy() const;
  bool in_flight() const;  // a request is with the planner now (not just waiting for it)
  // The last fault's one-line message ("" when none since the last restart).
  std::string fault() const;
  std::optional<planner::PlannerInfo> info() const;
  std::string name() const;
  const std::string& command() const { return command_; }
  int dropped() const;  // requests replaced before they started
  // Stops the planner and starts it again; the pending request (if any) then runs.
  void restart();

 private:
  void run();

  std::string command_;
  planner::PlannerOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::optional<Request> pending_;
  std::optional<Result> finished_;
  bool stop_ = false, restart_ = false, starting_ = true, working_ = false;
  bool stopped_ = false;  // the planner is down after a fault, until restart()
  std::chrono::steady_clock::time_point asked_at_;
  std::string fault_;
  std::optional<planner::PlannerInfo> info_;
  std::string name_;
  std::uint64_t next_serial_ = 1;
  int dropped_ = 0;
  std::thread worker_;
};

}  // namespace gw::debug
