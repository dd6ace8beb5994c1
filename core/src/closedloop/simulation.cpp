#include "gw/closedloop/simulation.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "gw/closedloop/idm_agents.hpp"
#include "gw/closedloop/log_replay.hpp"
#include "gw/score/ego_box.hpp"
#include "gw/score/logged_ego.hpp"
#include "gw/sim/kinematic_bicycle.hpp"
#include "gw/sim/lqr_tracker.hpp"
#include "gw/sim/vehicle.hpp"

namespace gw::closedloop {

namespace {

int steps_per_period(const Scene& scene) {
  return static_cast<int>(std::lround(scene.period / kStepDt));
}

// The keyframe at or before `time` (the log's command and lights hold until the next).
const Frame& keyframe_at(const Scene& scene, double time) {
  const auto k = static_cast<std::size_t>(std::max(0.0, std::floor(time / scene.period + 1e-9)));
  return scene.frames[std::min(k, scene.frames.size() - 1)];
}

// A frame of the world at `time` for the planner: the ego from its simulated state.
Frame world_frame(const Scene& scene, const WorldState& w) {
  const Frame& key = keyframe_at(scene, w.time);
  Frame f;
  f.timestamp = scene.frames.front().timestamp + w.time;
  f.command = key.command;
  f.signals = key.signals;
  f.ego = scene_ego(w.ego);
  for (const SimAgent& a : w.agents) f.agents.push_back(scene_agent(a));
  return f;
}

// The log's frame at `time` (before the run's start): the keyframe itself when the time is one.
Frame log_frame(const Scene& scene, const LogReplay& log, double time) {
  const double f = time / scene.period;
  const double k = std::round(f);
  if (std::abs(f - k) < 1e-6 && k >= 0 && k < static_cast<double>(scene.frames.size())) {
    Frame out = scene.frames[static_cast<std::size_t>(k)];
    out.ego.future.clear();
    for (AgentState& a : out.agents) a.future.clear();
    return out;
  }
  WorldState w;
  w.time = time;
  const Pose p = log.ego_at(time);
  const Frame& key = keyframe_at(scene, time);
  w.ego.x = p.x;
  w.ego.y = p.y;
  w.ego.heading = p.yaw;
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  w.ego.vx = c * key.ego.vx + s * key.ego.vy;
  w.agents = log.agents_at(time);
  return world_frame(scene, w);
}

std::vector<std::int64_t> red_lanes_at(const Scene& scene, double time) {
  std::vector<std::int64_t> red;
  for (const Signal& s : keyframe_at(scene, time).signals) {
    if (s.state == SignalState::Red) red.push_back(s.map_id);
  }
  return red;
}

}  // namespace

int ClosedLoopRun::replan_of(std::size_t i) const {
  int found = -1;
  for (std::size_t r = 0; r < replans.size() && replans[r].step <= i; ++r)
    found = static_cast<int>(r);
  return found;
}

std::string check_options(const Scene& scene, const ClosedLoopOptions& o) {
  if (scene.frames.size() < 2) return "the scene has fewer than 2 frames: nothing to simulate";
  if (o.start_frame + 1 >= scene.frames.size()) {
    return "start frame " + std::to_string(o.start_frame) +
           " leaves nothing to simulate (the scene has " + std::to_string(scene.frames.size()) +
           " frames)";
  }
  const int per = steps_per_period(scene);
  if (per < 1 || std::abs(per * kStepDt - scene.period) > 1e-6) {
    return "the scene's period (" + std::to_string(scene.period) +
           " s) is not a multiple of the 0.1 s simulation step";
  }
  if (o.replan_every < 0 || o.replan_every > kMaxReplanEvery) {
    return "replan every " + std::to_string(o.replan_every) + " steps: must be 0 (one period) to " +
           std::to_string(kMaxReplanEvery);
  }
  if (o.history_frames < 0 || o.history_frames > 64) return "history frames must be 0 to 64";
  return "";
}

ClosedLoopRun simulate(const Scene& scene, const map::RoadMap& map, ClosedLoopPlanner& planner,
                       const ClosedLoopOptions& options,
                       const std::function<bool(double)>& progress) {
  if (const std::string bad = check_options(scene, options); !bad.empty())
    throw std::invalid_argument(bad);
  const sim::VehicleParameters vehicle = sim::VehicleParameters::of_size(scene.ego_size);
  const int per = steps_per_period(scene);
  const int replan_every = options.replan_every > 0 ? options.replan_every : per;
  const LogReplay log(scene);

  ClosedLoopRun run;
  run.options = options;
  run.planner = planner.name();
  run.start_time = static_cast<double>(options.start_frame) * scene.period;
  const std::size_t n_steps =
      (scene.frames.size() - 1 - options.start_frame) * static_cast<std::size_t>(per);

  // What the planner is given: the scene's map and metadata, its frames rewritten every replan.
  Scene world;
  world.version = scene.version;
  world.name = scene.name;
  world.period = scene.period;
  world.future_steps = scene.future_steps;
  world.ego_size = scene.ego_size;
  world.source = scene.source;
  world.map = scene.map;
  world.drivable_area = scene.drivable_area;
  world.lanes = scene.lanes;
  world.route = scene.route;

  sim::EgoSimState ego = score::logged_ego_state(scene, options.start_frame, vehicle);
  std::vector<SimAgent> agents = log.agents_at(run.start_time);
  std::unique_ptr<IdmAgents> idm;
  const auto open_loop_of = [](const std::vector<SimAgent>& all) {
    std::vector<SimAgent> out;
    for (const SimAgent& a : all)
      if (!is_idm_class(a.cls)) out.push_back(a);
    return out;
  };
  if (options.reactive) {
    idm = std::make_unique<IdmAgents>(scene, map, agents, score::ego_box(ego, vehicle).corners);
    run.left_out = idm->left_out();
    agents = idm->agents();
    for (const SimAgent& a : open_loop_of(log.agents_at(run.start_time))) agents.push_back(a);
  }

  const sim::KinematicBicycle bicycle{vehicle};
  sim::LqrTracker tracker(vehicle);
  std::size_t replan_step = 0;
  try {
    planner.reset({scene, options.start_frame, options.reactive, kStepDt});
  } catch (const std::exception& e) {
    run.steps.push_back({run.start_time, ego, agents});
    run.logged_ego.push_back(log.ego_at(run.start_time));
    run.error = e.what();
    return run;
  }
  for (std::size_t i = 0;; ++i) {
    const double t = run.start_time + static_cast<double>(i) * kStepDt;
    run.steps.push_back({t, ego, agents});
    run.logged_ego.push_back(log.ego_at(t));
    if (i == n_steps) break;
    if (i % static_cast<std::size_t>(replan_every) == 0) {
      world.frames.clear();
      for (int k = options.history_frames; k >= 1; --k) {
        const double tk = t - k * scene.period;
        if (tk < -1e-9) continue;
        if (tk >= run.start_time - 1e-9) {
          const auto idx = static_cast<std::size_t>(std::lround((tk - run.start_time) / kStepDt));
          world.frames.push_back(world_frame(scene, run.steps[idx]));
        } else {
          world.frames.push_back(log_frame(scene, log, tk));
        }
      }
      world.frames.push_back(world_frame(scene, run.steps.back()));
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<Pose> plan;
      try {
        plan = planner.plan({world, world.frames.size() - 1, ego, map, t, kStepDt});
      } catch (const std::exception& e) {
        run.error = e.what();
        break;
      }
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      tracker.set_reference(score::plan_reference(ego, plan, scene.period));
      replan_step = i;
      Replan r;
      r.step = i;
      r.ms = ms;
      const double c = std::cos(ego.heading), s = std::sin(ego.heading);
      for (const Pose& p : plan)
        r.plan.push_back({ego.x + c * p.x - s * p.y, ego.y + s * p.x + c * p.y,
                          sim::normalize_angle(ego.heading + p.yaw)});
      run.replans.push_back(std::move(r));
    }
    const sim::EgoSimState before = ego;
    ego = bicycle.propagate(ego, tracker.command(i - replan_step, ego), kStepDt);
    const double next = t + kStepDt;
    if (idm) {
      const std::vector<SimAgent> open_loop = open_loop_of(log.agents_at(t));
      idm->step(before, score::ego_box(before, vehicle).corners, open_loop, red_lanes_at(scene, t),
                kStepDt);
      agents = idm->agents();
      for (const SimAgent& a : open_loop_of(log.agents_at(next))) agents.push_back(a);
    } else {
      agents = log.agents_at(next);
    }
    if (progress && !progress(static_cast<double>(i + 1) / static_cast<double>(n_steps))) {
      run.cancelled = true;
      break;
    }
  }
  return run;
}

}  // namespace gw::closedloop
