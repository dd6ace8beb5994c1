#include "panels/scene_view_panel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "panels/panel_common.hpp"
#include "render/gl.hpp"

namespace gw::viewer {

void SceneViewPanel::toolbar(debug::Session& s, ViewState& v) {
  int mode = v.camera.mode == Camera::Mode::Bev ? 0 : 1;
  ImGui::SetNextItemWidth(110);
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
    ImGui::SetNextItemWidth(130);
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
    ImGui::Checkbox("labels", &v.show_labels);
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

void SceneViewPanel::interact(const debug::Session& s, ViewState& v, const ImVec2& origin,
                              const ImVec2& size) {
  if (!ImGui::IsItemHovered()) return;
  ImGuiIO& io = ImGui::GetIO();
  if (io.MouseWheel != 0) {
    if (v.camera.mode == Camera::Mode::Bev) {
      v.camera.pixels_per_metre =
          std::clamp(v.camera.pixels_per_metre * std::pow(1.15f, io.MouseWheel), 0.5f, 80.0f);
    } else {
      v.camera.chase_distance =
          std::clamp(v.camera.chase_distance * std::pow(0.9f, io.MouseWheel), 4.0f, 80.0f);
      v.camera.chase_height = 0.5f * v.camera.chase_distance;
    }
  }
  const int w = static_cast<int>(size.x), h = static_cast<int>(size.y);
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left) && v.camera.mode == Camera::Mode::Bev) {
    const Eigen::Vector2f now(io.MousePos.x - origin.x, io.MousePos.y - origin.y);
    const Eigen::Vector2f before = now - Eigen::Vector2f(io.MouseDelta.x, io.MouseDelta.y);
    v.camera.centre += v.camera.unproject_bev(before, w, h) - v.camera.unproject_bev(now, w, h);
    v.follow_ego = false;
  }
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Right)) {
    v.camera.up_heading += io.MouseDelta.x * 0.005f;
    v.camera.chase_heading += io.MouseDelta.x * 0.005f;
    v.ego_up = false;
    v.follow_ego = v.follow_ego && v.camera.mode == Camera::Mode::Bev;
  }
  // A click without a drag picks the agent nearest to the pointer.
  if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) &&
      ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0).x == 0 &&
      ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0).y == 0 && s.has_scene()) {
    const ImVec2 m(io.MousePos.x - origin.x, io.MousePos.y - origin.y);
    float best = 24.0f * 24.0f;
    std::optional<std::int64_t> pick;
    for (const AgentState& a : s.current_frame().agents) {
      const auto p = v.camera.project(
          Eigen::Vector3f(static_cast<float>(a.pose.x), static_cast<float>(a.pose.y), 0.5f), w, h);
      if (!p) continue;
      const float d = (p->x() - m.x) * (p->x() - m.x) + (p->y() - m.y) * (p->y() - m.y);
      if (d < best) {
        best = d;
        pick = a.id;
      }
    }
    v.selected_agent = pick;
  }
}

