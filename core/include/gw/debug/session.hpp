#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "gw/debug/frame_planner.hpp"
#include "gw/debug/frame_series.hpp"
#include "gw/debug/plan_queue.hpp"
#include "gw/debug/recorded_plan.hpp"
#include "gw/debug/settings_history.hpp"
#include "gw/metrics/collision_explanation.hpp"

namespace gw::debug {

// Where the plan the views show comes from: the C++ head's replan, the outputs a user's own
// planner recorded into the scene (recorded.* tensors; no model needed), or the user's planner
// running live in another process (--planner; PlanQueue). Every source gives a model::Trace, so
// every panel shows any of them; what a source does not provide stays empty and panels say so.
enum class PlanSource { Model, Recorded, Planner };
std::string_view to_string(PlanSource s);

// What the debugger is looking at: a scene, a model, the current frame, parameters and flow
// time, and the replans they give. Knows nothing of drawing; the window and the snapshot share it.
class Session {
 public:
  // The source in use: the one chosen if it is available, else the planner, the model, the
  // recording, in that order.
  PlanSource plan_source() const;
  void set_plan_source(PlanSource s);
  bool has_recorded_plans() const { return scene_ && recorded_available_; }
  bool source_available(PlanSource s) const;
  // Starts the user's planner (`command` through /bin/sh) on a worker thread; it becomes the plan
  // source. Its faults show in plan_status(), never as exceptions.
  void set_external_planner(const std::string& command, planner::PlannerOptions options = {});
  bool has_external_planner() const { return queue_ != nullptr; }
  PlanQueue* external_planner() { return queue_.get(); }
  const PlanQueue* external_planner() const { return queue_.get(); }
  // Whether the source in use honours a setting ("tau", "K", "S", "solver", "strategy", "graph",
  // "exclusions", "flow_t"): the model all, a recording none, the planner what its handshake said.
  bool source_accepts(const std::string& setting) const;
  // One line for the status bar about the planner: "starting the planner…", "replanning… 23 ms",
  // its last fault, or "" (no planner, or idle and fine).
  std::string plan_status() const;
  // Snapshot mode: waits until the planner has answered the current frame (or faulted).
  void wait_for_planner(std::chrono::milliseconds timeout);
  // The current frame's recorded plan, after update() (empty when the frame has none).
  const std::optional<RecordedPlan>& recorded() const { return recorded_; }
  void set_scene(std::shared_ptr<const Scene> scene);
  void set_model(std::shared_ptr<const model::ModelWeights> weights);  // resets the parameters
  // Loads a scene file and shows its middle frame; throws LoadError (the session unchanged) for a
  // file that does not load or has no frames.
  void open_scene(const std::string& path);
  // Loads a weight file (resets the parameters); throws LoadError, the session unchanged.
  void open_model(const std::string& path);

  const Scene& scene() const { return *scene_; }
  std::shared_ptr<const Scene> scene_ptr() const { return scene_; }
  bool has_scene() const { return scene_ != nullptr; }
  bool has_model() const { return weights_ != nullptr; }
  const model::ModelWeights* weights() const { return weights_.get(); }
  std::shared_ptr<const model::ModelWeights> weights_ptr() const { return weights_; }

  std::size_t frame() const { return frame_; }
  std::size_t frame_count() const { return scene_ ? scene_->frames.size() : 0; }
  void set_frame(std::size_t k);
  const Frame& current_frame() const { return scene_->frames.at(frame_); }

  const model::InferenceSettings& settings() const { return settings_; }
  const model::InferenceSettings& default_settings() const { return defaults_; }
  void set_settings(const model::InferenceSettings& s);  // throws on invalid settings
  // The same as a user's change, which undo() takes back: `merge` joins it to the change before
  // (one slider drag). Throws on invalid settings, the history unchanged.
  void change_settings(const model::InferenceSettings& s, bool merge = false);
  bool undo();  // false when there is nothing to undo
  bool redo();
  const SettingsHistory& history() const { return history_; }
  float flow_t() const { return flow_t_; }
  void set_flow_t(float t);

  // Replans when the frame, the parameters or the model changed, and probes W(t). Cheap when
  // nothing changed.
  void update();
  int replans() const { return replans_; }
  // After update(): "" when the plan is finite, else "frame 12: the model's output is not finite
  // (plan_traj[0, 3] is NaN) with K=8 tau=10.0 ..." (every view of it would be meaningless).
  const std::string& plan_problem() const { return plan_problem_; }

  // After update(): whether the source in use has a plan for the current frame (the model: always;
  // a recording: where the frame has recorded.plan; the planner: once it answered this frame).
  bool has_plan() const { return shown_trace_ != nullptr; }
  // The shown source's trace and the agent rows it refers to; valid when has_plan().
  const model::Trace& trace() const { return *shown_trace_; }
  const model::ModelInputs& inputs() const { return *shown_inputs_; }
  // Attention heads of the shown trace (0 when it has no attention), and its plan length.
  int heads() const;
  int horizon_steps() const;
  // Changes whenever the shown plan does (a replan, a planner's answer, another source).
  std::uint64_t shown_plan_serial() const { return shown_serial_; }
  // The shown plan's time: the head's replan, or the planner's round trip.
  double shown_replan_ms() const;
  // The C++ head's planner; valid after update() with a model.
  const FramePlanner& planner() const { return *planner_; }
  const model::Trace& model_trace() const { return planner_->trace(); }
  // W(t) and the plan decoded from it for the shown source: the model probes any t; for other
  // sources W(t) is interpolated between their solver states and the plan is their final one.
  const nn::Mat& w_at_flow_t() const { return w_t_; }
  const model::Decoded& decoded_at_flow_t() const { return decoded_t_; }
  // The same frame with the model's default parameters, for comparison (with a model).
  const model::Trace& default_trace() const { return default_planner_->trace(); }
  // Any source's trace of the current frame (not only the shown one), for Compare: null when that
  // source has none for this frame.
  const model::Trace* trace_of(PlanSource s) const;
  const std::optional<metrics::FramePlanMetrics>& plan_metrics() const { return metrics_; }
  const std::optional<metrics::FramePlanMetrics>& default_plan_metrics() const {
    return default_metrics_;
  }
  // Every overlap of the chosen plan's ego box with an agent, in step order (see
  // metrics::explain_collisions), for the shown source's plan.
  const std::vector<metrics::PlanCollision>& plan_collisions() const { return collisions_; }
  // The role of every agent of the current frame (by row) in the shown plan (agent_roles.hpp).
  std::vector<AgentFrameRole> agent_roles() const;
  // One line on the first counted collision ("" when none): explain_frame of the shown trace.
  const std::string& plan_explanation() const { return explanation_; }

