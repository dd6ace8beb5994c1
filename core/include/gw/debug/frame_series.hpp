#pragma once

#include <atomic>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "gw/debug/frame_planner.hpp"

namespace gw::debug {

// Replans every frame of a scene with one set of parameters and keeps each frame's statistics,
// either on a worker thread (the UI polls progress) or on the caller's. With a time budget the
// run stops once it is spent (a snapshot of one frame must not wait minutes for 2,000 others);
// stopped_by_budget() then says so and the frames not done stay empty.
class FrameSeries {
 public:
  FrameSeries() = default;
  FrameSeries(const FrameSeries&) = delete;
  FrameSeries& operator=(const FrameSeries&) = delete;
  ~FrameSeries() { cancel(); }

  void start(std::shared_ptr<const Scene> scene, std::shared_ptr<const model::ModelWeights> w,
             const model::InferenceSettings& s, bool background, double time_budget_s = 0);
  void cancel();  // stops and joins a running worker; results so far are kept

  bool running() const { return running_.load(); }
  bool complete() const;   // every frame done for the settings below
  float progress() const;  // 0..1
  model::InferenceSettings settings() const;
  std::vector<FrameStats> results() const;  // one per frame; frames not done yet are empty plans
  std::vector<char> done_mask() const;
  int frames_done() const { return finished_.load(); }
  int frame_total() const { return total_; }
  bool stopped_by_budget() const { return stopped_by_budget_.load(); }
  double time_budget() const { return time_budget_s_; }

 private:
  void run(std::shared_ptr<const Scene> scene, std::shared_ptr<const model::ModelWeights> w,
           model::InferenceSettings s, double time_budget_s);

  mutable std::mutex mutex_;
  std::vector<FrameStats> stats_;
  std::vector<char> done_;
  model::InferenceSettings settings_;
  std::atomic<bool> running_{false}, stop_{false}, stopped_by_budget_{false};
  double time_budget_s_ = 0;
  std::atomic<int> finished_{0};
  int total_ = 0;
  std::thread worker_;
};

}  // namespace gw::debug
