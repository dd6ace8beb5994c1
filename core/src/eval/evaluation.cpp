#include "gw/eval/evaluation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <thread>

#include "gw/debug/frame_planner.hpp"
#include "gw/debug/recorded_plan.hpp"
#include "gw/median.hpp"
#include "gw/metrics/planning_metrics.hpp"

namespace gw::eval {

namespace {

struct FrameRef {
  std::size_t scene, frame;
};

std::vector<FrameRef> all_frames(const std::vector<Scene>& scenes) {
  std::vector<FrameRef> refs;
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    for (std::size_t k = 0; k < scenes[s].frames.size(); ++k) refs.push_back({s, k});
  }
  return refs;
}

double common_period(const std::vector<Scene>& scenes) {
  if (scenes.empty()) throw std::invalid_argument("no scenes to evaluate");
  const double p = scenes.front().period;
  for (const Scene& s : scenes) {
    if (std::abs(s.period - p) > 1e-9) {
      throw std::invalid_argument("scene '" + s.name + "' has period " + std::to_string(s.period) +
                                  " s, '" + scenes.front().name + "' " + std::to_string(p) +
                                  " s: evaluate scenes of one period together");
    }
  }
  return p;
}

// Which frame of which row a result is.
void name_result(FrameResult& r, const std::vector<Scene>& scenes, const FrameRef& ref,
                 const std::string& method, const std::string& settings) {
  r.method = method;
  r.settings = settings;
  r.scene = scenes[ref.scene].name;
  r.frame = ref.frame;
  r.timestamp = scenes[ref.scene].frames[ref.frame].timestamp;
}

// Scores a plan into its frame's result: metrics and the collision partner.
void score(FrameResult& r, const Scene& s, std::size_t frame, const std::vector<Point2>& plan) {
  r.metrics = metrics::evaluate_plan(s, frame, plan);
  if (r.metrics) note_partner(r, s, frame, plan);
}

// The table row from the frames' results: the one path from per-frame rows to the aggregate.
EvalRow summarise(const std::vector<Scene>& scenes, const std::string& method,
                  const std::vector<FrameResult>& per_frame) {
  metrics::HorizonAccumulator acc(common_period(scenes));
  for (const FrameResult& r : per_frame) {
    if (r.metrics) acc.add(*r.metrics);
  }
  EvalRow row;
  row.method = method;
  row.scenes = static_cast<int>(scenes.size());
  row.frames = acc.frames();
  for (int h = 1; h <= 6; ++h) {
    row.l2[static_cast<std::size_t>(h - 1)] = acc.l2_at(h);
    row.collision[static_cast<std::size_t>(h - 1)] = acc.collision_percent_at(h);
    row.l2_avg += acc.l2_at(h) / 6;
    row.collision_avg += acc.collision_percent_at(h) / 6;
  }
  return row;
}

}  // namespace

int evaluable_frames(const std::vector<Scene>& scenes, int steps) {
  int n = 0;
  for (const Scene& s : scenes) {
    for (const Frame& f : s.frames) n += static_cast<int>(f.ego.future.size()) >= steps;
  }
  return n;
}

EvalRow evaluate_constant_velocity(const std::vector<Scene>& scenes, const Progress& progress,
                                   std::vector<FrameResult>* frames) {
  const auto refs = all_frames(scenes);
  std::vector<FrameResult> per_frame;
  for (std::size_t i = 0; i < refs.size(); ++i) {
    const Scene& s = scenes[refs[i].scene];
    FrameResult& r = per_frame.emplace_back();
    name_result(r, scenes, refs[i], "constant velocity", "");
    score(r, s, refs[i].frame, metrics::constant_velocity_plan(s, refs[i].frame));
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(refs.size()));
  }
  EvalRow row = summarise(scenes, "constant velocity", per_frame);
  if (frames) frames->insert(frames->end(), per_frame.begin(), per_frame.end());
  return row;
}

