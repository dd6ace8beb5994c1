#include "panels/kinematics_panel.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "gw/metrics/kinematics.hpp"
#include "panels/panel_common.hpp"
#include "plot.hpp"

namespace gw::viewer {

namespace {

struct PlanModes {
  std::vector<std::vector<Point2>> modes;  // ego coordinates
  std::vector<float> confidence;
  int chosen = 0;
};

std::optional<PlanModes> current_modes(const debug::Session& s) {
  PlanModes p;
  if (!s.has_plan()) return std::nullopt;
  const auto& d = s.decoded_at_flow_t();
  for (int m = 0; m < static_cast<int>(d.plan_traj.rows()); ++m) {
    p.modes.push_back(debug::plan_points(d, m));
    p.confidence.push_back(d.plan_prob(m));
  }
  p.chosen = d.chosen_mode;
  return p;
}

}  // namespace

void draw_kinematics_panel(debug::Session& s, ViewState&) {
  const auto modes = current_modes(s);
  if (!modes || modes->modes.empty()) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled("%s", no_plan_message(s).c_str());
    ImGui::PopTextWrapPos();
    return;
  }
  const Frame& f = s.current_frame();
  const double v0 = std::hypot(f.ego.vx, f.ego.vy);
  float top = 1e-6f;
  for (float c : modes->confidence) top = std::max(top, c);
  std::vector<PlotSeries> speed, accel;
  auto add = [&](const metrics::SpeedProfile& p, const std::string& name, const Rgba& colour,
                 float width) {
    speed.push_back({name, p.time, p.speed, colour, width});
    accel.push_back({name, p.time, p.acceleration, colour, width});
  };
  for (std::size_t m = 0; m < modes->modes.size(); ++m) {
    if (static_cast<int>(m) == modes->chosen) continue;
    const float u = m < modes->confidence.size() ? modes->confidence[m] / top : 0.5f;
    add(metrics::speed_profile(modes->modes[m], {0, 0}, s.scene().period, v0),
        numbered("mode m", static_cast<long long>(m)), sequential(u).with_alpha(0.7f), 1.0f);
  }
  add(metrics::ground_truth_profile(s.scene(), s.frame()), "ground truth", palette::kGroundTruth,
      2.0f);
  add(metrics::speed_profile(modes->modes[static_cast<std::size_t>(std::clamp(
                                 modes->chosen, 0, static_cast<int>(modes->modes.size()) - 1))],
                             {0, 0}, s.scene().period, v0),
      "chosen plan", sequential(1.0f), 2.5f);
  // Side by side in a wide, low tile (the bottom row), stacked in a tall one.
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const bool wide = avail.x > 1.6f * avail.y;
  const ImVec2 size = wide ? ImVec2(0.5f * avail.x - 4, std::max(80.0f, avail.y))
                           : ImVec2(avail.x, std::max(80.0f, 0.5f * avail.y - 2));
  draw_plot("speed", size, {"t (s)", "speed (m/s)"}, speed);
  if (wide) ImGui::SameLine();
  draw_plot("accel", size, {"t (s)", "accel. (m/s2)"}, accel);
}

}  // namespace gw::viewer
