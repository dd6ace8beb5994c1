#include "panels/compare_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "panels/panel_common.hpp"

namespace gw::viewer {

namespace {

std::string describe(const model::InferenceSettings& s) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s tau %.1f K %d S %d %s%s",
                s.strategy == model::NeighbourStrategy::Radius ? "radius" : "nearest", s.tau, s.K,
                s.S, std::string(model::to_string(s.solver)).c_str(),
                s.excluded.empty() ? "" : (numbered(" -", s.excluded.size())).c_str());
  return buf;
}

void plans_plot(const std::vector<Point2>& cur, const std::vector<Point2>& def,
                const std::vector<Point2>& gt, ImVec2 size) {
  const ImVec2 a = ImGui::GetCursorScreenPos();
  const ImVec2 b(a.x + size.x, a.y + size.y);
  ImGui::Dummy(size);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(a, b, IM_COL32(24, 26, 30, 255));
  dl->AddRect(a, b, IM_COL32(70, 72, 78, 255));
  double reach = 5;
  for (const auto* v : {&cur, &def, &gt}) {
    for (const Point2& p : *v) reach = std::max({reach, std::fabs(p.x), std::fabs(p.y)});
  }
  const float scale = static_cast<float>((std::min(size.x, size.y) - 16) / (2 * reach));
  // Ego frame: forward (+x) points up.
  auto px = [&](const Point2& p) {
    return ImVec2(a.x + 0.5f * size.x - static_cast<float>(p.y) * scale,
                  a.y + 0.5f * size.y - static_cast<float>(p.x) * scale);
  };
  auto line = [&](const std::vector<Point2>& pts, ImU32 col, float w) {
    std::vector<ImVec2> q{px({0, 0})};
    for (const Point2& p : pts) q.push_back(px(p));
    dl->AddPolyline(q.data(), static_cast<int>(q.size()), col, 0, w);
  };
  line(gt, IM_COL32(255, 255, 255, 160), 1.0f);
  line(def, to_imu32(palette::kDefaultPlan), 2.0f);
  line(cur, to_imu32(sequential(1.0f)), 2.0f);
  dl->AddCircleFilled(px({0, 0}), 3, to_imu32(palette::kEgo));
}

// The plans Compare can set the shown one against, for this session: (label, compare_against).
std::vector<std::pair<std::string, int>> references(const debug::Session& s) {
  std::vector<std::pair<std::string, int>> out;
  if (s.has_model()) out.emplace_back("the model, default settings", -1);
  for (auto src :
       {debug::PlanSource::Model, debug::PlanSource::Recorded, debug::PlanSource::Planner}) {
    if (src != s.plan_source() && s.source_available(src))
      out.emplace_back(std::string(debug::to_string(src)), static_cast<int>(src));
  }
  return out;
}

}  // namespace

void draw_compare_panel(debug::Session& s, ViewState& v) {
  const auto refs = references(s);
  if (refs.empty()) {
    ImGui::TextDisabled("Nothing to compare with: load a model, or open a scene with recordings.");
    return;
  }
  if (std::none_of(refs.begin(), refs.end(),
                   [&](const auto& r) { return r.second == v.compare_against; }))
    v.compare_against = refs.front().second;
  const bool defaults = v.compare_against < 0;
  const model::Trace* other =
      defaults ? &s.default_trace() : s.trace_of(static_cast<debug::PlanSource>(v.compare_against));
  std::string label;
  for (const auto& r : refs) {
    if (r.second == v.compare_against) label = r.first;
  }
  // With only the model there is one thing to compare with: its defaults, as ever.
  const bool only_defaults = refs.size() == 1 && defaults;
  ImGui::SetNextItemWidth(220);
  if (!only_defaults && ImGui::BeginCombo("against", label.c_str())) {
    for (const auto& r : refs) {
      if (ImGui::Selectable(r.first.c_str(), r.second == v.compare_against))
        v.compare_against = r.second;
    }
    ImGui::EndCombo();
  }
  if (!other) {
    ImGui::TextDisabled("The %s has no plan for this frame.", label.c_str());
    return;
  }
  const auto& cur = s.trace().decoded;
  const auto& def = other->decoded;
  const auto cur_pts = debug::plan_points(cur, cur.chosen_mode);
  const auto def_pts = debug::plan_points(def, def.chosen_mode);
  const std::string shown(debug::to_string(s.plan_source()));
  if (only_defaults) {
    ImGui::TextColored(to_imvec4(sequential(1.0f)), "current: %s", describe(s.settings()).c_str());
    ImGui::TextColored(to_imvec4(palette::kDefaultPlan), "default: %s",
                       describe(s.default_settings()).c_str());
  } else {
    ImGui::TextColored(to_imvec4(sequential(1.0f)), "shown: %s%s", shown.c_str(),
                       s.plan_source() == debug::PlanSource::Recorded
                           ? ""
                           : (", " + describe(s.settings())).c_str());
    ImGui::TextColored(to_imvec4(palette::kDefaultPlan), "against: %s%s", label.c_str(),
                       defaults ? (", " + describe(s.default_settings())).c_str() : "");
  }
  double gap = 0, end_gap = 0;
  for (std::size_t k = 0; k < std::min(cur_pts.size(), def_pts.size()); ++k) {
    const double d = std::hypot(cur_pts[k].x - def_pts[k].x, cur_pts[k].y - def_pts[k].y);
    gap += d / static_cast<double>(cur_pts.size());
    end_gap = d;
  }
  ImGui::Text("mode %d (%.2f) vs %d (%.2f); plans differ %.2f m on average, %.2f m at the end",
              cur.chosen_mode, cur.plan_prob(cur.chosen_mode), def.chosen_mode,
              def.plan_prob(def.chosen_mode), gap, end_gap);
  const auto& cm = s.plan_metrics();
  const auto dm =
      defaults ? s.default_plan_metrics() : metrics::evaluate_plan(s.scene(), s.frame(), def_pts);
  if (cm && dm) {
    const int k = static_cast<int>(std::min(cm->l2.size(), dm->l2.size()));
    ImGui::Text("L2 avg %.2f vs %.2f m; collision steps %d vs %d", metrics::l2_up_to(*cm, k),
                metrics::l2_up_to(*dm, k),
                static_cast<int>(std::count(cm->collision.begin(), cm->collision.end(), 1)),
                static_cast<int>(std::count(dm->collision.begin(), dm->collision.end(), 1)));
  }
  if (defaults) ImGui::Checkbox("overlay the default plan in the scene", &v.show_default_plan);
  const Frame& f = s.current_frame();
  std::vector<Point2> gt;
  const double c = std::cos(f.ego.pose.yaw), sn = std::sin(f.ego.pose.yaw);
  for (const Pose& p : f.ego.future) {
    const double dx = p.x - f.ego.pose.x, dy = p.y - f.ego.pose.y;
    gt.push_back({c * dx + sn * dy, -sn * dx + c * dy});
  }
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  plans_plot(cur_pts, def_pts, gt, ImVec2(avail.x, std::max(avail.y, 40.0f)));
}

}  // namespace gw::viewer
