#include "gw/closedloop/closed_loop_planner.hpp"

#include <cmath>

#include "gw/closedloop/log_replay.hpp"
#include "gw/debug/frame_planner.hpp"
#include "gw/metrics/planning_metrics.hpp"
#include "gw/planner/external_planner.hpp"
#include "gw/score/logged_ego.hpp"
#include "gw/score/observation.hpp"
#include "gw/score/pdm_closed.hpp"
#include "gw/sim/vehicle.hpp"

namespace gw::closedloop {

namespace {

class ConstantVelocity final : public ClosedLoopPlanner {
 public:
  std::vector<Pose> plan(const PlannerInput& in) override {
    return score::plan_poses(metrics::constant_velocity_plan(in.scene, in.frame));
  }
  std::string name() const override { return "constant velocity"; }
};

class PdmClosedPlanner final : public ClosedLoopPlanner {
 public:
  std::vector<Pose> plan(const PlannerInput& in) override {
    const sim::VehicleParameters vehicle = sim::VehicleParameters::pacifica();
    const score::PdmClosed pdm = score::run_pdm_closed(in.scene, in.frame, in.map, in.ego, vehicle);
    if (!pdm.available) {
      throw std::runtime_error("PDM-Closed has no route to follow at " + std::to_string(in.time) +
                               " s (the scene has no lane route, or the ego is off it)");
    }
    const sim::EgoTrajectory& traj = pdm.proposals[static_cast<std::size_t>(pdm.chosen_v2)];
    const sim::EgoSimState& o = in.ego;
    const double c = std::cos(o.heading), s = std::sin(o.heading);
    const int per = static_cast<int>(std::lround(in.scene.period / score::kScoreDt));
    std::vector<Pose> out;
    for (int i = per; per > 0 && i < static_cast<int>(traj.size()); i += per) {
      const sim::EgoSimState& p = traj[static_cast<std::size_t>(i)];
      const double dx = p.x - o.x, dy = p.y - o.y;
      out.push_back(
          {c * dx + s * dy, -s * dx + c * dy, sim::normalize_angle(p.heading - o.heading)});
    }
    return out;
  }
  std::string name() const override { return "PDM-Closed"; }
};

class LogReplayPlanner final : public ClosedLoopPlanner {
 public:
  explicit LogReplayPlanner(const Scene& scene) : log_(scene), scene_(scene) {}
  std::vector<Pose> plan(const PlannerInput& in) override {
    const double c = std::cos(in.ego.heading), s = std::sin(in.ego.heading);
    std::vector<Pose> out;
    for (int k = 1; k <= scene_.future_steps; ++k) {
      const double t = in.time + k * scene_.period;
      const Pose p = log_.ego_extrapolated(t);
      const double dx = p.x - in.ego.x, dy = p.y - in.ego.y;
      out.push_back(
          {c * dx + s * dy, -s * dx + c * dy, sim::normalize_angle(p.yaw - in.ego.heading)});
    }
    return out;
  }
  std::string name() const override { return "human (log replay)"; }

 private:
  LogReplay log_;
  const Scene& scene_;
};

class Backend final : public ClosedLoopPlanner {
 public:
  Backend(std::unique_ptr<debug::PlanBackend> b, model::InferenceSettings s)
      : backend_(std::move(b)), settings_(std::move(s)) {}
  void reset(const RunStart& start) override {
    if (auto* ext = dynamic_cast<planner::ExternalPlanner*>(backend_.get()))
      ext->begin_closed_loop(start.scene, start.start_frame, start.step_dt, start.reactive);
  }
  std::vector<Pose> plan(const PlannerInput& in) override {
    if (auto* ext = dynamic_cast<planner::ExternalPlanner*>(backend_.get()))
      ext->set_sim_time(in.time);
    backend_->plan(in.scene, in.frame, settings_);
    const model::Decoded& d = backend_->trace().decoded;
    if (const std::string bad = debug::non_finite_output(d); !bad.empty())
      throw std::runtime_error(backend_->name() + " at " + std::to_string(in.time) + " s: " + bad);
    return score::plan_poses(debug::plan_points(d, d.chosen_mode));
  }
  std::string name() const override { return backend_->name(); }

 private:
  std::unique_ptr<debug::PlanBackend> backend_;
  model::InferenceSettings settings_;
};

}  // namespace

std::unique_ptr<ClosedLoopPlanner> constant_velocity_planner() {
  return std::make_unique<ConstantVelocity>();
}
std::unique_ptr<ClosedLoopPlanner> pdm_closed_planner() {
  return std::make_unique<PdmClosedPlanner>();
}
std::unique_ptr<ClosedLoopPlanner> log_replay_planner(const Scene& scene) {
  return std::make_unique<LogReplayPlanner>(scene);
}
std::unique_ptr<ClosedLoopPlanner> backend_planner(std::unique_ptr<debug::PlanBackend> backend,
                                                   model::InferenceSettings settings) {
  return std::make_unique<Backend>(std::move(backend), std::move(settings));
}

}  // namespace gw::closedloop
