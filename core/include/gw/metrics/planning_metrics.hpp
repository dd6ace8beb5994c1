#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "gw/oriented_box.hpp"
#include "gw/scene.hpp"

namespace gw::metrics {

// The ego box used for planning collisions, as in SparseDrive's metric: nuScenes ego size with
// its centre 0.5 m ahead of the trajectory point.
inline constexpr double kEgoLength = 4.084, kEgoWidth = 1.85, kEgoCentreAhead = 0.5;
// A trajectory ending closer than this to its start is standing: its boxes keep the start heading.
inline constexpr double kStaticMetres = 0.5;

// Per future step k = 1..T of one frame's plan.
struct FramePlanMetrics {
  std::vector<double> l2;         // metres between planned and ground-truth ego position
  std::vector<char> collision;    // planned ego box overlaps another agent's ground-truth box
  std::vector<char> gt_collides;  // the ground-truth ego box itself overlaps there (not counted)
};

// Evaluates a plan given in the frame's ego coordinates (x forward, y left), one point per future
// step. Empty when the frame's ground-truth ego future is shorter than the plan.
std::optional<FramePlanMetrics> evaluate_plan(const Scene& scene, std::size_t frame,
                                              const std::vector<Point2>& plan_ego_frame);

// The planned ego box at every step of a plan in the frame's ego coordinates, in the scene frame
// (the boxes evaluate_plan tests for collisions).
std::vector<OrientedBox> planned_ego_boxes(const Scene& scene, std::size_t frame,
                                           const std::vector<Point2>& plan_ego_frame);

// The constant-velocity baseline: the ego keeps its current velocity, in ego coordinates.
std::vector<Point2> constant_velocity_plan(const Scene& scene, std::size_t frame);

// Means over frames of the per-horizon values: the value at horizon h seconds is the mean of the
// per-step values up to h (SparseDrive's convention); collisions in percent.
class HorizonAccumulator {
 public:
  explicit HorizonAccumulator(double period) : period_(period) {}
  void add(const FramePlanMetrics& m);
  int frames() const { return frames_; }
  double l2_at(double seconds) const;
  double collision_percent_at(double seconds) const;

 private:
  int steps_for(double seconds) const;
  double period_;
  int frames_ = 0;
  std::vector<double> l2_sum_, col_sum_;  // per horizon step: sum over frames of the running mean
};

// Value at horizon h of a single frame, for per-frame curves.
double l2_up_to(const FramePlanMetrics& m, int steps);
double collision_up_to(const FramePlanMetrics& m, int steps);  // fraction of steps in [0, 1]

}  // namespace gw::metrics
