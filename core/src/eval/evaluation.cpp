#include "gw/eval/evaluation.hpp"
#include "gw/settings/settings_io.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <optional>
#include <set>
#include <stdexcept>
#include <thread>

#include "gw/debug/frame_planner.hpp"
#include "gw/debug/recorded_plan.hpp"
#include "gw/map/road_map.hpp"
#include "gw/median.hpp"
#include "gw/metrics/planning_metrics.hpp"
#include "gw/score/comfort.hpp"
#include "gw/score/logged_ego.hpp"
#include "gw/score/score_reasons.hpp"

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

// The scenes' maps for the driving score (eval --score navsim), built once per evaluation.
class ScoreMaps {
 public:
  ScoreMaps(const std::vector<Scene>& scenes, bool wanted) {
    if (!wanted) return;
    for (const Scene& s : scenes) maps_.push_back(std::make_unique<map::RoadMap>(s));
  }
  const map::RoadMap* of(std::size_t scene) const {
    return maps_.empty() ? nullptr : maps_[scene].get();
  }

 private:
  std::vector<std::unique_ptr<map::RoadMap>> maps_;
};

void keep_driving_score(FrameResult& r, const score::PlanScore& p) {
  r.driving = driving_scores(p);
  r.tracked = std::make_shared<const sim::EgoTrajectory>(p.simulated);
}

// Scores a plan into its frame's result: metrics and the collision partner, and with a map NAVSIM's
// driving score of `poses` (the plan's points with headings; derived from them when empty).
void score(FrameResult& r, const Scene& s, std::size_t frame, const std::vector<Point2>& plan,
           const map::RoadMap* map, const std::vector<Pose>& poses = {}) {
  if (const auto m = metrics::evaluate_plan(s, frame, plan)) {
    r.scores = horizon_scores(*m, s.period);
    note_partner(r, s, frame, plan);
  }
  if (map && score::scores_frame(s, frame) && !plan.empty()) {
    const score::FrameScorer scorer(s, frame, *map);
    keep_driving_score(r, scorer.score(poses.empty() ? score::plan_poses(plan) : poses));
  }
}

// Extended comfort needs the plan of the frame before: once a scene's frames are all done, each
// frame's tracked plan is compared with its predecessor's, and let go.
void add_extended_comfort(std::vector<FrameResult>::iterator begin,
                          std::vector<FrameResult>::iterator end) {
  for (auto it = begin; it != end; ++it) {
    if (it == begin || !it->driving || !it->tracked) continue;
    const FrameResult& before = *(it - 1);
    const double interval = it->timestamp - before.timestamp;
    if (!before.tracked || before.frame + 1 != it->frame || !(interval > 0 && interval < 0.55))
      continue;
    const int offset = static_cast<int>(std::lround(interval / score::kScoreDt));
    const auto ec = score::extended_comfort(*it->tracked, *before.tracked, offset, score::kScoreDt);
    set_extended_comfort(*it->driving, ec.comfortable,
                         ec.comfortable ? "" : score::extended_comfort_reason(ec));
  }
  for (auto it = begin; it != end; ++it) it->tracked.reset();
}

// Tells hooks.scene_done about each scene whose last frame is done, in any order of frames.
class SceneCompletion {
 public:
  SceneCompletion(const std::vector<Scene>& scenes, std::vector<FrameResult>& results,
                  const SceneDone& done)
      : results_(results), done_(done), remaining_(scenes.size()), first_(scenes.size() + 1) {
    for (std::size_t s = 0; s < scenes.size(); ++s) {
      first_[s + 1] = first_[s] + scenes[s].frames.size();
      remaining_[s] = scenes[s].frames.size();
      if (remaining_[s] == 0) report(s);
    }
  }

  // After a result of scene `s` was written.
  void frame_done(std::size_t s) {
    if (remaining_[s].fetch_sub(1) == 1) report(s);
  }

