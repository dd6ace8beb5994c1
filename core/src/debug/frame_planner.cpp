#include "gw/debug/frame_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gw/metrics/collision_explanation.hpp"
#include "gw/model/recorded_features.hpp"

namespace gw::debug {

FramePlanner::FramePlanner(std::shared_ptr<const model::ModelWeights> weights)
    : encoders_(weights), head_(weights) {}

void FramePlanner::plan(const Scene& scene, std::size_t frame, const model::InferenceSettings& s) {
  const auto& arch = head_.weights().config.arch;
  inputs_ = model::build_model_inputs(scene, frame, arch);
  if (model::has_recorded_features(scene, frame)) {
    model::encoded_from_recorded(scene, frame, arch, encoded_);
  } else {
    encoders_.run(inputs_, encoded_);
  }
  head_.replan(inputs_, encoded_, s, trace_);
}

void FramePlanner::probe(float t, nn::Mat& w_t, model::Decoded& out) {
  head_.probe(trace_, inputs_, encoded_, t, w_t, out);
}

namespace {

std::string first_non_finite(const char* name, const nn::Mat& m) {
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) {
      const float x = m(r, c);
      if (!std::isfinite(x)) {
        return std::string(name) + "[" + std::to_string(r) + ", " + std::to_string(c) + "] is " +
               (std::isnan(x) ? "NaN" : "infinite");
      }
    }
  }
  return "";
}

}  // namespace

std::string non_finite_output(const model::Decoded& d) {
  for (const auto& [name, m] : {std::pair<const char*, const nn::Mat*>{"plan_traj", &d.plan_traj},
                                {"motion_traj", &d.motion_traj},
                                {"alpha", &d.alpha}}) {
    if (std::string p = first_non_finite(name, *m); !p.empty()) return p;
  }
  for (Eigen::Index i = 0; i < d.plan_prob.size(); ++i) {
    if (!std::isfinite(d.plan_prob[i])) return "plan_prob[" + std::to_string(i) + "] is not finite";
  }
  return "";
}

std::vector<Point2> plan_points(const model::Decoded& d, int mode) {
  std::vector<Point2> pts;
  if (mode < 0 || mode >= d.plan_traj.rows()) return pts;
  for (Eigen::Index k = 0; k + 1 < d.plan_traj.cols(); k += 2) {
    pts.push_back({d.plan_traj(mode, k), d.plan_traj(mode, k + 1)});
  }
  return pts;
}

namespace {

// Who held the K slots a trimmed collision partner did not get: on perception output they are
// often cones, barriers or weak false positives, which ignore static and min score free.
std::string slot_owners(const Frame& f, const model::NeighbourSelection& sel) {
  constexpr double kWeakScore = 0.5;
  int taken = 0, statics = 0, weak = 0;
  double lowest = 1;
  for (const int row : sel.index) {
    if (row < 0 || static_cast<std::size_t>(row) >= f.agents.size()) continue;
    const AgentState& a = f.agents[static_cast<std::size_t>(row)];
    ++taken;
    if (is_static_class(a.cls)) {
      ++statics;
    } else if (a.score && *a.score < kWeakScore) {
      ++weak;
      lowest = std::min(lowest, *a.score);
    }
  }
  char buf[160];
  std::snprintf(buf, sizeof buf, "its %d slot%s went to nearer agents", taken,
                taken == 1 ? "" : "s");
  std::string out = buf;
  if (statics > 0) {
    std::snprintf(buf, sizeof buf, ", %d of them static objects", statics);
    out += buf;
  }
  if (weak > 0) {
    std::snprintf(buf, sizeof buf, ", %d detection%s scoring below %.1f (lowest %.2f)", weak,
                  weak == 1 ? "" : "s", kWeakScore, lowest);
    out += buf;
  }
  return out;
}

// Which setting left a partner out of ECIG.
std::string exclusion_reason(const AgentState& a, const model::InferenceSettings& s) {
  const model::LeftOut out = model::left_out(a, s);
  switch (out.by) {
    case model::LeftOutBy::You:
      return "excluded by you";
    case model::LeftOutBy::IgnoreStatic:
      return "left out as static (ignore static)";
    case model::LeftOutBy::MinScore: {
      char buf[96];
      std::snprintf(buf, sizeof buf, "left out: detection score %.2f below min score %.2f",
                    a.score.value_or(1.0), static_cast<double>(s.min_score));
      return buf;
    }
    default:
      return "left out by the setting " + left_out_label(out);
  }
}

}  // namespace

