#pragma once

#include <vector>

#include "gw/scene.hpp"
#include "gw/sim/ego_state.hpp"
#include "gw/sim/vehicle.hpp"

namespace gw::score {

// The logged ego of frame `frame` as NAVSIM's initial EgoState. The scene's ego pose is taken as
// the rear axle (nuScenes' and nuPlan's convention); velocity and acceleration turn into the
// vehicle frame; the yaw rate and its rate come from the headings of the frames around (central
// differences where both neighbours exist); the steering angle is the bicycle model's for that
// yaw rate (0 below 0.5 m/s).
sim::EgoSimState logged_ego_state(const Scene& scene, std::size_t frame,
                                  const sim::VehicleParameters& vehicle);

// NAVSIM's past human trajectory for history comfort (PDMScorer._calculate_history_comfort):
// the logged ego states every 0.1 s from 1.5 s before now (or the scene's first frame) up to,
// but not including, 0.1 s before now, linearly interpolated between frames. Empty at the first
// frame.
sim::EgoTrajectory logged_history(const Scene& scene, std::size_t frame,
                                  const sim::VehicleParameters& vehicle);

// A plan's poses in ego coordinates from its points (x forward, y left; point k is (k + 1)
// periods ahead): each heads along the central difference of its neighbours (the ego standing in
// before the first point), the last along its final segment; a plan ending under 0.5 m from the
// ego keeps the ego's heading, and a difference under 1 cm keeps the previous heading.
std::vector<Pose> plan_poses(const std::vector<Point2>& points);

// The recorded ego future of frame `frame` in ego coordinates, headings included: the human.
std::vector<Pose> logged_future_poses(const Scene& scene, std::size_t frame);

// What NAVSIM's tracker follows (transform_trajectory, get_trajectory_as_array): the initial
// state, then the plan's poses placed relative to it, linearly interpolated to every 0.1 s for
// 4 s (headings the short way round) and held at the last pose past the plan's end.
sim::EgoTrajectory plan_reference(const sim::EgoSimState& initial, const std::vector<Pose>& plan,
                                  double period);

}  // namespace gw::score
