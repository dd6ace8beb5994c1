#include "panels/timeline_panel.hpp"

#include <algorithm>
#include <cstdio>

#include "panels/panel_common.hpp"

namespace gw::viewer {

namespace {

void handle_keys(debug::Session& s, ViewState& v) {
  if (ImGui::GetIO().WantTextInput) return;
  const std::size_t last = s.frame_count() - 1;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space), false)) v.playing = !v.playing;
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow))) {
    s.set_frame(std::min(s.frame() + 1, last));
  }
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow)) && s.frame() > 0) {
    s.set_frame(s.frame() - 1);
  }
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Home), false)) s.set_frame(0);
  if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_End), false)) s.set_frame(last);
}

void advance_playback(debug::Session& s, ViewState& v, double dt) {
  if (!v.playing) return;
  v.play_clock += dt * v.play_speed;
  const double period = s.scene().period;
  while (v.play_clock >= period) {
    v.play_clock -= period;
    if (s.frame() + 1 >= s.frame_count()) {
      v.playing = false;
      v.play_clock = 0;
      return;
    }
    s.set_frame(s.frame() + 1);
  }
}

}  // namespace

void draw_timeline_panel(debug::Session& s, ViewState& v, const HostLink& h, double dt) {
  handle_keys(s, v);
  advance_playback(s, v, dt);
  const int last = static_cast<int>(s.frame_count()) - 1;
  if (ImGui::Button("|<")) s.set_frame(0);
  ImGui::SameLine();
  if (ImGui::Button("<") && s.frame() > 0) s.set_frame(s.frame() - 1);
  ImGui::SameLine();
  if (ImGui::Button(v.playing ? "pause" : "play", ImVec2(50, 0))) v.playing = !v.playing;
  ImGui::SameLine();
  if (ImGui::Button(">")) s.set_frame(std::min<std::size_t>(s.frame() + 1, last));
  ImGui::SameLine();
  if (ImGui::Button(">|")) s.set_frame(last);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  static const float kSpeeds[] = {0.25f, 0.5f, 1.0f, 2.0f, 4.0f};
  int speed = static_cast<int>(std::find(std::begin(kSpeeds), std::end(kSpeeds), v.play_speed) -
                               std::begin(kSpeeds));
  if (speed >= 5) speed = 2;
  if (ImGui::Combo("speed", &speed,
                   "0.25x\0"
                   "0.5x\0"
                   "1x\0"
                   "2x\0"
                   "4x\0")) {
    v.play_speed = kSpeeds[speed];
  }
  ImGui::SameLine();
  const Frame& f = s.current_frame();
  char text[96];
  std::snprintf(text, sizeof text, "frame %%d / %d   t = %.1f s   command %s", last, f.timestamp,
                std::string(to_string(f.command)).c_str());
  int frame = static_cast<int>(s.frame());
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##frame", &frame, 0, last, text)) {
    s.set_frame(static_cast<std::size_t>(frame));
  }
  if (!h.status.empty()) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.4f, 1), "%s", h.status.c_str());
}

}  // namespace gw::viewer
