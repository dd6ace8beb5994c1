#include "panels/closed_loop_panel.hpp"

#include <cstdio>
#include <string>

#include "gw/closedloop/run_summary.hpp"
#include "panels/panel_common.hpp"
#include "render/colour.hpp"
#include "ui_probe.hpp"

namespace gw::viewer {

namespace {

using closedloop::RunSummary;

constexpr const char* kDrivers[] = {"the model (these settings)", "constant velocity", "PDM-Closed",
                                    "human (log replay)"};

ImVec4 value_colour(double v) {
  if (v >= 1.0 - 1e-9) return to_imvec4(palette::kEgo);
  if (v <= 1e-9) return to_imvec4(palette::kScoreFailure);
  return to_imvec4(palette::kCandidate);
}

// Shows a run (or the log): a run the model drove shows the model's replan of each simulated
// frame (with its internals); a run of another driver the plans it followed (recorded.plan).
void show_scene(debug::Session& s, ViewState& v, std::shared_ptr<const Scene> scene,
                std::size_t frame) {
  const auto run = closedloop::run_summary(*scene);
  s.set_scene(std::move(scene));
  if (run && run->planner != "GraphWorld (C++ head)" && s.has_recorded_plans()) {
    s.set_plan_source(debug::PlanSource::Recorded);
  } else if (s.has_model()) {
    s.set_plan_source(debug::PlanSource::Model);
  }
  s.set_frame(std::min(frame, s.frame_count() - 1));
  v.selected_agent.reset();
  v.playing = false;
  v.scene_path.clear();  // a run lives in memory: no bookmarks beside it
}

void start(debug::Session& s, ClosedLoopState& st, bool branch) {
  debug::ClosedLoopJob::Request r;
  r.scene = s.scene_ptr();
  r.weights = s.weights_ptr();
  r.settings = s.settings();
  r.driver = static_cast<debug::ClosedLoopDriver>(st.driver);
  r.options.start_frame = s.frame();
  r.options.reactive = st.reactive;
  r.options.replan_every = st.replan_every;
  st.branching = branch;
  st.job.start(std::move(r));
}

// Takes a finished job in: the first run (from the log) or a branch (from the open run).
void take_result(debug::Session& s, ViewState& v, HostLink& h, ClosedLoopState& st) {
  if (st.job.running() || st.job.serial() == st.seen) return;
  st.seen = st.job.serial();
  const auto result = st.job.result();
  const std::string error = st.job.error();
  if (!result) {
    h.status = "closed loop: " + error;
    return;
  }
  if (!error.empty()) h.status = "closed loop: " + error;
  if (st.branching) {
    st.branch = result;
  } else {
    st.log = s.scene_ptr();
    st.log_path = v.scene_path;
    st.first = result;
    st.branch.reset();
  }
}

void scores_table(const RunSummary& run, const RunSummary* other) {
  const ImGuiTableFlags flags =
      ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_BordersInnerV;
  if (!ImGui::BeginTable("closed_loop_scores", other ? 3 : 2, flags)) return;
  ImGui::TableSetupColumn("metric", ImGuiTableColumnFlags_WidthStretch, 2);
  ImGui::TableSetupColumn(other ? "first run" : "value", ImGuiTableColumnFlags_WidthStretch, 1);
  if (other) ImGui::TableSetupColumn("branch", ImGuiTableColumnFlags_WidthStretch, 1);
  ImGui::TableHeadersRow();
  const auto cell = [](const std::optional<double>& x) {
    if (x)
      ImGui::TextColored(value_colour(*x), "%.3f", *x);
    else
      ImGui::TextDisabled("n/a");
  };
  const auto row = [&](const char* name, const std::optional<double>& a,
                       const std::optional<double>* b) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(name);
    ImGui::TableNextColumn();
    cell(a);
    if (b) {
      ImGui::TableNextColumn();
      cell(*b);
    }
  };
  std::optional<double> other_cls = other ? other->cls : std::nullopt;
  row("CLS", run.cls, other ? &other_cls : nullptr);
  for (std::size_t i = 0; i < run.scores.size(); ++i) {
    std::optional<double> o;
    if (other && i < other->scores.size()) o = other->scores[i].second;
    row(run.scores[i].first.c_str(), run.scores[i].second, other ? &o : nullptr);
  }
  ImGui::TableNextRow();
  ImGui::TableNextColumn();
  ImGui::TextUnformatted("divergence (m)");
  ImGui::TableNextColumn();
  ImGui::Text("%.2f", run.divergence_m);
  if (other) {
    ImGui::TableNextColumn();
    ImGui::Text("%.2f", other->divergence_m);
  }
  ImGui::EndTable();
}

}  // namespace

