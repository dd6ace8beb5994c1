#include "gw/metrics/planning_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "gw/oriented_box.hpp"

namespace gw::metrics {

namespace {

Point2 to_scene(const Pose& ego, const Point2& p) {
  const double c = std::cos(ego.yaw), s = std::sin(ego.yaw);
  return {ego.x + c * p.x - s * p.y, ego.y + s * p.x + c * p.y};
}

// Ego boxes along a scene-frame trajectory starting at `start`, with SparseDrive's headings: a
// trajectory that ends less than kStaticMetres from its start keeps the start heading (the
// direction of a standing plan's centimetre steps is noise); otherwise step k points along the
// central difference from step k-1 to step k+1 (the start standing in for step 0's predecessor)
// and the last step along its final segment. A difference under 1 cm keeps the previous heading.
std::vector<OrientedBox> ego_boxes(const Pose& start, const std::vector<Point2>& pts) {
  std::vector<OrientedBox> boxes;
  if (pts.empty()) return boxes;
  std::vector<Point2> q{{start.x, start.y}};
  q.insert(q.end(), pts.begin(), pts.end());
  const bool standing = std::hypot(pts.back().x - start.x, pts.back().y - start.y) < kStaticMetres;
  double yaw = start.yaw;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const Point2& a = q[k];  // the point before step k
    const Point2& b = k + 1 < pts.size() ? q[k + 2] : q[k + 1];
    const double dx = b.x - a.x, dy = b.y - a.y;
    if (!standing && std::hypot(dx, dy) > 0.01) yaw = std::atan2(dy, dx);
    const double c = std::cos(yaw), s = std::sin(yaw);
    boxes.push_back({pts[k].x + kEgoCentreAhead * c, pts[k].y + kEgoCentreAhead * s, yaw,
                     kEgoLength, kEgoWidth});
  }
  return boxes;
}

// The scene's frame `step` + 1 periods after `frame`, if it has one (timestamps within 10 % of a
// period, as the format's validation allows).
const Frame* frame_at_step(const Scene& scene, std::size_t frame, std::size_t step) {
  const std::size_t later = frame + step + 1;
  if (later >= scene.frames.size()) return nullptr;
  const double want = scene.frames[frame].timestamp + static_cast<double>(step + 1) * scene.period;
  const Frame& f = scene.frames[later];
  return std::fabs(f.timestamp - want) <= 0.1 * scene.period ? &f : nullptr;
}

struct Overlaps {
  bool any = false, moving = false, fixed = false;
};

Overlaps overlaps(const std::vector<FutureBox>& boxes, const OrientedBox& ego) {
  Overlaps o;
  for (const FutureBox& b : boxes) {
    if (!boxes_overlap(ego, b.box)) continue;
    o.any = true;
    (is_static_class(b.cls) ? o.fixed : o.moving) = true;
  }
  return o;
}

// The ground-truth box of an agent that entered after the current frame, as the later frame shows
// it. An annotation (no score) is ground truth as it stands. A detection is not: the box is its
// label, the first future pose of the same track one frame earlier where that frame has it, else
// the detection itself when it is labelled in this frame; a detection labelled in neither (a
// false positive) is no box at all.
std::optional<OrientedBox> entrant_box(const AgentState& a, const Frame* before) {
  if (!a.score) return box_of(a.pose, a.size);
  if (before) {
    for (const AgentState& b : before->agents) {
      if (b.id == a.id && !b.future.empty()) return box_of(b.future.front(), b.size);
    }
  }
  if (!a.future.empty()) return box_of(a.pose, a.size);
  return std::nullopt;
}

// The frame's track ids, sorted: which agents of a later frame enter after it.
std::vector<std::int64_t> sorted_ids(const Frame& f) {
  std::vector<std::int64_t> ids;
  ids.reserve(f.agents.size());
  for (const AgentState& a : f.agents) ids.push_back(a.id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

void ground_truth_boxes(const Scene& scene, std::size_t frame, std::size_t step,
                        const std::vector<std::int64_t>& present, std::vector<FutureBox>& out) {
  out.clear();
  const Frame& f = scene.frames.at(frame);
  for (const AgentState& a : f.agents) {
    if (step < a.future.size()) out.push_back({a.id, a.cls, box_of(a.future[step], a.size)});
  }
  const Frame* later = frame_at_step(scene, frame, step);
  if (!later) return;
  const Frame* before = step == 0 ? nullptr : frame_at_step(scene, frame, step - 1);
  for (const AgentState& a : later->agents) {
    if (std::binary_search(present.begin(), present.end(), a.id)) continue;
    if (auto box = entrant_box(a, before)) out.push_back({a.id, a.cls, *box});
  }
}

}  // namespace

void ground_truth_boxes(const Scene& scene, std::size_t frame, std::size_t step,
                        std::vector<FutureBox>& out) {
  ground_truth_boxes(scene, frame, step, sorted_ids(scene.frames.at(frame)), out);
}

std::optional<FramePlanMetrics> evaluate_plan(const Scene& scene, std::size_t frame,
                                              const std::vector<Point2>& plan) {
  const Frame& f = scene.frames.at(frame);
  if (plan.empty() || f.ego.future.size() < plan.size()) return std::nullopt;
  std::vector<Point2> planned, truth;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    planned.push_back(to_scene(f.ego.pose, plan[k]));
    truth.push_back({f.ego.future[k].x, f.ego.future[k].y});
  }
  const auto planned_boxes = ego_boxes(f.ego.pose, planned);
  const auto truth_boxes = ego_boxes(f.ego.pose, truth);
  FramePlanMetrics m;
  const std::vector<std::int64_t> present = sorted_ids(f);
  std::vector<FutureBox> boxes;
  for (std::size_t k = 0; k < plan.size(); ++k) {
    m.l2.push_back(std::hypot(planned[k].x - truth[k].x, planned[k].y - truth[k].y));
    ground_truth_boxes(scene, frame, k, present, boxes);
    const bool gt = overlaps(boxes, truth_boxes[k]).any;
    const Overlaps hit = gt ? Overlaps{} : overlaps(boxes, planned_boxes[k]);
    m.gt_collides.push_back(gt);
    m.collision.push_back(hit.any);
    m.collision_moving.push_back(hit.moving);
    m.collision_static.push_back(hit.fixed);
  }
  return m;
}

std::vector<OrientedBox> planned_ego_boxes(const Scene& scene, std::size_t frame,
                                           const std::vector<Point2>& plan) {
  const Frame& f = scene.frames.at(frame);
  std::vector<Point2> planned;
  for (const Point2& p : plan) planned.push_back(to_scene(f.ego.pose, p));
  return ego_boxes(f.ego.pose, planned);
}

std::vector<Point2> constant_velocity_plan(const Scene& scene, std::size_t frame) {
  const EgoState& e = scene.frames.at(frame).ego;
  const double c = std::cos(e.pose.yaw), s = std::sin(e.pose.yaw);
  const double vx = c * e.vx + s * e.vy, vy = -s * e.vx + c * e.vy;
  std::vector<Point2> plan;
  for (int k = 1; k <= scene.future_steps; ++k) {
    const double t = k * scene.period;
    plan.push_back({vx * t, vy * t});
  }
  return plan;
}

double l2_up_to(const FramePlanMetrics& m, int steps) {
  const int n = std::min<int>(steps, static_cast<int>(m.l2.size()));
  double sum = 0;
  for (int k = 0; k < n; ++k) sum += m.l2[static_cast<std::size_t>(k)];
  return n > 0 ? sum / n : 0.0;
}

double collision_up_to(const FramePlanMetrics& m, int steps) {
  return share_up_to(m.collision, steps);
}

double share_up_to(const std::vector<char>& per_step, int steps) {
  const int n = std::min<int>(steps, static_cast<int>(per_step.size()));
  double sum = 0;
  for (int k = 0; k < n; ++k) sum += per_step[static_cast<std::size_t>(k)];
  return n > 0 ? sum / n : 0.0;
}

void HorizonAccumulator::add(const FramePlanMetrics& m) {
  const std::size_t n = m.l2.size();
  if (l2_sum_.size() < n) {
    l2_sum_.resize(n, 0.0);
    col_sum_.resize(n, 0.0);
  }
  for (std::size_t k = 0; k < n; ++k) {
    l2_sum_[k] += l2_up_to(m, static_cast<int>(k + 1));
    col_sum_[k] += collision_up_to(m, static_cast<int>(k + 1));
  }
  ++frames_;
}

int HorizonAccumulator::steps_for(double seconds) const {
  return static_cast<int>(std::lround(seconds / period_));
}

double HorizonAccumulator::l2_at(double seconds) const {
  const int k = steps_for(seconds);
  if (frames_ == 0 || k < 1 || k > static_cast<int>(l2_sum_.size())) return std::nan("");
  return l2_sum_[static_cast<std::size_t>(k - 1)] / frames_;
}

double HorizonAccumulator::collision_percent_at(double seconds) const {
  const int k = steps_for(seconds);
  if (frames_ == 0 || k < 1 || k > static_cast<int>(col_sum_.size())) return std::nan("");
  return 100.0 * col_sum_[static_cast<std::size_t>(k - 1)] / frames_;
}

}  // namespace gw::metrics
