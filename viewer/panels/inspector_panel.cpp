#include "panels/inspector_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "panels/panel_common.hpp"
#include "render/scene_renderer.hpp"
#include "ui_probe.hpp"

namespace gw::viewer {

std::string selection_reason(const debug::Session& s, std::int64_t id) {
  char buf[256];
  const auto& set = s.settings();
  if (set.excluded.count(id)) return "excluded by you: the model plans as if it were absent";
  const int row = input_row(s, id);
  if (row < 0) return "not in the model's inputs";
  const auto r = static_cast<std::size_t>(row);
  const float score = s.inputs().agent_score[r];
  const model::LeftOut out =
      model::left_out(id, static_cast<AgentClass>(s.inputs().agent_class[r]), score, set);
  switch (out.by) {
    case model::LeftOutBy::IgnoreStatic:
      return "ignored: a static class (ignore static is on in Parameters)";
    case model::LeftOutBy::MinScore:
      std::snprintf(buf, sizeof buf, "ignored: detection score %.2f is below min score %.2f", score,
                    set.min_score);
      return buf;
    case model::LeftOutBy::OtherSetting:
      return "ignored: " + model::left_out_label(out) + " is on in Parameters";
    default:
      break;
  }
  const auto& sel = s.trace().selection;
  const float d = sel.distance[static_cast<std::size_t>(row)];
  const auto slot = std::find(sel.index.begin(), sel.index.end(), row);
  const auto cand = std::find(sel.candidates.begin(), sel.candidates.end(), row);
  if (s.plan_source() != debug::PlanSource::Model) {
    // Another planner's selection: we know its slots, not its rules.
    const std::string who(debug::to_string(s.plan_source()));
    if (sel.index.empty()) return "the " + who + " does not say which agents it attended to";
    if (slot == sel.index.end()) {
      std::snprintf(buf, sizeof buf, "not a neighbour of the %s (%.1f m away)", who.c_str(), d);
    } else {
      std::snprintf(buf, sizeof buf, "a neighbour of the %s: slot %d of %zu, %.1f m away",
                    who.c_str(), static_cast<int>(slot - sel.index.begin()), sel.index.size(), d);
    }
    return buf;
  }
  const bool radius = set.strategy == model::NeighbourStrategy::Radius;
  if (slot != sel.index.end()) {
    const int j = static_cast<int>(slot - sel.index.begin());
    if (sel.fallback == model::NeighbourSelection::Fallback::NearestOutsideRadius) {
      std::snprintf(buf, sizeof buf,
                    "selected as the fallback: nothing within tau = %.1f m, nearest at %.1f m",
                    set.tau, d);
    } else if (radius) {
      std::snprintf(buf, sizeof buf, "selected: slot %d of K = %d, %.1f m < tau = %.1f m", j, set.K,
                    d, set.tau);
    } else {
      std::snprintf(buf, sizeof buf, "selected: slot %d of K = %d nearest, %.1f m", j, set.K, d);
    }
    return buf;
  }
  if (cand != sel.candidates.end()) {
    const int rank = static_cast<int>(cand - sel.candidates.begin()) + 1;
    std::snprintf(buf, sizeof buf,
                  "trimmed: candidate %d of %zu by distance, K = %d keeps the "
                  "nearest %d",
                  rank, sel.candidates.size(), set.K, set.K);
    return buf;
  }
  if (radius && d >= set.tau) {
    std::snprintf(buf, sizeof buf, "outside the radius: %.1f m >= tau = %.1f m", d, set.tau);
    return buf;
  }
  return "not selected";
}

namespace {

void attention_received(const debug::Session& s, int slot) {
  const auto& tr = s.trace();
  const int heads = s.heads();
  if (heads == 0) return;
  const int q_count = static_cast<int>(tr.ecig_attn.rows()) / heads;
  if (!ImGui::BeginTable("recv", q_count + 1,
                         ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit)) {
    return;
  }
  ImGui::TableSetupColumn("head");
  for (int q = 0; q < q_count; ++q) ImGui::TableSetupColumn((numbered("q", q)).c_str());
  ImGui::TableHeadersRow();
  for (int h = 0; h <= heads; ++h) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    if (h < heads) {
      ImGui::Text("h%d", h);
    } else {
      ImGui::TextUnformatted("mean");
    }
    for (int q = 0; q < q_count; ++q) {
      float a = 0;
      if (h < heads) {
        a = tr.ecig_attn(h * q_count + q, slot);
      } else {
        for (int k = 0; k < heads; ++k) a += tr.ecig_attn(k * q_count + q, slot) / heads;
      }
      ImGui::TableSetColumnIndex(q + 1);
      ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, to_imu32(sequential(a).with_alpha(0.6f)));
      ImGui::Text("%.2f", a);
    }
  }
  ImGui::EndTable();
}