std::string explain_frame(const Scene& scene, std::size_t frame, const model::Trace& tr,
                          const std::vector<metrics::PlanCollision>& hits,
                          const model::InferenceSettings& settings) {
  std::string line = metrics::describe_first_collision(hits);
  if (line.empty()) return line;
  const metrics::PlanCollision* c = nullptr;
  for (const auto& h : hits) {
    if (h.counted) {
      c = &h;
      break;
    }
  }
  const Frame& f = scene.frames.at(frame);
  int row = -1;
  for (std::size_t i = 0; i < f.agents.size(); ++i) {
    if (f.agents[i].id == c->agent_id) row = static_cast<int>(i);
  }
  if (row < 0) return line;
  const AgentState& a = f.agents[static_cast<std::size_t>(row)];
  // Not "#" + std::to_string(...): GCC 12 warns falsely on that (-Wstringop-overflow).
  std::string who = std::to_string(c->agent_id);
  who.insert(who.begin(), '#');
  line += "; " + who;
  // A recording or an external planner may not say which agents it attended to (no role).
  if (const auto role = selection_role(tr.selection, &a, row, settings)) {
    switch (*role) {
      case AgentFrameRole::Neighbour:
        line += " was a neighbour";
        break;
      case AgentFrameRole::Trimmed:
        line += " was within tau but trimmed by K (" + slot_owners(f, tr.selection) + ")";
        break;
      case AgentFrameRole::OutsideTau:
        line += " was outside tau (the model never saw it)";
        break;
      case AgentFrameRole::Excluded:
        line += " was " + exclusion_reason(a, settings) + " (the model never saw it)";
        break;
      default:
        line += " was not among its neighbours (it never saw it)";
    }
  }
  const nn::Mat& traj = tr.decoded.motion_traj;
  const int M = static_cast<int>(tr.decoded.motion_prob.cols());
  const Eigen::Index col = 2 * static_cast<Eigen::Index>(c->step);
  if (M > 0 && col + 1 < traj.cols() && static_cast<std::size_t>(c->step) < a.future.size() &&
      (row + 1) * M <= traj.rows()) {
    Eigen::Index best = 0;
    tr.decoded.motion_prob.row(row).maxCoeff(&best);
    const auto r = traj.row(row * M + best);
    // Both in ego coordinates: the agent's current position is its last history entry.
    const double c0 = std::cos(f.ego.pose.yaw), s0 = std::sin(f.ego.pose.yaw);
    const double dx = a.pose.x - f.ego.pose.x, dy = a.pose.y - f.ego.pose.y;
    const double ax = c0 * dx + s0 * dy, ay = -s0 * dx + c0 * dy;
    const double predicted = std::hypot(r(col) - ax, r(col + 1) - ay);
    const Pose& truth = a.future[static_cast<std::size_t>(c->step)];
    const double moved = std::hypot(truth.x - a.pose.x, truth.y - a.pose.y);
    char buf[96];
    std::snprintf(buf, sizeof buf, "; predicted to move %.1f m by then, moved %.1f m", predicted,
                  moved);
    line += buf;
  }
  return line;
}

AgentFrameRole agent_frame_role(const FrameStats& st, const AgentState* agent, int row,
                                const model::InferenceSettings& settings) {
  return role_of(st.slot_rows, st.trimmed_rows, st.roles_from_rules, agent, row, settings);
}

FrameStats frame_stats(const Scene& scene, std::size_t frame, const model::Trace& tr, int heads,
                       const model::InferenceSettings& settings) {
  FrameStats st;
  st.chosen_plan = plan_points(tr.decoded, tr.decoded.chosen_mode);
  const auto hits = metrics::explain_collisions(scene, frame, st.chosen_plan);
  st.explanation = explain_frame(scene, frame, tr, hits, settings);
  const Frame& f = scene.frames.at(frame);
  if (!tr.selection.index.empty()) {
    for (const auto& h : hits) {
      if (!h.counted) continue;
      for (std::size_t i = 0; i < f.agents.size(); ++i) {
        if (f.agents[i].id != h.agent_id) continue;
        const bool neighbour = std::find(tr.selection.index.begin(), tr.selection.index.end(),
                                         static_cast<int>(i)) != tr.selection.index.end();
        const double d =
            std::hypot(f.agents[i].pose.x - f.ego.pose.x, f.agents[i].pose.y - f.ego.pose.y);
        if (!neighbour && (st.unseen_collision_m < 0 || d < st.unseen_collision_m)) {
          st.unseen_collision_m = d;
          st.unseen_collision_agent = h.agent_id;
        }
      }
    }
  }
  st.plan = metrics::evaluate_plan(scene, frame, plan_points(tr.decoded, tr.decoded.chosen_mode));
  const auto& sel = tr.selection;
  st.selected = sel.selected();
  // A recording or a planner may leave out attention or alpha: those figures stay 0.
  const nn::Mat attn = heads > 0 ? tr.ecig_attn_mean(heads) : nn::Mat();
  int keys = 0;
  for (char m : sel.mask) keys += m != 0;
  double entropy = 0;
  for (Eigen::Index q = 0; q < attn.rows(); ++q) {
    double h = 0;
    for (Eigen::Index j = 0; j < attn.cols(); ++j) {
      const double p = attn(q, j);
      if (p > 0) h -= p * std::log(p);
    }
    entropy += h;
  }
  if (attn.rows() > 0 && keys > 1) st.attention_entropy = entropy / attn.rows() / std::log(keys);
  for (Eigen::Index j = 0; j < attn.cols() && j < static_cast<Eigen::Index>(sel.index.size());
       ++j) {
    const int row = sel.index[static_cast<std::size_t>(j)];
    if (row < 0 || row >= static_cast<int>(f.agents.size())) continue;
    const AgentState& a = f.agents[static_cast<std::size_t>(row)];
    if (!model::is_static_class(static_cast<int>(a.cls))) continue;
    const double received = attn.col(j).mean();
    if (received > st.static_attention) {
      st.static_attention = received;
      st.static_attention_agent = a.id;
    }
  }
  double spread = 0;
  int agents = 0;
  for (int idx : sel.index) {
    if (idx < 0 || idx >= tr.decoded.alpha.rows()) continue;
    const auto row = tr.decoded.alpha.row(idx);
    spread += row.maxCoeff() - row.minCoeff();
    ++agents;
  }
  st.alpha_collapse = agents > 0 ? 1.0 - spread / agents : 0.0;
  st.slot_rows = sel.index;
  for (Eigen::Index j = 0; j < attn.cols(); ++j) st.slot_attention.push_back(attn.col(j).mean());
  st.roles_from_rules = sel.from_rules;
  if (sel.from_rules) {
    for (int c : sel.candidates) {
      if (std::find(sel.index.begin(), sel.index.end(), c) == sel.index.end())
        st.trimmed_rows.push_back(c);
    }
  }
  st.alpha = tr.decoded.alpha;
  return st;
}

}  // namespace gw::debug
