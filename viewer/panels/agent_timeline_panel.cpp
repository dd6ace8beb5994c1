#include "panels/agent_timeline_panel.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "gw/debug/failure_ranking.hpp"
#include "panels/panel_common.hpp"
#include "plot.hpp"
#include "run_summary_cache.hpp"
#include "theme.hpp"

namespace gw::viewer {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Rgba role_colour(debug::AgentFrameRole r) {
  switch (r) {
    case debug::AgentFrameRole::Neighbour:
      return palette::kSelected;
    case debug::AgentFrameRole::Trimmed:
      return palette::kCandidate;
    case debug::AgentFrameRole::Excluded:
      return palette::kExcluded;
    case debug::AgentFrameRole::Absent:
      return palette::kBackground;
    default:
      return Rgba{0.36f, 0.38f, 0.42f, 1};
  }
}

// Seconds since the scene's first frame, one per frame: the x of every plot here.
std::vector<double> frame_times(const Scene& scene) {
  std::vector<double> t;
  for (const Frame& f : scene.frames) t.push_back(f.timestamp - scene.frames.front().timestamp);
  return t;
}

void go_to_time(debug::Session& s, const std::vector<double>& t, std::optional<double> clicked) {
  if (!clicked || t.empty()) return;
  const auto nearest = std::min_element(t.begin(), t.end(), [&](double a, double b) {
    return std::fabs(a - *clicked) < std::fabs(b - *clicked);
  });
  s.set_frame(static_cast<std::size_t>(nearest - t.begin()));
}

// Tracks stacked over one time axis, as in a timeline: a label column on the left, the state band
// on top, and the axis' numbers and label under the last track only.
class Tracks {
 public:
  Tracks(int plots, bool band) : plots_(plots) {
    const ImVec2 avail = ImGui::GetContentRegionAvail();
    const float gap = ImGui::GetStyle().ItemSpacing.y;
    const float u = ui_scale();
    axis_ = kAxis * u;
    band_ = ImVec2(avail.x, band ? 18.0f * u : 0.0f);
    const float rest = avail.y - (band ? band_.y + gap : 0.0f) - axis_;
    size_ = ImVec2(avail.x, std::max(26.0f * u, rest / static_cast<float>(plots) - gap));
  }
  ImVec2 band() const { return band_; }
  // The size of the next track, and whether it carries the x axis.
  ImVec2 next(PlotAxes& axes) {
    const bool last = ++drawn_ == plots_;
    axes.track = true;
    axes.x_axis_labels = last;
    return last ? ImVec2(size_.x, size_.y + axis_) : size_;
  }

 private:
  static constexpr float kAxis = 27;
  int plots_, drawn_ = 0;
  float axis_ = kAxis;
  ImVec2 band_, size_;
};

void draw_ego(debug::Session& s, const std::vector<double>& t, const PlotAxes& base) {
  ImGui::TextDisabled("Click an agent in the scene to see it over the scene's frames.");
  const auto stats = s.series().results();
  const auto done = s.series().done_mask();
  const int seconds = debug::failure_horizon_seconds(s.horizon_steps(), s.scene().period);
  const int steps = static_cast<int>(std::lround(seconds / s.scene().period));
  PlotSeries speed{"ego speed", {}, {}, palette::kEgo, 1.0f};
  PlotSeries l2{numbered("plan L2@", seconds) + "s", {}, {}, sequential(1.0f), 1.0f};
  for (std::size_t k = 0; k < s.frame_count(); ++k) {
    const Frame& f = s.scene().frames[k];
    speed.x.push_back(t[k]);
    speed.y.push_back(std::hypot(f.ego.vx, f.ego.vy));
    l2.x.push_back(t[k]);
    l2.y.push_back(k < stats.size() && done[k] && stats[k].plan
                       ? metrics::l2_up_to(*stats[k].plan, steps)
                       : kNaN);
  }
  // A closed-loop run: how far the ego drove from the logged ego.
  const closedloop::RunSummary* run = cached_run_summary(s.scene());
  PlotSeries divergence{"divergence from the log", {}, {}, palette::kScoreFailure, 1.0f};
  if (run) {
    for (std::size_t k = 0; k < s.frame_count() && k < run->logged_ego.size(); ++k) {
      const Pose& e = s.scene().frames[k].ego.pose;
      divergence.x.push_back(t[k]);
      divergence.y.push_back(std::hypot(e.x - run->logged_ego[k].x, e.y - run->logged_ego[k].y));
    }
  }
  Tracks grid(run ? 3 : 2, false);
  PlotAxes a = base;
  a.y_label = "ego speed (m/s)";
  ImVec2 size = grid.next(a);
  go_to_time(s, t, draw_plot("ego_speed", size, a, {speed}));
  a.y_label = l2.name + " (m)";
  size = grid.next(a);
  go_to_time(s, t, draw_plot("ego_l2", size, a, {l2}));
  if (run) {
    a.y_label = "divergence from the log (m)";
    size = grid.next(a);
    go_to_time(s, t, draw_plot("ego_divergence", size, a, {divergence}));
  }
}

}  // namespace

