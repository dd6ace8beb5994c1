#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "gw/debug/frame_planner.hpp"
#include "gw/debug/plan_backend.hpp"

namespace gw::debug {

// Replans every frame of a scene with one set of parameters and keeps each frame's statistics,
// either on a worker thread (the UI polls progress) or on the caller's. With a time budget the
// run stops once it is spent (a snapshot of one frame must not wait minutes for 2,000 others);
// stopped_by_budget() then says so and the frames not done stay empty.
//
// Restarting never waits for the previous run: it is told to stop and left to finish its frame on
// its own thread (an external planner's request can take its timeout), and what it still
// computes is dropped. The destructor joins every run.
class FrameSeries {
 public:
  FrameSeries() = default;
  FrameSeries(const FrameSeries&) = delete;
  FrameSeries& operator=(const FrameSeries&) = delete;
  ~FrameSeries();

  using Backend = std::function<std::unique_ptr<PlanBackend>()>;
  void start(std::shared_ptr<const Scene> scene, std::shared_ptr<const model::ModelWeights> w,
             const model::InferenceSettings& s, bool background, double time_budget_s = 0);
  // The same with any plan source: `make` runs on the worker and gives the backend that plans
  // every frame (an external planner: its own process, so the live view's planner stays free).
  // A frame the backend has no plan for (a recording without one) stays an empty plan.
  void start(std::shared_ptr<const Scene> scene, Backend make, const model::InferenceSettings& s,
             bool background, double time_budget_s = 0);
  // Whether the runs started from now on score each frame's plan with NAVSIM's driving score
  // (FrameStats::pdms, about 4 ms a frame; off by default).
  void set_driving_score(bool on) { driving_score_ = on; }
  bool driving_score() const { return driving_score_; }
  // Why the run stopped early ("" when it did not): the backend failed (a planner fault).
  std::string error() const;
  void cancel();  // stops the run; results so far are kept, nothing later is added
  // Whether any run, the current or a cancelled one, is still working (a cancelled one finishes
  // its frame, or an external planner's start, on its own thread).
  bool busy();

  bool running() const { return running_.load(); }
  bool complete() const;   // every frame done for the settings below
  float progress() const;  // 0..1
  model::InferenceSettings settings() const;
  std::vector<FrameStats> results() const;  // one per frame; frames not done yet are empty plans
  // Frame k's, when it is done (cheaper than results() for one frame).
  std::optional<FrameStats> result(std::size_t k) const;
  std::vector<char> done_mask() const;
  int frames_done() const { return finished_.load(); }
  int frame_total() const { return total_; }
  bool stopped_by_budget() const { return stopped_by_budget_.load(); }
  double time_budget() const { return time_budget_s_; }

 private:
  struct Run {
    std::thread thread;
    std::atomic<bool> stop{false}, finished{false};
  };
  void run(std::shared_ptr<const Scene> scene, Backend make, model::InferenceSettings s,
           double time_budget_s, std::uint64_t generation, Run* r, bool scored);
  void join_finished_runs();

  mutable std::mutex mutex_;
  std::vector<FrameStats> stats_;
  std::vector<char> done_;
  model::InferenceSettings settings_;
  std::atomic<bool> running_{false}, stopped_by_budget_{false};
  bool driving_score_ = false;
  double time_budget_s_ = 0;
  std::atomic<int> finished_{0};
  int total_ = 0;
  std::string error_;
  std::uint64_t generation_ = 0;            // the current run's; older runs' results are dropped
  std::vector<std::unique_ptr<Run>> runs_;  // the current one last
};

}  // namespace gw::debug
