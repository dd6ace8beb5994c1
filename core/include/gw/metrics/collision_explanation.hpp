#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "gw/oriented_box.hpp"
#include "gw/scene.hpp"

namespace gw::metrics {

// One overlap of the planned ego box with an agent's ground-truth box at the same future step:
// what the collision metric counts, spelled out (which agent, when, how deep).
struct PlanCollision {
  int step = 0;       // future step index: 0 is one period ahead
  double time_s = 0;  // (step + 1) * period
  std::int64_t agent_id = 0;
  AgentClass agent_class = AgentClass::Other;
  double depth_m = 0;   // overlap_depth of the two boxes
  bool counted = true;  // false where the ground-truth ego box overlaps some agent too (the metric
                        // skips such steps: the recording itself collides there)
  OrientedBox ego_box, agent_box;
};

// Every (step, agent) overlap of a plan given in the frame's ego coordinates, in step order, then
// deepest first. Steps past the ground-truth ego future are not evaluated (as in evaluate_plan).
std::vector<PlanCollision> explain_collisions(const Scene& scene, std::size_t frame,
                                              const std::vector<Point2>& plan_ego_frame);

// The first counted collision, e.g. "collides with car #21 at 2.5 s (0.8 m deep)"; "" when none.
std::string describe_first_collision(const std::vector<PlanCollision>& collisions);

}  // namespace gw::metrics
