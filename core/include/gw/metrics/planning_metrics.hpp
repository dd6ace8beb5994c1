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
  // The counted collisions split by what was hit: a vehicle, cyclist or pedestrian, or a static
  // object (barrier, traffic cone, other). A step can count in both.
  std::vector<char> collision_moving, collision_static;
};

// An agent's ground-truth box one future step ahead of a frame.
struct FutureBox {
  std::int64_t id = 0;
  AgentClass cls = AgentClass::Other;
  OrientedBox box;
};

// The ground-truth boxes `step` + 1 periods after `frame` (SparseDrive's rule: every box present at
// that time): the futures of the frame's agents, then the agents of the scene's frame at that time,
// where the recording has it, that are not in `frame` (they enter later). Into `out`, replaced.
void ground_truth_boxes(const Scene& scene, std::size_t frame, std::size_t step,
                        std::vector<FutureBox>& out);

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
double collision_up_to(const FramePlanMetrics& m, int steps);      // fraction of steps in [0, 1]
double share_up_to(const std::vector<char>& per_step, int steps);  // the same for any flag

}  // namespace gw::metrics
