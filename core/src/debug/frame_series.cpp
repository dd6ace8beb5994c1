#include "gw/debug/frame_series.hpp"

#include <chrono>

namespace gw::debug {

void FrameSeries::start(std::shared_ptr<const Scene> scene,
                        std::shared_ptr<const model::ModelWeights> w,
                        const model::InferenceSettings& s, bool background, double time_budget_s) {
  cancel();
  {
    std::lock_guard lock(mutex_);
    stats_.assign(scene->frames.size(), FrameStats{});
    done_.assign(scene->frames.size(), 0);
    settings_ = s;
    total_ = static_cast<int>(scene->frames.size());
    finished_ = 0;
  }
  stop_ = false;
  stopped_by_budget_ = false;
  time_budget_s_ = time_budget_s;
  running_ = true;
  if (background) {
    worker_ = std::thread([this, scene, w, s, time_budget_s] { run(scene, w, s, time_budget_s); });
  } else {
    run(std::move(scene), std::move(w), s, time_budget_s);
  }
}

void FrameSeries::run(std::shared_ptr<const Scene> scene,
                      std::shared_ptr<const model::ModelWeights> w, model::InferenceSettings s,
                      double time_budget_s) {
  const auto start = std::chrono::steady_clock::now();
  FramePlanner planner(w);
  const int heads = w->config.arch.heads;
  for (std::size_t k = 0; k < scene->frames.size() && !stop_; ++k) {
    const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - start;
    if (time_budget_s > 0 && spent.count() > time_budget_s) {
      stopped_by_budget_ = true;
      break;
    }
    planner.plan(*scene, k, s);
    FrameStats st = frame_stats(*scene, k, planner.trace(), heads);
    std::lock_guard lock(mutex_);
    stats_[k] = std::move(st);
    done_[k] = 1;
    ++finished_;
  }
  running_ = false;
}

void FrameSeries::cancel() {
  stop_ = true;
  if (worker_.joinable()) worker_.join();
  running_ = false;
}

bool FrameSeries::complete() const {
  return total_ > 0 && finished_.load() == total_;
}

float FrameSeries::progress() const {
  return total_ > 0 ? static_cast<float>(finished_.load()) / total_ : 0.0f;
}

model::InferenceSettings FrameSeries::settings() const {
  std::lock_guard lock(mutex_);
  return settings_;
}

std::vector<FrameStats> FrameSeries::results() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

std::vector<char> FrameSeries::done_mask() const {
  std::lock_guard lock(mutex_);
  return done_;
}

}  // namespace gw::debug
