#include "panels/compare_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "panels/panel_common.hpp"
#include "panels/plan_column.hpp"
#include "plot.hpp"
#include "theme.hpp"

namespace gw::viewer {

namespace {

// Both plans and the ground truth in the ego frame, forward up (x: to the left is negative y).
void plans_plot(const std::vector<Point2>& cur, const std::vector<Point2>& def,
                const std::vector<Point2>& gt, ImVec2 size) {
  auto series = [](const std::string& name, const std::vector<Point2>& pts, const Rgba& colour,
                   float width) {
    PlotSeries s{name, {0.0}, {0.0}, colour, width};
    for (const Point2& p : pts) {
      s.x.push_back(-p.y);
      s.y.push_back(p.x);
    }
    return s;
  };
  draw_plot("plans", size, {"left (m, ego frame)", "forward (m)"},
            {series("ground truth", gt, palette::kGroundTruth, 1.0f),
             series("against (right)", def, palette::kDefaultPlan, 2.0f),
             series("shown (left)", cur, palette::kChosenPlan, 2.0f)});
}

void aligned_table(const PlanColumn& a, const PlanColumn& b, bool deterministic) {
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV |
                                ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_ScrollX;
  if (!ImGui::BeginTable("columns", 3, flags)) return;
  ImGui::TableSetupScrollFreeze(1, 0);
  ImGui::TableSetupColumn("", ImGuiTableColumnFlags_WidthFixed);
  ImGui::TableSetupColumn("shown (left)");
  ImGui::TableSetupColumn("against (right)");
  ImGui::TableHeadersRow();
  auto row = [&](const char* name, const std::string& x, const std::string& y) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextDisabled("%s", name);
    ImGui::TableSetColumnIndex(1);
    ImGui::TextColored(to_imvec4(palette::kChosenPlan), "%s", x.c_str());
    ImGui::TableSetColumnIndex(2);
    ImGui::TextColored(to_imvec4(palette::kDefaultPlan), "%s", y.c_str());
  };
  row("plan", a.plan, b.plan);
  if (a.has_plan || b.has_plan) {
    row("chosen", a.chosen, b.chosen);
    row("L2 @1,2,3 s (m)", a.l2, b.l2);
    row("first collision", a.collisions, b.collisions);
    row("neighbours", a.neighbours, b.neighbours);
    row("top attention", a.attention, b.attention);
    row("alpha per mode", a.alpha, b.alpha);
    if (!deterministic) row("plan time", a.time, b.time);
  }
  ImGui::EndTable();
}

}  // namespace

void draw_compare_panel(debug::Session& s, ViewState& v) {
  const auto targets = compare_targets(s);
  if (targets.empty()) {
    ImGui::TextDisabled("Nothing to compare with: load a model, or open a scene with recordings.");
    return;
  }
  auto target = compare_target(s, v);
  if (!target) {
    target = targets.front();
    v.compare_against = target->source ? static_cast<int>(*target->source) : -1;
  }
  ImGui::SetNextItemWidth(200 * ui_scale());
  if (ImGui::BeginCombo("against", target->label.c_str())) {
    for (const CompareTarget& t : targets) {
      if (ImGui::Selectable(t.label.c_str(), t.label == target->label))
        v.compare_against = t.source ? static_cast<int>(*t.source) : -1;
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::Checkbox("split view", &v.split);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "Both plans side by side in the scene view: one camera, frame and selection.");
  target = compare_target(s, v);
  if (!target) return;
  const PlanColumn left = column_of(s, v, false);
  PlanColumn right;
  {
    const auto shown = s.show_other(target->source);
    right = column_of(s, v, !target->source);
  }
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float table_h = ImGui::GetTextLineHeightWithSpacing() * 9.5f;
  ImGui::BeginChild("aligned", ImVec2(avail.x, std::min(table_h, avail.y)));
  aligned_table(left, right, v.deterministic);
  ImGui::EndChild();
  if (!left.has_plan || !right.has_plan) return;
  double gap = 0, end_gap = 0;
  for (std::size_t k = 0; k < std::min(left.points.size(), right.points.size()); ++k) {
    const double d =
        std::hypot(left.points[k].x - right.points[k].x, left.points[k].y - right.points[k].y);
    gap += d / static_cast<double>(left.points.size());
    end_gap = d;
  }
  ImGui::Text("plans differ %.2f m on average, %.2f m at the end", gap, end_gap);
  if (!target->source && !v.split)
    ImGui::Checkbox("overlay the default plan in the scene", &v.show_default_plan);
  const Frame& f = s.current_frame();
  std::vector<Point2> gt;
  const double c = std::cos(f.ego.pose.yaw), sn = std::sin(f.ego.pose.yaw);
  for (const Pose& p : f.ego.future) {
    const double dx = p.x - f.ego.pose.x, dy = p.y - f.ego.pose.y;
    gt.push_back({c * dx + sn * dy, -sn * dx + c * dy});
  }
  const ImVec2 rest = ImGui::GetContentRegionAvail();
  if (rest.y > 30) plans_plot(left.points, right.points, gt, rest);
}

}  // namespace gw::viewer