EvalRow evaluate_recorded(const std::vector<Scene>& scenes, const Progress& progress,
                          std::vector<FrameResult>* frames) {
  const auto refs = all_frames(scenes);
  std::vector<FrameResult> per_frame;
  for (std::size_t i = 0; i < refs.size(); ++i) {
    const Scene& s = scenes[refs[i].scene];
    FrameResult& r = per_frame.emplace_back();
    name_result(r, scenes, refs[i], "recorded", "");
    if (const auto plan = debug::recorded_plan(s, refs[i].frame)) {
      score(r, s, refs[i].frame, plan->chosen_plan());
      r.chosen_mode = plan->chosen;
      if (plan->chosen < static_cast<int>(plan->confidence.size()))
        r.confidence = plan->confidence[static_cast<std::size_t>(plan->chosen)];
    }
    if (progress) progress(static_cast<int>(i + 1), static_cast<int>(refs.size()));
  }
  EvalRow row = summarise(scenes, "recorded", per_frame);
  if (frames) frames->insert(frames->end(), per_frame.begin(), per_frame.end());
  return row;
}

EvalRow evaluate_model(const std::vector<Scene>& scenes,
                       std::shared_ptr<const model::ModelWeights> weights,
                       const model::InferenceSettings& settings, const std::string& method,
                       int jobs, const Progress& progress, std::vector<FrameResult>* frames) {
  return evaluate_backend(
      scenes, [&] { return std::make_unique<debug::FramePlanner>(weights); }, settings, method,
      jobs, progress, frames);
}

EvalRow evaluate_backend(const std::vector<Scene>& scenes, const BackendFactory& make,
                         const model::InferenceSettings& settings, const std::string& method,
                         int jobs, const Progress& progress, std::vector<FrameResult>* frames) {
  if (auto p = settings.problem(); !p.empty()) throw std::invalid_argument(method + ": " + p);
  common_period(scenes);
  const auto refs = all_frames(scenes);
  std::vector<FrameResult> per_frame(refs.size());
  std::vector<double> times(refs.size(), -1.0);
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  std::string name = method;
  auto worker = [&](bool reports) {
    try {
      const std::unique_ptr<debug::PlanBackend> planner = make();
      if (reports && name.empty()) name = planner->name();
      const int T = planner->horizon();
      for (std::size_t i = next++; i < refs.size() && !failed; i = next++) {
        const Scene& s = scenes[refs[i].scene];
        const std::size_t k = refs[i].frame;
        ++done;
        if (static_cast<int>(s.frames[k].ego.future.size()) < T) continue;  // skipped by metrics
        planner->plan(s, k, settings);
        times[i] = planner->replan_ms();  // the head's replan (features excluded), or a round trip
        const auto& d = planner->trace().decoded;
        if (const std::string bad = debug::non_finite_output(d); !bad.empty()) {
          throw std::runtime_error((s.json_path.empty() ? s.name : s.json_path) + ": frame " +
                                   std::to_string(k) + ": the model's output is not finite (" +
                                   bad + ") with " + debug::describe_settings(settings));
        }
        FrameResult& r = per_frame[i];
        score(r, s, k, debug::plan_points(d, d.chosen_mode));
        r.chosen_mode = d.chosen_mode;
        r.confidence = d.plan_prob(d.chosen_mode);
        r.replan_ms = times[i];
        if (reports && progress) progress(done, static_cast<int>(refs.size()));
      }
    } catch (...) {
      if (!failed.exchange(true)) error = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::max(1, jobs); ++j) threads.emplace_back(worker, false);
  worker(true);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  if (progress) progress(static_cast<int>(refs.size()), static_cast<int>(refs.size()));
  // The row's name is known once a backend started (its name()); the workers filled the rest.
  const std::string described = debug::describe_settings(settings);
  for (std::size_t i = 0; i < refs.size(); ++i)
    name_result(per_frame[i], scenes, refs[i], name, described);
  EvalRow row = summarise(scenes, name, per_frame);
  if (frames) frames->insert(frames->end(), per_frame.begin(), per_frame.end());
  std::vector<double> measured;
  for (double t : times) {
    if (t >= 0) measured.push_back(t);
  }
  row.replan_ms = median(measured);
  return row;
}

}  // namespace gw::eval