// What the plan assumed about this agent: each predicted mode against where the agent went, at the
// last step both cover (the ground truth in the frame's ego coordinates).
void modes(const debug::Session& s, int row) {
  const auto& d = s.decoded_at_flow_t();
  const int N = s.inputs().agents();
  if (N == 0 || d.motion_traj.rows() < N) {
    ImGui::TextDisabled("the %s gave no agent motions",
                        std::string(debug::to_string(s.plan_source())).c_str());
    return;
  }
  const int M = static_cast<int>(d.motion_traj.rows()) / N;
  const bool has_prob = d.motion_prob.rows() == N && d.motion_prob.cols() == M;
  const bool has_alpha = d.alpha.rows() == N && d.alpha.cols() == M;
  const Frame& f = s.current_frame();
  const AgentState& agent = f.agents[static_cast<std::size_t>(row)];
  const int T = static_cast<int>(d.motion_traj.cols() / 2);
  const int step = std::min(T, static_cast<int>(agent.future.size())) - 1;
  double gx = 0, gy = 0;
  if (step >= 0) {
    const Pose& e = f.ego.pose;
    const Pose& g = agent.future[static_cast<std::size_t>(step)];
    const double c = std::cos(e.yaw), sn = std::sin(e.yaw);
    gx = c * (g.x - e.x) + sn * (g.y - e.y);
    gy = -sn * (g.x - e.x) + c * (g.y - e.y);
  }
  int closest = -1;
  std::vector<double> error(static_cast<std::size_t>(M), 0.0);
  for (int m = 0; step >= 0 && m < M; ++m) {
    const auto r = d.motion_traj.row(row * M + m);
    error[static_cast<std::size_t>(m)] = std::hypot(r(2 * step) - gx, r(2 * step + 1) - gy);
    if (closest < 0 ||
        error[static_cast<std::size_t>(m)] < error[static_cast<std::size_t>(closest)])
      closest = m;
  }
  if (!ImGui::BeginTable("modes", 5,
                         ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingFixedFit)) {
    return;
  }
  ImGui::TableSetupColumn("mode");
  ImGui::TableSetupColumn("prob");
  ImGui::TableSetupColumn("alpha");
  ImGui::TableSetupColumn("endpoint (ego)");
  char truth[48];
  std::snprintf(truth, sizeof truth, step >= 0 ? "err@%.1fs" : "err",
                (step + 1) * s.scene().period);
  ImGui::TableSetupColumn(truth);
  ImGui::TableHeadersRow();
  for (int m = 0; m < M; ++m) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::Text("m%d", m);
    ImGui::TableSetColumnIndex(1);
    if (has_prob) {
      ImGui::Text("%.2f", d.motion_prob(row, m));
    } else {
      ImGui::TextDisabled("-");
    }
    ImGui::TableSetColumnIndex(2);
    if (has_alpha) {
      ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg,
                             to_imu32(sequential(d.alpha(row, m)).with_alpha(0.6f)));
      ImGui::Text("%.2f", d.alpha(row, m));
    } else {
      ImGui::TextDisabled("-");
    }
    ImGui::TableSetColumnIndex(3);
    const auto r = d.motion_traj.row(row * M + m);
    ImGui::Text("(%.1f, %.1f) m", r(r.size() - 2), r(r.size() - 1));
    ImGui::TableSetColumnIndex(4);
    if (step < 0) {
      ImGui::TextDisabled("no truth");
    } else if (m == closest) {
      ImGui::TextColored(to_imvec4(palette::kEgo), "%.1f m",
                         error[static_cast<std::size_t>(m)]);  // the closest mode
    } else {
      ImGui::Text("%.1f m", error[static_cast<std::size_t>(m)]);
    }
  }
  ImGui::EndTable();
}

