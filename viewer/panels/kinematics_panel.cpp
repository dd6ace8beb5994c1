#include "panels/kinematics_panel.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "gw/debug/driving_score_view.hpp"
#include "gw/metrics/kinematics.hpp"
#include "gw/score/comfort.hpp"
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

// The driving score's tracked plan (LQR on the kinematic bicycle, 0.1 s) against NAVSIM's comfort
// bounds: longitudinal acceleration, longitudinal jerk and yaw rate as history comfort filters
// them, each bound a red line.
void draw_tracked(debug::Session& s, ViewState& v) {
  if (!v.driving_score) v.driving_score = std::make_shared<debug::DrivingScoreView>();
  debug::DrivingScoreView& d = *v.driving_score;
  d.update(s);
  const score::PlanScore* p = d.shown();
  if (!p || !d.scorer() || p->simulated.size() < 2) {
    ImGui::PushTextWrapPos(0);
    ImGui::TextDisabled(
        "%s", d.unavailable().empty() ? no_plan_message(s).c_str() : d.unavailable().c_str());
    ImGui::PopTextWrapPos();
    return;
  }
  const score::ComfortSeries series = score::comfort_series(
      p->simulated, score::kScoreDt, score::ComfortVersion::V2, d.scorer()->vehicle());
  struct Shown {
    score::ComfortQuantity q;
    const char* id;
  };
  const Shown shown[] = {{score::ComfortQuantity::LonAccel, "tracked_accel"},
                         {score::ComfortQuantity::LonJerk, "tracked_jerk"},
                         {score::ComfortQuantity::YawRate, "tracked_yaw_rate"}};
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const bool wide = avail.x > 2.4f * avail.y;
  const ImVec2 size = wide ? ImVec2(avail.x / 3 - 6, std::max(80.0f, avail.y))
                           : ImVec2(avail.x, std::max(70.0f, avail.y / 3 - 3));
  for (std::size_t i = 0; i < 3; ++i) {
    const auto& values = series[shown[i].q];
    std::vector<double> t(values.size());
    for (std::size_t k = 0; k < t.size(); ++k) t[k] = static_cast<double>(k) * score::kScoreDt;
    const score::ComfortBound b = score::bound_of(shown[i].q);
    const double end = t.empty() ? 4.0 : t.back();
    const std::vector<PlotSeries> lines = {{"bound " + std::to_string(b.max).substr(0, 5),
                                            {0, end},
                                            {b.max, b.max},
                                            palette::kScoreFailure,
                                            1.0f},
                                           {"bound " + std::to_string(b.min).substr(0, 5),
                                            {0, end},
                                            {b.min, b.min},
                                            palette::kScoreFailure,
                                            1.0f},
                                           {"tracked plan", t, values, palette::kTracked, 2.0f}};
    const std::string label = std::string(score::to_string(shown[i].q)) + " (" +
                              std::string(score::unit_of(shown[i].q)) + ")";
    draw_plot(shown[i].id, size, {"t (s)", label}, lines);
    if (wide && i < 2) ImGui::SameLine();
  }
}

}  // namespace

void draw_kinematics_panel(debug::Session& s, ViewState& v) {
  if (ImGui::BeginTabBar("kinematics_tabs")) {
    // --kinematics tracked selects the second tab once; the user's clicks decide after that.
    const ImGuiTabItemFlags pick = v.kinematics_tracked ? ImGuiTabItemFlags_SetSelected : 0;
    v.kinematics_tracked = false;
    if (ImGui::BeginTabItem("plan")) ImGui::EndTabItem();
    if (ImGui::BeginTabItem("tracked, NAVSIM bounds", nullptr, pick)) {
      ImGui::EndTabItem();
      ImGui::EndTabBar();
      draw_tracked(s, v);
      return;
    }
    ImGui::EndTabBar();
  }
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
