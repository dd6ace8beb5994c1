#include "gw/debug/driving_score_view.hpp"

#include <cstdio>

#include "gw/score/logged_ego.hpp"

namespace gw::debug {

namespace {

std::vector<Point2> chosen_plan(const model::Trace& t) {
  return plan_points(t.decoded, t.decoded.chosen_mode);
}

}  // namespace

void DrivingScoreView::update(const Session& s) {
  if (!s.has_scene()) {
    *this = DrivingScoreView();
    unavailable_ = "no scene";
    return;
  }
  const bool new_scene = s.scene_ptr() != scene_;
  if (new_scene) {
    scene_ = s.scene_ptr();
    map_ = std::make_unique<map::RoadMap>(*scene_);
    scorer_.reset();
  }
  const std::size_t k = s.frame();
  const bool has_default = s.has_model() && s.source_available(PlanSource::Model);
  // The previous frame's plan of the series, when the series has it with the shown settings.
  bool previous_known = false;
  std::vector<Point2> previous_plan;
  if (k > 0 && s.series().settings() == s.settings()) {
    if (const auto before = s.series().result(k - 1)) {
      previous_plan = before->chosen_plan;
      previous_known = !previous_plan.empty();
    }
  }
  const bool new_frame = new_scene || k != frame_ || (!scorer_ && unavailable_.empty());
  if (!new_frame && s.shown_plan_serial() == plan_serial_ && has_default == has_default_ &&
      previous_known == previous_known_)
    return;
  plan_serial_ = s.shown_plan_serial();
  has_default_ = has_default;
  previous_known_ = previous_known;
  ++serial_;
  shown_.reset();
  defaults_.reset();
  pdm_.reset();
  if (new_frame) {
    frame_ = k;
    scorer_.reset();
    before_.reset();
    previous_pdm_.clear();
    unavailable_.clear();
    if (!score::scores_frame(*scene_, k)) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "frame %zu has %.1f s of logged future; NAVSIM's score needs 4 s (the human "
                    "filter and the log's agents)",
                    k, static_cast<double>(scene_->frames[k].ego.future.size()) * scene_->period);
      unavailable_ = buf;
      return;
    }
    scorer_ = std::make_unique<score::FrameScorer>(*scene_, k, *map_);
    if (k > 0 && score::scores_frame(*scene_, k - 1)) {
      before_ = std::make_unique<score::FrameScorer>(*scene_, k - 1, *map_);
      previous_pdm_ = before_->score_pdm_closed().simulated;
    }
  }
  if (!scorer_) return;
  const double interval = k > 0 ? scene_->frames[k].timestamp - scene_->frames[k - 1].timestamp : 0;
  sim::EgoTrajectory previous_shown;
  if (before_ && previous_known)
    previous_shown = before_->score(score::plan_poses(previous_plan)).simulated;
  const auto previous = [&](const sim::EgoTrajectory& t) { return t.empty() ? nullptr : &t; };
  const sim::EgoTrajectory& previous_pdm = previous_pdm_;

  if (s.has_plan()) {
    const auto plan = chosen_plan(s.trace());
    if (!plan.empty())
      shown_ = scorer_->score(score::plan_poses(plan), previous(previous_shown), interval);
  }
  if (has_default) {
    const bool same = s.plan_source() == PlanSource::Model && s.settings() == s.default_settings();
    defaults_ = scorer_->score(score::plan_poses(chosen_plan(s.default_trace())),
                               same ? previous(previous_shown) : nullptr, interval);
  }
  pdm_ = scorer_->score_pdm_closed(previous(previous_pdm), interval);
}

}  // namespace gw::debug