// The agents marked with Shift+click or a Shift+drag lasso: exclude them all in one step (one
// undo), or clear the marks.
void marked_agents(debug::Session& s, ViewState& v, HostLink& h) {
  std::string ids;
  for (std::int64_t id : v.marked_agents) ids += (ids.empty() ? "" : " ") + agent_label(id);
  ImGui::PushTextWrapPos(0);
  ImGui::TextColored(to_imvec4(palette::kInspected), "%zu marked: %s", v.marked_agents.size(),
                     ids.c_str());
  ImGui::PopTextWrapPos();
  model::InferenceSettings next = s.settings();
  const bool all_excluded = std::all_of(v.marked_agents.begin(), v.marked_agents.end(),
                                        [&](std::int64_t id) { return next.excluded.count(id); });
  if (ImGui::Button(all_excluded ? "Include them again" : "Exclude them and replan")) {
    for (std::int64_t id : v.marked_agents) {
      if (all_excluded) {
        next.excluded.erase(id);
      } else {
        next.excluded.insert(id);
      }
    }
    apply_settings(s, h, next);
  }
  ImGui::SameLine();
  if (ImGui::Button("Clear the marks")) v.marked_agents.clear();
  ImGui::Separator();
}

}  // namespace

void draw_inspector_panel(debug::Session& s, ViewState& v, HostLink& h) {
  if (!v.marked_agents.empty() && s.has_scene()) marked_agents(s, v, h);
  const AgentState* a =
      v.selected_agent && s.has_scene() ? s.current_frame().find_agent(*v.selected_agent) : nullptr;
  if (!a) {
    ImGui::TextDisabled(v.selected_agent ? "The inspected agent is not in this frame."
                                         : "Click an agent in the scene or a row of the alpha "
                                           "table to inspect it.");
    return;
  }
  const Pose& e = s.current_frame().ego.pose;
  ImGui::Text("%s  %s  %.1f x %.1f m", agent_label(a->id).c_str(),
              std::string(to_string(a->cls)).c_str(), a->size.length, a->size.width);
  ImGui::Text("speed %.1f m/s, %.1f m from the ego", std::hypot(a->vx, a->vy),
              std::hypot(a->pose.x - e.x, a->pose.y - e.y));
  if (a->score) {
    ImGui::Text("detection score %.2f%s", *a->score, a->future.empty() ? ", no future" : "");
  }
  if (s.has_plan()) {
    const Rgba col =
        role_colour(agent_role(s, a->id), *a, s.settings()).value_or(Rgba{0.7f, 0.7f, 0.7f, 1});
    ImGui::PushTextWrapPos(0);
    ImGui::TextColored(to_imvec4(col), "%s", selection_reason(s, a->id).c_str());
    ImGui::PopTextWrapPos();
    model::InferenceSettings next = s.settings();
    const bool excluded = next.excluded.count(a->id) > 0;
    const bool pressed =
        ImGui::Button(excluded ? "Include again and replan" : "Exclude and replan");
    probe::item("inspector/exclude");
    if (pressed) {
      if (excluded) {
        next.excluded.erase(a->id);
      } else {
        next.excluded.insert(a->id);
      }
      apply_settings(s, h, next);
    }
    ImGui::SameLine();
    if (ImGui::Button("Stop inspecting")) v.selected_agent.reset();
    const int row = input_row(s, a->id);
    const auto& sel = s.trace().selection;
    const auto slot = std::find(sel.index.begin(), sel.index.end(), row);
    if (slot != sel.index.end()) {
      ImGui::TextDisabled("attention it receives (ego query x head)");
      attention_received(s, static_cast<int>(slot - sel.index.begin()));
    }
    if (row >= 0) {
      ImGui::TextDisabled("predicted modes");
      modes(s, row);
    }
  }
}

}  // namespace gw::viewer