void draw_agent_timeline_panel(debug::Session& s, ViewState& v) {
  const Scene& scene = s.scene();
  const std::vector<double> t = frame_times(scene);
  PlotAxes base{"scene time (s)", ""};
  base.cursor_x = t[s.frame()];
  base.x_min = t.front();
  base.x_max = std::max(t.back(), t.front() + scene.period);
  const auto& series = s.series();
  if (series.running()) {
    ImGui::ProgressBar(series.progress(), ImVec2(-1, 0), "replanning every frame...");
  }
  if (!v.selected_agent) {
    draw_ego(s, t, base);
    return;
  }
  const std::int64_t id = *v.selected_agent;
  const auto stats = series.results();
  const auto done = series.done_mask();
  const model::InferenceSettings settings = series.settings();
  PlotSeries distance{"distance to the ego", {}, {}, palette::kInspected, 1.0f};
  PlotSeries attention{"attention received", {}, {}, palette::kSelected, 1.0f};
  std::vector<PlotSeries> alpha;
  std::vector<BandSpan> roles;
  std::map<debug::AgentFrameRole, int> counts;
  std::vector<debug::AgentFrameRole> span_role;  // runs of frames with one role
  std::vector<std::size_t> span_first, span_last;
  const AgentState* any = nullptr;
  for (std::size_t k = 0; k < scene.frames.size(); ++k) {
    const Frame& f = scene.frames[k];
    int row = -1;
    for (std::size_t i = 0; i < f.agents.size(); ++i) {
      if (f.agents[i].id == id) row = static_cast<int>(i);
    }
    const AgentState* a = row >= 0 ? &f.agents[static_cast<std::size_t>(row)] : nullptr;
    if (a) any = a;
    distance.x.push_back(t[k]);
    distance.y.push_back(a ? std::hypot(a->pose.x - f.ego.pose.x, a->pose.y - f.ego.pose.y) : kNaN);
    const bool known = k < stats.size() && done[k];
    attention.x.push_back(t[k]);
    double received = kNaN;
    if (known && a && !stats[k].slot_attention.empty()) {
      received = 0;
      const auto& rows = stats[k].slot_rows;
      for (std::size_t j = 0; j < rows.size() && j < stats[k].slot_attention.size(); ++j) {
        if (rows[j] == row) received = stats[k].slot_attention[j];
      }
    }
    attention.y.push_back(received);
    const nn::Mat* al = known && a ? &stats[k].alpha : nullptr;
    const int modes = al && row < al->rows() ? static_cast<int>(al->cols()) : 0;
    for (int m = 0; m < modes; ++m) {
      if (static_cast<int>(alpha.size()) <= m) {
        alpha.push_back({numbered("alpha mode ", m), std::vector<double>(k, kNaN),
                         std::vector<double>(k, kNaN), mode_colour(m), 1.0f});
      }
    }
    for (int m = 0; m < static_cast<int>(alpha.size()); ++m) {
      alpha[static_cast<std::size_t>(m)].x.push_back(t[k]);
      alpha[static_cast<std::size_t>(m)].y.push_back(m < modes ? (*al)(row, m) : kNaN);
    }
    if (!known) continue;
    const auto role = debug::agent_frame_role(stats[k], a, row, settings);
    ++counts[role];
    if (!span_role.empty() && span_role.back() == role && span_last.back() + 1 == k) {
      span_last.back() = k;
    } else {
      span_role.push_back(role);
      span_first.push_back(k);
      span_last.push_back(k);
    }
  }
  for (std::size_t i = 0; i < span_role.size(); ++i) {
    const double half = 0.5 * scene.period;
    std::string frames = numbered("frame ", static_cast<long long>(span_first[i]));
    if (span_last[i] > span_first[i]) frames += numbered("-", static_cast<long long>(span_last[i]));
    roles.push_back({t[span_first[i]] - half, t[span_last[i]] + half, role_colour(span_role[i]),
                     frames + ": " + std::string(debug::to_string(span_role[i]))});
  }
  std::string summary = agent_label(id) + " " +
                        (any ? std::string(to_string(any->cls)) : "(not in this scene)") + ":";
  for (const auto& [role, n] : counts) {
    summary += (summary.back() == ':' ? " " : ", ") + std::string(debug::to_string(role)) +
               numbered(" x", n);
  }
  ImGui::TextUnformatted(summary.c_str());
  Tracks grid(3, true);
  go_to_time(s, t,
             draw_band("agent_roles", grid.band(), "in K / trimmed / outside", base.x_min,
                       base.x_max, base.cursor_x, roles, true));
  PlotAxes a = base;
  a.y_label = "distance to the ego (m)";
  ImVec2 size = grid.next(a);
  go_to_time(s, t, draw_plot("agent_distance", size, a, {distance}));
  a.y_label = "attention received";
  a.y_min = 0;
  a.y_max = 1;
  size = grid.next(a);
  if (std::all_of(attention.y.begin(), attention.y.end(), [](double y) { return std::isnan(y); })) {
    ImGui::BeginChild("no_attention", size);
    explain_missing_output(s, "attention", "record recorded.attention", "reply ecig_attn");
    ImGui::EndChild();
  } else {
    go_to_time(s, t, draw_plot("agent_attention", size, a, {attention}));
  }
  a.y_label = "alpha per mode";
  size = grid.next(a);
  if (alpha.empty()) {
    ImGui::BeginChild("no_alpha", size);
    explain_missing_output(s, "importance alpha", "record recorded.alpha [N, M]", "reply alpha");
    ImGui::EndChild();
  } else {
    go_to_time(s, t, draw_plot("agent_alpha", size, a, alpha));
  }
}

}  // namespace gw::viewer
