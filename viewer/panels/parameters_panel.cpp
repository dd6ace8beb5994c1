#include "panels/parameters_panel.hpp"

#include <cmath>
#include <cstdio>
#include <string_view>
#include <type_traits>
#include <vector>

#include "gw/model/model_summary.hpp"
#include "gw/settings/settings_io.hpp"
#include "panels/panel_common.hpp"
#include "ui_probe.hpp"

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

// One setting's row, drawn from its entry in the settings table (a slider, a combo or a box).
template <typename T>
void setting_row(const debug::Session& s, model::InferenceSettings& next,
                 const settings::Field<T>& field) {
  const settings::UiRow& ui = field.info.ui;
  const std::string label(ui.label);
  T& value = next.*field.member;
  AcceptedBy a(s, std::string(field.info.accept).c_str());
  const settings::SettingInfo* gate =
      ui.enabled_if_field.empty() ? nullptr : settings::find(ui.enabled_if_field);
  ImGui::BeginDisabled(gate && settings::value_text(next, *gate) != ui.enabled_if_value);
  if constexpr (std::is_same_v<T, bool>) {
    ImGui::Checkbox(label.c_str(), &value);
  } else if constexpr (std::is_same_v<T, float>) {
    const std::string format(ui.format.empty() ? "%.3f" : ui.format);
    if (ImGui::SliderFloat(label.c_str(), &value, static_cast<float>(ui.min),
                           static_cast<float>(ui.max), format.c_str()) &&
        ui.step > 0) {
      const float step = static_cast<float>(ui.step);
      value = std::round(value / step) * step;
    }
  } else if constexpr (std::is_same_v<T, int>) {
    ImGui::SliderInt(label.c_str(), &value, static_cast<int>(ui.min), static_cast<int>(ui.max));
  } else if constexpr (std::is_enum_v<T>) {
    std::string items;
    const auto names = ui.labels.empty() ? field.info.values : ui.labels;
    for (const std::string_view n : names) items += std::string(n) + '\0';
    int index = static_cast<int>(value);
    if (ImGui::Combo(label.c_str(), &index, items.c_str())) value = static_cast<T>(index);
  }
  probe::item("parameters/" + std::string(field.info.name));
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled) && a.on) {
    ImGui::BeginTooltip();
    ImGui::PushTextWrapPos(ImGui::GetFontSize() * 28);
    ImGui::TextUnformatted(std::string(field.info.doc).c_str());
    ImGui::PopTextWrapPos();
    ImGui::EndTooltip();
  }
  a.explain(s);
}

// The rows of one section of the settings table ("ECIG", "WSCP"), applied as one change.
void setting_rows(debug::Session& s, HostLink& h, std::string_view section) {
  model::InferenceSettings next = s.settings();
  settings::for_each_setting([&](auto field) {
    if (field.info.ui.has_ui && field.info.ui.section == section) setting_row(s, next, field);
  });
  apply_settings(s, h, next);
}

void ecig_section(debug::Session& s, HostLink& h) {
  ImGui::TextColored(to_imvec4(palette::kSelected), "ECIG");
  if (model_in_use(s) && !s.weights()->config.arch.ecig) {
    ImGui::TextDisabled("This model was trained without ECIG: the ego attends to every agent,");
    ImGui::TextDisabled("so tau, K and the graph do not apply.");
  }
  setting_rows(s, h, "ECIG");
}

void wscp_section(debug::Session& s, HostLink& h) {
  ImGui::TextColored(to_imvec4(palette::kDefaultPlan), "WSCP");
  if (model_in_use(s) && !s.weights()->config.arch.wscp) {
    ImGui::TextDisabled("This model was trained without WSCP: W stays W_cur over flow time");
    ImGui::TextDisabled("and every alpha is 1.");
  }
  setting_rows(s, h, "WSCP");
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
