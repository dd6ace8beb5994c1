#pragma once

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "layout_splits.hpp"
#include "render/camera.hpp"

namespace gw::viewer {

class EvalResults;
}  // namespace gw::viewer
namespace gw::debug {
class DrivingScoreView;
}  // namespace gw::debug
namespace gw::viewer {

struct ClosedLoopState;

// What the user chose to look at, beside the session's parameters: camera, overlays, selection,
// playback, which panels. Shared by the window and the snapshot.
struct ViewState {
  Camera camera;
  bool follow_ego = true;
  bool ego_up = true;  // BEV: the ego's heading points up; otherwise north (+y) is up

  bool show_tau_circle = true, show_edges = true, show_history = true, show_gt_future = true;
  bool show_agent_modes = true, show_plans = true, show_labels = true, show_default_plan = false;
  bool all_labels = false;  // false: only the ego, neighbours, the inspected agent, collisions
  // What the Compare panel sets the shown plan against: -1 the model with its default settings,
  // else a debug::PlanSource (another source's plan of the same frame).
  int compare_against = -1;
  bool split = false;                // the scene view shows that plan too, on the right
  bool modes_of_all_agents = false;  // false: neighbours and the inspected agent only
  bool show_collisions = true;       // the planned ego box and its partner at a collision step
  int collision_row = -1;            // the Collisions panel's row drawn; -1: the first counted
  int attention_head = -1;           // -1: mean over heads
  int attention_query = -1;          // -1: mean over ego queries
  bool show_road = true;             // the drivable area and the route (version-2 scenes)
  bool show_tracked = true;          // the driving score's tracked plan beside the plan
  // The driving score of the shown frame, computed when the Driving score panel is open; the
  // reason clicked there (a score::SubScore, its step at 0.1 s; -1: none) is drawn in the scene.
  std::shared_ptr<debug::DrivingScoreView> driving_score;
  int score_focus = -1, score_focus_step = -1;
  bool kinematics_tracked = false;
  // The Closed loop panel's runs (its background job, the log, the first run and a branch).
  std::shared_ptr<ClosedLoopState>
      closed_loop;  // the Ego kinematics panel opens on the tracked plan's tab

  std::optional<std::int64_t> selected_agent;  // inspected track id
  std::set<std::int64_t> marked_agents;        // Shift+click or Shift+drag: to exclude at once

  // Panels by id (see panel_registry.cpp): `panels` lists the ones shown (empty: all of them),
  // `hidden_panels` those the user closed from the View menu.
  std::vector<std::string> panels;
  std::set<std::string> hidden_panels;
  LayoutSplits splits;         // where the user dragged the borders between the panels
  bool show_help = false;      // the F1 overlay of keys and mouse actions
  bool deterministic = false;  // snapshots: no clocks, timings or frame rates in the picture

  bool playing = false;
  float play_speed = 1.0f;  // scene seconds per wall second
  double play_clock = 0.0;  // accumulated time towards the next frame

  int failure_metric = 0;  // FailureFinder ranking criterion (debug::FailureCriterion)
  // --sweep "tau=4,6,8 K=1,2,4": the Sweep panel runs this grid when it first draws, over the
  // frame (0), the scene (1).
  std::string sweep_grid;
  int sweep_scope = 1;
  int sweep_metric = 0;  // --sweep-metric: 0 L2, 1 collision, 2 score, 3 1-PDMS, 4 1-EPDMS
  // Opt-in panels (the Sweep panel) the user opened from the Panels menu.
  std::set<std::string> opened_panels;
  // An evaluation's per-frame results, ranked by the failure finder over all their scenes.
  std::shared_ptr<EvalResults> eval_results;
  // The open scene's bookmarks (frame, note), marked on the timeline; kept by the Bookmarks panel.
  std::vector<std::pair<std::size_t, std::string>> timeline_bookmarks;
  int metrics_horizon = 5;  // index into 1..6 s for the curve

  std::string scene_path, model_path;  // what is open, for dialogs and bookmarks
  std::string state_dir;  // where the window keeps what it remembers (kept sweeps); "" snapshots
  // Scenes and models opened lately, newest first (File > Open recent; kept in state.json).
  std::vector<std::string> recent_files;
  static constexpr std::size_t kRecentFiles = 10;
  void remember_file(const std::string& path) {
    if (path.empty()) return;
    recent_files.erase(std::remove(recent_files.begin(), recent_files.end(), path),
                       recent_files.end());
    recent_files.insert(recent_files.begin(), path);
    if (recent_files.size() > kRecentFiles) recent_files.resize(kRecentFiles);
  }

  bool panel_shown(const std::string& id, bool opt_in = false) const {
    if (hidden_panels.count(id)) return false;
    const bool listed = std::find(panels.begin(), panels.end(), id) != panels.end();
    if (opt_in) return listed || opened_panels.count(id);
    return panels.empty() || listed;
  }
};

}  // namespace gw::viewer
