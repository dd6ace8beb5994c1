#include "gw/debug/frame_series.hpp"

#include "gw/map/road_map.hpp"
#include "gw/score/driving_score.hpp"
#include "gw/score/logged_ego.hpp"

#include <chrono>

namespace gw::debug {

FrameSeries::~FrameSeries() {
  cancel();
  for (auto& r : runs_) {
    if (r->thread.joinable()) r->thread.join();
  }
}

void FrameSeries::start(std::shared_ptr<const Scene> scene,
                        std::shared_ptr<const model::ModelWeights> w,
                        const model::InferenceSettings& s, bool background, double time_budget_s) {
  start(
      std::move(scene), [w] { return std::make_unique<FramePlanner>(w); }, s, background,
      time_budget_s);
}

void FrameSeries::start(std::shared_ptr<const Scene> scene, Backend make,
                        const model::InferenceSettings& s, bool background, double time_budget_s) {
  cancel();
  join_finished_runs();
  std::uint64_t generation = 0;
  {
    std::lock_guard lock(mutex_);
    stats_.assign(scene->frames.size(), FrameStats{});
    done_.assign(scene->frames.size(), 0);
    settings_ = s;
    total_ = static_cast<int>(scene->frames.size());
    finished_ = 0;
    error_.clear();
    generation = ++generation_;
  }
  stopped_by_budget_ = false;
  time_budget_s_ = time_budget_s;
  running_ = true;
  runs_.push_back(std::make_unique<Run>());
  Run* r = runs_.back().get();
  const bool scored = driving_score_;
  if (background) {
    r->thread =
        std::thread([this, scene, make = std::move(make), s, time_budget_s, generation, r, scored] {
          run(scene, make, s, time_budget_s, generation, r, scored);
        });
  } else {
    run(std::move(scene), std::move(make), s, time_budget_s, generation, r, scored);
  }
}

void FrameSeries::run(std::shared_ptr<const Scene> scene, Backend make, model::InferenceSettings s,
                      double time_budget_s, std::uint64_t generation, Run* r, bool scored) {
  const auto start = std::chrono::steady_clock::now();
  // Only the current run may touch the results.
  auto current = [&] { return generation == generation_; };
  try {
    const std::unique_ptr<PlanBackend> planner = make();
    // The driving score rides along: the map once, each frame's tracked plan kept for the next
    // frame's extended comfort.
    const std::optional<map::RoadMap> road =
        scored ? std::optional<map::RoadMap>(std::in_place, *scene) : std::nullopt;
    sim::EgoTrajectory previous_tracked;
    for (std::size_t k = 0; k < scene->frames.size() && !r->stop; ++k) {
      const std::chrono::duration<double> spent = std::chrono::steady_clock::now() - start;
      if (time_budget_s > 0 && spent.count() > time_budget_s) {
        std::lock_guard lock(mutex_);
        if (current()) stopped_by_budget_ = true;
        break;
      }
      FrameStats st;
      planner->plan(*scene, k, s);
      const model::Trace& tr = planner->trace();
      if (const auto M_ego = tr.decoded.plan_traj.rows(); M_ego > 0)
        st = frame_stats(*scene, k, tr, static_cast<int>(tr.ecig_attn.rows() / M_ego), s);
      sim::EgoTrajectory tracked;
      if (road && !st.chosen_plan.empty() && score::scores_frame(*scene, k)) {
        const score::FrameScorer scorer(*scene, k, *road);
        const double interval =
            k > 0 ? scene->frames[k].timestamp - scene->frames[k - 1].timestamp : 0;
        score::PlanScore p =
            scorer.score(score::plan_poses(st.chosen_plan),
                         previous_tracked.empty() ? nullptr : &previous_tracked, interval);
        st.pdms = p.pdms;
        st.epdms = p.epdms;
        for (const score::SubScoreValue& v : p.sub) {
          if (v.value && *v.value < 1 && !v.why.empty()) {
            st.score_reason = v.why;
            break;
          }
        }
        tracked = std::move(p.simulated);
      }
      previous_tracked = std::move(tracked);
      std::lock_guard lock(mutex_);
      if (!current()) break;
      stats_[k] = std::move(st);
      done_[k] = 1;
      ++finished_;
    }
  } catch (const std::exception& e) {
    std::lock_guard lock(mutex_);
    if (current()) error_ = e.what();
  }
  {
    std::lock_guard lock(mutex_);
    if (current()) running_ = false;
  }
  r->finished = true;
}

void FrameSeries::cancel() {
  std::lock_guard lock(mutex_);
  if (!runs_.empty()) runs_.back()->stop = true;
  ++generation_;  // whatever the stopped run still computes is dropped
  running_ = false;
}

bool FrameSeries::busy() {
  join_finished_runs();
  return !runs_.empty();
}

void FrameSeries::join_finished_runs() {
  for (auto it = runs_.begin(); it != runs_.end();) {
    if ((*it)->finished && (*it)->thread.joinable()) (*it)->thread.join();
    if ((*it)->finished) {
      it = runs_.erase(it);
    } else {
      ++it;
    }
  }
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

std::optional<FrameStats> FrameSeries::result(std::size_t k) const {
  std::lock_guard lock(mutex_);
  if (k >= stats_.size() || k >= done_.size() || !done_[k]) return std::nullopt;
  return stats_[k];
}

std::vector<FrameStats> FrameSeries::results() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

std::vector<char> FrameSeries::done_mask() const {
  std::lock_guard lock(mutex_);
  return done_;
}

std::string FrameSeries::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

}  // namespace gw::debug
