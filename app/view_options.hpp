#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "gw/planner/external_planner.hpp"

#include "gw/debug/session.hpp"
#include "inference_options.hpp"
#include "view_state.hpp"

namespace CLI {
class App;
}  // namespace CLI

namespace gw::app {

// What opens in the debugger and how it is shown: the top-level options shared by the window and
// the snapshot mode (everything the UI lets a user set).
struct ViewOptions {
  std::string scene;
  std::string state_file;            // the window rewrites it every frame (viewer/state_report.hpp)
  std::optional<std::string> model;  // default: the demo model in assets/ when present
  bool no_model = false;
  std::optional<int> frame;
  std::optional<float> flow_t;
  std::optional<std::int64_t> select;
  std::vector<std::int64_t> mark;   // as Shift+click marks them
  std::optional<std::string> view;  // bev | chase; default: bird's eye (or the last one used)
  std::optional<float> zoom;
  std::optional<float> ui_scale;  // the window: the monitor's content scale when not given
  std::string panels = "all";
  std::string size = "1600x900";
  std::string planner;  // the user's planner command (docs/planner-protocol.md), or ""
  std::optional<std::string> plan_source;  // model | recorded | planner; default: see Session
  std::optional<std::string> compare;      // what Compare sets the shown plan against
  bool show_help = false;
  bool split = false;
  bool all_labels = false;
  std::optional<std::string> score_focus;  // a driving sub-score whose reason the scene draws
  bool no_road = false;
  std::optional<std::string> sweep_metric;  // the Sweep panel's metric for --sweep
  std::optional<std::string> kinematics;    // "plan" or "tracked": the Ego kinematics tab
  std::optional<std::string> rank_by;       // the failure finder's criterion
  std::optional<std::string> results;       // a per-frame CSV for the failure finder
  std::optional<std::string> sweep;         // the Sweep panel's grid, run at once
  std::string sweep_scope = "scene";
  std::optional<std::string> closed_loop;   // nonreactive | reactive: simulate, show the run
  std::string drive = "model";              // who drives it (model, cv, pdm-closed, human)
  std::optional<int> run_frame;             // show this frame of the run
  std::optional<int> branch_from;           // then branch the run from this frame of it
  std::optional<std::string> branch_drive;  // with this driver (default: --drive)
  double planner_timeout_s = 10;
  // Snapshot: the planner must fault (the picture shows how); without it a fault fails the run.
  bool expect_planner_fault = false;
  InferenceOptions inference;

  void add_to(CLI::App& app);
  bool sets_parameters() const;
  int width() const;
  int height() const;
  // Loads the scene and model into the session and applies every option; throws LoadError for
  // bad files and UsageError for values out of range for this scene.
  void open(debug::Session& s, viewer::ViewState& v) const;
};

// Path of the demo model shipped in assets/ (may not exist).
std::string default_model_path();

}  // namespace gw::app
