#include "panels/help_overlay.hpp"

#include <imgui.h>

namespace gw::viewer {

namespace {

struct Entry {
  const char* keys;
  const char* action;
};

const Entry kEntries[] = {
    {"F1  or  ?", "this help (Esc closes it)"},
    {"Space", "play / pause"},
    {"Left, Right", "previous / next frame"},
    {"Home, End", "first / last frame"},
    {"Ctrl+Z", "undo the last parameter or exclusion change"},
    {"Ctrl+Shift+Z, Ctrl+Y", "redo it"},
    {"Ctrl+O", "open a scene"},
    {"F12", "save the window's picture as gwdebug-SCENE-frameNNN.png"},
    {"Ctrl+Q", "quit"},
    {"Ctrl+click a slider", "type a value"},
    {"click an agent", "inspect it (Inspector; its attention, alpha and modes)"},
    {"click a table row",
     "inspect that agent (Importance), jump to that frame (Failure finder, "
     "Bookmarks) or step (Collisions)"},
    {"click or drag along a plot",
     "go to that frame (Metrics, Agent over the scene) or flow time (World state)"},
    {"drag a panel's edge", "move the border between panels (Panels > Reset the layout)"},
    {"timeline marks", "magenta: the failure finder's worst frames; teal: bookmarks"},
    {"left drag in the scene", "pan (bird's eye)"},
    {"Shift+click, Shift+drag in the scene",
     "mark agents (one by one, or in a box); the Inspector excludes them all at once"},
    {"right drag in the scene", "turn the view"},
    {"mouse wheel in the scene", "zoom"},
    {"drop a file on the window", "open a .gwscene.json or a .safetensors model"},
};

}  // namespace

void draw_help_overlay(ViewState& v, float width, float height) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.WantTextInput) {
    for (const ImWchar c : io.InputQueueCharacters) {
      if (c == '?') v.show_help = !v.show_help;
    }
  }
  if (!v.show_help) return;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false)) {
    v.show_help = false;
    return;
  }
  ImGui::SetNextWindowPos(ImVec2(width * 0.5f, height * 0.5f), ImGuiCond_Always,
                          ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowBgAlpha(0.95f);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                                 ImGuiWindowFlags_NoSavedSettings;
  if (ImGui::Begin("Keys and mouse (F1)", &v.show_help, flags)) {
    if (ImGui::BeginTable("help", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
      for (const Entry& e : kEntries) {
        ImGui::TableNextRow();
        ImGui::TableSetColumnIndex(0);
        ImGui::TextUnformatted(e.keys);
        ImGui::TableSetColumnIndex(1);
        ImGui::TextUnformatted(e.action);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace gw::viewer
