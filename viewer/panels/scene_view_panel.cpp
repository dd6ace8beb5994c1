#include "panels/scene_view_panel.hpp"

#include <algorithm>
#include <cmath>

#include "panels/panel_common.hpp"
#include "panels/plan_column.hpp"
#include "theme.hpp"

namespace gw::viewer {

void SceneViewPanel::toolbar(debug::Session& s, ViewState& v) {
  int mode = v.camera.mode == Camera::Mode::Bev ? 0 : 1;
  ImGui::SetNextItemWidth(110 * ui_scale());
  if (ImGui::Combo("##view", &mode, "bird's eye\0chase 3-D\0")) {
    v.camera.mode = mode == 0 ? Camera::Mode::Bev : Camera::Mode::Chase;
  }
  ImGui::SameLine();
  ImGui::Checkbox("follow ego", &v.follow_ego);
  ImGui::SameLine();
  ImGui::Checkbox("ego up", &v.ego_up);
  ImGui::SameLine();
  std::vector<debug::PlanSource> sources;
  for (auto src :
       {debug::PlanSource::Model, debug::PlanSource::Recorded, debug::PlanSource::Planner}) {
    if (s.source_available(src)) sources.push_back(src);
  }
  if (sources.size() > 1) {
    ImGui::SetNextItemWidth(130 * ui_scale());
    if (ImGui::BeginCombo("##source", std::string(debug::to_string(s.plan_source())).c_str())) {
      for (auto src : sources) {
        if (ImGui::Selectable(std::string(debug::to_string(src)).c_str(), src == s.plan_source()))
          s.set_plan_source(src);
      }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
  }
  if (ImGui::Button("Overlays")) ImGui::OpenPopup("overlays");
  if (ImGui::BeginPopup("overlays")) {
    ImGui::Checkbox("tau circle", &v.show_tau_circle);
    ImGui::Checkbox("attention edges", &v.show_edges);
    ImGui::Checkbox("history trails", &v.show_history);
    ImGui::Checkbox("ground-truth futures", &v.show_gt_future);
    ImGui::Checkbox("predicted agent modes", &v.show_agent_modes);
    ImGui::Checkbox("  ... of every agent (not only neighbours)", &v.modes_of_all_agents);
    ImGui::Checkbox("ego plans", &v.show_plans);
    ImGui::Checkbox("default-parameter plan", &v.show_default_plan);
    ImGui::Checkbox("collision (ego box and partner)", &v.show_collisions);
    ImGui::Checkbox("drivable area and route", &v.show_road);
    ImGui::Checkbox("tracked plan (with the Driving score panel)", &v.show_tracked);
    ImGui::Checkbox("labels", &v.show_labels);
    ImGui::Checkbox("  ... of every agent near the centre (not only those the plan uses)",
                    &v.all_labels);
    ImGui::Separator();
    ImGui::Checkbox("split: the Compare panel's plan on the right", &v.split);
    ImGui::EndPopup();
  }
}

void SceneViewPanel::follow(const debug::Session& s, ViewState& v, float height) {
  if (!v.follow_ego || !s.has_scene() || s.frame_count() == 0) return;
  const Pose& e = s.current_frame().ego.pose;
  const float yaw = static_cast<float>(e.yaw);
  v.camera.chase_heading = yaw;
  v.camera.up_heading = v.ego_up ? yaw : 1.5708f;
  // Bird's eye with the ego up: look further ahead than behind.
  const float ahead = v.ego_up && v.camera.mode == Camera::Mode::Bev
                          ? 0.22f * height / v.camera.pixels_per_metre
                          : 0.0f;
  v.camera.centre = Eigen::Vector2f(static_cast<float>(e.x) + ahead * std::cos(yaw),
                                    static_cast<float>(e.y) + ahead * std::sin(yaw));
}

void SceneViewPanel::draw(debug::Session& s, ViewState& v, HostLink& host) {
  toolbar(s, v);
  if (s.has_scene()) {
    ImGui::SameLine();
    ImGui::TextDisabled("%s  frame %zu  %.1f px/m", s.scene().name.c_str(), s.frame(),
                        v.camera.pixels_per_metre);
  }
  const ImVec2 size = ImGui::GetContentRegionAvail();
  if (size.x < 8 || size.y < 8) return;
  const auto other = compare_target(s, v);
  if (!v.split || !s.has_scene() || !other) {
    follow(s, v, size.y);
    main_.draw(s, v, host, size, 0);
    return;
  }
  const float gap = 4;
  const ImVec2 half(std::floor(0.5f * (size.x - gap)), size.y);
  follow(s, v, size.y);
  auto caption = caption_of(column_of(s, v, false));
  caption.front() = "left: " + caption.front();
  main_.draw(s, v, host, half, 0, caption);
  ImGui::SameLine(0, gap);
  const auto shown = s.show_other(other->source);
  caption = caption_of(column_of(s, v, !other->source));
  caption.front() = "right: " + caption.front();
  // The cache tells the defaults (variant 1) from each other source (2 + source).
  other_.draw(s, v, host, half, other->source ? 2 + static_cast<int>(*other->source) : 1, caption,
              false);
}
}  // namespace gw::viewer
