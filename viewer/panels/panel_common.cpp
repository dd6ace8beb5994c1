#include "panels/panel_common.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>

namespace gw::viewer {

std::string numbered(const char* prefix, long long n) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%lld", prefix, n);
  return buf;
}

std::string no_plan_message(const debug::Session& s) {
  switch (s.plan_source()) {
    case debug::PlanSource::Planner: {
      const std::string status = s.plan_status();
      const auto* q = s.external_planner();
      if (!q->fault().empty()) return "The planner failed: " + q->fault();
      return "Waiting for the planner" + (status.empty() ? std::string(".") : ": " + status);
    }
    case debug::PlanSource::Recorded:
      return "plan source: recorded; this frame has no recorded plan";
    case debug::PlanSource::Model:
      break;
  }
  return "No model loaded: File > Open model, drop a .safetensors file here, or pass --model "
         "FILE.";
}

int input_row(const debug::Session& s, std::int64_t id) {
  if (!s.has_plan()) return -1;
  const auto& ids = s.inputs().agent_ids;
  const auto it = std::find(ids.begin(), ids.end(), id);
  return it == ids.end() ? -1 : static_cast<int>(it - ids.begin());
}

void explain_missing_output(const debug::Session& s, const char* what, const char* record,
                            const char* reply) {
  const bool recorded = s.plan_source() == debug::PlanSource::Recorded;
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled("The %s gave no %s (%s).",
                      std::string(debug::to_string(s.plan_source())).c_str(), what,
                      recorded ? record : reply);
  ImGui::PopTextWrapPos();
}

namespace {

// Frames in which no widget was active; a change joins the one before it when a widget has been
// active throughout (one drag of a slider is one undo step).
long long idle_frames = 0, idle_frames_at_last_change = -1;

}  // namespace

void note_ui_frame() {
  if (!ImGui::IsAnyItemActive()) ++idle_frames;
}

void apply_settings(debug::Session& s, HostLink& h, const model::InferenceSettings& next) {
  if (next == s.settings()) return;
  const bool merge = ImGui::IsAnyItemActive() && idle_frames == idle_frames_at_last_change;
  try {
    s.change_settings(next, merge);
    idle_frames_at_last_change = idle_frames;
  } catch (const std::exception& e) {
    h.status = std::string("parameters not applied: ") + e.what();
  }
}

void undo_settings(debug::Session& s, HostLink& h, bool redo) {
  const std::string what =
      redo ? s.history().redo_label(s.settings()) : s.history().undo_label(s.settings());
  if (redo ? s.redo() : s.undo()) {
    h.status = std::string(redo ? "redo: " : "undo: ") + what;
  } else {
    h.status = redo ? "nothing to redo" : "nothing to undo";
  }
}

std::vector<CompareTarget> compare_targets(const debug::Session& s) {
  std::vector<CompareTarget> out;
  if (s.has_model()) out.emplace_back().label = "the model, default settings";
  for (auto src :
       {debug::PlanSource::Model, debug::PlanSource::Recorded, debug::PlanSource::Planner}) {
    if (src == s.plan_source() || !s.source_available(src)) continue;
    CompareTarget& t = out.emplace_back();
    t.source = src;
    t.label = debug::to_string(src);
  }
  return out;
}

std::optional<CompareTarget> compare_target(const debug::Session& s, const ViewState& v) {
  for (const CompareTarget& t : compare_targets(s)) {
    if ((t.source ? static_cast<int>(*t.source) : -1) == v.compare_against) return t;
  }
  return std::nullopt;
}

std::string describe_settings_short(const model::InferenceSettings& s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s tau %.1f K %d S %d %s%s%s",
                s.strategy == model::NeighbourStrategy::Radius ? "radius" : "nearest", s.tau, s.K,
                s.S, std::string(model::to_string(s.solver)).c_str(),
                s.excluded.empty() ? "" : (numbered(" -", s.excluded.size())).c_str(),
                s.ignore_static ? " no-static" : "");
  std::string out = buf;
  if (s.min_score > 0) {
    std::snprintf(buf, sizeof buf, " score>=%.2f", s.min_score);
    out += buf;
  }
  return out;
}

std::string describe_shown_plan(const debug::Session& s, bool defaults) {
  const auto src = s.plan_source();
  std::string out = defaults ? "the model, default settings" : std::string(debug::to_string(src));
  if (src == debug::PlanSource::Planner && s.external_planner() &&
      !s.external_planner()->name().empty())
    out += " (" + s.external_planner()->name() + ")";
  if (src != debug::PlanSource::Recorded) out += ": " + describe_settings_short(s.settings());
  if (!s.has_plan()) out += " - no plan for this frame";
  return out;
}

void same_line_if_fits(float width) {
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  if (ImGui::GetItemRectMax().x + spacing + width <= right) ImGui::SameLine();
}

float button_width(const char* label) {
  return ImGui::CalcTextSize(label, nullptr, true).x + 2 * ImGui::GetStyle().FramePadding.x;
}

float checkbox_width(const char* label) {
  const ImGuiStyle& st = ImGui::GetStyle();
  return ImGui::GetFrameHeight() + st.ItemInnerSpacing.x +
         ImGui::CalcTextSize(label, nullptr, true).x;
}

}  // namespace gw::viewer
