#include "panels/menu_bar.hpp"

#include <imgui.h>

#include <filesystem>

#include "file_actions.hpp"
#include "panels/panel_common.hpp"
#include "theme.hpp"

namespace gw::viewer {

namespace {

std::string folder_of(const std::string& path) {
  if (path.empty()) return {};
  return std::filesystem::path(path).parent_path().string();
}

}  // namespace

float MenuBar::draw(debug::Session& s, ViewState& v, HostLink& h,
                    const std::vector<PanelSpec>& panels, bool shown) {
  float height = 0;
  if (shown && ImGui::BeginMainMenuBar()) {
    height = ImGui::GetWindowSize().y;
    if (ImGui::BeginMenu("File")) {
      if (ImGui::MenuItem("Open scene...", "Ctrl+O")) {
        dialog_.open("Open scene", folder_of(v.scene_path), {".gwscene.json"});
        pending_ = Pending::Scene;
      }
      if (ImGui::MenuItem("Open model...")) {
        dialog_.open("Open model", folder_of(v.model_path), {".safetensors"});
        pending_ = Pending::Model;
      }
      if (ImGui::MenuItem("Open evaluation results...")) {
        dialog_.open("Open evaluation results (eval --per-frame)", folder_of(v.scene_path),
                     {".csv"});
        pending_ = Pending::Results;
      }
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "a per-frame CSV of gwdebug eval or eval merge: the failure finder ranks "
            "its frames over all its scenes");
      if (ImGui::BeginMenu("Open recent", !v.recent_files.empty())) {
        std::string chosen;
        for (const std::string& path : v.recent_files) {
          if (ImGui::MenuItem(path.c_str())) chosen = path;
        }
        ImGui::EndMenu();
        if (!chosen.empty()) open_any_file(s, v, h, chosen);  // it reorders the list
      }
      ImGui::Separator();
      if (ImGui::MenuItem("Quit", "Ctrl+Q")) h.quit_requested = true;
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Edit")) {
      const std::string undo = s.history().undo_label(s.settings());
      const std::string redo = s.history().redo_label(s.settings());
      if (ImGui::MenuItem(("Undo " + undo).c_str(), "Ctrl+Z", false, !undo.empty()))
        undo_settings(s, h, false);
      if (ImGui::MenuItem(("Redo " + redo).c_str(), "Ctrl+Shift+Z", false, !redo.empty()))
        undo_settings(s, h, true);
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("View")) {
      if (ImGui::MenuItem("Bird's eye", nullptr, v.camera.mode == Camera::Mode::Bev)) {
        v.camera.mode = Camera::Mode::Bev;
      }
      if (ImGui::MenuItem("Chase 3-D", nullptr, v.camera.mode == Camera::Mode::Chase)) {
        v.camera.mode = Camera::Mode::Chase;
      }
      if (ImGui::MenuItem("Follow the ego", nullptr, v.follow_ego)) v.follow_ego = !v.follow_ego;
      if (ImGui::MenuItem("Reset camera")) {
        v.camera = Camera{.mode = v.camera.mode};
        v.follow_ego = v.ego_up = true;
      }
      ImGui::Separator();
      ImGui::MenuItem("tau circle", nullptr, &v.show_tau_circle);
      ImGui::MenuItem("attention edges", nullptr, &v.show_edges);
      ImGui::MenuItem("history trails", nullptr, &v.show_history);
      ImGui::MenuItem("ground-truth futures", nullptr, &v.show_gt_future);
      ImGui::MenuItem("predicted agent modes", nullptr, &v.show_agent_modes);
      ImGui::MenuItem("ego plans", nullptr, &v.show_plans);
      ImGui::MenuItem("default-parameter plan", nullptr, &v.show_default_plan);
      ImGui::MenuItem("labels", nullptr, &v.show_labels);
      ImGui::MenuItem("all labels", nullptr, &v.all_labels);
      ImGui::EndMenu();
    }
    if (ImGui::BeginMenu("Panels")) {
      for (const PanelSpec& p : panels) {
        if (p.id == "scene") continue;
        const bool shown = v.panel_shown(p.id, p.opt_in);
        if (ImGui::MenuItem(p.title.c_str(), nullptr, shown)) {
          if (shown) {
            v.hidden_panels.insert(p.id);
            v.opened_panels.erase(p.id);
          } else {
            v.hidden_panels.erase(p.id);
            if (p.opt_in) v.opened_panels.insert(p.id);
          }
        }
      }
      ImGui::Separator();
      if (ImGui::MenuItem("Reset the layout (dragged borders)", nullptr, false,
                          !(v.splits == LayoutSplits{})))
        v.splits = {};
      ImGui::EndMenu();
    }
    if (!v.deterministic) {
      ImGui::TextDisabled(
          "  drop a .gwscene.json or .safetensors file on the window to open it; "
          "F1: keys and mouse");
      // The last frame's drawing time (not the time between frames, which includes sleeping while
      // nothing changes), so a slow panel or scene is noticed.
      ImGui::SameLine(ImGui::GetWindowWidth() - 150 * ui_scale());
      ImGui::TextDisabled("frame %.1f ms", h.frame_ms);
    }
    ImGui::EndMainMenuBar();
  }
  const ImGuiIO& io = ImGui::GetIO();
  if (io.KeyCtrl && ImGui::IsKeyPressed('O', false) && !dialog_.is_open()) {
    dialog_.open("Open scene", folder_of(v.scene_path), {".gwscene.json"});
    pending_ = Pending::Scene;
  }
  if (io.KeyCtrl && ImGui::IsKeyPressed('Q', false)) h.quit_requested = true;
  // Not while typing into a field: there Ctrl+Z is the text's own undo.
  if (io.KeyCtrl && !io.WantTextInput && ImGui::IsKeyPressed('Z', false))
    undo_settings(s, h, io.KeyShift);
  if (io.KeyCtrl && !io.WantTextInput && ImGui::IsKeyPressed('Y', false)) undo_settings(s, h, true);
  if (const auto chosen = dialog_.draw()) {
    if (pending_ == Pending::Scene) open_scene_file(s, v, h, *chosen);
    if (pending_ == Pending::Model) open_model_file(s, v, h, *chosen);
    if (pending_ == Pending::Results) open_results_file(v, h, *chosen);
    pending_ = Pending::None;
  }
  return height;
}

}  // namespace gw::viewer
