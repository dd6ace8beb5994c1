#include "view_options.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "build_paths.hpp"
#include "eval_results.hpp"
#include "gw/eval/sweep_grid.hpp"
#include "gw/load_error.hpp"
#include "gw/scene_io.hpp"
#include "gw/score/driving_score.hpp"
#include "panels/closed_loop_panel.hpp"
#include "planner_options.hpp"
#include "usage_error.hpp"

namespace gw::app {

std::string default_model_path() {
  return assets_dir() + "/models/graphworld-demo.safetensors";
}

namespace {

bool parse_size(const std::string& s, int& w, int& h) {
  char x = 0;
  char rest = 0;
  return std::sscanf(s.c_str(), "%d%c%d%c", &w, &x, &h, &rest) == 3 && (x == 'x' || x == 'X') &&
         w >= 64 && h >= 64 && w <= 8192 && h <= 8192;
}

}  // namespace

void ViewOptions::add_to(CLI::App& app) {
  app.add_option("--model", model, "Weight file (.safetensors) of a GraphWorld head");
  app.add_flag("--no-model", no_model, "Open the scene without a model");
  app.add_option("--frame", frame, "Frame to show (default: the middle frame)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--flow-t", flow_t, "Flow time t of the shown world state and plan")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--select", select, "Track id of the agent to inspect");
  app.add_option("--mark", mark,
                 "Track ids to mark, as Shift+click does (the Inspector excludes them at once)");
  app.add_option("--view", view, "bev | chase")->check(CLI::IsMember({"bev", "chase"}));
  app.add_option("--zoom", zoom, "Bird's-eye scale, pixels per metre")
      ->check(CLI::Range(0.5, 80.0));
  app.add_option("--panels", panels,
                 "all, or the panels to show by id, comma-separated (scene,metrics,...)");
  app.add_option("--state-file", state_file,
                 "The window rewrites this JSON file every frame: what it shows, whether the plan "
                 "and the per-frame series are done, where its widgets are (for scripted tests)");
  app.add_option("--size", size, "Picture or window size WxH")
      ->check(CLI::Validator(
          [](std::string& s) {
            int w = 0, h = 0;
            return parse_size(s, w, h) ? std::string()
                                       : "must be WIDTHxHEIGHT, each in [64, 8192]: " + s;
          },
          "WxH"));
  add_planner_option(app, planner,
                     "Replan with your planner: a command speaking docs/planner-protocol.md, e.g. "
                     "\"python3 -m graphworld.serve --weights W\"");
  add_planner_timeout_option(app, planner_timeout_s);
  app.add_flag("--expect-planner-fault", expect_planner_fault,
               "Snapshot: the planner's fault is what the picture shows (exit 1 if it does not "
               "fault); without it a planner fault fails the snapshot")
      ->needs("--planner");
  app.add_option("--plan-source", plan_source,
                 "What the panels show: model (replan), recorded (the scene's recorded.*) or "
                 "planner (--planner)")
      ->check(CLI::IsMember({"model", "recorded", "planner"}));
  app.add_flag("--show-help", show_help, "Open with the keys-and-mouse overlay (F1) shown");
  app.add_option("--ui-scale", ui_scale,
                 "Font and spacing scale of the panels (default: the monitor's content scale in "
                 "the window, 1 in a snapshot)")
      ->check(CLI::Range(0.5f, 4.0f));
  app.add_flag("--all-labels", all_labels,
               "Label every agent near the view's centre, not only the ego, neighbours, the "
               "inspected agent and collision partners");
  app.add_option(
         "--score-focus", score_focus,
         "Draw the reason a driving sub-score of the shown plan fell below 1 (nc, dac, ddc, "
         "tlc, ep, ttc, lk, c, hc, ec; shown with --panels ...,driving_score)")
      ->check(CLI::IsMember({"nc", "dac", "ddc", "tlc", "ep", "ttc", "lk", "c", "hc", "ec"}));
  app.add_flag("--no-road", no_road, "Leave out the drivable area and the route");
  app.add_option("--kinematics", kinematics,
                 "plan | tracked: the Ego kinematics panel's tab (tracked: the driving score's "
                 "tracked plan against NAVSIM's comfort bounds)")
      ->check(CLI::IsMember({"plan", "tracked"}));
  app.add_flag("--split", split,
               "Split the scene view: the shown plan on the left, --compare-with's on the right");
  app.add_option("--sweep", sweep,
                 "Run the Sweep panel's grid of two settings at once: \"tau=4,6,8 K=1,2,4\" "
                 "(shown with --panels ...,sweep)");
  app.add_option("--sweep-metric", sweep_metric,
                 "l2 | collision | pdms | epdms: what the --sweep's heatmap shows (pdms and epdms "
                 "score every frame's plan with NAVSIM's driving score)")
      ->check(CLI::IsMember({"l2", "collision", "pdms", "epdms"}));
  app.add_option("--sweep-scope", sweep_scope, "frame | scene: what the --sweep runs over")
      ->check(CLI::IsMember({"frame", "scene"}));
  app.add_option("--results", results,
                 "An evaluation's per-frame CSV (eval --per-frame, eval merge): the failure finder "
                 "ranks its frames over all its scenes");
  app.add_option("--rank-by", rank_by,
                 "The failure finder's ranking: collision, l2, entropy, alpha, static-attention "
                 "(largest attention on a barrier, cone or other) or unseen-collision (nearest "
                 "collision partner that was not a neighbour), pdms or epdms (NAVSIM's, lowest "
                 "first); with --results also a sub-score (nc, dac, ddc, tlc, ep, ttc, lk, c, hc, "
                 "ec)")
      ->check(CLI::IsMember({"collision", "l2", "entropy", "alpha", "static-attention",
                             "unseen-collision", "pdms", "epdms", "nc", "dac", "ddc", "tlc", "ep",
                             "ttc", "lk", "c", "hc", "ec"}));
  app.add_option("--closed-loop", closed_loop,
                 "Simulate from --frame to the scene's end (nonreactive or reactive traffic) and "
                 "show the run, with the Closed loop panel (docs/closed-loop.md)")
      ->check(CLI::IsMember({"nonreactive", "reactive"}));
  app.add_option("--drive", drive, "Who drives --closed-loop: model, cv, pdm-closed or human")
      ->check(CLI::IsMember({"model", "cv", "pdm-closed", "human"}));
  app.add_option("--run-frame", run_frame,
                 "After --closed-loop, show this frame of the run (default: its first infraction)");
  app.add_option("--branch-from", branch_from,
                 "After --closed-loop, drive on from this frame of the run again (with "
                 "--branch-drive) and show the branch beside the first run");
  app.add_option("--branch-drive", branch_drive, "Who drives the branch (default: --drive)")
      ->check(CLI::IsMember({"model", "cv", "pdm-closed", "human"}));
  app.add_option("--compare-with", compare,
                 "What the Compare panel sets the shown plan against: defaults (the model's), "
                 "model, recorded or planner")
      ->check(CLI::IsMember({"defaults", "model", "recorded", "planner"}));
  inference.add_to(app);
}

bool ViewOptions::sets_parameters() const {
  return inference.any_given();
}

int ViewOptions::width() const {
  int w = 0, h = 0;
  parse_size(size, w, h);
  return w;
}

int ViewOptions::height() const {
  int w = 0, h = 0;
  parse_size(size, w, h);
  return h;
}

void ViewOptions::open(debug::Session& s, viewer::ViewState& v) const {
  s.open_scene(this->scene);
  const std::size_t frames = s.frame_count();
  if (frame && static_cast<std::size_t>(*frame) >= frames) {
    throw UsageError("--frame", std::to_string(*frame) + " is past the last frame (" +
                                    std::to_string(frames - 1) + ")");
  }
  v.scene_path = this->scene;
  v.remember_file(std::filesystem::absolute(this->scene).lexically_normal().string());
  if (frame) s.set_frame(static_cast<std::size_t>(*frame));
  std::string model_path;
  if (model) {
    model_path = *model;
  } else if (!no_model && std::filesystem::exists(default_model_path())) {
    model_path = default_model_path();
  }
  if (!model_path.empty()) {
    s.open_model(model_path);
    v.model_path = model_path;
    s.set_settings(inference.resolve(s.default_settings()));
  } else if (!planner.empty()) {
    s.set_settings(inference.resolve(s.default_settings()));
  } else if (sets_parameters()) {
    throw UsageError("model parameters given but no model: pass --model FILE or --planner CMD");
  }
  if (!planner.empty()) s.set_external_planner(planner, app_planner_options(planner_timeout_s));
  auto source_named = [](const std::string& n) {
    return n == "model"      ? debug::PlanSource::Model
           : n == "recorded" ? debug::PlanSource::Recorded
                             : debug::PlanSource::Planner;
  };
  if (plan_source) {
    const debug::PlanSource src = source_named(*plan_source);
    if (!s.source_available(src)) {
      throw UsageError("--plan-source", *plan_source == "recorded"
                                            ? "this scene has no recorded.plan tensors"
                                        : *plan_source == "model" ? "no model loaded"
                                                                  : "needs --planner CMD");
    }
    s.set_plan_source(src);
  }
  v.show_help = show_help;
  v.split = split;
  if (all_labels) v.all_labels = true;
  if (no_road) v.show_road = false;
  if (kinematics == "tracked") v.kinematics_tracked = true;
  if (score_focus) {
    for (int i = 0; i < score::kSubScores; ++i) {
      if (score::column_name(static_cast<score::SubScore>(i)) == *score_focus) v.score_focus = i;
    }
    v.score_focus_step = -2;  // the reason's own step, once the panel has scored the frame
  }
  if (sweep) {
    const auto parts = std::count(sweep->begin(), sweep->end(), '=');
    try {
      if (parts != 2 || sweep->find(' ') == std::string::npos)
        throw std::invalid_argument("expected two settings, \"KEY=V1,V2,... KEY=V1,V2,...\"");
      (void)eval::expand_grid(*sweep,
                              s.has_model() ? s.default_settings() : model::InferenceSettings{});
    } catch (const std::invalid_argument& e) {
      throw UsageError("--sweep", e.what());
    }
    if (!s.has_model()) throw UsageError("--sweep", "needs a model (--model W)");
    v.sweep_grid = *sweep;
    v.sweep_scope = sweep_scope == "frame" ? 0 : 1;
    if (sweep_metric) {
      v.sweep_metric = *sweep_metric == "l2"          ? 0
                       : *sweep_metric == "collision" ? 1
                       : *sweep_metric == "pdms"      ? 3
                                                      : 4;
    }
  }
  if (results) {
    v.eval_results = viewer::EvalResults::load(*results);
    for (int c = 0; rank_by && c < eval::kResultCriteria; ++c) {
      if (eval::criterion_name(c) == *rank_by) v.eval_results->criterion = c;
    }
  }
  if (rank_by) {
    const std::vector<std::string> names{
        "collision",        "l2",   "entropy", "alpha", "static-attention",
        "unseen-collision", "pdms", "epdms"};
    const auto it = std::find(names.begin(), names.end(), *rank_by);
    if (it != names.end()) {
      v.failure_metric = static_cast<int>(it - names.begin());
    } else if (!results) {
      throw UsageError("--rank-by", *rank_by +
                                        " ranks an evaluation's results: needs --results "
                                        "FILE.csv from eval --score navsim --per-frame");
    }
  }
  if (compare) {
    v.compare_against = *compare == "defaults" ? -1 : static_cast<int>(source_named(*compare));
  }
  if (branch_from && !closed_loop) throw UsageError("--branch-from", "needs --closed-loop");
  if (run_frame && !closed_loop) throw UsageError("--run-frame", "needs --closed-loop");
  const auto driver_of = [](const std::string& d) {
    return d == "cv" ? 1 : d == "pdm-closed" ? 2 : d == "human" ? 3 : 0;
  };
  // The Closed loop panel starts with --drive chosen.
  v.closed_loop = std::make_shared<viewer::ClosedLoopState>();
  v.closed_loop->driver = driver_of(drive);
  if (closed_loop) {
    const bool reactive = *closed_loop == "reactive";
    if (const std::string e = viewer::run_closed_loop_now(s, v, reactive, driver_of(drive));
        !e.empty())
      throw UsageError("--closed-loop", e);
    if (run_frame) {
      if (*run_frame < 0 || static_cast<std::size_t>(*run_frame) >= s.frame_count()) {
        throw UsageError("--run-frame", std::to_string(*run_frame) +
                                            " is past the run's last frame (" +
                                            std::to_string(s.frame_count() - 1) + ")");
      }
      s.set_frame(static_cast<std::size_t>(*run_frame));
    }
    if (branch_from) {
      if (*branch_from < 0 || static_cast<std::size_t>(*branch_from) + 1 >= s.frame_count()) {
        throw UsageError("--branch-from", std::to_string(*branch_from) +
                                              " leaves nothing to simulate (the run has " +
                                              std::to_string(s.frame_count()) + " frames)");
      }
      s.set_frame(static_cast<std::size_t>(*branch_from));
      if (const std::string e =
              viewer::run_closed_loop_now(s, v, reactive, driver_of(branch_drive.value_or(drive)));
          !e.empty())
        throw UsageError("--branch-from", e);
    }
  }
  if (flow_t) s.set_flow_t(*flow_t);
  for (std::int64_t id : mark) {
    if (!s.current_frame().find_agent(id)) {
      throw UsageError("--mark", "no agent with track id " + std::to_string(id) + " in frame " +
                                     std::to_string(s.frame()));
    }
    v.marked_agents.insert(id);
  }
  if (select) {
    if (!s.current_frame().find_agent(*select)) {
      throw UsageError("--select", "no agent with track id " + std::to_string(*select) +
                                       " in frame " + std::to_string(s.frame()));
    }
    v.selected_agent = *select;
  }
  if (view) {
    v.camera.mode = *view == "chase" ? viewer::Camera::Mode::Chase : viewer::Camera::Mode::Bev;
  }
  if (zoom) {
    v.camera.pixels_per_metre = *zoom;
  } else if (ui_scale) {
    v.camera.pixels_per_metre *= *ui_scale;  // the scene at the size of the text around it
  }
  v.panels.clear();
  if (panels != "all") {
    std::stringstream ids(panels);
    for (std::string id; std::getline(ids, id, ',');) v.panels.push_back(id);
  }
}

}  // namespace gw::app