 private:
  void report(std::size_t s) {
    const auto at = [&](std::size_t i) {
      return results_.begin() + static_cast<std::ptrdiff_t>(i);
    };
    add_extended_comfort(at(first_[s]), at(first_[s + 1]));
    if (!done_) return;
    const std::vector<FrameResult> unit(at(first_[s]), at(first_[s + 1]));
    std::lock_guard lock(mutex_);
    done_(s, unit);
  }

  std::vector<FrameResult>& results_;
  const SceneDone& done_;
  std::vector<std::atomic<std::size_t>> remaining_;
  std::vector<std::size_t> first_;  // scene s's results are [first_[s], first_[s + 1])
  std::mutex mutex_;
};

// Frame by frame on this thread: the baselines.
template <class Plan>
EvalRow evaluate_in_turn(const std::vector<Scene>& scenes, const std::string& method,
                         const EvalHooks& hooks, Plan plan_and_score) {
  common_period(scenes);
  const ScoreMaps maps(scenes, hooks.score_navsim);
  const auto refs = all_frames(scenes);
  std::vector<FrameResult> per_frame(refs.size());
  SceneCompletion completion(scenes, per_frame, hooks.scene_done);
  for (std::size_t i = 0; i < refs.size(); ++i) {
    FrameResult& r = per_frame[i];
    name_result(r, scenes, refs[i], method, "");
    plan_and_score(r, scenes[refs[i].scene], refs[i].frame, maps.of(refs[i].scene));
    completion.frame_done(refs[i].scene);
    if (hooks.progress) hooks.progress(static_cast<int>(i + 1), static_cast<int>(refs.size()));
  }
  if (hooks.frames) hooks.frames->insert(hooks.frames->end(), per_frame.begin(), per_frame.end());
  return summarise(method, per_frame);
}

}  // namespace

EvalRow summarise(const std::string& method, const std::vector<FrameResult>& results) {
  std::array<double, 6> l2_sum{}, col_sum{}, moving_sum{}, static_sum{};
  std::array<bool, 6> covered{};
  std::set<std::string> scenes;
  std::vector<double> times;
  int frames = 0;
  for (const FrameResult& r : results) {
    scenes.insert(r.scene);
    if (std::isfinite(r.replan_ms)) times.push_back(r.replan_ms);
    if (!r.scores) continue;
    ++frames;
    for (std::size_t h = 0; h < 6; ++h) {
      if (!std::isfinite(r.scores->l2[h])) continue;
      covered[h] = true;
      l2_sum[h] += r.scores->l2[h];
      col_sum[h] += r.scores->collision[h];
      moving_sum[h] += r.scores->collision_moving[h];
      static_sum[h] += r.scores->collision_static[h];
    }
  }
  EvalRow row;
  row.method = method;
  row.scenes = static_cast<int>(scenes.size());
  row.frames = frames;
  for (std::size_t h = 0; h < 6; ++h) {
    const bool some = frames > 0 && covered[h];
    row.l2[h] = some ? l2_sum[h] / frames : std::nan("");
    row.collision[h] = some ? 100.0 * col_sum[h] / frames : std::nan("");
    row.collision_moving[h] = some ? 100.0 * moving_sum[h] / frames : std::nan("");
    row.collision_static[h] = some ? 100.0 * static_sum[h] / frames : std::nan("");
    row.l2_avg += row.l2[h] / 6;
    row.collision_avg += row.collision[h] / 6;
    row.collision_moving_avg += row.collision_moving[h] / 6;
    row.collision_static_avg += row.collision_static[h] / 6;
  }
  row.replan_ms = median(times);
  std::vector<const DrivingScores*> driving;
  for (const FrameResult& r : results) {
    if (r.driving) driving.push_back(&*r.driving);
  }
  row.driving = driving_means(driving);
  return row;
}

