#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "gw/debug/frame_planner.hpp"
#include "gw/debug/frame_series.hpp"
#include "gw/debug/recorded_plan.hpp"
#include "gw/metrics/collision_explanation.hpp"

namespace gw::debug {

// Where the plan the views show comes from: the C++ head's replan, or the plan a user's own
// planner recorded into the scene (recorded.* tensors; no model needed).
enum class PlanSource { Model, Recorded };

// What the debugger is looking at: a scene, a model, the current frame, parameters and flow
// time, and the replans they give. Knows nothing of drawing; the window and the snapshot share it.
class Session {
 public:
  // The source in use: the one chosen if it is available, else the model, else the recording.
  PlanSource plan_source() const;
  void set_plan_source(PlanSource s);
  bool has_recorded_plans() const { return scene_ && recorded_available_; }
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
  float flow_t() const { return flow_t_; }
  void set_flow_t(float t);

  // Replans when the frame, the parameters or the model changed, and probes W(t). Cheap when
  // nothing changed.
  void update();
  int replans() const { return replans_; }
  // After update(): "" when the plan is finite, else "frame 12: the model's output is not finite
  // (plan_traj[0, 3] is NaN) with K=8 tau=10.0 ..." (every view of it would be meaningless).
  const std::string& plan_problem() const { return plan_problem_; }

  // Valid after update() with a model.
  const FramePlanner& planner() const { return *planner_; }
  const model::Trace& trace() const { return planner_->trace(); }
  const nn::Mat& w_at_flow_t() const { return w_t_; }
  const model::Decoded& decoded_at_flow_t() const { return decoded_t_; }
  // The same frame with the model's default parameters, for comparison.
  const model::Trace& default_trace() const { return default_planner_->trace(); }
  const std::optional<metrics::FramePlanMetrics>& plan_metrics() const { return metrics_; }
  const std::optional<metrics::FramePlanMetrics>& default_plan_metrics() const {
    return default_metrics_;
  }
  // Every overlap of the chosen plan's ego box with an agent, in step order (see
  // metrics::explain_collisions): the model's plan the metrics score, or the recorded one.
  const std::vector<metrics::PlanCollision>& plan_collisions() const { return collisions_; }
  // One line on the first counted collision ("" when none): explain_frame for the model's plan,
  // describe_first_collision for a recording (it has no trace to say what the model saw).
  const std::string& plan_explanation() const { return explanation_; }

  // Every frame with the current parameters; restarted by update() when they change.
  FrameSeries& series() { return series_; }
  const FrameSeries& series() const { return series_; }
  void set_series_in_background(bool b) { series_background_ = b; }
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
  FrameSeries series_;
};

}  // namespace gw::debug
