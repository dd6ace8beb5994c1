#include "gw/debug/session.hpp"

#include <algorithm>
#include <stdexcept>

#include "gw/debug/recorded_trace.hpp"
#include "gw/load_error.hpp"
#include "gw/scene_io.hpp"
#include "gw/settings/settings_io.hpp"

namespace gw::debug {

void Session::set_scene(std::shared_ptr<const Scene> scene) {
  series_.cancel();
  scene_ = std::move(scene);
  frame_ = std::min(frame_, scene_->frames.empty() ? 0 : scene_->frames.size() - 1);
  settings_.excluded.clear();
  history_.clear();  // exclusions name this scene's agents
  recorded_available_ = debug::has_recorded_plans(*scene_);
  plan_dirty_ = default_dirty_ = probe_dirty_ = series_dirty_ = recorded_dirty_ = true;
  shown_dirty_ = true;
}

void Session::set_model(std::shared_ptr<const model::ModelWeights> weights) {
  series_.cancel();
  weights_ = std::move(weights);
  planner_ = std::make_unique<FramePlanner>(weights_);
  default_planner_ = std::make_unique<FramePlanner>(weights_);
  defaults_ = settings_ = weights_->config.defaults;
  history_.clear();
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
  plan_dirty_ = default_dirty_ = probe_dirty_ = recorded_dirty_ = shown_dirty_ = true;
}

std::string_view to_string(PlanSource s) {
  switch (s) {
    case PlanSource::Model:
      return "model replan";
    case PlanSource::Recorded:
      return "recorded";
    case PlanSource::Planner:
      return "external planner";
  }
  return "?";
}

bool Session::source_available(PlanSource s) const {
  switch (s) {
    case PlanSource::Model:
      return has_model();
    case PlanSource::Recorded:
      return has_recorded_plans();
    case PlanSource::Planner:
      return queue_ != nullptr;
  }
  return false;
}

PlanSource Session::plan_source() const {
  if (source_available(chosen_source_)) return chosen_source_;
  for (PlanSource s : {PlanSource::Planner, PlanSource::Model, PlanSource::Recorded}) {
    if (source_available(s)) return s;
  }
  return PlanSource::Model;
}

void Session::set_plan_source(PlanSource s) {
  if (s == chosen_source_) return;
  chosen_source_ = s;
  shown_dirty_ = series_dirty_ = true;
}

void Session::set_external_planner(const std::string& command, planner::PlannerOptions options) {
  queue_ = std::make_unique<PlanQueue>(command, options);
  planner_options_ = options;
  series_dirty_ = true;
  planner_result_.reset();
  last_request_ = {};
  chosen_source_ = PlanSource::Planner;
  shown_dirty_ = true;
}

std::vector<AgentFrameRole> Session::agent_roles() const {
  const Frame& f = current_frame();
  const bool known = has_plan() && inputs().agents() == static_cast<int>(f.agents.size());
  return debug::agent_roles(f, known ? &trace().selection : nullptr, settings_);
}

bool Session::source_accepts(const std::string& setting) const {
  switch (plan_source()) {
    case PlanSource::Model:
      return has_model();
    case PlanSource::Recorded:
      return false;
    case PlanSource::Planner: {
      const auto info = queue_->info();
      return info && info->accepts(setting);
    }
  }
  return false;
}

std::string Session::plan_status() const {
  if (!queue_) return "";
  if (std::string f = queue_->fault(); !f.empty()) return f;
  return queue_->activity();
}

void Session::wait_for_planner(std::chrono::milliseconds timeout) {
  if (!queue_) return;
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  update();
  while (plan_source() == PlanSource::Planner && !has_plan() && queue_->fault().empty() &&
         std::chrono::steady_clock::now() < deadline) {
    queue_->wait_idle(std::chrono::milliseconds(50));
    update();
  }
}

int Session::heads() const {
  if (!shown_trace_) return 0;
  if (plan_source() == PlanSource::Model) return weights_->config.arch.heads;
  const auto M_ego = shown_trace_->decoded.plan_traj.rows();
  return M_ego > 0 ? static_cast<int>(shown_trace_->ecig_attn.rows() / M_ego) : 0;
}

const model::Trace* Session::trace_of(PlanSource s) const {
  switch (s) {
    case PlanSource::Model:
      return weights_ ? &planner_->trace() : nullptr;
    case PlanSource::Recorded:
      return recorded_trace_ok_ ? &recorded_trace_ : nullptr;
    case PlanSource::Planner:
      return planner_result_ && planner_result_->request.scene == scene_ &&
                     planner_result_->request.frame == frame_
                 ? &planner_result_->trace
                 : nullptr;
  }
  return nullptr;
}

double Session::shown_replan_ms() const {
  if (plan_source() == PlanSource::Planner)
    return planner_result_ ? planner_result_->round_trip_ms : 0.0;
  return weights_ ? planner_->trace().times.total_ms() : 0.0;
}

int Session::horizon_steps() const {
  if (shown_trace_) return static_cast<int>(shown_trace_->decoded.plan_traj.cols() / 2);
  return weights_ ? weights_->config.arch.T : 0;
}

void Session::set_settings(const model::InferenceSettings& s) {
  if (const std::string p = s.problem(); !p.empty()) throw std::invalid_argument(p);
  if (s == settings_) return;
  settings_ = s;
  plan_dirty_ = probe_dirty_ = series_dirty_ = shown_dirty_ = true;
}

void Session::change_settings(const model::InferenceSettings& s, bool merge) {
  const model::InferenceSettings before = settings_;
  set_settings(s);
  history_.record(before, settings_, merge);
}

bool Session::undo() {
  const auto back = history_.undo(settings_);
  if (back) set_settings(*back);
  return back.has_value();
}

bool Session::redo() {
  const auto next = history_.redo(settings_);
  if (next) set_settings(*next);
  return next.has_value();
}

void Session::set_flow_t(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  if (t == flow_t_) return;
  flow_t_ = t;
  probe_dirty_ = true;
}

void Session::submit_to_planner() {
  PlanQueue::Request r;
  r.scene = scene_;
  r.frame = frame_;
  r.settings = settings_;
  r.flow_t = source_accepts("flow_t") ? flow_t_ : 1.0f;
  if (submitted_ && r.scene == last_request_.scene && r.frame == last_request_.frame &&
      r.settings == last_request_.settings && r.flow_t == last_request_.flow_t)
    return;
  last_request_ = r;
  submitted_ = queue_->submit(std::move(r));
}

bool Session::take_planner_result() {
  std::optional<PlanQueue::Result> r = queue_->take();
  if (!r) return false;
  planner_result_ = std::move(r);
  return true;
}

void Session::show(const model::Trace* trace, const model::ModelInputs* inputs, const char* who) {
  shown_trace_ = trace;
  shown_inputs_ = trace ? inputs : nullptr;
  ++shown_serial_;
  collisions_.clear();
  explanation_.clear();
  plan_problem_.clear();
  metrics_.reset();
  if (!trace) return;
  const std::vector<Point2> plan = plan_points(trace->decoded, trace->decoded.chosen_mode);
  plan_problem_ = non_finite_output(trace->decoded);
  if (!plan_problem_.empty()) {
    plan_problem_ = "frame " + std::to_string(frame_) + ": " + who + " output is not finite (" +
                    plan_problem_ + ") with " + settings::settings_words(settings_);
    return;
  }
  metrics_ = metrics::evaluate_plan(*scene_, frame_, plan);
  collisions_ = metrics::explain_collisions(*scene_, frame_, plan);
  explanation_ = explain_frame(*scene_, frame_, *trace, collisions_, settings_);
}

void Session::interpolate_w() {
  const auto& w = shown_trace_->w_steps;
  if (w.empty()) {
    w_t_.resize(0, 0);
    return;
  }
  // Piecewise linear through the solver states at t_k = k / S, as the head's probe.
  const int S = static_cast<int>(w.size()) - 1;
  if (S == 0) {
    w_t_ = w.front();
    return;
  }
  const int k = std::min(static_cast<int>(flow_t_ * S), S - 1);
  const float u = flow_t_ * static_cast<float>(S) - static_cast<float>(k);
  w_t_ = (1 - u) * w[static_cast<std::size_t>(k)] + u * w[static_cast<std::size_t>(k + 1)];
}

void Session::swap_shown(ShownState& st) {
  std::swap(shown_trace_, st.trace);
  std::swap(shown_inputs_, st.inputs);
  std::swap(collisions_, st.collisions);
  std::swap(explanation_, st.explanation);
  std::swap(plan_problem_, st.plan_problem);
  std::swap(metrics_, st.metrics);
  std::swap(w_t_, st.w_t);
  std::swap(decoded_t_, st.decoded_t);
  std::swap(settings_, st.settings);
  std::swap(chosen_source_, st.source);
}

std::unique_ptr<Session::OtherPlanShown> Session::show_other(std::optional<PlanSource> other) {
  if (other_shown_) throw std::logic_error("show_other: another plan is shown already");
  ShownState st;
  st.settings = other ? settings_ : defaults_;
  st.source = other.value_or(PlanSource::Model);
  if (!other) {
    if (weights_) {
      st.trace = &default_planner_->trace();
      st.inputs = &default_planner_->inputs();
    }
  } else if (*other == PlanSource::Model) {
    if (weights_) {
      st.trace = &planner_->trace();
      st.inputs = &planner_->inputs();
    }
  } else if (*other == PlanSource::Recorded) {
    st.trace = recorded_trace_ok_ ? &recorded_trace_ : nullptr;
    st.inputs = &recorded_inputs_;
  } else if ((st.trace = trace_of(PlanSource::Planner))) {
    st.inputs = &planner_result_->inputs;
  }
  if (!st.trace) st.inputs = nullptr;
  swap_shown(st);
  other_saved_ = std::move(st);
  other_shown_ = true;
  // What show() and the probe give the shown plan, for this one (at t = 1, W interpolated).
  if (shown_trace_) {
    const auto& d = shown_trace_->decoded;
    const std::vector<Point2> plan = plan_points(d, d.chosen_mode);
    plan_problem_ = non_finite_output(d);
    if (plan_problem_.empty()) {
      metrics_ = metrics::evaluate_plan(*scene_, frame_, plan);
      collisions_ = metrics::explain_collisions(*scene_, frame_, plan);
      explanation_ = explain_frame(*scene_, frame_, *shown_trace_, collisions_, settings_);
    }
    decoded_t_ = d;
    interpolate_w();
  }
  return std::unique_ptr<OtherPlanShown>(new OtherPlanShown(*this));
}

Session::OtherPlanShown::~OtherPlanShown() {
  s_.swap_shown(s_.other_saved_);
  s_.other_saved_ = {};
  s_.other_shown_ = false;
}

void Session::update() {
  if (!scene_ || scene_->frames.empty()) return;
  if (recorded_dirty_) {
    recorded_ = recorded_available_ ? recorded_plan(*scene_, frame_) : std::nullopt;
    recorded_trace_ok_ =
        recorded_available_ && recorded_trace(*scene_, frame_, recorded_inputs_, recorded_trace_);
    recorded_dirty_ = false;
    shown_dirty_ = true;
  }
  if (weights_ && plan_dirty_) {
    planner_->plan(*scene_, frame_, settings_);
    ++replans_;
    plan_dirty_ = false;
    shown_dirty_ = true;
  }
  if (weights_ && default_dirty_) {
    default_planner_->plan(*scene_, frame_, defaults_);
    const auto& d = default_planner_->trace().decoded;
    default_metrics_ = metrics::evaluate_plan(*scene_, frame_, plan_points(d, d.chosen_mode));
    default_dirty_ = false;
  }
  if (queue_) {
    submit_to_planner();
    if (take_planner_result()) shown_dirty_ = true;
  }
  if (shown_dirty_) {
    switch (plan_source()) {
      case PlanSource::Model:
        show(weights_ ? &planner_->trace() : nullptr, weights_ ? &planner_->inputs() : nullptr,
             "the model's");
        break;
      case PlanSource::Recorded:
        show(recorded_trace_ok_ ? &recorded_trace_ : nullptr, &recorded_inputs_, "the recorded");
        break;
      case PlanSource::Planner: {
        // An answer for another frame would put that frame's plan on this one: not shown.
        const bool current = planner_result_ && planner_result_->request.scene == scene_ &&
                             planner_result_->request.frame == frame_;
        show(current ? &planner_result_->trace : nullptr,
             current ? &planner_result_->inputs : nullptr, "the planner's");
        break;
      }
    }
    shown_dirty_ = false;
    probe_dirty_ = true;
  }
  if (probe_dirty_ && shown_trace_) {
    if (plan_source() == PlanSource::Model && flow_t_ < 1.0f) {
      planner_->probe(flow_t_, w_t_, decoded_t_);
    } else {
      decoded_t_ = shown_trace_->decoded;
      interpolate_w();
    }
    probe_dirty_ = false;
  }
  // In the background the series starts once the parameters have held still for a moment: a
  // slider being dragged would restart it every UI frame, each start wasted, and its replans take
  // the cores the window draws with.
  if (series_dirty_ && series_background_) {
    const auto now = std::chrono::steady_clock::now();
    const SeriesKey key{settings_, plan_source(), scene_.get(), weights_.get()};
    if (!series_pending_ || !(*series_pending_ == key)) {
      series_pending_ = key;
      series_pending_since_ = now;
    }
    if (now - series_pending_since_ < kSeriesSettle) {
      series_.cancel();
      return;
    }
  }
  // A planner's series is its own process: while a cancelled one still starts or answers, the new
  // one waits for it (dragging a slider would otherwise start a planner per UI frame).
  if (series_dirty_ && plan_source() == PlanSource::Planner && series_.busy()) {
    series_.cancel();
    return;
  }
  if (series_dirty_) {
    switch (plan_source()) {
      case PlanSource::Model:
        if (weights_)
          series_.start(scene_, weights_, settings_, series_background_, series_budget_s_);
        break;
      case PlanSource::Recorded:
        series_.start(
            scene_, [] { return std::make_unique<RecordedBackend>(); }, settings_,
            series_background_, series_budget_s_);
        break;
      case PlanSource::Planner: {
        const std::string command = queue_->command();
        const planner::PlannerOptions options = planner_options_;
        series_.start(
            scene_,
            [command, options] {
              return std::make_unique<planner::ExternalPlanner>(command, options);
            },
            settings_, series_background_, series_budget_s_);
        break;
      }
    }
    series_dirty_ = false;
    series_pending_.reset();
  }
}

}  // namespace gw::debug
