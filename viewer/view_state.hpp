#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/camera.hpp"

namespace gw::viewer {

// Which panels the layout shows.
enum class PanelSet { All, SceneOnly };

// What the user chose to look at, beside the session's parameters: camera, overlays, selection,
// playback. Shared by the window and the snapshot.
struct ViewState {
  Camera camera;
  bool follow_ego = true;
  bool ego_up = true;  // BEV: the ego's heading points up; otherwise north (+y) is up

  bool show_tau_circle = true, show_edges = true, show_history = true, show_gt_future = true;
  bool show_agent_modes = true, show_plans = true, show_labels = true, show_default_plan = false;
  bool modes_of_all_agents = false;  // false: neighbours and the inspected agent only
  int attention_head = -1;           // -1: mean over heads
  int attention_query = -1;          // -1: mean over ego queries

  std::optional<std::int64_t> selected_agent;  // inspected track id

  PanelSet panels = PanelSet::All;
  bool deterministic = false;  // snapshots: no clocks, timings or frame rates in the picture

  bool playing = false;
  float play_speed = 1.0f;  // scene seconds per wall second
  double play_clock = 0.0;  // accumulated time towards the next frame

  int failure_metric = 0;   // FailureFinder ranking criterion
  int metrics_horizon = 5;  // index into 1..6 s for the curve
  std::string status;       // last message for the status line (errors included)

  std::string scene_path, model_path;      // what is open, for dialogs and bookmarks
  std::vector<std::string> dropped_files;  // from the window's drag and drop, opened next frame
  bool quit_requested = false;
  bool redraw_requested = false;
  double frame_ms = 0;  // the window's last frame, from building the UI to the buffer swap  // a
                        // panel wants another frame soon (the window would sleep)
};

}  // namespace gw::viewer
