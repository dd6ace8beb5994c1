#include "panels/scene_picture.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "agent_picking.hpp"
#include "gw/debug/driving_score_view.hpp"
#include "panels/panel_common.hpp"
#include "render/gl.hpp"
#include "theme.hpp"
#include "ui_probe.hpp"

namespace gw::viewer {

namespace {

// The scene picture is opaque and drawn at its own size: without blending (and with nearest
// sampling, set on the texture) a software rasteriser spends much less on its half a million
// pixels.
void disable_blending(const ImDrawList*, const ImDrawCmd*) {
  glDisable(GL_BLEND);
}

// What every colour of the picture means, bottom left.
void draw_legend(ImDrawList* dl, const ImVec2& origin, const ImVec2& size) {
  struct Entry {
    const char* text;
    Rgba colour;
  };
  const Entry entries[] = {{"ego", palette::kEgo},
                           {"neighbour (in K)", palette::kSelected},
                           {"within tau, trimmed by K", palette::kCandidate},
                           {"excluded", palette::kExcluded},
                           {"inspected", palette::kInspected},
                           {"chosen plan", palette::kChosenPlan},
                           {"other modes (by confidence)", sequential(0.45f)},
                           {"default-parameter plan", palette::kDefaultPlan},
                           {"ground truth", palette::kGroundTruth},
                           {"attention edge (by weight)", palette::kAttention},
                           {"collision: planned ego box, partner", palette::kCollision},
                           {"route", palette::kRoute.with_alpha(0.7f)},
                           {"tracked plan (Driving score)", palette::kTracked}};
  const float u = ui_scale(), row = ImGui::GetTextLineHeight() + 2 * u;
  float wide = 0;
  for (const Entry& e : entries) wide = std::max(wide, ImGui::CalcTextSize(e.text).x);
  float y = origin.y + size.y - 8 * u - row * static_cast<float>(std::size(entries));
  dl->AddRectFilled(ImVec2(origin.x + 6 * u, y - 4 * u),
                    ImVec2(origin.x + 36 * u + wide, origin.y + size.y - 6 * u),
                    IM_COL32(15, 16, 18, 190), 3);
  for (const Entry& e : entries) {
    dl->AddRectFilled(ImVec2(origin.x + 12 * u, y + 3 * u), ImVec2(origin.x + 24 * u, y + 11 * u),
                      to_imu32(e.colour));
    dl->AddText(ImVec2(origin.x + 30 * u, y), IM_COL32(220, 220, 220, 255), e.text);
    y += row;
  }
}

}  // namespace

void ScenePicture::interact(const debug::Session& s, ViewState& v, const ImVec2& origin,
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
  const ImVec2 m(io.MousePos.x - origin.x, io.MousePos.y - origin.y);
  // Shift+drag draws a lasso (marks every agent inside); a plain drag pans the bird's eye.
  const bool lasso = io.KeyShift && ImGui::IsMouseDragging(ImGuiMouseButton_Left);
  if (lasso) {
    const ImVec2 d = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0);
    lasso_from_ = ImVec2(m.x - d.x, m.y - d.y);
    lasso_active_ = true;
    ImGui::GetWindowDrawList()->AddRect(ImVec2(origin.x + lasso_from_.x, origin.y + lasso_from_.y),
                                        io.MousePos, to_imu32(palette::kInspected), 0, 0, 1.5f);
  } else if (ImGui::IsMouseDragging(ImGuiMouseButton_Left) && v.camera.mode == Camera::Mode::Bev &&
             !lasso_active_) {
    const Eigen::Vector2f now(m.x, m.y);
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
  if (!ImGui::IsMouseReleased(ImGuiMouseButton_Left) || !s.has_scene()) return;
  const Frame& f = s.current_frame();
  if (lasso_active_) {
    lasso_active_ = false;
    for (std::int64_t id :
         agents_in_rect(f, v.camera, w, h, lasso_from_.x, lasso_from_.y, m.x, m.y))
      v.marked_agents.insert(id);
    return;
  }
  const ImVec2 d = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0);
  if (d.x != 0 || d.y != 0) return;
  // A click picks the agent nearest to the pointer; Shift+click adds it to (or takes it out of)
  // the marked agents, to exclude several at once.
  const auto pick = agent_at(f, v.camera, w, h, m.x, m.y, 24.0f);
  if (io.KeyShift) {
    if (pick && !v.marked_agents.erase(*pick)) v.marked_agents.insert(*pick);
  } else {
    v.marked_agents.clear();
  }
  v.selected_agent = pick;
}