int evaluable_frames(const std::vector<Scene>& scenes, int steps) {
  int n = 0;
  for (const Scene& s : scenes) {
    for (const Frame& f : s.frames) n += static_cast<int>(f.ego.future.size()) >= steps;
  }
  return n;
}

GroundTruthOverlaps ground_truth_overlaps(const std::vector<Scene>& scenes) {
  GroundTruthOverlaps g;
  for (const Scene& s : scenes) {
    for (std::size_t k = 0; k < s.frames.size(); ++k) {
      // The plan does not matter here: gt_collides is the ground truth's own overlap.
      const auto m = metrics::evaluate_plan(s, k, metrics::constant_velocity_plan(s, k));
      if (!m) continue;
      int overlapping = 0;
      for (char c : m->gt_collides) overlapping += c != 0;
      ++g.frames;
      g.frames_overlapping += overlapping > 0;
      g.steps += static_cast<int>(m->gt_collides.size());
      g.steps_overlapping += overlapping;
    }
  }
  return g;
}

EvalRow evaluate_constant_velocity(const std::vector<Scene>& scenes, const EvalHooks& hooks) {
  return evaluate_in_turn(
      scenes, "constant velocity", hooks,
      [](FrameResult& r, const Scene& s, std::size_t k, const map::RoadMap* map) {
        score(r, s, k, metrics::constant_velocity_plan(s, k), map);
      });
}

EvalRow evaluate_human(const std::vector<Scene>& scenes, const EvalHooks& hooks) {
  return evaluate_in_turn(
      scenes, "human", hooks,
      [](FrameResult& r, const Scene& s, std::size_t k, const map::RoadMap* map) {
        const std::vector<Pose> poses = score::logged_future_poses(s, k);
        std::vector<Point2> plan;
        for (const Pose& p : poses) plan.push_back({p.x, p.y});
        score(r, s, k, plan, map, poses);
      });
}

EvalRow evaluate_pdm_closed(const std::vector<Scene>& scenes, const EvalHooks& hooks) {
  return evaluate_in_turn(
      scenes, "PDM-Closed", hooks,
      [&hooks](FrameResult& r, const Scene& s, std::size_t k, const map::RoadMap* given) {
        // PDM-Closed plans on the map whether or not the row is scored.
        std::unique_ptr<map::RoadMap> own;
        if (!given) own = std::make_unique<map::RoadMap>(s);
        const map::RoadMap& map = given ? *given : *own;
        const score::FrameScorer scorer(s, k, map);
        const score::PdmClosed& pdm = scorer.pdm_closed();
        if (!pdm.available) return;
        const sim::EgoTrajectory& traj = pdm.proposals[static_cast<std::size_t>(pdm.chosen_v2)];
        // Its poses every period up to 4 s, in ego coordinates.
        const sim::EgoSimState& o = scorer.initial();
        const double c = std::cos(o.heading), sn = std::sin(o.heading);
        std::vector<Point2> plan;
        const int per = static_cast<int>(std::lround(s.period / score::kScoreDt));
        for (int i = per; per > 0 && i <= score::kScorePoses; i += per) {
          const sim::EgoSimState& p = traj[static_cast<std::size_t>(i)];
          const double dx = p.x - o.x, dy = p.y - o.y;
          plan.push_back({c * dx + sn * dy, -sn * dx + c * dy});
        }
        if (const auto m = metrics::evaluate_plan(s, k, plan)) {
          r.scores = horizon_scores(*m, s.period);
          note_partner(r, s, k, plan);
        }
        if (hooks.score_navsim && score::scores_frame(s, k))
          keep_driving_score(r, scorer.score_pdm_closed());
      });
}

EvalRow evaluate_recorded(const std::vector<Scene>& scenes, const EvalHooks& hooks) {
  return evaluate_in_turn(
      scenes, "recorded", hooks,
      [](FrameResult& r, const Scene& s, std::size_t k, const map::RoadMap* map) {
        const auto plan = debug::recorded_plan(s, k);
        if (!plan) return;
        score(r, s, k, plan->chosen_plan(), map);
        r.chosen_mode = plan->chosen;
        if (plan->chosen < static_cast<int>(plan->confidence.size()))
          r.confidence = plan->confidence[static_cast<std::size_t>(plan->chosen)];
      });
}

