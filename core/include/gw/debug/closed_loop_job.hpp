#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "gw/closedloop/closed_loop_score.hpp"
#include "gw/closedloop/simulation.hpp"
#include "gw/model/model_config.hpp"
#include "gw/model/model_weights.hpp"
#include "gw/scene.hpp"

namespace gw::debug {

// Who drives a run started from the window.
enum class ClosedLoopDriver { Model, ConstantVelocity, PdmClosed, Human };
std::string_view to_string(ClosedLoopDriver d);

// A closed-loop run computed off the UI thread (the Closed loop panel): start() runs it on a
// worker, progress() and running() say how far it is, cancel() stops it at the next step. When it
// is done, result() is the run as a scene (closedloop::run_scene, recorded plans included) and
// score() its score; error() says why there is none. Starting again cancels the run before.
class ClosedLoopJob {
 public:
  struct Request {
    std::shared_ptr<const Scene> scene;
    std::shared_ptr<const model::ModelWeights> weights;  // ClosedLoopDriver::Model
    model::InferenceSettings settings;
    ClosedLoopDriver driver = ClosedLoopDriver::Model;
    closedloop::ClosedLoopOptions options;
  };

  ClosedLoopJob() = default;
  ~ClosedLoopJob();
  ClosedLoopJob(const ClosedLoopJob&) = delete;
  ClosedLoopJob& operator=(const ClosedLoopJob&) = delete;

  void start(Request request);
  void cancel();
  bool running() const { return running_.load(); }
  double progress() const { return progress_.load(); }
  // Changes when a run finishes (or fails, or is cancelled).
  std::uint64_t serial() const { return serial_.load(); }
  // Blocks until the run in flight is over (tests and snapshots).
  void wait();

  std::shared_ptr<const Scene> result() const;
  std::optional<closedloop::ClosedLoopScore> score() const;
  std::string error() const;
  const Request* request() const { return request_ ? &*request_ : nullptr; }

 private:
  void join();
  std::thread worker_;
  std::atomic<bool> running_{false}, cancel_{false};
  std::atomic<double> progress_{0};
  std::atomic<std::uint64_t> serial_{0};
  mutable std::mutex mutex_;
  std::optional<Request> request_;
  std::shared_ptr<const Scene> result_;
  std::optional<closedloop::ClosedLoopScore> score_;
  std::string error_;
};

}  // namespace gw::debug
