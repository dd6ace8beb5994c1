#include "gw/debug/session.hpp"

#include <algorithm>
#include <stdexcept>

#include "gw/load_error.hpp"
#include "gw/scene_io.hpp"

namespace gw::debug {

void Session::set_scene(std::shared_ptr<const Scene> scene) {
  series_.cancel();
  scene_ = std::move(scene);
  frame_ = std::min(frame_, scene_->frames.empty() ? 0 : scene_->frames.size() - 1);
  settings_.excluded.clear();
  recorded_available_ = debug::has_recorded_plans(*scene_);
  plan_dirty_ = default_dirty_ = probe_dirty_ = series_dirty_ = recorded_dirty_ = true;
}

void Session::set_model(std::shared_ptr<const model::ModelWeights> weights) {
  series_.cancel();
  weights_ = std::move(weights);
  planner_ = std::make_unique<FramePlanner>(weights_);
  default_planner_ = std::make_unique<FramePlanner>(weights_);
  defaults_ = settings_ = weights_->config.defaults;
  plan_dirty_ = default_dirty_ = probe_dirty_ = series_dirty_ = recorded_dirty_ = true;
}

void Session::open_scene(const std::string& path) {
  auto scene = std::make_shared<Scene>(load_scene(path));
  if (scene->frames.empty()) throw LoadError(path, "frames", "the scene has no frames");
  set_scene(std::move(scene));
  set_frame(frame_count() / 2);
}

void Session::open_model(const std::string& path) {
  set_model(model::ModelWeights::load(path));
}

void Session::set_frame(std::size_t k) {
  if (!scene_ || scene_->frames.empty()) return;
  k = std::min(k, scene_->frames.size() - 1);
  if (k == frame_) return;
  frame_ = k;
  plan_dirty_ = default_dirty_ = probe_dirty_ = recorded_dirty_ = true;
}

PlanSource Session::plan_source() const {
  if (chosen_source_ == PlanSource::Recorded && has_recorded_plans()) return PlanSource::Recorded;
  if (has_model()) return PlanSource::Model;
  return has_recorded_plans() ? PlanSource::Recorded : PlanSource::Model;
}

void Session::set_plan_source(PlanSource s) {
  if (s == chosen_source_) return;
  chosen_source_ = s;
  recorded_dirty_ = true;
}

void Session::set_settings(const model::InferenceSettings& s) {
  if (const std::string p = s.problem(); !p.empty()) throw std::invalid_argument(p);
  if (s == settings_) return;
  settings_ = s;
  plan_dirty_ = probe_dirty_ = series_dirty_ = true;
}

void Session::set_flow_t(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  if (t == flow_t_) return;
  flow_t_ = t;
  probe_dirty_ = true;
}

void Session::update() {
  if (!scene_ || scene_->frames.empty()) return;
  if (recorded_dirty_) {
    recorded_ = recorded_available_ ? recorded_plan(*scene_, frame_) : std::nullopt;
    if (plan_source() == PlanSource::Recorded) {
      collisions_ = recorded_
                        ? metrics::explain_collisions(*scene_, frame_, recorded_->chosen_plan())
                        : std::vector<metrics::PlanCollision>{};
      explanation_ = metrics::describe_first_collision(collisions_);
    } else {
      plan_dirty_ = true;  // the model's collisions take their place again
    }
    recorded_dirty_ = false;
  }
  if (!weights_) return;
  if (plan_dirty_) {
    planner_->plan(*scene_, frame_, settings_);
    const std::vector<Point2> plan = plan_points(trace().decoded, trace().decoded.chosen_mode);
    metrics_ = metrics::evaluate_plan(*scene_, frame_, plan);
    if (plan_source() == PlanSource::Model) {
      collisions_ = metrics::explain_collisions(*scene_, frame_, plan);
      explanation_ = explain_frame(*scene_, frame_, trace(), collisions_);
    }
    ++replans_;
    plan_problem_ = non_finite_output(trace().decoded);
    if (!plan_problem_.empty()) {
      plan_problem_ = "frame " + std::to_string(frame_) + ": the model's output is not finite (" +
                      plan_problem_ + ") with " + describe_settings(settings_);
    }
    plan_dirty_ = false;
    probe_dirty_ = true;
  }
  if (default_dirty_) {
    default_planner_->plan(*scene_, frame_, defaults_);
    const auto& d = default_planner_->trace().decoded;
    default_metrics_ = metrics::evaluate_plan(*scene_, frame_, plan_points(d, d.chosen_mode));
    default_dirty_ = false;
  }
  if (probe_dirty_) {
    if (flow_t_ >= 1.0f) {
      w_t_ = trace().w_steps.back();
      decoded_t_ = trace().decoded;
    } else {
      planner_->probe(flow_t_, w_t_, decoded_t_);
    }
    probe_dirty_ = false;
  }
  if (series_dirty_) {
    series_.start(scene_, weights_, settings_, series_background_, series_budget_s_);
    series_dirty_ = false;
  }
}

}  // namespace gw::debug