void SceneViewPanel::overlay_text(const debug::Session& s, const ViewState& v, const ImVec2& origin,
                                  const ImVec2& size) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);
  const int w = static_cast<int>(size.x), h = static_cast<int>(size.y);
  for (const SceneLabel& l : labels_) {
    const auto p = v.camera.project(l.world, w, h);
    if (!p) continue;
    const ImVec2 at(origin.x + p->x() + 6, origin.y + p->y() - 14);
    dl->AddText(ImVec2(at.x + 1, at.y + 1), IM_COL32(0, 0, 0, 200), l.text.c_str());
    dl->AddText(at, to_imu32(l.colour), l.text.c_str());
  }
  // Legend, bottom left.
  struct Entry {
    const char* text;
    Rgba colour;
  };
  const Entry entries[] = {{"ego", palette::kEgo},
                           {"selected neighbour", palette::kSelected},
                           {"within tau, trimmed by K", palette::kCandidate},
                           {"excluded", palette::kExcluded},
                           {"inspected", palette::kInspected},
                           {"chosen plan (others by confidence)", sequential(1.0f)},
                           {"ground truth", palette::kGroundTruth},
                           {"collision: planned ego box, partner", palette::kCollision}};
  float y = origin.y + size.y - 8 - 15.0f * static_cast<float>(std::size(entries));
  dl->AddRectFilled(ImVec2(origin.x + 6, y - 4), ImVec2(origin.x + 236, origin.y + size.y - 6),
                    IM_COL32(15, 16, 18, 190), 3);
  for (const Entry& e : entries) {
    dl->AddRectFilled(ImVec2(origin.x + 12, y + 3), ImVec2(origin.x + 24, y + 11),
                      to_imu32(e.colour));
    dl->AddText(ImVec2(origin.x + 30, y), IM_COL32(220, 220, 220, 255), e.text);
    y += 15;
  }
  if (s.has_scene() && s.plan_source() == debug::PlanSource::Planner) {
    const std::string status = s.plan_status();
    const auto* q = s.external_planner();
    std::string line = "Plan source: " + (q->name().empty() ? q->command() : q->name());
    if (!q->fault().empty()) {
      line += " - failed: the Parameters panel has why, and Restart";
    } else if (!status.empty()) {
      line += " - " + status;
    }
    if (!s.has_plan() && status.empty()) line += " - no answer for this frame yet";
    const bool fault = !q->fault().empty();
    ImGui::PushClipRect(origin, ImVec2(origin.x + size.x - 10, origin.y + size.y), true);
    dl->AddText(ImVec2(origin.x + 10, origin.y + 8),
                fault ? to_imu32(palette::kCollision) : IM_COL32(255, 200, 90, 255), line.c_str());
    ImGui::PopClipRect();
  } else if (s.has_scene() && s.plan_source() == debug::PlanSource::Recorded) {
    dl->AddText(ImVec2(origin.x + 10, origin.y + 8), IM_COL32(255, 200, 90, 255),
                s.recorded() ? "Plan source: recorded (the scene's recorded.plan)."
                             : "Plan source: recorded; no recorded plan at this frame.");
  } else if (s.has_scene() && !s.has_model()) {
    dl->AddText(ImVec2(origin.x + 10, origin.y + 8), IM_COL32(255, 200, 90, 255),
                "No model loaded: the recorded scene only (File > Open model).");
  }
  dl->PopClipRect();
}

SceneViewPanel::Key SceneViewPanel::key_of(const debug::Session& s, const ViewState& v, int w,
                                           int h) {
  Key k;
  k.scene = s.has_scene() ? &s.scene() : nullptr;
  k.model = s.weights();
  k.frame = s.frame();
  k.replans = s.replans();
  k.shown_plan = s.shown_plan_serial();
  k.flow_t = s.flow_t();
  const Camera& c = v.camera;
  k.camera = {c.mode == Camera::Mode::Chase ? 1.0f : 0.0f,
              c.centre.x(),
              c.centre.y(),
              c.up_heading,
              c.pixels_per_metre,
              c.chase_heading,
              c.chase_distance,
              c.chase_height};
  k.flags = {v.show_tau_circle,     v.show_edges, v.show_history,   v.show_gt_future,
             v.show_agent_modes,    v.show_plans, v.show_labels,    v.show_default_plan,
             v.modes_of_all_agents, v.follow_ego, v.show_collisions};
  k.collision_row = v.collision_row;
  k.source = static_cast<int>(s.plan_source());
  k.head = v.attention_head;
  k.query = v.attention_query;
  k.selected = v.selected_agent.value_or(-1);
  k.width = w;
  k.height = h;
  return k;
}

namespace {

// The scene picture is opaque and drawn at its own size: without blending (and with nearest
// sampling, set on the texture) a software rasteriser spends much less on its half a million
// pixels.
void disable_blending(const ImDrawList*, const ImDrawCmd*) {
  glDisable(GL_BLEND);
}

}  // namespace

void SceneViewPanel::render(const debug::Session& s, const ViewState& v, int w, int h,
                            bool smooth) {
  RenderTarget& target = smooth ? smooth_ : fast_;
  target.resize(w, h);
  target.bind_for_drawing();
  renderer_.render(s, v, w, h, labels_);
  target.resolve();
  shown_ = &target;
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
  const int w = static_cast<int>(size.x), h = static_cast<int>(size.y);
  follow(s, v, size.y);
  const Key key = key_of(s, v, w, h);
  const double now = ImGui::GetTime();
  if (!rendered_ || !(*rendered_ == key)) {
    const bool streaming = now - changed_at_ < kSettleSeconds;
    render(s, v, w, h, v.deterministic || !streaming);
    rendered_ = key;
    changed_at_ = now;
  } else if (shown_ == &fast_ && now - changed_at_ >= kSettleSeconds) {
    render(s, v, w, h, true);
  }
  if (shown_ == &fast_) host.redraw_requested = true;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 extent(static_cast<float>(w), static_cast<float>(h));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddCallback(disable_blending, nullptr);
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<std::intptr_t>(shown_->texture())), extent,
               ImVec2(0, 1), ImVec2(1, 0));
  dl->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
  interact(s, v, origin, extent);
  overlay_text(s, v, origin, extent);
}

}  // namespace gw::viewer
