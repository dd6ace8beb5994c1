#pragma once

#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "gw/eval/evaluation.hpp"
#include "gw/eval/sweep_grid.hpp"

namespace gw::eval {

// Two settings swept against each other over some scenes, on the eval engine, in a thread of its
// own: the window's Sweep panel. Its cells are `eval --grid "X=... Y=..."`'s rows, in that order
// (x outer, y inner), so its CSV is eval's.
struct SweepRequest {
  std::vector<Scene> scenes;  // one frame, one scene or a folder of them
  std::shared_ptr<const model::ModelWeights> weights;
  model::InferenceSettings base;  // every setting but the two swept
  std::string x_key, y_key;       // tau, K, S, solver, strategy, graph, static
  std::vector<std::string> x_values, y_values;
  bool score = false;  // NAVSIM's driving score too (EvalRow::driving; about 4 ms a frame)
};

struct SweepResult {
  std::vector<SweepPoint> points;   // points[ix * ny + iy]
  std::vector<EvalRow> rows;        // the same order
  EvalRow defaults;                 // the model's default settings over the same scenes
  std::vector<FrameResult> frames;  // every cell's frames, then the defaults' (method "defaults")
  std::size_t nx = 0, ny = 0;
  double seconds = 0;
  const EvalRow& at(std::size_t ix, std::size_t iy) const { return rows[ix * ny + iy]; }
};

class SweepRun {
 public:
  // Throws std::invalid_argument for a bad grid ("grid: K: 'x' is not an integer") or no scenes,
  // before any work starts.
  explicit SweepRun(SweepRequest request);
  ~SweepRun();  // cancels and waits
  SweepRun(const SweepRun&) = delete;
  SweepRun& operator=(const SweepRun&) = delete;

  void cancel() { cancelled_ = true; }
  bool finished() const { return finished_; }
  bool cancelled() const { return cancelled_; }
  double progress() const;      // 0..1
  double seconds_left() const;  // from the pace so far; < 0 before the first frame
  std::string error() const;    // "" unless it failed
  std::shared_ptr<const SweepResult> result() const;  // once finished without error or cancel

 private:
  void run();

  SweepRequest request_;
  std::vector<SweepPoint> points_;
  std::atomic<bool> cancelled_{false}, finished_{false};
  std::atomic<long> frames_done_{0};
  long frames_total_ = 0;
  std::chrono::steady_clock::time_point started_;
  mutable std::mutex mutex_;
  std::string error_;
  std::shared_ptr<const SweepResult> result_;
  std::thread thread_;
};

}  // namespace gw::eval
