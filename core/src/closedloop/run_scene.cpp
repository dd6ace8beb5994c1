#include "gw/closedloop/run_scene.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "gw/sim/ego_state.hpp"

namespace gw::closedloop {

namespace {

double finite_or_null_guard(double v) {
  return std::isfinite(v) ? v : 1e9;
}

}  // namespace

Scene run_scene(const Scene& source, const ClosedLoopRun& run, const ClosedLoopScore& score,
                SafeTensorsWriter& tensors) {
  Scene out;
  out.name = source.name + "_closed_loop";
  out.description = "Closed-loop run of " + run.planner + " on " + source.name + " (" +
                    (run.options.reactive ? "reactive" : "non-reactive") + " agents) from frame " +
                    std::to_string(run.options.start_frame);
  out.period = source.period;
  out.future_steps = source.future_steps;
  out.ego_size = source.ego_size;
  out.source = source.source;
  out.map = source.map;
  out.drivable_area = source.drivable_area;
  out.lanes = source.lanes;
  out.route = source.route;

  const auto per = static_cast<std::size_t>(std::lround(source.period / kStepDt));
  std::vector<std::size_t> keys;
  for (std::size_t i = 0; i < run.steps.size(); i += per) keys.push_back(i);

  // Each frame's plan: the replan made there, else the last one before, from where it is now.
  std::vector<std::vector<Pose>> plans(keys.size());
  std::size_t T = 0;
  for (std::size_t f = 0; f < keys.size(); ++f) {
    const int r = run.replan_of(keys[f]);
    if (r < 0) continue;
    const Replan& rp = run.replans[static_cast<std::size_t>(r)];
    const auto skip = static_cast<std::size_t>(
        std::lround(static_cast<double>(keys[f] - rp.step) * kStepDt / source.period));
    for (std::size_t j = skip; j < rp.plan.size(); ++j) plans[f].push_back(rp.plan[j]);
    T = std::max(T, plans[f].size());
  }

  nlohmann::json logged = nlohmann::json::array();
  for (std::size_t f = 0; f < keys.size(); ++f) {
    const WorldState& w = run.steps[keys[f]];
    const std::size_t src = run.options.start_frame + f;
    Frame fr;
    fr.timestamp = src < source.frames.size() ? source.frames[src].timestamp : w.time;
    if (src < source.frames.size()) {
      fr.command = source.frames[src].command;
      fr.signals = source.frames[src].signals;
    }
    fr.ego = scene_ego(w.ego);
    for (std::size_t k = 1; k <= static_cast<std::size_t>(source.future_steps); ++k) {
      const std::size_t j = f + k;
      if (j >= keys.size()) break;
      const auto& e = run.steps[keys[j]].ego;
      fr.ego.future.push_back({e.x, e.y, e.heading});
    }
    for (const SimAgent& a : w.agents) {
      AgentState st = scene_agent(a);
      for (std::size_t k = 1; k <= static_cast<std::size_t>(source.future_steps); ++k) {
        const std::size_t j = f + k;
        if (j >= keys.size()) break;
        const SimAgent* later = nullptr;
        for (const SimAgent& b : run.steps[keys[j]].agents)
          if (b.id == a.id) later = &b;
        if (!later) break;
        st.future.push_back(later->pose);
      }
      fr.agents.push_back(std::move(st));
    }
    out.frames.push_back(std::move(fr));
    const Pose& l = run.logged_ego[keys[f]];
    logged.push_back({l.x, l.y, l.yaw});

    if (T == 0) continue;
    // recorded.plan is in the scene frame (docs/scene-format.md); a frame without a plan (a run
    // that failed before it) holds the ego where it is.
    std::vector<float> values(T * 2, 0.0f);
    for (std::size_t j = 0; j < T; ++j) {
      const Pose p = plans[f].empty() ? Pose{w.ego.x, w.ego.y, w.ego.heading}
                                      : plans[f][std::min(j, plans[f].size() - 1)];
      values[2 * j] = static_cast<float>(p.x);
      values[2 * j + 1] = static_cast<float>(p.y);
    }
    tensors.add(frame_tensor_name(f, tensor_names::kRecordedPlan), DType::F32,
                {1, static_cast<std::int64_t>(T), 2}, values);
    const float one = 1.0f;
    tensors.add(frame_tensor_name(f, tensor_names::kRecordedPlanConfidence), DType::F32, {1},
                std::span<const float>(&one, 1));
  }

  nlohmann::json cl;
  cl["source_scene"] = source.name;
  cl["planner"] = run.planner;
  cl["mode"] = run.options.reactive ? "reactive" : "nonreactive";
  cl["start_frame"] = run.options.start_frame;
  cl["replan_every"] =
      run.options.replan_every > 0 ? run.options.replan_every : static_cast<int>(per);
  cl["steps"] = run.steps.size();
  if (!run.error.empty()) cl["error"] = run.error;
  nlohmann::json scores;
  scores["cls"] = score.cls ? nlohmann::json(*score.cls) : nlohmann::json();
  for (int m = 0; m < kClMetrics; ++m) {
    const ClMetricValue& v = score.metrics[static_cast<std::size_t>(m)];
    scores[std::string(column_name(static_cast<ClMetric>(m)))] =
        v.value ? nlohmann::json(*v.value) : nlohmann::json();
  }
  scores["divergence_m"] = score.divergence_mean;
  scores["divergence_max_m"] = score.divergence_max;
  scores["min_ttc_s"] = finite_or_null_guard(score.min_ttc);
  cl["scores"] = scores;
  nlohmann::json events = nlohmann::json::array();
  for (const Infraction& i : score.infractions) {
    events.push_back({{"frame", static_cast<std::size_t>(i.step) / per},
                      {"step", i.step},
                      {"metric", std::string(column_name(i.metric))},
                      {"what", i.what}});
  }
  cl["infractions"] = events;
  cl["logged_ego"] = logged;
  nlohmann::json prov;
  prov["closed_loop"] = cl;
  out.provenance = prov.dump();
  return out;
}

}  // namespace gw::closedloop