void draw_closed_loop_panel(debug::Session& s, ViewState& v, HostLink& h) {
  if (!s.has_scene()) return;
  if (!v.closed_loop) v.closed_loop = std::make_shared<ClosedLoopState>();
  ClosedLoopState& st = *v.closed_loop;
  take_result(s, v, h, st);
  const std::optional<RunSummary> open_run = closedloop::run_summary(s.scene());

  ImGui::PushTextWrapPos(0);
  if (open_run) {
    ImGui::Text("Run of %s on %s (%s), from frame %zu", open_run->planner.c_str(),
                open_run->source_scene.c_str(), open_run->mode.c_str(), open_run->start_frame);
    if (!open_run->error.empty())
      ImGui::TextColored(to_imvec4(palette::kScoreFailure), "%s", open_run->error.c_str());
  } else {
    ImGui::TextDisabled("Let the planner drive from this frame to the scene's end (10 Hz).");
  }
  ImGui::PopTextWrapPos();

  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 11);
  ImGui::Combo("drives", &st.driver, kDrivers, IM_ARRAYSIZE(kDrivers));
  probe::item("closed_loop/driver");
  same_line_if_fits(checkbox_width("reactive"));
  ImGui::Checkbox("reactive", &st.reactive);
  probe::item("closed_loop/reactive");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("vehicles follow their lanes with nuPlan's IDM and react to the ego");
  ImGui::SetNextItemWidth(ImGui::GetFontSize() * 5);
  ImGui::SliderInt("replan every (0.1 s steps)", &st.replan_every, 0, 30);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("0: every scene period");

  if (st.job.running()) {
    char label[64];
    std::snprintf(label, sizeof label, "simulating %.0f %%", 100 * st.job.progress());
    ImGui::ProgressBar(static_cast<float>(st.job.progress()), ImVec2(-ImGui::GetFontSize() * 6, 0),
                       label);
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) st.job.cancel();
    probe::item("closed_loop/cancel");
    probe::value("closed_loop/state", "running");
    h.redraw_requested = true;
  } else {
    const bool model_missing = st.driver == 0 && !s.has_model();
    if (model_missing) ImGui::BeginDisabled();
    const std::string go =
        (open_run ? "Branch from frame " : "Simulate from frame ") + std::to_string(s.frame());
    if (ImGui::Button(go.c_str())) start(s, st, open_run.has_value());
    probe::item("closed_loop/simulate");
    if (model_missing) ImGui::EndDisabled();
    probe::value("closed_loop/state", st.first ? "done" : "idle");
  }

  // The runs: open one, go back to the log.
  if (st.first || st.log) {
    if (st.first && s.scene_ptr() != st.first && ImGui::Button("Open the run"))
      show_scene(s, v, st.first, 0);
    probe::item("closed_loop/open_run");
    if (st.branch && s.scene_ptr() != st.branch) {
      same_line_if_fits(button_width("Open the branch"));
      if (ImGui::Button("Open the branch")) show_scene(s, v, st.branch, 0);
      probe::item("closed_loop/open_branch");
    }
    if (st.log && s.scene_ptr() != st.log) {
      same_line_if_fits(button_width("Back to the log"));
      if (ImGui::Button("Back to the log")) {
        const std::size_t at = open_run ? open_run->start_frame + s.frame() : s.frame();
        show_scene(s, v, st.log, at);
        v.scene_path = st.log_path;
      }
      probe::item("closed_loop/back_to_log");
    }
  }

  // The scores: the open run's (against the branch, or the first run, when there is one).
  std::optional<RunSummary> shown = open_run;
  if (!shown && st.first) shown = closedloop::run_summary(*st.first);
  if (!shown) return;
  std::optional<RunSummary> other;
  if (st.branch && st.first) {
    shown = closedloop::run_summary(*st.first);
    other = closedloop::run_summary(*st.branch);
  }
  ImGui::Separator();
  scores_table(*shown, other ? &*other : nullptr);
  if (shown->cls) probe::value("closed_loop/cls", *shown->cls);
  if (other && other->cls) probe::value("closed_loop/branch_cls", *other->cls);

  // Infractions: a click shows that frame of the run they happened in.
  const auto list = [&](const RunSummary& run, const std::shared_ptr<const Scene>& scene,
                        const char* which) {
    if (run.infractions.empty()) {
      ImGui::TextDisabled("%s: no infraction", which);
      return;
    }
    ImGui::TextUnformatted(which);
    for (std::size_t i = 0; i < run.infractions.size(); ++i) {
      const auto& e = run.infractions[i];
      const std::string text = "frame " + std::to_string(e.frame) + ": " + e.what;
      ImGui::PushID(which);
      ImGui::PushID(static_cast<int>(i));
      const bool here = scene && s.scene_ptr() == scene && s.frame() == e.frame;
      if (ImGui::Selectable(text.c_str(), here) && scene) {
        if (s.scene_ptr() != scene) show_scene(s, v, scene, e.frame);
        s.set_frame(std::min(e.frame, s.frame_count() - 1));
      }
      probe::item(std::string("closed_loop/infraction/") + which + "/" + std::to_string(i));
      ImGui::PopID();
      ImGui::PopID();
    }
  };
  const std::shared_ptr<const Scene> first_scene =
      st.first ? st.first : (open_run ? s.scene_ptr() : nullptr);
  list(*shown, first_scene, other ? "first run" : "infractions");
  if (other) list(*other, st.branch, "branch");
}

std::string run_closed_loop_now(debug::Session& s, ViewState& v, bool reactive, int driver) {
  if (!v.closed_loop) v.closed_loop = std::make_shared<ClosedLoopState>();
  ClosedLoopState& st = *v.closed_loop;
  st.reactive = reactive;
  st.driver = driver;
  const bool branch = closedloop::run_summary(s.scene()).has_value();
  start(s, st, branch);
  st.job.wait();
  HostLink h;
  take_result(s, v, h, st);
  const auto result = branch ? st.branch : st.first;
  if (!result) return st.job.error().empty() ? "the run failed" : st.job.error();
  if (branch) {
    show_scene(s, v, result, 0);  // the branch's first frame is where it left the run
  } else {
    const auto run = closedloop::run_summary(*result);
    show_scene(s, v, result, run && !run->infractions.empty() ? run->infractions.front().frame : 0);
  }
  v.opened_panels.insert("closed_loop");
  return "";
}

}  // namespace gw::viewer
