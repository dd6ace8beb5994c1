#include "panels/parameters_panel.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include "gw/model/model_summary.hpp"
#include "panels/panel_common.hpp"

namespace gw::viewer {

namespace {

// Greys out a control the plan source does not honour (a planner that does not take tau, a
// recording); the tooltip says why.
struct AcceptedBy {
  AcceptedBy(const debug::Session& s, const char* setting) : on(s.source_accepts(setting)) {
    ImGui::BeginDisabled(!on);
  }
  ~AcceptedBy() { ImGui::EndDisabled(); }
  void explain(const debug::Session& s) const {
    if (!on && ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
      ImGui::SetTooltip("the %s does not accept this setting",
                        std::string(debug::to_string(s.plan_source())).c_str());
  }
  bool on;
};

bool model_in_use(const debug::Session& s) {
  return s.plan_source() == debug::PlanSource::Model && s.has_model();
}

void ecig_section(debug::Session& s, HostLink& h) {
  model::InferenceSettings next = s.settings();
  ImGui::TextColored(to_imvec4(palette::kSelected), "ECIG");
  if (model_in_use(s) && !s.weights()->config.arch.ecig) {
    ImGui::TextDisabled("This model was trained without ECIG: the ego attends to every agent,");
    ImGui::TextDisabled("so tau, K and the graph do not apply.");
  }
  int strategy = next.strategy == model::NeighbourStrategy::Radius ? 0 : 1;
  {
    AcceptedBy a(s, "strategy");
    if (ImGui::Combo("neighbours", &strategy, "radius, then nearest K\0nearest K\0")) {
      next.strategy =
          strategy == 0 ? model::NeighbourStrategy::Radius : model::NeighbourStrategy::Nearest;
    }
    a.explain(s);
  }
  {
    AcceptedBy a(s, "tau");
    ImGui::BeginDisabled(next.strategy != model::NeighbourStrategy::Radius);
    ImGui::SliderFloat("radius tau (m)", &next.tau, 1.0f, 60.0f, "%.1f");
    ImGui::EndDisabled();
    a.explain(s);
  }
  {
    AcceptedBy a(s, "K");
    ImGui::SliderInt("K", &next.K, 1, 64);
    a.explain(s);
  }
  int graph = next.graph == model::GraphStructure::Star ? 0 : 1;
  {
    AcceptedBy a(s, "graph");
    if (ImGui::Combo("graph", &graph, "star (ego <- neighbours)\0fully connected\0")) {
      next.graph = graph == 0 ? model::GraphStructure::Star : model::GraphStructure::Full;
    }
    a.explain(s);
  }
  {
    AcceptedBy a(s, "exclusions");
    ImGui::Checkbox("ignore static (barrier, cone, other)", &next.ignore_static);
    if (ImGui::SliderFloat("min score", &next.min_score, 0.0f, 1.0f, "%.2f"))
      next.min_score = std::round(next.min_score * 100.0f) / 100.0f;
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip(
          "Detections scoring below this take no neighbour slot (0 keeps all;\n"
          "agents without a score count as 1)");
    a.explain(s);
  }
  apply_settings(s, h, next);
}

void wscp_section(debug::Session& s, HostLink& h) {
  model::InferenceSettings next = s.settings();
  ImGui::TextColored(to_imvec4(palette::kDefaultPlan), "WSCP");
  if (model_in_use(s) && !s.weights()->config.arch.wscp) {
    ImGui::TextDisabled("This model was trained without WSCP: W stays W_cur over flow time");
    ImGui::TextDisabled("and every alpha is 1.");
  }
  {
    AcceptedBy a(s, "S");
    ImGui::SliderInt("steps S", &next.S, 1, 16);
    a.explain(s);
  }
  int solver = next.solver == model::Solver::Euler ? 0 : 1;
  {
    AcceptedBy a(s, "solver");
    if (ImGui::Combo("solver", &solver, "Euler\0Heun\0")) {
      next.solver = solver == 0 ? model::Solver::Euler : model::Solver::Heun;
    }
    a.explain(s);
  }
  apply_settings(s, h, next);
  float t = s.flow_t();
  // The model probes any flow time; other sources interpolate the W states they gave.
  if (ImGui::SliderFloat("flow time t", &t, 0.0f, 1.0f, "%.3f")) s.set_flow_t(t);
}

void exclusions_section(debug::Session& s, HostLink& h) {
  const auto& excluded = s.settings().excluded;
  if (excluded.empty()) {
    ImGui::TextDisabled("No agent excluded (inspect one to exclude it).");
    return;
  }
  ImGui::Text("Excluded (counterfactual):");
  std::vector<std::int64_t> ids(excluded.begin(), excluded.end());
  for (std::int64_t id : ids) {
    ImGui::SameLine();
    const std::string label = agent_label(id) + " x";
    if (ImGui::SmallButton(label.c_str())) {
      model::InferenceSettings next = s.settings();
      next.excluded.erase(id);
      apply_settings(s, h, next);
    }
  }
}

}  // namespace

void draw_parameters_panel(debug::Session& s, const ViewState& v, HostLink& h) {
  if (!s.has_model() && !s.has_external_planner()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("No model loaded and no --planner: nothing replans. %s",
                        s.has_recorded_plans() ? "The recording shows as it was made." : "");
    ImGui::PopTextWrapPos();
    return;
  }
  if (s.plan_source() == debug::PlanSource::Planner) {
    const auto* q = s.external_planner();
    const std::string name = q->name();
    ImGui::TextColored(to_imvec4(palette::kSelected), "planner: %s",
                       name.empty() ? q->command().c_str() : name.c_str());
    if (!q->fault().empty()) {
      ImGui::PushStyleColor(ImGuiCol_Text, to_imvec4(palette::kCollision));
      ImGui::TextWrapped("%s", q->fault().c_str());
      ImGui::PopStyleColor();
      if (ImGui::Button("Restart the planner")) s.external_planner()->restart();
    }
  }
  ImGui::PushItemWidth(-110);
  ecig_section(s, h);
  ImGui::Separator();
  wscp_section(s, h);
  ImGui::PopItemWidth();
  ImGui::Separator();
  exclusions_section(s, h);
  if (!s.has_model()) return;  // the defaults below are the model's
  const bool changed = !(s.settings() == s.default_settings());
  ImGui::BeginDisabled(!changed);
  if (ImGui::Button("Reset to the model's defaults")) {
    apply_settings(s, h, s.default_settings());
    s.set_flow_t(1.0f);
  }
  ImGui::EndDisabled();
  const auto& d = s.default_settings();
  ImGui::TextDisabled("defaults: tau %.1f m, K %d, S %d, %s", d.tau, d.K, d.S,
                      std::string(model::to_string(d.solver)).c_str());
  if (ImGui::IsItemHovered()) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 32);
    ImGui::TextUnformatted(model::model_summary(*s.weights()).c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
  if (!v.deterministic && s.plan_source() == debug::PlanSource::Planner && s.has_plan()) {
    ImGui::TextDisabled("round trip %.2f ms (the planner's compute and the protocol)",
                        s.shown_replan_ms());
  } else if (!v.deterministic && model_in_use(s)) {
    const auto& t = s.model_trace().times;
    ImGui::TextDisabled(
        "replan %.2f ms (select %.2f, ECIG %.2f, world %.2f, flow %.2f, "
        "decode %.2f)",
        t.total_ms(), t.selection_ms, t.ecig_ms, t.world_ms, t.flow_ms, t.decode_ms);
  }
}

}  // namespace gw::viewer