  // A second plan of the current frame, for the split view: while the guard lives, plan_source(),
  // the shown-plan accessors above (has_plan, trace, inputs, heads, plan_metrics, plan_collisions,
  // plan_explanation, plan_problem, w_at_flow_t, decoded_at_flow_t) and settings() answer for
  // `other` (std::nullopt: the model with its default settings). Nothing is replanned; the serial
  // stays. Call after update(), drop before the next one.
  class OtherPlanShown {
   public:
    OtherPlanShown(const OtherPlanShown&) = delete;
    OtherPlanShown& operator=(const OtherPlanShown&) = delete;
    ~OtherPlanShown();

   private:
    friend class Session;
    explicit OtherPlanShown(Session& s) : s_(s) {}
    Session& s_;
  };
  [[nodiscard]] std::unique_ptr<OtherPlanShown> show_other(std::optional<PlanSource> other);

  // Every frame with the current parameters, from the plan source in use (the external planner
  // through a second process of it); restarted by update() when they or the source change.
  FrameSeries& series() { return series_; }
  const FrameSeries& series() const { return series_; }
  void set_series_in_background(bool b) { series_background_ = b; }
  // Whether the series also scores every frame with NAVSIM's driving score (the failure finder and
  // the timeline marks ranked by PDMS); a change restarts it.
  void set_series_driving_score(bool on) {
    if (on == series_.driving_score()) return;
    series_.set_driving_score(on);
    series_dirty_ = true;
  }
  // Seconds the per-frame series may take (0: no limit); see FrameSeries.
  void set_series_time_budget(double seconds) { series_budget_s_ = seconds; }

 private:
  std::shared_ptr<const Scene> scene_;
  std::shared_ptr<const model::ModelWeights> weights_;
  std::unique_ptr<FramePlanner> planner_, default_planner_;
  std::size_t frame_ = 0;
  model::InferenceSettings settings_, defaults_;
  float flow_t_ = 1.0f;
  bool plan_dirty_ = true, default_dirty_ = true, probe_dirty_ = true, series_dirty_ = true;
  bool shown_dirty_ = true;
  bool series_background_ = true;
  double series_budget_s_ = 0;
  int replans_ = 0;
  std::string plan_problem_;
  nn::Mat w_t_;
  model::Decoded decoded_t_;
  std::optional<metrics::FramePlanMetrics> metrics_, default_metrics_;
  std::vector<metrics::PlanCollision> collisions_;
  std::string explanation_;
  PlanSource chosen_source_ = PlanSource::Model;
  bool recorded_available_ = false, recorded_dirty_ = true;
  std::optional<RecordedPlan> recorded_;
  model::Trace recorded_trace_;
  model::ModelInputs recorded_inputs_;
  bool recorded_trace_ok_ = false;
  std::unique_ptr<PlanQueue> queue_;
  planner::PlannerOptions planner_options_;
  std::optional<PlanQueue::Result> planner_result_;  // the newest answer, for whichever frame
  std::uint64_t submitted_ = 0;
  PlanQueue::Request last_request_;
  const model::Trace* shown_trace_ = nullptr;
  std::uint64_t shown_serial_ = 0;
  const model::ModelInputs* shown_inputs_ = nullptr;
  FrameSeries series_;
  SettingsHistory history_;

  void submit_to_planner();
  bool take_planner_result();
  void show(const model::Trace* trace, const model::ModelInputs* inputs, const char* who);
  void interpolate_w();  // w_t_ between the shown trace's solver states at flow_t_
  // What show_other swaps out and back.
  struct ShownState {
    const model::Trace* trace = nullptr;
    const model::ModelInputs* inputs = nullptr;
    std::vector<metrics::PlanCollision> collisions;
    std::string explanation, plan_problem;
    std::optional<metrics::FramePlanMetrics> metrics;
    nn::Mat w_t;
    model::Decoded decoded_t;
    model::InferenceSettings settings;
    PlanSource source = PlanSource::Model;
  };
  void swap_shown(ShownState& st);
  // What the per-frame series is waiting to start for, and since when (see update()).
  struct SeriesKey {
    model::InferenceSettings settings;
    PlanSource source;
    const void* scene;
    const void* weights;
    bool operator==(const SeriesKey&) const = default;
  };
  static constexpr std::chrono::milliseconds kSeriesSettle{200};
  std::optional<SeriesKey> series_pending_;
  std::chrono::steady_clock::time_point series_pending_since_;
  ShownState other_saved_;
  bool other_shown_ = false;
};

}  // namespace gw::debug
