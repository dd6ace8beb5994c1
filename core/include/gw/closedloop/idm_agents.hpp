#pragma once

#include <cstdint>
#include <vector>

#include "gw/closedloop/world_state.hpp"
#include "gw/map/road_map.hpp"
#include "gw/scene.hpp"
#include "gw/sim/idm_policy.hpp"

namespace gw::closedloop {

// Is the class one nuPlan's reactive observation drives with IDM (TrackedObjectType.VEHICLE)?
// Cars, trucks, buses, trailers and construction vehicles; bicycles, motorcycles, pedestrians and
// static objects follow the log.
bool is_idm_class(AgentClass c);

// nuPlan's reactive agents (idm_agents_builder.py, idm_agent.py, idm_agent_manager.py): each
// vehicle of the first step is put on the lane under its centre that heads closest to it (in a
// lane of the map, else it is left out), snapped to the lane's centerline, and left out too when
// its snapped box overlaps the ego or an agent placed before it. It then drives along that lane and
// its successors at the lane's speed limit (10 m/s where none is known), with nuPlan's IDM, behind
// the nearest object its path (buffered by half its width) runs into: the ego, another IDM agent,
// a replayed object (taken as standing) or a red light at the start of a lane ahead. Agents
// farther than 100 m from the ego leave the run.
class IdmAgents {
 public:
  IdmAgents(const Scene& scene, const map::RoadMap& map, const std::vector<SimAgent>& vehicles,
            const map::Quad& ego_box,
            sim::IdmParameters params = sim::IdmParameters::nuplan_agents());

  // One step of `dt`: agents in id order, each seeing the others where they are by then (nuPlan
  // moves them one after the other). `open_loop`: the replayed objects now; `red_lanes`: scene
  // lane ids whose light is red now.
  void step(const sim::EgoSimState& ego, const map::Quad& ego_box,
            const std::vector<SimAgent>& open_loop, const std::vector<std::int64_t>& red_lanes,
            double dt);

  std::vector<SimAgent> agents() const;
  // Vehicles of the first step that could not be placed (off every lane, or overlapping).
  const std::vector<std::int64_t>& left_out() const { return left_out_; }
  std::size_t size() const;

  ~IdmAgents();
  IdmAgents(IdmAgents&&) noexcept;
  IdmAgents& operator=(IdmAgents&&) noexcept;

 private:
  struct Agent;
  const Scene* scene_;
  const map::RoadMap* map_;
  sim::IdmParameters params_;
  std::vector<Agent> agents_;
  std::vector<std::int64_t> left_out_;
};

}  // namespace gw::closedloop
