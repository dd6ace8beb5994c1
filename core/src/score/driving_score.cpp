#include "gw/score/driving_score.hpp"

#include <cmath>

#include "gw/score/logged_ego.hpp"
#include "gw/score/score_reasons.hpp"
#include "gw/sim/tracked_simulation.hpp"

namespace gw::score {

bool scores_frame(const Scene& scene, std::size_t frame) {
  return frame < scene.frames.size() &&
         static_cast<double>(scene.frames[frame].ego.future.size()) * scene.period + 1e-9 >=
             kScorePoses * kScoreDt;
}

namespace {

constexpr double kProgressThreshold = 5.0;  // both scoring configs' progress_distance_threshold
constexpr const char* kNoArea = "n/a: the scene has no drivable area";
constexpr const char* kNoRoute = "n/a: the scene has no route through its lanes";
constexpr const char* kNoLaneSurfaces = "n/a: the scene's lanes have no surfaces";

SubScoreValue& at(PlanScore& p, SubScore s) {
  return p.sub[static_cast<int>(s)];
}

void set(PlanScore& p, SubScore s, std::optional<double> v, std::string why = {}, int step = -1) {
  SubScoreValue& x = at(p, s);
  x.value = x.raw = v;
  x.why = std::move(why);
  x.step = step;
}

// The first violation of a comfort check, in words.
void set_comfort(PlanScore& p, SubScore s, double value, const ComfortResult& r) {
  if (value >= 1 || r.violations.empty()) return set(p, s, value);
  const ComfortViolation& v = r.violations.front();
  set(p, s, value, comfort_reason(v), static_cast<int>(v.index));
}

// Σ w·s / Σ w over the sub-scores the scene can say, times the multiplicative ones it can.
std::optional<double> aggregate(
    const std::vector<std::optional<double>>& multiplicative,
    const std::vector<std::pair<std::optional<double>, double>>& weighted) {
  double product = 1, sum = 0, weights = 0;
  for (const auto& m : multiplicative) product *= m.value_or(1.0);
  for (const auto& [v, w] : weighted) {
    if (!v) continue;
    sum += w * *v;
    weights += w;
  }
  if (weights <= 0) return std::nullopt;
  return product * sum / weights;
}

}  // namespace

std::string_view column_name(SubScore s) {
  static constexpr std::string_view names[] = {"nc",  "dac", "ddc", "tlc", "ep",
                                               "ttc", "lk",  "c",   "hc",  "ec"};
  return names[static_cast<int>(s)];
}

std::string_view long_name(SubScore s) {
  static constexpr std::string_view names[] = {"no at-fault collision",
                                               "drivable area compliance",
                                               "driving direction compliance",
                                               "traffic light compliance",
                                               "ego progress",
                                               "time to collision",
                                               "lane keeping",
                                               "comfort",
                                               "history comfort",
                                               "extended comfort"};
  return names[static_cast<int>(s)];
}

FrameScorer::FrameScorer(const Scene& scene, std::size_t frame, const map::RoadMap& map)
    : scene_(scene), frame_(frame), map_(map), vehicle_(sim::VehicleParameters::pacifica()) {
  initial_ = logged_ego_state(scene, frame, vehicle_);
  observation_ = log_observation(scene, frame, map);
  pdm_ = run_pdm_closed(scene, frame, map, initial_, vehicle_);
  context_.map = &map_;
  context_.observation = &observation_;
  context_.centerline = pdm_.centerline;
  context_.vehicle = vehicle_;
  context_.history = logged_history(scene, frame, vehicle_);
  // PDM-Closed's chosen trajectories measured once: every plan's progress is relative to them.
  if (pdm_.available) {
    std::vector<sim::EgoTrajectory> chosen = {
        pdm_.simulated[static_cast<std::size_t>(pdm_.chosen_v1)]};
    if (pdm_.chosen_v2 != pdm_.chosen_v1)
      chosen.push_back(pdm_.simulated[static_cast<std::size_t>(pdm_.chosen_v2)]);
    pdm_chosen_metrics_ = measure_proposals(chosen, context_);
  }
  human_ = score_reference(
      plan_reference(initial_, logged_future_poses(scene, frame), scene.period), nullptr, 0, false);
  human_alone_ = human_.sub;
  SubScoreValue& ep = human_alone_[static_cast<int>(SubScore::EP)];
  if (ep.value) ep.value = normalised_progress({human_.metrics}, true, kProgressThreshold)[0];
}

PlanScore FrameScorer::score(const std::vector<Pose>& plan, const sim::EgoTrajectory* previous,
                             double interval) const {
  return score_reference(plan_reference(initial_, plan, scene_.period), previous, interval, true);
}

PlanScore FrameScorer::score_pdm_closed(const sim::EgoTrajectory* previous, double interval) const {
  if (!pdm_.available) {
    return score_reference(plan_reference(initial_, {}, scene_.period), previous, interval, true);
  }
  return score_reference(pdm_.proposals[static_cast<std::size_t>(pdm_.chosen_v2)], previous,
                         interval, true);
}

PlanScore FrameScorer::score_reference(sim::EgoTrajectory reference,
                                       const sim::EgoTrajectory* previous, double interval,
                                       bool filter) const {
  PlanScore p;
  p.simulated = sim::simulate_tracked(reference, initial_, vehicle_, kScoreDt);
  p.reference = std::move(reference);

  // NAVSIM scores the plan beside PDM-Closed's trajectory: progress is relative to the better.
  // Each trajectory's metrics are its own, so PDM-Closed's are measured once per frame.
  p.metrics = measure_proposals({p.simulated}, context_).front();
  const ProposalMetrics& m = p.metrics;

  std::optional<double> ep_v2;
  if (pdm_.available) {
    const ProposalMetrics& pdm_v1 = pdm_chosen_metrics_.front();
    const ProposalMetrics& pdm_v2 = pdm_chosen_metrics_.back();
    p.ep_v1 = normalised_progress({pdm_v1, m}, false, kProgressThreshold)[1];
    ep_v2 = normalised_progress({pdm_v2, m}, true, kProgressThreshold)[1];
    p.pdm_closed_progress_m = pdm_v2.progress_m;
  }
  p.progress_m = m.progress_m;
  p.ttc_v1 = m.ttc_v1;

  // The sub-scores and their reasons.
  const Observation& obs = observation_;
  if (m.collision) {
    set(p, SubScore::NC, m.nc, collision_reason(*m.collision, obs, m.nc), m.collision->step);
  } else {
    set(p, SubScore::NC, m.nc);
  }
  if (!m.dac) {
    set(p, SubScore::DAC, std::nullopt, kNoArea);
  } else if (m.off_road) {
    set(p, SubScore::DAC, m.dac, off_road_reason(*m.off_road), m.off_road->step);
  } else {
    set(p, SubScore::DAC, m.dac);
  }
  const char* no_route = map_.has_lane_surfaces() ? kNoRoute : kNoLaneSurfaces;
  if (!m.ddc) {
    set(p, SubScore::DDC, std::nullopt, no_route);
  } else if (*m.ddc < 1 && m.oncoming) {
    set(p, SubScore::DDC, m.ddc, oncoming_reason(*m.oncoming), m.oncoming->step);
  } else {
    set(p, SubScore::DDC, m.ddc);
  }
  if (!m.tlc) {
    set(p, SubScore::TLC, std::nullopt, no_route);
  } else if (m.red_light) {
    set(p, SubScore::TLC, m.tlc, red_light_reason(*m.red_light), m.red_light->step);
  } else {
    set(p, SubScore::TLC, m.tlc);
  }
  if (!ep_v2) {
    set(p, SubScore::EP, std::nullopt, kNoRoute);
  } else if (*ep_v2 < 1 && p.progress_m && p.pdm_closed_progress_m) {
    std::string why = progress_reason(*p.progress_m, *p.pdm_closed_progress_m);
    // NAVSIM weighs progress by the multipliers: a plan that fails one makes no progress.
    if (m.multiplicative_v2() == 0) why += "; counted as 0: NC, DAC, DDC or TLC is 0";
    set(p, SubScore::EP, ep_v2, why, kScorePoses);
  } else {
    set(p, SubScore::EP, ep_v2);
  }
  if (m.ttc < 1 && m.ttc_event) {
    set(p, SubScore::TTC, m.ttc, ttc_reason(*m.ttc_event, obs), m.ttc_event->step);
  } else {
    set(p, SubScore::TTC, m.ttc);
  }
  if (!m.lk) {
    set(p, SubScore::LK, std::nullopt, kNoRoute);
  } else if (m.lane_keeping) {
    set(p, SubScore::LK, m.lk, lane_keeping_reason(*m.lane_keeping), m.lane_keeping->step);
  } else {
    set(p, SubScore::LK, m.lk);
  }
  set_comfort(p, SubScore::C, m.comfort, m.comfort_result);
  set_comfort(p, SubScore::HC, m.history_comfort, m.history_comfort_result);
  if (previous && interval > 0 && interval < 0.55) {
    const int offset = static_cast<int>(std::lround(interval / kScoreDt));
    const ExtendedComfort ec = extended_comfort(p.simulated, *previous, offset, kScoreDt);
    if (ec.comfortable) {
      set(p, SubScore::EC, 1.0);
    } else {
      set(p, SubScore::EC, 0.0, extended_comfort_reason(ec), 0);
    }
  } else {
    set(p, SubScore::EC, std::nullopt,
        previous ? "n/a: the frame before is too far back" : "n/a: no plan at the frame before");
  }

  // NAVSIM v2's human filter (pdm_score.py): what the logged human fails too counts 1.
  if (filter) {
    for (SubScore s : {SubScore::NC, SubScore::DAC, SubScore::DDC, SubScore::TLC, SubScore::EP,
                       SubScore::TTC, SubScore::LK, SubScore::HC}) {
      const SubScoreValue& h = human_alone_[static_cast<int>(s)];
      SubScoreValue& x = at(p, s);
      if (!h.value || *h.value != 0 || !x.value) continue;
      x.value = 1.0;
      x.human_filtered = true;
    }
  }

  const auto v = [&](SubScore s) { return p[s].value; };
  p.pdms =
      aggregate({p[SubScore::NC].raw, p[SubScore::DAC].raw},
                {{p.ep_v1, kWeightEp}, {p.ttc_v1, kWeightTtc}, {p[SubScore::C].raw, kWeightC}});
  p.epdms = aggregate({v(SubScore::NC), v(SubScore::DAC), v(SubScore::DDC), v(SubScore::TLC)},
                      {{v(SubScore::EP), kWeightEp},
                       {v(SubScore::TTC), kWeightTtc},
                       {v(SubScore::LK), kWeightLk},
                       {v(SubScore::HC), kWeightHc},
                       {v(SubScore::EC), kWeightEc}});
  return p;
}

}  // namespace gw::score