EvalRow evaluate_model(const std::vector<Scene>& scenes,
                       std::shared_ptr<const model::ModelWeights> weights,
                       const model::InferenceSettings& settings, const std::string& method,
                       int jobs, const EvalHooks& hooks) {
  return evaluate_backend(
      scenes, [&] { return std::make_unique<debug::FramePlanner>(weights); }, settings, method,
      jobs, hooks);
}

EvalRow evaluate_backend(const std::vector<Scene>& scenes, const BackendFactory& make,
                         const model::InferenceSettings& settings, const std::string& method,
                         int jobs, const EvalHooks& hooks) {
  if (auto p = settings.problem(); !p.empty()) throw std::invalid_argument(method + ": " + p);
  common_period(scenes);
  const auto refs = all_frames(scenes);
  // The first backend is made here: the row is named after it (its name()) before any scene is
  // reported done.
  std::unique_ptr<debug::PlanBackend> first = make();
  const std::string name = method.empty() ? first->name() : method;
  const std::string described = settings::settings_text(settings);
  const ScoreMaps maps(scenes, hooks.score_navsim);
  std::vector<FrameResult> per_frame(refs.size());
  SceneCompletion completion(scenes, per_frame, hooks.scene_done);
  std::atomic<std::size_t> next{0};
  std::atomic<int> done{0};
  std::exception_ptr error;
  std::atomic<bool> failed{false};
  auto worker = [&](std::unique_ptr<debug::PlanBackend> planner, bool reports) {
    try {
      if (!planner) planner = make();
      const int T = planner->horizon();
      for (std::size_t i = next++; i < refs.size() && !failed; i = next++) {
        const Scene& s = scenes[refs[i].scene];
        const std::size_t k = refs[i].frame;
        FrameResult& r = per_frame[i];
        name_result(r, scenes, refs[i], name, described);
        ++done;
        // Else skipped by the metrics, and by the driving score where it cannot score the frame.
        const bool scored = maps.of(refs[i].scene) && score::scores_frame(s, k);
        if (static_cast<int>(s.frames[k].ego.future.size()) >= T || scored) {
          planner->plan(s, k, settings);
          const auto& d = planner->trace().decoded;
          if (const std::string bad = debug::non_finite_output(d); !bad.empty()) {
            throw std::runtime_error((s.json_path.empty() ? s.name : s.json_path) + ": frame " +
                                     std::to_string(k) + ": the model's output is not finite (" +
                                     bad + ") with " + settings::settings_words(settings));
          }
          score(r, s, k, debug::plan_points(d, d.chosen_mode), maps.of(refs[i].scene));
          if (r.partner_id >= 0) note_partner_role(r, s.frames[k], planner->trace(), settings);
          r.chosen_mode = d.chosen_mode;
          r.confidence = d.plan_prob(d.chosen_mode);
          // The head's replan (features excluded), or a planner's round trip.
          r.replan_ms = planner->replan_ms();
        }
        completion.frame_done(refs[i].scene);
        if (reports && hooks.progress) hooks.progress(done, static_cast<int>(refs.size()));
      }
    } catch (...) {
      if (!failed.exchange(true)) error = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::max(1, jobs); ++j) threads.emplace_back(worker, nullptr, false);
  worker(std::move(first), true);
  for (auto& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  if (hooks.progress) hooks.progress(static_cast<int>(refs.size()), static_cast<int>(refs.size()));
  if (hooks.frames) hooks.frames->insert(hooks.frames->end(), per_frame.begin(), per_frame.end());
  return summarise(name, per_frame);
}

}  // namespace gw::eval
