#include "panels/timeline_panel.hpp"

#include "run_summary_cache.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "gw/debug/failure_ranking.hpp"
#include "panels/panel_common.hpp"
#include "theme.hpp"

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

// Where frame k sits on an integer slider over [0, last] (ImGui 1.86's SliderInt: the grab is at
// least GrabMinSize wide, 2 px in from each end).
float slider_x(const ImVec2& lo, const ImVec2& hi, int k, int last) {
  const float pad = 2, span = hi.x - lo.x - 2 * pad;
  const float grab = std::max(span / static_cast<float>(last + 1), ImGui::GetStyle().GrabMinSize);
  const float u = last > 0 ? static_cast<float>(k) / static_cast<float>(last) : 0.0f;
  return lo.x + pad + 0.5f * grab + u * (span - grab);
}

// The failure finder's worst frames (at most kMarked, those with a positive score) and the
// bookmarks, as ticks under and over the frame slider, with a read-out when hovered.
void draw_marks(const debug::Session& s, const ViewState& v, const ImVec2& lo, const ImVec2& hi,
                int last) {
  constexpr std::size_t kMarked = 5;
  const auto stats = s.series().results();
  const auto done = s.series().done_mask();
  const int seconds = debug::failure_horizon_seconds(s.horizon_steps(), s.scene().period);
  const int steps = static_cast<int>(std::lround(seconds / s.scene().period));
  const auto criterion = static_cast<debug::FailureCriterion>(v.failure_metric);
  std::vector<int> worst;
  for (int f : debug::rank_failures(stats, done, criterion, steps)) {
    if (worst.size() >= kMarked) break;
    if (debug::failure_score(stats[static_cast<std::size_t>(f)], criterion, steps) > 0)
      worst.push_back(f);
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const bool hovered = mouse.y >= lo.y && mouse.y <= hi.y && mouse.x >= lo.x && mouse.x <= hi.x;
  std::string tip;
  for (std::size_t i = 0; i < worst.size(); ++i) {
    const float x = slider_x(lo, hi, worst[i], last);
    dl->AddTriangleFilled(ImVec2(x - 4, hi.y), ImVec2(x + 4, hi.y), ImVec2(x, hi.y - 6),
                          to_imu32(palette::kCollision));
    if (hovered && std::fabs(mouse.x - x) < 5) {
      const auto& st = stats[static_cast<std::size_t>(worst[i])];
      tip += numbered("frame ", worst[i]) + numbered(": failure finder's #", i + 1) +
             (st.explanation.empty() ? "" : "\n  " + st.explanation) + "\n";
    }
  }
  for (const auto& [frame, note] : v.timeline_bookmarks) {
    if (static_cast<int>(frame) > last) continue;
    const float x = slider_x(lo, hi, static_cast<int>(frame), last);
    dl->AddTriangleFilled(ImVec2(x - 4, lo.y), ImVec2(x, lo.y + 6), ImVec2(x + 4, lo.y),
                          to_imu32(palette::kBookmark));
    if (hovered && std::fabs(mouse.x - x) < 5)
      tip += numbered("frame ", static_cast<long long>(frame)) + ": bookmark " + note + "\n";
  }
  // A closed-loop run's infractions: squares over the slider, in the failure colour.
  if (const closedloop::RunSummary* run = cached_run_summary(s.scene())) {
    for (const auto& e : run->infractions) {
      if (static_cast<int>(e.frame) > last) continue;
      const float x = slider_x(lo, hi, static_cast<int>(e.frame), last);
      dl->AddRectFilled(ImVec2(x - 3, lo.y - 1), ImVec2(x + 3, lo.y + 5),
                        to_imu32(palette::kScoreFailure));
      if (hovered && std::fabs(mouse.x - x) < 5)
        tip += numbered("frame ", static_cast<long long>(e.frame)) + ": " + e.what + "\n";
    }
  }
  if (!tip.empty()) ImGui::SetTooltip("%s", tip.c_str());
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
  if (ImGui::Button(v.playing ? "pause" : "play", ImVec2(50 * ui_scale(), 0)))
    v.playing = !v.playing;
  ImGui::SameLine();
  if (ImGui::Button(">")) s.set_frame(std::min<std::size_t>(s.frame() + 1, last));
  ImGui::SameLine();
  if (ImGui::Button(">|")) s.set_frame(last);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80 * ui_scale());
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
  draw_marks(s, v, ImGui::GetItemRectMin(), ImGui::GetItemRectMax(), last);
  if (!h.status.empty()) ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.4f, 1), "%s", h.status.c_str());
}

}  // namespace gw::viewer