void ScenePicture::overlay_text(const debug::Session& s, const ViewState& v, const ImVec2& origin,
                                const ImVec2& size, const std::vector<std::string>& caption,
                                bool legend) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(origin, ImVec2(origin.x + size.x, origin.y + size.y), true);
  const int w = static_cast<int>(size.x), h = static_cast<int>(size.y);
  for (std::size_t i = 0; i < labels_.size() && i < placed_.size(); ++i) {
    const LabelPlacement& at = placed_[i];
    if (!at.shown) continue;
    const SceneLabel& l = labels_[i];
    const ImVec2 p(origin.x + at.x, origin.y + at.y);
    if (at.leader) {
      const auto a = v.camera.project(l.world, w, h);
      const ImVec2 size_px = ImGui::CalcTextSize(l.text.c_str());
      const ImVec2 near(std::clamp(origin.x + a->x(), p.x, p.x + size_px.x),
                        std::clamp(origin.y + a->y(), p.y, p.y + size_px.y));
      dl->AddLine(ImVec2(origin.x + a->x(), origin.y + a->y()), near,
                  to_imu32(l.colour.with_alpha(0.6f)), 1.0f);
    }
    dl->AddText(ImVec2(p.x + 1, p.y + 1), IM_COL32(0, 0, 0, 200), l.text.c_str());
    dl->AddText(p, to_imu32(l.colour), l.text.c_str());
  }
  if (legend) draw_legend(dl, origin, size);
  float banner_y = origin.y + 8;
  if (!caption.empty()) {
    float wide = 0;
    for (const std::string& line : caption)
      wide = std::max(wide, ImGui::CalcTextSize(line.c_str()).x);
    const float line_h = ImGui::GetTextLineHeight() + 1;
    const float box_h = line_h * static_cast<float>(caption.size());
    dl->AddRectFilled(ImVec2(origin.x + 4, origin.y + 4),
                      ImVec2(origin.x + 16 + wide, origin.y + 10 + box_h),
                      IM_COL32(15, 16, 18, 215), 3);
    float y = origin.y + 7;
    for (std::size_t i = 0; i < caption.size(); ++i) {
      dl->AddText(ImVec2(origin.x + 10, y),
                  i == 0 ? IM_COL32(240, 240, 240, 255) : IM_COL32(200, 200, 200, 255),
                  caption[i].c_str());
      y += line_h;
    }
    banner_y += box_h + 6;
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
    dl->AddText(ImVec2(origin.x + 10, banner_y),
                fault ? to_imu32(palette::kCollision) : IM_COL32(255, 200, 90, 255), line.c_str());
    ImGui::PopClipRect();
  } else if (s.has_scene() && s.plan_source() == debug::PlanSource::Recorded) {
    dl->AddText(ImVec2(origin.x + 10, banner_y), IM_COL32(255, 200, 90, 255),
                s.recorded() ? "Plan source: recorded (the scene's recorded.plan)."
                             : "Plan source: recorded; no recorded plan at this frame.");
  } else if (s.has_scene() && !s.has_model()) {
    dl->AddText(ImVec2(origin.x + 10, banner_y), IM_COL32(255, 200, 90, 255),
                "No model loaded: the recorded scene only (File > Open model).");
  }
  dl->PopClipRect();
}

ScenePicture::Key ScenePicture::key_of(const debug::Session& s, const ViewState& v, int w, int h) {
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
  k.flags = {v.show_tau_circle,     v.show_edges, v.show_history,    v.show_gt_future,
             v.show_agent_modes,    v.show_plans, v.show_labels,     v.show_default_plan,
             v.modes_of_all_agents, v.follow_ego, v.show_collisions, v.all_labels};
  k.collision_row = v.collision_row;
  k.source = static_cast<int>(s.plan_source());
  k.head = v.attention_head;
  k.query = v.attention_query;
  k.selected = v.selected_agent.value_or(-1);
  k.marked = v.marked_agents;
  k.driving_score = v.driving_score ? v.driving_score->serial() : 0;
  k.score_focus = v.score_focus;
  k.score_focus_step = v.score_focus_step;
  k.road = v.show_road;
  k.tracked = v.show_tracked;
  k.width = w;
  k.height = h;
  return k;
}

void ScenePicture::render(const debug::Session& s, const ViewState& v, int w, int h, bool smooth) {
  RenderTarget& target = smooth ? smooth_ : fast_;
  target.resize(w, h);
  target.bind_for_drawing();
  renderer_.render(s, v, w, h, labels_);
  // Where each label goes, kept apart (the ego, collisions and the inspected agent always shown).
  std::vector<LabelRequest> requests;
  for (const SceneLabel& l : labels_) {
    const auto p = v.camera.project(l.world, w, h);
    const ImVec2 size = ImGui::CalcTextSize(l.text.c_str());
    requests.push_back({p ? p->x() : -1.0f, p ? p->y() : -1.0f, size.x, size.y, l.priority});
  }
  placed_ =
      place_labels(requests, static_cast<float>(w), static_cast<float>(h), label_priority::kAlways);
  target.resolve();
  shown_ = &target;
}

// Whether the multisampled picture is shown (it follows the fast one once the view holds still),
// and where each agent of the frame is on the screen.
void ScenePicture::note_for_tests(const debug::Session& s, const ViewState& v, const ImVec2& origin,
                                  int w, int h) const {
  probe::value("scene/settled", shown_ == &smooth_);
  if (!s.has_scene()) return;
  for (const AgentState& a : s.current_frame().agents) {
    const auto p = v.camera.project(
        Eigen::Vector3f(static_cast<float>(a.pose.x), static_cast<float>(a.pose.y), 0.0f), w, h);
    if (!p || p->x() < 0 || p->y() < 0 || p->x() >= w || p->y() >= h) continue;
    const ImVec2 at(origin.x + p->x(), origin.y + p->y());
    probe::rect("scene/agent/" + std::to_string(a.id), at, at);
  }
}

void ScenePicture::draw(debug::Session& s, ViewState& v, HostLink& host, const ImVec2& size,
                        int variant, const std::vector<std::string>& caption, bool legend) {
  const int w = static_cast<int>(size.x), h = static_cast<int>(size.y);
  Key key = key_of(s, v, w, h);
  key.variant = variant;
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
  if (probe::enabled() && variant == 0) note_for_tests(s, v, origin, w, h);
  interact(s, v, origin, extent);
  overlay_text(s, v, origin, extent, caption, legend);
}

}  // namespace gw::viewer
