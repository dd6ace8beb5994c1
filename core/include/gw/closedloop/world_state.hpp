#pragma once

#include <cstdint>
#include <vector>

#include "gw/scene.hpp"
#include "gw/sim/ego_state.hpp"

namespace gw::closedloop {

// How an agent moves in a run: replayed from the log, or driven by IDM along its lane.
enum class AgentMotion { Log, Idm };

// One agent at one simulation step: its box centre and velocity in the scene frame.
struct SimAgent {
  std::int64_t id = 0;
  AgentClass cls = AgentClass::Car;
  BoxSize size;
  Pose pose;
  double vx = 0, vy = 0;
  AgentMotion motion = AgentMotion::Log;

  double speed() const;
};

// The world at one step of a run: the simulated ego (rear axle) and the agents as observed.
struct WorldState {
  double time = 0;  // seconds since the scene's first frame
  sim::EgoSimState ego;
  std::vector<SimAgent> agents;
};

// The scene format's views of them: the ego's rear-axle pose with its velocity and acceleration
// turned into the scene frame (futures empty), and an agent as a frame holds it.
EgoState scene_ego(const sim::EgoSimState& e);
AgentState scene_agent(const SimAgent& a);

}  // namespace gw::closedloop
