#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>

#include "gw/debug/session.hpp"
#include "gw/eval/sweep_run.hpp"
#include "host_link.hpp"
#include "sweep_store.hpp"
#include "view_state.hpp"

namespace gw::viewer {

// Tuning ECIG in the window: two settings swept against each other (tau x K, S x solver ...) over
// this frame, this scene or a folder of scenes, in the background on the eval engine; a heatmap of
// L2, collision or a weighted score, and one of its difference from the model's defaults. Click a
// cell to apply its settings, Shift+click to open its worst frames in the failure finder. The last
// sweep of each scene and weight file is kept, also across runs of the window (sweep_store.hpp);
// "export CSV" writes what `eval --grid` writes.
class SweepPanel {
 public:
  void draw(debug::Session& s, ViewState& v, HostLink& h);

 private:
  struct Axis {
    int key = 0;
    char values[160] = {};
  };
  using Kept = KeptSweep;

  void start(debug::Session& s, HostLink& h);
  void draw_controls(debug::Session& s, HostLink& h);
  void draw_result(debug::Session& s, ViewState& v, HostLink& h, const Kept& k);
  double metric(const eval::EvalRow& row) const;
  std::string memory_key(const ViewState& v) const;

  Axis x_, y_;
  bool initialised_ = false;
  int scope_ = 1;  // this frame, this scene, a folder
  char folder_[512] = {};
  int metric_ = 0;  // L2, collision, score
  int horizon_s_ = 0;
  float collision_weight_ = 0.1f;  // metres of L2 one percent of collisions costs in the score
  std::unique_ptr<eval::SweepRun> run_;
  Kept running_;
  std::map<std::string, Kept> kept_;  // per scene and weight file
  std::set<std::string> looked_up_;   // the keys whose kept sweep on disk was read (or absent)
  std::string error_;
};

}  // namespace gw::viewer
